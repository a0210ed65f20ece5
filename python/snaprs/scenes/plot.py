"""Figures of a scene run (paper Fig. snapex1): a response against an end parameter, the
dynamic curve over the quasi-static one (stable solid, unstable dashed, a snap's jump to
its landing dotted), the quasi-static snaps as stars and the dynamic ones as diamonds
beside them. matplotlib is imported only here, on first use."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from snaprs.scenes.keys import CURVE_KINDS

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from snaprs.scenes.result import SceneResult

__all__ = ["draw", "save", "varying"]


def varying(result: SceneResult) -> str:
    """The end parameter that changes most along the scene (core units)."""
    spans = {n: float(np.ptp(result.core(n))) for n in ("theta_S", "theta_A", "d",
                                                         "theta_0", "theta_l")}
    return max(spans, key=lambda n: spans[n])


def _label(result: SceneResult, name: str) -> str:
    kind = CURVE_KINDS[name]
    unit = "" if kind is None else result.scene.units.label(kind)
    pretty = {"theta_0": r"$\theta_0$", "theta_l": r"$\theta_l$", "theta_A": r"$\theta_A$",
              "theta_S": r"$\theta_S$", "M_0": "$M_0$", "M_l": "$M_l$", "M_A": "$M_A$",
              "M_S": "$M_S$", "R_x": "$R_x$", "R_y": "$R_y$"}.get(name, name)
    return f"{pretty} [{unit}]" if unit else pretty


def _quasi_static(ax: Axes, result: SceneResult, x: str, y: str, colour: str,
                  label: str) -> None:
    qs = result.quasi_static
    xs, ys = qs[x], qs[y]
    stable = qs["stable"].astype(bool)
    seg = qs["segment"]
    for k, sgm in enumerate(np.unique(seg)):
        on = seg == sgm
        ax.plot(xs[on], np.where(stable[on], ys[on], np.nan), color=colour, lw=1.4,
                label=label if k == 0 else None)
        ax.plot(xs[on], np.where(stable[on], np.nan, ys[on]), color=colour, lw=1.0, ls="--")
    t = qs["t"]
    for e in result.quasi_static_events:
        if e.kind != "snap":
            continue
        i = int(np.searchsorted(t, e.t, side="left"))
        if i >= len(t):
            continue
        ax.plot([xs[i]], [ys[i]], marker="*", color="k", ms=9, ls="none", zorder=6)
        if i + 1 < len(t):
            ax.plot([xs[i], xs[i + 1]], [ys[i], ys[i + 1]], color=colour, ls=":", lw=1.2)


def draw(result: SceneResult, ax: Axes | None = None, *, x: str | None = None,
         y: tuple[str, ...] = ("M_l",)) -> Axes:
    """Draws ``y`` against ``x`` (default :func:`varying`) on ``ax`` (a new figure without);
    returns the axes."""
    if ax is None:
        import matplotlib

        matplotlib.use("Agg")
        from matplotlib.figure import Figure

        ax = Figure(figsize=(6.4, 4.8), layout="constrained").subplots()
    xname = x or varying(result)
    dynamic = result.engine == "dynamic"
    for k, name in enumerate(y):
        colour = f"C{k}"
        if name in result.quasi_static:
            _quasi_static(ax, result, xname, name, "0.45" if dynamic else colour,
                          f"{name} quasi-static" if dynamic else name)
        if dynamic:
            xs, ys, t = result.curves[xname], result.curves[name], result.curves["t"]
            ax.plot(xs, ys, color=colour, lw=1.1, label=f"{name} dynamic")
            for e in result.snaps:
                ax.plot([np.interp(e.t, t, xs)], [np.interp(e.t, t, ys)], marker="D",
                        color=colour, ms=6, ls="none", zorder=6)
    ax.set_xlabel(_label(result, xname))
    ax.set_ylabel(", ".join(_label(result, n) for n in y))
    ax.set_title(f"{result.scene.name} ({result.engine})", fontsize=9)
    ax.grid(alpha=0.3)
    if dynamic or len(y) > 1:
        ax.legend(fontsize=8)
    return ax


def save(result: SceneResult, path: str | Path, *, x: str | None = None,
         y: tuple[str, ...] = ("M_l",)) -> str:
    """:func:`draw` written as a PNG to ``path``; returns the path."""
    ax = draw(result, x=x, y=y)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig: Any = ax.figure
    fig.savefig(out, dpi=130)
    return str(out)
