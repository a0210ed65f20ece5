"""Quasi-static loading paths (paper Sect. 4.1): the end conditions evolve with a time-like
parameter ``tau``, the strip follows its equilibrium while that stays stable, and where it
stops being stable (a fold of the response, or the symmetric bifurcation at
``theta_A = 0``) it snaps.

How: natural-parameter continuation in ``tau`` (Newton from the last state, in its family or
the neighbouring ones where an inflection point crosses an end), with step control and
rejection of steps that jump to another branch; the stability of every step is judged
(``det A`` counting function, eqn solveeq2). The loss of stability is located twice: by
bisection on "continued and still stable" to ``tol`` in ``tau`` (the paper's method), and
by solving the critical condition directly (the end conditions of eqn sistPOSnoflex with
a singular Jacobian in the shape's parameters); the two agree to 1e-8 in ``tau`` on 332
snaps of random paths (``rust/paths/tests/follow_branch.rs``).

After a snap the strip lands on another stable state at the same end conditions (an energy
descent of a discretised strip from the critical shape along its unstable mode, polished to
the exact equilibrium; ``rust/paths/src/landing/``) and is followed on from there. The
events along the way: snaps (with type, landing and energy released), pitchforks (every
stable branch, the one followed chosen), grey lines crossed (``m`` or ``p`` changes),
``theta_S`` crossing ``+-pi`` and the first self-contact; see :data:`EVENT_KINDS`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from snaprs import _core
from snaprs._core import Equilibrium
from snaprs.errors import DomainError

__all__ = ["EVENT_KINDS", "Branch", "Event", "Path", "buckled_start", "follow"]

#: most samples of :meth:`Path.sampled` (a polyline of a million vertices is already
#: within 1e-12 of a smooth path)
_SAMPLES_MAX = 1_000_000


class Path:
    """A piecewise-linear evolution ``tau in [0, 1] -> (d, theta_0, theta_l)`` through the
    vertices (vertex ``k`` of ``n`` at ``tau = k / (n - 1)``); lengths in ``l``, radians.

    ``Path([(d, theta_0, theta_l), ...])``, or ``Path.AS([(d, theta_A, theta_S), ...])`` in
    the parametrisation of eqn thetasymeasym (linear in one is linear in the other), or
    ``Path.sampled(f)`` for a user function of ``tau``. The path itself is Rust's
    (``rust/paths/src/path.rs``).
    """

    _path: _core.Path

    def __init__(self, vertices: Sequence[tuple[float, float, float]]) -> None:
        self._path = _core.Path(_vertices(vertices))

    @classmethod
    def AS(cls, vertices: Sequence[tuple[float, float, float]]) -> Path:
        """Through the vertices ``(d, theta_A, theta_S)``: ``theta_0 = theta_A - theta_S``,
        ``theta_l = theta_A + theta_S``."""
        path = cls.__new__(cls)
        path._path = _core.Path.from_as(_vertices(vertices))
        return path

    @classmethod
    def sampled(cls, f: Callable[[float], tuple[float, float, float]], n: int = 257, *,
                AS: bool = False) -> Path:
        """A user function ``tau in [0, 1] -> (d, theta_0, theta_l)`` (or ``(d, theta_A,
        theta_S)`` with ``AS=True``) sampled at ``n`` evenly spaced ``tau``: the path is
        the polyline through the samples (within ``O(1/n^2)`` of a smooth curve; the
        events are located on the polyline)."""
        if not (isinstance(n, int) and 2 <= n <= _SAMPLES_MAX):
            raise DomainError(f"Path.sampled: argument n: {n!r} must be an integer in the "
                              f"allowed range [2, {_SAMPLES_MAX}]")
        pts = [tuple(float(x) for x in f(k / (n - 1))) for k in range(n)]
        if any(len(v) != 3 or not all(math.isfinite(x) for x in v) for v in pts):
            raise DomainError("Path.sampled: argument f: must return three finite numbers")
        vs = [(v[0], v[1], v[2]) for v in pts]
        return cls.AS(vs) if AS else cls(vs)

    @property
    def vertices(self) -> list[tuple[float, float, float]]:
        """The vertices ``(d, theta_0, theta_l)``."""
        return self._path.vertices

    def __reduce__(self) -> tuple[type[Path], tuple[list[tuple[float, float, float]]]]:
        return (Path, (self.vertices,))

    def at(self, tau: float) -> tuple[float, float, float]:
        """``(d, theta_0, theta_l)`` at ``tau`` (clamped to ``[0, 1]``; at a vertex, the
        vertex exactly)."""
        return self._path.at(float(tau))


def _vertices(vertices: Sequence[tuple[float, float, float]]) -> list[tuple[float, float, float]]:
    vs = [tuple(float(x) for x in v) for v in vertices]
    if len(vs) < 2 or any(len(v) != 3 for v in vs):
        raise DomainError("Path: argument vertices: at least two (d, theta_0, theta_l)")
    return [(v[0], v[1], v[2]) for v in vs]


EVENT_KINDS = ("snap", "bifurcation", "m_change", "p_change", "shift", "self_contact")
"""The kinds of :class:`Event` (paper Sect. 4.1, the lines of the domain maps, and 4.3):

