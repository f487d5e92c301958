#!/usr/bin/env bash
# The whole test suite: install what is missing, build, run every CTest test;
# then the AddressSanitizer/UndefinedBehaviorSanitizer build of the suite and a
# bounded fuzzing run (.ci/sanitizers.sh, .ci/fuzz.sh).  MTMR_QUICK=1 skips
# the last two.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
# A fresh seed for the property tests and the cross-validation test each run,
# printed so that a failure replays: MTMR_SEED=S bash tools/test.sh.
MTMR_SEED=${MTMR_SEED:-$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')}
export MTMR_SEED
echo "mtmr: seed of the property tests and the cross-validation test: $MTMR_SEED" \
  "(replay: MTMR_SEED=$MTMR_SEED bash tools/test.sh)"
# (Benchmarks are built by `bash tools/build.sh`; docs/performance.md.)
bash tools/build.sh -DMTMR_BUILD_TESTS=ON -DMTMR_BUILD_BENCHMARKS=OFF \
  "-DMTMR_PROPERTY_SEED=$MTMR_SEED"
(cd build && ctest --output-on-failure -j "$(nproc)")
if [ "${MTMR_QUICK:-0}" != 1 ]; then
  [ -f .ci/sanitizers.sh ] && bash .ci/sanitizers.sh
  [ -f .ci/fuzz.sh ] && bash .ci/fuzz.sh
fi
echo "mtmr: all tests passed (seed $MTMR_SEED)"
