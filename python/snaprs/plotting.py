"""Figures. matplotlib is imported here only, on first use (never by ``import snaprs``)."""

from __future__ import annotations

import math
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Sequence

    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from snaprs._core import Equilibrium
    from snaprs.maps import StableMap

__all__ = ["plot_shapes", "plot_special", "plot_stable_map", "save_stable_map"]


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


#: region colours by number of stable states (0, I, II, III, more)
MAP_COLOURS = ("#ffffff", "#cfe3f3", "#f9d9a8", "#ee9c9c", "#b48ad8")


def _components(labels: np.ndarray) -> list[tuple[str, list[tuple[int, int]]]]:
    """Connected sets (4-neighbours) of equal label."""
    from collections import deque

    na, nb = labels.shape
    seen = np.zeros(labels.shape, dtype=bool)
    out = []
    for i0 in range(na):
        for j0 in range(nb):
            if seen[i0, j0]:
                continue
            lab = labels[i0, j0]
            seen[i0, j0] = True
            queue = deque([(i0, j0)])
            pix = []
            while queue:
                i, j = queue.popleft()
                pix.append((i, j))
                for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                    u, v = i + di, j + dj
                    if 0 <= u < na and 0 <= v < nb and not seen[u, v] and labels[u, v] == lab:
                        seen[u, v] = True
                        queue.append((u, v))
            out.append((str(lab), pix))
    return out


def _pi_ticks(ax: Axes, lo: float, hi: float, axis: str) -> None:
    """Ticks at multiples of pi/4 (pi/2 on wide ranges), labelled in pi."""
    step = math.pi / 4 if hi - lo <= 2.5 * math.pi else math.pi / 2
    ticks = np.arange(math.ceil(lo / step - 1e-9), math.floor(hi / step + 1e-9) + 1) * step
    names = []
    for t in ticks:
        q = Fraction(float(t / math.pi)).limit_denominator(8)
        if q == 0:
            names.append("0")
            continue
        sign = "-" if q < 0 else ""
        num = "" if abs(q.numerator) == 1 else str(abs(q.numerator))
        den = "" if q.denominator == 1 else f"/{q.denominator}"
        names.append(f"${sign}{num}\\pi{den}$")
    if axis == "x":
        ax.set_xticks(ticks, names)
    else:
        ax.set_yticks(ticks, names)


def plot_stable_map(m: StableMap, ax: Axes | None = None, *, grey: bool = True,
                    labels: bool = True, inclined_axes: bool | None = None,
                    title: str | None = None) -> Axes:
    """Draws a :class:`snaprs.StableMap` on ``ax`` (a new figure if None): regions coloured by
    the number of stable states and labelled ``I``, ``II(2,2)``, ``III(0,1,2)`` as in the
    paper's Figs. fig_map06inclined and fig_map06abs, the grey lines where a stable state's
    ``m`` changes (null end moment) and, in the ``theta_0 - theta_l`` plane, the ``theta_A``,
    ``theta_S`` axes inclined at ``pi/4`` (eqn thetasymeasym). Returns the axes."""
    from matplotlib.colors import BoundaryNorm, ListedColormap

    if ax is None:
        fig = _figure(1, 1, (6.4, 6.0))
        ax = fig.subplots()
    cmap = ListedColormap(MAP_COLOURS)
    norm = BoundaryNorm([-0.5, 0.5, 1.5, 2.5, 3.5, 99.5], cmap.N)
    a, b = m.a, m.b
    ax.pcolormesh(a, b, np.clip(m.count, 0, 4).T, cmap=cmap, norm=norm, shading="nearest",
                  rasterized=True)
    first, second = m.axis_names
    symbol = {"theta_0": "$\\theta_0$", "theta_l": "$\\theta_l$", "theta_A": "$\\theta_A$",
              "theta_S": "$\\theta_S$"}
    quadrant = first == "theta_A" and a.min() >= 0 and b.min() >= 0
    ax.set_xlabel(f"$|${symbol[first]}$|$" if quadrant else symbol[first])
    ax.set_ylabel(f"$|${symbol[second]}$|$" if quadrant else symbol[second])
    if grey:
        for line in m.grey_lines():
            ax.plot(line.a, line.b, color="0.4", lw=0.7)
    if inclined_axes is None:
        inclined_axes = m.plane == "theta0-thetal"
    if inclined_axes:
        r = float(max(abs(a).max(), abs(b).max()))
        t = np.array([-r, r])
        ax.plot(t, t, color="0.55", lw=0.8, ls="--")     # theta_S = 0: the theta_A axis
        ax.plot(t, -t, color="0.55", lw=0.8, ls="--")    # theta_A = 0: the theta_S axis
        # labelled just outside the frame, at the ends of the inclined axes
        ax.annotate(symbol["theta_A"], (r, r), xytext=(3, 3), textcoords="offset points",
                    color="0.35", annotation_clip=False)
        ax.annotate(symbol["theta_S"], (-r, r), xytext=(-14, 3), textcoords="offset points",
                    color="0.35", annotation_clip=False)
    if labels:
        total = m.count.size
        for lab, pix in _components(m.labels):
            if len(pix) < max(12, total // 250):
                continue
            idx = np.asarray(pix)
            ci, cj = idx.mean(axis=0)
            k = int(np.argmin((idx[:, 0] - ci) ** 2 + (idx[:, 1] - cj) ** 2))
            i, j = idx[k]
            ax.text(a[i], b[j], lab, ha="center", va="center", fontsize=7)
    ax.set_xlim(a.min(), a.max())
    ax.set_ylim(b.min(), b.max())
    ax.set_aspect("equal")
    _pi_ticks(ax, float(a.min()), float(a.max()), "x")
    _pi_ticks(ax, float(b.min()), float(b.max()), "y")
    ax.set_title(title if title is not None else f"stable equilibria, d = {m.d:g} l")
    return ax


def save_stable_map(m: StableMap, path: str | Path, **kw: object) -> str:
    """:func:`plot_stable_map` on a new figure, written as a PNG; returns the path."""
    fig = _figure(1, 1, (6.4, 6.0))
    ax = fig.subplots()
    plot_stable_map(m, ax=ax, **kw)  # type: ignore[arg-type]  # keyword options as given
    fig.savefig(path, dpi=150)
    return str(path)
