"""realize(): the CLI's positions and reports; realized answers re-check."""
import ast
import inspect
import math
import pathlib

import hypothesis
import hypothesis.strategies as st
import numpy as np
import pytest

import mtmr
from mtmr import _mtmr
from mtmr.verify import all_hold, verify
from conftest import PLAIN_SCENARIOS, SOURCE_DIR, cli_json, run_cli


# v1 and v2 watch targets on either side of a wall across the workspace and
# v3 must see both: no positions exist; each robot alone has room, but the
# wall keeps v1 and v2 apart (certificate sight_separation).
THREE_ACROSS_A_WALL = {
    "workspace": {"min": [0, 0], "max": [20, 20]},
    "robots": [{"id": "v1", "start": [2, 10], "radius": 0.3},
               {"id": "v2", "start": [18, 10], "radius": 0.3},
               {"id": "v3", "start": [10, 3], "radius": 0.3}],
    "targets": [{"id": "a", "position": [3, 10]}, {"id": "b", "position": [17, 10]}],
    "obstacles": [{"id": "wall", "polygon": [[9, -1], [11, -1], [11, 21], [9, 21]]}],
    "tasks": [{"type": "monitor", "robot": "v1", "target": "a", "range": 2},
              {"type": "monitor", "robot": "v2", "target": "b", "range": 2},
              {"type": "relay", "robot": "v3", "between": ["v1", "v2"], "range": 40}]}

# Eight robots 1 m wide within 1.05 m of one target: they do not fit (8
# points in a disk of radius R are at most 2 sin(pi / 7) R apart), but no
# certificate of ours shows it (the tabulated bound stops at 7, the area
# bound leaves room).
EIGHT_IN_A_DISK = {
    "workspace": {"min": [0, 0], "max": [20, 20]},
    "robots": [{"id": f"v{i + 1}", "start": [2 + 2 * i, 2], "radius": 0.5} for i in range(8)],
    "targets": [{"id": "t", "position": [10, 10]}],
    "tasks": [{"type": "monitor", "robot": f"v{i + 1}", "target": "t", "range": 1.05,
               "line_of_sight": False} for i in range(8)]}


def cli_like(r):
    """Realization -> the fields of `mtmr realize --json`."""
    d = r.to_dict()
    return {
        "status": d["status"], "realized": d["realized"], "reason": d["reason"],
        "certificate": d["certificate"],
        "certificate_constraints": d["certificate_constraints"], "positions": d["positions"],
        "constraints": [{"task": c["task"], "kind": c["kind"], "satisfied": c["satisfied"],
                         "margin": c["margin"], "detail": c["detail"]} for c in d["constraints"]],
        "violated": d["violated"],
        "symbolic": {"verdict": d["symbolic"], "cross_check": d["cross_check"],
                     "detail": d["cross_check_detail"]},
        "summary": {k: d["summary"][k] for k in
                    ("starts_tried", "solves", "iterations", "final_cost", "linear_solver",
                     "starts_by_origin", "stopped_by")},
    }


def from_cli(doc):
    doc = dict(doc)
    doc["symbolic"] = {k: v for k, v in doc["symbolic"].items() if k != "compatible"}
    return doc


@pytest.mark.parametrize("path", PLAIN_SCENARIOS, ids=lambda p: p.name)
def test_realize_gives_the_cli_positions_and_reports(path):
    status, _, err = run_cli("realize", path, "--json")
    if status == 2:   # fig1.yaml gives no positions: the same error both ways
        with pytest.raises(mtmr.ScenarioError) as info:
            mtmr.realize(mtmr.load_scenario(path))
        assert str(info.value) == err.strip() and info.value.line > 0
        return
    r = mtmr.realize(mtmr.load_scenario(path))
    assert cli_like(r) == from_cli(cli_json("realize", path, "--json"))
    for p in r.positions.values():
        assert isinstance(p, np.ndarray) and p.shape == (2,)


def test_fig1_obstacle_is_realized_and_re_checks_independently():
    s = mtmr.load_scenario(SOURCE_DIR / "data" / "scenarios" / "fig1_obstacle.yaml")
    r = mtmr.realize(s, max_starts=4)
    assert r.realized and r.status == "realized" and bool(r)
    assert r.violated == [] and all(c.satisfied for c in r.constraints)
    assert {c.kind for c in r.constraints} >= {"centroid", "range", "sight", "clearance"}
    assert all_hold(s, r.positions)
    # The independent re-check sees the same margins where both define one.
    ours = {(c.task, c.kind): c.margin for c in verify(s, r.positions) if c.task}
    for c in r.constraints:
        if (c.task, c.kind) in ours and c.kind != "sight":
            assert ours[(c.task, c.kind)] == pytest.approx(c.margin, abs=1e-6)
    assert "realized" in repr(r)


