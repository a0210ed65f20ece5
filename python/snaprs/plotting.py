"""Figures. matplotlib is imported here only, on first use (never by ``import snaprs``)."""

from __future__ import annotations

import math
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Sequence

    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from snaprs._core import Equilibrium
    from snaprs.curves import SnapCurves
    from snaprs.domains import DomainMap
    from snaprs.maps import StableMap
    from snaprs.paths import Branch, Event

__all__ = ["plot_branch", "plot_domain_map", "plot_shapes", "plot_snap_curves", "plot_special",
           "plot_stable_map", "plot_stages", "save_branch", "save_stable_map"]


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


#: marker and colour of each event kind on a response plot (snap: the jump to the landing)
EVENT_STYLE = {
    "snap": ("X", "#c0392b"),
    "bifurcation": ("o", "#e74c3c"),
    "m_change": ("d", "0.45"),
    "p_change": ("s", "0.2"),
    "shift": ("|", "0.45"),
    "self_contact": ("*", "#2471a3"),
}

#: axis labels of the Branch quantities a response can be drawn in
_QUANTITY = {
    "tau": "$\\tau$", "d": "$d / l$", "theta_0": "$\\theta_0$", "theta_l": "$\\theta_l$",
    "theta_A": "$\\theta_A$", "theta_S": "$\\theta_S$", "M_0": "$M_0 l / B$",
    "M_l": "$M_l l / B$", "M_S": "$(M_0 + M_l) l / (2B)$", "M_A": "$(M_0 - M_l) l / (2B)$",
    "R_x": "$R_x l^2 / B$", "R_y": "$R_y l^2 / B$", "energy": "$\\mathcal{E} l / B$",
}


#: the symmetric and antisymmetric parts of the end moments (Fig. fig_mom3D), of an
#: equilibrium or of a branch's arrays
_MOMENT_PARTS = {"M_S": lambda m0, ml: 0.5 * (m0 + ml), "M_A": lambda m0, ml: 0.5 * (m0 - ml)}


def _quantity(branch: Branch, name: str) -> np.ndarray:
    if name in _MOMENT_PARTS:
        return np.asarray(_MOMENT_PARTS[name](branch.M_0, branch.M_l))
    if name not in _QUANTITY:
        from snaprs.errors import DomainError

        raise DomainError(f"plot: {name!r} is not one of {', '.join(_QUANTITY)}")
    return np.asarray(getattr(branch, name))


_ENDS = ("tau", "d", "theta_0", "theta_l", "theta_A", "theta_S")


def _state_value(s: Equilibrium, name: str) -> float:
    """A state quantity of one equilibrium (``M_S``, ``M_A`` or an attribute)."""
    if name in _MOMENT_PARTS:
        return float(_MOMENT_PARTS[name](s.M_0, s.M_l))
    return float(getattr(s, name))


def _event_value(e: Event, name: str) -> float | None:
    """The quantity ``name`` at an event (None if the event carries no state)."""
    if name in _ENDS:
        return float(getattr(e, name))
    return None if e.before is None else _state_value(e.before, name)


def _varying(branch: Branch) -> str:
    """The end parameter that changes most along the branch."""
    spans = {n: float(np.ptp(getattr(branch, n))) if len(branch.tau) else 0.0
             for n in ("theta_S", "theta_A", "d")}
    return max(spans, key=lambda n: spans[n])


