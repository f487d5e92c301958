"""mtmr: multi-tasking robots in multi-robot tasks, from Python.

The Python face of the C++ library (README.md, docs/python.md)::

    import mtmr
    s = mtmr.load_scenario("data/scenarios/fig1_obstacle.yaml")
    c = mtmr.check(s, method="exact")       # "exact" | "graph" | "both"
    c.compatible, c.conflicting_tasks, c.witness
    inc = mtmr.IncrementalChecker(s)        # can_add / add / remove / explain
    r = mtmr.realize(s, max_starts=4)       # keyword options = RealizeOptions
    r.realized, r.status, r.positions["v1"] # numpy array, shape (2,)
    r.robot_ids, r.array()                  # (N, 2) float array, rows in robot_ids order
    r.constraints                           # task, kind, margin, satisfied, detail

Bad input raises :class:`ScenarioError` (a ``ValueError``) with the command
line's ``FILE:LINE:COL: message``; a wrong argument type raises TypeError
and a bad value ValueError, naming the parameter.  Every value type pickles
(Dask, multiprocessing) and compares by value.  The long calls (check, realize, assign,
simulate, the cross-validation cases) release the GIL, so threads run them in
parallel.
"""

import collections.abc as _abc
import functools as _functools
import json as _json
import numbers as _numbers
import os as _os
import re as _re
import typing as _typing
import warnings as _warnings

import numpy as _np
import yaml as _yaml

from . import _mtmr
from ._errors import ScenarioError

__all__ = [
    "Scenario", "Task", "ScenarioError", "load_scenario",
    "CheckResult", "check", "IncrementalChecker",
    "ConstraintReport", "Realization", "realize",
    "monitor_offer", "monitoring_offer", "centroid_offer", "relay_offer",
    "AssignmentResult", "assign", "SimulationResult", "simulate",
    "AssignmentProblem", "load_assignment_problem", "AssignmentSolution",
]
#: The CMake project version (CMakeLists.txt), the one `mtmr --version` prints.
__version__ = _mtmr.__version__

Scenario = _mtmr.Scenario
Task = _mtmr.Task
Task.__doc__ = """One task of a scenario and its coalition (read-only).

Its fields are read-only properties (id, type, constraints, robots, robot,
target, between, at, range, line_of_sight, tolerance, line).  A value: ==
and hash() compare every field but the line; it pickles.
"""


# ------------------------------------------------------- argument checking
# Every public function checks its arguments here, so that a wrong type is a
# TypeError and a bad value a ValueError, each naming the function and the
# parameter, before any C++ code sees them.

def _deprecated(old: str, new: str, stacklevel: int = 3) -> None:
    _warnings.warn(f"{old} is deprecated, use {new} (the old name goes in the next release)",
                   DeprecationWarning, stacklevel=stacklevel)


def _describe(value) -> str:
    text = repr(value)
    if len(text) > 40:
        text = text[:37] + "..."
    return f"{type(value).__name__} {text}"


def _is_bool(value) -> bool:
    return isinstance(value, (bool, _np.bool_))


def _int_arg(where: str, name: str, value, bits: int = 32) -> int:
    if type(value) is int and -2 ** 31 <= value < 2 ** 31:  # the common case, fast
        return value
    if _is_bool(value) or not isinstance(value, _numbers.Integral):
        raise TypeError(f"{where}: {name} must be an integer, not {_describe(value)}")
    value = int(value)
    if not -2 ** (bits - 1) <= value < 2 ** (bits - 1):
        raise ValueError(f"{where}: {name} = {value} is out of range")
    return value


def _float_arg(where: str, name: str, value) -> float:
    if type(value) is float:  # the common case, fast
        return value
    if _is_bool(value) or not isinstance(value, _numbers.Real):
        raise TypeError(f"{where}: {name} must be a number, not {_describe(value)}")
    return float(value)


def _optional_float_arg(where: str, name: str, value) -> _typing.Optional[float]:
    return None if value is None else _float_arg(where, name, value)


def _bool_arg(where: str, name: str, value) -> bool:
    if value is True or value is False:
        return value
    if not _is_bool(value):
        raise TypeError(f"{where}: {name} must be True or False, not {_describe(value)}")
    return bool(value)


def _str_arg(where: str, name: str, value) -> str:
    if not isinstance(value, str):
        raise TypeError(f"{where}: {name} must be a str, not {_describe(value)}")
    return value


def _path_arg(where: str, name: str, value) -> str:
    if not isinstance(value, (str, _os.PathLike)):
        raise TypeError(f"{where}: {name} must be a path (str or os.PathLike), not {_describe(value)}")
    return _os.fspath(value)


def _choice_arg(where: str, name: str, value, choices, aliases=None) -> str:
    """One of `choices`; an old name in `aliases` ({old: new}) warns and maps."""
    value = _str_arg(where, name, value)
    if aliases and value in aliases:
        _deprecated(f"{name}={value!r}", f"{name}={aliases[value]!r}", stacklevel=4)
        value = aliases[value]
    if value not in choices:
        names = ", ".join(repr(c) for c in choices)
        raise ValueError(f"{where}: {name} must be one of {names}, not {value!r}")
    return value


def _ids_arg(where: str, name: str, value) -> list:
    if isinstance(value, (str, bytes)) or not isinstance(value, _abc.Iterable):
        raise TypeError(f"{where}: {name} must be a sequence of ids (str), not {_describe(value)}")
    ids = list(value)
    for i, item in enumerate(ids):
        if not isinstance(item, str):
            raise TypeError(f"{where}: {name}[{i}] must be an id (str), not {_describe(item)}")
    return ids


def _scenario_arg(where: str, value) -> Scenario:
    if not isinstance(value, Scenario):
        hint = " (load a file with mtmr.load_scenario(path))" if isinstance(
            value, (str, _os.PathLike)) else ""
        raise TypeError(f"{where}: scenario must be a mtmr.Scenario, not {_describe(value)}{hint}")
    return value


def _numbers_array(where: str, name: str, value, what: str):
    """`value` as a float ndarray; TypeError when it is not numbers."""
    if isinstance(value, (str, bytes, _abc.Mapping)):
        raise TypeError(f"{where}: {name} must be {what}, not {_describe(value)}")
    try:
        array = _np.asarray(value)
    except (TypeError, ValueError):
        raise ValueError(f"{where}: {name} must be {what}, not {_describe(value)}") from None
    if array.dtype == object:
        if array.ndim == 1 and len(array) and all(
                isinstance(v, (_abc.Sequence, _np.ndarray)) and not isinstance(v, str)
                for v in array):
            raise ValueError(f"{where}: {name} must be {what}, not {_describe(value)} "
                             "(its rows differ in length)")
        raise TypeError(f"{where}: {name} must be {what}, not {_describe(value)}")
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{where}: {name} must be {what}, not {_describe(value)}")
    array = array.astype(float)
    if not _np.all(_np.isfinite(array)):
        raise ValueError(f"{where}: {name}: coordinates must be finite, not {_describe(value)}")
    return array


