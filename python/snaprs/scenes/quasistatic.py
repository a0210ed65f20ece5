"""The quasi-static engine (a scene without ``inertia``): :func:`snaprs.follow` along the
scene's path from its buckled start, with its snaps and landings (paper Sect. 4.1), in
milliseconds on the exact elastica. ``self_contact`` adds the first self-contact of the
centreline along the path (Sect. 3.4; follow's ``"self_contact"`` event); nothing else is
built or run. The dynamic engine runs this too, for the quasi-static snaps of the same
path beside its own."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from snaprs.paths import Branch, follow
from snaprs.scenes import kinematics
from snaprs.scenes.result import SceneEvent, SceneShape, event_in_units, from_core
from snaprs.scenes.scene import Scene

__all__ = ["QuasiStatic", "quasi_static", "shape_at"]

#: arclength samples of a written shape
SHAPE_POINTS = 201


@dataclass(frozen=True, eq=False)
class QuasiStatic:
    """The followed branch and its response in core units (``core``: arrays by name, ``t``
    from the path's ``tau``) and its events (as :class:`SceneEvent`, the scene's units)."""

    branch: Branch
    core: dict[str, np.ndarray]
    events: tuple[SceneEvent, ...]


def quasi_static(scene: Scene) -> QuasiStatic:
    """Follows the scene's path (core units throughout) and collects its response and
    events; ``self_contact`` events only where the scene names the effect."""
    ds, tol = kinematics.follow_options(scene)
    # the self-contact search runs only where the scene names the effect
    b = follow(kinematics.path(scene), scene.start, p=scene.p, ds=ds, tol=tol,
               self_contact="self_contact" in scene.effects)
    core = {
        "t": kinematics.t_of_tau(scene, b.tau), "d": b.d, "theta_0": b.theta_0,
        "theta_l": b.theta_l, "theta_A": b.theta_A, "theta_S": b.theta_S,
        "M_0": b.M_0, "M_l": b.M_l, "M_A": 0.5 * (b.M_0 - b.M_l),
        "M_S": 0.5 * (b.M_0 + b.M_l), "R_x": b.R_x, "R_y": b.R_y, "energy": b.energy,
        "stable": b.stable, "segment": b.segment,
    }
    events = []
    for e in b.events:
        t = float(kinematics.t_of_tau(scene, e.tau))
        events.append(event_in_units(scene, "quasi-static", e.kind, t, e.d, e.theta_0,
                                     e.theta_l, snap_type=e.snap_type,
                                     energy_release=e.energy_release))
    return QuasiStatic(branch=b, core=core, events=tuple(events))


def in_units(scene: Scene, core: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Response arrays from core units to the scene's."""
    return {k: from_core(scene, k, v) for k, v in core.items()}


def shape_at(scene: Scene, qs: QuasiStatic, t: float) -> SceneShape:
    """The followed equilibrium's centreline at time ``t`` (core), in the scene's units:
    continued along the scene's own path from the last step at or before ``t`` (after a
    snap, from its landing), so exactly the state the path holds there."""
    b = qs.branch
    tau = float(kinematics.tau_of_t(scene, t))
    i = int(np.searchsorted(b.tau, tau, side="right")) - 1
    i = max(i, 0)
    state = b.states[i]
    if tau > b.tau[i]:
        sub = follow(kinematics.sub_path(scene, float(b.tau[i]), tau), state)
        state = sub.states[-1]
    s = np.linspace(0.0, 1.0, SHAPE_POINTS)
    u = scene.units
    return SceneShape(t=u.from_core(t, "time"), s=s * u.scale("length"),
                      x=np.asarray(state.x(s)) * u.scale("length"),
                      y=np.asarray(state.y(s)) * u.scale("length"),
                      theta=np.asarray(state.theta(s)) / u.radian)
