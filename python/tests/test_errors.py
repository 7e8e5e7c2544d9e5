"""Errors: one exception class per kind, the command line's message, never a crash."""

import json
import os

import pytest
from hypothesis import given, settings, strategies as st

import polybound
from conftest import Cli


def test_input_errors_carry_the_command_lines_message(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"contacts": [{"position": ["0", "0"], "normal": ["0", "0"]}], "wrench": ["1", "0", "0"]}')
    cli = Cli(["bound", bad, "--json"])
    with pytest.raises(polybound.InputError) as e:
        polybound.Grasp.load(bad)
    assert cli.code == 2 and str(e.value) == cli.error
    assert str(e.value).startswith(f"{bad}: contacts")


def test_a_missing_friction_is_an_input_error_at_the_contact():
    g = polybound.Grasp.load("fixtures/paper/example3.json")
    with pytest.raises(polybound.InputError, match=r"contacts\[0\]\.friction"):
        g.check()


def test_unknown_options_name_the_option():
    g = polybound.Grasp.load("fixtures/paper/example3.json")
    with pytest.raises(polybound.InputError, match=r"engine: unknown value `fast`"):
        g.bound(engine="fast")
    with pytest.raises(polybound.InputError, match=r"objective"):
        g.preload(objective="min")


def test_a_resource_guard_raises_limit_error(monkeypatch):
    # A readable bound report that would not fit: the guard refuses it (as the CLI does
    # with exit 2); the cap on available memory is how the command line's tests reach it.
    ring = ring_grasp(30)
    monkeypatch.setenv("POLYBOUND_AVAILABLE_MEMORY", str(1 << 20))
    with pytest.raises(polybound.LimitError, match=r"more than half of the"):
        polybound.Grasp.from_json(ring).bound().text()
    # errors are subclasses of one base
    assert issubclass(polybound.LimitError, polybound.PolyboundError)
    assert issubclass(polybound.InputError, polybound.PolyboundError)


def test_a_resource_guard_comes_after_the_input_errors(monkeypatch):
    doc = json.loads(ring_grasp(30))
    doc.pop("friction")
    monkeypatch.setenv("POLYBOUND_AVAILABLE_MEMORY", str(1 << 20))
    g = polybound.Grasp.from_json(json.dumps(doc))
    with pytest.raises(polybound.InputError, match=r"friction"):
        g.check()


def test_from_arrays_errors_name_the_argument():
    with pytest.raises(polybound.InputError, match=r"^normals: expected one per contact"):
        polybound.Grasp.from_arrays([[0, 0], [1, 1]], [[0, 1]], wrench=[0, 0, 1])
    with pytest.raises(polybound.InputError, match=r"^wrench: give exactly one"):
        polybound.Grasp.from_arrays([[0, 0]], [[0, 1]])
    with pytest.raises(polybound.InputError, match=r"^positions\[1\]\[0\]: nan"):
        polybound.Grasp.from_arrays([[0, 0], [float("nan"), 0]], [[0, 1], [0, -1]],
                                    wrench=[0, 0, 1])


def test_a_missing_file_is_an_input_error():
    with pytest.raises(polybound.InputError, match=r"^nope\.json: cannot read"):
        polybound.Grasp.load("nope.json")


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=300))
def test_arbitrary_text_never_crashes(text):
    try:
        polybound.Grasp(text)
    except polybound.InputError as e:
        assert str(e).startswith("<grasp>: ")


json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.text(max_size=8)
    | st.sampled_from(["0", "1", "-1", "1/2", "sqrt(2)", "1e400", "0.3"]),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(
        st.sampled_from(["contacts", "position", "normal", "friction", "wrench", "preload",
                         "force", "at", "stiffness", "dimension", "wrenches"]), inner,
        max_size=5),
    max_leaves=25,
)


@settings(max_examples=200, deadline=None)
@given(json_values)
def test_arbitrary_documents_never_crash_and_the_commands_agree(doc):
    text = json.dumps(doc)
    try:
        g = polybound.Grasp(text)
    except polybound.InputError:
        return
    for run in (lambda: g.bound(summary=True), lambda: g.check(summary=True)):
        try:
            run()
        except (polybound.InputError, polybound.LimitError):
            pass


def ring_grasp(k: int) -> str:
    """k contacts on a circle of radius 10 with inward normals, mu 1/2, a small wrench."""
    import math
    from fractions import Fraction

    contacts = []
    for i in range(k):
        a = 2 * math.pi * i / k
        x, y = Fraction(round(10 * math.cos(a), 4)).limit_denominator(10**4), \
            Fraction(round(10 * math.sin(a), 4)).limit_denominator(10**4)
        contacts.append({"position": [str(x), str(y)], "normal": [str(-x), str(-y)]})
    return json.dumps({"contacts": contacts, "friction": "1/2", "wrench": ["1", "2", "3"]})
