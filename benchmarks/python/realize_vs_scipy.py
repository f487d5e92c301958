#!/usr/bin/python3
"""mtmr.realize() side by side with scipy.optimize.minimize(method="SLSQP").

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/realize_vs_scipy.py \
        [--sizes 10,50,200] [--instances 10,5,2] [--seed 1] [--scipy-max-seconds 600]

Both solvers get the same random scenarios (one generator) and their answers
are judged by the same independent re-check, mtmr.verify (shapely + numpy,
tolerance 1e-6 m), not by either solver's own report.

A scenario of n robots: groups of three robots (a, b, c), each group with a
target t: a monitors t (range 12 m), the three hold their centroid within
1 m of a point 8 m from t, and c relays between a and b (range 20 m); the
n mod 3 other robots each monitor a target of their own (range 10 m).  Robots
have radius 0.5 m (separation), stay in a square workspace whose side grows
with sqrt(n), and keep clear of n/10 rectangular obstacles.  No sight lines
(SLSQP would need the non-smooth distance of a segment from a polygon).

The SLSQP formulation is what a Python user would write: variables are the
robots' coordinates, started at the robots' starts (mtmr's first start too);
the objective is the mean squared movement from the starts; inequalities
(fun >= 0, exact gradients): range^2 - |p - q|^2 for monitors and relays,
tolerance^2 - |mean - at|^2 for centroids, |p_i - p_j|^2 - (r_i + r_j)^2 for
every pair of robots, and the signed distance to each obstacle (shapely's
nearest point; negative inside) minus the radius; the workspace (shrunk by
the radius) as bounds.  Every bound is tightened by 1 mm (SLSQP_MARGIN), as
mtmr aims with its solve_margin, so that an answer a hair off still passes
the re-check.  maxiter 500, ftol 1e-9.

Prints a markdown table per size: instances, both success rates, the mean
seconds of each and the time ratio (scipy / mtmr, of the total times).

--planted DIR runs both on the planted-feasible scenarios that
`build/benchmarks/realize_planted --write DIR` wrote (DIR/planted_*.yaml;
docs/realize.md, "Planted-feasible scenarios"), which have sight lines,
centroids, relays and shared robots.  There the SLSQP formulation is the one
of the realize issue: zero objective; inequalities with exact gradients for
ranges, centroids, relay ranges and separation (all pairs), and the signed
distances of mtmr.verify for clearance and sight (gradients by central
differences); workspace bounds; every bound tightened by SLSQP_MARGIN; up to
3 starts (the robots' starts, then two random perturbations of 2 m).  It
prints, per robot-count band, both success rates and the median in-process
seconds of each (mtmr.realize timed in this process; SLSQP including its
restarts).
"""

import argparse
import itertools
import json
import math
import sys
import time

import numpy as np
import scipy.optimize
import shapely.geometry
import shapely.ops

import mtmr
from mtmr.verify import all_hold

RADIUS = 0.5
# SLSQP aims at every inequality with this much slack (metres), as mtmr's
# solve_margin does, so that answers a hair off still pass the re-check.
SLSQP_MARGIN = 1e-3
SLSQP_MAXITER = 500


# ------------------------------------------------------------ the scenarios

