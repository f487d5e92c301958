"""mtmr: multi-tasking robots in multi-robot tasks, from Python.

The Python face of the C++ library (README.md, docs/python.md)::

    import mtmr
    s = mtmr.load_scenario("data/scenarios/fig1_obstacle.yaml")
    c = mtmr.check(s, method="exact")       # "exact" | "graph" | "both"
    c.compatible, c.conflicting_tasks, c.witness
    inc = mtmr.IncrementalChecker(s)        # can_add / add / remove
    r = mtmr.realize(s, max_starts=4)       # keyword options = RealizeOptions
    r.realized, r.status, r.positions["v1"] # numpy array, shape (2,)
    r.constraints                           # task, kind, margin, holds, detail

Bad input raises :class:`ScenarioError` (a ``ValueError``) with the command
line's ``FILE:LINE:COL: message``.  The long calls (check, realize, assign,
simulate, the cross-validation cases) release the GIL, so threads run them in
parallel.
"""

import functools as _functools
import json as _json
import typing as _typing

import numpy as _np
import yaml as _yaml

from . import _mtmr
from ._errors import ScenarioError

__all__ = [
    "Scenario", "Task", "ScenarioError", "load_scenario",
    "CheckResult", "check", "IncrementalChecker",
    "ConstraintReport", "Realization", "realize",
    "monitoring_offer", "centroid_offer", "relay_offer", "AssignmentResult", "assign",
    "SimulationResult", "simulate",
]
__version__ = "0.1.0"

Scenario = _mtmr.Scenario
Task = _mtmr.Task


# ---------------------------------------------------------------- scenario

def load_scenario(path) -> Scenario:
    """Loads and validates a scenario file (format: README.md, "Scenario format").

    Raises ScenarioError (with .file, .line, .column) on any bad input, with
    the message ``mtmr check`` prints.
    """
    return Scenario._load(str(path))


def _from_yaml(text: str, file: str = "<string>") -> Scenario:
    """A scenario from YAML text; `file` names it in error messages."""
    return Scenario._parse(text, file)


def _from_dict(data: dict, file: str = "<dict>") -> Scenario:
    """A scenario from a dict of the YAML file's structure.

    The dict is written as JSON (a subset of YAML), one key a line, and
    parsed: error locations are lines of that JSON text.  numpy arrays and
    scalars are accepted as values.
    """
    def plain(value):
        if hasattr(value, "tolist"):  # numpy arrays and scalars
            return value.tolist()
        raise TypeError(f"{type(value).__name__} is not a scenario value")
    return Scenario._parse(_json.dumps(data, indent=1, default=plain), file)


def _to_yaml(self) -> str:
    """The scenario as YAML that from_yaml reads back to an equal setting."""
    return self._to_yaml()


def _to_dict(self) -> dict:
    """The scenario as a dict (the parsed to_yaml()); from_dict reads it back."""
    return _yaml.safe_load(self._to_yaml())


def _moved(self, targets: _typing.Optional[dict] = None,
           robots: _typing.Optional[dict] = None) -> Scenario:
    """A copy with new target positions and/or robot starts, by id.

    Values are (x, y) pairs (tuples, lists or numpy arrays).  Unknown ids
    raise ValueError.  The receding-horizon loop of examples/planner.py uses
    it each step.
    """
    def plain(d):
        return {k: (float(v[0]), float(v[1])) for k, v in (d or {}).items()}
    return self._moved(plain(targets), plain(robots))


def _task(self, task_id: str) -> Task:
    """The task with this id; KeyError when there is none."""
    for t in self.tasks:
        if t.id == task_id:
            return t
    raise KeyError(task_id)


def _scenario_repr(self) -> str:
    return (f"Scenario(file={self.file!r}, robots={self.robot_ids!r}, "
            f"targets={self.target_ids!r}, tasks={[t.id for t in self.tasks]!r})")


Scenario.from_yaml = staticmethod(_from_yaml)
Scenario.from_dict = staticmethod(_from_dict)
Scenario.to_yaml = _to_yaml
Scenario.to_dict = _to_dict
Scenario.moved = _moved
Scenario.task = _task
Scenario.__repr__ = _scenario_repr
Scenario.__doc__ = """A validated scenario: robots, targets, obstacles, workspace and tasks.

Make one with load_scenario(path), Scenario.from_yaml(text) or
Scenario.from_dict({...}).  Read-only properties: file, robot_ids,
target_ids, obstacle_ids, tasks (Task objects), robot_starts and
target_positions (dicts of (x, y)).
"""


