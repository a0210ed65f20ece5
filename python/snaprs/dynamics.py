"""The dynamic strip: a planar geometrically exact rod whose clamps follow prescribed
histories of ``d``, ``theta_0`` and ``theta_l`` (paper Sect. 5.2, Sim. I and II, Fig. snapex1).

Only a scene that names ``inertia`` runs this engine (the others run the exact quasi-static
model, :func:`snaprs.follow`); each further effect adds its term only when named. The rod
(``rust/dynamics``) is made of planar Simo-Reissner beam elements (like the paper's ABAQUS
B21 elements), integrated in time by the implicit generalised-alpha scheme with Newton on the
banded system each step and adaptive steps, started from the **exact** analytical
equilibrium at ``t = 0`` (sampled at the nodes and solved once statically for the discrete
rod). Without ``extensibility`` the rod is inextensible by a penalty ``EA = GA = 1e7 B/l^2``
(axial strains below ``1e-5`` on the paper's paths). The stiffness-proportional Rayleigh term
is the Kelvin-Voigt form ``beta K_mat v`` (``K_mat`` the material tangent stiffness), inside
the implicit scheme. ``self_contact`` adds a node-to-segment penalty at the strip's
thickness (Sect. 3.4; the analytical model lets the strip pass through itself).

Core units throughout: ``l = B = rho = 1``; time in ``T = sqrt(rho l^4 / B)``, lengths in
``l``, moments and energies in ``B/l``, forces in ``B/l^2``. ``M_0``, ``M_l``, ``R_x``,
``R_y`` have the sign conventions of :class:`snaprs.Equilibrium` (so the dynamic and the
quasi-static curves overlay): ``M_l`` is the counter-clockwise moment the clamp at ``s = l``
applies to the strip, ``M_0`` minus the one the clamp at ``s = 0`` applies, and
``(R_x, R_y)`` minus the force the clamp at ``s = l`` applies (the paper plots the right
end's reaction; in a static state it is the force the clamp at ``s = 0`` applies, as for
:class:`snaprs.Equilibrium`); ``R_x_0``, ``R_y_0`` are the force of the clamp at ``s = 0``.

Accuracy (``python -m snaprs.bench scenes``, docs/benchmarks.md): the discrete rod's static
error is ``O(h^2)`` (end moments about ``1e-3`` relative at 100 elements); the dynamic snap
angle of Sim. I at ``Omega = 0.1`` moves by about ``0.1 %`` from 100 to 200 elements.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from snaprs import _core
from snaprs._core import Equilibrium
from snaprs.errors import DomainError

__all__ = ["DEFAULT_SNAP_REARM", "EFFECTS", "DynamicSnap", "RodHistory", "RodShape", "simulate_rod"]

#: the effects a scene may name; the dynamic engine needs ``inertia``
EFFECTS = frozenset({"inertia", "damping", "extensibility", "gravity", "self_contact"})

#: the default largest time step (T) and local error per step (l) of the adaptive scheme
DEFAULT_DT = 0.02
DEFAULT_TOLERANCE = 1e-6


#: the default re-arm rule of the later snaps: the kinetic energy below this fraction of
#: the threshold for this long (T); see :func:`simulate_rod`
DEFAULT_SNAP_REARM = (0.1, 1.0)


@dataclass(frozen=True)
class DynamicSnap:
    """A dynamic snap: the kinetic energy crosses the threshold upwards (``t`` in ``T``,
    interpolated between the two integrator steps around the crossing), the end
    conditions there (``d`` in ``l``, rotations in rad, eqn thetasymeasym), the kinetic
    energy at the end of the step that crossed (``B/l``) and that step's number
    (``step``, 1 for the first accepted step; 0 where unknown)."""

    t: float
    d: float
    theta_0: float
    theta_l: float
    theta_A: float
    theta_S: float
    kinetic: float
    step: int = 0


@dataclass(frozen=True)
class RodShape:
    """The centreline ``x(s)``, ``y(s)`` (``l``) and rotation ``theta(s)`` (rad) at the
    nodes ``s`` (``l``) at time ``t`` (``T``), in the frame of Fig. 1 (the end ``s = 0`` at
    the origin, the end ``s = l`` at ``(d, 0)``)."""

    t: float
    s: NDArray[np.float64]
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    theta: NDArray[np.float64]


@dataclass(frozen=True)
class RodHistory:
    """The sampled history of a dynamic run (:func:`simulate_rod`), arrays of one length:

    ``t`` (T); the end conditions ``d``, ``theta_0``, ``theta_l``, ``theta_A``, ``theta_S``;
    the clamp reactions ``M_0``, ``M_l`` (``B/l``), ``R_x``, ``R_y``, ``R_x_0``, ``R_y_0``
    (``B/l^2``; conventions in the module notes); the energies (``B/l``) ``kinetic``,
    ``elastic`` (bending, axial and shear), ``potential`` (of the weight; zero without
    gravity), ``contact`` (of the self-contact penalty; zero without it), ``dissipated`` (by
    the damping since ``t = 0``) and ``work`` (of the clamps since ``t = 0``); with
    self-contact ``least_distance``, the least distance between non-neighbouring segments
    (``l``; NaN without it) and ``first_contact``, the first recorded time (T) it fell below
    the thickness. ``snaps``: every dynamic snap in time order (:func:`simulate_rod`'s
    ``snap_rearm``), found at the integrator's steps (so the same for any
    ``sample_every``); ``snap`` is the first (``snaps[0]``) or None. Energy balance:
    ``elastic + kinetic + potential + contact + dissipated - work`` stays at its ``t = 0``
    value up to the integration error (:meth:`balance_error`).
    """

    t: NDArray[np.float64]
    d: NDArray[np.float64]
    theta_0: NDArray[np.float64]
    theta_l: NDArray[np.float64]
    theta_A: NDArray[np.float64]
    theta_S: NDArray[np.float64]
    M_0: NDArray[np.float64]
    M_l: NDArray[np.float64]
    R_x: NDArray[np.float64]
    R_y: NDArray[np.float64]
    R_x_0: NDArray[np.float64]
    R_y_0: NDArray[np.float64]
    kinetic: NDArray[np.float64]
    elastic: NDArray[np.float64]
    potential: NDArray[np.float64]
    contact: NDArray[np.float64]
    least_distance: NDArray[np.float64]
    dissipated: NDArray[np.float64]
    work: NDArray[np.float64]
    snap: DynamicSnap | None
    first_contact: float | None = None
    snaps: tuple[DynamicSnap, ...] = ()
    shapes: list[RodShape] = field(default_factory=list)
    steps: int = 0
    rejected: int = 0
    newton_iterations: int = 0
    start_iterations: int = 0
    elements: int = 0
    dt: float = 0.0
    dt_min: float = 0.0

    def balance_error(self) -> NDArray[np.float64]:
        """``elastic + kinetic + potential + contact + dissipated - work`` minus its value
        at ``t = 0`` (``B/l``): zero for an exact energy balance."""
        e = (self.elastic + self.kinetic + self.potential + self.contact + self.dissipated
             - self.work)
        return np.asarray(e - e[0], dtype=np.float64)


def _positive(name: str, value: float, *, zero: bool = False) -> float:
    v = float(value)
    if not np.isfinite(v) or v < 0.0 or (v == 0.0 and not zero):
        bound = ">= 0" if zero else "> 0"
        raise DomainError(f"simulate_rod: argument {name}: {value!r} must be finite and {bound}")
    return v


def _keyframes(t: ArrayLike, d: ArrayLike, theta_0: ArrayLike,
               theta_l: ArrayLike) -> list[NDArray[np.float64]]:
    arrays = [np.ascontiguousarray(np.asarray(a, dtype=np.float64).reshape(-1))
              for a in (t, d, theta_0, theta_l)]
    n = arrays[0].size
    for name, a in zip(("d", "theta_0", "theta_l"), arrays[1:], strict=True):
        if a.size == 1 and n > 1:
            continue
        if a.size != n:
            raise DomainError(f"simulate_rod: argument {name}: length {a.size}, t has {n}")
    return [a if a.size == n else np.full(n, a[0]) for a in arrays]


def simulate_rod(
    t: ArrayLike,
    d: ArrayLike,
    theta_0: ArrayLike,
    theta_l: ArrayLike,
    start: Equilibrium,
    *,
    effects: Collection[str],
    axial_stiffness: float | None = None,
    rayleigh_mass: float = 0.0,
    rayleigh_stiffness: float = 0.0,
    gravity: tuple[float, float] = (0.0, 0.0),
    thickness: float = 0.0,
    elements: int = 100,
    dt: float | None = None,
    snap_kinetic_energy: float = 0.5,
    snap_rearm: tuple[float, float] | None = DEFAULT_SNAP_REARM,
    sample_every: float | None = None,
    shapes_at: Sequence[float] = (),
    progress: Callable[[float], None] | None = None,
    adaptive: bool = True,
    tolerance: float | None = None,
    rho_inf: float = 0.8,
    newton_tolerance: float | None = None,
    contact_stiffness: float = 1e5,
) -> RodHistory:
    """Runs the dynamic strip along piecewise-linear end histories (paper Sect. 5.2).

    Args:
        t: keyframe times (T), strictly increasing from ``t[0] = 0``.
        d, theta_0, theta_l: the end conditions at the keyframes (``d`` in ``l`` within
            ``[0, 1]``, rotations in rad; eqn BCkinematics), linear in between; a single
            value is held constant.
        start: the exact equilibrium at the first keyframe (e.g. the first state of
            :func:`snaprs.follow` on the same path), stable.
        effects: a subset of :data:`EFFECTS` holding ``"inertia"``. ``"damping"`` adds
            Rayleigh damping ``C = alpha M + beta K`` with ``alpha = rayleigh_mass`` (1/T)
            and ``beta = rayleigh_stiffness`` (T; the paper's 8.25e-3 and 6.06e-3);
            ``"extensibility"`` the axial stiffness ``axial_stiffness`` (``EA`` in ``B/l^2``,
            required with it, ignored without); ``"gravity"`` the weight per length
            ``gravity = (g_x, g_y)`` (``B/l^3``; the half-element weights at the clamped
            nodes go to the clamps); ``"self_contact"`` a penalty
            ``contact_stiffness / 2 (thickness - dist)^2`` between non-neighbouring
            segments closer than ``thickness`` (``l``, required with it, in ``(0, 0.5)``;
            Sect. 3.4: the analytical model lets the strip pass through itself).
        elements: number of elements (``[4, 100000]``; the paper's 100).
        dt: the largest time step (T); ``None``: 0.02 T. With ``adaptive=False``, the fixed
            step (steps are cut to end on every keyframe and ``shapes_at`` time).
        snap_kinetic_energy: kinetic energy (``B/l``) whose first upward crossing (at the
            integrator's steps, interpolated between them) is the first dynamic snap.
        snap_rearm: ``(fraction, window)``: a later upward crossing is a new snap once the
            kinetic energy has stayed below ``fraction * snap_kinetic_energy`` for
            ``window`` (T) since the last snap (default ``(0.1, 1.0)``: the strip at rest
            again; within a snap's transient the kinetic energy swings through zero twice a
            period of the lowest modes, about 0.2-0.3 T in Sim. I and II, which must not
            count, and the two snaps of a Sim. I cycle are 3.1 T apart at ``Omega = 1``);
            ``None``: only the first snap. ``fraction`` in ``(0, 1)``, ``window >= 0``.
        sample_every: record the first step at least this long (T) after the last record;
            ``None``: every step.
        shapes_at: times (T) at which to store the shape (:class:`RodShape`).
        progress: called with the fraction of the run done, from the calling thread.
        adaptive: adapt the step to the local error estimate of the scheme.
        tolerance: the local error allowed per step (``l``); ``None``: 1e-6 l.
        rho_inf: the generalised-alpha scheme's spectral radius at infinite frequency
            (``[0, 1]``; lower damps the unresolved stiff modes more; 1: no numerical
            dissipation).
        newton_tolerance: a step's Newton iteration stops when the largest correction is
            below this (``l``, rad); ``None``: 1e-10.
        contact_stiffness: the self-contact penalty (``B/l^3`` per segment pair; a force
            of ``1 B/l^2`` per pair presses in by ``1e-5 l``).

    Returns:
        The :class:`RodHistory` with the dynamic snaps (``snaps``; ``snap`` the first, or
        ``None``) and the shapes.

    Raises:
        DomainError: a bad argument (named), an unknown effect, an effect missing its
            property, a ``start`` not at the first keyframe or not stable.
        ConvergenceError: the time step fell below its floor.
        KeyboardInterrupt: Ctrl-C (checked every 25 ms).
    """
    names = set(effects)
    unknown = names - EFFECTS
    if unknown:
        raise DomainError(f"simulate_rod: argument effects: unknown {sorted(unknown)}; "
                          f"allowed {sorted(EFFECTS)}")
    if "inertia" not in names:
        raise DomainError("simulate_rod: argument effects: must hold 'inertia' (a scene without "
                          "it runs the quasi-static engine, snaprs.follow)")
    contact = None
    if "self_contact" in names:
        contact = _positive("thickness", thickness)
    if not isinstance(start, Equilibrium):
        raise DomainError(f"simulate_rod: argument start: an Equilibrium, not {type(start)}")
    damping = None
    if "damping" in names:
        damping = (_positive("rayleigh_mass", rayleigh_mass, zero=True),
                   _positive("rayleigh_stiffness", rayleigh_stiffness, zero=True))
    ea = None
    if "extensibility" in names:
        if axial_stiffness is None:
            raise DomainError("simulate_rod: argument axial_stiffness: required with the "
                              "effect 'extensibility' (EA in B/l^2)")
        ea = _positive("axial_stiffness", axial_stiffness)
    weight = None
    if "gravity" in names:
        weight = (float(gravity[0]), float(gravity[1]))
    if isinstance(elements, bool) or int(elements) != elements or elements < 4:
        raise DomainError(f"simulate_rod: argument elements: {elements!r} must be an integer "
                          ">= 4")
    tt, dd, t0, tl = _keyframes(t, d, theta_0, theta_l)
    raw: dict[str, Any] = _core.simulate_rod(
        tt, dd, t0, tl, start,
        damping=damping, axial_stiffness=ea, gravity=weight, thickness=contact,
        contact_stiffness=_positive("contact_stiffness", contact_stiffness),
        elements=int(elements),
        dt=None if dt is None else _positive("dt", dt), adaptive=bool(adaptive),
        tolerance=None if tolerance is None else _positive("tolerance", tolerance),
        newton_tolerance=(None if newton_tolerance is None
                          else _positive("newton_tolerance", newton_tolerance)),
        rho_inf=float(rho_inf),
        snap_kinetic_energy=_positive("snap_kinetic_energy", snap_kinetic_energy),
        snap_rearm=_rearm(snap_rearm),
        sample_every=None if sample_every is None else _positive("sample_every", sample_every),
        shapes_at=[float(x) for x in shapes_at], progress=progress)
    return _history(raw)


def _rearm(rule: tuple[float, float] | None) -> tuple[float, float] | None:
    """``snap_rearm`` checked: ``(fraction in (0, 1), window >= 0)`` or None."""
    if rule is None:
        return None
    try:
        fraction, window = (float(x) for x in rule)
    except (TypeError, ValueError):
        raise DomainError(f"simulate_rod: argument snap_rearm: {rule!r} must be "
                          "(fraction, window) or None") from None
    if not (0.0 < fraction < 1.0):
        raise DomainError(f"simulate_rod: argument snap_rearm: fraction {fraction!r} must be "
                          "in (0, 1)")
    return fraction, _positive("snap_rearm", window, zero=True)


def _snap(raw: tuple[float, float, float, float, float, int]) -> DynamicSnap:
    ts, ds, a, b, ke, step = raw
    return DynamicSnap(t=ts, d=ds, theta_0=a, theta_l=b, theta_A=0.5 * (a + b),
                       theta_S=0.5 * (b - a), kinetic=ke, step=step)


def _history(raw: dict[str, Any]) -> RodHistory:
    """The :class:`RodHistory` of the core's dict."""
    arr = {k: raw[k] for k in ("t", "d", "theta_0", "theta_l", "M_0", "M_l", "R_x", "R_y",
                               "R_x_0", "R_y_0", "kinetic", "elastic", "potential",
                               "contact", "least_distance", "dissipated", "work")}
    snaps = tuple(_snap(x) for x in raw["snaps"])
    shapes = [RodShape(t=st, s=s, x=x, y=y, theta=th) for st, s, x, y, th in raw["shapes"]]
    return RodHistory(
        **arr,
        theta_A=0.5 * (arr["theta_0"] + arr["theta_l"]),
        theta_S=0.5 * (arr["theta_l"] - arr["theta_0"]),
        snap=snaps[0] if snaps else None, snaps=snaps, first_contact=raw["first_contact"],
        shapes=shapes,
        steps=raw["steps"], rejected=raw["rejected"],
        newton_iterations=raw["newton_iterations"], start_iterations=raw["start_iterations"],
        elements=raw["elements"], dt=raw["dt"], dt_min=raw["dt_min"])
