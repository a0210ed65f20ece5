"""Self-intersecting elastica (paper Sect. 3.4, Fig. fig_selfcomp): where the state
followed from the buckled start first touches itself, against where it snaps.

The model loads the strip at its ends only: past a first self-contact the equilibria are
self-intersecting, physical only for a strip whose halves pass each other out of plane (a
Y-shaped strip). The contact itself is ``Equilibrium.self_contact()`` (the least distance
between non-neighbouring parts of the centreline, ``rust/elastica/src/shape/contact.rs``);
along a path it is ``follow``'s ``"self_contact"`` event.

- :func:`symmetric_contact`: at ``theta_A = 0`` and fixed ``d``, ``theta_S`` increased from
  the buckled start: the first contact and the type 1 snap (the yellow spot) -- a point of
  the blue and of the orange curve of Fig. fig_selfcomp (right);
- :func:`symmetric_interval`: the ``theta_S`` where the followed state starts and stops
  touching itself at ``theta_A = 0`` (both ends of the blue curve at that ``d``), and
  :func:`contact_tip_d`, the largest ``d`` at which it touches itself before the snap;
- :func:`start_contact_d`: the ``d`` below which the buckled start itself crosses itself
  (the blue curve's end on ``theta_S = 0``);
- :func:`contact_meets_snap`: the ``d`` where the blue curve meets the orange one (the
  critical state at the yellow spot just touches itself);
- :func:`contact_curve`: the first-contact curve at fixed ``d`` in the ``|theta_A| -
  |theta_S|`` plane (Fig. fig_selfcomp, left), along rays from the origin;
- :func:`critical_contacts`: the self-contact of every critical state of a snap curve.

Lengths in ``l``, angles in radians; the start is the buckled ``p = 0`` shape, whose type 1
curve lies at ``theta_S > 0`` (``p = 1`` is its mirror image).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from snaprs.errors import DomainError, NumericalError

__all__ = ["ContactCurve", "ContactOnPath", "contact_curve", "contact_meets_snap",
           "contact_tip_d", "critical_contacts", "start_contact_d", "symmetric_contact",
           "symmetric_interval"]


@dataclass(frozen=True)
class ContactOnPath:
    """Along a path from the buckled start: ``contact`` the ``(theta_A, theta_S)`` of the
    first ``"self_contact"`` event before the first snap (None if it snaps, or ends,
    first), ``snap`` those of the first snap's critical state (None without a snap),
    ``snap_type``, and ``start_touching`` (the start itself already crosses itself: no
    first contact along the path)."""

    contact: tuple[float, float] | None
    snap: tuple[float, float] | None
    snap_type: int | None
    start_touching: bool


def _along(vertices: list[tuple[float, float, float]], tol: float) -> ContactOnPath:
    from snaprs.paths import Path, buckled_start, follow

    start = buckled_start(vertices[0][0], 0)
    b = follow(Path.AS(vertices), "buckled", p=0, tol=tol)
    snap = next((e for e in b.events if e.kind == "snap"), None)
    t_snap = math.inf if snap is None else snap.tau
    contact = next((e for e in b.events if e.kind == "self_contact" and e.tau < t_snap), None)
    at_snap = None
    if snap is not None:
        c = snap.critical
        at_snap = ((snap.theta_A, snap.theta_S) if c is None else
                   (0.5 * (c.theta_0 + c.theta_l), 0.5 * (c.theta_l - c.theta_0)))
    return ContactOnPath(
        contact=None if contact is None else (contact.theta_A, contact.theta_S),
        snap=at_snap, snap_type=None if snap is None else snap.snap_type,
        start_touching=start.self_contact().touching)


def symmetric_contact(d: float, *, tol: float = 1e-10) -> ContactOnPath:
    """``theta_S`` from 0 to ``pi`` at ``theta_A = 0`` and fixed ``d`` (``0 < d < 1``) from
    the buckled start ``p = 0``: the first self-contact (a point of the blue curve of Fig.
    fig_selfcomp, right) and the type 1 snap at the yellow spot (the orange curve)."""
    if not 0.0 < d < 1.0:
        raise DomainError(f"symmetric_contact: argument d: {d} outside (0, 1)")
    return _along([(float(d), 0.0, 0.0), (float(d), 0.0, math.pi)], tol)


def symmetric_interval(d: float, *, ds: float = 1.0 / 512.0,
                       tol: float = 1e-10) -> tuple[float, float, float]:
    """``(enter, leave, snap)``: at ``theta_A = 0`` and fixed ``d``, the ``theta_S`` where
    the state followed from the buckled start ``p = 0`` first touches itself (the
    ``"self_contact"`` event), where it stops touching (the same event of the path
    followed back from the first clear step, to ``tol``), and its type 1 snap; NaN where
    it does not touch before the snap (``leave`` NaN where it still touches at the snap;
    the steps ``ds`` in ``tau`` must resolve the contact interval)."""
    from snaprs.paths import Path, follow

    path = Path.AS([(float(d), 0.0, 0.0), (float(d), 0.0, math.pi)])
    b = follow(path, "buckled", p=0, ds=ds, tol=tol)
    snap = next((e for e in b.events if e.kind == "snap"), None)
    if snap is None or snap.critical is None:
        raise NumericalError(f"symmetric_interval: no snap at d = {d}")
    t_snap = snap.tau
    c = snap.critical
    snap_S = 0.5 * (c.theta_l - c.theta_0)
    enter = next((e for e in b.events if e.kind == "self_contact" and e.tau < t_snap), None)
    if enter is None:
        return math.nan, math.nan, snap_S
    first = b.segment == 0
    steps = [(float(th), s) for th, s, k in zip(b.theta_S, b.states, first, strict=True)
             if k and th > enter.theta_S]
    prev = None
    for th, s in steps:
        if not s.self_contact().touching and prev is not None:
            back = follow(Path.AS([(float(d), 0.0, th), (float(d), 0.0, prev)]), s, tol=tol)
            ev = next((e for e in back.events if e.kind == "self_contact"), None)
            if ev is None:
                raise NumericalError(f"symmetric_interval: the contact's end at d = {d} was "
                                     "not located")
            return enter.theta_S, ev.theta_S, snap_S
        prev = th
    return enter.theta_S, math.nan, snap_S


def contact_tip_d(*, d: tuple[float, ...] = (0.25, 0.2525, 0.255),
                  ds: float = 1.0 / 1024.0) -> float:
    """The largest ``d`` at which the state followed at ``theta_A = 0`` touches itself
    before it snaps (the tip of the blue curve of Fig. fig_selfcomp, right; the paper's
    ``d ~ l/4``): the least self-contact distance along the branch (a parabola through its
    three lowest steps), linear in ``d`` beyond the tip, extrapolated to zero from the
    ``d`` given (all beyond the tip)."""
    from snaprs.paths import Path, follow

    mins = []
    for x in d:
        b = follow(Path.AS([(float(x), 0.0, 0.0), (float(x), 0.0, math.pi)]), "buckled",
                   p=0, ds=ds)
        snap = next(e for e in b.events if e.kind == "snap")
        keep = (b.segment == 0) & (b.tau <= snap.tau)
        th = b.theta_S[keep]
        dist = np.array([s.self_contact().distance
                         for s, k in zip(b.states, keep, strict=True) if k])
        if np.any(dist <= 0.0) or not np.all(np.isfinite(dist)):
            raise NumericalError(f"contact_tip_d: d = {x} is not beyond the tip")
        i = int(np.clip(np.argmin(dist), 1, len(dist) - 2))
        cf = np.polyfit(th[i - 1:i + 2], dist[i - 1:i + 2], 2)
        mins.append(float(np.polyval(cf, -cf[1] / (2.0 * cf[0]))))
    lf = np.polyfit(np.asarray(d), np.asarray(mins), 1)
    return float(-lf[1] / lf[0])


def _bisect(f: object, lo: float, hi: float, xtol: float) -> float:
    """The switch of the boolean ``f`` (False at ``lo``, True at ``hi``) to ``xtol``."""
    assert callable(f)
    flo, fhi = f(lo), f(hi)
    if flo == fhi:
        raise NumericalError(f"no switch between {lo} and {hi}")
    while hi - lo > xtol:
        mid = 0.5 * (lo + hi)
        if f(mid) == fhi:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def start_contact_d(*, bracket: tuple[float, float] = (0.05, 0.3), xtol: float = 1e-8) -> float:
    """The end distance below which the buckled start (``m = 2`` at ``theta_0 = theta_l =
    0``) crosses itself: bisection on ``buckled_start(d, 0).self_contact().touching``."""
    from snaprs.paths import buckled_start

    return _bisect(lambda d: not buckled_start(d, 0).self_contact().touching, *bracket, xtol)


def contact_meets_snap(*, bracket: tuple[float, float] = (0.15, 0.35),
                       xtol: float = 1e-6) -> float:
    """The ``d`` where the first-contact curve at ``theta_A = 0`` meets the type 1 snap
    (Fig. fig_selfcomp, right; the paper: about ``l/4``): bisection on whether the critical
    state of the symmetric snap (the yellow spot, ``snaprs.follow`` along ``theta_S``)
    touches itself; below it the followed state touches itself before it snaps."""
    from snaprs.energy import symmetric_snap

    def clear(d: float) -> bool:
        c = symmetric_snap(d).critical
        if c is None:
            raise NumericalError(f"contact_meets_snap: no critical state at d = {d}")
        return not c.self_contact().touching

    return _bisect(clear, *bracket, xtol)


@dataclass(frozen=True, eq=False)
class ContactCurve:
    """The first contact along rays from the origin at end distance ``d``: per ray its
    angle ``phi`` (``theta_A = r cos phi``, ``theta_S = r sin phi``), the first contact's
    ``theta_A``, ``theta_S`` (NaN where the ray snaps first) and the snap's."""

    d: float
    phi: np.ndarray
    theta_A: np.ndarray
    theta_S: np.ndarray
    snap_theta_A: np.ndarray
    snap_theta_S: np.ndarray


