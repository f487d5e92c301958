# Type stubs of the mtmr package (python/mtmr/__init__.py, docs/python.md),
# so that editors complete the API.  tests/python/test_stubs.py checks that
# every public name is here and that the defaults equal the C++ ones.
import os
from typing import Any, Callable, Dict, List, Mapping, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Point = Union[Tuple[float, float], Sequence[float], npt.NDArray[np.float64]]

class ScenarioError(ValueError):
    """Bad input; str() is the command line's FILE:LINE:COL: message."""
    message: str
    file: str
    line: int
    column: int
    def __init__(self, text: str, message: str = ..., file: str = ..., line: int = ...,
                 column: int = ...) -> None: ...

class Task:
    """One task of a scenario (read-only)."""
    @property
    def id(self) -> str: ...
    @property
    def type(self) -> str: ...
    @property
    def constraints(self) -> List[str]: ...
    @property
    def robots(self) -> List[str]: ...
    @property
    def line(self) -> int: ...
    def to_dict(self) -> Dict[str, Any]: ...

class Scenario:
    """A validated scenario: robots, targets, obstacles, workspace and tasks."""
    @staticmethod
    def from_yaml(text: str, file: str = "<string>") -> Scenario: ...
    @staticmethod
    def from_dict(data: Mapping[str, Any], file: str = "<dict>") -> Scenario: ...
    @property
    def file(self) -> str: ...
    @property
    def robot_ids(self) -> List[str]: ...
    @property
    def target_ids(self) -> List[str]: ...
    @property
    def obstacle_ids(self) -> List[str]: ...
    @property
    def tasks(self) -> List[Task]: ...
    @property
    def robot_starts(self) -> Dict[str, Tuple[float, float]]: ...
    @property
    def target_positions(self) -> Dict[str, Tuple[float, float]]: ...
    def task(self, task_id: str) -> Task: ...
    def to_yaml(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def moved(self, targets: Optional[Mapping[str, Point]] = None,
              robots: Optional[Mapping[str, Point]] = None) -> Scenario: ...

def load_scenario(path: Union[str, os.PathLike[str]]) -> Scenario: ...

class CheckResult:
    compatible: bool
    verdict: str
    method: str
    conflicting_tasks: List[str]
    witness: Optional[Union[List[Dict[str, Any]], Dict[str, Any]]]
    exact_witness: Optional[List[Dict[str, Any]]]
    graph_witness: Optional[Dict[str, Any]]
    disagreement: bool
    exact_verdict: Optional[str]
    graph_verdict: Optional[str]
    statistics: Dict[str, int]
    report: str
    def __bool__(self) -> bool: ...
    def to_dict(self) -> Dict[str, Any]: ...

def check(scenario: Scenario, method: str = "exact", *, max_graph_levels: int = 64,
          max_graph_nodes: int = 2000000, graph_environment_nodes: bool = True,
          graph_inference_test: str = "semantic",
          graph_deep_rules: str = "single_constraint") -> CheckResult: ...

class IncrementalChecker:
    def __init__(self, scenario: Scenario) -> None: ...
    def can_add(self, task: Union[Task, str]) -> bool: ...
    def add(self, task: Union[Task, str]) -> int: ...
    def remove(self, handle: int) -> None: ...
    @property
    def compatible(self) -> bool: ...
    def __len__(self) -> int: ...
    def to_dict(self) -> Dict[str, Any]: ...

class ConstraintReport(NamedTuple):
    task: str
    kind: str
    margin: float
    holds: bool
    detail: str
    def to_dict(self) -> Dict[str, Any]: ...

class Realization:
    realized: bool
    status: str
    reason: str
    certificate: str
    positions: Dict[str, npt.NDArray[np.float64]]
    constraints: List[ConstraintReport]
    violated: List[str]
    symbolic: Optional[str]
    cross_check: str
    cross_check_detail: str
    summary: Dict[str, Any]
    def __bool__(self) -> bool: ...
    def to_dict(self) -> Dict[str, Any]: ...

def realize(scenario: Scenario, *, initial_positions: Optional[Mapping[str, Point]] = None,
            movement_weight: float = 0.001, feasibility_tolerance: float = 1e-09,
            value_tolerance: float = 1e-09, solve_margin: float = 1e-06,
            default_centroid_tolerance: float = 0.001, max_starts: int = 4,
            movement_iterations: int = 30, max_iterations: int = 100,
            separation_cutoff: float = -1.0, max_pair_rounds: int = 4, max_al_rounds: int = 8,
            max_side_rounds: int = 3, dense_robot_limit: int = 64, num_threads: int = 1,
            max_seconds: float = 10.0, solve_when_proven: bool = True,
            symbolic_cross_check: bool = True) -> Realization: ...

def monitoring_offer(id: str, target: str, *, range: Optional[float] = None,
                     line_of_sight: bool = False) -> Dict[str, Any]: ...
def centroid_offer(id: str, coalition_size: int, *, at: Optional[Point] = None,
                   tolerance: Optional[float] = None) -> Dict[str, Any]: ...
def relay_offer(id: str, a: str, b: str, *, range: Optional[float] = None,
                line_of_sight: bool = False) -> Dict[str, Any]: ...

class AssignmentResult:
    decisions: List[Dict[str, Any]]
    assigned: int
    loads: Dict[str, int]
    setting_tests: int
    proven_optimal: bool
    setting: Scenario
    def to_dict(self) -> Dict[str, Any]: ...

def assign(robots: Sequence[str], offers: Sequence[Mapping[str, Any]], *,
           targets: Sequence[str] = (), rule: str = "synergy", test: str = "exact",
           preference: str = "least_loaded", max_candidates: int = 0,
           max_optimal_nodes: int = 20000000,
           custom_test: Optional[Callable[[Scenario], bool]] = None) -> AssignmentResult: ...

class SimulationResult:
    ticks: List[Dict[str, Any]]
    metrics: Dict[str, Any]
    files: List[str]
    def log_jsonl(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

def simulate(path: Union[str, os.PathLike[str]], *, seconds: float = 0.0,
             out_dir: Optional[str] = None) -> SimulationResult: ...
