"""The energy released at a snap (paper Sect. 3.5, Fig. deltaenergysnap1): the elastic
energy of the critical state minus that of the stable state it lands on at the same end
conditions, each from its closed form (eqn energyexplicit), in ``B/l``.

How: the critical states are the points of the type 1 snap curve (``snaprs.snap_curves``,
each an exact marginally stable equilibrium); the landing of each is
``snaprs_paths::landing`` (an energy descent of a discrete strip along the unstable mode,
polished to the exact stable equilibrium of the same ends, ``rust/paths/src/landing/``),
exposed as :func:`landing`. The symmetric section ``theta_A = 0`` (the yellow spot, where
the snap is the unstable-symmetric bifurcation) is found by :func:`symmetric_release`:
``snaprs.follow`` along ``theta_S`` at ``theta_A = 0`` from the buckled start to its snap.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from snaprs import _core
from snaprs._core import Equilibrium, Landing
from snaprs.errors import DomainError, SnaprsError

__all__ = ["EnergyRelease", "Landing", "SymmetricRelease", "energy_release", "landing",
           "max_symmetric_release", "symmetric_release"]


def landing(critical: Equilibrium, *, segments: int = 128, direction: int = 1,
            m_max: int = 2, enumerate: bool = False) -> Landing:
    """Where the strip lands when it snaps from ``critical`` (paper Sect. 4.1, 3.5).

    Args:
        critical: a marginally stable equilibrium (a snap curve's critical state, or a
            snap event's ``critical``).
        segments: segments of the discrete strip the energy descent runs on, in
            ``[16, 4096]``.
        direction: +1 or -1, the side pushed to where both sides of the unstable mode
            descend alike (the symmetric bifurcation at ``theta_A = 0``, whose landings are
            mirror images): +1 a larger mean rotation ``int theta ds``.
        m_max: largest inflection number of the landing, ``0 <= m_max <= 1000``.
        enumerate: polish the discrete minimum by enumeration first (slower; the same
            landing).

    Returns:
        A :class:`Landing`: ``state`` (the stable equilibrium at ``critical``'s ends),
        ``energy_release`` (``critical.energy - state.energy``, ``B/l``), the same from
        the discrete strip (``discrete_release``), ``descent_distance`` (``max |delta
        theta|`` at the nodes, radians), ``discretisation_error``, ``side``, ``tie``.

    Raises:
        DomainError: an option out of range. NumericalError: no landing found (the state
            is not critical, or the descent returns next to it). ResolutionError: a
            candidate under a load beyond the resolved range.
    """
    return _core.landing(critical, int(segments), int(direction), int(m_max), bool(enumerate))


@dataclass(frozen=True, eq=False)
class EnergyRelease:
    """The energy released along the type 1 snap curve of ``p`` at end distance ``d`` (Fig.
    deltaenergysnap1, left): per critical point its end rotations ``theta_A``, ``theta_S``
    (radians), ``ratio = |theta_A| / theta_A_bif`` (``theta_A_bif``: the red spot's
    ``|theta_A|`` on ``theta_S = 0``, where the type 1 curve reaches its largest
    ``|theta_A|``), the critical energy ``E_0``, the landing's ``E_1``, ``delta_E = E_0 -
    E_1`` (``B/l``) and ``relative = delta_E / E_0``; NaN where no landing was found (at
    the red spot itself no snap occurs). ``critical`` and ``landed`` are the states."""

    d: float
    p: int
    theta_A_bif: float
    theta_A: np.ndarray
    theta_S: np.ndarray
    ratio: np.ndarray
    E_0: np.ndarray
    E_1: np.ndarray
    delta_E: np.ndarray
    relative: np.ndarray
    critical: list[Equilibrium]
    landed: list[Equilibrium | None]


def energy_release(d: float, *, p: int = 0, points: int = 41,
                   threads: int | None = None) -> EnergyRelease:
    """``Delta E`` and ``Delta E / E_0`` along the type 1 snap curve at ``d`` (paper Sect.
    3.5, Fig. deltaenergysnap1, left column).

    Args:
        d: end distance, ``0 < d < 1`` (units of ``l``).
        p: the buckled start whose snap curve is used (0 or 1; mirror images, the same
            release).
        points: critical points along the curve (equally spaced in arclength, each solved
            again: ``snap_curves(d, points=...)``), at least 3.
        threads: Rust threads for the snap curve (the result does not depend on it).

    Returns:
        :class:`EnergyRelease`, ordered by ``ratio``.

    Raises:
        DomainError: ``d``, ``p`` or ``points`` out of range, or no type 1 curve at ``d``.
    """
    from snaprs.curves import snap_curves

    if not (isinstance(points, int) and points >= 3):
        raise DomainError(f"energy_release: argument points: {points!r} must be an integer >= 3")
    if p not in (0, 1):
        raise DomainError(f"energy_release: argument p: {p!r} must be 0 or 1")
    sc = snap_curves(float(d), points=points, type2=False, threads=threads)
    curves = sc.of(type=1, p=p)
    if not curves:
        raise DomainError(f"energy_release: argument d: no type 1 snap curve at d = {d}")
    c = curves[0]
    red = [s for s in sc.red if s.type == 1 and s.p == p]
    theta_A_bif = abs(red[0].theta_A) if red else float(np.max(np.abs(c.theta_A)))
    E_0 = np.array([s.energy for s in c.states])
    E_1 = np.full(len(c.states), np.nan)
    landed: list[Equilibrium | None] = []
    for k, s in enumerate(c.states):
        try:
            lnd = landing(s)
        except SnaprsError:
            landed.append(None)
            continue
        landed.append(lnd.state)
        E_1[k] = lnd.state.energy
    ratio = np.abs(c.theta_A) / theta_A_bif
    order = np.argsort(ratio, kind="stable")
    dE = E_0 - E_1
    return EnergyRelease(
        d=sc.d, p=p, theta_A_bif=theta_A_bif, theta_A=c.theta_A[order],
        theta_S=c.theta_S[order], ratio=ratio[order], E_0=E_0[order], E_1=E_1[order],
        delta_E=dE[order], relative=(dE / E_0)[order],
        critical=[c.states[k] for k in order], landed=[landed[k] for k in order])


@dataclass(frozen=True)
class SymmetricRelease:
    """The snap at ``theta_A = 0`` (the yellow spot of type 1) at end distance ``d``: its
    critical ``theta_S`` (radians, the sign of the path followed), the critical energy
    ``E_0``, the landing's ``E_1`` and ``delta_E = E_0 - E_1`` (``B/l``), ``relative =
    delta_E / E_0``, and the two states."""

    d: float
    theta_S: float
    E_0: float
    E_1: float
    delta_E: float
    relative: float
    critical: Equilibrium
    landed: Equilibrium


def symmetric_release(d: float, *, p: int = 0, tol: float = 1e-10) -> SymmetricRelease:
    """The energy released at the symmetric snap, ``theta_A = 0`` (Fig. deltaenergysnap1,
    right column): ``snaprs.follow`` from the buckled start ``p`` along ``theta_S`` at
    ``theta_A = 0`` (increasing for ``p = 0``, decreasing for ``p = 1``) to its first snap,
    the critical state solved directly and its landing.

    Args:
        d: end distance, ``0 < d < 1`` (units of ``l``).
        p: the buckled start (0 or 1; mirror images, the same release).
        tol: width in ``tau`` of the bisection that brackets the snap.

    Raises:
        DomainError: ``d`` or ``p`` out of range. NumericalError: no snap, or no critical
            state or landing, along the path.
    """
    from snaprs.errors import NumericalError

    snap = symmetric_snap(d, p=p, tol=tol)
    crit, lnd = snap.critical, snap.landing
    if crit is None or lnd is None:
        raise NumericalError(f"symmetric_release: the snap at d = {d} has no critical state "
                             f"or landing ({snap.landing_error})")
    e0, e1 = crit.energy, lnd.energy
    return SymmetricRelease(d=float(d), theta_S=snap.theta_S, E_0=e0, E_1=e1,
                            delta_E=e0 - e1, relative=(e0 - e1) / e0, critical=crit,
                            landed=lnd)


def symmetric_snap(d: float, *, p: int = 0, tol: float = 1e-10) -> _Snap:
    """The first snap of ``snaprs.follow`` from the buckled start ``p`` along ``theta_S``
    (from 0 to ``pi`` for ``p = 0``, to ``-pi`` for ``p = 1``) at ``theta_A = 0`` and fixed
    ``d``: the yellow spot of type 1."""
    from snaprs.errors import NumericalError
    from snaprs.paths import Path, follow

    if p not in (0, 1):
        raise DomainError(f"symmetric_snap: argument p: {p!r} must be 0 or 1")
    sign = 1.0 if p == 0 else -1.0
    b = follow(Path.AS([(float(d), 0.0, 0.0), (float(d), 0.0, sign * math.pi)]), "buckled",
               p=p, tol=tol)
    snaps = [e for e in b.events if e.kind == "snap"]
    if not snaps:
        raise NumericalError(f"symmetric_snap: no snap along theta_S at theta_A = 0, d = {d}")
    e = snaps[0]
    theta_S = e.theta_S if e.critical is None else 0.5 * (e.critical.theta_l
                                                          - e.critical.theta_0)
    return _Snap(theta_S=theta_S, critical=e.critical, landing=e.landing,
                 landing_error=e.landing_error, snap_type=e.snap_type, branch=b)


@dataclass(frozen=True, eq=False)
class _Snap:
    theta_S: float
    critical: Equilibrium | None
    landing: Equilibrium | None
    landing_error: str | None
    snap_type: int | None
    branch: object


def max_symmetric_release(*, bracket: tuple[float, float] = (0.1, 0.3), xtol: float = 1e-5,
                          p: int = 0) -> SymmetricRelease:
    """The largest energy release at ``theta_A = 0`` over the end distance (Sect. 3.5: the
    paper finds about ``76.67 B/l`` at ``d ~ 0.189 l``): a bounded 1-D optimisation (scipy's
    Brent on ``-delta_E(d)``, ``xatol`` ``xtol`` in ``d``) over ``bracket`` of
    :func:`symmetric_release`."""
    from scipy.optimize import minimize_scalar

    r = minimize_scalar(lambda d: -symmetric_release(d, p=p).delta_E, bounds=bracket,
                        method="bounded", options={"xatol": xtol})
    return symmetric_release(float(r.x), p=p)
