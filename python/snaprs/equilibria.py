"""Every equilibrium of the strip for given end conditions (paper Sect. 2-3).

An equilibrium is an elastica through the controlled ends: the non-inflectional family
(parameters ``beta``, ``xi``) or the inflectional one (``beta``, ``eta``, with ``m``
interior inflection points and ``p`` the sign of the curvature at ``s = 0``), solving the
end-condition system of eqn (sistPOSnoflex). Units: lengths in ``l``, forces in ``B/l^2``,
moments and energies in ``B/l``; angles are rotations in radians.

How every root is found: the residual of eqn (sistPOSnoflex) is sampled on a grid over
each family's window in ``(beta, v = atanh k)`` (``resolution`` samples per direction; one
sample serves every inflectional ``(m, p)``), each cell where both components change sign is
split twice more, and Newton runs from the cells that bracket a root. The grid reaches
``v ~ 10 / (1 - d)``: next to ``d = l`` the shapes are boundary layers under a tension
``gamma l ~ 1 / (1 - d)``, with ``1 - eta`` far below any double, evaluated in their
separatrix forms. Degenerate end conditions have their own answers: ``d = 1`` gives the
straight strip (``theta_0 = theta_l = 2 j pi``) or nothing; the force-free circular arc is
returned where it meets the ends; at ``d = 0``, ``theta_0 = theta_l`` the figure-eight can be
clamped at any of its points, and one representative per ``(m, p)`` is returned with
``continuum = True``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from snaprs import _core
from snaprs._core import Equilibrium

__all__ = ["Equilibrium", "equilibria", "equilibria_AS", "equilibria_batch"]


def equilibria(
    d: float,
    theta_0: float,
    theta_l: float,
    *,
    m_max: int = 2,
    resolution: tuple[int, int] = (24, 24),
) -> list[Equilibrium]:
    """All equilibria with at most ``m_max`` inflection points (eqn sistPOSnoflex).

    Args:
        d: distance between the ends, in units of ``l``, ``0 <= d <= 1``.
        theta_0: rotation of the end ``s = 0`` (radians, unbounded).
        theta_l: rotation of the end ``s = l`` (radians, unbounded).
        m_max: largest number of interior inflection points searched (only ``m <= 2`` can
            be stable, paper Sect. 4), ``0 <= m_max <= 1000``; with a fine ``resolution``
            the frame of samples ``(2 m_max + 2) (n_beta + 16) (n_v + 4)`` is at most
            ``2**24`` (e.g. ``m_max <= 6`` at ``(1024, 1024)``).
        resolution: samples ``(n_beta, n_v)`` of each family's window, each in
            ``[4, 1024]``. Coarser is faster and may miss close pairs of roots
            (``python -m snaprs.bench equilibria`` prints the trade-off).

    Returns:
        The equilibria, each an :class:`Equilibrium` with ``family``, ``m``, ``p``,
        ``beta``, ``eta`` or ``xi`` (the other is ``None``), ``k_complement``, ``gamma_l``
        (eqn gammasol), ``energy`` (eqn energyexplicit, ``B/l``), reactions ``R_x``,
        ``R_y`` (``B/l^2``; the Lagrange multipliers of eqn eptSP, ``R = B gamma^2`` at
        inclination ``beta``: for the buckled strip ``R_x > 0`` is the compressive thrust),
        end moments ``M_0 = B theta'(0)``, ``M_l = B theta'(l)`` (``B/l``, counter-clockwise
        positive), ``continuum`` (a representative of a continuum, see the module notes),
        and the fields ``theta(s)``, ``curvature(s)``, ``x(s)``, ``y(s)`` (eqns rotasol,
        X1X2; ``s`` in units of ``l``, scalar or array).

        Sign conventions (paper Fig. 1 and eqn eptSP): ``x`` runs along the chord from
        the end ``s = 0`` to the end ``s = l``, ``y`` a quarter turn counter-clockwise
        from it; rotations are counter-clockwise positive. ``M_0 = B theta'(0)`` and
        ``M_l = B theta'(l)`` are the multipliers of eqn eptSP: the clamp at ``s = l``
        applies the counter-clockwise moment ``M_l`` to the strip, the clamp at ``s = 0``
        applies ``-M_0`` (the force-free arc from ``theta_0 = -pi/4`` to
        ``theta_l = pi/4`` has ``M_0 = M_l = pi/2``). ``(R_x, R_y) = R (cos beta, sin beta)``
        is the force the clamp at ``s = 0`` applies to the strip, the clamp at ``s = l``
        applies the opposite: ``R_x > 0`` pushes the ends together (the buckled strip),
        ``R_x < 0`` pulls them apart (the strip pulled straight next to ``d = l``). The
        balance of moments reads ``M_l - M_0 = d R_y``.

    Raises:
        DomainError: NaN/inf input, ``d`` outside ``[0, 1]``, or ``m_max`` or
            ``resolution`` outside its range.
    """
    return at_ends(d, theta_0, theta_l, m_max, resolution, stable=False)


def at_ends(d: float, theta_0: float, theta_l: float, m_max: int,
            resolution: tuple[int, int], *, stable: bool) -> list[Equilibrium]:
    """:func:`equilibria`, or with ``stable`` :func:`snaprs.stable_equilibria`: one call of
    the core with the arguments converted."""
    return _core.equilibria(float(d), float(theta_0), float(theta_l), int(m_max),
                            (int(resolution[0]), int(resolution[1])), bool(stable))


def equilibria_AS(
    d: float,
    theta_A: float,
    theta_S: float,
    *,
    m_max: int = 2,
    resolution: tuple[int, int] = (24, 24),
) -> list[Equilibrium]:
    """:func:`equilibria` in the antisymmetric/symmetric parametrisation (eqn thetasymeasym):
    ``theta_0 = theta_A - theta_S``, ``theta_l = theta_A + theta_S`` (radians)."""
    return equilibria(d, theta_A - theta_S, theta_A + theta_S, m_max=m_max,
                      resolution=resolution)


def flat_ends(
    d: ArrayLike, theta_0: ArrayLike, theta_l: ArrayLike
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``d``, ``theta_0``, ``theta_l`` broadcast against each other and flattened in C
    order as contiguous float64 arrays (the batch functions' input)."""
    dd, t0, tl = (
        np.ascontiguousarray(a, dtype=np.float64).reshape(-1)
        for a in np.broadcast_arrays(
            np.asarray(d, dtype=np.float64),
            np.asarray(theta_0, dtype=np.float64),
            np.asarray(theta_l, dtype=np.float64),
        )
    )
    return dd, t0, tl