def _point_arg(where: str, name: str, value) -> tuple:
    """An (x, y) pair of finite numbers as floats."""
    array = _numbers_array(where, name, value, "an (x, y) pair of numbers")
    if array.shape != (2,):
        raise ValueError(f"{where}: {name} must be an (x, y) pair, not shape {array.shape} "
                         f"({_describe(value)})")
    return float(array[0]), float(array[1])


def _positions_arg(where: str, name: str, value, ids, kind: str) -> dict:
    """{id: (x, y)} from a mapping by id or an (N, 2) array aligned with `ids`.

    Keys must be ids of `kind` ("robot" / "target") among `ids`; an array
    has one row per id, in the order of `ids` (robot_ids / target_ids).
    """
    if value is None:
        return {}
    if isinstance(value, Realization):
        value = value.positions
    if isinstance(value, _abc.Mapping):
        known = set(ids)
        out = {}
        for key, point in value.items():
            if not isinstance(key, str):
                raise TypeError(f"{where}: {name} keys must be {kind} ids (str), not "
                                f"{_describe(key)}")
            if key not in known:
                raise ValueError(f"{where}: {name}: no {kind} {key!r} in the scenario "
                                 f"(its {kind}s: {', '.join(ids) or 'none'})")
            out[key] = _point_arg(where, f"{name}[{key!r}]", point)
        return out
    what = (f"a mapping {{{kind} id: (x, y)}} or an array of shape ({len(ids)}, 2), one row "
            f"per {kind} in {kind}_ids order")
    array = _numbers_array(where, name, value, what)
    if array.shape != (len(ids), 2):
        raise ValueError(f"{where}: {name} must be {what}, not an array of shape {array.shape}")
    return {k: (float(x), float(y)) for k, (x, y) in zip(ids, array.tolist())}


# ---------------------------------------------------------------- scenario

def load_scenario(path) -> Scenario:
    """Loads and validates a scenario file (format: README.md, "Scenario format").

    Raises ScenarioError (with .file, .line, .column) on any bad input, with
    the message ``mtmr check`` prints; TypeError when `path` is not a path.
    """
    return Scenario._load(_path_arg("load_scenario()", "path", path))


def _from_yaml(text: str, file: str = "<string>") -> Scenario:
    """A scenario from YAML text; `file` names it in error messages."""
    return Scenario._parse(_str_arg("Scenario.from_yaml()", "text", text),
                           _str_arg("Scenario.from_yaml()", "file", file))


def _json_lines(data, where: str = "Scenario.from_dict()",
                what: str = "scenario") -> _typing.Tuple[str, list]:
    """`data` as JSON (a subset of YAML), one scalar a line, and the key path
    of each line ("tasks[3].target"), for locating errors by key path."""
    lines, paths = [], []

    def scalar(value, path):
        if value is None or isinstance(value, (bool, str)):
            return _json.dumps(value)
        if isinstance(value, _numbers.Integral):
            return _json.dumps(int(value))
        if isinstance(value, _numbers.Real):
            return _json.dumps(float(value))
        raise TypeError(f"{where}: {path or 'data'}: {type(value).__name__} is not a {what} value")

    def emit(value, path, head, depth, comma):
        pad = " " * depth
        if isinstance(value, (_np.ndarray, _np.generic)):
            value = value.tolist()
        if isinstance(value, (_abc.Mapping, list, tuple)):
            if isinstance(value, _abc.Mapping):
                brackets = "{}"
                for key in value:
                    if not isinstance(key, str):
                        raise TypeError(f"{where}: {path or 'data'}: key {key!r} is not a str")
                items = [(f"{path}.{k}" if path else k, _json.dumps(k) + ": ", v)
                         for k, v in value.items()]
            else:
                brackets = "[]"
                items = [(f"{path}[{i}]", "", v) for i, v in enumerate(value)]
            if not items:
                lines.append(pad + head + brackets + comma)
                paths.append(path)
                return
            lines.append(pad + head + brackets[0])
            paths.append(path)
            for i, (sub, sub_head, item) in enumerate(items):
                emit(item, sub, sub_head, depth + 1, "," if i < len(items) - 1 else "")
            lines.append(pad + brackets[1] + comma)
            paths.append(path)
        else:
            lines.append(pad + head + scalar(value, path) + comma)
            paths.append(path)

    emit(data, "", "", 0, "")
    return "\n".join(lines) + "\n", paths


def _parse_dict(data, file: str, where: str, what: str, parse):
    """parse(text, file) of `data` written as JSON text, with its errors
    located by key path (the JSON text is never shown) and its lines dropped."""
    if not isinstance(data, _abc.Mapping):
        raise TypeError(f"{where}: data must be a mapping (dict), not {_describe(data)}")
    file = _str_arg(where, "file", file)
    text, paths = _json_lines(data, where, what)
    try:
        # The lines are of the JSON text, which the user never sees: dropped,
        # so that later errors (realize()) name the task, not a hidden line.
        return parse(text, file)._without_lines()
    except ScenarioError as e:
        path = paths[e.line - 1] if 1 <= e.line <= len(paths) else ""

        def where_in_text(m):  # "<dict>:12:3" inside a message: the key path there
            line = int(m.group(1))
            return paths[line - 1] if 1 <= line <= len(paths) and paths[line - 1] else "data"
        message = _re.sub(_re.escape(file) + r":(\d+)(?::\d+)?", where_in_text, e.message)
        text = f"{file}: {path}: {message}" if path else f"{file}: {message}"
        raise ScenarioError(text, message, file, 0, 0, path) from None


def _from_dict(data: dict, file: str = "<dict>") -> Scenario:
    """A scenario from a dict of the YAML file's structure.

    numpy arrays and scalars are accepted as values.  A bad value raises
    ScenarioError located by key path: ``str(e)`` is ``<dict>:
    tasks[3].target: message``, ``e.path`` is ``"tasks[3].target"`` (line and
    column are 0: there is no text to point into).  For the same reason the
    tasks' line is 0.
    """
    return _parse_dict(data, file, "Scenario.from_dict()", "scenario", Scenario._parse)


def _to_yaml(self) -> str:
    """The scenario as YAML that from_yaml reads back to an equal setting."""
    return self._to_yaml()


def _to_dict(self) -> dict:
    """The scenario as a dict (the parsed to_yaml()); from_dict reads it back."""
    return _yaml.safe_load(self._to_yaml())


