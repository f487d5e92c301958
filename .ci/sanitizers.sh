#!/bin/sh
# Builds the project with clang++-14 and ASan+UBSan in build-asan (no
# benchmarks, no Python) and runs the CTest suite under the sanitizers.  The
# same configure also builds the libFuzzer targets (MTMR_FUZZ=ON; every
# library carries the fuzzer's coverage instrumentation, which does not change
# what a test does), so .ci/fuzz.sh reuses this build: each library is
# compiled once for both.
#
#   .ci/sanitizers.sh                  # CI's share: the tests that exercise
#                                      # memory and arithmetic (parsers,
#                                      # codecs, geometry, realize, checkers
#                                      # on small inputs) and the fuzz targets
#   SANITIZE_ALL=1 .ci/sanitizers.sh   # every target and the whole suite but
#                                      # the long runs, big tests included
#                                      # (MTMR_LONG=1 bash tools/test.sh)
#   JOBS=4 .ci/sanitizers.sh           # more cores
#   SANITIZE_OPT=-O1 .ci/sanitizers.sh # optimise everything (default -O0:
#                                      # under UBSan, -O1 makes the CGAL
#                                      # translation units compile 2.5 times
#                                      # slower; the symbolic core, cheap to
#                                      # compile, is -O1: SANITIZE_CORE_OPT)
#   CTEST_ARGS="-R Property" .ci/sanitizers.sh
#   CTEST_EXCLUDE="realize_test" .ci/sanitizers.sh   # also skip these (regex)
#   SANITIZE_BUILD_ONLY=1 .ci/sanitizers.sh           # configure and build only
#
# Works from a fresh clone, idempotent (reuses build-asan).
set -eu
cd "$(dirname "$0")/.."
BUILD=${ASAN_BUILD_DIR:-build-asan}
JOBS=${JOBS:-2}
CXX_COMPILER=${SANITIZE_CXX:-clang++-14}
OPT=${SANITIZE_OPT:--O0}

run() {
  echo "+ $*"
  "$@"
}

# UBSan's vptr check is off for CGAL's own code only (.ci/ubsan-ignorelist.txt:
# its arrangement iterators downcast a face base to the derived face type).
SANITIZE="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
SANITIZE="$SANITIZE -fsanitize-ignorelist=$PWD/.ci/ubsan-ignorelist.txt"
run cmake -S . -B "$BUILD" -G Ninja \
  -DCMAKE_CXX_COMPILER="$CXX_COMPILER" \
  -DCMAKE_BUILD_TYPE=None \
  "-DCMAKE_CXX_FLAGS=$OPT -gline-tables-only $SANITIZE -fsanitize=fuzzer-no-link" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
  -DMTMR_FUZZ=ON -DMTMR_BUILD_BENCHMARKS=OFF -DMTMR_BUILD_TESTS=ON \
  -DMTMR_PROPERTY_CASES=300 "-DMTMR_PROPERTY_SEED=${MTMR_SEED:-1}" \
  -DMTMR_BUILD_PYTHON=OFF -DMTMR_TEST_DISCOVERY=OFF \
  "-DMTMR_CORE_COMPILE_OPTIONS=${SANITIZE_CORE_OPT:--O1}" >"$BUILD.configure.log" 2>&1 || {
  cat "$BUILD.configure.log"
  exit 1
}
# Never in a sanitizer run: the long runs (label long) and the tests that
# repeat a big computation (label big), which the release build runs
# (tools/test.sh).  MTMR_TEST_DISCOVERY=OFF: one CTest test per executable
# and label (tests/CMakeLists.txt).
EXCLUDE_LABEL="long|big"
if [ "${SANITIZE_ALL:-0}" = 1 ]; then
  # Everything but the long runs: the big tests too (about 15 CPU-minutes
  # more under the sanitizers).
  EXCLUDE_LABEL="long"
  TARGETS=""
  # consumer_test links the installed (sanitized) libraries into a plain build.
  EXCLUDE="consumer_test"
else
  # The share: the symbolic core and its parsers (core_test), the geometry
  # (geometry_test), the LMCP codec (lmcp_test), the numeric stage
  # (realize_test), the validation code (property_test at 300 cases,
  # crossval_test), the fuzz corpora (fuzz_*_replay) and the fuzz targets.
  # Tests of targets not built appear as *_NOT_BUILT; the shell tests that
  # run the mtmr binary are not built either (the binary needs every
  # module: SANITIZE_ALL=1).
  TARGETS=${SANITIZE_TARGETS:-"core_test geometry_test lmcp_test realize_test property_test crossval_test fuzz_check_replay fuzz_realize_replay fuzz_lmcp_replay fuzz_check fuzz_realize fuzz_lmcp"}
  # The CTest tests of these targets: TARGET (MTMR_TEST_DISCOVERY=OFF) and
  # fuzz_NAME_corpus for fuzz_NAME_replay.
  SELECT=""
  for target in $TARGETS; do
    case "$target" in
      fuzz_*_replay) name="${target%_replay}_corpus" ;;
      *) name="$target" ;;
    esac
    SELECT="${SELECT:+$SELECT|}^$name\$"
  done
  EXCLUDE=""
fi
if [ -n "${CTEST_EXCLUDE:-}" ]; then
  EXCLUDE="${EXCLUDE:+$EXCLUDE|}$CTEST_EXCLUDE"
fi
# shellcheck disable=SC2086
run ninja -C "$BUILD" -j"$JOBS" $TARGETS
if [ "${SANITIZE_BUILD_ONLY:-0}" = 1 ]; then
  exit 0
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
echo "+ ASAN_OPTIONS=$ASAN_OPTIONS UBSAN_OPTIONS=$UBSAN_OPTIONS"
set -- --test-dir "$BUILD" --output-on-failure -j"$JOBS" -LE "$EXCLUDE_LABEL"
[ -n "${SELECT:-}" ] && set -- "$@" -R "$SELECT"
[ -n "$EXCLUDE" ] && set -- "$@" -E "$EXCLUDE"
# shellcheck disable=SC2086
run ctest "$@" ${CTEST_ARGS:-}
echo "sanitizers.sh: the suite passed under ASan+UBSan"
