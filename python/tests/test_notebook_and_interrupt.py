"""Notebooks see pictures; Ctrl-C interrupts a long computation at once."""

import _thread
import json
import threading
import time

import pytest

import polybound
from conftest import Cli


def test_grasp_and_reports_show_the_command_lines_pictures(tmp_path):
    path = "fixtures/paper/example3.json"
    g = polybound.Grasp.load(path)
    Cli(["plot", path, "--view", "grasp", "-o", tmp_path / "g.svg"])
    Cli(["plot", path, "--view", "nu", "-o", tmp_path / "nu.svg"])
    assert g._repr_svg_() == (tmp_path / "g.svg").read_text()
    r = g.bound()
    assert r._repr_svg_() == (tmp_path / "nu.svg").read_text()
    html = r._repr_html_()
    assert html.startswith("<pre>") and "polyhedral bound" in html and "<svg" in html
    c = polybound.Grasp.load("fixtures/signoff/milling-fixture-clamp-1kN-fails.json").check()
    assert "<svg" in c._repr_svg_() and not c.passes


def test_a_picture_that_plot_refuses_shows_nothing_instead_of_raising():
    g = polybound.Grasp.load("fixtures/stiffness/example3-intervals.json")
    assert g._repr_svg_() is None
    assert g.bound()._repr_svg_() is None


def big_ring(k: int) -> str:
    import math
    contacts = []
    for i in range(k):
        a = 2 * math.pi * i / k
        x, y = round(60 * math.cos(a), 4), round(60 * math.sin(a), 4)
        contacts.append({"position": [f"{x:.4f}", f"{y:.4f}"],
                         "normal": [f"{-x:.4f}", f"{-y:.4f}"]})
    return json.dumps({"contacts": contacts, "friction": "0.3",
                       "wrench": ["12.5", "-40.25", "310.75"]})


def test_ctrl_c_interrupts_a_long_computation():
    g = polybound.Grasp.from_json(big_ring(24))
    timer = threading.Timer(0.3, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        g.bound(route="x") if False else g.bound()  # the full report: many seconds
        pytest.fail("the computation finished before the interrupt; make the grasp larger")
    assert time.monotonic() - start < 2.0
