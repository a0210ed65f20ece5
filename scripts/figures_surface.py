"""Regenerates the paper's snap-surface figures (Sects. 4.2 and 5.1) into docs/figures/:

- Fig. snap3d: the universal snap surfaces in one octant ``|theta_A|, |theta_S|, d/l``,
  type 1 (orange, left) and type 2 (brown, right; only where its sections are computed
  today, see docs/accuracy.md), each with its top view;
- Fig. compare_sections: the type 1 surface cut by planes of constant ``d/l`` (upper),
  ``|theta_A|`` (lower left) and ``|theta_S|`` (lower right). The paper's experimental
  points are not data snaprs has, so they are left out.

Deterministic (the surfaces do not depend on the thread count). Run:
``python scripts/figures_surface.py`` (a minute or two).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import snaprs
from matplotlib.figure import Figure

OUT = Path(__file__).resolve().parent.parent / "docs" / "figures"
#: PNG metadata without the software version, so that the bytes depend on the data only
META = {"Software": None}


def snap3d(s1: snaprs.SnapSurface, s2: snaprs.SnapSurface) -> None:
    fig = Figure(figsize=(12.0, 9.5), layout="constrained")
    for col, s in enumerate((s1, s2)):
        s.plot(fig.add_subplot(2, 2, 1 + col, projection="3d"))
        s.plot(fig.add_subplot(2, 2, 3 + col), view="top")
    fig.suptitle("Universal snap surfaces (Fig. snap3d): type 1 (left), type 2 (right)")
    fig.savefig(OUT / "snap3d.png", dpi=110, metadata=META)


def compare_sections(s: snaprs.SnapSurface) -> None:
    fig = Figure(figsize=(11.0, 8.5), layout="constrained")
    grid = fig.add_gridspec(2, 2)
    top = fig.add_subplot(grid[0, :])
    for sec in s.sections(d=[0.1, 0.2, 0.3, 0.413, 0.5, 0.637, 0.7, 0.827, 0.9, 0.955]):
        top.plot(sec.x / math.pi, sec.y / math.pi, label=f"d/l = {sec.at:g}")
    top.set_xlabel(r"$|\theta_A|/\pi$")
    top.set_ylabel(r"$|\theta_S|/\pi$")
    top.set_title("planes of constant d/l")
    top.legend(fontsize=7, ncol=2)
    left = fig.add_subplot(grid[1, 0])
    for a in (0.0, 0.04, 0.08, 0.16, 0.25, 0.4):
        (sec,) = s.sections(theta_A=[a * math.pi])
        left.plot(sec.x, sec.y / math.pi, label=rf"$|\theta_A| = {a:g}\pi$")
    left.set_xlabel("d/l")
    left.set_ylabel(r"$|\theta_S|/\pi$")
    left.set_title(r"planes of constant $|\theta_A|$")
    left.legend(fontsize=7)
    right = fig.add_subplot(grid[1, 1])
    for v in (0.05, 0.1, 0.2, 0.3, 0.4, 0.5):
        (sec,) = s.sections(theta_S=[v * math.pi])
        right.plot(sec.x, sec.y / math.pi, label=rf"$|\theta_S| = {v:g}\pi$")
    right.set_xlabel("d/l")
    right.set_ylabel(r"$|\theta_A|/\pi$")
    right.set_title(r"planes of constant $|\theta_S|$")
    right.legend(fontsize=7)
    fig.suptitle("Sections of the type 1 snap surface (Fig. compare_sections)")
    fig.savefig(OUT / "compare_sections.png", dpi=110, metadata=META)


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    s1 = snaprs.snap_surface(1, tol=1e-6, landing=False, progress=False)
    d2 = [round(x, 6) for x in np.linspace(0.02, 0.98, 25)]
    s2 = snaprs.snap_surface(2, d=d2, tol=1e-4, landing=False, progress=False, max_rounds=1)
    snap3d(s1, s2)
    compare_sections(s1)
    print(f"type 1: {len(s1.d)} sections; type 2: {len(s2.d)} sections, missing at d = "
          + ", ".join(f"{m[0]:g}" for m in s2.missing))


if __name__ == "__main__":
    main()
