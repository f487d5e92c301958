#!/usr/bin/python3
"""What the Python layer costs over the C++ call it wraps.

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/overhead.py [--repetitions 30]

check():   a compatible setting of 10,000 robots and 5,000 targets (tasks of
           every kind drawn at random, kept while an IncrementalChecker says
           the setting stays compatible), so that the checker reads every row.
realize(): the 100-robot scenario of realize_vs_scipy.py (groups of three
           with a monitor, a centroid and a relay; 10 obstacles).

For each, the median wall time of `repetitions` calls of the Python function
(mtmr.check(s) / mtmr.realize(s): argument conversion, the call, the JSON
document or dict of the result and the Python objects made from it) against
the median of the bare C++ call on the same Scenario object, timed in C++
(mtmr._mtmr._time_check / _time_realize: Check() / Realize() with the same
options, nothing converted).  The calls alternate, so that both see the same
machine load.  Goals (issue 11): check at most 10 %, realize at most 5 %
over C++.
"""

import argparse
import random
import statistics
import sys
import time

import mtmr
from mtmr import _mtmr

sys.path.insert(0, __import__("os").path.dirname(__file__))
import realize_vs_scipy  # noqa: E402


def compatible_setting(robots, seed=1):
    rng = random.Random(seed)
    ids = [f"v{i}" for i in range(robots)]
    targets = [f"t{i}" for i in range(max(1, robots // 2))]

    def distinct(k):
        return rng.sample(ids, k)

    candidates = []
    for _ in range(2 * robots):
        kind = rng.randrange(6)
        if kind == 0:
            t = rng.choice(targets)
            c = [f"G({t})", f"R({rng.choice(ids)}, {t})"]
        elif kind == 1:
            c = ["C2(%s, %s)" % tuple(distinct(2))]
        elif kind == 2:
            c = ["C3(%s, %s, %s)" % tuple(distinct(3))]
        elif kind == 3:
            c = ["M(%s, %s, %s)" % tuple(distinct(3))]
        elif kind == 4:
            c = [f"G({rng.choice(ids)})"]
        else:
            c = ["R(%s, %s)" % tuple(distinct(2))]
        candidates.append({"constraints": c})
    everything = mtmr.Scenario.from_dict({"robots": ids, "targets": targets, "tasks": candidates})
    inc = mtmr.IncrementalChecker(everything)
    kept = []
    for task, candidate in zip(everything.tasks, candidates):
        if len(kept) == robots:
            break
        if inc.can_add(task):
            inc.add(task)
            kept.append(candidate)
    return mtmr.Scenario.from_dict({"robots": ids, "targets": targets, "tasks": kept})


def compare(python_call, cpp_call, repetitions):
    python_call()  # warm-up (imports, caches)
    cpp_call()
    py, cpp = [], []
    for _ in range(repetitions):
        t = time.perf_counter()
        python_call()
        py.append(time.perf_counter() - t)
        cpp.append(cpp_call())
    return statistics.median(py), statistics.median(cpp)


def main(argv=None):
    p = argparse.ArgumentParser(description="overhead of the Python layer over C++")
    p.add_argument("--repetitions", type=int, default=30, help="calls of each (default 30)")
    args = p.parse_args(argv)

    s = compatible_setting(10000)
    assert mtmr.check(s).compatible
    check_py, check_cpp = compare(lambda: mtmr.check(s), lambda: _mtmr._time_check(s, 1),
                                  args.repetitions)
    r = mtmr.Scenario.from_dict(realize_vs_scipy.make_scenario(100, 1))
    realize_py, realize_cpp = compare(lambda: mtmr.realize(r), lambda: _mtmr._time_realize(r, {}, 1),
                                      args.repetitions)
    realized = mtmr.realize(r).realized
    print(f"check():   {len(s.robot_ids)} robots, {len(s.tasks)} tasks; realize(): "
          f"{len(r.robot_ids)} robots, {len(r.tasks)} tasks, realized: {realized}; "
          f"{args.repetitions} calls each, medians")
    print("| call | Python ms | C++ ms | overhead | goal |")
    print("|---|---:|---:|---:|---:|")
    print(f"| check, 10,000 robots | {1e3 * check_py:.2f} | {1e3 * check_cpp:.2f} | "
          f"{100 * (check_py / check_cpp - 1):+.1f} % | <= 10 % |")
    print(f"| realize, 100 robots | {1e3 * realize_py:.2f} | {1e3 * realize_cpp:.2f} | "
          f"{100 * (realize_py / realize_cpp - 1):+.1f} % | <= 5 % |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
