#!/bin/sh
# The builtin rule set, data/domains/uav.yaml, is what its header's command
# prints below the file's three description lines (about 4 minutes).
# Usage: derive_builtin_test.sh MTMR SOURCE_DIR
set -u
mtmr=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! "$mtmr" rules derive --domain "$src/data/domains/uav.yaml" --max-premises 4 \
    --max-variables 6 --reduce >"$tmp/out" 2>"$tmp/err"; then
  echo "FAIL: mtmr rules derive failed"; cat "$tmp/err"
  exit 1
fi
tail -n +5 "$src/data/domains/uav.yaml" >"$tmp/shipped"
tail -n +2 "$tmp/out" >"$tmp/derived"
if ! cmp -s "$tmp/derived" "$tmp/shipped"; then
  echo "FAIL: data/domains/uav.yaml is not what 'mtmr rules derive --max-premises 4 --max-variables 6 --reduce' prints"
  diff "$tmp/derived" "$tmp/shipped" | head
  exit 1
fi
echo "data/domains/uav.yaml: reproduced"
