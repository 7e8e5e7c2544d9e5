"""``Grasp``: a validated grasp file, and the commands on it (docs/python.md)."""

from __future__ import annotations

import json
import os
from typing import Any, Optional, Sequence

from . import _native
from ._exact import QSqrt, _Floats, exact_text
from ._reports import (
    BoundReport,
    BoundSummary,
    CheckReport,
    CheckSummary,
    PreloadReport,
    ResponseReport,
)

__all__ = ["Grasp"]


def _rows(a, where: str, width: Optional[int], floats: _Floats) -> list:
    """A k×width array-like (numpy array, list of lists) as rows of exact text."""
    if hasattr(a, "tolist") and not isinstance(a, (str, bytes)):
        a = a.tolist()  # numpy: Python scalars, float64 -> float (exact value kept)
    if isinstance(a, (str, bytes)) or not hasattr(a, "__len__"):
        raise _native.InputError(f"{where}: expected a sequence of rows, got {type(a).__name__}")
    out = []
    for i, row in enumerate(a):
        if hasattr(row, "tolist"):
            row = row.tolist()
        if isinstance(row, (str, bytes)) or not hasattr(row, "__len__"):
            raise _native.InputError(f"{where}[{i}]: expected a row of numbers")
        if width is not None and len(row) != width:
            raise _native.InputError(
                f"{where}[{i}]: expected {width} numbers, got {len(row)}"
            )
        out.append([exact_text(x, f"{where}[{i}][{j}]", floats) for j, x in enumerate(row)])
    return out


def _vector(a, where: str, floats: _Floats) -> list:
    if hasattr(a, "tolist"):
        a = a.tolist()
    if isinstance(a, (str, bytes)) or not hasattr(a, "__len__"):
        raise _native.InputError(f"{where}: expected a sequence of numbers")
    return [exact_text(x, f"{where}[{j}]", floats) for j, x in enumerate(a)]


def _values(v: Any, where: str, floats: _Floats) -> Any:
    """Numbers anywhere inside dicts and lists (stiffness intervals, preload entries) as
    exact text; strings, booleans and None are kept."""
    if isinstance(v, dict):
        return {k: _values(x, f"{where}.{k}", floats) for k, x in v.items()}
    if hasattr(v, "tolist") and not isinstance(v, (str, bytes)):
        v = v.tolist()
    if isinstance(v, (list, tuple)):
        return [_values(x, f"{where}[{i}]", floats) for i, x in enumerate(v)]
    if v is None or isinstance(v, (str, bool)):
        return v
    return exact_text(v, where, floats)


