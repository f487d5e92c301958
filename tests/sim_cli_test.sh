#!/usr/bin/env bash
# `mtmr simulate FILE --out DIR` writes DIR/summary.json (issue 14): one entry
# per task with id, type, held_fraction and ticks, the goals met on the
# shipped convoy (docs/simulation.md "Outputs"); and its log agrees with
# sim/check_amase_model.py.
set -euo pipefail
mtmr=$1
source_dir=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$mtmr" simulate "$source_dir/data/scenarios/convoy.yaml" --out "$out" --no-plot --no-animation \
  > "$out/stdout.txt"
test -s "$out/summary.json"
grep -q "escort (centroid) held" "$out/stdout.txt"
/usr/bin/python3 - "$out/summary.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
tasks = {t["id"]: t for t in doc["tasks"]}
assert set(tasks) == {"escort", "relay", "monitor-v5", "monitor-v6"}, tasks
for t in doc["tasks"]:
    assert set(t) >= {"id", "type", "held_fraction", "ticks"}, t
    assert 0.0 <= t["held_fraction"] <= 1.0 and t["ticks"] > 0, t
    assert abs(t["held_fraction"] - t["held"] / t["ticks"]) < 1e-4, t
goal = {"escort": 0.90, "relay": 0.90, "monitor-v5": 0.85, "monitor-v6": 0.85}
for id, g in goal.items():
    assert tasks[id]["held_fraction"] >= g, (id, tasks[id])
assert tasks["escort"]["type"] == "centroid" and tasks["monitor-v5"]["type"] == "monitor"
# Issue 28: accepted_at, each intruder's coverage, the closest approaches, declined.
for t in doc["tasks"]:
    assert t["accepted_at"] is not None and 0 <= t["accepted_at"] <= 200, t
intruders = {i["target"]: i for i in doc["intruders"]}
assert set(intruders) == {"v5", "v6"}, intruders
for i in intruders.values():
    assert 0 < i["monitored_ticks"] <= i["monitorable_ticks"], i
    assert abs(i["coverage"] - i["monitored_ticks"] / i["monitorable_ticks"]) < 1e-4, i
for key in ("closest_approach", "closest_aircraft_approach"):
    c = doc[key]
    assert len(c["between"]) == 2 and 0 <= c["time"] <= 200, c
# The escorts may fly over the convoy (ground: true), not into each other.
assert doc["closest_aircraft_approach"]["clearance"] > 0, doc["closest_aircraft_approach"]
assert "v1" not in doc["closest_aircraft_approach"]["between"], doc["closest_aircraft_approach"]
assert doc["declined"] == [] or all(set(d) == {"task", "time", "reason"} for d in doc["declined"])
PY
# log.jsonl has the declined offers of each tick.
head -1 "$out/log.jsonl" | grep -q '"declined":\['

# The amase model (sim/world.cc) against AMASE's formulas written again in
# Python (sim/check_amase_model.py): one-tick predictions of our own log.
/usr/bin/python3 "$source_dir/sim/check_amase_model.py" "$out/log.jsonl" > "$out/check.txt"
/usr/bin/python3 - "$out/check.txt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r"position error median ([0-9.]+) m, 95% ([0-9.]+) m", text)
assert m and float(m.group(1)) < 0.1 and float(m.group(2)) < 0.2, text
PY
echo "summary.json ok"
