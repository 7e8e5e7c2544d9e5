"""Sweeps: `polybound.sweep` returns exactly the lines of `check --batch` (but for the time
taken), in input order, locally and on a Dask cluster."""

import json
import pickle

import pytest

import polybound
from conftest import ROOT, Cli


def layouts(n: int):
    """n layouts: the milling fixture of fixtures/signoff with its preload scaled by i/20
    (i = 1 … n); it passes from the scale 152/153 on (its least preload scale), so the
    first layouts fail and the last ones pass."""
    from fractions import Fraction as Q

    base = json.loads((ROOT / "fixtures/signoff/milling-fixture-clamp-51kN-passes.json").read_text())
    out = []
    for i in range(1, n + 1):
        doc = dict(base, name=f"milling fixture, preload x {i}/20")
        doc["preload"] = [{"force": [str(Q(v) * i / 20) for v in p["force"]]}
                          for p in base["preload"]]
        out.append(doc)
    return out


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep")
    for i, doc in enumerate(layouts(40)):
        (d / f"l{i:03}.json").write_text(json.dumps(doc))
    (d / "z-broken.json").write_text('{"contacts": [')
    return d


def without_time(line: str) -> dict:
    d = json.loads(line)
    d.pop("seconds")
    return d


def test_a_local_sweep_equals_check_batch(sweep_dir):
    files = sorted(str(p) for p in sweep_dir.glob("*.json"))
    cli = Cli(["check", "--batch", sweep_dir])
    got = polybound.sweep(files)
    assert [r.name for r in got] == files
    assert [without_time(r.to_json()) for r in got] == [without_time(l) for l in cli.out.splitlines()]
    verdicts = {r.verdict for r in got}
    assert verdicts == {"pass", "fail", "error"}, verdicts
    # the exit code of the batch summarises the lines
    assert cli.code == 2


def test_grasps_and_paths_give_the_same_lines(sweep_dir):
    files = sorted(str(p) for p in sweep_dir.glob("l*.json"))
    grasps = [polybound.Grasp.load(f) for f in files]
    a, b = polybound.sweep(files), polybound.sweep(grasps)
    assert all(x.same_result(y) for x, y in zip(a, b)) and len(a) == len(b) == 40


def test_results_are_typed_and_exact(sweep_dir):
    from fractions import Fraction

    r = polybound.sweep([sweep_dir / "l039.json"])[0]  # the preload x 40/20 = 2
    assert r.passes and r.verdict == "pass"
    # the least scale of this preload: (152/153) / 2
    assert r.min_preload_scale == Fraction(152, 153) / 2
    assert isinstance(r.vertex_count, int)
    first = polybound.sweep([sweep_dir / "l000.json"])[0]  # x 1/20: fails
    assert not first.passes and first.min_preload_scale == Fraction(152, 153) * 20


def test_grasps_and_results_pickle():
    g = polybound.Grasp.from_json(json.dumps(layouts(1)[0]), name="x")
    assert pickle.loads(pickle.dumps(g)) == g
    r = polybound.sweep([g])[0]
    assert pickle.loads(pickle.dumps(r)).to_json() == r.to_json()


def test_a_dask_sweep_equals_the_local_one(sweep_dir):
    distributed = pytest.importorskip("distributed")
    files = sorted(str(p) for p in sweep_dir.glob("*.json"))
    grasps = [polybound.Grasp.from_json(json.dumps(d), name=f"g{i}") for i, d in enumerate(layouts(25))]
    local = polybound.sweep(files + grasps)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote = polybound.sweep(files + grasps, client=client, chunk=7)
    assert len(remote) == len(local) == 66
    assert all(a.same_result(b) for a, b in zip(local, remote))


def test_bad_options_fail_before_anything_runs():
    with pytest.raises(polybound.InputError, match="engine"):
        polybound.sweep([], engine="quick")