def plot_branch(branch: Branch, ax: Axes | None = None, *, x: str | None = None,
                y: str | Sequence[str] = ("M_0", "M_l"), events: bool = True,
                color: str | None = None, label: str | None = None) -> Axes:
    """Draws the response along a :class:`snaprs.Branch` (paper Figs. bifurcation1,
    bifurcation2, fig_mom3D): each quantity in ``y`` (``M_0``, ``M_l``, ``M_S`` =
    ``(M_0 + M_l)/2``, ``M_A``, ``R_x``, ``R_y``, ``energy``, in units of ``B/l`` or
    ``B/l^2``) against ``x`` (an end parameter, or ``tau``; default the one that varies
    most), solid where stable, the events marked (:data:`EVENT_STYLE`), a snap as a dotted
    jump to its landing; ``color`` and ``label`` (default: one colour per quantity,
    labelled by it) for drawing several branches on one axes. Returns the axes."""
    if ax is None:
        fig = _figure(1, 1, (6.4, 4.8))
        ax = fig.subplots()
    xname = x or _varying(branch)
    xs = _quantity(branch, xname)
    names = [y] if isinstance(y, str) else list(y)
    seg = getattr(branch, "segment", np.zeros(len(xs), dtype=int))
    for k, name in enumerate(names):
        ys = _quantity(branch, name)
        colour = color or f"C{k}"
        text = label if label is not None else _QUANTITY[name]
        for sgm in np.unique(seg) if len(seg) else []:
            on = seg == sgm
            ax.plot(xs[on], np.where(branch.stable[on], ys[on], np.nan), color=colour,
                    lw=1.4, label=text if sgm == seg[0] else None)
            ax.plot(xs[on], np.where(branch.stable[on], np.nan, ys[on]), color=colour,
                    lw=1.0, ls="--")
        if not events:
            continue
        for e in branch.events:
            marker, c = EVENT_STYLE.get(e.kind, ("o", "k"))
            ex, ey = _event_value(e, xname), _event_value(e, name)
            if ex is None or ey is None:
                continue
            ax.plot([ex], [ey], marker=marker, color=c, ms=7 if e.kind == "snap" else 5,
                    ls="none", zorder=5)
            landing = getattr(e, "landing", None)
            if e.kind == "snap" and landing is not None and name not in _ENDS:
                ly = _state_value(landing, name)
                ax.plot([ex, ex], [ey, ly], color=c, ls=":", lw=1.2)
                ax.plot([ex], [ly], marker="o", mfc="white", color=c, ms=5, ls="none")
    ax.set_xlabel(_QUANTITY[xname])
    ax.set_ylabel(", ".join(_QUANTITY[n] for n in names))
    if xname.startswith("theta"):
        lo, hi = float(np.min(xs)), float(np.max(xs))
        if hi - lo > math.pi / 4:
            _pi_ticks(ax, lo, hi, "x")
    ax.grid(alpha=0.3)
    if len(names) > 1 or label is not None:
        ax.legend(fontsize=8)
    if len(branch.tau):
        ax.set_title(f"d = {branch.d[0]:g} l" if np.ptp(branch.d) == 0 else "")
    return ax


def plot_stages(branch: Branch, taus: Sequence[float], axes: Sequence[Axes]) -> None:
    """Draws the shapes ``(x(s), y(s))`` (units of ``l``, chord frame) at the steps next to
    ``taus``, one per axes, labelled a, b, c, ... with their end conditions."""
    s = np.linspace(0.0, 1.0, 401)
    for k, (t, ax) in enumerate(zip(taus, axes, strict=False)):
        i = int(np.argmin(np.abs(branch.tau - t)))
        e = branch.states[i]
        ax.plot(e.x(s), e.y(s), color="C3" if not branch.stable[i] else "C0", lw=1.5)
        ax.plot([0.0, e.d], [0.0, 0.0], "ko", ms=3)
        ax.set_aspect("equal")
        ax.set_title(f"{chr(97 + k)}: $\\theta_A$={branch.theta_A[i]:.3f}, "
                     f"$\\theta_S$={branch.theta_S[i]:.3f}\nm={e.m}, p={e.p}", fontsize=7)
        ax.set_xticks([])
        ax.set_yticks([])


