"""Elliptic integrals and Jacobi elliptic functions in the paper's **modulus** ``k``.

Conventions
-----------
The paper (Cazzolli & Dal Corso 2019, Sect. 2-3) and DLMF write ``K(phi, k)`` with the
*modulus* ``k``; scipy and mpmath use the *parameter* ``m = k**2``. Every function here takes
``k`` as a **keyword-only** argument so that scipy's ``m`` cannot be passed by mistake:
scipy's ``ellipkinc(phi, m)`` is ``ellipf(phi, k=sqrt(m))``. The sign of ``k`` is irrelevant.
Near ``k = 1`` the core works with ``k' ** 2 = (1 - k)(1 + k)``; squaring ``k`` first would
lose up to 1e5 ulp there.

Domains
-------
- ``|k| < 1``: every real ``phi`` / ``u`` (amplitudes of hundreds of turns are reduced
  exactly by quasi-periodicity, ``F(phi + n pi) = F(phi) + 2 n K``).
- ``k = 1``: ``F(phi, 1) = asinh(tan phi)`` is finite for ``|phi| < pi/2`` and ``+-inf``
  beyond (the integral diverges, like ``K(1) = inf``); ``E(phi, 1)``, ``sn = tanh``,
  ``cn = dn = sech``, ``am = gd`` are finite for every argument.
- ``|k| > 1``: ``F`` and ``E`` on the real branch ``|phi| <= arcsin(1/k)``; Jacobi functions
  and ``jacobi_epsilon`` for every real ``u`` (reciprocal-modulus transformation,
  Byrd & Friedman 162.01, quoted in the paper's footnote to eqn (rotasol)).

Outside the domain, or for NaN/inf input, a :class:`snaprs.DomainError` (a ``ValueError``)
names the argument and the allowed range; nothing returns NaN silently.

Accuracy (measured against mpmath at 60 digits, ``tests/data/elliptic_reference.tsv``;
error in ulp divided by the condition number in ``phi`` or ``u``): at most 4 ulp for ``F``,
``am``, ``sn``, ``cn``, ``dn`` and 16 ulp for ``E`` and ``jacobi_epsilon``; see
``docs/accuracy.md``.

Arrays
------
Inputs broadcast like numpy ufuncs; the result is a float64 array (a Python ``float`` for
scalar input). Large arrays are split over ``threads`` Rust threads (default: all cores)
with the GIL released; the result does not depend on the number of threads.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from snaprs import _core

__all__ = ["ellipe", "ellipeinc", "ellipf", "ellipj", "ellipk", "jacobi_epsilon"]

Float = float | NDArray[np.float64]
_ScalarFn = Callable[[float, float], float]
_IntoFn = Callable[..., None]


def _is_scalar(a: NDArray[np.float64]) -> bool:
    return a.ndim == 0


def _prepare(
    x: ArrayLike, k: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], tuple[int, ...]]:
    """Broadcasts ``x`` against ``k``; returns contiguous 1-D views and the result shape.

    A single modulus stays a length-1 array, so the core computes its complete integrals
    once; data that need no broadcasting are passed without a copy.
    """
    xa = np.asarray(x, dtype=np.float64)
    ka = np.asarray(k, dtype=np.float64)
    shape = np.broadcast_shapes(xa.shape, ka.shape)
    xs = np.ascontiguousarray(np.broadcast_to(xa, shape)).reshape(-1)
    if ka.size == 1:
        ks = np.ascontiguousarray(ka).reshape(1)
    else:
        ks = np.ascontiguousarray(np.broadcast_to(ka, shape)).reshape(-1)
    return xs, ks, shape


def _binary(
    scalar: _ScalarFn, into: _IntoFn, x: ArrayLike, k: ArrayLike, threads: int | None
) -> Float:
    xa = np.asarray(x, dtype=np.float64)
    ka = np.asarray(k, dtype=np.float64)
    if _is_scalar(xa) and _is_scalar(ka):
        return scalar(float(xa), float(ka))
    xs, ks, shape = _prepare(xa, ka)
    out = np.empty(shape, dtype=np.float64)
    if xs.size:
        into(xs, ks, out.reshape(-1), threads)
    return out


def _unary(
    scalar: Callable[[float], float], into: _IntoFn, k: ArrayLike, threads: int | None
) -> Float:
    ka = np.asarray(k, dtype=np.float64)
    if _is_scalar(ka):
        return scalar(float(ka))
    ks = np.ascontiguousarray(ka).reshape(-1)
    out = np.empty(ka.shape, dtype=np.float64)
    if ks.size:
        into(ks, out.reshape(-1), threads)
    return out


@overload
def ellipf(phi: float, /, *, k: float, threads: int | None = None) -> float: ...
@overload
def ellipf(phi: ArrayLike, /, *, k: ArrayLike, threads: int | None = None) -> Float: ...
def ellipf(phi: ArrayLike, /, *, k: ArrayLike, threads: int | None = None) -> Float:
    """Incomplete elliptic integral of the first kind ``F(phi, k)``.

    ``F(phi, k) = int_0^phi dt / sqrt(1 - k^2 sin^2 t)`` (the paper's ``K(sigma, k)`` in
    eqns (gammasol), (rotasol); DLMF 19.2.4). Dimensionless.

    Args:
        phi: amplitude in radians, any real (for ``|k| > 1``: ``|phi| <= arcsin(1/k)``).
        k: modulus (keyword-only; scipy's parameter is ``m = k**2``).
        threads: Rust threads for large arrays (default: all cores).

    Returns:
        ``float`` for scalar input, else a float64 array of the broadcast shape.

    Raises:
        DomainError: NaN/inf input, or ``phi`` outside the real branch for ``|k| > 1``.
    """
    return _binary(_core.ellipf, _core.ellipf_into, phi, k, threads)


@overload
def ellipeinc(phi: float, /, *, k: float, threads: int | None = None) -> float: ...
@overload
def ellipeinc(phi: ArrayLike, /, *, k: ArrayLike, threads: int | None = None) -> Float: ...
def ellipeinc(phi: ArrayLike, /, *, k: ArrayLike, threads: int | None = None) -> Float:
    """Incomplete elliptic integral of the second kind ``E(phi, k)``.

    ``E(phi, k) = int_0^phi sqrt(1 - k^2 sin^2 t) dt`` (paper, definition after eqn
    (ABAB); DLMF 19.2.5). Dimensionless.

    Args:
        phi: amplitude in radians, any real (for ``|k| > 1``: ``|phi| <= arcsin(1/k)``).
        k: modulus (keyword-only).
        threads: Rust threads for large arrays (default: all cores).

    Raises:
        DomainError: NaN/inf input, or ``phi`` outside the real branch for ``|k| > 1``.
    """
    return _binary(_core.ellipeinc, _core.ellipeinc_into, phi, k, threads)


@overload
def ellipk(*, k: float, threads: int | None = None) -> float: ...
@overload
def ellipk(*, k: ArrayLike, threads: int | None = None) -> Float: ...
def ellipk(*, k: ArrayLike, threads: int | None = None) -> Float:
    """Complete elliptic integral of the first kind ``K(k) = F(pi/2, k)`` (DLMF 19.2.8).

    Used by the closed-form anchor ``gamma l = 4 K(eta)`` (paper, Sect. 4). ``K(1) = inf``.

    Args:
        k: modulus, ``|k| <= 1`` (keyword-only).
        threads: Rust threads for large arrays (default: all cores).

    Raises:
        DomainError: NaN/inf or ``|k| > 1``.
    """
    return _unary(_core.ellipk, _core.ellipk_into, k, threads)


@overload
def ellipe(*, k: float, threads: int | None = None) -> float: ...
@overload
def ellipe(*, k: ArrayLike, threads: int | None = None) -> Float: ...
def ellipe(*, k: ArrayLike, threads: int | None = None) -> Float:
    """Complete elliptic integral of the second kind ``E(k) = E(pi/2, k)`` (DLMF 19.2.8).

    ``E(1) = 1``.

    Args:
        k: modulus, ``|k| <= 1`` (keyword-only).
        threads: Rust threads for large arrays (default: all cores).

    Raises:
        DomainError: NaN/inf or ``|k| > 1``.
    """
    return _unary(_core.ellipe, _core.ellipe_into, k, threads)


@overload
def ellipj(
    u: float, /, *, k: float, threads: int | None = None
) -> tuple[float, float, float, float]: ...
@overload
def ellipj(
    u: ArrayLike, /, *, k: ArrayLike, threads: int | None = None
) -> tuple[Float, Float, Float, Float]: ...
def ellipj(
    u: ArrayLike, /, *, k: ArrayLike, threads: int | None = None
) -> tuple[Float, Float, Float, Float]:
    """Jacobi elliptic functions ``(sn, cn, dn, am)(u, k)``.

    ``am`` is the inverse of ``F``: ``F(am(u, k), k) = u`` (paper, definitions after eqn
    (rotasol); DLMF 22.16.1); ``sn = sin am``, ``cn = cos am``, ``dn = sqrt(1 - k^2 sn^2)``.
    The elastica's rotation field is ``theta(s) = beta + 2 am(...)`` (non-inflectional) or
    ``beta + 2 arcsin(eta sn(...))`` (inflectional), eqn (rotasol). For ``|k| > 1``, ``am``
    oscillates in ``[-arcsin(1/k), arcsin(1/k)]`` and ``cn > 0``.

    Args:
        u: argument (dimensionless), any real.
        k: modulus, any real (keyword-only).
        threads: Rust threads for large arrays (default: all cores).

    Returns:
        The tuple ``(sn, cn, dn, am)`` of floats or float64 arrays.

    Raises:
        DomainError: NaN/inf input (or ``k*u`` overflowing for ``|k| > 1``).
    """
    ua = np.asarray(u, dtype=np.float64)
    ka = np.asarray(k, dtype=np.float64)
    if _is_scalar(ua) and _is_scalar(ka):
        return _core.ellipj(float(ua), float(ka))
    us, ks, shape = _prepare(ua, ka)
    outs = [np.empty(shape, dtype=np.float64) for _ in range(4)]
    if us.size:
        sn, cn, dn, am = (o.reshape(-1) for o in outs)
        _core.ellipj_into(us, ks, sn, cn, dn, am, threads)
    return outs[0], outs[1], outs[2], outs[3]


@overload
def jacobi_epsilon(u: float, /, *, k: float, threads: int | None = None) -> float: ...
@overload
def jacobi_epsilon(u: ArrayLike, /, *, k: ArrayLike, threads: int | None = None) -> Float: ...
def jacobi_epsilon(u: ArrayLike, /, *, k: ArrayLike, threads: int | None = None) -> Float:
    """Jacobi epsilon function ``eps(u, k) = int_0^u dn^2(t, k) dt`` (DLMF 22.16.14).

    The paper's script-E in eqns (ABAB) (the ``x(s)`` of the elastica). For ``|k| <= 1``
    it equals ``E(am(u, k), k)``; for ``|k| > 1`` only the integral definition is right
    (``am`` oscillates there), and that is what is computed.

    Args:
        u: argument (dimensionless), any real.
        k: modulus, any real (keyword-only).
        threads: Rust threads for large arrays (default: all cores).

    Raises:
        DomainError: NaN/inf input (or ``k*u`` overflowing for ``|k| > 1``).
    """
    return _binary(_core.jacobi_epsilon, _core.jacobi_epsilon_into, u, k, threads)
