"""Regenerates the paper's domain maps per p (Sect. 4.1) into docs/figures/:

- Fig. fig_incremdxp06: d = 0.6, p = 0 (left) and p = 1 (right): ``domains_d0.6.png``;
- Figs. fig_collectiond1 and fig_collectiond2: p = 0 at d = 0.05, 0.1, 0.2, 0.3, 0.4, 0.5,
  0.6, 0.7, 0.8: ``domains_d{d}_p0.png`` each, and all nine in ``domains_collection.png``;
- the snap curves of both p at d = 0.2 and 0.6, theta_A wrapped into [-pi, pi]:
  ``curves_d0.2.png``, ``curves_d0.6.png``.

Each with the snap curves of its p (orange type 1, brown type 2) and the red and yellow
spots where ``snaprs.snap_curves`` traces them.

Run: ``python scripts/figures_domains.py [--res N]`` (about a minute at the default 257).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

import snaprs
from matplotlib.figure import Figure

OUT = Path(__file__).resolve().parent.parent / "docs" / "figures"
DISTANCES = (0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8)


def _curves(d: float) -> Any:
    """The snap curves at d, or None where snaprs cannot trace them."""
    trace = getattr(snaprs, "snap_curves", None)
    if trace is None:
        return None
    try:
        return trace(d)
    except snaprs.SnaprsError as e:
        print(f"  snap curves at d = {d}: {e}")
        return None


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--res", type=int, default=257)
    a = p.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    shape = (a.res, a.res)
    curves = {d: _curves(d) for d in DISTANCES}
    fig = Figure(figsize=(12.0, 6.0), layout="constrained")
    axes = fig.subplots(1, 2)
    for k in (0, 1):
        t = time.perf_counter()
        dm = snaprs.domain_map(0.6, k, shape=shape)
        dm.plot(ax=axes[k], curves=curves[0.6])
        print(f"d = 0.6, p = {k}: {time.perf_counter() - t:.1f} s, {dm.fractions()}")
    fig.savefig(OUT / "domains_d0.6.png", dpi=130)
    grid = Figure(figsize=(15.0, 15.0), layout="constrained")
    cells = grid.subplots(3, 3)
    for d, ax in zip(DISTANCES, cells.ravel(), strict=True):
        t = time.perf_counter()
        dm = snaprs.domain_map(d, 0, shape=shape)
        dm.plot(ax=ax, curves=curves[d])
        one = Figure(figsize=(6.4, 6.0), layout="constrained")
        dm.plot(ax=one.subplots(), curves=curves[d])
        one.savefig(OUT / f"domains_d{d:g}_p0.png", dpi=110)
        print(f"d = {d}, p = 0: {time.perf_counter() - t:.1f} s, {dm.fractions()}")
    grid.savefig(OUT / "domains_collection.png", dpi=90)
    for d in (0.2, 0.6):
        c = curves[d]
        if c is not None:
            ax = c.plot(wrap=True)
            ax.get_figure(root=True).savefig(OUT / f"curves_d{d:g}.png", dpi=120)


if __name__ == "__main__":
    main()
