"""Typed reports: each wraps the command's JSON report (kept verbatim, ``to_json()``) and
gives its fields as attributes, exact values as ``Fraction`` or :class:`QSqrt`
(docs/python.md, "Reports"; the fields are those of docs/format.md)."""

from __future__ import annotations

import json
from typing import Any, Callable, List, Optional

from ._exact import is_exact_text, parse_value

__all__ = [
    "Record",
    "Report",
    "BoundReport",
    "BoundSummary",
    "CheckReport",
    "CheckSummary",
    "PreloadReport",
    "ResponseReport",
    "VerifyReport",
    "SweepResult",
]

# Report strings that are never numbers, even when they look like one.
_TEXT_KEYS = frozenset(
    {"name", "error", "reason", "verdict", "field", "engine", "objective", "cone",
     "signs", "tope", "sigma_source", "wrench_choice", "kind", "meaning", "coordinates",
     "facets", "inequality"}
)


def _convert(value: Any, key: Optional[str] = None) -> Any:
    if isinstance(value, dict):
        return Record(value)
    if isinstance(value, list):
        return [_convert(v, key) for v in value]
    if isinstance(value, str) and key not in _TEXT_KEYS and is_exact_text(value):
        return parse_value(value)
    return value


class Record:
    """A JSON object of a report with attribute access: ``r.min_normal_change``. Exact
    values are ``Fraction`` or :class:`QSqrt`; nested objects are records; ``r.raw`` is the
    object as the JSON has it (every exact value a string)."""

    __slots__ = ("raw",)

    def __init__(self, raw: dict):
        object.__setattr__(self, "raw", raw)

    def __getattr__(self, name: str) -> Any:
        raw = object.__getattribute__(self, "raw")
        if name in raw:
            return _convert(raw[name], name)
        raise AttributeError(
            f"{type(self).__name__} has no field {name!r} (fields: {', '.join(raw)})"
        )

    def __getitem__(self, name: str) -> Any:
        return self.__getattr__(name)

    def __contains__(self, name: str) -> bool:
        return name in self.raw

    def keys(self):
        """The field names, in the report's order."""
        return self.raw.keys()

    def __dir__(self):
        return list(super().__dir__()) + list(self.raw)

    def __eq__(self, other):
        return isinstance(other, Record) and self.raw == other.raw

    def __repr__(self) -> str:
        inner = ", ".join(f"{k}={self.raw[k]!r}" for k in list(self.raw)[:6])
        more = ", …" if len(self.raw) > 6 else ""
        return f"{type(self).__name__}({inner}{more})"


class Report(Record):
    """A command's report. ``to_json()`` is exactly what the command prints with
    ``--json``; ``text()`` the readable report; ``exit_code`` the command's exit code."""

    __slots__ = ("_json", "_text", "exit_code", "_svg")

    def __init__(self, text: str, exit_code: int, readable: Callable[[], str],
                 svg: Optional[Callable[[], str]] = None):
        super().__init__(json.loads(text))
        object.__setattr__(self, "_json", text)
        object.__setattr__(self, "_text", readable)
        object.__setattr__(self, "exit_code", exit_code)
        object.__setattr__(self, "_svg", svg)

    def to_json(self) -> str:
        """The command's JSON report, byte for byte."""
        return self._json

    def to_dict(self) -> dict:
        """The JSON report as a dict (exact values as strings)."""
        return json.loads(self._json)

    def text(self) -> str:
        """The command's readable report (runs the command again, without ``--json``)."""
        return self._text()

    def _repr_svg_(self):
        from ._native import PolyboundError

        if self._svg is None:
            return None
        try:
            return self._svg()
        except PolyboundError:
            return None  # a picture plot refuses (stiffness knowledge): the text shows

    def _repr_html_(self):
        svg = self._repr_svg_()
        head = f"<pre>{_escape(self.text())}</pre>"
        return head if svg is None else head + svg


