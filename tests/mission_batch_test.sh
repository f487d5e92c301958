#!/usr/bin/env bash
# The batch gate (tests/mission_tests.cmake, docs/missions.md "The CI gate"):
# generates COUNT missions from SEED, checks that generating them again gives
# the same bytes and that every one is plausible, runs them (two jobs, the
# same table as one: checked on the first three), checks bad input (a
# controller file with a typo: located, exit 2, nothing written) and
# `mission check` on convoy.yaml (exit 1), and checks the table's counts
# against the thresholds.
set -euo pipefail
mtmr=$1 seed=$2 count=$3 escort=$4 relay=$5 monitors=$6 coverage=$7 close=$8
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$mtmr" mission generate --seed "$seed" --count "$count" --out "$out/a" > /dev/null
"$mtmr" mission generate --seed "$seed" --count "$count" --out "$out/b" > /dev/null
diff -r "$out/a" "$out/b"
test "$(ls "$out/a" | wc -l)" -eq "$count"
"$mtmr" mission check "$out/a" > "$out/check.txt"
test "$(grep -c ': plausible$' "$out/check.txt")" -eq "$count"
"$mtmr" mission run "$out/a" --jobs 2 --csv "$out/table.csv" --missions-csv "$out/runs.csv" \
  --out "$out/summaries" > "$out/stdout.txt"
cat "$out/stdout.txt"
test "$(ls "$out/summaries" | wc -l)" -eq "$count"
# Two jobs and one give the same bytes (three missions, 60 s).
mkdir "$out/few"
cp "$out"/a/mission-*.yaml "$out/few/" && ls "$out"/few/*.yaml | tail -n +4 | xargs -r rm
"$mtmr" mission run "$out/few" --seconds 60 --jobs 1 --missions-csv "$out/one.csv" > /dev/null
"$mtmr" mission run "$out/few" --seconds 60 --jobs 2 --missions-csv "$out/two.csv" > /dev/null
cmp "$out/one.csv" "$out/two.csv"
# Bad input: a controller file with a typo is located in that file, exit 2,
# nothing written; an implausible file makes `check` exit 1.
printf 'controller:\n  goal_rat: 4\n' > "$out/bad.yaml"
status=0
"$mtmr" mission run "$out/few" --controller "$out/bad.yaml" --csv "$out/bad.csv" \
  2> "$out/bad.txt" > /dev/null || status=$?
test "$status" -eq 2
grep -q "^$out/bad.yaml:2:3: " "$out/bad.txt"
test ! -e "$out/bad.csv"
printf 'controller:\n  goal_rate: 4\n' > "$out/slow.yaml"
"$mtmr" mission run "$out/few" --seconds 20 --controller "$out/slow.yaml" > /dev/null
status=0
"$mtmr" mission check "$(dirname "$0")/../data/scenarios/convoy.yaml" > "$out/convoy.txt" || status=$?
test "$status" -eq 1
grep -q "intruder v6: closest approach 516.7 m" "$out/convoy.txt"
/usr/bin/python3 - "$out/table.csv" "$out/summaries" "$escort" "$relay" "$monitors" "$coverage" "$close" <<'PY'
import csv, glob, json, sys
row = next(csv.DictReader(open(sys.argv[1])))
escort, relay, monitors, coverage, close = int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5]), float(sys.argv[6]), int(sys.argv[7])
# The table's coverage is the summaries' pooled coverage.
monitorable = monitored = 0
for path in glob.glob(sys.argv[2] + "/*-summary.json"):
    for i in json.load(open(path))["intruders"]:
        monitorable += i["monitorable_ticks"]
        monitored += i["monitored_ticks"]
assert int(row["monitorable_ticks"]) == monitorable and int(row["monitored_ticks"]) == monitored, row
failed = []
if int(row["escort_held"]) < escort: failed.append("escort held on %s < %d missions" % (row["escort_held"], escort))
if int(row["relay_held"]) < relay: failed.append("relay held on %s < %d missions" % (row["relay_held"], relay))
if int(row["monitors_held"]) < monitors: failed.append("monitors held %s < %d" % (row["monitors_held"], monitors))
if float(row["coverage"]) < coverage: failed.append("coverage %s < %.3f" % (row["coverage"], coverage))
if int(row["close_missions"]) > close: failed.append("close missions %s > %d" % (row["close_missions"], close))
assert not failed, "; ".join(failed) + " (thresholds: tests/mission_tests.cmake)"
print("gate ok:", dict(row))
PY
