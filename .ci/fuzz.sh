#!/bin/sh
# Fuzzes the scenario loader + checkers (fuzz_check), the numeric stage
# (fuzz_realize) and the OpenAMASE bridge's socket input, the LMCP frame
# reader and decoder (fuzz_lmcp), with libFuzzer under ASan+UBSan, each for a
# bounded time, the three side by side.  The targets come from the sanitizer
# build (.ci/sanitizers.sh configures build-asan with MTMR_FUZZ=ON); this
# script builds them there if they are not built yet.  fuzz_lmcp's seeds are
# fuzz/corpus/lmcp (frames our encoder wrote) and, when ../shared/lmcp is
# there, the recorded OpenAMASE traffic cut into 4000-byte pieces (in
# $BUILD/seeds/lmcp; the capture is not copied into the repository).
# Fails on any finding; the crashing input is left in build-asan/artifacts/
# (add it to fuzz/corpus/<target>/ as a regression input, docs/robustness.md).
#
#   .ci/fuzz.sh                      # 30 s per target (CI's share)
#   FUZZ_SECONDS=600 .ci/fuzz.sh     # the long runs' length (MTMR_LONG=1)
#   FUZZ_SECONDS=3600 .ci/fuzz.sh    # longer
#
# Works from a fresh clone, idempotent (reuses the build and its corpus).
set -eu
cd "$(dirname "$0")/.."
BUILD=${FUZZ_BUILD_DIR:-build-asan}
SECONDS_PER_TARGET=${FUZZ_SECONDS:-30}
JOBS=${JOBS:-2}

run() {
  echo "+ $*"
  "$@"
}

if [ ! -f "$BUILD/build.ninja" ]; then
  ASAN_BUILD_DIR="$BUILD" SANITIZE_TARGETS="fuzz_check fuzz_realize fuzz_lmcp" \
    SANITIZE_BUILD_ONLY=1 sh .ci/sanitizers.sh
fi
run ninja -C "$BUILD" -j"$JOBS" fuzz_check fuzz_realize fuzz_lmcp

# Seeds from the recorded OpenAMASE traffic (reference data, read in place).
SHARED_LMCP=../shared/lmcp
rm -rf "$BUILD/seeds/lmcp"
mkdir -p "$BUILD/seeds/lmcp"
if [ -f "$SHARED_LMCP/amase-TeamSearches-20s.bin" ]; then
  split -b 4000 "$SHARED_LMCP/amase-TeamSearches-20s.bin" "$BUILD/seeds/lmcp/capture-"
  [ -f "$SHARED_LMCP/mission-command-vehicle1.bin" ] &&
    cp "$SHARED_LMCP/mission-command-vehicle1.bin" "$BUILD/seeds/lmcp/"
  echo "+ seeds for lmcp from $SHARED_LMCP: $(ls "$BUILD/seeds/lmcp" | wc -l) files"
fi

export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
echo "+ UBSAN_OPTIONS=$UBSAN_OPTIONS ASAN_OPTIONS=$ASAN_OPTIONS"
status=0
targets="check realize lmcp"
for target in $targets; do
  work="$BUILD/corpus/$target"
  artifacts="$BUILD/artifacts/$target"
  # Findings of an earlier run were reported then; start clean.
  rm -rf "$artifacts"
  mkdir -p "$work" "$artifacts"
  seeds="fuzz/corpus/$target"
  [ -d "$BUILD/seeds/$target" ] && seeds="$seeds $BUILD/seeds/$target"
  echo "== fuzzing $target for $SECONDS_PER_TARGET s (seeds: $seeds, new inputs: $work," \
    "log: $BUILD/fuzz-$target.log)"
  # shellcheck disable=SC2086
  "$BUILD/fuzz/fuzz_$target" -max_total_time="$SECONDS_PER_TARGET" \
    -rss_limit_mb=2048 -timeout=20 -max_len=8192 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$work" $seeds >"$BUILD/fuzz-$target.log" 2>&1 &
done
# The fuzzer's own status says little (a finding leaves an artifact).
wait || true
for target in $targets; do
  artifacts="$BUILD/artifacts/$target"
  if [ -n "$(find "$artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
      -o -name 'oom-*' -o -name 'slow-unit-*' \) -print)" ]; then
    echo "!! $target: finding(s) in $artifacts:"
    ls -l "$artifacts"
    tail -n 60 "$BUILD/fuzz-$target.log"
    status=1
  fi
  if ! grep -q "Done [0-9]* runs" "$BUILD/fuzz-$target.log"; then
    echo "!! $target: the fuzzer did not finish its run:"
    tail -n 60 "$BUILD/fuzz-$target.log"
    status=1
  fi
  echo "$target: $(grep -E "Done [0-9]+ runs" "$BUILD/fuzz-$target.log" || true)"
done
if [ "$status" -ne 0 ]; then
  echo "fuzz.sh: FINDINGS (see above); add each input to fuzz/corpus/<target>/ and fix or report"
  exit 1
fi
echo "fuzz.sh: no findings"