def _escape(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def _numpy(rows) -> "Any":
    import numpy as np

    return np.array(
        [[float(parse_value(x)) for x in row] for row in rows], dtype=float
    ).reshape(len(rows), -1 if rows else 0)


class BoundReport(Report):
    """``polybound bound``: the polyhedral bound P̄ (its pieces and vertices)."""

    __slots__ = ()

    @property
    def vertices(self) -> List[list]:
        """The distinct vertices of P̄, each a list of 2k (3-D: 3k) exact values."""
        return _convert(self.raw["vertices"])

    @property
    def pieces(self) -> List[Record]:
        """The pieces U ∩ K̄_X: ``signs``, ``dimension``, ``facets``, ``vertices``."""
        return _convert(self.raw["pieces"])

    def to_numpy(self):
        """The vertices as a float array, one row per vertex."""
        return _numpy(self.raw["vertices"])


class BoundSummary(Report):
    """``polybound bound --summary``: counts and per-coordinate extremes of P̄."""

    __slots__ = ()

    def to_numpy(self):
        """Rows ``min`` and ``max`` of each coordinate, as floats."""
        return _numpy([self.raw["min"], self.raw["max"]])


class CheckReport(Report):
    """``polybound check``: the sign-off. ``passes``; per contact its extremes; the
    witness of a failure; ``certificate`` when one was asked for."""

    __slots__ = ("certificate",)

    def __init__(self, text, exit_code, readable, svg=None, certificate=None):
        super().__init__(text, exit_code, readable, svg)
        object.__setattr__(self, "certificate", certificate)

    @property
    def passes(self) -> bool:
        """Whether every contact stays in its cone for every wrench and stiffness."""
        return self.raw["verdict"] == "pass"


class CheckSummary(CheckReport):
    """``polybound check --summary``: the verdict, counts and per-contact extremes."""

    __slots__ = ()


class PreloadReport(Report):
    """``polybound preload``: the least scale of the file's preload, the requirements on an
    equilibrium preload, and an optimal one (``optimal.value``, ``optimal.preload``)."""

    __slots__ = ()

    @property
    def feasible(self) -> bool:
        """Whether an equilibrium preload that passes exists."""
        return bool(self.raw["optimal"]["feasible"])

    @property
    def value(self):
        """The optimal objective (max or sum of normal preloads), or None."""
        return self.optimal.value

    def preload_forces(self):
        """The optimal preload as world forces, a float array of one row per contact."""
        p = self.raw["optimal"].get("preload") or []
        return _numpy([e["force"] for e in p])


class ResponseReport(Report):
    """``polybound response``: the force change for one known stiffness (eq. 25)."""

    __slots__ = ()

    def to_numpy(self):
        """The force change y as floats."""
        import numpy as np

        return np.array([float(parse_value(x)) for x in self.raw["force_change"]])


class VerifyReport(Report):
    """``polybound verify``: whether a certificate re-derives exactly."""

    __slots__ = ()

    @property
    def valid(self) -> bool:
        return bool(self.raw["valid"])


class SweepResult(Record):
    """One layout of :func:`polybound.sweep`: the line ``check --batch`` writes for it
    (``name``, ``verdict`` — ``pass``, ``fail`` or ``error`` —, ``min_preload_scale``,
    ``vertex_count``, ``seconds``; ``error`` for an error)."""

    __slots__ = ("_line",)

    def __init__(self, line: str):
        super().__init__(json.loads(line))
        object.__setattr__(self, "_line", line)

    @classmethod
    def from_line(cls, line: str) -> "SweepResult":
        return cls(line)

    def __reduce__(self):
        return (SweepResult, (self._line,))

    @property
    def passes(self) -> bool:
        return self.raw["verdict"] == "pass"

    def to_json(self) -> str:
        """The line as ``check --batch`` writes it (without its newline)."""
        return self._line

    def same_result(self, other: "SweepResult") -> bool:
        """Equal in everything but the time taken."""
        strip = lambda r: {k: v for k, v in r.raw.items() if k != "seconds"}
        return strip(self) == strip(other)
