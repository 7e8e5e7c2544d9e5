"""``sweep``: sign off many layouts, on all local cores or over a Dask cluster
(docs/python.md, "Sweeps")."""

from __future__ import annotations

import os
from typing import Iterable, List, Optional, Sequence, Tuple, Union

from . import _native
from ._grasp import Grasp
from ._reports import SweepResult

__all__ = ["sweep"]

Layout = Union[str, "os.PathLike[str]", Grasp]
Item = Tuple[str, Optional[str]]


def _item(layout: Layout) -> Item:
    """A grasp travels as (name, text); a path as (path, None), read where it runs."""
    if isinstance(layout, Grasp):
        return layout.name, layout.to_json()
    return os.fspath(layout), None


def _check_items(items: Sequence[Item], engine: str, route: str) -> List[str]:
    """The `check --batch` lines of `items`, signed off on all cores of this machine."""
    return [line for _, line in _native.sweep(list(items), engine, route)]


def sweep(layouts: Iterable[Layout], client=None, *, engine: str = "exact",
          route: str = "auto", chunk: int = 64) -> List[SweepResult]:
    """Signs off every layout (file paths or :class:`Grasp` objects) and returns, in input
    order, one :class:`SweepResult` each: exactly the lines ``polybound check --batch``
    writes (verdict, least preload scale, vertex count, time). An invalid or unreadable
    layout gives a line with verdict ``error``, as in the batch, not an exception.

    Without ``client`` the layouts run on all cores of this machine, the interpreter
    released meanwhile. With a ``dask.distributed.Client`` they go in chunks of ``chunk``
    layouts to the cluster's workers, each of which runs its chunk on all its cores; the
    results are those of a local run, in the same order. Grasps travel as their text;
    paths are read by the worker, so they must name files the workers can see.
    """
    if engine not in ("exact", "float") or route not in ("auto", "generic"):
        # validated here too, so a cluster run fails before anything is sent
        _native.sweep([], engine, route)
    items = [_item(x) for x in layouts]
    if client is None:
        lines = _check_items(items, engine, route)
    else:
        step = max(1, int(chunk))
        chunks = [items[i:i + step] for i in range(0, len(items), step)]
        futures = client.map(_check_items, chunks, engine=engine, route=route, pure=False)
        lines = [line for part in client.gather(futures) for line in part]
    return [SweepResult(line) for line in lines]
