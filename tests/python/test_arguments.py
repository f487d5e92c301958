"""Arguments are checked at the Python boundary: TypeError for a wrong type,
ValueError for a bad value, each naming the function and the parameter, and
never a pybind11 cast error or a private name.  Positions come in robot_ids
order, and as an (N, 2) array."""
import numpy as np
import pytest

import mtmr
from conftest import SOURCE_DIR

FIG1 = SOURCE_DIR / "data" / "scenarios" / "fig1_obstacle.yaml"


def many_robots():
    """v1..v12 (string order v1, v10, v11, v12, v2, ...), each with a target."""
    n = 12
    return mtmr.Scenario.from_dict({
        "robots": [{"id": f"v{i}", "start": [10.0 * i, 0.0]} for i in range(1, n + 1)],
        "targets": [{"id": f"t{i}", "position": [10.0 * i, 5.0]} for i in range(1, n + 1)],
        "tasks": [{"type": "monitor", "robot": f"v{i}", "target": f"t{i}", "range": 2.0,
                   "line_of_sight": False} for i in range(1, n + 1)]})


def test_positions_follow_robot_ids_and_array_is_aligned():
    s = many_robots()
    r = mtmr.realize(s)
    assert r.realized
    assert list(r.positions) == s.robot_ids == r.robot_ids
    a = r.array()
    assert a.shape == (12, 2) and a.dtype == np.float64
    for i, rid in enumerate(s.robot_ids):
        assert np.array_equal(a[i], r.positions[rid])
        # Each robot near its own target (x = 10 i): rows are not misordered.
        assert abs(a[i][0] - 10.0 * (i + 1)) <= 2.0 + 1e-6
    assert np.array_equal(np.vstack(list(r.positions.values())), a)
    a[0] = (1e6, 1e6)                 # a copy: the Realization is unchanged
    assert r.positions["v1"][0] != 1e6
    with pytest.raises(ValueError):   # the rows are read-only
        r.positions["v1"][0] = 0.0
    assert list(r.to_dict()["positions"]) == s.robot_ids


def test_initial_positions_and_moved_take_a_mapping_or_an_n_by_2_array():
    s = many_robots()
    first = mtmr.realize(s)
    by_array = mtmr.realize(s, initial_positions=first.array())
    by_map = mtmr.realize(s, initial_positions=first.positions)
    by_list = mtmr.realize(s, initial_positions=first.array().tolist())
    by_realization = mtmr.realize(s, initial_positions=first)
    assert by_array == by_map == by_list == by_realization
    moved = s.moved(robots=first.array(), targets=np.zeros((12, 2)))
    assert moved.robot_starts["v10"] == tuple(first.positions["v10"])
    assert moved.target_positions["t3"] == (0.0, 0.0)
    assert s.moved(robots={"v2": np.array([1, 2])}).robot_starts["v2"] == (1.0, 2.0)


BAD_POSITIONS = [
    # (value, exception, what the message must say)
    (np.zeros((11, 2)), ValueError, "shape (12, 2)"),
    (np.zeros((12, 3)), ValueError, "shape"),
    ([[1.0, 2.0]] * 11, ValueError, "shape"),
    ({"v1": [1]}, ValueError, "initial_positions['v1']"),
    ({"v1": [1, 2, 3]}, ValueError, "initial_positions['v1']"),
    ({"v99": [1, 2]}, ValueError, "no robot 'v99'"),
    ({"t1": [1, 2]}, ValueError, "no robot 't1'"),
    ({"v1": ["a", "b"]}, TypeError, "initial_positions['v1']"),
    ({"v1": [float("nan"), 0]}, ValueError, "finite"),
    ({1: [0, 0]}, TypeError, "keys"),
    ("v1", TypeError, "initial_positions"),
    (3.5, ValueError, "initial_positions"),
    (np.array([["a", "b"]] * 12), TypeError, "initial_positions"),
]


@pytest.mark.parametrize("value,error,mention", BAD_POSITIONS)
def test_bad_initial_positions_raise_and_name_the_parameter(value, error, mention):
    s = many_robots()
    with pytest.raises(error) as info:
        mtmr.realize(s, initial_positions=value)
    assert type(info.value) is error
    assert "realize()" in str(info.value) and mention in str(info.value)
    assert "initial_positions" in str(info.value)


def test_moved_rejects_bad_positions_by_parameter():
    s = mtmr.load_scenario(FIG1)
    with pytest.raises(ValueError, match=r"moved\(\): targets\['t1'\] must be an \(x, y\) pair"):
        s.moved(targets={"t1": (1, 2, 3)})
    with pytest.raises(ValueError, match=r"targets: no target 't9'"):
        s.moved(targets={"t9": (0, 0)})
    with pytest.raises(ValueError, match=r"robots must be .*\(3, 2\)"):
        s.moved(robots=np.zeros((2, 2)))
    with pytest.raises(TypeError, match=r"robots\['v1'\]"):
        s.moved(robots={"v1": ("x", 0)})


