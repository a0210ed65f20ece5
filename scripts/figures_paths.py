"""Regenerates the paper's loading-path figures (Sects. 4.1 and 4.3) into docs/figures/:

- Fig. bifurcation1: d = 0.4, theta_S = 0, theta_A increasing across the type 1 snap curve:
  the pitchfork at the red spot c (null end moments), both branches, rejoining at g;
- Fig. bifurcation2: d = 0.4, theta_A = -pi, theta_S decreasing: the symmetric loop breaks
  symmetry at the red spot of the type 2 curve, both branches;
- Fig. fig_mom3D: d = 0.4, theta_S increasing at theta_A in {0, 1e-4, 1e-3, 1e-2}: the
  symmetric and antisymmetric parts of the end moments, and M_l, up to the snap.

Run: ``python scripts/figures_paths.py`` (a few seconds).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import snaprs
from matplotlib.figure import Figure
from snaprs.plotting import EVENT_STYLE, plot_branch, plot_stages

OUT = Path(__file__).resolve().parent.parent / "docs" / "figures"


def _stable(path: snaprs.Path, m: int | None, p: int | None) -> snaprs.Equilibrium:
    """The stable state at the path's start with ``m`` inflections (None: non-inflectional)
    and curvature sign ``p`` at s = 0."""
    for e in snaprs.stable_equilibria(*path.at(0.0)):
        if (m is None and e.family == "non-inflectional") or (e.m == m and e.p == p):
            return e
    raise SystemExit(f"no stable state m = {m}, p = {p} at {path.at(0.0)}")


def _pitchfork(name: str, path: snaprs.Path, start: snaprs.Equilibrium, x: str, y: str,
               title: str) -> None:
    """Both branches of a path through a pitchfork: the response and the shapes."""
    branches = [snaprs.follow(path, start, branch=k) for k in (0, 1)]
    fig = Figure(figsize=(11.0, 7.5), layout="constrained")
    grid = fig.add_gridspec(3, 6, height_ratios=[2.2, 1.0, 1.0])
    ax_path = fig.add_subplot(grid[0, :2])
    ax = fig.add_subplot(grid[0, 2:])
    for k, b in enumerate(branches):
        plot_branch(b, ax=ax, x=x, y=y, color=f"C{k}", label=f"branch {k}")
        ax_path.plot(b.theta_A, b.theta_S, color="0.3")
        for e in b.events:
            marker, c = EVENT_STYLE[e.kind]
            ax_path.plot([e.theta_A], [e.theta_S], marker=marker, color=c, ls="none")
    ax.set_title(title, fontsize=9)
    ax_path.set_xlabel("$\\theta_A$")
    ax_path.set_ylabel("$\\theta_S$")
    ax_path.set_title(f"loading path, d = {branches[0].d[0]:g} l", fontsize=9)
    ax_path.grid(alpha=0.3)
    for k, b in enumerate(branches):
        taus = np.linspace(float(b.tau[0]), float(b.tau[-1]), 6)
        plot_stages(b, list(taus), [fig.add_subplot(grid[1 + k, j]) for j in range(6)])
    fig.savefig(OUT / name, dpi=130)
    print(f"{name}: {[len(b.tau) for b in branches]} steps, events "
          f"{[(e.kind, round(e.theta_A, 6), round(e.theta_S, 6)) for e in branches[0].events]}")


def bifurcation1() -> None:
    path = snaprs.Path.AS([(0.4, -2.5, 0.0), (0.4, 2.5, 0.0)])
    _pitchfork("bifurcation1.png", path, _stable(path, 1, 0), "theta_A", "M_0",
               "$M_0$ at increasing $\\theta_A$, $\\theta_S = 0$: the two branches (blue, "
               "orange) between the red spots")


def bifurcation2() -> None:
    path = snaprs.Path.AS([(0.4, -math.pi, 3.0), (0.4, -math.pi, 1.0)])
    _pitchfork("bifurcation2.png", path, _stable(path, None, None), "theta_S", "M_0",
               "$M_0$ at decreasing $\\theta_S$, $\\theta_A = -\\pi$: symmetry breaking at "
               "the red spot of type 2")


def fig_mom3d() -> None:
    fig = Figure(figsize=(11.0, 4.8), layout="constrained")
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    ax = fig.add_subplot(1, 2, 2)
    for k, ta in enumerate((0.0, 1e-4, 1e-3, 1e-2)):
        b = snaprs.follow(snaprs.Path.AS([(0.4, ta, 0.0), (0.4, ta, 2.0)]), "buckled", p=0)
        ms, ma = 0.5 * (b.M_0 + b.M_l), 0.5 * (b.M_0 - b.M_l)
        ax3.plot(b.theta_S, ma, ms, color=f"C{k}", label=f"$\\theta_A$ = {ta:g}")
        plot_branch(b, ax=ax, x="theta_S", y="M_l", color=f"C{k}", label=f"$\\theta_A$ = {ta:g}")
        snaps = [e for e in b.events if e.kind == "snap"]
        print(f"fig_mom3D theta_A = {ta:g}: snap at theta_S = "
              f"{snaps[0].theta_S:.10f}" if snaps else "no snap")
    ax3.set_xlabel("$\\theta_S$")
    ax3.set_ylabel("$(M_0 - M_l) l/(2B)$")
    ax3.set_zlabel("$(M_0 + M_l) l/(2B)$")
    ax3.legend(fontsize=7)
    ax.legend(fontsize=7)
    ax.set_title("$M_l$ at increasing $\\theta_S$, d = 0.4 l (buckled start p = 0)", fontsize=9)
    fig.savefig(OUT / "fig_mom3D.png", dpi=130)


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    bifurcation1()
    bifurcation2()
    fig_mom3d()


if __name__ == "__main__":
    main()
