# The interface of the polybound package (docs/python.md). Exact values are Fraction (in Q)
# or QSqrt (in Q(sqrt d)); every report's to_json() is the command line's JSON report.

import os
from fractions import Fraction
from typing import Any, Iterable, KeysView, List, Optional, Sequence, Union

import numpy as np

__version__: str

Exact = Union[Fraction, "QSqrt"]
# What an input number may be: kept exact (floats at their binary value, with a warning when
# they look like a rounded decimal).
Number = Union[str, int, Fraction, "QSqrt", float, np.number[Any]]
Rows = Union[Sequence[Sequence[Number]], np.ndarray[Any, Any]]
Vector = Union[Sequence[Number], np.ndarray[Any, Any]]
PathLike = Union[str, "os.PathLike[str]"]

class PolyboundError(Exception): ...
class InputError(PolyboundError):
    """Invalid input; the message names the input and the field, as the CLI's does."""
class LimitError(PolyboundError):
    """A resource guard refused the computation; the message says what to do instead."""
class InternalError(PolyboundError): ...
class InexactFloatWarning(UserWarning): ...

class QSqrt:
    """a + b·sqrt(d), exact."""
    a: Fraction
    b: Fraction
    d: int
    def __init__(self, a: Union[int, Fraction, str], b: Union[int, Fraction, str] = ..., d: int = ...) -> None: ...
    @classmethod
    def parse(cls, text: str, d: Optional[int] = ...) -> QSqrt: ...
    def sign(self) -> int: ...
    def __float__(self) -> float: ...
    def __add__(self, o: Union[QSqrt, int, Fraction]) -> QSqrt: ...
    def __radd__(self, o: Union[QSqrt, int, Fraction]) -> QSqrt: ...
    def __sub__(self, o: Union[QSqrt, int, Fraction]) -> QSqrt: ...
    def __rsub__(self, o: Union[QSqrt, int, Fraction]) -> QSqrt: ...
    def __mul__(self, o: Union[QSqrt, int, Fraction]) -> QSqrt: ...
    def __rmul__(self, o: Union[QSqrt, int, Fraction]) -> QSqrt: ...
    def __truediv__(self, o: Union[QSqrt, int, Fraction]) -> QSqrt: ...
    def __rtruediv__(self, o: Union[QSqrt, int, Fraction]) -> QSqrt: ...
    def __neg__(self) -> QSqrt: ...
    def __lt__(self, o: Union[QSqrt, int, Fraction]) -> bool: ...
    def __le__(self, o: Union[QSqrt, int, Fraction]) -> bool: ...
    def __gt__(self, o: Union[QSqrt, int, Fraction]) -> bool: ...
    def __ge__(self, o: Union[QSqrt, int, Fraction]) -> bool: ...

def parse_value(text: str) -> Exact: ...

class Record:
    """A JSON object of a report; fields as attributes (exact values as Fraction/QSqrt)."""
    raw: dict[str, Any]
    def __getattr__(self, name: str) -> Any: ...
    def __getitem__(self, name: str) -> Any: ...
    def __contains__(self, name: str) -> bool: ...
    def keys(self) -> KeysView[str]: ...