def _task_to_dict(self) -> dict:
    """id, type, constraints (instances in the paper's notation), robots."""
    return {"id": self.id, "type": self.type, "constraints": list(self.constraints),
            "robots": list(self.robots)}


Task.to_dict = _task_to_dict


# ------------------------------------------------------------------- check

_CHECK_DEFAULTS = _mtmr._check_option_defaults()


class CheckResult:
    """The symbolic verdict of check(): compatible or not, and why not.

    Attributes:
        compatible: True when the tasks' constraints can all hold together.
        verdict: "compatible", "incompatible" or "limit reached" (graph).
        method: "exact", "graph" or "both".
        conflicting_tasks: ids of the tasks in the witness, in file order.
        witness: the deciding witness, or None when compatible.  Exact: a
            list of {"task", "constraint", "instance", "coefficient"} (a
            minimal dependent set with its rational coefficients).  Graph: a
            dict with the instance derived twice, both footprints and both
            derivation trees.
        exact_witness, graph_witness: each checker's witness (None if absent).
        disagreement: method "both" only: the checkers' verdicts differ.
        exact_verdict, graph_verdict: each checker's verdict (None if not run).
        statistics: {"rows", "graph_nodes", "graph_levels"}.
        report: the command line's human report (verdict, tasks, witness).
    """

    def __init__(self, document: dict, report: str):
        self._document = document
        self.report = report
        self.compatible = bool(document["compatible"])
        self.verdict = document["verdict"]
        self.method = document["method"]
        self.conflicting_tasks = list(document["conflicting_tasks"])
        self.exact_witness = document.get("exact_witness")
        self.graph_witness = document.get("graph_witness")
        self.witness = self.exact_witness if self.exact_witness is not None else self.graph_witness
        self.disagreement = bool(document["disagreement"])
        self.exact_verdict = document.get("exact_verdict")
        self.graph_verdict = document.get("graph_verdict")
        self.statistics = dict(document["statistics"])

    def __bool__(self) -> bool:
        return self.compatible

    def to_dict(self) -> dict:
        """The document `mtmr check --json` prints, as a dict."""
        return _json.loads(_json.dumps(self._document))

    def __repr__(self) -> str:
        return (f"CheckResult(verdict={self.verdict!r}, method={self.method!r}, "
                f"conflicting_tasks={self.conflicting_tasks!r})")


def check(scenario: Scenario, method: str = _CHECK_DEFAULTS["method"], *,
          max_graph_levels: int = _CHECK_DEFAULTS["max_graph_levels"],
          max_graph_nodes: int = _CHECK_DEFAULTS["max_graph_nodes"],
          graph_environment_nodes: bool = _CHECK_DEFAULTS["graph_environment_nodes"],
          graph_inference_test: str = _CHECK_DEFAULTS["graph_inference_test"],
          graph_deep_rules: str = _CHECK_DEFAULTS["graph_deep_rules"]) -> CheckResult:
    """Symbolic compatibility of the scenario's tasks (mtmr::Check).

    method: "exact" (default: exact rank, polynomial), "graph" (the paper's
    multi-level graph) or "both" (any disagreement is in .disagreement).  The
    keyword options are mtmr::CheckOptions' fields with its defaults;
    graph_inference_test is "semantic" or "rule_closure"; graph_deep_rules,
    the nodes the rules of more than 4 premises or 6 variables join, is
    "single_constraint" or "all_nodes".  Releases the GIL.
    """
    document, report = _mtmr._check(scenario, method, max_graph_levels, max_graph_nodes,
                                     graph_environment_nodes, graph_inference_test,
                                     graph_deep_rules)
    return CheckResult(_json.loads(document), report)