def save_branch(branch: Branch, path: str | Path, *, x: str | None = None,
                y: str | Sequence[str] = ("M_0", "M_l"), stages: int = 5) -> str:
    """The response (:func:`plot_branch`), the path in the ``theta_A - theta_S`` plane with
    the events, and the shapes at ``stages`` evenly spaced steps (:func:`plot_stages`);
    writes a PNG and returns its path."""
    n = max(int(stages), 0)
    fig = _figure(2, max(n, 2), (max(2.2 * n, 9.0), 6.8))
    grid = fig.add_gridspec(2, max(n, 2), height_ratios=[2.2, 1.0])
    half = max(n, 2) // 2
    ax_path = fig.add_subplot(grid[0, :half])
    ax_resp = fig.add_subplot(grid[0, half:])
    ax_path.plot(branch.theta_A, branch.theta_S, color="0.3", lw=1.2)
    for e in branch.events:
        marker, c = EVENT_STYLE.get(e.kind, ("o", "k"))
        ax_path.plot([e.theta_A], [e.theta_S], marker=marker, color=c, ls="none")
    ax_path.set_xlabel(_QUANTITY["theta_A"])
    ax_path.set_ylabel(_QUANTITY["theta_S"])
    ax_path.set_title("loading path")
    ax_path.grid(alpha=0.3)
    plot_branch(branch, ax=ax_resp, x=x, y=y)
    if n and len(branch.tau):
        taus = np.linspace(float(branch.tau[0]), float(branch.tau[-1]), n)
        axes = [fig.add_subplot(grid[1, k]) for k in range(n)]
        plot_stages(branch, list(taus), axes)
        for k, t in enumerate(taus):
            i = int(np.argmin(np.abs(branch.tau - t)))
            xv = _quantity(branch, x or _varying(branch))[i]
            yv = _quantity(branch, y if isinstance(y, str) else y[0])[i]
            ax_resp.annotate(chr(97 + k), (xv, yv), xytext=(3, 3), textcoords="offset points",
                             fontsize=8)
    out = Path(path)
    if out.parent and not out.parent.exists():
        out.parent.mkdir(parents=True)
    fig.savefig(out, dpi=130)
    return str(out)


#: domain map colours (paper Sect. 4.1): white (no stable state of this p), blue, green, red
#: (its unique stable state has m = 0, 1, 2), and the grey region |theta_A| > pi
DOMAIN_COLOURS = ("#ffffff", "#7fa7e0", "#86c98f", "#e58c8c")
GREY_REGION = "#9a9a9a"
SNAP_COLOURS = {1: "#f39c12", 2: "#8e5b2f"}


def plot_domain_map(dm: DomainMap, ax: Axes | None = None, *, curves: Any = None,
                    grey_lines: bool = True, title: str | None = None) -> Axes:
    """Draws a :class:`snaprs.DomainMap` like the paper's Fig. fig_incremdxp06: blue, green
    and red where the state of this ``p`` has ``m = 0, 1, 2``, white where there is none,
    the grey region ``|theta_A| > pi`` shaded over, the grey lines along the coloured
    regions (dashed: ``m`` changes, ``p`` kept, the hinge at ``s = l``; continuous: ``p``
    flips, the hinge at ``s = 0``), dash-dotted ``theta_S = +-pi``, and the snap curves of
    this ``p`` from ``curves`` (a :class:`snaprs.SnapCurves`; orange type 1, brown type 2)
    with the red and yellow spots. Returns the axes."""
    from matplotlib.colors import BoundaryNorm, ListedColormap

    from snaprs import maps

    if ax is None:
        fig = _figure(1, 1, (6.4, 6.0))
        ax = fig.subplots()
    a, b = dm.theta_A, dm.theta_S
    cmap = ListedColormap(DOMAIN_COLOURS)
    norm = BoundaryNorm([-1.5, -0.5, 0.5, 1.5, 2.5], cmap.N)
    ax.pcolormesh(a, b, np.clip(dm.m, -1, 2).T, cmap=cmap, norm=norm, shading="nearest",
                  rasterized=True)
    lo, hi = float(a.min()), float(a.max())
    for x0, x1 in ((lo, -math.pi), (math.pi, hi)):
        if x1 > x0:
            ax.axvspan(x0, x1, color=GREY_REGION, alpha=0.45, lw=0)
    ext = (lo, hi, float(b.min()), float(b.max()))
    if grey_lines:
        da = (hi - lo) / max(len(a) - 1, 1)
        db = (ext[3] - ext[2]) / max(len(b) - 1, 1)
        for line in maps.grey_lines(dm.d, extent=ext):
            keep = np.zeros(len(line.a), dtype=bool)
            for k, (x, y, e) in enumerate(zip(line.a, line.b, line.energy, strict=True)):
                if not (line.stable[k] and math.isfinite(x) and math.isfinite(y)):
                    continue
                i = round((x - lo) / da) if da > 0 else 0
                j = round((y - ext[2]) / db) if db > 0 else 0
                sl = (slice(max(i - 1, 0), i + 2), slice(max(j - 1, 0), j + 2))
                near = dm.energy[sl]
                keep[k] = bool(np.any(np.abs(near - e) <= 1e-2 * (1.0 + abs(e))))
            ax.plot(line.a, np.where(keep, line.b, np.nan), color="0.35", lw=0.9,
                    ls="-" if line.end == 0 else "--")
    for s in (-math.pi, math.pi):
        if ext[2] <= s <= ext[3]:
            ax.axhline(s, color="0.35", lw=0.9, ls="-.")
    if curves is not None:
        _draw_curves(ax, curves, p=dm.p)
    ax.set_xlim(lo, hi)
    ax.set_ylim(ext[2], ext[3])
    ax.set_aspect("equal")
    _pi_ticks(ax, lo, hi, "x")
    _pi_ticks(ax, ext[2], ext[3], "y")
    ax.set_xlabel("$\\theta_A$")
    ax.set_ylabel("$\\theta_S$")
    ax.set_title(title if title is not None else f"domains, d = {dm.d:g} l, p = {dm.p}")
    return ax


