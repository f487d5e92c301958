#!/bin/sh
# A shipped domain file is the derivation's output below its three header
# lines.  (The first line of each names the path it was given.)
# Usage: derived_domain_test.sh MTMR SOURCE_DIR FILE DERIVE_ARGUMENTS...
set -u
mtmr=$1
src=$2
file=$3
shift 3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! "$mtmr" rules derive --domain "$src/data/domains/$file" "$@" >"$tmp/out" 2>"$tmp/err"; then
  echo "FAIL: mtmr rules derive $* failed"
  cat "$tmp/err"
  exit 1
fi
tail -n +5 "$src/data/domains/$file" >"$tmp/shipped"
tail -n +2 "$tmp/out" >"$tmp/derived"
if ! cmp -s "$tmp/derived" "$tmp/shipped"; then
  echo "FAIL: data/domains/$file is not what 'mtmr rules derive $*' prints"
  diff "$tmp/derived" "$tmp/shipped" | head
  exit 1
fi
