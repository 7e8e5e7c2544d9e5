"""The package's interface: the type stubs name every public object and every parameter of
its functions and methods, the public objects are documented, and the example runs."""

import ast
import inspect
import pathlib
import runpy

import pytest

import polybound
from conftest import ROOT

STUB = pathlib.Path(polybound.__file__).with_name("__init__.pyi")


def stub_tree():
    return ast.parse(STUB.read_text())


def stub_names():
    names = set()
    for node in stub_tree().body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets if isinstance(t, ast.Name))
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return names


def test_every_public_name_is_in_the_stubs_and_documented():
    missing = set(polybound.__all__) - stub_names()
    assert not missing, missing
    for name in polybound.__all__:
        assert inspect.getdoc(getattr(polybound, name)), name


def stub_parameters(cls_name, fn_name):
    for node in stub_tree().body:
        if cls_name is None and isinstance(node, ast.FunctionDef) and node.name == fn_name:
            return node
        if isinstance(node, ast.ClassDef) and node.name == cls_name:
            for f in node.body:
                if isinstance(f, ast.FunctionDef) and f.name == fn_name:
                    return f
    raise AssertionError(f"{cls_name}.{fn_name} is not in the stubs")


def names(fn: ast.FunctionDef):
    a = fn.args
    return [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]


@pytest.mark.parametrize("cls, fn", [
    ("Grasp", "from_arrays"), ("Grasp", "from_json"), ("Grasp", "load"), ("Grasp", "bound"),
    ("Grasp", "check"), ("Grasp", "preload"), ("Grasp", "response"), ("Grasp", "plot"),
    (None, "verify"), (None, "sweep"), ("QSqrt", "parse"),
])
def test_stub_signatures_match_the_code(cls, fn):
    obj = getattr(getattr(polybound, cls), fn) if cls else getattr(polybound, fn)
    real = [p for p in inspect.signature(obj).parameters if p not in ("self", "cls")]
    stub = [n for n in names(stub_parameters(cls, fn)) if n not in ("self", "cls")]
    assert real == stub


def test_help_teaches():
    doc = inspect.getdoc(polybound.Grasp)
    assert "from_arrays" in doc and "bound()" in doc and "InputError" in doc


def test_the_example_sweeps_on_a_local_cluster_and_plots(tmp_path):
    pytest.importorskip("matplotlib")
    pytest.importorskip("distributed")
    mod = runpy.run_path(str(ROOT / "examples/sweep_side_stop.py"))
    out = tmp_path / "sweep.png"
    mod["main"](str(out))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