def _moved(self, targets=None, robots=None) -> Scenario:
    """A copy with new target positions and/or robot starts.

    Each of `targets` and `robots` is a mapping {id: (x, y)} (tuples, lists
    or numpy arrays; some of the ids) or an (N, 2) array with one row per
    target (target_ids order) or robot (robot_ids order); a Realization
    stands for its positions.  Unknown ids and wrong shapes raise
    ValueError, values that are not numbers TypeError.  The
    receding-horizon loop of examples/planner.py uses it each step.
    """
    where = "Scenario.moved()"
    return self._moved(_positions_arg(where, "targets", targets, self.target_ids, "target"),
                       _positions_arg(where, "robots", robots, self.robot_ids, "robot"))


def _task(self, task_id: str) -> Task:
    """The task with this id (e.g. "m1", or "task2" for an unnamed second task).

    Raises KeyError when there is none.
    """
    _str_arg("Scenario.task()", "task_id", task_id)
    for t in self.tasks:
        if t.id == task_id:
            return t
    raise KeyError(task_id)


def _scenario_repr(self) -> str:
    return (f"Scenario(file={self.file!r}, robots={self.robot_ids!r}, "
            f"targets={self.target_ids!r}, tasks={[t.id for t in self.tasks]!r})")


def _scenario_key(self) -> tuple:
    # to_yaml() names a custom domain only: its text is part of the value.
    return (self._to_yaml(), self._domain_text())


def _scenario_eq(self, other):
    if not isinstance(other, Scenario):
        return NotImplemented
    return _scenario_key(self) == _scenario_key(other)


def _scenario_hash(self):
    return hash(_scenario_key(self))


Scenario.from_yaml = staticmethod(_from_yaml)
Scenario.from_dict = staticmethod(_from_dict)
Scenario.to_yaml = _to_yaml
Scenario.to_dict = _to_dict
Scenario.moved = _moved
Scenario.task = _task
Scenario.__repr__ = _scenario_repr
Scenario.__eq__ = _scenario_eq
Scenario.__hash__ = _scenario_hash
Scenario.__doc__ = """A validated scenario: robots, targets, obstacles, workspace and tasks.

Make one with load_scenario(path), Scenario.from_yaml(text) or
Scenario.from_dict({...}).  Read-only properties: file, robot_ids,
target_ids, obstacle_ids, tasks (Task objects), robot_starts and
target_positions (dicts of (x, y)); task(id) finds a task.

A value: == and hash() compare the canonical form (to_yaml() and the
domain's types and rules; the file name and the tasks' line numbers are not
part of it).  It pickles as its YAML form, the file name, the line and
column of each entity, task and constraint and, for a domain other than the
builtin one, the domain file's text, so that it travels to Dask and
multiprocessing workers whole and their errors name the lines of the
original file.
"""


def _task_to_dict(self) -> dict:
    """id, type, constraints (instances in the paper's notation), robots."""
    return {"id": self.id, "type": self.type, "constraints": list(self.constraints),
            "robots": list(self.robots)}


def _task_key(task) -> tuple:
    """The task's value: every field but where it was written."""
    state = task.__getstate__()
    constraints = tuple((c[0], tuple(c[1]), c[2]) for c in state[2])
    return (state[0], state[1], constraints, tuple(state[3]), state[4], tuple(state[5]),
            *state[6:11])


def _task_eq(self, other):
    if not isinstance(other, Task):
        return NotImplemented
    return _task_key(self) == _task_key(other)


Task.to_dict = _task_to_dict
Task.__eq__ = _task_eq
Task.__hash__ = lambda self: hash(_task_key(self))


# ------------------------------------------------------------------- check

_CHECK_DEFAULTS = _mtmr._check_option_defaults()
_INFERENCE_ALIASES = {"rule_closure": "rules"}                         # deprecated
_DEEP_RULES_ALIASES = {"single_constraint": "single", "all_nodes": "all"}  # deprecated