class IncrementalChecker:
    """A setting that grows and shrinks one task at a time (mtmr::IncrementalChecker).

    Starts with every robot and target of `scenario` and none of its tasks.
    Tasks are given as Task objects (scenario.tasks[i]) or task ids of the
    scenario.  A task naming entities the scenario lacks raises ValueError::

        inc = mtmr.IncrementalChecker(s)
        if inc.can_add("m1"):
            handle = inc.add("m1")
        inc.remove(handle)
    """

    def __init__(self, scenario: Scenario):
        self._scenario = scenario
        self._impl = _mtmr._IncrementalChecker(scenario)

    def _task(self, task):
        return self._scenario.task(task) if isinstance(task, str) else task

    def can_add(self, task) -> bool:
        """True when the current setting plus `task` is compatible; changes nothing."""
        return self._impl.can_add(self._task(task))

    def add(self, task) -> int:
        """Adds `task` (compatible or not); returns a handle for remove()."""
        return self._impl.add(self._task(task))

    def remove(self, handle: int) -> None:
        """Removes a task added earlier (ValueError for an unknown handle)."""
        self._impl.remove(handle)

    @property
    def compatible(self) -> bool:
        """Whether the current setting is compatible."""
        return self._impl.compatible

    def __len__(self) -> int:
        return len(self._impl)

    def to_dict(self) -> dict:
        """{"tasks": number held, "compatible": bool}."""
        return {"tasks": len(self), "compatible": self.compatible}

    def __repr__(self) -> str:
        return f"IncrementalChecker(tasks={len(self)}, compatible={self.compatible})"


# ----------------------------------------------------------------- realize

_REALIZE_DEFAULTS = _mtmr._realize_option_defaults()


class ConstraintReport(_typing.NamedTuple):
    """One re-checked constraint of a Realization (a named tuple).

    task: the task id ("" for clearance, separation and workspace, which
    every robot has); kind: "range", "sight", "centroid", "relay_range",
    "relay_sight", "value", "clearance", "separation" or "workspace"; margin:
    slack in metres (negative = violated by that much); holds: it holds in
    the exact re-check; detail: a human line such as "v1 to t1: distance 4.2
    <= range 5".
    """
    task: str
    kind: str
    margin: float
    holds: bool
    detail: str

    def to_dict(self) -> dict:
        return dict(self._asdict())


class Realization:
    """Robot positions from realize(), re-checked constraint by constraint.

    Attributes:
        realized: every constraint holds in the exact re-check.
        status: "realized", "not_found" (the search failed; nothing is
            proven) or "proven_infeasible" (a certificate shows that no
            positions exist).
        certificate: the kind of certificate when "proven_infeasible"
            ("disjoint_range_disks", "convex_farkas", ...), else "".
        positions: {robot id: numpy array of shape (2,)} (the best attempt
            when not realized).
        constraints: [ConstraintReport], in task order, then clearance,
            separation and workspace per robot.
        violated: ["m1/range", ...] of the constraints that do not hold.
        reason: the proof (proven_infeasible) or the violated constraints.
        symbolic: the symbolic verdict ("compatible", ...) or None.
        cross_check: how it compares ("compatible_realized", ...).
        cross_check_detail: a sentence on it.
        summary: solver statistics (starts_tried, solves, iterations,
            residual_blocks, separation_pairs, initial_cost, final_cost,
            seconds, linear_solver, termination_message).
    """

    def __init__(self, document: dict, reports):
        self.realized = bool(document["realized"])
        self.status = document["status"]
        self.reason = document["reason"]
        self.certificate = document["certificate"]
        positions = document["positions"]
        # One (n, 2) array; each robot's entry is a row of it, shape (2,).
        rows = _np.array(list(positions.values()), dtype=float).reshape(-1, 2)
        self.positions = dict(zip(positions, rows))
        self._reports = reports  # converted on first use of .constraints
        self.violated = list(document["violated"])
        self.symbolic = document["symbolic"]
        self.cross_check = document["cross_check"]
        self.cross_check_detail = document["cross_check_detail"]
        self.summary = dict(document["summary"])

    def __bool__(self) -> bool:
        return self.realized

    @_functools.cached_property
    def constraints(self):
        """[ConstraintReport] (made on first use)."""
        make = ConstraintReport._make
        return [make(c) for c in self._reports.tuples()]

    def to_dict(self) -> dict:
        """Plain values (positions as [x, y] lists), JSON-serialisable.

        Deterministic: the summary leaves out the wall time ("seconds").
        """
        return {
            "status": self.status, "realized": self.realized, "reason": self.reason,
            "certificate": self.certificate,
            "positions": {k: [float(p[0]), float(p[1])] for k, p in self.positions.items()},
            "constraints": [c.to_dict() for c in self.constraints],
            "violated": list(self.violated), "symbolic": self.symbolic,
            "cross_check": self.cross_check, "cross_check_detail": self.cross_check_detail,
            "summary": {k: v for k, v in self.summary.items() if k != "seconds"},
        }

    def __repr__(self) -> str:
        return (f"Realization(status={self.status!r}, robots={len(self.positions)}, "
                f"constraints={len(self._reports)}, violated={self.violated!r})")


