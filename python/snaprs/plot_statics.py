"""Figures of the paper's static results (matplotlib, imported only here): the energy
release (Fig. deltaenergysnap1, :func:`plot_energy`), the first self-contact (Fig.
fig_selfcomp, :func:`plot_selfcomp`) and the validation plane (Fig. exp,
:func:`plot_exp`). Each takes computed results (``snaprs.energy``, ``snaprs.contact``,
``snaprs.validation``) and returns the figure; none computes."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from snaprs.contact import ContactCurve
    from snaprs.energy import EnergyRelease

__all__ = ["plot_energy", "plot_exp", "plot_selfcomp"]

ORANGE, BLUE = "#e67e22", "#2471a3"


def _figure(w: float, h: float, rows: int, cols: int) -> tuple[Figure, np.ndarray]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(rows, cols, figsize=(w, h), squeeze=False)
    return fig, axes


def plot_energy(curves: Sequence[EnergyRelease], d: np.ndarray, delta_E: np.ndarray,
                relative: np.ndarray, *, best: tuple[float, float] | None = None) -> Figure:
    """Fig. deltaenergysnap1: ``Delta E`` (``B/l``, top) and ``Delta E / E_0`` (bottom)
    along the type 1 curves against ``|theta_A| / theta_A^{sb1,bif}`` (left, one line per
    ``d``), and at ``theta_A = 0`` against ``d`` (right; ``best`` the maximum marked)."""
    import matplotlib.pyplot as plt

    fig, ax = _figure(11.0, 7.5, 2, 2)
    cmap = plt.get_cmap("viridis")
    for k, r in enumerate(curves):
        keep = np.isfinite(r.delta_E) & (r.theta_A >= -1e-12)
        c = cmap(k / max(1, len(curves) - 1))
        ax[0, 0].plot(r.ratio[keep], r.delta_E[keep], color=c, label=f"d/l = {r.d:g}")
        ax[1, 0].plot(r.ratio[keep], r.relative[keep], color=c)
    ax[0, 0].set_ylabel(r"$\Delta\mathcal{E}\, l / B$")
    ax[1, 0].set_ylabel(r"$\Delta\mathcal{E} / \mathcal{E}_0$")
    for a in ax[:, 0]:
        a.set_xlabel(r"$|\theta_A^{sb1}| / \theta_A^{sb1,bif}$")
        a.set_xlim(0, 1)
    ax[0, 0].legend(fontsize=7, ncol=2)
    ax[0, 1].plot(d, delta_E, color=ORANGE)
    ax[1, 1].plot(d, relative, color=ORANGE)
    if best is not None:
        ax[0, 1].plot([best[0]], [best[1]], "o", color="k")
        ax[0, 1].annotate(f"max {best[1]:.3f} at d = {best[0]:.4f} l", best,
                          textcoords="offset points", xytext=(10, -12), fontsize=8)
    ax[0, 1].set_ylabel(r"$\Delta\mathcal{E}\, l / B$ at $\theta_A = 0$")
    ax[1, 1].set_ylabel(r"$\Delta\mathcal{E} / \mathcal{E}_0$ at $\theta_A = 0$")
    for a in ax[:, 1]:
        a.set_xlabel("$d / l$")
        a.set_xlim(0, 1)
    for a in ax.ravel():
        a.grid(alpha=0.3)
    fig.suptitle("Energy release at snap-back type 1 (Sect. 3.5)")
    fig.tight_layout()
    return fig


def plot_selfcomp(curves: Sequence[ContactCurve], type1: dict[float, tuple[np.ndarray,
                  np.ndarray]], blue: tuple[np.ndarray, np.ndarray],
                  orange: tuple[np.ndarray, np.ndarray], example: object | None = None) -> Figure:
    """Fig. fig_selfcomp: (left) the first-contact curves at a few ``d`` in the ``|theta_A|
    - |theta_S|`` plane with the type 1 curves (``type1[d] = (theta_A, theta_S)``);
    (right) at ``theta_A = 0`` the boundary of the self-intersecting states (``blue =
    (d, |theta_S|)``) and the type 1 snap (``orange``), with an example shape."""
    import matplotlib.pyplot as plt

    fig, ax = _figure(12.0, 5.0, 1, 2 if example is None else 3)
    cmap = plt.get_cmap("plasma")
    for k, c in enumerate(curves):
        col = cmap(k / max(1, len(curves)))
        ta, ts = type1[c.d]
        ax[0, 0].plot(np.abs(ta), np.abs(ts), color=col, lw=0.8, ls="--")
        keep = np.isfinite(c.theta_A)
        ax[0, 0].plot(np.abs(c.theta_A[keep]), np.abs(c.theta_S[keep]), "-", color=col,
                      lw=2, label=f"d/l = {c.d:g}")
    ax[0, 0].set_xlabel(r"$|\theta_A|$")
    ax[0, 0].set_ylabel(r"$|\theta_S|$")
    ax[0, 0].set_title("first contact (solid), snap type 1 (dashed)", fontsize=9)
    ax[0, 0].legend(fontsize=7)
    ax[0, 1].plot(orange[0], orange[1], color=ORANGE, label="snap type 1 (yellow spot)")
    ax[0, 1].plot(blue[0], blue[1], color=BLUE, label="first self-contact")
    ax[0, 1].set_xlabel("$d / l$")
    ax[0, 1].set_ylabel(r"$|\theta_S|$ at $\theta_A = 0$")
    ax[0, 1].set_xlim(0, 0.5)
    ax[0, 1].legend(fontsize=8)
    if example is not None:
        e = example
        s = np.linspace(0.0, 1.0, 801)
        ax[0, 2].plot(e.x(s), e.y(s), color=BLUE)  # type: ignore[attr-defined]
        ax[0, 2].set_aspect("equal")
        th = 0.5 * (e.theta_l - e.theta_0)  # type: ignore[attr-defined]
        ax[0, 2].set_title(f"d = {e.d:g} l, theta_A = 0, |theta_S| = {th / math.pi:.3g} pi",  # type: ignore[attr-defined]
                           fontsize=9)
    for a in ax.ravel():
        a.grid(alpha=0.3)
    fig.suptitle("Self-intersecting elastica (Sect. 3.4)")
    fig.tight_layout()
    return fig


def plot_exp(d: np.ndarray, theta_0: np.ndarray, exp_b: tuple[np.ndarray, np.ndarray],
             crossing: tuple[np.ndarray, np.ndarray]) -> Figure:
    """Fig. exp (right): the critical ``theta_0`` against ``d/l`` for ``theta_l = 0`` -- Exp.
    A (fixed ``d``: the curve), Exp. B (fixed ``theta_0``: crosses) and the snap curves'
    crossings of ``theta_A = -theta_S`` (circles)."""
    fig, ax = _figure(6.5, 5.0, 1, 1)
    a = ax[0, 0]
    a.plot(d, theta_0, color=ORANGE, label="Exp. A path (fixed d), follow")
    a.plot(exp_b[0], exp_b[1], "x", color="k", label="Exp. B path (fixed theta_0), follow")
    a.plot(crossing[0], crossing[1], "o", mfc="none", color=BLUE,
           label="snap curves on theta_A = -theta_S")
    a.set_xlabel("$d / l$")
    a.set_ylabel(r"$\theta_0$ at snap ($\theta_l = 0$)")
    a.set_xlim(0, 1)
    a.set_ylim(0, None)
    a.grid(alpha=0.3)
    a.legend(fontsize=8)
    a.set_title("Critical snap conditions for theta_l = 0 (Sect. 5.1, Fig. exp)", fontsize=9)
    fig.tight_layout()
    return fig
