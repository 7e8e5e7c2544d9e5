"""Exact values: the converters keep every input exact (strings, Fraction, ints, floats at
their binary value) and warn about floats that look like rounded decimals; QSqrt reads,
prints, compares and computes exactly."""

import math
import warnings
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import assume, given, strategies as st

import polybound
from polybound import QSqrt
from polybound._exact import _looks_rounded, exact_text, is_exact_text, parse_value

fractions_ = st.fractions(max_denominator=10**12)
squarefree = st.sampled_from([2, 3, 5, 6, 7, 10, 11, 13, 30])


@given(fractions_)
def test_fraction_text_round_trips(q):
    assert Fraction(exact_text(q, "x")) == q
    assert parse_value(exact_text(q, "x")) == q


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_a_float_is_written_as_its_exact_binary_value(x):
    assert Fraction(exact_text(x, "x")) == Fraction(x)
    assert Fraction(exact_text(np.float64(x), "x")) == Fraction(x)


@given(st.integers(min_value=-10**30, max_value=10**30))
def test_integers_stay_integers(n):
    assert exact_text(n, "x") == str(n)
    if abs(n) < 2**63:
        assert exact_text(np.int64(n), "x") == str(n)


def test_rounded_decimals_are_recognised():
    # 0.1, 0.3 and 1e-3 are not their decimals; 0.5, 0.25 and 3.0 are exactly
    assert all(_looks_rounded(x) for x in (0.1, 0.3, 1e-3, 120.0001))
    assert not any(_looks_rounded(x) for x in (0.5, 0.25, 3.0, -2.0, 2.0**-30))
    # 1/3 prints with 16 digits: nobody typed it, so no warning
    assert not _looks_rounded(1 / 3)


@given(st.floats(allow_nan=False, allow_infinity=False, width=64))
def test_the_warning_fires_exactly_when_the_short_decimal_differs(x):
    import re

    short = repr(x)
    differs = Fraction(short) != Fraction(x)
    digits = len(re.sub(r"[^0-9]", "", short.split("e")[0]).lstrip("0"))
    assert _looks_rounded(x) == (differs and digits <= 15)


def test_from_arrays_warns_once_and_keeps_the_binary_value():
    with pytest.warns(polybound.InexactFloatWarning, match=r"friction: the float 0.3") as w:
        g = polybound.Grasp.from_arrays([[0, -1], [0, 1], [-1, 0]], [[0, 1], [0, -1], [1, 0]],
                                        friction=0.3, wrench=[0.1, 0, 0])
    assert len(w) == 1 and "1 more" in str(w[0].message)
    d = g.to_dict()
    assert Fraction(d["friction"]) == Fraction(0.3) != Fraction(3, 10)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        g2 = polybound.Grasp.from_arrays(np.array([[0, -1], [0, 1], [-1, 0]]),
                                         np.array([[0.0, 1.0], [0.0, -1.0], [1.0, 0.0]]),
                                         friction="0.3", wrench=[Fraction(1, 10), 0, 0])
    assert g2.to_dict()["friction"] == "0.3"


def test_strings_decimals_and_qsqrt_go_through_unchanged():
    assert exact_text("sqrt(3)/2", "x") == "sqrt(3)/2"
    assert exact_text(Decimal("0.1000"), "x") == "0.1000"
    assert exact_text(QSqrt(Fraction(1, 2), -3, 3), "x") == "1/2-3*sqrt(3)"


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), True, None, object()])
def test_non_numbers_are_input_errors_naming_the_field(bad):
    with pytest.raises(polybound.InputError, match=r"^x: "):
        exact_text(bad, "x")


@given(fractions_, fractions_, squarefree)
def test_qsqrt_text_round_trips(a, b, d):
    q = QSqrt(a, b, d)
    assert QSqrt.parse(str(q), d) == q
    assert parse_value(str(q)) == q
    assert is_exact_text(str(q))


@given(fractions_, fractions_, squarefree)
def test_qsqrt_sign_agrees_with_floats_away_from_zero(a, b, d):
    q = QSqrt(a, b, d)
    f = float(a) + float(b) * math.sqrt(d)
    assume(abs(f) > 1e-9 * (abs(float(a)) + abs(float(b)) * math.sqrt(d) + 1))
    assert q.sign() == (1 if f > 0 else -1)


@given(fractions_, fractions_, fractions_, fractions_, squarefree)
def test_qsqrt_field_operations_are_exact(a, b, c, e, d):
    x, y = QSqrt(a, b, d), QSqrt(c, e, d)
    assert (x + y) - y == x
    assert (x * y) == (y * x)
    if y != 0:
        assert (x / y) * y == x
    assert (x < y) == ((x - y).sign() < 0)


def test_qsqrt_sign_of_exact_ties():
    # 3 - sqrt(9) is not in the field (9 is a square); 2 - sqrt(4)... use a² = b²d exactly
    assert QSqrt(0, 0, 2).sign() == 0
    assert QSqrt(Fraction(3), -1, 7).sign() == 1  # 9 > 7
    assert QSqrt(Fraction(2), -1, 5).sign() == -1  # 4 < 5


def test_qsqrt_parse_needs_the_field_for_a_rational():
    with pytest.raises(ValueError, match="give d"):
        QSqrt.parse("1/2")
    assert QSqrt.parse("-1/2*sqrt(3)") == QSqrt(0, Fraction(-1, 2), 3)
    assert QSqrt.parse("2-sqrt(5)") == QSqrt(2, -1, 5)


def test_qsqrt_refuses_non_square_free_radicands():
    with pytest.raises(ValueError):
        QSqrt(1, 1, 4)


def test_report_values_are_exact_numbers():
    r = polybound.Grasp.load("fixtures/paper/example3.json").bound()
    assert r.field == "Q(sqrt(3))"
    values = {v for row in r.vertices for v in row}
    assert any(isinstance(v, QSqrt) for v in values)
    assert all(isinstance(v, (Fraction, QSqrt)) for v in values)
    a = r.to_numpy()
    assert a.shape == (len(r.vertices), 6)
    assert np.allclose(a, [[float(v) for v in row] for row in r.vertices])
    # names and sign vectors stay text
    assert all(isinstance(p.signs, str) for p in r.pieces)
    assert r.coordinates[0] == "t1"