def realize(scenario: Scenario, *,
            initial_positions: _typing.Optional[dict] = None,
            movement_weight: float = _REALIZE_DEFAULTS["movement_weight"],
            feasibility_tolerance: float = _REALIZE_DEFAULTS["feasibility_tolerance"],
            value_tolerance: float = _REALIZE_DEFAULTS["value_tolerance"],
            solve_margin: float = _REALIZE_DEFAULTS["solve_margin"],
            default_centroid_tolerance: float = _REALIZE_DEFAULTS["default_centroid_tolerance"],
            max_starts: int = _REALIZE_DEFAULTS["max_starts"],
            movement_iterations: int = _REALIZE_DEFAULTS["movement_iterations"],
            max_iterations: int = _REALIZE_DEFAULTS["max_iterations"],
            separation_cutoff: float = _REALIZE_DEFAULTS["separation_cutoff"],
            max_pair_rounds: int = _REALIZE_DEFAULTS["max_pair_rounds"],
            max_al_rounds: int = _REALIZE_DEFAULTS["max_al_rounds"],
            max_side_rounds: int = _REALIZE_DEFAULTS["max_side_rounds"],
            dense_robot_limit: int = _REALIZE_DEFAULTS["dense_robot_limit"],
            num_threads: int = _REALIZE_DEFAULTS["num_threads"],
            max_seconds: float = _REALIZE_DEFAULTS["max_seconds"],
            solve_when_proven: bool = _REALIZE_DEFAULTS["solve_when_proven"],
            symbolic_cross_check: bool = _REALIZE_DEFAULTS["symbolic_cross_check"]) -> Realization:
    """Robot positions meeting every task among the obstacles (mtmr::Realize).

    The keyword options are mtmr::RealizeOptions' fields with its defaults
    (include/mtmr/realize.h documents each).  initial_positions ({robot id:
    (x, y)}, e.g. the last Realization's positions) warm-starts the solve.
    An option out of range raises ValueError; input Realize cannot use (a
    target without a position, ...) raises ScenarioError.  A numerical
    failure is not an error: see .status and .violated.  Releases the GIL.
    Deterministic: the same scenario and options give the same result.
    """
    options = dict(
        movement_weight=movement_weight, feasibility_tolerance=feasibility_tolerance,
        value_tolerance=value_tolerance, solve_margin=solve_margin,
        default_centroid_tolerance=default_centroid_tolerance, max_starts=max_starts,
        movement_iterations=movement_iterations, max_iterations=max_iterations,
        separation_cutoff=separation_cutoff, max_pair_rounds=max_pair_rounds,
        max_al_rounds=max_al_rounds, max_side_rounds=max_side_rounds,
        dense_robot_limit=dense_robot_limit, num_threads=num_threads, max_seconds=max_seconds,
        solve_when_proven=solve_when_proven, symbolic_cross_check=symbolic_cross_check)
    if initial_positions:
        options["initial_positions"] = {k: (float(v[0]), float(v[1]))
                                        for k, v in initial_positions.items()}
    return Realization(*_mtmr._realize(scenario, options))


# -------------------------------------------------------------- assignment

def monitoring_offer(id: str, target: str, *, range: _typing.Optional[float] = None,
                     line_of_sight: bool = False) -> dict:
    """An offer {G(t), R(v, t)}: one robot near its own target `target`."""
    return {"id": id, "kind": "monitoring", "coalition_size": 1, "target": target,
            "range": range, "line_of_sight": line_of_sight}


def centroid_offer(id: str, coalition_size: int, *, at=None,
                   tolerance: _typing.Optional[float] = None) -> dict:
    """An offer {C2} or {C3}: a coalition of 2 or 3 robots holds its centroid."""
    return {"id": id, "kind": "centroid", "coalition_size": coalition_size, "at": at,
            "tolerance": tolerance}


