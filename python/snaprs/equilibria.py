"""Every equilibrium of the strip for given end conditions (paper Sect. 2-3).

An equilibrium is an elastica through the controlled ends: the non-inflectional family
(parameters ``beta``, ``xi``) or the inflectional one (``beta``, ``eta``, with ``m``
interior inflection points and ``p`` the sign of the curvature at ``s = 0``), solving the
end-condition system of eqn (sistPOSnoflex). Units: lengths in ``l``, forces in ``B/l^2``,
moments and energies in ``B/l``; angles are rotations in radians.

Status: the enumeration is a first, brute-force version (Newton from a grid of seeds in
each family's window, in the variable ``v = atanh(k)`` that reaches shapes next to the
separatrix). It is complete on its grid but slow (~0.1-0.3 s per point); the fast
enumerator of the equilibria issue replaces it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from snaprs import _core
from snaprs._core import Equilibrium

__all__ = ["Equilibrium", "equilibria", "equilibria_AS", "equilibria_batch"]


def equilibria(d: float, theta_0: float, theta_l: float, *, m_max: int = 2) -> list[Equilibrium]:
    """All equilibria with at most ``m_max`` inflection points (eqn sistPOSnoflex).

    Args:
        d: distance between the ends, in units of ``l``, ``0 <= d <= 1``.
        theta_0: rotation of the end ``s = 0`` (radians, unbounded).
        theta_l: rotation of the end ``s = l`` (radians, unbounded).
        m_max: largest number of interior inflection points searched (only ``m <= 2`` can
            be stable, paper Sect. 4).

    Returns:
        The equilibria, each an :class:`Equilibrium` with ``family``, ``m``, ``p``,
        ``beta``, ``eta`` or ``xi`` (the other is ``None``), ``k_complement``, ``gamma_l``
        (eqn gammasol), ``energy`` (eqn energyexplicit, ``B/l``), reactions ``R_x``,
        ``R_y`` (``B/l^2``; the Lagrange multipliers of eqn eptSP, ``R = B gamma^2`` at
        inclination ``beta``: for the buckled strip ``R_x > 0`` is the compressive thrust),
        end moments ``M_0 = B theta'(0)``, ``M_l = B theta'(l)`` (``B/l``, counter-clockwise
        positive), and the fields ``theta(s)``, ``curvature(s)``, ``x(s)``, ``y(s)``
        (eqns rotasol, X1X2; ``s`` in units of ``l``, scalar or array).

    Raises:
        DomainError: NaN/inf input or ``d`` outside ``[0, 1]``.
    """
    return _core.equilibria(float(d), float(theta_0), float(theta_l), int(m_max))


def equilibria_AS(
    d: float, theta_A: float, theta_S: float, *, m_max: int = 2
) -> list[Equilibrium]:
    """:func:`equilibria` in the antisymmetric/symmetric parametrisation (eqn thetasymeasym):
    ``theta_0 = theta_A - theta_S``, ``theta_l = theta_A + theta_S`` (radians)."""
    return equilibria(d, theta_A - theta_S, theta_A + theta_S, m_max=m_max)


def equilibria_batch(
    d: ArrayLike,
    theta_0: ArrayLike,
    theta_l: ArrayLike,
    *,
    m_max: int = 2,
    threads: int | None = None,
) -> list[list[Equilibrium]]:
    """:func:`equilibria` at many end conditions, in parallel Rust threads.

    Args:
        d, theta_0, theta_l: arrays broadcast against each other (units as in
            :func:`equilibria`); the result is flattened in C order.
        m_max: largest number of interior inflection points searched.
        threads: Rust threads (default: all cores); the result does not depend on it.

    Returns:
        One list of :class:`Equilibrium` per point.

    Raises:
        DomainError: a NaN/inf value or a ``d`` outside ``[0, 1]``, naming its index.
    """
    dd, t0, tl = (
        np.ascontiguousarray(a, dtype=np.float64).reshape(-1)
        for a in np.broadcast_arrays(
            np.asarray(d, dtype=np.float64),
            np.asarray(theta_0, dtype=np.float64),
            np.asarray(theta_l, dtype=np.float64),
        )
    )
    return _core.equilibria_batch(dd, t0, tl, int(m_max), threads)
