#!/bin/sh
# Builds the project with gcc and ASan+UBSan in build-asan (no benchmarks)
# and runs the CTest suite under the sanitizers.
#
#   .ci/sanitizers.sh                  # the core, checker, realize, validation,
#                                      # LMCP decoder and fuzz-replay tests (CI share)
#   SANITIZE_ALL=1 .ci/sanitizers.sh   # every target and the whole suite
#                                      # (long: every CGAL/Ceres TU under ASan)
#   JOBS=4 .ci/sanitizers.sh           # more cores
#   CTEST_ARGS="-R Property" .ci/sanitizers.sh
#   CTEST_EXCLUDE="cli_test" .ci/sanitizers.sh   # also skip these (regex)
#
# Works from a fresh clone, idempotent (reuses build-asan).
set -eu
cd "$(dirname "$0")/.."
BUILD=${ASAN_BUILD_DIR:-build-asan}
JOBS=${JOBS:-2}

run() {
  echo "+ $*"
  "$@"
}

# -O1: sanitized code at a tolerable speed; CGAL/Ceres TUs compile faster
# than at -O2.
run cmake -S . -B "$BUILD" -G Ninja \
  -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_BUILD_TYPE=None \
  "-DCMAKE_CXX_FLAGS=-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
  -DMTMR_BUILD_BENCHMARKS=OFF -DMTMR_BUILD_TESTS=ON -DMTMR_PROPERTY_CASES=300 \
  "-DMTMR_PROPERTY_SEED=${MTMR_SEED:-1}" -DMTMR_BUILD_PYTHON=OFF
if [ "${SANITIZE_ALL:-0}" = 1 ]; then
  TARGETS=""
  # consumer_test links the installed (sanitized) libraries into a plain build.
  EXCLUDE="consumer_test"
else
  # The tests of the modules this CI share covers; tests of targets not built
  # appear as *_NOT_BUILT and are excluded.
  # (The mtmr binary itself is left out to keep CI within its time budget:
  # its command-line tests need it and are excluded too.)
  TARGETS=${SANITIZE_TARGETS:-"core_test property_test crossval_test realize_test fuzz_check_replay fuzz_realize_replay fuzz_lmcp_replay"}
  # (consumer_test installs every target, which this share does not build.)
  EXCLUDE="_NOT_BUILT|cli_test|derived_builtin_basis_test|bad_numeric_input_test|consumer_test|crossval_agreement"
fi
if [ -n "${CTEST_EXCLUDE:-}" ]; then
  EXCLUDE="${EXCLUDE:+$EXCLUDE|}$CTEST_EXCLUDE"
fi
# shellcheck disable=SC2086
run ninja -C "$BUILD" -j"$JOBS" $TARGETS
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
echo "+ ASAN_OPTIONS=$ASAN_OPTIONS UBSAN_OPTIONS=$UBSAN_OPTIONS"
# shellcheck disable=SC2086
if [ -n "$EXCLUDE" ]; then
  run ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" -E "$EXCLUDE" ${CTEST_ARGS:-}
else
  run ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" ${CTEST_ARGS:-}
fi
echo "sanitizers.sh: the suite passed under ASan+UBSan"