def test_realize_defaults_are_the_cpp_defaults_in_code_and_stubs():
    defaults = _mtmr._realize_option_defaults()
    signature = inspect.signature(mtmr.realize)
    for name, value in defaults.items():
        assert signature.parameters[name].default == value, name
        assert signature.parameters[name].kind == inspect.Parameter.KEYWORD_ONLY
    stub = ast.parse((pathlib.Path(mtmr.__file__).parent / "__init__.pyi").read_text())
    function = next(n for n in stub.body if isinstance(n, ast.FunctionDef) and n.name == "realize")
    stub_defaults = {a.arg: ast.literal_eval(d) for a, d in
                     zip(function.args.kwonlyargs, function.args.kw_defaults) if d is not None}
    assert {k: stub_defaults[k] for k in defaults} == defaults


def test_realize_rejects_out_of_range_options():
    s = mtmr.load_scenario(SOURCE_DIR / "data" / "scenarios" / "fig1.yaml")
    with pytest.raises(ValueError, match="max_starts"):
        mtmr.realize(s, max_starts=-1)
    with pytest.raises(ValueError, match="time_limit"):
        mtmr.realize(s, time_limit=-1.0)
    with pytest.raises(ValueError):
        mtmr.realize(s, movement_weight=-1.0)
    with pytest.raises(TypeError):
        mtmr.realize(s, max_start=3)


def test_side_rounds_and_solve_when_proven_reach_the_cpp_options():
    # Two targets 100 m apart for one robot: a cheap proof before the search.
    s = mtmr.Scenario.from_dict({
        "robots": [{"id": "v1", "start": [0, 0]}],
        "targets": [{"id": "a", "position": [0, 0]}, {"id": "b", "position": [100, 0]}],
        "tasks": [{"type": "monitor", "robot": "v1", "target": "a", "range": 1},
                  {"type": "monitor", "robot": "v1", "target": "b", "range": 1}]})
    solved = mtmr.realize(s)                           # default: solve once anyway
    at_once = mtmr.realize(s, solve_when_proven=False)  # the proof, no solve
    assert solved.status == at_once.status == "proven_infeasible"
    assert solved.summary["solves"] >= 1 and at_once.summary["solves"] == 0
    assert at_once.summary["starts_tried"] == 0
    # Without a solve the positions are the initial guesses (the start).
    assert tuple(at_once.positions["v1"]) == (0.0, 0.0)
    # max_side_rounds: range-checked like the C++ field; 0 (no sides) still
    # realizes the paper's Fig. 1 setting with its wall.
    with pytest.raises(ValueError, match="max_side_rounds"):
        mtmr.realize(s, max_side_rounds=-1)
    fig1 = mtmr.load_scenario(SOURCE_DIR / "data" / "scenarios" / "fig1_obstacle.yaml")
    no_sides = mtmr.realize(fig1, max_side_rounds=0)
    assert no_sides.realized and all_hold(fig1, no_sides.positions)


def test_realize_needs_positions_and_says_so_as_a_scenario_error():
    s = mtmr.Scenario.from_yaml(
        "robots: [v1]\ntargets: [t1]\ntasks:\n  - {type: monitor, robot: v1, target: t1, range: 5}\n",
        "nopos.yaml")
    with pytest.raises(mtmr.ScenarioError) as info:
        mtmr.realize(s)
    assert info.value.file == "nopos.yaml" and "t1" in str(info.value)


def test_warm_start_from_the_last_positions_stays_realized_and_close():
    s = mtmr.load_scenario(SOURCE_DIR / "data" / "scenarios" / "fig1_obstacle.yaml")
    first = mtmr.realize(s)
    moved = s.moved(targets={"t1": (152.0, 101.0)}, robots=first.positions)
    second = mtmr.realize(moved, initial_positions=first.positions)
    assert second.realized and all_hold(moved, second.positions)
    assert max(np.linalg.norm(second.positions[k] - first.positions[k]) for k in first.positions) < 10
    assert mtmr.realize(moved, initial_positions=first.positions).to_dict() == second.to_dict()


def test_warm_start_options_and_time_budget_reach_the_cpp_options():
    # A robot behind a wall whose guess on the far side already watches its
    # target: held, it is returned as it is (no iteration); not held, the
    # movement phase pulls it toward the start behind the wall.
    s = mtmr.Scenario.from_dict({
        "robots": [{"id": "v1", "start": [0, 0]}],
        "targets": [{"id": "t1", "position": [20, 0]}],
        "obstacles": [{"id": "wall", "polygon": [[8, -30], [10, -30], [10, 30], [8, 30]]}],
        "tasks": [{"type": "monitor", "robot": "v1", "target": "t1", "range": 5}]})
    held = mtmr.realize(s, initial_positions={"v1": (17, 2)}, movement_weight=1.0)
    assert held.realized and tuple(held.positions["v1"]) == (17.0, 2.0)
    assert held.summary["warm_start"] == "accepted as is" and held.summary["iterations"] == 0
    free = mtmr.realize(s, initial_positions={"v1": (17, 2)}, movement_weight=1.0,
                        hold_warm_start=False)
    assert free.realized and free.summary["warm_start"] == "" and free.summary["iterations"] > 0
    assert np.linalg.norm(free.positions["v1"]) < np.linalg.norm((17, 2)) - 1.0
    # No positions exist and no certificate shows it: the search goes on
    # until time_limit, or max_starts, and says what it tried.
    room = mtmr.Scenario.from_dict(EIGHT_IN_A_DISK)
    timed = mtmr.realize(room, time_limit=0.5, symbolic_cross_check=False)
    assert timed.status == "not_found" and timed.summary["stopped_by"] == "time_limit"
    assert timed.summary["starts_tried"] > 4 and "random" in timed.summary["starts_by_origin"]
    counted = mtmr.realize(room, max_starts=5, time_limit=1e9, symbolic_cross_check=False)
    assert counted.summary["starts_tried"] == 5 and counted.summary["stopped_by"] == "max_starts"
    assert "after 5 starts" in counted.reason
    assert mtmr.realize(room, max_starts=5, time_limit=1e9, symbolic_cross_check=False) == counted


