"""Snap curves at a fixed end distance (paper Sect. 4.1, 4.3): the end rotations where a
stable state of the buckled start ``p`` loses stability, type 1 (orange: snap-through to
the other buckled shape) and type 2 (brown: the strip turns over), with the red spots
(pitchforks, no snap) and yellow spots (unstable-symmetric bifurcation at the snap).

How (``rust/paths/src/curves/``): seeds from a few rays followed from the origin to
their snaps, then the fold continued in the ``theta_A - theta_S`` plane (a secant
predictor, the critical condition solved along the normal as corrector), stopping at
``theta_S = 0`` and ``theta_A = 0, +-pi`` where the spots are solved exactly. ``theta_A``
is continued from the origin (not wrapped): type 1 lies in ``|theta_A| < pi``, type 2 in
``pi <= |theta_A| < 2 pi`` (shifted into ``[-pi, pi]`` by eqn shiftingrule it lies next to
``theta_A = +-pi``, as in the paper's figures).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from snaprs import _core
from snaprs._core import Equilibrium

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["SnapCurve", "SnapCurves", "Spot", "YellowThreshold", "snap_curves", "yellow_threshold"]


def shifted(theta_A: Any) -> Any:
    """``theta_A - 2 pi floor(1/2 + theta_A / (2 pi))``, in ``[-pi, pi]`` (eqn shiftingrule),
    elementwise (``snaprs_elastica::ends::shift_theta_a``)."""
    a = np.asarray(theta_A, dtype=float)
    return _core.shifted(np.ascontiguousarray(a.ravel())).reshape(a.shape)[()]


@dataclass(frozen=True, eq=False)
class SnapCurve:
    """One snap curve: ``type`` 1 or 2, the ``p`` of the buckled start whose state snaps on
    it, and per point the end rotations ``theta_A``, ``theta_S`` (radians; ``theta_A``
    continued from the origin) and the critical state's ``energy``, ``M_0``, ``M_l``
    (``B/l``), ``m`` and the ``states`` themselves."""

    type: int
    p: int
    theta_A: np.ndarray
    theta_S: np.ndarray
    energy: np.ndarray
    M_0: np.ndarray
    M_l: np.ndarray
    m: np.ndarray
    states: list[Equilibrium]


@dataclass(frozen=True)
class Spot:
    """A red (pitchfork) or yellow (unstable-symmetric bifurcation) spot on a snap curve of
    ``type`` and ``p``, at ``(theta_A, theta_S)``, with the critical ``state`` there."""

    type: int
    p: int
    theta_A: float
    theta_S: float
    state: Equilibrium


@dataclass(frozen=True, eq=False)
class SnapCurves:
    """Both snap curves of each ``p`` at end distance ``d`` and their spots."""

    d: float
    curves: tuple[SnapCurve, ...]
    red: tuple[Spot, ...]
    yellow: tuple[Spot, ...]
    #: ``(type, p)`` of the curves asked for that could not be traced (type 2 at
    #: ``d >~ 0.8``, where no seed ray gives a critical state the solver resolves)
    missing: tuple[tuple[int, int], ...] = ()

    def of(self, type: int | None = None, p: int | None = None) -> list[SnapCurve]:
        """The curves of a type and/or a ``p``."""
        return [c for c in self.curves
                if (type is None or c.type == type) and (p is None or c.p == p)]

    def plot(self, ax: Axes | None = None, *, wrap: bool = False,
             title: str | None = None) -> Axes:
        """Draws the curves in the ``theta_A - theta_S`` plane (orange type 1, brown type
        2; solid ``p = 0``, dashed ``p = 1``) with the red and yellow spots; ``wrap``
        shifts ``theta_A`` into ``[-pi, pi]`` (eqn shiftingrule). Returns the axes."""
        from snaprs.plotting import plot_snap_curves

        return plot_snap_curves(self, ax=ax, wrap=wrap, title=title)


def snap_curves(
    d: float,
    *,
    spacing: float = 0.05,
    points: int = 0,
    m_max: int = 2,
    threads: int | None = None,
    type2: bool = True,
) -> SnapCurves:
    """The snap curves at end distance ``d`` (paper Sect. 4.1, Figs. fig_incremdxp06,
    fig_collectiond1, fig_collectiond2) and their red and yellow spots (Sect. 4.3).

    Args:
        d: end distance, ``0 < d < 1`` (units of ``l``).
        spacing: target step of the trace in the plane (radians).
        points: points per curve, equally spaced in arclength and each solved again
            (0: the traced points).
        m_max: largest inflection number considered, ``0 <= m_max <= 1000``.
        threads: Rust threads (default: all cores); the result does not depend on it.
        type2: also trace the type 2 curves.

    Returns:
        :class:`SnapCurves`; its ``missing`` lists the curves that could not be traced
        (no seed). Type 2 is traced whole (from ``theta_S = 0`` to its red spots on
        ``|theta_A| = pi``) up to ``d ~ 0.85``; beyond, where the snapping states are tight
        loops (``v`` above ~18, up to 185), only arcs of it (``d = 0.9``: from its seed
        at ``theta_S ~ -0.57`` to the red spot) or its seeds alone (``d >= 0.95``).

    Raises:
        DomainError: ``d`` or an option out of range. ConvergenceError: a seed ray could
            not be followed.
    """
    r = _core.snap_curves(float(d), float(spacing), int(points), int(m_max), threads,
                          bool(type2))
    curves = tuple(
        SnapCurve(type=c.type, p=c.p, theta_A=c.theta_A, theta_S=c.theta_S, energy=c.energy,
                  M_0=c.M_0, M_l=c.M_l, m=c.m, states=list(c.states))
        for c in r.curves)

    def spots(found: list[_core.SpotResult]) -> tuple[Spot, ...]:
        return tuple(Spot(type=s.type, p=s.p, theta_A=s.theta_A, theta_S=s.theta_S,
                          state=s.state) for s in found)

    found = {(c.type, c.p) for c in curves}
    missing = tuple((t, p) for t in ((1, 2) if type2 else (1,)) for p in (0, 1)
                    if (t, p) not in found)
    return SnapCurves(d=r.d, curves=curves, red=spots(r.red), yellow=spots(r.yellow),
                      missing=missing)


@dataclass(frozen=True)
class YellowThreshold:
    """Where the yellow spots of type 2 on ``theta_S = 0`` stop existing: ``d`` (units of
    ``l``) with its estimated ``error``, and the roots on the two grids it is extrapolated
    from (``d_coarse`` on 1024 steps, ``d_fine`` on 2048)."""

    d: float
    error: float
    d_coarse: float
    d_fine: float


def yellow_threshold() -> YellowThreshold:
    """The end distance below which the type 2 (brown) snap curve meets ``theta_S = 0`` at a
    yellow spot (paper Sect. 4.3, "Yellow spots" and its footnote: ``d <= 0.369 l``).

    There the crossing is the null-moment state (one inflection, null curvature at both
    ends, chord ``1 - 2E/K = d`` on the reversed resultant), critical by the mode that slides
    it along its elastica (eqn SLproblem at ``zeta = 1`` for every ``d``). The threshold is
    where a second eigenvalue of that state reaches ``zeta = 1`` (beyond it the state is
    unstable by its second variation and the curve crosses the axis elsewhere): the root in
    ``d`` of the determinant of the two linearised constraints (eqns isoperim) on the
    shooting solutions, by Brent's method on Numerov grids of 1024 and 2048 steps,
    Richardson-extrapolated. See ``docs/yellow_spots.md``: snaprs finds ``d = 0.36994``;
    the paper's ``delta^4 V`` rule on the numerical ``delta^3 V`` gave 0.3474.

    Returns:
        :class:`YellowThreshold` (``d`` and ``error`` in units of ``l``).

    Raises:
        ConvergenceError: the criterion has no sign change in ``[0.30, 0.45]``.
    """
    return YellowThreshold(*_core.yellow_threshold())
