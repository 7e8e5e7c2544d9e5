"""Shared helpers of the Python tests: the repository, its fixtures, and the command line
binary the package is compared with (built by `cargo test`/`cargo build`; POLYBOUND_BIN
overrides)."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def binary() -> pathlib.Path:
    if os.environ.get("POLYBOUND_BIN"):
        b = pathlib.Path(os.environ["POLYBOUND_BIN"])
        return b if b.is_absolute() else ROOT / b
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    if not target.is_absolute():
        target = ROOT / target
    return target / "debug" / "polybound"


BIN = binary()


def fixtures():
    """Every grasp file of the repository (not the certificates or expected outputs)."""
    files = sorted(
        p for d in ("fixtures", "fixtures3d") for p in (ROOT / d).rglob("*.json")
        if "certificate" not in p.name.lower() and "expected" not in p.name.lower()
    )
    assert len(files) >= 20, files
    return [p.relative_to(ROOT) for p in files]


class Cli:
    """The command line's answer: exit code, stdout, and the error message (stderr
    without the `polybound: ` prefix)."""

    def __init__(self, args, env=None):
        if not BIN.exists():
            pytest.fail(f"{BIN} is missing: build the command line first (cargo build)")
        p = subprocess.run([str(BIN), *map(str, args)], cwd=ROOT, capture_output=True,
                           text=True, env=env)
        self.code = p.returncode
        self.out = p.stdout
        self.error = p.stderr.strip().removeprefix("polybound: ") if p.returncode == 2 else None


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    # file names in messages are relative to the repository, as in the CLI runs above
    monkeypatch.chdir(ROOT)