def test_infeasible_setting_is_reported_not_raised():
    s = mtmr.Scenario.from_dict({
        "robots": [{"id": "v1", "start": [0, 0]}],
        "targets": [{"id": "a", "position": [0, 0]}, {"id": "b", "position": [100, 0]}],
        "tasks": [{"type": "monitor", "robot": "v1", "target": "a", "range": 1},
                  {"type": "monitor", "robot": "v1", "target": "b", "range": 1}]})
    r = mtmr.realize(s)
    assert not r.realized and r.status == "proven_infeasible" and r.reason
    assert r.certificate == "disjoint_range_disks" and r.violated


def test_robot_wider_than_the_only_room_that_sees_its_target_has_an_empty_region():
    # The only places that see t1 are in a 2 m room; the robot is 3 m wide.
    s = mtmr.Scenario.from_dict({
        "robots": [{"id": "v1", "start": [-5, 10], "radius": 1.5}],
        "targets": [{"id": "t1", "position": [10, 10]}],
        "obstacles": [{"id": "house", "polygon": [[0, 0], [20, 0], [20, 20], [0, 20]],
                       "holes": [[[9, 9], [11, 9], [11, 11], [9, 11]]]}],
        "tasks": [{"id": "m1", "type": "monitor", "robot": "v1", "target": "t1", "range": 30}]})
    r = mtmr.realize(s)
    assert r.status == "proven_infeasible" and r.certificate == "empty_region"
    assert r.certificate_constraints == ["m1/range", "m1/sight", "v1/clearance"]
    assert r.cross_check == "environment_blocks"
    assert r.to_dict()["certificate_constraints"] == r.certificate_constraints


def test_relay_across_a_spanning_wall_is_proven_by_sight_separation():
    r = mtmr.realize(mtmr.Scenario.from_dict(THREE_ACROSS_A_WALL))
    assert r.status == "proven_infeasible" and r.certificate == "sight_separation"
    assert any(c.endswith("/relay_sight") for c in r.certificate_constraints)
    assert r.cross_check == "environment_blocks"


def test_failed_search_is_not_found_without_a_certificate():
    s = mtmr.Scenario.from_dict(EIGHT_IN_A_DISK)
    r = mtmr.realize(s)
    assert r.status == "not_found" and r.certificate == "" and not r.realized
    assert r.certificate_constraints == []
    assert r.cross_check == "compatible_not_realized" and "no proof" in r.cross_check_detail


# A small random world: groups of three robots, each holding a centroid near
# a target that one of them monitors.
@st.composite
def worlds(draw):
    groups = draw(st.integers(1, 3))
    robots, targets, tasks = [], [], []
    for g in range(groups):
        tx, ty = draw(st.integers(20, 80)), draw(st.integers(20, 80))
        targets.append({"id": f"t{g}", "position": [tx, ty]})
        ids = [f"v{3 * g + k}" for k in range(3)]
        for k, rid in enumerate(ids):
            robots.append({"id": rid, "start": [draw(st.integers(0, 100)), draw(st.integers(0, 100))]})
        tasks.append({"id": f"c{g}", "type": "centroid", "robots": ids,
                      "at": [tx + draw(st.integers(-5, 5)), ty + draw(st.integers(-5, 5))],
                      "tolerance": 1.0})
        tasks.append({"id": f"m{g}", "type": "monitor", "robot": ids[0], "target": f"t{g}",
                      "range": draw(st.sampled_from([5.0, 10.0, 20.0])), "line_of_sight": False})
    return {"workspace": {"min": [0, 0], "max": [100, 100]}, "robots": robots,
            "targets": targets, "tasks": tasks}


@hypothesis.given(world=worlds())
@hypothesis.settings(max_examples=25)
def test_a_realized_answer_re_checks_and_matches_the_cli(tmp_path_factory, world):
    s = mtmr.Scenario.from_dict(world)
    r = mtmr.realize(s)
    if r.realized:
        assert all_hold(s, r.positions), [c for c in verify(s, r.positions) if not c.satisfied]
    path = tmp_path_factory.mktemp("w") / "world.yaml"
    path.write_text(s.to_yaml())
    assert cli_like(mtmr.realize(mtmr.load_scenario(path))) == from_cli(
        cli_json("realize", path, "--json"))
    assert mtmr.check(mtmr.load_scenario(path)).to_dict() == cli_json("check", path, "--json")