class Report(Record):
    exit_code: int
    # fields every report has
    engine: str
    field: str
    def to_json(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...
    def text(self) -> str: ...
    def _repr_svg_(self) -> Optional[str]: ...
    def _repr_html_(self) -> str: ...

class BoundReport(Report):
    contacts: int
    coordinates: List[str]
    kernel_dimension: int
    topes: int
    interior_quadrants: int
    rank: int
    min_norm_solution: List[Exact]
    wrenches: List[List[Exact]]
    wrench_choice: str
    @property
    def vertices(self) -> List[List[Exact]]: ...
    @property
    def pieces(self) -> List[Record]: ...
    def to_numpy(self) -> np.ndarray[Any, np.dtype[np.float64]]: ...

class BoundSummary(Report):
    contacts: int
    vertex_count: int
    min: List[Exact]
    max: List[Exact]
    def to_numpy(self) -> np.ndarray[Any, np.dtype[np.float64]]: ...

class CheckReport(Report):
    verdict: str
    contacts: Any  # per-contact records (the full report), or the count (the summary)
    min_preload_scale: Optional[Exact]
    max_preload_scale: Optional[Exact]
    witness: Optional[Record]
    preload_given: bool
    vertex_count: int
    violations: int
    certificate: Optional[str]
    @property
    def passes(self) -> bool: ...

class CheckSummary(CheckReport):
    extremes: List[Record]
    wrench_vertices: int

class PreloadReport(Report):
    objective: str
    given_preload: Optional[List[List[Exact]]]
    min_preload_scale: Optional[Exact]
    scaled_preload: Optional[List[List[Exact]]]
    requirements: List[Record]
    optimal: Record
    @property
    def feasible(self) -> bool: ...
    @property
    def value(self) -> Optional[Exact]: ...
    def preload_forces(self) -> np.ndarray[Any, np.dtype[np.float64]]: ...

class ResponseReport(Report):
    sigma: List[Exact]
    motion: List[Exact]
    force_change: List[Exact]
    signs: str
    in_bound: bool
    tope: Optional[str]
    def to_numpy(self) -> np.ndarray[Any, np.dtype[np.float64]]: ...

class VerifyReport(Report):
    reason: Optional[str]
    verdict: str
    @property
    def valid(self) -> bool: ...

class SweepResult(Record):
    name: str
    verdict: str
    min_preload_scale: Optional[Exact]
    vertex_count: int
    seconds: float
    error: str
    def __init__(self, line: str) -> None: ...
    @classmethod
    def from_line(cls, line: str) -> SweepResult: ...
    @property
    def passes(self) -> bool: ...
    def to_json(self) -> str: ...
    def same_result(self, other: SweepResult) -> bool: ...

class Grasp:
    """A validated grasp; the commands are its methods."""
    name: str
    dimension: int
    def __init__(self, text: str, name: str = ...) -> None: ...
    @classmethod
    def load(cls, path: PathLike) -> Grasp: ...
    @classmethod
    def from_json(cls, document: Union[str, dict[str, Any]], name: str = ...) -> Grasp: ...
    @classmethod
    def from_arrays(
        cls,
        positions: Rows,
        normals: Rows,
        *,
        friction: Union[Number, Sequence[Optional[Number]], None] = ...,
        wrench: Optional[Vector] = ...,
        wrenches: Optional[Rows] = ...,
        wrench_box: Union[tuple[Vector, Vector], dict[str, Vector], None] = ...,
        force: Optional[Vector] = ...,
        at: Optional[Vector] = ...,
        preload: Union[Rows, Sequence[dict[str, Any]], None] = ...,
        stiffness: Optional[Sequence[dict[str, Any]]] = ...,
        stiffness_ratio: Optional[Number] = ...,
        frictionless: Optional[Sequence[Optional[bool]]] = ...,
        tangents: Optional[Sequence[Optional[Rows]]] = ...,
        friction_pyramid: Optional[int] = ...,
        name: Optional[str] = ...,
    ) -> Grasp: ...
    @property
    def contacts(self) -> int: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...
    def bound(self, *, engine: str = ..., algorithm: str = ..., wrench_vertex: Optional[int] = ...,
              whole_set: bool = ..., summary: bool = ...) -> Union[BoundReport, BoundSummary]: ...
    def check(self, *, engine: str = ..., summary: bool = ..., route: str = ...,
              certificate: bool = ...) -> Union[CheckReport, CheckSummary]: ...
    def preload(self, *, objective: str = ..., engine: str = ..., route: str = ...) -> PreloadReport: ...
    def response(self, stiffness: Optional[Vector] = ..., *,
                 wrench_vertex: Optional[int] = ...) -> ResponseReport: ...
    def plot(self, views: Optional[Sequence[str]] = ..., *, basis: str = ...,
             wrench_vertex: Optional[int] = ...) -> str: ...
    def _repr_svg_(self) -> Optional[str]: ...

def verify(certificate: Union[str, PathLike, CheckReport], *, name: str = ...) -> VerifyReport: ...
def sweep(layouts: Iterable[Union[PathLike, Grasp]], client: Any = ..., *, engine: str = ...,
          route: str = ..., chunk: int = ...) -> List[SweepResult]: ...
