"""Exact numbers: values in Q (``fractions.Fraction``) and in Q(sqrt d) (:class:`QSqrt`),
reading them from reports and writing inputs exactly (docs/python.md, "Numbers")."""

from __future__ import annotations

import math
import numbers
import re
import warnings
from decimal import Decimal
from fractions import Fraction
from typing import Union

__all__ = ["QSqrt", "InexactFloatWarning", "parse_value", "exact_text", "Exact"]

_RATIONAL = r"-?\d+(?:/\d+)?"
_RATIONAL_RE = re.compile(rf"^{_RATIONAL}$")
# The report grammar of a Q(sqrt d) value (the Rust Display of `Quadratic`): `a`,
# `b*sqrt(d)`, `sqrt(d)`, `a+b*sqrt(d)`, `a-b*sqrt(d)`, with b a positive rational after
# the sign.
_QSQRT_RE = re.compile(
    rf"^(?:(?P<a>{_RATIONAL})(?P<op>[+-])|(?P<neg>-))?(?:(?P<b>\d+(?:/\d+)?)\*)?sqrt\((?P<d>\d+)\)$"
)


class InexactFloatWarning(UserWarning):
    """A float was taken at its exact binary value, which differs from the short decimal it
    prints as (``0.1`` is 3602879701896397/36028797018963968, not 1/10). Pass the decimal as
    a string (``"0.1"``) or a ``Fraction`` to mean it exactly."""


def _squarefree(d: int) -> bool:
    if d < 2:
        return False
    f = 2
    while f * f <= d:
        if d % (f * f) == 0:
            return False
        f += 1
    return True


class QSqrt:
    """An exact number a + b·sqrt(d) of Q(sqrt d), with a and b rational and d > 1
    square-free: the values of reports computed in Q(sqrt d).

    ``float(x)`` gives the nearest double; ``str(x)`` the report's (and the input's)
    grammar, e.g. ``1/2-3/4*sqrt(3)``. Comparison, ``+``, ``-``, ``*`` and ``/`` with
    numbers of the same field (and with ``int`` and ``Fraction``) are exact.
    """

    __slots__ = ("a", "b", "d")

    def __init__(self, a, b=0, d: int = 2):
        a, b = Fraction(a), Fraction(b)
        d = int(d)
        if not _squarefree(d):
            raise ValueError(f"QSqrt: d = {d} must be a square-free integer > 1")
        object.__setattr__(self, "a", a)
        object.__setattr__(self, "b", b)
        object.__setattr__(self, "d", d)

    def __setattr__(self, name, value):
        raise AttributeError("QSqrt is immutable")

    @classmethod
    def parse(cls, text: str, d: "int | None" = None) -> "QSqrt":
        """Reads the report grammar: ``b*sqrt(d)``, ``a+b*sqrt(d)``, ``a-b*sqrt(d)``, and a
        plain rational ``a`` when the field's ``d`` is given."""
        text = text.strip()
        if _RATIONAL_RE.match(text):
            if d is None:
                raise ValueError(f"{text!r} is rational: give d to read it as a QSqrt")
            return cls(Fraction(text), 0, d)
        m = _QSQRT_RE.match(text)
        if not m:
            raise ValueError(f"not a value a+b*sqrt(d): {text!r}")
        b = Fraction(m.group("b") or 1)
        if m.group("op") == "-" or m.group("neg"):
            b = -b
        return cls(Fraction(m.group("a") or 0), b, int(m.group("d")))

    def _coerce(self, other):
        if isinstance(other, QSqrt):
            if other.d != self.d and other.b != 0 and self.b != 0:
                raise ValueError(f"sqrt({self.d}) and sqrt({other.d}) are different fields")
            return other
        if isinstance(other, (int, Fraction)):
            return QSqrt(other, 0, self.d)
        return None

    def sign(self) -> int:
        """-1, 0 or 1, exactly (the squaring rules: a + b·sqrt(d) > 0 iff ...)."""
        a, b, d = self.a, self.b, self.d
        sa = (a > 0) - (a < 0)
        sb = (b > 0) - (b < 0)
        if sb == 0:
            return sa
        if sa == 0 or sa == sb:
            return sb
        # opposite signs: compare a² with b²d
        c = a * a - b * b * d
        return sa if c > 0 else (sb if c < 0 else 0)

    def __float__(self) -> float:
        return float(self.a) + float(self.b) * math.sqrt(self.d)

    def __add__(self, o):
        o = self._coerce(o)
        return NotImplemented if o is None else QSqrt(self.a + o.a, self.b + o.b, self.d)

    __radd__ = __add__

    def __neg__(self):
        return QSqrt(-self.a, -self.b, self.d)

    def __sub__(self, o):
        o = self._coerce(o)
        return NotImplemented if o is None else self + (-o)

    def __rsub__(self, o):
        o = self._coerce(o)
        return NotImplemented if o is None else o + (-self)

    def __mul__(self, o):
        o = self._coerce(o)
        if o is None:
            return NotImplemented
        return QSqrt(
            self.a * o.a + self.b * o.b * self.d, self.a * o.b + self.b * o.a, self.d
        )

    __rmul__ = __mul__

    def __truediv__(self, o):
        o = self._coerce(o)
        if o is None:
            return NotImplemented
        n = o.a * o.a - o.b * o.b * o.d
        if n == 0:
            raise ZeroDivisionError("division by zero in Q(sqrt d)")
        return self * QSqrt(o.a / n, -o.b / n, self.d)

    def __rtruediv__(self, o):
        o = self._coerce(o)
        return NotImplemented if o is None else o / self

    def _cmp(self, o):
        o = self._coerce(o)
        return None if o is None else (self - o).sign()

    def __eq__(self, o):
        c = self._cmp(o)
        return NotImplemented if c is None else c == 0

    def __lt__(self, o):
        c = self._cmp(o)
        return NotImplemented if c is None else c < 0

    def __le__(self, o):
        c = self._cmp(o)
        return NotImplemented if c is None else c <= 0

    def __gt__(self, o):
        c = self._cmp(o)
        return NotImplemented if c is None else c > 0

    def __ge__(self, o):
        c = self._cmp(o)
        return NotImplemented if c is None else c >= 0

    def __hash__(self):
        return hash(self.a) if self.b == 0 else hash((self.a, self.b, self.d))

    def __str__(self) -> str:
        def rat(q: Fraction) -> str:
            return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"

        if self.b == 0:
            return rat(self.a)
        mag = abs(self.b)
        root = f"sqrt({self.d})" if mag == 1 else f"{rat(mag)}*sqrt({self.d})"
        if self.a == 0:
            return ("-" if self.b < 0 else "") + root
        return rat(self.a) + ("-" if self.b < 0 else "+") + root

    def __repr__(self) -> str:
        return f"QSqrt('{self}')"