class Grasp:
    """A grasp or fixture: contacts with positions, inward normals and friction, an
    external wrench (or wrench set), optionally a preload and stiffness knowledge, as in a
    grasp file (docs/format.md; three-dimensional grasps: docs/spatial.md).

    Make one with :meth:`Grasp.load` (a file), :meth:`Grasp.from_json` (a document) or
    :meth:`Grasp.from_arrays` (numpy arrays or lists). It is validated at once: an invalid
    grasp raises :class:`polybound.InputError` with the message the command line gives.

    The commands are methods, each returning a typed report whose ``to_json()`` is exactly
    the command's JSON::

        g = polybound.Grasp.load("fixtures/paper/example3.json")
        g.bound().vertices          # exact vertices of P̄
        g.check().passes            # sign-off
        g.preload().value           # least max normal preload
        g.response([1] * 6)         # the force change for one stiffness

    In a notebook a grasp shows its picture (``_repr_svg_``); so do bound and check reports.
    """

    __slots__ = ("_text", "name", "dimension")

    def __init__(self, text: str, name: str = "<grasp>"):
        if not isinstance(text, str):
            raise TypeError("Grasp(text, name): text is the grasp file's JSON text")
        self._text = text
        self.name = name
        self.dimension = 0
        #: 2 (planar) or 3 (spatial).
        self.dimension = _native.parse(text, name)

    # -- making grasps ------------------------------------------------------------------

    @classmethod
    def load(cls, path: "str | os.PathLike[str]") -> "Grasp":
        """Reads a grasp file. Errors name the file as the command line does."""
        path = os.fspath(path)
        try:
            with open(path, "rb") as f:
                data = f.read()
        except OSError as e:
            raise _native.InputError(f"{path}: cannot read: {e.strerror}") from None
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as e:
            raise _native.InputError(f"{path}: not UTF-8 text (byte {e.start})") from None
        return cls(text, path)

    @classmethod
    def from_json(cls, document: "str | dict", name: str = "<grasp>") -> "Grasp":
        """A grasp from a file's JSON text, or from a dict shaped like one (numbers in it
        are written exactly, as :meth:`from_arrays` does)."""
        if isinstance(document, str):
            return cls(document, name)
        floats = _Floats()
        doc = _values(document, "", floats) if isinstance(document, dict) else document
        floats.warn()
        return cls(json.dumps(doc, indent=1), name)

    @classmethod
    def from_arrays(
        cls,
        positions,
        normals,
        *,
        friction=None,
        wrench=None,
        wrenches=None,
        wrench_box=None,
        force=None,
        at=None,
        preload=None,
        stiffness=None,
        stiffness_ratio=None,
        frictionless=None,
        tangents=None,
        friction_pyramid: Optional[int] = None,
        name: Optional[str] = None,
    ) -> "Grasp":
        """A grasp from arrays: ``positions`` and ``normals`` k×2 (planar) or k×3 (spatial);
        ``friction`` one μ or one per contact (None: none given); one wrench form —
        ``wrench`` (3 or 6 values), ``wrenches`` (rows), ``wrench_box`` ((center,
        half_width)) or ``force`` with ``at``; ``preload`` as k world forces (rows) or as
        the file's per-contact dicts; ``stiffness`` the file's per-contact intervals;
        ``frictionless`` and ``tangents`` per contact (3-D).

        Numbers stay exact: strings (``"0.1"``, ``"1/3"``, ``"sqrt(3)/2"``), ``int``,
        ``Fraction``, ``Decimal`` and :class:`QSqrt` as they are; floats at their exact
        binary value, with an :class:`InexactFloatWarning` when a float looks like a
        rounded decimal (``0.1``). Errors name the file field each argument fills
        (``positions[i]`` is ``contacts[i].position``).
        """
        floats = _Floats()
        pos = _rows(positions, "positions", None, floats)
        nor = _rows(normals, "normals", None, floats)
        if not pos:
            raise _native.InputError("positions: expected at least one contact")
        dim = len(pos[0])
        if dim not in (2, 3):
            raise _native.InputError(f"positions[0]: expected 2 or 3 coordinates, got {dim}")
        for what, rows in (("positions", pos), ("normals", nor)):
            for i, r in enumerate(rows):
                if len(r) != dim:
                    raise _native.InputError(
                        f"{what}[{i}]: expected {dim} numbers like positions[0], got {len(r)}"
                    )
        if len(nor) != len(pos):
            raise _native.InputError(
                f"normals: expected one per contact ({len(pos)}), got {len(nor)}"
            )
        k = len(pos)
        contacts = [{"position": p, "normal": n} for p, n in zip(pos, nor)]
        doc: dict = {}
        if name is not None:
            doc["name"] = str(name)
        if dim == 3:
            doc["dimension"] = 3
        doc["contacts"] = contacts
        per_contact_mu = friction is not None and (
            hasattr(friction, "__len__") and not isinstance(friction, str)
        )
        if per_contact_mu:
            mus = friction.tolist() if hasattr(friction, "tolist") else list(friction)
            if len(mus) != k:
                raise _native.InputError(
                    f"friction: expected one per contact ({k}) or one for all, got {len(mus)}"
                )
            for i, mu in enumerate(mus):
                if mu is not None:
                    contacts[i]["friction"] = exact_text(mu, f"friction[{i}]", floats)
        elif friction is not None:
            doc["friction"] = exact_text(friction, "friction", floats)
        for flag, key in ((frictionless, "frictionless"), (tangents, "tangents")):
            if flag is None:
                continue
            seq = flag.tolist() if hasattr(flag, "tolist") else list(flag)
            if len(seq) != k:
                raise _native.InputError(f"{key}: expected one per contact ({k}), got {len(seq)}")
            for i, x in enumerate(seq):
                if x is None:
                    continue
                contacts[i][key] = bool(x) if key == "frictionless" else _rows(
                    x, f"tangents[{i}]", dim, floats
                )
        given = [n for n, v in (("wrench", wrench), ("wrenches", wrenches),
                                ("wrench_box", wrench_box), ("force", force)) if v is not None]
        if len(given) != 1:
            raise _native.InputError(
                "wrench: give exactly one of wrench, wrenches, wrench_box, force (with at)"
                + (f"; got {', '.join(given)}" if given else "")
            )
        if wrench is not None:
            doc["wrench"] = _vector(wrench, "wrench", floats)
        elif wrenches is not None:
            doc["wrenches"] = _rows(wrenches, "wrenches", None, floats)
        elif wrench_box is not None:
            if isinstance(wrench_box, dict):
                center, half = wrench_box.get("center"), wrench_box.get("half_width")
            else:
                center, half = wrench_box
            doc["wrench_box"] = {
                "center": _vector(center, "wrench_box.center", floats),
                "half_width": _vector(half, "wrench_box.half_width", floats),
            }
        else:
            if at is None:
                raise _native.InputError("at: a force needs the point it acts at (at=...)")
            doc["force"] = _vector(force, "force", floats)
            doc["at"] = _vector(at, "at", floats)
        if at is not None and force is None:
            raise _native.InputError("at: given without force")
        if preload is not None:
            entries = preload.tolist() if hasattr(preload, "tolist") else list(preload)
            doc["preload"] = [
                _values(e, f"preload[{i}]", floats) if isinstance(e, dict)
                else {"force": _vector(e, f"preload[{i}]", floats)}
                for i, e in enumerate(entries)
            ]
        if stiffness is not None:
            doc["stiffness"] = _values(stiffness, "stiffness", floats)
        if stiffness_ratio is not None:
            doc["stiffness_ratio"] = exact_text(stiffness_ratio, "stiffness_ratio", floats)
        if friction_pyramid is not None:
            doc["friction_pyramid"] = int(friction_pyramid)
        floats.warn()
        return cls(json.dumps(doc, indent=1), name or "<grasp>")

    # -- what it is ---------------------------------------------------------------------

    def to_json(self) -> str:
        """The grasp file's text (what the commands read)."""
        return self._text

    def to_dict(self) -> dict:
        return json.loads(self._text)

    @property
    def contacts(self) -> int:
        """The number of contacts."""
        return len(self.to_dict()["contacts"])

    def __reduce__(self):
        # Pickles as its text: a grasp travels to Dask workers and back unchanged.
        return (Grasp, (self._text, self.name))

    def __eq__(self, other):
        return isinstance(other, Grasp) and self._text == other._text

    def __hash__(self):
        return hash(self._text)

    def __repr__(self) -> str:
        return f"<polybound.Grasp {self.name!r}: {self.contacts} contacts, {self.dimension}-D>"

    # -- the commands -------------------------------------------------------------------

    def bound(self, *, engine: str = "exact", algorithm: str = "basis",
              wrench_vertex: Optional[int] = None, whole_set: bool = False,
              summary: bool = False) -> "BoundReport | BoundSummary":
        """``polybound bound``: the polyhedral bound P̄ on the contact-force changes."""
        run = lambda json_: _native.bound(self._text, self.name, json_, engine, algorithm,
                                          wrench_vertex, whole_set, summary)
        code, out = run(True)
        cls = BoundSummary if summary else BoundReport
        svg = None
        if self.dimension == 2 and not summary:
            svg = lambda: self.plot(["nu"], wrench_vertex=wrench_vertex)
        return cls(out, code, lambda: run(False)[1], svg)

    def check(self, *, engine: str = "exact", summary: bool = False, route: str = "auto",
              certificate: bool = False) -> "CheckReport | CheckSummary":
        """``polybound check``: does every contact stay in its friction cone for every
        wrench of the set, whatever the stiffnesses? With ``certificate=True`` the report's
        ``certificate`` is the certificate text that :func:`polybound.verify` re-checks."""
        run = lambda json_, cert: _native.check(self._text, self.name, json_, engine,
                                                summary, route, cert)
        code, out, cert = run(True, certificate)
        cls = CheckSummary if summary else CheckReport
        views = ["envelopes"]
        return cls(out, code, lambda: run(False, False)[1],
                   lambda: self.plot(views), certificate=cert)

    def preload(self, *, objective: str = "max", engine: str = "exact",
                route: str = "auto") -> PreloadReport:
        """``polybound preload``: the least scale of the grasp's preload, and an optimal
        equilibrium preload (``objective`` ``max`` or ``sum`` of the normal preloads)."""
        run = lambda json_: _native.preload(self._text, self.name, json_, engine, objective,
                                            route)
        code, out = run(True)
        return PreloadReport(out, code, lambda: run(False)[1])

    def response(self, stiffness: Optional[Sequence] = None, *,
                 wrench_vertex: Optional[int] = None) -> ResponseReport:
        """``polybound response``: the force change for one known stiffness (eq. 25), one
        value per coordinate (t1 n1 t2 n2 …; physical units; only ratios matter). Without
        ``stiffness`` the grasp's own single-valued stiffness is used."""
        sigma = None
        if stiffness is not None:
            floats = _Floats()
            sigma = ",".join(_vector(stiffness, "stiffness", floats))
            floats.warn()
        run = lambda json_: _native.response(self._text, self.name, json_, sigma,
                                             wrench_vertex)
        code, out = run(True)
        return ResponseReport(out, code, lambda: run(False)[1])

    def plot(self, views: Optional[Sequence[str]] = None, *, basis: str = "kernel",
             wrench_vertex: Optional[int] = None) -> str:
        """``polybound plot``: the picture as SVG text. ``views`` as the command's
        ``--view`` (planar: grasp, envelopes, nu; 3-D: grasp, axes, envelopes); default,
        every view that applies."""
        return _native.plot(self._text, self.name, list(views or []), basis, wrench_vertex)

    def _repr_svg_(self) -> Optional[str]:
        try:
            return self.plot(["grasp"])
        except _native.PolyboundError:
            return None  # e.g. a file with stiffness knowledge, which plot refuses
