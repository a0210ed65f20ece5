"""Plots of the snap surfaces (paper Fig. snap3d): one octant ``|theta_A|, |theta_S|,
d/l`` in 3-D, and the top view (sections at constant ``d``)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from snaprs.surface import SnapSurface

#: the paper's colours: type 1 orange, type 2 brown
COLOURS = {1: "#f39c12", 2: "#8b4513"}


def _grid(s: SnapSurface, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    d0, d1 = s.d_range
    dd = np.linspace(d0, d1, n)
    z = np.linspace(0.0, 1.0, n)
    xm = np.asarray(s.red_spot(dd), dtype=float)
    D, Z = np.meshgrid(dd, z, indexing="ij")
    X = xm[:, None] * (Z ** 3 if s.kind == 1 else Z)
    V = s._eval(D, X, 0)
    if s.kind == 1:
        return X, V, D
    return V, X, D


def plot_surface(s: SnapSurface, ax: Any = None, *, view: str = "3d",
                 levels: Sequence[float] | None = None, n: int = 60) -> Any:
    """See :meth:`snaprs.surface.SnapSurface.plot`."""
    import matplotlib.pyplot as plt

    if view not in ("3d", "top"):
        from snaprs.errors import DomainError

        raise DomainError(f"SnapSurface.plot: argument view: {view!r} outside "
                          "{'3d', 'top'}")
    colour = COLOURS[s.kind]
    if view == "3d":
        if ax is None:
            ax = plt.figure(figsize=(6, 5)).add_subplot(projection="3d")
        A, S, D = _grid(s, n)
        ax.plot_surface(A / np.pi, S / np.pi, D, color=colour, alpha=0.85, linewidth=0.2,
                        edgecolor="k", rstride=max(1, n // 20), cstride=max(1, n // 20))
        ax.set_xlabel(r"$|\theta_A|/\pi$")
        ax.set_ylabel(r"$|\theta_S|/\pi$")
        ax.set_zlabel(r"$d/l$")
        ax.set_title(f"snap surface type {s.kind}")
        return ax
    if ax is None:
        _, ax = plt.subplots(figsize=(5.5, 5))
    d0, d1 = s.d_range
    lv = np.linspace(d0, d1, 12) if levels is None else np.asarray(levels, dtype=float)
    cmap = plt.get_cmap("viridis")
    for sec in s.sections(d=lv, n=200):
        c = cmap((sec.at - d0) / max(d1 - d0, 1e-12))
        a, b = (sec.x, sec.y) if s.kind == 1 else (sec.y, sec.x)
        ax.plot(a / np.pi, b / np.pi, color=c, lw=1.2, label=f"d = {sec.at:.2f}")
    ax.set_xlabel(r"$|\theta_A|/\pi$")
    ax.set_ylabel(r"$|\theta_S|/\pi$")
    ax.set_title(f"snap surface type {s.kind}, top view (sections at constant d/l)")
    ax.legend(fontsize=6, ncol=2)
    return ax