def make_scenario(n, seed):
    """The scenario dict of `n` robots (see the module docstring)."""
    rng = np.random.default_rng(seed)
    side = 25.0 * math.sqrt(n) + 50.0
    groups, single = divmod(n, 3)
    anchors, targets, tasks, robots = [], [], [], []

    def free_point(margin):
        return rng.uniform(margin, side - margin, size=2)

    for g in range(groups + single):
        t = free_point(20.0)
        targets.append({"id": f"t{g}", "position": [round(float(t[0]), 3), round(float(t[1]), 3)]})
        anchors.append(t)
        if g < groups:
            angle = rng.uniform(0, 2 * math.pi)
            at = t + 8.0 * np.array([math.cos(angle), math.sin(angle)])
            anchors.append(at)
            ids = [f"v{3 * g + k}" for k in range(3)]
            for rid in ids:
                robots.append((rid, at))
            tasks.append({"id": f"m{g}", "type": "monitor", "robot": ids[0], "target": f"t{g}",
                          "range": 12.0, "line_of_sight": False})
            tasks.append({"id": f"c{g}", "type": "centroid", "robots": ids,
                          "at": [round(float(at[0]), 3), round(float(at[1]), 3)], "tolerance": 1.0})
            tasks.append({"id": f"r{g}", "type": "relay", "robot": ids[2], "between": ids[:2],
                          "range": 20.0, "line_of_sight": False})
        else:
            rid = f"v{3 * groups + g - groups}"
            robots.append((rid, t))
            tasks.append({"id": f"m{g}", "type": "monitor", "robot": rid, "target": f"t{g}",
                          "range": 10.0, "line_of_sight": False})
    obstacles = []
    while len(obstacles) < max(1, n // 10):
        c = free_point(10.0)
        w, h = rng.uniform(6, 15, size=2)
        box = shapely.geometry.box(c[0] - w / 2, c[1] - h / 2, c[0] + w / 2, c[1] + h / 2)
        if any(box.distance(shapely.geometry.Point(a)) < 14.0 for a in anchors):
            continue
        if any(box.distance(shapely.geometry.Polygon(o["polygon"])) < 2.0 for o in obstacles):
            continue
        obstacles.append({"id": f"o{len(obstacles)}", "polygon": [
            [round(x, 3), round(y, 3)] for x, y in list(box.exterior.coords)[:-1]]})
    polygons = [shapely.geometry.Polygon(o["polygon"]) for o in obstacles]
    robot_dicts = []
    for rid, near in robots:
        while True:  # a start within 40 m of its task, clear of the obstacles
            s = np.clip(near + rng.uniform(-40, 40, size=2), 1.0, side - 1.0)
            if all(p.distance(shapely.geometry.Point(s)) > 1.0 for p in polygons):
                break
        robot_dicts.append({"id": rid, "start": [round(float(s[0]), 3), round(float(s[1]), 3)],
                            "radius": RADIUS})
    return {"workspace": {"min": [0, 0], "max": [side, side]}, "robots": robot_dicts,
            "targets": targets, "obstacles": obstacles, "tasks": tasks}


# ------------------------------------------------------------- scipy SLSQP

class _TimeUp(Exception):
    pass


def solve_slsqp(d, max_seconds=math.inf):
    """Positions from scipy's SLSQP for the scenario dict `d`: (positions, success).

    A run longer than `max_seconds` is stopped (from the iteration callback)
    and returns its last iterate, counted by the re-check like any answer.
    """
    ids = [r["id"] for r in d["robots"]]
    index = {rid: i for i, rid in enumerate(ids)}
    n = len(ids)
    start = np.array([r["start"] for r in d["robots"]], dtype=float)
    radius = np.array([r.get("radius", 0.5) for r in d["robots"]])
    targets = {t["id"]: np.array(t["position"], dtype=float) for t in d["targets"]}
    polygons = [shapely.geometry.Polygon(o["polygon"]) for o in d["obstacles"]]
    ws = d["workspace"]

    # Each smooth constraint: (robot indices, weights for a linear combination,
    # a constant point, bound^2, sign): sign * (bound^2 - |sum w p + c|^2) >= 0.
    quads = []
    for t in d["tasks"]:
        if t["type"] == "monitor":
            quads.append(([index[t["robot"]]], [1.0], -targets[t["target"]],
                          (t["range"] - SLSQP_MARGIN) ** 2))
        elif t["type"] == "centroid":
            k = len(t["robots"])
            quads.append(([index[r] for r in t["robots"]], [1.0 / k] * k,
                          -np.asarray(t["at"], dtype=float), (t["tolerance"] - SLSQP_MARGIN) ** 2))
        elif t["type"] == "relay":
            for end in t["between"]:
                quads.append(([index[t["robot"]], index[end]], [1.0, -1.0], np.zeros(2),
                              (t["range"] - SLSQP_MARGIN) ** 2))
    pairs = np.array(list(itertools.combinations(range(n), 2)), dtype=int).reshape(-1, 2)
    pair_bound = (radius[pairs[:, 0]] + radius[pairs[:, 1]] + SLSQP_MARGIN) ** 2
    m_quad, m_pair, m_obs = len(quads), len(pairs), n * len(polygons)
    scale = 1.0 / (n * max(ws["max"][0] - ws["min"][0], 1.0) ** 2)

    def objective(x):
        p = x.reshape(n, 2)
        return scale * float(np.sum((p - start) ** 2))

    def objective_jac(x):
        return scale * 2.0 * (x.reshape(n, 2) - start).ravel()

    def constraints(x):
        p = x.reshape(n, 2)
        out = np.empty(m_quad + m_pair + m_obs)
        for i, (robots, weights, c, bound) in enumerate(quads):
            v = sum(w * p[r] for r, w in zip(robots, weights)) + c
            out[i] = bound - v @ v
        diff = p[pairs[:, 0]] - p[pairs[:, 1]]
        out[m_quad:m_quad + m_pair] = np.einsum("ij,ij->i", diff, diff) - pair_bound
        k = m_quad + m_pair
        for i in range(n):
            point = shapely.geometry.Point(p[i])
            for poly in polygons:
                dist = poly.exterior.distance(point)
                out[k] = (-dist if poly.contains(point) else dist) - radius[i] - SLSQP_MARGIN
                k += 1
        return out

    def constraints_jac(x):
        p = x.reshape(n, 2)
        jac = np.zeros((m_quad + m_pair + m_obs, 2 * n))
        for i, (robots, weights, c, bound) in enumerate(quads):
            v = sum(w * p[r] for r, w in zip(robots, weights)) + c
            for r, w in zip(robots, weights):
                jac[i, 2 * r:2 * r + 2] += -2.0 * w * v
        diff = p[pairs[:, 0]] - p[pairs[:, 1]]
        rows = np.arange(m_quad, m_quad + m_pair)
        for axis in (0, 1):
            jac[rows, 2 * pairs[:, 0] + axis] = 2.0 * diff[:, axis]
            jac[rows, 2 * pairs[:, 1] + axis] = -2.0 * diff[:, axis]
        k = m_quad + m_pair
        for i in range(n):
            point = shapely.geometry.Point(p[i])
            for poly in polygons:
                q = np.array(shapely.ops.nearest_points(poly.exterior, point)[0].coords[0])
                g = p[i] - q
                length = np.linalg.norm(g)
                if length > 0:
                    g = g / length * (-1.0 if poly.contains(point) else 1.0)
                jac[k, 2 * i:2 * i + 2] = g
                k += 1
        return jac

    bounds = []
    for i in range(n):
        r = radius[i] + SLSQP_MARGIN
        bounds += [(ws["min"][0] + r, ws["max"][0] - r), (ws["min"][1] + r, ws["max"][1] - r)]
    deadline = time.perf_counter() + max_seconds
    last = [start.ravel()]

    def callback(x):
        last[0] = np.array(x)
        if time.perf_counter() > deadline:
            raise _TimeUp

    try:
        result = scipy.optimize.minimize(
            objective, start.ravel(), jac=objective_jac, method="SLSQP", bounds=bounds,
            constraints=[{"type": "ineq", "fun": constraints, "jac": constraints_jac}],
            options={"maxiter": SLSQP_MAXITER, "ftol": 1e-9}, callback=callback)
        x, success = result.x, bool(result.success)
    except _TimeUp:
        x, success = last[0], False
    p = x.reshape(n, 2)
    return {rid: p[i] for i, rid in enumerate(ids)}, success


# ------------------------------------------------------------------- the run

def run(sizes, instances, seed, scipy_max_seconds):
    rows = []
    for n, count in zip(sizes, instances):
        row = {"robots": n, "instances": count, "mtmr_ok": 0, "scipy_ok": 0,
               "scipy_reported_success": 0, "mtmr_seconds": 0.0, "scipy_seconds": 0.0}
        for i in range(count):
            d = make_scenario(n, seed * 100003 + 1000 * n + i)
            s = mtmr.Scenario.from_dict(d)
            t0 = time.perf_counter()
            r = mtmr.realize(s)
            t1 = time.perf_counter()
            positions, reported = solve_slsqp(d, scipy_max_seconds)
            t2 = time.perf_counter()
            row["mtmr_seconds"] += t1 - t0
            row["scipy_seconds"] += t2 - t1
            row["mtmr_ok"] += all_hold(d, r.positions)
            row["scipy_ok"] += all_hold(d, positions)
            row["scipy_reported_success"] += reported
            print(f"  n={n} #{i}: mtmr {r.status} {t1 - t0:.3f} s, scipy "
                  f"{'ok' if all_hold(d, positions) else 'fails'} {t2 - t1:.3f} s",
                  file=sys.stderr)
        rows.append(row)
    return rows


# ------------------------------------------------- planted-feasible mode

def solve_slsqp_planted(d, rng, max_starts=3, max_seconds=math.inf):
    """SLSQP on a planted scenario dict: (positions, starts used)."""
    from mtmr.verify import _sight_margin
    ids = [r["id"] for r in d["robots"]]
    index = {rid: i for i, rid in enumerate(ids)}
    n = len(ids)
    start = np.array([r["start"] for r in d["robots"]], dtype=float)
    radius = np.array([r.get("radius", 0.5) for r in d["robots"]])
    fixed = {t["id"]: np.array(t["position"], dtype=float) for t in d.get("targets", [])}
    polygons = [shapely.geometry.Polygon(o["polygon"]) for o in d.get("obstacles", [])]
    ws = d["workspace"]
    # Quadratic rows: bound^2 - |sum w p + c|^2 >= 0.
    quads, sights = [], []  # sights: (robot, other robot or -1, fixed point)
    for t in d["tasks"]:
        if t["type"] == "monitor":
            quads.append(([index[t["robot"]]], [1.0], -fixed[t["target"]],
                          (t["range"] - SLSQP_MARGIN) ** 2))
            if t.get("line_of_sight", True) and polygons:
                sights.append((index[t["robot"]], -1, fixed[t["target"]]))
        elif t["type"] == "centroid":
            k = len(t["robots"])
            quads.append(([index[r] for r in t["robots"]], [1.0 / k] * k,
                          -np.asarray(t["at"], dtype=float), (t["tolerance"] - SLSQP_MARGIN) ** 2))
        elif t["type"] == "relay":
            for end in t["between"]:
                if end in index:
                    quads.append(([index[t["robot"]], index[end]], [1.0, -1.0], np.zeros(2),
                                  (t["range"] - SLSQP_MARGIN) ** 2))
                    other, point = index[end], None
                else:
                    quads.append(([index[t["robot"]]], [1.0], -fixed[end],
                                  (t["range"] - SLSQP_MARGIN) ** 2))
                    other, point = -1, fixed[end]
                if t.get("line_of_sight", True) and polygons:
                    sights.append((index[t["robot"]], other, point))
    pairs = np.array(list(itertools.combinations(range(n), 2)), dtype=int).reshape(-1, 2)
    pair_bound = (radius[pairs[:, 0]] + radius[pairs[:, 1]] + SLSQP_MARGIN) ** 2
    m_quad, m_pair, m_obs, m_sight = len(quads), len(pairs), n * len(polygons), len(sights)
    h = 1e-6

    def clearance(i, q):
        point = shapely.geometry.Point(q)
        out = []
        for poly in polygons:
            gap = poly.exterior.distance(point)
            out.append((-gap if poly.contains(point) else gap) - radius[i] - SLSQP_MARGIN)
        return out

    def sight(row, p):
        i, j, point = sights[row]
        return _sight_margin(p[i], p[j] if j >= 0 else point, polygons) - SLSQP_MARGIN

    def constraints(x):
        p = x.reshape(n, 2)
        out = np.empty(m_quad + m_pair + m_obs + m_sight)
        for k, (robots, weights, c, bound) in enumerate(quads):
            v = sum(w * p[r] for r, w in zip(robots, weights)) + c
            out[k] = bound - v @ v
        diff = p[pairs[:, 0]] - p[pairs[:, 1]]
        out[m_quad:m_quad + m_pair] = np.einsum("ij,ij->i", diff, diff) - pair_bound
        k = m_quad + m_pair
        for i in range(n):
            out[k:k + len(polygons)] = clearance(i, p[i])
            k += len(polygons)
        for row in range(m_sight):
            out[k + row] = sight(row, p)
        return out

    def constraints_jac(x):
        p = x.reshape(n, 2)
        jac = np.zeros((m_quad + m_pair + m_obs + m_sight, 2 * n))
        for k, (robots, weights, c, bound) in enumerate(quads):
            v = sum(w * p[r] for r, w in zip(robots, weights)) + c
            for r, w in zip(robots, weights):
                jac[k, 2 * r:2 * r + 2] += -2.0 * w * v
        diff = p[pairs[:, 0]] - p[pairs[:, 1]]
        rows = np.arange(m_quad, m_quad + m_pair)
        for axis in (0, 1):
            jac[rows, 2 * pairs[:, 0] + axis] = 2.0 * diff[:, axis]
            jac[rows, 2 * pairs[:, 1] + axis] = -2.0 * diff[:, axis]
        k = m_quad + m_pair
        for i in range(n):
            for axis in (0, 1):
                e = np.zeros(2)
                e[axis] = h
                jac[k:k + len(polygons), 2 * i + axis] = (
                    np.array(clearance(i, p[i] + e)) - np.array(clearance(i, p[i] - e))) / (2 * h)
            k += len(polygons)
        for row, (i, j, _) in enumerate(sights):
            for robot in ([i, j] if j >= 0 else [i]):
                for axis in (0, 1):
                    q = p.copy()
                    q[robot, axis] += h
                    plus = sight(row, q)
                    q[robot, axis] -= 2 * h
                    jac[k + row, 2 * robot + axis] = (plus - sight(row, q)) / (2 * h)
        return jac

    bounds = []
    for i in range(n):
        r = radius[i] + SLSQP_MARGIN
        bounds += [(ws["min"][0] + r, ws["max"][0] - r), (ws["min"][1] + r, ws["max"][1] - r)]
    lo = np.array([b[0] for b in bounds])
    hi = np.array([b[1] for b in bounds])
    x = start.ravel()
    for attempt in range(max_starts):
        x0 = start.ravel() if attempt == 0 else np.clip(
            start.ravel() + rng.uniform(-2.0, 2.0, size=2 * n), lo, hi)
        result = scipy.optimize.minimize(
            lambda v: 0.0, x0, jac=lambda v: np.zeros_like(v), method="SLSQP", bounds=bounds,
            constraints=[{"type": "ineq", "fun": constraints, "jac": constraints_jac}],
            options={"maxiter": SLSQP_MAXITER, "ftol": 1e-9})
        x = result.x
        positions = {rid: x.reshape(n, 2)[i] for i, rid in enumerate(ids)}
        if all_hold(d, positions):
            return positions, attempt + 1
    return {rid: x.reshape(n, 2)[i] for i, rid in enumerate(ids)}, max_starts


def run_planted(directory, limit):
    import glob
    files = sorted(glob.glob(f"{directory}/planted_*.yaml"))[:limit or None]
    bands = [(4, 10), (11, 20), (21, 30), (31, 45), (46, 60), (61, 100)]
    rows = {b: {"n": 0, "mtmr_ok": 0, "scipy_ok": 0, "mtmr_s": [], "scipy_s": []} for b in bands}
    rng = np.random.default_rng(1)
    for path in files:
        s = mtmr.load_scenario(path)
        d = s.to_dict()
        n = len(d["robots"])
        band = next(b for b in bands if b[0] <= n <= b[1])
        t0 = time.perf_counter()
        r = mtmr.realize(s)
        t1 = time.perf_counter()
        positions, starts = solve_slsqp_planted(d, rng)
        t2 = time.perf_counter()
        row = rows[band]
        row["n"] += 1
        mtmr_ok, scipy_ok = all_hold(d, r.positions), all_hold(d, positions)
        row["mtmr_ok"] += mtmr_ok
        row["scipy_ok"] += scipy_ok
        row["mtmr_s"].append(t1 - t0)
        row["scipy_s"].append(t2 - t1)
        print(f"  {path}: {n} robots, mtmr {r.status} {t1 - t0:.3f} s, SLSQP "
              f"{'ok' if scipy_ok else 'fails'} ({starts} starts) {t2 - t1:.3f} s", file=sys.stderr)
    lines = ["| robots | scenarios | mtmr realized (verify) | SLSQP solved (verify) | "
             "mtmr median s | SLSQP median s | SLSQP / mtmr (medians) |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    total = {"n": 0, "mtmr_ok": 0, "scipy_ok": 0}
    for (lo, hi), row in rows.items():
        if not row["n"]:
            continue
        for k in total:
            total[k] += row[k]
        mm, sm = float(np.median(row["mtmr_s"])), float(np.median(row["scipy_s"]))
        lines.append(f"| {lo}-{hi} | {row['n']} | {row['mtmr_ok']} | {row['scipy_ok']} | "
                     f"{mm:.4f} | {sm:.4f} | {sm / mm:.1f}x |")
    lines.append(f"| all | {total['n']} | {total['mtmr_ok']} | {total['scipy_ok']} | | | |")
    return "\n".join(lines)


def markdown(rows):
    lines = ["| robots | instances | mtmr success | SLSQP success | mtmr s (mean) | "
             "SLSQP s (mean) | time ratio SLSQP/mtmr |",
             "|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        k = r["instances"]
        lines.append(f"| {r['robots']} | {k} | {r['mtmr_ok']}/{k} | {r['scipy_ok']}/{k} | "
                     f"{r['mtmr_seconds'] / k:.4f} | {r['scipy_seconds'] / k:.3f} | "
                     f"{r['scipy_seconds'] / r['mtmr_seconds']:.0f}x |")
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description="mtmr.realize() against scipy SLSQP")
    p.add_argument("--sizes", default="10,50,200", help="robot counts (default 10,50,200)")
    p.add_argument("--instances", default="10,5,2",
                   help="scenarios per size (default 10,5,2)")
    p.add_argument("--seed", type=int, default=1, help="seed of the scenarios (default 1)")
    p.add_argument("--scipy-max-seconds", type=float, default=600.0,
                   help="stop an SLSQP run after this long (default 600; its last iterate "
                        "is re-checked like any answer)")
    p.add_argument("--json", action="store_true", help="print the rows as JSON too")
    p.add_argument("--planted", metavar="DIR",
                   help="compare on DIR/planted_*.yaml (build/benchmarks/realize_planted "
                        "--write DIR) instead")
    p.add_argument("--limit", type=int, default=0,
                   help="with --planted: only the first N scenarios (default all)")
    args = p.parse_args(argv)
    if args.planted:
        print(run_planted(args.planted, args.limit))
        return 0
    sizes = [int(v) for v in args.sizes.split(",")]
    instances = [int(v) for v in args.instances.split(",")]
    if len(sizes) != len(instances) or min(sizes) < 1 or min(instances) < 1:
        p.error("--sizes and --instances need as many positive counts")
    rows = run(sizes, instances, args.seed, args.scipy_max_seconds)
    print(markdown(rows))
    if args.json:
        print(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