def equilibria_batch(
    d: ArrayLike,
    theta_0: ArrayLike,
    theta_l: ArrayLike,
    *,
    m_max: int = 2,
    threads: int | None = None,
    resolution: tuple[int, int] = (24, 24),
) -> list[list[Equilibrium]]:
    """:func:`equilibria` at many end conditions, in parallel Rust threads.

    Args:
        d, theta_0, theta_l: arrays broadcast against each other (units as in
            :func:`equilibria`); the result is flattened in C order.
        m_max: largest number of interior inflection points searched (as in
            :func:`equilibria`); ``len(d) * (m_max + 1) <= 2**23`` per call (split a
            larger batch).
        threads: Rust threads (default: all cores); the result does not depend on it.
        resolution: as in :func:`equilibria`.

    The work runs in blocks of 512 points with the GIL released; Ctrl-C between blocks
    raises ``KeyboardInterrupt``.

    Returns:
        One list of :class:`Equilibrium` per point.

    Raises:
        DomainError: a NaN/inf value or a ``d`` outside ``[0, 1]``, naming its index.
    """
    return batch_at_ends(d, theta_0, theta_l, m_max, threads, resolution, stable=False)


def batch_at_ends(d: ArrayLike, theta_0: ArrayLike, theta_l: ArrayLike, m_max: int,
                  threads: int | None, resolution: tuple[int, int], *,
                  stable: bool) -> list[list[Equilibrium]]:
    """:func:`equilibria_batch`, or with ``stable`` :func:`snaprs.stable_equilibria_batch`:
    one call of the core with the arguments broadcast, flattened and converted."""
    dd, t0, tl = flat_ends(d, theta_0, theta_l)
    return _core.equilibria_batch(dd, t0, tl, int(m_max), threads,
                                  (int(resolution[0]), int(resolution[1])), bool(stable))
