"""Figures. matplotlib is imported here only, on first use (never by ``import snaprs``)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Sequence

    from matplotlib.figure import Figure

    from snaprs._core import Equilibrium

__all__ = ["plot_shapes", "plot_special"]


def _figure(nrows: int, ncols: int, size: tuple[float, float]) -> Figure:
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    return Figure(figsize=size, layout="constrained")


def plot_special(path: str | Path) -> str:
    """Draws sn, cn, dn, am over two periods and F, E against phi for moduli up to and
    beyond k = 1 (the elastica's xi > 1 case); writes a PNG and returns its path."""
    from snaprs import special as sp

    fig = _figure(2, 3, (13.0, 7.0))
    axes = fig.subplots(2, 3)
    moduli = [0.5, 0.9, 0.999, 1.0 - 1e-9, 1.0, 1.5]
    u = np.linspace(-12.0, 12.0, 2001)
    for k in moduli:
        sn, cn, dn, am = sp.ellipj(u, k=k)
        label = f"k = {k:.10g}"
        axes[0, 0].plot(u, sn, label=label)
        axes[0, 1].plot(u, cn, label=label)
        axes[0, 2].plot(u, dn, label=label)
        axes[1, 0].plot(u, am, label=label)
        axes[1, 1].plot(u, sp.jacobi_epsilon(u, k=k), label=label)
    phi = np.linspace(-2 * math.pi, 2 * math.pi, 2001)
    for k in [0.0, 0.5, 0.9, 0.99, 1.0]:
        axes[1, 2].plot(phi, sp.ellipeinc(phi, k=k), label=f"E, k = {k:g}")
    for k in [0.5, 0.9, 0.99]:
        axes[1, 2].plot(phi, sp.ellipf(phi, k=k), "--", label=f"F, k = {k:g}")
    titles = [
        ["sn(u, k)", "cn(u, k)", "dn(u, k)"],
        ["am(u, k)", "eps(u, k) = int dn^2", "F(phi, k), E(phi, k)"],
    ]
    for i in range(2):
        for j in range(3):
            ax = axes[i, j]
            ax.set_title(titles[i][j])
            ax.set_xlabel("phi" if (i, j) == (1, 2) else "u")
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    axes[1, 2].legend(fontsize=7)
    out = Path(path)
    if out.parent and not out.parent.exists():
        out.parent.mkdir(parents=True)
    fig.savefig(out, dpi=110)
    return str(out)


def plot_shapes(eqs: Sequence[Equilibrium], path: str | Path) -> str:
    """Draws the deformed shapes ``(x(s), y(s))`` of equilibria (units of ``l``) in the
    chord frame, labelled by family, ``m``, ``p`` and energy; writes a PNG."""
    fig = _figure(1, 1, (7.0, 5.0))
    ax = fig.subplots()
    s = np.linspace(0.0, 1.0, 801)
    for e in eqs:
        ax.plot(e.x(s), e.y(s), label=f"m={e.m}, p={e.p}, E={e.energy:.4g} B/l")
    if eqs:
        d = eqs[0].d
        ax.plot([0.0, d], [0.0, 0.0], "ko", ms=4)
        ax.set_title(f"d = {d:g} l, theta_0 = {eqs[0].theta_0:.4g}, theta_l = {eqs[0].theta_l:.4g}")
    ax.set_aspect("equal")
    ax.set_xlabel("x / l")
    ax.set_ylabel("y / l")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    out = Path(path)
    if out.parent and not out.parent.exists():
        out.parent.mkdir(parents=True)
    fig.savefig(out, dpi=110)
    return str(out)
