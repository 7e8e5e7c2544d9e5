"""Where should the side stop go? A sweep of fixture layouts on a Dask cluster.

The milling fixture of fixtures/signoff (a 400 x 200 mm part on two locators, a side stop,
a clamp on the chamfer, cutting wrenches in a box, mu = 3/10) with the side stop moved
along the left face: for each height y the clamp's force c and the equilibrium preload it
induces (the locators' shares follow from statics, exactly), signed off by
`polybound.sweep` on a `LocalCluster`. The least clamp force that passes is the least
preload scale times c. The plot shows it against y.

    pip install ./python matplotlib dask distributed
    python examples/sweep_side_stop.py            # writes sweep_side_stop.png
"""

import json
import pathlib
import sys
from fractions import Fraction as Q

import polybound

ROOT = pathlib.Path(__file__).resolve().parents[1]
BASE = json.loads((ROOT / "fixtures/signoff/milling-fixture-clamp-51kN-passes.json").read_text())
CLAMP = Q(51000)  # N per axis of the clamp's direction (-1, -1)


def layout(y: Q) -> polybound.Grasp:
    """The fixture with the side stop at (0, y), 0 < y < 1 (units of 100 mm). Statics with
    the clamp's force c(-1, -1) at (7/2, 3/2): the stop takes c, the locators at x = 1 and
    x = 3 take c(1 - y)/2 and c(1 + y)/2."""
    doc = dict(BASE, name=f"side stop at y = {y}")
    doc["contacts"] = [dict(c) for c in BASE["contacts"]]
    doc["contacts"][2]["position"] = ["0", str(y)]
    c = CLAMP
    doc["preload"] = [
        {"force": ["0", str(c * (1 - y) / 2)]},
        {"force": ["0", str(c * (1 + y) / 2)]},
        {"force": [str(c), "0"]},
        {"force": [str(-c), str(-c)]},
    ]
    return polybound.Grasp.from_json(json.dumps(doc), name=f"y={y}")


def main(out: str = "sweep_side_stop.png") -> None:
    from dask.distributed import Client, LocalCluster

    heights = [Q(i, 20) for i in range(1, 20)]
    grasps = [layout(y) for y in heights]
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        results = polybound.sweep(grasps, client=client, chunk=4)
    # the same answers without the cluster
    assert all(a.same_result(b) for a, b in zip(results, polybound.sweep(grasps)))
    rows = []
    for y, r in zip(heights, results):
        least = None if r.min_preload_scale is None else r.min_preload_scale * CLAMP
        rows.append((y, least))
        shown = "no clamp force passes" if least is None else f"{float(least) / 1000:.2f} kN ({least})"
        print(f"y = {float(y):.2f}: {r.verdict:4}  least clamp force {shown}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [(float(y) * 100, float(v) / 1000) for y, v in rows if v is not None]
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=110)
    ax.plot([p[0] for p in ok], [p[1] for p in ok], "o-")
    ax.set_xlabel("side stop height y (mm)")
    ax.set_ylabel("least clamp force that passes (kN)")
    ax.set_title("Milling fixture: exact least clamp force vs side stop height")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(*sys.argv[1:])
