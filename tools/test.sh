#!/usr/bin/env bash
# The test suite, as CI runs it (.ci/run): install what is missing, build
# (release, gcc), run the CTest suite but the long runs (ctest -LE long), then
# the AddressSanitizer/UndefinedBehaviorSanitizer build of the memory and
# arithmetic tests and the fuzz targets (.ci/sanitizers.sh, one clang build
# for both) and a bounded fuzzing run of each target (.ci/fuzz.sh).  At the
# end it prints each phase's wall time.
#
#   bash tools/test.sh                # CI (docs/validation.md, "CI and the long runs")
#   MTMR_QUICK=1 bash tools/test.sh   # only the build and the CTest suite
#   MTMR_LONG=1 bash tools/test.sh    # CI, then the long runs: ctest -L long
#                                     # (basis re-derivation, 1M crossval,
#                                     # properties at 20,000 cases, the planted
#                                     # 2,000), the whole suite under the
#                                     # sanitizers, 600 s of fuzzing per target
#   MTMR_SEED=S bash tools/test.sh    # replay a seed
set -euo pipefail
cd "$(dirname "$0")/.."

phase_names=()
phase_seconds=()
phase_status=()
total_start=$(date +%s)
print_phases() {
  local status=$?
  local total=$(($(date +%s) - total_start))
  echo
  echo "mtmr: phase wall times (seed ${MTMR_SEED:-?})"
  printf '| %-44s | %7s | %s |\n' phase seconds result
  printf '|%s|%s|%s|\n' "----------------------------------------------" "--------:" "--------"
  local i
  for i in "${!phase_names[@]}"; do
    printf '| %-44s | %7d | %s |\n' "${phase_names[$i]}" "${phase_seconds[$i]}" "${phase_status[$i]}"
  done
  printf '| %-44s | %7d | %s |\n' total "$total" "$([ "$status" -eq 0 ] && echo ok || echo FAILED)"
}
trap print_phases EXIT
# phase NAME COMMAND...: runs COMMAND, records its wall time; stops on failure.
phase() {
  local name=$1
  shift
  echo "== mtmr: $name"
  local start
  start=$(date +%s)
  local status=0
  "$@" || status=$?
  phase_names+=("$name")
  phase_seconds+=($(($(date +%s) - start)))
  phase_status+=("$([ "$status" -eq 0 ] && echo ok || echo "FAILED ($status)")")
  [ "$status" -eq 0 ] || exit "$status"
}

phase "install missing Debian packages" bash tools/install-deps.sh
# A fresh seed for the property tests, the cross-validation tests and the
# planted run each run, printed so that a failure replays:
# MTMR_SEED=S bash tools/test.sh.
MTMR_SEED=${MTMR_SEED:-$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')}
export MTMR_SEED
echo "mtmr: seed of the property tests and the cross-validation test: $MTMR_SEED" \
  "(replay: MTMR_SEED=$MTMR_SEED bash tools/test.sh)"
# (Benchmarks are built by `bash tools/build.sh`; docs/performance.md.)
phase "build (release, gcc)" bash tools/build.sh -DMTMR_BUILD_TESTS=ON \
  -DMTMR_BUILD_BENCHMARKS=OFF "-DMTMR_PROPERTY_SEED=$MTMR_SEED"
phase "ctest -LE long (release)" \
  ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long
if [ "${MTMR_QUICK:-0}" != 1 ]; then
  phase "sanitizers: build + share (clang, ASan+UBSan)" bash .ci/sanitizers.sh
  phase "fuzz: 3 targets side by side" bash .ci/fuzz.sh
fi
if [ "${MTMR_LONG:-0}" = 1 ]; then
  phase "long: ctest -L long (release)" \
    ctest --test-dir build --output-on-failure -j "$(nproc)" -L long
  if [ "${MTMR_QUICK:-0}" != 1 ]; then
    phase "long: whole suite under the sanitizers" env SANITIZE_ALL=1 bash .ci/sanitizers.sh
    phase "long: fuzzing, ${MTMR_LONG_FUZZ_SECONDS:-600} s per target" \
      env "FUZZ_SECONDS=${MTMR_LONG_FUZZ_SECONDS:-600}" bash .ci/fuzz.sh
  fi
fi
echo "mtmr: all tests passed (seed $MTMR_SEED)"