def relay_offer(id: str, a: str, b: str, *, range: _typing.Optional[float] = None,
                line_of_sight: bool = False) -> dict:
    """An offer {M(a, b, v)}: one robot v keeps a link between entities a and b.

    Any offer dict may also name its coalition with "robots": [ids]; the rule
    then tries only those robots.
    """
    return {"id": id, "kind": "relay", "coalition_size": 1, "between": [a, b],
            "range": range, "line_of_sight": line_of_sight}


class AssignmentResult:
    """The decisions of assign(), one per offer in offer order.

    Attributes:
        decisions: [{"offer": id, "accepted": bool, "coalition": [robot ids]}].
        assigned: number of accepted offers.
        loads: tasks per robot, {robot id: count}.
        setting_tests: compatibility queries made.
        proven_optimal: rule "optimal": the search finished.
        setting: the Scenario of the accepted tasks.
    """

    def __init__(self, document: dict, robots):
        self.decisions = document["decisions"]
        self.assigned = document["assigned"]
        self.loads = dict(zip(robots, document["loads"]))
        self.setting_tests = document["setting_tests"]
        self.proven_optimal = document["proven_optimal"]
        self.setting = document["setting"]

    def to_dict(self) -> dict:
        return {"decisions": [dict(d) for d in self.decisions], "assigned": self.assigned,
                "loads": dict(self.loads), "setting_tests": self.setting_tests,
                "proven_optimal": self.proven_optimal}

    def __repr__(self) -> str:
        return f"AssignmentResult(assigned={self.assigned} of {len(self.decisions)} offers)"


def assign(robots, offers, *, targets=(), rule: str = "synergy", test: str = "exact",
           preference: str = "least_loaded", max_candidates: int = 0,
           max_optimal_nodes: int = 20000000,
           custom_test: _typing.Optional[_typing.Callable[[Scenario], bool]] = None
           ) -> AssignmentResult:
    """Offers tasks one at a time to a team of robots (mtmr::Assign).

    robots: robot ids.  offers: dicts from monitoring_offer()/centroid_offer()/
    relay_offer(); an offer with "robots": [ids] is tried with those only.
    Monitored targets are added to the team.  rule: "baseline" (single-
    tasking), "synergy" (a robot may take further tasks while the setting
    stays compatible) or "optimal".  test (synergy): "exact", "graph" or
    "custom" (custom_test(setting) -> bool decides, e.g. via realize()).
    preference: "least_loaded" or "lowest_index".  Releases the GIL (and
    takes it back around custom_test).
    """
    robots = list(robots)
    document = _mtmr._assign(robots, list(targets), list(offers), rule, test, preference,
                             max_candidates, max_optimal_nodes, custom_test)
    return AssignmentResult(document, robots)


# -------------------------------------------------------------- simulation

class SimulationResult:
    """A simulation run (mtmr::sim::RunSimulation).

    Attributes:
        ticks: one dict per control tick (the lines of log.jsonl).
        metrics: figures of merit (docs/simulation.md), a dict.
        files: what was written when out_dir was given.
    """

    def __init__(self, document: dict):
        self._lines = list(document["ticks"])
        self.ticks = [_json.loads(line) for line in self._lines]
        self.metrics = dict(document["metrics"])
        self.files = list(document["notes"])

    def log_jsonl(self) -> str:
        """The whole log, one JSON line per tick, as `mtmr simulate` writes it."""
        return "".join(line + "\n" for line in self._lines)

    def to_dict(self) -> dict:
        return {"ticks": self.ticks, "metrics": dict(self.metrics)}

    def __repr__(self) -> str:
        return f"SimulationResult(ticks={len(self.ticks)}, metrics={self.metrics!r})"


def simulate(path, *, seconds: float = 0.0, out_dir: _typing.Optional[str] = None
             ) -> SimulationResult:
    """Runs a simulation file such as data/scenarios/convoy.yaml (`mtmr simulate`).

    seconds <= 0 runs the file's duration.  With out_dir, writes the same
    outputs as the command line there.  Bad input raises ScenarioError.
    Releases the GIL.
    """
    return SimulationResult(_mtmr._simulate(str(path), float(seconds), str(out_dir or "")))
