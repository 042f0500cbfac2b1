"""Type stubs of the fatiguesim package (the docstrings are in the module: help(fatiguesim))."""

import os
from typing import Any, Callable, Dict, Iterable, Iterator, List, Mapping, Optional, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

_ArrayLike = npt.ArrayLike
_Path = Union[str, "os.PathLike[str]"]
_Progress = Union[None, bool, Callable[[Dict[str, Any]], None]]
_Vec3 = List[float]

class FatigueModel:
    """Three-compartment fatigue model (Xia & Frey-Law 2008); rates in 1/s, states (MA, MR, MF)."""
    def __init__(self, F: float, R: float, LD: float = 10.0, LR: float = 10.0, r: Optional[float] = None,
                 name: str = "") -> None: ...
    @property
    def F(self) -> float: ...
    @property
    def R(self) -> float: ...
    @property
    def LD(self) -> float: ...
    @property
    def LR(self) -> float: ...
    @property
    def r(self) -> float: ...
    @property
    def parameters(self) -> Dict[str, float]: ...
    def advance(self, state: _ArrayLike, TL: _ArrayLike, dt: _ArrayLike) -> npt.NDArray[np.float64]: ...
    def rates(self, state: _ArrayLike, TL: _ArrayLike) -> npt.NDArray[np.float64]: ...
    def controller(self, state: _ArrayLike, TL: _ArrayLike) -> npt.NDArray[np.float64]: ...
    def branch(self, state: Tuple[float, float, float], TL: float) -> str: ...
    @overload
    def endurance_time(self, TL: float, state: _ArrayLike = ..., max_time: float = 3600.0) -> Optional[float]: ...
    @overload
    def endurance_time(self, TL: npt.NDArray[Any], state: _ArrayLike = ..., max_time: float = 3600.0) -> npt.NDArray[np.float64]: ...

def preset(name: str) -> FatigueModel: ...
def preset_names() -> List[str]: ...

class ModelError(ValueError):
    """A problem in a model file: str(e) is 'FILE:LINE: FIELD: MESSAGE'."""
    file: str
    line: int
    field: str
    message: str

class OsimError(ValueError):
    """A problem in an OpenSim .osim file: str(e) is 'FILE:LINE: <Element name="x">: message'."""

class Body:
    name: str
    mass: float
    center_of_mass: _Vec3
    inertia: List[_Vec3]
    points: Dict[str, _Vec3]
    line: int

class Joint:
    name: str
    type: str
    parent: str
    child: str
    initial_angles: List[float]
    initial_rates: List[float]
    coordinate_names: List[str]
    motions: List[str]
    ranges: List[Optional[Tuple[float, float]]]
    line: int

class Driver:
    name: str
    joint: str
    coordinate: int
    bounded_effort: bool
    eps: float
    motion: str
    line: int
    def angle(self, t: float, derivative: int = 0) -> float: ...

class Load:
    name: str
    body: str
    point: _Vec3
    force: _Vec3
    frame: str
    line: int

class Muscle:
    name: str
    max_isometric_force: float
    optimal_fiber_length: float
    tendon_slack_length: float
    pennation_angle_at_optimal: float
    max_contraction_velocity: float
    specific_tension: float
    fatigue: FatigueModel
    fatigue_preset: str
    initial_state: List[float]
    path: List[Tuple[str, _Vec3]]
    line: int

class Model:
    """A checked model description (read-only; SI units and radians)."""
    name: str
    description: str
    source: str
    gravity: _Vec3
    bodies: List[Body]
    joints: List[Joint]
    drivers: List[Driver]
    loads: List[Load]
    muscles: List[Muscle]
    coordinates: List[str]
    topology: str
    analysis: Dict[str, Any]
    def joint_coordinates(self, joint: str) -> List[str]: ...

def load_model(path: _Path) -> Model: ...
def parse_model(text: str, source: str = "<string>") -> Model: ...
def available_formulations() -> List[str]: ...
def bundled_model_files() -> List[str]: ...

class Result(Mapping[str, npt.NDArray[np.float64]]):
    """Columns (named as in the CLI's CSV) -> float64 arrays, and the run's summary."""
    kind: str
    formulation: str
    labels: List[str]
    units: List[str]
    data: npt.NDArray[np.float64]
    columns: Dict[str, npt.NDArray[np.float64]]
    summary: Dict[str, Any]
    wall_time: float
    @property
    def time(self) -> npt.NDArray[np.float64]: ...
    @property
    def status(self) -> str: ...
    @property
    def endurance_time(self) -> Optional[float]: ...
    @property
    def reason(self) -> str: ...
    @property
    def interrupted(self) -> bool: ...
    def __getitem__(self, name: str) -> npt.NDArray[np.float64]: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def to_pandas(self) -> Any: ...
    def write(self, csv: _Path = "", sto: _Path = "") -> None: ...

class ValidationResult:
    models: List[Dict[str, Any]]
    passed: bool
    summary: Dict[str, Any]
    report: Optional[Dict[str, Any]]
    interrupted: bool
    @property
    def checks(self) -> List[Dict[str, Any]]: ...
    def to_pandas(self) -> Any: ...

class Interrupted(KeyboardInterrupt):
    result: Any
    def __init__(self, result: Any) -> None: ...

class SolverFailure(RuntimeError):
    result: Result
    def __init__(self, message: str, result: Result) -> None: ...

def ida(model: Union[Model, _Path], formulation: Optional[str] = None, until_failure: bool = True,
        rate: Optional[float] = None, duration: Optional[float] = None, max_time: Optional[float] = None,
        progress: _Progress = False, inject_solver_failure_at_frame: Optional[int] = None) -> Result: ...
def simulate(model: Union[Model, _Path], formulation: Optional[str] = None, duration: Optional[float] = None,
             rate: Optional[float] = None, accuracy: float = 1e-8, progress: _Progress = False) -> Result: ...
def validate(models: Optional[Iterable[_Path]] = None, groups: Optional[Iterable[str]] = None,
             out: Optional[_Path] = None, fda_duration: Optional[float] = None, fda_accuracy: Optional[float] = None,
             so_frame_rate: Optional[float] = None, so_max_span: Optional[float] = None,
             progress: _Progress = False) -> ValidationResult: ...