SPOT_COLOURS = {"red": "#d62728", "yellow": "#f1c40f"}


def _draw_curves(ax: Axes, curves: SnapCurves, *, p: int | None = None,
                 wrap: bool = False) -> None:
    """The snap curves (of ``p``, or all: ``p = 1`` dashed) and their spots on ``ax``."""
    from snaprs.curves import shifted

    def a_of(x: Any) -> Any:
        return shifted(x) if wrap else x

    for c in curves.curves:
        if p is not None and c.p != p:
            continue
        a = np.asarray(a_of(c.theta_A), dtype=float)
        if wrap and len(a) > 1:
            # break the line where the wrap jumps
            a = np.where(np.abs(np.diff(a, prepend=a[0])) > math.pi, np.nan, a)
        ax.plot(a, c.theta_S, color=SNAP_COLOURS.get(c.type, "k"), lw=2.2,
                ls="-" if p is not None or c.p == 0 else "--")
    for name in ("red", "yellow"):
        pts = [s for s in getattr(curves, name) if p is None or s.p == p]
        if pts:
            ax.plot([a_of(s.theta_A) for s in pts], [s.theta_S for s in pts], "o",
                    color=SPOT_COLOURS[name], mec="k", ms=5, zorder=6, ls="none")


def plot_snap_curves(curves: SnapCurves, ax: Axes | None = None, *, wrap: bool = False,
                     title: str | None = None) -> Axes:
    """Draws :class:`snaprs.SnapCurves` in the ``theta_A - theta_S`` plane: type 1 orange,
    type 2 brown (``p = 0`` solid, ``p = 1`` dashed), red and yellow spots; ``wrap``
    shifts ``theta_A`` into ``[-pi, pi]``. Returns the axes."""
    if ax is None:
        fig = _figure(1, 1, (7.0, 5.0))
        ax = fig.subplots()
    _draw_curves(ax, curves, wrap=wrap)
    for x in (-math.pi, math.pi):
        ax.axvline(x, color="0.6", lw=0.8, ls=":")
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.axvline(0.0, color="0.6", lw=0.8)
    lo, hi = ax.get_xlim()
    _pi_ticks(ax, lo, hi, "x")
    lo, hi = ax.get_ylim()
    _pi_ticks(ax, lo, hi, "y")
    ax.set_xlabel("$\\theta_A$")
    ax.set_ylabel("$\\theta_S$")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.set_title(title if title is not None else
                 f"snap curves, d = {curves.d:g} l (orange type 1, brown type 2)")
    return ax
