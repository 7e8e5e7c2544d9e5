"""polybound: exact polyhedral bounds on the indeterminate contact forces of fixtures and
grasps (Rimon, Burdick & Omata, IEEE T-RO 2005), and certified sign-off.

    >>> import polybound
    >>> g = polybound.Grasp.load("fixtures/paper/example3.json")
    >>> r = g.bound()
    >>> len(r.vertices)
    16

Every number is exact: reports give ``fractions.Fraction`` (in Q) or :class:`QSqrt` (in
Q(sqrt d)); each report's ``to_json()`` is the command line's JSON report byte for byte.
Start with :class:`Grasp`; many layouts at once: :func:`sweep`; certificates:
:func:`verify`. The guide is docs/python.md.
"""

from __future__ import annotations

import os

from . import _native, _reports
from ._exact import InexactFloatWarning, QSqrt, parse_value
from ._grasp import Grasp
from ._native import InputError, InternalError, LimitError, PolyboundError
from ._reports import (
    BoundReport,
    BoundSummary,
    CheckReport,
    CheckSummary,
    PreloadReport,
    Record,
    Report,
    ResponseReport,
    SweepResult,
    VerifyReport,
)
from ._sweep import sweep

__version__ = _native.version()

__all__ = [
    "Grasp",
    "sweep",
    "verify",
    "QSqrt",
    "parse_value",
    "InexactFloatWarning",
    "PolyboundError",
    "InputError",
    "LimitError",
    "InternalError",
    *_reports.__all__,
]


def verify(certificate, *, name: str = "<certificate>") -> VerifyReport:
    """``polybound verify``: re-checks a certificate (its text, a path, or a
    :class:`CheckReport` made with ``certificate=True``) exactly and independently of the
    sign-off that wrote it. ``valid`` is the verdict; ``reason`` the first mismatch."""
    if isinstance(certificate, CheckReport):
        if certificate.certificate is None:
            raise InputError(f"{name}: this report has no certificate: check(certificate=True)")
        text = certificate.certificate
    elif isinstance(certificate, os.PathLike) or (
        isinstance(certificate, str) and not certificate.lstrip().startswith("{")
    ):
        name = os.fspath(certificate)
        try:
            with open(name, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise InputError(f"{name}: cannot read: {e.strerror}") from None
    else:
        text = certificate
    run = lambda json_: _native.verify(text, name, json_)
    code, out = run(True)
    return VerifyReport(out, code, lambda: run(False)[1])
