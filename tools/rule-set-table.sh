#!/usr/bin/env bash
# The table "Which rule set the paper's method needs" of docs/checkers.md:
# for rule sets of at most 2, 3 and 4 premises (and a variable bound), the
# graph checker's disagreements with the exact checker and its mean check
# time, per robot count, on `mtmr crossval` settings (up to 3 targets and 8
# tasks, no numeric judge).
#
#   bash tools/rule-set-table.sh [CASES_PER_CELL] [SEED] [ROWS]   # defaults 5000, 1, all
#
# ROWS: an extended regular expression; only the rule sets whose name matches
# it are measured (e.g. '^4 premises').  Derives each rule set first (the
# 4-premise bases take up to 1 s each, the 5-premise ones 5 s and 6 minutes).
# Needs build/apps/mtmr (bash tools/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
cases=${1:-5000}
seed=${2:-1}
rows=${3:-.}
mtmr=build/apps/mtmr
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name|derive arguments|crossval arguments
sets=(
  "2 premises, 4 variables|--reduce|"
  "3 premises, 4 variables|--max-premises 3 --max-variables 4 --reduce|"
  "3 premises, 5 variables|--max-premises 3 --max-variables 5 --reduce|"
  "3 premises, 6 variables|--max-premises 3 --max-variables 6 --reduce|"
  "4 premises, 4 variables|--max-premises 4 --max-variables 4 --reduce|"
  "4 premises, 5 variables|--max-premises 4 --max-variables 5 --reduce|"
  "4 premises over 5 or 3 over 6|--max-premises 4 --max-variables 6 --max-size 9 --reduce|"
  '4 premises, 6 variables (`uav-p4v6.yaml`)|--max-premises 4 --max-variables 6 --reduce|'
  '4 premises, 7 variables (`uav-v7.yaml`)|--max-premises 4 --max-variables 7 --reduce|'
  "5 premises, 5 variables|--max-premises 5 --max-variables 5 --reduce|"
  '5 premises, 7 variables (builtin)|--max-premises 5 --max-variables 7 --reduce|'
  '5 premises, 7 variables (builtin), deep rules over every node|--max-premises 5 --max-variables 7 --reduce|--deep-rules all'
  '3 premises over 5 or 4 over 4 (`uav-s8.yaml`)|--max-premises 4 --max-variables 5 --max-size 8 --reduce|'
  '`uav-s8.yaml`, rule-closure test|--max-premises 4 --max-variables 5 --max-size 8 --reduce|--inference rules'
)

printf '| rule set | rules (basis) |'
for r in 1 2 3 4 5 6 7 8; do printf ' %s |' "$r robots"; done
printf '\n|---|---:|'
for r in 1 2 3 4 5 6 7 8; do printf -- '---:|'; done
printf '\n'
for entry in "${sets[@]}"; do
  IFS='|' read -r name derive extra <<<"$entry"
  [[ $name =~ $rows ]] || continue
  file="$work/$(echo "$derive" | tr -c 'a-z0-9' '_').yaml"
  # shellcheck disable=SC2086
  [ -f "$file" ] || "$mtmr" rules derive $derive >"$file"
  rules=$(grep -c '=>' "$file")
  printf '| %s | %s |' "$name" "$rules"
  for r in 1 2 3 4 5 6 7 8; do
    # shellcheck disable=SC2086
    out=$("$mtmr" crossval --cases "$cases" --seed "$seed" --robots "$r:$r" --tasks 8 \
      --no-numeric --domain "$file" $extra || true)
    dis=$(echo "$out" | sed -n 's/.*Disagreements: \([0-9]*\);.*/\1/p')
    mean=$(echo "$out" | awk -F'|' '$2 ~ /^ graph $/ {gsub(/ /, "", $5); printf "%.2f", $5 / 1000}')
    printf ' %s / %s ms |' "$dis" "$mean"
  done
  printf '\n'
done
echo
echo "Each cell: disagreements in $cases settings (seed $seed) / mean graph check time."