BAD_OPTIONS = [
    # (function, args, kwargs, exception, parameter)
    ("realize", [], {"max_starts": 2.5}, TypeError, "max_starts"),
    ("realize", [], {"max_starts": "4"}, TypeError, "max_starts"),
    ("realize", [], {"movement_weight": "heavy"}, TypeError, "movement_weight"),
    ("realize", [], {"solve_when_proven": 1}, TypeError, "solve_when_proven"),
    ("realize", [], {"num_threads": 2 ** 40}, ValueError, "num_threads"),
    ("realize", [], {"max_starts": -1}, ValueError, "max_starts"),
    ("realize", [], {"time_limit": 0.0}, ValueError, "time_limit"),
    ("realize", [], {"hold_warm_start": 1}, TypeError, "hold_warm_start"),
    ("check", [], {"method": 3}, TypeError, "method"),
    ("check", [], {"max_graph_nodes": 1.5}, TypeError, "max_graph_nodes"),
    ("check", [], {"graph_environment_nodes": "yes"}, TypeError, "graph_environment_nodes"),
    ("check", [], {"graph_deep_rules": "every"}, ValueError, "graph_deep_rules"),
    ("check", [], {"graph_inference_test": None}, TypeError, "graph_inference_test"),
]


@pytest.mark.parametrize("function,args,kwargs,error,parameter", BAD_OPTIONS,
                         ids=[f"{o[0]}-{next(iter(o[2]))}" for o in BAD_OPTIONS])
def test_bad_options_raise_typed_errors_naming_the_parameter(function, args, kwargs, error,
                                                             parameter):
    s = mtmr.load_scenario(FIG1)
    with pytest.raises(error) as info:
        getattr(mtmr, function)(s, *args, **kwargs)
    assert type(info.value) is error and parameter in str(info.value)
    assert "Unable to cast" not in str(info.value) and "_" + function not in str(info.value)


def test_numpy_scalars_are_numbers():
    s = mtmr.load_scenario(FIG1)
    r = mtmr.realize(s, max_starts=np.int64(2), movement_weight=np.float32(1e-3),
                     solve_when_proven=np.bool_(True))
    assert r == mtmr.realize(s, max_starts=2, movement_weight=float(np.float32(1e-3)))


def test_a_path_where_a_scenario_belongs_says_how_to_load_it():
    for call in (lambda: mtmr.realize(str(FIG1)), lambda: mtmr.check(FIG1),
                 lambda: mtmr.IncrementalChecker("x.yaml")):
        with pytest.raises(TypeError) as info:
            call()
        assert "scenario must be a mtmr.Scenario" in str(info.value)
        assert "load_scenario" in str(info.value) and "_realize" not in str(info.value)
    with pytest.raises(TypeError, match=r"load_scenario\(\): path"):
        mtmr.load_scenario(3)
    with pytest.raises(TypeError, match=r"from_yaml\(\): text"):
        mtmr.Scenario.from_yaml(b"robots: [v1]")


def test_assign_and_simulate_check_their_arguments():
    offer = mtmr.monitor_offer("m1", "t1")
    cases = [
        (lambda: mtmr.assign("v1", [offer]), TypeError, "robots"),
        (lambda: mtmr.assign(["v1", 2], [offer]), TypeError, "robots[1]"),
        (lambda: mtmr.assign(["v1"], offer), TypeError, "offers"),
        (lambda: mtmr.assign(["v1"], [dict(offer, range="far")]), TypeError, "offers[0]['range']"),
        (lambda: mtmr.assign(["v1"], [dict(offer, colour=1)]), ValueError, "colour"),
        (lambda: mtmr.assign(["v1"], [{"kind": "monitor"}]), ValueError, "'id'"),
        (lambda: mtmr.assign(["v1"], [offer], max_candidates=1.5), TypeError, "max_candidates"),
        (lambda: mtmr.assign(["v1"], [offer], test="custom", custom_test=5), TypeError,
         "custom_test"),
        (lambda: mtmr.assign(["v1"], [offer], test="custom", custom_test=lambda s: "yes"),
         TypeError, "custom_test must return"),
        (lambda: mtmr.assign({"v1": (0, "x")}, [offer]), TypeError, "robots['v1']"),
        (lambda: mtmr.centroid_offer("c", 2.0), TypeError, "coalition_size"),
        (lambda: mtmr.centroid_offer("c", 2, at=(1, 2, 3)), ValueError, "at"),
        (lambda: mtmr.monitor_offer("m", "t", range="5"), TypeError, "range"),
        (lambda: mtmr.simulate(3), TypeError, "path"),
        (lambda: mtmr.simulate(SOURCE_DIR / "data" / "scenarios" / "convoy.yaml", seconds="5"),
         TypeError, "seconds"),
    ]
    for call, error, mention in cases:
        with pytest.raises(error) as info:
            call()
        assert type(info.value) is error and mention in str(info.value), (mention, info.value)
