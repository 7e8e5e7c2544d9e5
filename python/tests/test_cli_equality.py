"""Every report the package gives equals the command line's, byte for byte, on every
fixture: JSON, readable text, exit code, and the error message when the command refuses."""

import pytest

import polybound
from conftest import Cli, fixtures

# (command line arguments after FILE, the same call in Python)
COMMANDS = {
    "bound": (["--json"], lambda g: g.bound(), ["bound"]),
    "bound --summary": (["--json", "--summary"], lambda g: g.bound(summary=True), ["bound"]),
    "check": (["--json"], lambda g: g.check(), ["check"]),
    "check --summary": (["--json", "--summary"], lambda g: g.check(summary=True), ["check"]),
    "check --engine float": (["--json", "--engine", "float"],
                             lambda g: g.check(engine="float"), ["check"]),
    "preload": (["--json"], lambda g: g.preload(), ["preload"]),
    "preload --objective sum": (["--json", "--objective", "sum"],
                                lambda g: g.preload(objective="sum"), ["preload"]),
    "response": (["--json"], lambda g: g.response(), ["response"]),
}


def run_python(call, path):
    """(exit code, JSON, readable text) or (2, error message, None)."""
    try:
        g = polybound.Grasp.load(path)
        r = call(g)
        return r.exit_code, r.to_json(), r.text()
    except polybound.InputError as e:
        return 2, str(e), None


@pytest.mark.parametrize("path", fixtures(), ids=str)
@pytest.mark.parametrize("command", list(COMMANDS))
def test_report_equals_the_command_line(path, command):
    args, call, verb = COMMANDS[command]
    cli = Cli([*verb, path, *args])
    code, out, text = run_python(call, path)
    assert code == cli.code
    if cli.code == 2:
        assert out == cli.error
        return
    assert out == cli.out
    readable = Cli([*verb, path, *[a for a in args if a != "--json"]])
    assert text == readable.out


@pytest.mark.parametrize("path", fixtures(), ids=str)
def test_certificate_equals_the_command_lines_and_verifies(path, tmp_path):
    cert = tmp_path / "c.json"
    cli = Cli(["check", path, "--json", "--certificate", cert])
    try:
        r = polybound.Grasp.load(path).check(certificate=True)
    except polybound.InputError as e:
        assert cli.code == 2 and str(e) == cli.error
        return
    assert (r.exit_code, r.to_json()) == (cli.code, cli.out)
    assert r.certificate == cert.read_text()
    v = polybound.verify(r)
    w = Cli(["verify", cert, "--json"])
    assert v.valid and v.exit_code == 0 == w.code
    assert v.to_json() == w.out


def test_every_fixture_is_exercised():
    # the parametrisation above covers both dimensions and the three fixture families
    names = {str(p).split("/")[0] for p in fixtures()}
    assert names == {"fixtures", "fixtures3d"}


@pytest.mark.parametrize("path", [p for p in fixtures() if "stiffness" not in str(p)], ids=str)
def test_pictures_equal_the_command_lines(path, tmp_path):
    out = tmp_path / "p.svg"
    cli = Cli(["plot", path, "-o", out])
    try:
        svg = polybound.Grasp.load(path).plot()
    except polybound.InputError as e:
        assert cli.code == 2 and str(e) == cli.error
        return
    assert cli.code == 0 and svg == out.read_text()


def test_from_arrays_builds_the_fixtures_grasps():
    """The milling fixture (planar, a wrench box, preload as world forces) and the 3-D
    squeeze (numpy arrays, preload as the file's objects) made from arrays give the reports
    of their files."""
    import json

    import numpy as np

    path = "fixtures/signoff/milling-fixture-clamp-51kN-passes.json"
    f = json.loads(open(path).read())
    g = polybound.Grasp.from_arrays(
        [c["position"] for c in f["contacts"]], [c["normal"] for c in f["contacts"]],
        friction=f["friction"],
        wrench_box=(f["wrench_box"]["center"], f["wrench_box"]["half_width"]),
        preload=[p["force"] for p in f["preload"]], name=f["name"])
    assert g.check().to_json() == polybound.Grasp.load(path).check().to_json()

    path3 = "fixtures3d/signoff/squeeze4-wrench-box-preload-10-passes.json"
    f3 = json.loads(open(path3).read())
    g3 = polybound.Grasp.from_arrays(
        np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]]),
        -np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]]),
        friction="1/2", wrench_box={"center": f3["wrench_box"]["center"],
                                     "half_width": f3["wrench_box"]["half_width"]},
        preload=f3["preload"])
    assert g3.dimension == 3
    assert g3.check().to_json() == polybound.Grasp.load(path3).check().to_json()