class CheckResult:
    """The symbolic verdict of check(): compatible or not, and why not.

    Attributes:
        compatible: True when the tasks' constraints can all hold together.
        verdict: "compatible", "incompatible" or "limit reached" (graph).
        method: "exact", "graph" or "both".
        conflicting_tasks: ids of the tasks in the witness, in file order.
        witness: the deciding witness, or None when compatible.  Exact: a
            list of {"task", "constraint", "coefficient"}: a minimal
            dependent set of constraints (task id, the instance in the
            paper's notation) with their rational coefficients (strings).
            Graph: a dict with the instance derived twice, both footprints
            and both derivation trees.
        exact_witness, graph_witness: each checker's witness (None if absent).
        disagreement: method "both" only: the checkers' verdicts differ.
        exact_verdict, graph_verdict: each checker's verdict (None if not run).
        statistics: {"rows", "graph_nodes", "graph_levels"}.
        report: the command line's human report (verdict, tasks, witness).

    A value: == compares to_dict() and the report; it pickles as the JSON
    document and the report.
    """

    def __init__(self, document: dict, report: str):
        self._init(document, report)

    def _init(self, document, report):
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

    def __getstate__(self):
        return {"document": _json.dumps(self._document), "report": self.report}

    def __setstate__(self, state):
        self._init(_json.loads(state["document"]), state["report"])

    def __eq__(self, other):
        if not isinstance(other, CheckResult):
            return NotImplemented
        return self.to_dict() == other.to_dict() and self.report == other.report

    __hash__ = None  # Its attributes are plain (mutable) values.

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
    keyword options are mtmr::CheckOptions' fields with its defaults, named
    as `mtmr check` names them: graph_inference_test is "semantic" or
    "rules" (--inference); graph_deep_rules, the nodes the rules of more
    than 4 premises or 6 variables join, is "single" (single-constraint
    nodes) or "all" (--deep-rules).  The old names "rule_closure",
    "single_constraint" and "all_nodes" still work, with a
    DeprecationWarning.  Releases the GIL.
    """
    where = "check()"
    scenario = _scenario_arg(where, scenario)
    method = _choice_arg(where, "method", method, ("exact", "graph", "both"))
    max_graph_levels = _int_arg(where, "max_graph_levels", max_graph_levels)
    max_graph_nodes = _int_arg(where, "max_graph_nodes", max_graph_nodes)
    graph_environment_nodes = _bool_arg(where, "graph_environment_nodes", graph_environment_nodes)
    graph_inference_test = _choice_arg(where, "graph_inference_test", graph_inference_test,
                                       ("semantic", "rules"), _INFERENCE_ALIASES)
    graph_deep_rules = _choice_arg(where, "graph_deep_rules", graph_deep_rules,
                                   ("single", "all"), _DEEP_RULES_ALIASES)
    document, report = _mtmr._check(scenario, method, max_graph_levels, max_graph_nodes,
                                     graph_environment_nodes, graph_inference_test,
                                     graph_deep_rules)
    return CheckResult(_json.loads(document), report)


class IncrementalChecker:
    """A setting that grows and shrinks one task at a time (mtmr::IncrementalChecker).

    Starts with every robot and target of `scenario` and none of its tasks.
    Tasks are given as Task objects (scenario.tasks[i]) or task ids of the
    scenario.  A task naming entities the scenario lacks raises ValueError.
    Iterating gives the tasks held, in the order they were added; explain()
    says why a task is refused::

        inc = mtmr.IncrementalChecker(s)
        if inc.can_add("m1"):
            handle = inc.add("m1")
        else:
            print(inc.explain("m1").witness)
        inc.remove(handle)
    """

    def __init__(self, scenario: Scenario):
        self._scenario = _scenario_arg("IncrementalChecker()", scenario)
        self._impl = _mtmr._IncrementalChecker(scenario)
        self._held = {}  # handle -> Task, in the order added

    def _task(self, where, task):
        if isinstance(task, str):
            try:
                return self._scenario.task(task)
            except KeyError:
                raise ValueError(f"IncrementalChecker.{where}: no task {task!r} in the scenario "
                                 f"(its tasks: {', '.join(t.id for t in self._scenario.tasks)})"
                                 ) from None
        if not isinstance(task, Task):
            raise TypeError(f"IncrementalChecker.{where}: task must be a mtmr.Task or a task id "
                            f"(str), not {_describe(task)}")
        return task

    def can_add(self, task) -> bool:
        """True when the current setting plus `task` is compatible; changes nothing."""
        return self._impl.can_add(self._task("can_add()", task))

    def explain(self, task) -> CheckResult:
        """Why `task` can or cannot be added: check() of the tasks held plus `task`.

        The result's compatible equals can_add(task); when False, .witness
        is the exact checker's witness (the constraints, of the held tasks
        and of `task`, that depend on one another) and .conflicting_tasks
        names them.  The tasks are checked as raw tasks (their constraints);
        a task added twice appears as "id", "id.2".  Changes nothing.
        """
        task = self._task("explain()", task)
        self._impl.can_add(task)  # the same entity checks (ValueError) as can_add
        base = self._scenario.to_dict()
        tasks, used = [], set()
        for t in [*self._held.values(), task]:
            tid, n = t.id, 1
            while tid in used:
                n += 1
                tid = f"{t.id}.{n}"
            used.add(tid)
            tasks.append({"id": tid, "constraints": list(t.constraints)})
        base["tasks"] = tasks
        base.pop("domain", None)  # named only; its text comes with _domain_text()
        setting = Scenario._parse_with_domain(_yaml.safe_dump(base, sort_keys=False),
                                              self._scenario._domain_text(), self._scenario.file)
        return check(setting, "exact")

    def add(self, task) -> int:
        """Adds `task` (compatible or not); returns a handle for remove()."""
        task = self._task("add()", task)
        handle = self._impl.add(task)
        self._held[handle] = task
        return handle

    def remove(self, handle: int) -> None:
        """Removes a task added earlier (ValueError for an unknown handle)."""
        handle = _int_arg("IncrementalChecker.remove()", "handle", handle)
        self._impl.remove(handle)
        del self._held[handle]

    @property
    def compatible(self) -> bool:
        """Whether the current setting is compatible."""
        return self._impl.compatible

    def __len__(self) -> int:
        return len(self._impl)

    def __iter__(self):
        """The tasks held (Task objects), in the order they were added."""
        return iter(list(self._held.values()))

    @property
    def handles(self) -> list:
        """The handles of the tasks held, in the order they were added."""
        return list(self._held)

    def to_dict(self) -> dict:
        """{"tasks": number held, "compatible": bool, "task_ids": [ids held]}."""
        return {"tasks": len(self), "compatible": self.compatible,
                "task_ids": [t.id for t in self]}

    def __repr__(self) -> str:
        return f"IncrementalChecker(tasks={len(self)}, compatible={self.compatible})"


# ----------------------------------------------------------------- realize

_REALIZE_DEFAULTS = _mtmr._realize_option_defaults()


class ConstraintReport(_typing.NamedTuple):
    """One re-checked constraint of a Realization (a named tuple).

    task: the task id ("" for clearance, separation and workspace, which
    every robot has); kind: "range", "sight", "centroid", "relay_range",
    "relay_sight", "value", "clearance", "separation" or "workspace"; margin:
    slack in metres (negative = violated by that much); satisfied: it holds
    in the exact re-check (the C++ and JSON name; `holds` is its deprecated
    alias); detail: a human line such as "v1 to t1: distance 4.2 <= range 5".
    """
    task: str
    kind: str
    margin: float
    satisfied: bool
    detail: str

    @property
    def holds(self) -> bool:
        """Deprecated alias of satisfied."""
        _deprecated("ConstraintReport.holds", "ConstraintReport.satisfied")
        return self.satisfied

    def to_dict(self) -> dict:
        """{"task", "kind", "margin", "satisfied", "detail"}."""
        return dict(self._asdict())


class Realization:
    """Robot positions from realize(), re-checked constraint by constraint.

    Attributes:
        realized: every constraint holds in the exact re-check.
        status: "realized", "not_found" (the search failed; nothing is
            proven) or "proven_infeasible" (a certificate shows that no
            positions exist).
        certificate: the kind of certificate when "proven_infeasible"
            ("disjoint_range_disks", "convex_farkas", "empty_region", ...), else "".
        certificate_constraints: the constraints a geometric certificate
            ("empty_region", "disk_packing", "region_packing",
            "sight_separation") rests on (["m1/range", "m1/sight",
            "v1/clearance"]), else [].
        robot_ids: the robots, in the scenario's order.
        positions: {robot id: numpy array of shape (2,)}, in robot_ids order
            (the best attempt when not realized); the arrays are read-only
            rows of array().
        constraints: [ConstraintReport], in task order, then clearance,
            separation and workspace per robot.
        violated: ["m1/range", ...] of the constraints that do not hold.
        reason: the proof (proven_infeasible) or the violated constraints.
        symbolic: the symbolic verdict ("compatible", ...) or None.
        cross_check: how it compares ("compatible_realized", ...).
        cross_check_detail: a sentence on it.
        summary: solver statistics (starts_tried, solves, iterations,
            residual_blocks, separation_pairs, initial_cost, final_cost,
            seconds, linear_solver, termination_message, warm_start,
            starts_by_origin, stopped_by: mtmr::RealizeSummary's fields).

    A value: == compares to_dict() (which leaves out the wall time); it
    pickles as its plain values (JSON-serialisable), so it comes back from
    Dask and multiprocessing workers.
    """

    def __init__(self, document: dict, reports):
        self._init(document, reports)

    def _init(self, document, reports):
        self.realized = bool(document["realized"])
        self.status = document["status"]
        self.reason = document["reason"]
        self.certificate = document["certificate"]
        self.certificate_constraints = list(document.get("certificate_constraints", []))
        positions = document["positions"]
        self.robot_ids = list(positions)
        # One read-only (n, 2) array; each robot's entry is a row of it.
        self._array = _np.array(list(positions.values()), dtype=float).reshape(-1, 2)
        self._array.flags.writeable = False
        self.positions = dict(zip(self.robot_ids, self._array))
        self._reports = reports  # converted on first use of .constraints
        self.violated = list(document["violated"])
        self.symbolic = document["symbolic"]
        self.cross_check = document["cross_check"]
        self.cross_check_detail = document["cross_check_detail"]
        self.summary = dict(document["summary"])

    def __bool__(self) -> bool:
        return self.realized

    def array(self) -> _np.ndarray:
        """The positions as a new (N, 2) float array, row i = robot_ids[i]."""
        return self._array.copy()

    @_functools.cached_property
    def constraints(self):
        """[ConstraintReport] (made on first use)."""
        make = ConstraintReport._make
        tuples = self._reports if isinstance(self._reports, list) else self._reports.tuples()
        return [make(c) for c in tuples]

    def to_dict(self) -> dict:
        """Plain values (positions as [x, y] lists, in robot_ids order), JSON-serialisable.

        Deterministic: the summary leaves out the wall time ("seconds").
        """
        return {
            "status": self.status, "realized": self.realized, "reason": self.reason,
            "certificate": self.certificate,
            "certificate_constraints": list(self.certificate_constraints),
            "positions": {k: [float(p[0]), float(p[1])] for k, p in self.positions.items()},
            "constraints": [c.to_dict() for c in self.constraints],
            "violated": list(self.violated), "symbolic": self.symbolic,
            "cross_check": self.cross_check, "cross_check_detail": self.cross_check_detail,
            "summary": {k: v for k, v in self.summary.items() if k != "seconds"},
        }

    def __getstate__(self):
        # The stable state: to_dict() with the whole summary, as JSON text.
        state = self.to_dict()
        state["summary"] = dict(self.summary)
        return {"realization": _json.dumps(state)}

    def __setstate__(self, state):
        document = _json.loads(state["realization"])
        reports = [(c["task"], c["kind"], c["margin"], c["satisfied"], c["detail"])
                   for c in document["constraints"]]
        self._init(document, reports)

    def __eq__(self, other):
        if not isinstance(other, Realization):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None  # Its attributes are plain (mutable) values.

    def __repr__(self) -> str:
        return (f"Realization(status={self.status!r}, robots={len(self.positions)}, "
                f"constraints={len(self._reports)}, violated={self.violated!r})")


_REALIZE_INTS = ("max_starts", "movement_iterations", "max_iterations", "max_pair_rounds",
                 "max_al_rounds", "max_side_rounds", "dense_robot_limit", "num_threads")
_REALIZE_BOOLS = ("solve_when_proven", "symbolic_cross_check", "hold_warm_start")


def realize(scenario: Scenario, *,
            initial_positions=None,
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
            time_limit: float = _REALIZE_DEFAULTS["time_limit"],
            solve_when_proven: bool = _REALIZE_DEFAULTS["solve_when_proven"],
            symbolic_cross_check: bool = _REALIZE_DEFAULTS["symbolic_cross_check"],
            hold_warm_start: bool = _REALIZE_DEFAULTS["hold_warm_start"]) -> Realization:
    """Robot positions meeting every task among the obstacles (mtmr::Realize).

    The keyword options are mtmr::RealizeOptions' fields with its defaults
    (include/mtmr/realize.h documents each).  initial_positions warm-starts
    the solve: a mapping {robot id: (x, y)} (some of the robots), an (N, 2)
    array in robot_ids order, or the last Realization.  A wrong type raises
    TypeError and a value out of range (or an unknown robot id, a wrong
    shape) ValueError, each naming the parameter; input Realize cannot use
    (a target without a position, ...) raises ScenarioError.  A numerical
    failure is not an error: see .status and .violated.  Releases the GIL.
    Deterministic: the same scenario and options give the same result, unless
    time_limit cut a failing search (set max_starts for a result that cannot
    depend on the machine's speed).
    """
    where = "realize()"
    scenario = _scenario_arg(where, scenario)
    values = dict(
        movement_weight=movement_weight, feasibility_tolerance=feasibility_tolerance,
        value_tolerance=value_tolerance, solve_margin=solve_margin,
        default_centroid_tolerance=default_centroid_tolerance, max_starts=max_starts,
        movement_iterations=movement_iterations, max_iterations=max_iterations,
        separation_cutoff=separation_cutoff, max_pair_rounds=max_pair_rounds,
        max_al_rounds=max_al_rounds, max_side_rounds=max_side_rounds,
        dense_robot_limit=dense_robot_limit, num_threads=num_threads, time_limit=time_limit,
        solve_when_proven=solve_when_proven, symbolic_cross_check=symbolic_cross_check,
        hold_warm_start=hold_warm_start)
    options = {}
    for name, value in values.items():
        if name in _REALIZE_INTS:
            options[name] = _int_arg(where, name, value)
        elif name in _REALIZE_BOOLS:
            options[name] = _bool_arg(where, name, value)
        else:
            options[name] = _float_arg(where, name, value)
    if initial_positions is not None:
        positions = _positions_arg(where, "initial_positions", initial_positions,
                                   scenario.robot_ids, "robot")
        if positions:
            options["initial_positions"] = positions
    return Realization(*_mtmr._realize(scenario, options))


# -------------------------------------------------------------- assignment

def monitor_offer(id: str, target: str, *, range: _typing.Optional[float] = None,
                  line_of_sight: bool = True) -> dict:
    """An offer {G(t), R(v, t)}: one robot near its own target `target`.

    line_of_sight defaults to True, as for a monitor task of a scenario file.
    """
    where = "monitor_offer()"
    return {"id": _str_arg(where, "id", id), "kind": "monitor", "coalition_size": 1,
            "target": _str_arg(where, "target", target),
            "range": _optional_float_arg(where, "range", range),
            "line_of_sight": _bool_arg(where, "line_of_sight", line_of_sight)}


def monitoring_offer(id: str, target: str, *, range: _typing.Optional[float] = None,
                     line_of_sight: bool = True) -> dict:
    """Deprecated alias of monitor_offer() (the offer kind is "monitor")."""
    _deprecated("monitoring_offer()", "monitor_offer()")
    return monitor_offer(id, target, range=range, line_of_sight=line_of_sight)


def centroid_offer(id: str, coalition_size: int, *, at=None,
                   tolerance: _typing.Optional[float] = None) -> dict:
    """An offer {C2} or {C3}: a coalition of 2 or 3 robots holds its centroid.

    at: the point to hold, (x, y), or None.
    """
    where = "centroid_offer()"
    return {"id": _str_arg(where, "id", id), "kind": "centroid",
            "coalition_size": _int_arg(where, "coalition_size", coalition_size),
            "at": None if at is None else _point_arg(where, "at", at),
            "tolerance": _optional_float_arg(where, "tolerance", tolerance)}


def relay_offer(id: str, a: str, b: str, *, range: _typing.Optional[float] = None,
                line_of_sight: bool = True) -> dict:
    """An offer {M(a, b, v)}: one robot v keeps a link between entities a and b.

    line_of_sight defaults to True, as for a relay task of a scenario file.
    Any offer dict may also name its coalition with "robots": [ids]; the rule
    then tries only those robots.
    """
    where = "relay_offer()"
    return {"id": _str_arg(where, "id", id), "kind": "relay", "coalition_size": 1,
            "between": [_str_arg(where, "a", a), _str_arg(where, "b", b)],
            "range": _optional_float_arg(where, "range", range),
            "line_of_sight": _bool_arg(where, "line_of_sight", line_of_sight)}


_OFFER_KINDS = ("monitor", "centroid", "relay")


def _offer_arg(i: int, offer) -> dict:
    """A checked copy of offers[i], with plain values."""
    where, name = "assign()", f"offers[{i}]"
    if not isinstance(offer, _abc.Mapping):
        raise TypeError(f"{where}: {name} must be an offer dict (monitor_offer(), ...), not "
                        f"{_describe(offer)}")
    offer = dict(offer)
    for key in ("id", "kind"):
        if key not in offer:
            raise ValueError(f"{where}: {name} has no {key!r}")
    offer["id"] = _str_arg(where, f"{name}['id']", offer["id"])
    offer["kind"] = _choice_arg(where, f"{name}['kind']", offer["kind"], _OFFER_KINDS,
                                {"monitoring": "monitor"})
    known = {"id", "kind", "coalition_size", "target", "between", "robots", "at", "at_entity",
             "range", "line_of_sight", "tolerance"}
    for key in offer:
        if key not in known:
            raise ValueError(f"{where}: {name} has an unknown key {key!r}")
    if "coalition_size" in offer:
        offer["coalition_size"] = _int_arg(where, f"{name}['coalition_size']",
                                           offer["coalition_size"])
    for key in ("target", "at_entity"):
        if offer.get(key) is not None:
            offer[key] = _str_arg(where, f"{name}[{key!r}]", offer[key])
    for key in ("between", "robots"):
        if offer.get(key) is not None:
            offer[key] = _ids_arg(where, f"{name}[{key!r}]", offer[key])
    for key in ("range", "tolerance"):
        if offer.get(key) is not None:
            offer[key] = _float_arg(where, f"{name}[{key!r}]", offer[key])
    if "line_of_sight" in offer:
        offer["line_of_sight"] = _bool_arg(where, f"{name}['line_of_sight']",
                                           offer["line_of_sight"])
    if offer.get("at") is not None:
        offer["at"] = _point_arg(where, f"{name}['at']", offer["at"])
    return offer


def _team_arg(name: str, value, kind: str):
    """(ids, {id: (x, y)}) from a sequence of ids or a mapping {id: (x, y) or None}."""
    where = "assign()"
    if isinstance(value, _abc.Mapping):
        ids = _ids_arg(where, name, list(value))
        positions = {k: _point_arg(where, f"{name}[{k!r}]", p)
                     for k, p in value.items() if p is not None}
        return ids, positions
    return _ids_arg(where, name, value), {}


class AssignmentResult:
    """The decisions of assign(), one per offer in offer order.

    Attributes:
        decisions: [{"offer": id, "accepted": bool, "coalition": [robot ids]}].
        assigned: number of accepted offers.
        loads: tasks per robot, {robot id: count}.
        setting_tests: compatibility queries made.
        proven_optimal: rule "optimal": the search finished.
        setting: the Scenario of the accepted tasks (with the team's robot
            starts and target positions).
    """

    def __init__(self, document: dict, robots):
        self.decisions = document["decisions"]
        self.assigned = document["assigned"]
        self.loads = dict(zip(robots, document["loads"]))
        self.setting_tests = document["setting_tests"]
        self.proven_optimal = document["proven_optimal"]
        self.setting = document["setting"]

    def to_dict(self) -> dict:
        """decisions, assigned, loads, setting_tests and proven_optimal, plain values."""
        return {"decisions": [dict(d) for d in self.decisions], "assigned": self.assigned,
                "loads": dict(self.loads), "setting_tests": self.setting_tests,
                "proven_optimal": self.proven_optimal}

    def __eq__(self, other):
        if not isinstance(other, AssignmentResult):
            return NotImplemented
        return self.to_dict() == other.to_dict() and self.setting == other.setting

    __hash__ = None  # Its attributes are plain (mutable) values.

    def __repr__(self) -> str:
        return f"AssignmentResult(assigned={self.assigned} of {len(self.decisions)} offers)"


def _assign_online(robots, offers, targets, rule, test, preference, max_candidates,
                   max_optimal_nodes, custom_test) -> AssignmentResult:
    """assign(robots, offers, ...): the online rules (mtmr::Assign)."""
    where = "assign()"
    robot_ids, starts = _team_arg("robots", robots, "robot")
    target_ids, positions = _team_arg("targets", targets, "target")
    if isinstance(offers, (str, bytes, _abc.Mapping)) or not isinstance(offers, _abc.Iterable):
        raise TypeError(f"{where}: offers must be a sequence of offer dicts, not {_describe(offers)}")
    offers = [_offer_arg(i, o) for i, o in enumerate(offers)]
    rule = _choice_arg(where, "rule", rule, ("baseline", "synergy", "optimal"))
    test = _choice_arg(where, "test", test, ("exact", "graph", "custom"))
    preference = _choice_arg(where, "preference", preference, ("least_loaded", "lowest_index"))
    max_candidates = _int_arg(where, "max_candidates", max_candidates)
    max_optimal_nodes = _int_arg(where, "max_optimal_nodes", max_optimal_nodes, bits=64)
    if custom_test is not None and not callable(custom_test):
        raise TypeError(f"{where}: custom_test must be a callable(setting) -> bool, not "
                        f"{_describe(custom_test)}")
    if custom_test is not None:
        user_test = custom_test

        def custom_test(setting):
            answer = user_test(setting)
            if not _is_bool(answer):
                raise TypeError(f"{where}: custom_test must return True or False, not "
                                f"{_describe(answer)}")
            return bool(answer)
    document = _mtmr._assign(robot_ids, starts, target_ids, positions, offers, rule, test,
                             preference, max_candidates, max_optimal_nodes, custom_test)
    return AssignmentResult(document, robot_ids)


# ------------------------------------------------------ assignment problems

AssignmentProblem = _mtmr.AssignmentProblem


def load_assignment_problem(path) -> AssignmentProblem:
    """Loads and validates an assignment problem file (README, "Assignment problem format").

    The file of `mtmr assign FILE`: robots (with capabilities and max_tasks),
    targets, obstacles, workspace, and offers with utilities and required
    capabilities.  Raises ScenarioError (FILE:LINE:COL: message, as `mtmr
    assign` prints it) on bad input; TypeError when `path` is not a path.
    """
    return AssignmentProblem._load(_path_arg("load_assignment_problem()", "path", path))


def _problem_from_yaml(text: str, file: str = "<string>") -> AssignmentProblem:
    """An assignment problem from YAML text; `file` names it in error messages."""
    where = "AssignmentProblem.from_yaml()"
    return AssignmentProblem._parse(_str_arg(where, "text", text), _str_arg(where, "file", file))


def _problem_from_dict(data: dict, file: str = "<dict>") -> AssignmentProblem:
    """An assignment problem from a dict of the YAML file's structure.

    numpy arrays and scalars are accepted as values.  A bad value raises
    ScenarioError located by key path, as Scenario.from_dict does:
    ``<dict>: offers[1].utility: utility of offer m1 must be positive (got
    0)`` with ``e.path == "offers[1].utility"`` (line and column 0).
    """
    return _parse_dict(data, file, "AssignmentProblem.from_dict()", "assignment problem",
                       AssignmentProblem._parse)


def _problem_to_yaml(self) -> str:
    """The problem as YAML that from_yaml reads back to an equal problem."""
    return self._to_yaml()


def _problem_to_dict(self) -> dict:
    """The problem as a dict (the parsed to_yaml()); from_dict reads it back."""
    return _yaml.safe_load(self._to_yaml())


def _problem_offers(self) -> list:
    """The offers, in file order, as dicts of the file's keys (id, type, its
    kind's fields, range, line_of_sight, robots) with "utility" (a float) and
    "requires" (capability names) always present."""
    offers = []
    for o in _yaml.safe_load(self._to_yaml())["offers"]:
        o["utility"] = float(o.get("utility", 1.0))
        o["requires"] = list(o.get("requires", []))
        offers.append(o)
    return offers


def _problem_offer(self, offer_id: str) -> dict:
    """The offer with this id, as in `offers`; KeyError when there is none."""
    _str_arg("AssignmentProblem.offer()", "offer_id", offer_id)
    for o in self.offers:
        if o["id"] == offer_id:
            return o
    raise KeyError(offer_id)


def _problem_repr(self) -> str:
    return (f"AssignmentProblem(file={self.file!r}, robots={self.robot_ids!r}, "
            f"offers={[o['id'] for o in self.offers]!r})")


def _problem_eq(self, other):
    if not isinstance(other, AssignmentProblem):
        return NotImplemented
    return self._to_yaml() == other._to_yaml()


AssignmentProblem.from_yaml = staticmethod(_problem_from_yaml)
AssignmentProblem.from_dict = staticmethod(_problem_from_dict)
AssignmentProblem.to_yaml = _problem_to_yaml
AssignmentProblem.to_dict = _problem_to_dict
AssignmentProblem.offers = property(_problem_offers, doc=_problem_offers.__doc__)
AssignmentProblem.offer = _problem_offer
AssignmentProblem.__repr__ = _problem_repr
AssignmentProblem.__eq__ = _problem_eq
AssignmentProblem.__hash__ = lambda self: hash(self._to_yaml())
AssignmentProblem.__doc__ = """A validated assignment problem (the successor paper's TAMPiC).

A team (robots with capabilities and max_tasks, targets, obstacles,
workspace) and the offers made to it, each with a utility and the
capabilities it requires; assign(problem, method=...) chooses who takes
which.  Make one with load_assignment_problem(path),
AssignmentProblem.from_yaml(text) or AssignmentProblem.from_dict({...}).
Read-only properties: file, robot_ids, target_ids, obstacle_ids,
capabilities ({robot: [names]}), max_tasks ({robot: int or None}),
robot_starts, target_positions and offers (dicts); offer(id) finds one.

A value: == and hash() compare the canonical form (to_yaml(); the file name
and line numbers are not part of it).  It pickles as its YAML form, the file
name and the line and column of each robot, target, obstacle and offer, so
that errors on a worker name the lines of the original file.
"""


class AssignmentSolution:
    """The answer of assign(problem, method=...) (mtmr::SolveAssignment).

    Attributes:
        method: "baseline", "greedy" or "optimal".
        utility: the total utility of the offers taken.
        optimal: baseline/optimal: True when proven that no assignment of
            the method's kind has a larger utility; greedy: False.
        upper_bound: baseline/optimal: the relaxation's optimum at the end
            (a bound on every assignment of the method's kind); greedy: the
            sum of all utilities.
        assignment: {offer id: (robot ids)} of the offers taken, in offer order.
        declined: ids of the offers not taken, in offer order.
        conflicts: the cuts learned, in the order found: {"kind":
            "symbolic" or "numeric", "rows" (symbolic: the dependent rows,
            e.g. "C2(v1, v2)"), "choices": [{"task", "robots"}]}.
        statistics: {"rounds", "choices", "repairs", "setting_tests",
            "numeric_tests", "numeric_not_found", "limit_reached"}.
        seconds: wall time of the solve (not part of to_dict() or ==).

    to_dict() is the document `mtmr assign --json` prints, byte for byte the
    same values (no time in it: the same problem gives the same dict).  A
    value: == compares to_dict() and setting(); it pickles as the JSON
    document, the brief report, the time and the setting.
    """

    def __init__(self, document: dict, report: str, seconds: float, setting: Scenario):
        self._init(document, report, seconds, setting)

    def _init(self, document, report, seconds, setting):
        self._document = document
        self._report = report
        self._setting = setting
        self.method = document["method"]
        self.utility = float(document["utility"])
        self.optimal = bool(document["optimal"])
        self.upper_bound = float(document["upper_bound"])
        self.assignment = {a["task"]: tuple(a["robots"]) for a in document["assignment"]}
        self.declined = list(document["declined"])
        self.conflicts = _json.loads(_json.dumps(document["conflicts"]))
        self.statistics = dict(document["statistics"])
        self.seconds = float(seconds)

    def to_dict(self) -> dict:
        """The document `mtmr assign --json` prints, as a dict."""
        return _json.loads(_json.dumps(self._document))

    def brief_report(self) -> str:
        """The command line's one-line summary ("optimal: utility 10, 3 of 3 offers taken ...")."""
        return self._report

    def setting(self) -> Scenario:
        """The Scenario of the offers taken: the team's robots, targets,
        obstacles and workspace, one task per offer taken (id = offer id) with
        its coalition, in offer order; check() finds it compatible."""
        return self._setting

    def __getstate__(self):
        return {"document": _json.dumps(self._document), "report": self._report,
                "seconds": self.seconds, "setting": self._setting}

    def __setstate__(self, state):
        self._init(_json.loads(state["document"]), state["report"], state["seconds"],
                   state["setting"])

    def __eq__(self, other):
        if not isinstance(other, AssignmentSolution):
            return NotImplemented
        return self.to_dict() == other.to_dict() and self._setting == other._setting

    __hash__ = None  # Its attributes are plain (mutable) values.

    def __repr__(self) -> str:
        return (f"AssignmentSolution(method={self.method!r}, utility={self.utility!r}, "
                f"optimal={self.optimal!r}, assignment={self.assignment!r})")


_ONLINE_DEFAULTS = {"targets": (), "rule": "synergy", "test": "exact",
                    "preference": "least_loaded", "max_candidates": 0,
                    "max_optimal_nodes": 20000000, "custom_test": None}
_PROBLEM_DEFAULTS = {"method": "optimal", "numeric": False, "time_limit": 0.0}


def _is_default(name: str, value, default) -> bool:
    """Whether `value` is the default of the other form's option `name`."""
    if name == "targets":
        return isinstance(value, (tuple, list, dict)) and len(value) == 0
    if value is None or default is None:
        return value is default
    if _is_bool(default):
        return _is_bool(value) and bool(value) == default
    if isinstance(default, str):
        return isinstance(value, str) and value == default
    return isinstance(value, _numbers.Real) and not _is_bool(value) and value == default


def _solve_problem(problem, method, numeric, time_limit) -> AssignmentSolution:
    where = "assign()"
    if not isinstance(problem, AssignmentProblem):
        problem = load_assignment_problem(_path_arg(where, "problem", problem))
    method = _choice_arg(where, "method", method, ("baseline", "greedy", "optimal"))
    numeric = _bool_arg(where, "numeric", numeric)
    time_limit = _float_arg(where, "time_limit", time_limit)
    if not (_np.isfinite(time_limit) and time_limit >= 0):
        raise ValueError(f"{where}: time_limit must be >= 0 seconds (0 = none), not {time_limit!r}")
    document, report, seconds, setting = problem._solve(method, numeric, time_limit)
    return AssignmentSolution(_json.loads(document), report, seconds, setting)


def assign(robots, offers=None, *, targets=(), rule: str = "synergy", test: str = "exact",
           preference: str = "least_loaded", max_candidates: int = 0,
           max_optimal_nodes: int = 20000000,
           custom_test: _typing.Optional[_typing.Callable[[Scenario], bool]] = None,
           method: str = "optimal", numeric: bool = False, time_limit: float = 0.0):
    """Chooses which robots take which offers: two forms, told apart by the arguments.

    **assign(problem, method="optimal", numeric=False, time_limit=0.0)** ->
    AssignmentSolution: the successor paper's problem, as `mtmr assign FILE`
    solves it (mtmr::SolveAssignment).  problem: an AssignmentProblem, or
    the path (str, os.PathLike) of a problem file.  method: "baseline" (the
    best single-tasking assignment, exact), "greedy" (offers in decreasing
    utility, each to the first acceptable coalition; docs/assignment.md) or
    "optimal" (the largest total utility over every compatible,
    capability-respecting assignment, proven).  numeric=True: every
    assignment must also be realized by realize() with its default options
    (`--numeric`); a problem Realize cannot take (a monitor offer without a
    range, ...) raises ScenarioError located at the offer.  time_limit:
    seconds for baseline/optimal, 0 = none.  Bad method: ValueError.

    **assign(robots, offers, *, targets=(), rule="synergy", ...)** ->
    AssignmentResult: offers tasks one at a time to a team of robots
    (mtmr::Assign).  robots: robot ids, or a mapping {robot id: start (x,
    y)}.  targets: target ids, or a mapping {target id: position (x, y)};
    monitored targets not listed are added (without a position).  offers:
    dicts from monitor_offer()/centroid_offer()/relay_offer(); an offer with
    "robots": [ids] is tried with those only.  rule: "baseline"
    (single-tasking), "synergy" (a robot may take further tasks while the
    setting stays compatible) or "optimal".  test (synergy): "exact",
    "graph" or "custom": custom_test(setting) -> bool decides, where setting
    is the candidate Scenario with the given starts and positions, so that
    it may call realize(setting).realized.  preference: "least_loaded" or
    "lowest_index".

    The keywords of one form raise TypeError in the other.  Both release the
    GIL (the online form takes it back around custom_test).
    """
    where = "assign()"
    online = {"targets": targets, "rule": rule, "test": test, "preference": preference,
              "max_candidates": max_candidates, "max_optimal_nodes": max_optimal_nodes,
              "custom_test": custom_test}
    problem_options = {"method": method, "numeric": numeric, "time_limit": time_limit}
    if offers is None and isinstance(robots, (AssignmentProblem, str, _os.PathLike)):
        for name, value in online.items():
            if not _is_default(name, value, _ONLINE_DEFAULTS[name]):
                raise TypeError(f"{where}: {name} is an option of assign(robots, offers); "
                                "an AssignmentProblem is solved by method=, numeric= and "
                                "time_limit=")
        return _solve_problem(robots, method, numeric, time_limit)
    if isinstance(robots, AssignmentProblem):
        raise TypeError(f"{where}: offers must not be given with an AssignmentProblem "
                        "(the problem holds its offers)")
    if offers is None:
        raise TypeError(f"{where}: offers must be a sequence of offer dicts, not None (or pass "
                        "an AssignmentProblem, or the path of a problem file, alone)")
    for name, value in problem_options.items():
        if not _is_default(name, value, _PROBLEM_DEFAULTS[name]):
            raise TypeError(f"{where}: {name} is an option of assign(problem); "
                            "assign(robots, offers) is steered by rule= and test=")
    return _assign_online(robots, offers, targets, rule, test, preference, max_candidates,
                          max_optimal_nodes, custom_test)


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
        """{"ticks": [tick dicts], "metrics": {...}}."""
        return {"ticks": self.ticks, "metrics": dict(self.metrics)}

    def __eq__(self, other):
        if not isinstance(other, SimulationResult):
            return NotImplemented
        return self._lines == other._lines and self.metrics == other.metrics

    __hash__ = None  # Its attributes are plain (mutable) values.

    def __repr__(self) -> str:
        return f"SimulationResult(ticks={len(self.ticks)}, metrics={self.metrics!r})"


def simulate(path, *, seconds: float = 0.0, out_dir: _typing.Optional[str] = None
             ) -> SimulationResult:
    """Runs a simulation file such as data/scenarios/convoy.yaml (`mtmr simulate`).

    seconds <= 0 runs the file's duration.  With out_dir, writes the same
    outputs as the command line there.  Bad input raises ScenarioError.
    Releases the GIL.
    """
    where = "simulate()"
    path = _path_arg(where, "path", path)
    seconds = _float_arg(where, "seconds", seconds)
    out_dir = "" if out_dir is None else _path_arg(where, "out_dir", out_dir)
    return SimulationResult(_mtmr._simulate(path, seconds, out_dir))