def contact_curve(d: float, *, rays: int = 16, radius: float = 2.5,
                  tol: float = 1e-9) -> ContactCurve:
    """The first-contact curve at ``d`` in the ``theta_A - theta_S`` plane (Fig.
    fig_selfcomp, left): ``snaprs.follow`` from the buckled start ``p = 0`` along ``rays``
    rays ``phi`` in ``[pi/2, 0]`` (from the ``theta_S`` axis to the ``theta_A`` axis; the
    other half is its mirror image) of length ``radius``, the first ``"self_contact"``
    event before the snap on each: the side of the self-intersecting region that faces
    the origin (a ray that passes beside the region gives NaN; where the followed state
    leaves the region again is not traced here, see :func:`symmetric_interval` on
    ``theta_A = 0``)."""
    if not 0.0 < d < 1.0:
        raise DomainError(f"contact_curve: argument d: {d} outside (0, 1)")
    phi = np.linspace(0.5 * math.pi, 0.0, rays)
    out = np.full((4, rays), np.nan)
    for k, f in enumerate(phi):
        r = _along([(float(d), 0.0, 0.0),
                    (float(d), radius * math.cos(f), radius * math.sin(f))], tol)
        if r.contact is not None:
            out[0, k], out[1, k] = r.contact
        if r.snap is not None:
            out[2, k], out[3, k] = r.snap
    return ContactCurve(d=float(d), phi=phi, theta_A=out[0], theta_S=out[1],
                        snap_theta_A=out[2], snap_theta_S=out[3])


def critical_contacts(d: float, *, type: int, points: int = 41) -> np.ndarray:
    """Whether each critical state of the snap curves of ``type`` (1 or 2, both ``p``) at
    ``d`` touches itself (``self_contact().touching``): a boolean array over the curves'
    points (``snap_curves(d, points=...)``); empty where no such curve was traced."""
    from snaprs.curves import snap_curves

    sc = snap_curves(float(d), points=points, type2=type == 2)
    return np.array([s.self_contact().touching for c in sc.of(type=type) for s in c.states],
                    dtype=bool)