Exact = Union[Fraction, QSqrt]


def parse_value(text: str) -> Exact:
    """A report's exact value: ``Fraction`` for Q, :class:`QSqrt` where sqrt appears."""
    if _RATIONAL_RE.match(text):
        return Fraction(text)
    return QSqrt.parse(text)


def is_exact_text(text: str) -> bool:
    """Whether a report string is an exact value (and not a name, a sign vector or a decimal
    approximation)."""
    return bool(_RATIONAL_RE.match(text) or _QSQRT_RE.match(text))


def _looks_rounded(x: float) -> bool:
    """Whether the float prints as a short decimal that it does not equal exactly (0.1): the
    user most likely meant the decimal."""
    r = repr(x)
    digits = len(re.sub(r"[^0-9]", "", r.split("e")[0]).lstrip("0"))
    return digits <= 15 and Fraction(r) != Fraction(x)


class _Floats:
    """Collects the inexact floats of one conversion, for one warning."""

    def __init__(self):
        self.first = None
        self.count = 0

    def note(self, where: str, x: float):
        if self.first is None:
            self.first = (where, x)
        self.count += 1

    def warn(self, stacklevel: int = 3):
        if self.first is None:
            return
        where, x = self.first
        q = Fraction(x)
        more = f" (and {self.count - 1} more float(s) like it)" if self.count > 1 else ""
        warnings.warn(
            f"{where}: the float {x!r} is taken exactly as its binary value "
            f"{q.numerator}/{q.denominator}, not as {repr(x)}{more}; pass {str(repr(x))!r} "
            f"(a string) or Fraction({str(repr(x))!r}) to mean the decimal exactly",
            InexactFloatWarning,
            stacklevel=stacklevel,
        )


def exact_text(x, where: str, floats: "_Floats | None" = None) -> str:
    """One input value as exact text for the reader: strings are kept (the reader parses
    fractions, decimals, scientific notation and sqrt terms exactly), ``int``, ``Fraction``,
    ``Decimal`` and :class:`QSqrt` are written exactly, and a float (Python or numpy) is
    written as its exact binary value, noting it in ``floats`` when it looks like a rounded
    decimal. ``where`` names the field in errors."""
    from ._native import InputError

    if isinstance(x, bool):
        raise InputError(f"{where}: expected a number, got a boolean")
    if isinstance(x, str):
        return x
    if isinstance(x, QSqrt):
        return str(x)
    if isinstance(x, Fraction):
        return str(x)
    if isinstance(x, numbers.Integral):
        return str(int(x))
    if isinstance(x, Decimal):
        if not x.is_finite():
            raise InputError(f"{where}: {x} is not a finite number")
        return str(x)
    if isinstance(x, numbers.Real):
        f = float(x)
        if not math.isfinite(f):
            raise InputError(f"{where}: {f} is not a finite number")
        if floats is not None and _looks_rounded(f):
            floats.note(where, f)
        q = Fraction(f)
        return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"
    raise InputError(f"{where}: expected a number, got {type(x).__name__}")
