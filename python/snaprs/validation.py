"""The paper's validation plane and symmetric section (Sect. 5.1, Figs. exp and
compare_sections): the type 1 snap conditions along the paths of the experiments.

- The plane ``theta_l = 0`` (a fork that keeps the right end horizontal): ``theta_A =
  -theta_S = theta_0 / 2``. Exp. A keeps ``d`` and increases ``theta_0`` to the snap
  (:func:`exp_a`), Exp. B keeps ``theta_0`` and moves the ends apart to the snap
  (:func:`exp_b`); each is ``snaprs.follow`` from the buckled start along that path, and
  both lie on the intersection of the type 1 snap surface with the plane ``theta_A =
  -theta_S`` (:func:`snap_curve_crossing`, from the snap curves at that ``d``).
- The symmetric section ``theta_A = 0`` at the ``d/l`` of the experiments the paper
  cites (:data:`SYMMETRIC_D`, Beharic et al. and Plaut and Virgin): the critical
  ``|theta_S|``, the yellow spot of type 1 (:func:`symmetric_section`).

Which buckled start: along ``theta_l = 0`` with ``theta_0 > 0`` the start ``p = 1`` (the
curvature negative at ``s = 0``) snaps to the other buckled shape (type 1); ``p = 0`` bends
the other way (its type 1 snap lies at ``theta_0 < 0``, the mirror image). Lengths in ``l``,
angles in radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from snaprs.errors import DomainError, NumericalError

__all__ = ["SYMMETRIC_D", "SymmetricSection", "critical_curve", "exp_a", "exp_b",
           "snap_curve_crossing", "symmetric_section"]

#: the end distances ``d/l`` of the symmetric experiments the paper cites (Sect. 5.1):
#: Plaut and Virgin (0.413, 0.637, 0.827, 0.955) and Beharic et al. (the others)
SYMMETRIC_D = (0.413, 0.637, 0.827, 0.833, 0.862, 0.893, 0.926, 0.955, 0.962, 0.980, 0.990)

#: the buckled start that snaps type 1 along ``theta_l = 0``, ``theta_0 > 0``
P_EXP = 1


def _first_snap(vertices: list[tuple[float, float, float]], p: int, tol: float,
                what: str) -> tuple[float, float]:
    """``(d, theta_0)`` of the critical state of the first snap of ``snaprs.follow`` from
    the buckled start ``p`` along the polyline ``(d, theta_0, theta_l)``."""
    from snaprs.paths import Path, follow

    b = follow(Path(vertices), "buckled", p=p, tol=tol)
    snaps = [e for e in b.events if e.kind == "snap"]
    if not snaps:
        raise NumericalError(f"{what}: no snap along the path {vertices}")
    e = snaps[0]
    if e.critical is None:
        raise NumericalError(f"{what}: the critical condition did not converge at the snap")
    if e.snap_type != 1:
        raise NumericalError(f"{what}: the first snap is of type {e.snap_type}, not 1")
    return e.critical.d, e.critical.theta_0


def exp_a(d: float, *, theta_0_max: float = math.pi, tol: float = 1e-10) -> float:
    """Exp. A (Sect. 5.1): at fixed ``d`` (``0 < d < 1``), ``theta_0`` increased from 0
    with ``theta_l = 0``; returns the critical ``theta_0`` (radians) of the type 1 snap
    (``snaprs.follow`` from the buckled start, the critical condition solved directly).

    Raises:
        DomainError: ``d`` outside ``(0, 1)``. NumericalError: no type 1 snap up to
            ``theta_0_max``.
    """
    if not 0.0 < d < 1.0:
        raise DomainError(f"exp_a: argument d: {d} outside (0, 1)")
    return _first_snap([(d, 0.0, 0.0), (d, theta_0_max, 0.0)], P_EXP, tol, "exp_a")[1]


def exp_b(theta_0: float, *, d_start: float = 0.3, d_end: float = 0.999,
          tol: float = 1e-10) -> float:
    """Exp. B (Sect. 5.1): at fixed ``theta_0`` (radians, ``theta_l = 0``), the end
    distance moved from ``d_start`` (where the buckled shape is brought to ``theta_0``
    without snapping: inside the critical curve, whose largest ``theta_0``, about 1.364,
    lies near ``d = 0.3``) towards ``d_end`` (apart, or together where ``d_end < d_start``:
    the curve is crossed twice for ``theta_0`` below its peak); returns the critical ``d``
    (units of ``l``) of the type 1 snap.

    Raises:
        DomainError: bad ``d_start``, ``d_end``, or the lead-in to ``theta_0`` snaps.
            NumericalError: no type 1 snap on the way.
    """
    if not (0.0 < d_start < 1.0 and 0.0 < d_end < 1.0 and d_start != d_end):
        raise DomainError(f"exp_b: arguments d_start, d_end: {d_start}, {d_end} must be "
                          "distinct and in (0, 1)")
    return _first_snap([(d_start, theta_0, 0.0), (d_end, theta_0, 0.0)], P_EXP, tol, "exp_b")[0]


def critical_curve(d: np.ndarray | list[float]) -> np.ndarray:
    """The critical ``theta_0`` of Exp. A at each ``d`` (Fig. exp, right: the theoretical
    curve in the ``theta_0 - d/l`` plane), as an array."""
    return np.array([exp_a(float(x)) for x in np.asarray(d, dtype=float).ravel()])


def snap_curve_crossing(d: float, *, points: int = 401) -> float:
    """The critical ``theta_0 = 2 theta_A`` where the type 1 snap curve of the start
    :data:`P_EXP` at ``d`` crosses the line ``theta_A = -theta_S``: from the curve's
    points (``snap_curves(d, points=...)``, each an exact critical point) by cubic
    interpolation of ``theta_A + theta_S`` in the arclength between the four points
    around the sign change (error ``O(h^4)``)."""
    from snaprs.curves import snap_curves

    sc = snap_curves(float(d), points=points, type2=False)
    c = sc.of(type=1, p=P_EXP)
    if not c:
        raise NumericalError(f"snap_curve_crossing: no type 1 curve of p = {P_EXP} at d = {d}")
    a, s = c[0].theta_A, c[0].theta_S
    g = a + s
    t = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(a), np.diff(s)))])
    k = np.nonzero(np.sign(g[:-1]) * np.sign(g[1:]) <= 0)[0]
    k = k[a[k] > 0]
    if not k.size:
        raise NumericalError(f"snap_curve_crossing: the curve at d = {d} does not cross "
                             "theta_A = -theta_S")
    i = int(k[0])
    lo = max(0, min(i - 1, len(t) - 4))
    idx = slice(lo, lo + 4)
    # the root of the cubic through g(t) on the four points, then theta_A there
    cg = np.polyfit(t[idx] - t[i], g[idx], 3)
    roots = np.roots(cg)
    h = t[i + 1] - t[i]
    r = [x.real for x in roots if abs(x.imag) < 1e-12 and -1e-9 <= x.real <= h + 1e-9]
    if not r:
        raise NumericalError("snap_curve_crossing: no root in the bracketing interval")
    ca = np.polyfit(t[idx] - t[i], a[idx], 3)
    return float(2.0 * np.polyval(ca, r[0]))


@dataclass(frozen=True, eq=False)
class SymmetricSection:
    """The critical ``|theta_S|`` of type 1 at ``theta_A = 0`` (the yellow spot) at each
    ``d`` (Fig. compare_sections, lower right), with the critical energy ``E_0`` and the
    end moments ``M_0 = M_l`` (``B/l``) of the critical state."""

    d: np.ndarray
    theta_S: np.ndarray
    E_0: np.ndarray
    M_0: np.ndarray


def symmetric_section(d: tuple[float, ...] | list[float] = SYMMETRIC_D, *,
                      tol: float = 1e-10) -> SymmetricSection:
    """The symmetric section ``theta_A = 0`` (Sect. 5.1): the critical ``|theta_S|`` of the
    type 1 snap at each ``d`` (default :data:`SYMMETRIC_D`, the experiments the paper
    compares with), by ``snaprs.follow`` from the buckled start along ``theta_S``
    (:func:`snaprs.energy.symmetric_snap`, the critical condition solved directly)."""
    from snaprs.energy import symmetric_snap

    ds = np.asarray(d, dtype=float).ravel()
    ts, es, ms = [], [], []
    for x in ds:
        s = symmetric_snap(float(x), tol=tol)
        if s.critical is None:
            raise NumericalError(f"symmetric_section: no critical state at d = {x}")
        ts.append(abs(s.theta_S))
        es.append(s.critical.energy)
        ms.append(s.critical.M_0)
    return SymmetricSection(d=ds, theta_S=np.array(ts), E_0=np.array(es), M_0=np.array(ms))