- ``"snap"``: the followed state stops being stable (a fold, or at ``theta_A = 0`` the
  symmetric bifurcation) and no stable branch goes on from it;
- ``"bifurcation"``: a pitchfork (red spot): the followed state stops being stable, or its
  branch ends, and stable branches go on from it (``branches``; the one followed is
  ``after``, chosen with ``follow(..., branch=k)``);
- ``"m_change"``: an inflection point crosses an end, ``p`` kept (dashed grey line);
- ``"p_change"``: an inflection point crosses an end and ``p`` flips (continuous grey line);
- ``"shift"``: ``theta_S`` crosses an odd multiple of ``pi`` (dash-dotted grey line): the
  state varies smoothly, its place in the domain map shifts (eqn shiftingrule);
- ``"self_contact"``: the centreline first touches itself (Sect. 3.4, Fig. fig_selfcomp:
  ``Equilibrium.self_contact()`` of zero thickness switches to touching, located by bisection
  to ``tol`` in ``tau``; ``before`` is clear of itself, ``after`` touches, and
  ``after.self_contact()`` gives the contact pair ``s1 < s2``). The strip is only loaded at
  its ends: past this event the followed states are self-intersecting, physical only for a
  strip whose halves pass each other out of plane (a Y-shaped strip).
"""


@dataclass(frozen=True)
class Event:
    """An event along a branch: ``kind`` (one of :data:`EVENT_KINDS`), ``tau`` and the end
    conditions there (``d`` in ``l``, rotations in radians); ``before`` and ``after`` the
    states either side (for a bifurcation ``before`` is the critical state and ``after``
    the branch followed; ``branches`` all the stable ones, found at ``tau_upper``).

    For a snap: ``tau`` is the last stable step of the bisection (``tau_upper`` the first
    ``tau`` past it, ``tol`` apart), ``tau_critical`` the direct solve of the critical
    condition (None if it did not converge) and ``critical`` the equilibrium there;
    ``landing`` (also ``after``) the stable equilibrium the strip snaps to, at the same end
    conditions (energy descent from the critical shape along its unstable mode, polished
    to the exact equilibrium), ``energy_release`` the critical energy minus the landing's
    (``B/l``, Sect. 4.5), ``snap_type`` 1 or 2 (Sect. 4.1: type 2 where the strip turns
    over, the jump of the mean rotation ``int theta ds`` above ``pi/2``, or where the snap
    lies at ``|theta_A| >= pi`` with ``theta_A`` continued along the path from the
    buckled start: the type 2 curves lie there, and next to their red spots on
    ``|theta_A| = pi`` the snaps are too small for the jump to tell); where no
    landing was found these are None and ``landing_error`` says why. ``bifurcation`` is
    ``"unstable-symmetric"`` where the snap is not at a regular fold but at a bifurcation
    (the symmetric one at ``theta_A = 0``: a yellow spot crossed, Sect. 4.3);
    ``"fold-at-clamp"`` where it is a degenerate fold, a tight loop leaving a clamp (type
    2 at ``d >~ 0.8``, Sect. 4.1: the end moment there goes to zero and the lowest
    eigenvalue to zero quadratically; no bifurcation, the loop slides along the strip to
    the landing); else None."""

    kind: str
    tau: float
    d: float
    theta_0: float
    theta_l: float
    before: Equilibrium | None = None
    after: Equilibrium | None = None
    branches: tuple[Equilibrium, ...] = ()
    tau_upper: float | None = None
    tau_critical: float | None = None
    critical: Equilibrium | None = None
    landing: Equilibrium | None = None
    energy_release: float | None = None
    snap_type: int | None = None
    landing_error: str | None = None
    bifurcation: str | None = None
    #: ``(theta_0 + theta_l)/2`` (radians)
    theta_A: float = math.nan
    #: ``(theta_l - theta_0)/2`` (radians)
    theta_S: float = math.nan


@dataclass(frozen=True, eq=False)
class Branch:
    """The states followed along a path, as parallel arrays over the accepted steps:
    ``tau``, ``d``, ``theta_0``, ``theta_l`` (and ``theta_A``, ``theta_S``), ``beta``,
    ``modulus`` (``eta`` or ``xi``), ``M_0``, ``M_l`` (``B/l``), ``R_x``, ``R_y``
    (``B/l^2``), ``energy`` (``B/l``), ``m``, ``p``, ``inflectional``, ``stable``,
    ``critical``, ``segment`` (0 up to the first snap, then 1 from its landing, ...);
    ``states`` the equilibria themselves; ``end`` (``"completed"``, ``"snap"``: a snap
    without a landing, or at the path's end, ``"lost"``: the branch could not be continued
    and no snap is claimed, an unstable start or a continuation that kept failing,
    ``"unresolved"``: a state beyond the last step could not be judged, its load beyond the
    resolved range; every step and event up to there is kept) and ``end_reason`` (the same
    in words, with its ``tau``),
    ``events`` and ``lead_in`` (the leg from the buckled shape to the path's start, if
    any)."""

    tau: np.ndarray
    d: np.ndarray
    theta_0: np.ndarray
    theta_l: np.ndarray
    beta: np.ndarray
    modulus: np.ndarray
    M_0: np.ndarray
    M_l: np.ndarray
    R_x: np.ndarray
    R_y: np.ndarray
    energy: np.ndarray
    m: np.ndarray
    p: np.ndarray
    inflectional: np.ndarray
    stable: np.ndarray
    critical: np.ndarray
    segment: np.ndarray
    states: list[Equilibrium]
    end: str
    events: tuple[Event, ...] = field(default=())
    end_reason: str = ""
    lead_in: Branch | None = None

    @property
    def theta_A(self) -> np.ndarray:
        """``(theta_0 + theta_l)/2`` at each step (radians)."""
        return np.asarray(0.5 * (self.theta_0 + self.theta_l))

    @property
    def theta_S(self) -> np.ndarray:
        """``(theta_l - theta_0)/2`` at each step (radians)."""
        return np.asarray(0.5 * (self.theta_l - self.theta_0))

    @property
    def eta(self) -> np.ndarray:
        """The modulus ``eta`` of the inflectional states (NaN at the others)."""
        return np.where(self.inflectional == 1, self.modulus, np.nan)

    @property
    def xi(self) -> np.ndarray:
        """The modulus ``xi`` of the non-inflectional states (NaN at the others)."""
        return np.where(self.inflectional == 0, self.modulus, np.nan)

    def plot(self, output: str | None = None, *, x: str | None = None,
             y: str | Sequence[str] = ("M_0", "M_l"), stages: int = 5) -> Any:
        """Draws the response (paper Figs. bifurcation1, bifurcation2, fig_mom3D): ``y``
        (``M_0``, ``M_l``, ``M_S``, ``M_A`` in ``B/l``; ``R_x``, ``R_y`` in ``B/l^2``;
        ``energy``) against ``x`` (an end parameter or ``tau``; default the one that varies
        most), stable solid and unstable dashed, with the events marked and a snap's jump to
        its landing. With ``output`` (a PNG path): also the path in the ``theta_A -
        theta_S`` plane and the shapes at ``stages`` evenly spaced steps, written there;
        returns the path. Without: returns the matplotlib axes of the response."""
        from snaprs import plotting

        if output is not None:
            return plotting.save_branch(self, output, x=x, y=y, stages=stages)
        return plotting.plot_branch(self, x=x, y=y)


def buckled_start(d: float, p: int) -> Equilibrium:
    """The stable buckled shape (``m = 2``) with curvature sign ``p`` (0 or 1) at ``s = 0``
    at ``theta_0 = theta_l = 0`` and end distance ``d`` (paper Sect. 4.1; the start of
    ``follow(..., "buckled", p=p)``).

    Raises:
        DomainError: ``p`` not 0 or 1, or no such shape at ``d`` (outside ``(0, 1)``).
    """
    return _core.buckled_start(float(d), int(p))



def _event(e: _core.FollowEvent | _core.FollowSnap) -> Event:
    """The :class:`Event` of a Rust event or snap (its end conditions are Rust's, the path's
    at its ``tau``)."""
    common: dict[str, Any] = {
        "kind": e.kind, "tau": e.tau, "d": e.d, "theta_0": e.theta_0, "theta_l": e.theta_l,
        "theta_A": e.theta_A, "theta_S": e.theta_S, "before": e.before, "after": e.after,
        "tau_upper": e.tau_upper}
    if isinstance(e, _core.FollowEvent):
        return Event(**common, branches=tuple(e.branches))
    landing = e.landing
    return Event(**common, tau_critical=e.tau_critical, critical=e.critical,
                 landing=None if landing is None else landing.state,
                 energy_release=None if landing is None else landing.energy_release,
                 snap_type=e.snap_type, landing_error=e.landing_error,
                 bifurcation=e.bifurcation)


def _branch(r: _core.FollowResult) -> Branch:
    lead_in = None if r.lead_in is None else _branch(r.lead_in)
    return Branch(tau=r.tau, d=r.d, theta_0=r.theta_0, theta_l=r.theta_l, beta=r.beta,
                  modulus=r.modulus, M_0=r.M_0, M_l=r.M_l, R_x=r.R_x, R_y=r.R_y,
                  energy=r.energy, m=r.m, p=r.p, inflectional=r.inflectional,
                  stable=r.stable, critical=r.critical, segment=r.segment,
                  states=list(r.states), end=r.end,
                  events=tuple(_event(e) for e in r.events), end_reason=r.end_reason,
                  lead_in=lead_in)


def follow(
    path: Path,
    start: Equilibrium | str,
    *,
    p: int | None = None,
    ds: float = 1.0 / 64.0,
    tol: float = 1e-10,
    m_max: int = 2,
    branch: int = 0,
    direction: int = 1,
    self_contact: bool = True,
) -> Branch:
    """Follows an equilibrium along ``path`` (paper Sect. 4.1): while it is stable, and at a
    snap from the state it lands on, to the end of the path.

    Args:
        path: the loading path.
        start: an :class:`Equilibrium` at ``path.at(0)``, or ``"buckled"`` with ``p`` (the
            two ``m = 2`` shapes at ``theta_A = theta_S = 0`` of the path's first ``d``;
            where the path starts elsewhere, the shape is first brought to its start
            along a straight leg in ``(theta_0, theta_l)``, kept as ``lead_in``, which
            must not snap).
        p: with ``start="buckled"``: 0 or 1, the curvature sign at ``s = 0``.
        ds: largest step in ``tau``, ``1e-7 <= ds <= 1`` (every step is kept).
        tol: width in ``tau`` to which a loss of stability is located by bisection.
        m_max: largest inflection number the state may pass into, ``0 <= m_max <= 1000``.
        branch: at a pitchfork, the index of the stable branch followed on (in the
            event's ``branches``, ordered by ``M_0`` then ``p``; clamped to the last).
        direction: at a snap where both sides of the unstable mode descend alike (the
            symmetric bifurcation at ``theta_A = 0``, whose landings are mirror images):
            +1 pushes towards a larger mean rotation ``int theta ds``, -1 a smaller.
        self_contact: locate where a followed state first touches itself (the
            ``"self_contact"`` events, Sect. 3.4, zero thickness). ``False`` skips that
            search and its cost; the steps, snaps and landings are the same.

    Returns:
        A :class:`Branch`; its ``events`` by ``tau`` (kinds in :data:`EVENT_KINDS`).

    Raises:
        DomainError: a bad path, start or option. ResolutionError: the start itself under
            a load beyond the resolved range (a later such state ends the branch instead,
            ``end == "unresolved"``).
    """
    r = _core.follow(path._path, start, None if p is None else int(p), float(ds), float(tol),
                     int(m_max), int(branch), int(direction), bool(self_contact))
    return _branch(r)
