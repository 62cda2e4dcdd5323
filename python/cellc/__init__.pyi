# Type stubs of the package cellc (the docstrings are in __init__.py).
import os
from typing import Any, Dict, List, Literal, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Time = Union[float, str]
_Path = Union[str, os.PathLike[str]]
_Method = Literal["exact", "dp"]
_Regeneration = Literal["full", "bus", "none"]
_Scaling = Literal["dynamic", "linear", "none"]
_MotionScaling = Literal["dynamic", "linear", "exact"]
_Array = npt.NDArray[np.float64]

class CellError(Exception):
    message: str
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    def __init__(
        self,
        message: str,
        file: Optional[str] = ...,
        line: Optional[int] = ...,
        column: Optional[int] = ...,
    ) -> None: ...

class CellWarning(UserWarning): ...

class SolveInterrupted(KeyboardInterrupt):
    result: Union[SolveResult, BenchmarkRow, None]
    def __init__(self, result: Union[SolveResult, BenchmarkRow, None] = ...) -> None: ...

class EnergyFunction:
    op: str
    t0: float
    durations: _Array
    dynamic: _Array
    linear: _Array
    none: _Array
    hold_power_start: float
    hold_power_end: float
    method: _Method
    regeneration: _Regeneration
    json: str
    def __getitem__(self, key: str) -> Any: ...
    def keys(self) -> List[str]: ...

class Trajectory:
    op: str
    t: _Array
    q: _Array
    qd: _Array
    qdd: _Array
    tau: _Array
    power: _Array
    energy: float
    energy_full: float
    energy_bus: float
    energy_none: float
    regeneration: _Regeneration
    duration: float
    t0: float
    predicted: Optional[float]
    rel_diff: float
    label: str
    exact: Optional[Tuple[float, float, float]]
    @property
    def dof(self) -> int: ...
    def __getitem__(self, key: str) -> Any: ...

class Check:
    ok: bool
    violations: List[str]
    def __bool__(self) -> bool: ...

class ScheduledOperation:
    name: str
    robot: str
    kind: Literal["move", "hold", "given"]
    start: float
    duration: float
    end: float
    energy: float
    energy_milp: float
    t0: float
    task: Optional[str]
    zones: List[str]

class SolveResult:
    energy_J: float
    status: str
    gap: float
    check: Check
    schedule: List[ScheduledOperation]
    cycle_s: float
    cycle_bound_s: float
    minimum_cycle_s: float
    scaling: _Scaling
    energy_method: _Method
    objective_J: float
    best_bound_J: float
    baseline_J: Optional[float]
    savings_J: Optional[float]
    robots: Dict[str, float]
    doc: Dict[str, Any]
    json: str
    @classmethod
    def from_json(cls, text: str) -> SolveResult: ...

class BenchmarkRow:
    instance: int
    name: str
    robots: int
    activities: int
    cycle_s: Optional[float]
    status: str
    energy_J: Optional[float]
    objective_J: Optional[float]
    bound_J: Optional[float]
    gap: Optional[float]
    pwl_error: Optional[float]
    nodes: int
    size: Tuple[int, int, int]
    violations: List[str]
    anytime: bool
    trace: List[Dict[str, Any]]
    robot_names: List[str]
    modes: List[List[str]]
    schedule: List[Dict[str, Any]]
    seconds: float
    first_schedule_s: Optional[float]
    json: str
    @property
    def ok(self) -> bool: ...

class Cell:
    energy_method: _Method
    regeneration: _Regeneration
    scaling: _Scaling
    @property
    def name(self) -> str: ...
    @property
    def path(self) -> str: ...
    @property
    def robots(self) -> List[str]: ...
    @property
    def operations(self) -> List[str]: ...
    @property
    def motions(self) -> List[str]: ...
    @property
    def warnings(self) -> List[str]: ...
    def energy(
        self,
        op: str,
        method: Optional[_Method] = ...,
        regeneration: Optional[_Regeneration] = ...,
    ) -> EnergyFunction: ...
    def trajectory(
        self,
        op: str,
        duration: Optional[_Time] = ...,
        rate: Optional[_Time] = ...,
        scaling: _MotionScaling = ...,
        method: Optional[_Method] = ...,
    ) -> Trajectory: ...
    def solve(
        self,
        cycle: Optional[_Time] = ...,
        time_limit: Optional[float] = ...,
        node_limit: Optional[int] = ...,
        scaling: Optional[_Scaling] = ...,
        *,
        gap: Optional[float] = ...,
        seed: Optional[int] = ...,
    ) -> SolveResult: ...

def load(path: _Path) -> Cell: ...
def solve_dataset(
    path: _Path,
    instance: int = ...,
    time_limit: Optional[float] = ...,
    node_limit: Optional[int] = ...,
) -> BenchmarkRow: ...
def json_round(x: float) -> Optional[float]: ...
