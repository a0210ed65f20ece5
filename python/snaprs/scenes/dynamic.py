"""The dynamic engine (a scene with ``inertia``): the planar rod of
:func:`snaprs.dynamics.simulate_rod` (paper Sect. 5.2: Sim. I and II), imported only here
and only when a scene asks for inertia, driven by the scene's keyframes from the exact
equilibrium the quasi-static engine holds at the path's start. Only the effects the scene
names are passed on (``damping``: Rayleigh ``alpha M + beta K``; ``extensibility``: the
axial stiffness; ``gravity``: the weight per length; ``self_contact``: the thickness).

A dynamic snap is where the kinetic energy first exceeds ``snap_kinetic_energy`` (the
rod's ``snap``); a later one where it exceeds it again after staying below a tenth of it
for one ``T`` (:data:`REARM`, :data:`REARM_WINDOW`; the sampled kinetic energy, the
crossing interpolated linearly), so the two snaps of a Sim. I cycle are both reported and
the swings of a snap's transient are not. Each is paired, in order along the path,
with the quasi-static snap of the same path."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

import numpy as np

from snaprs.scenes import kinematics
from snaprs.scenes.quasistatic import QuasiStatic
from snaprs.scenes.result import SceneEvent, SceneShape, event_in_units
from snaprs.scenes.scene import Scene

__all__ = ["REARM", "REARM_WINDOW", "dynamic", "snap_times"]

#: a later dynamic snap is armed once the kinetic energy has stayed below this fraction
#: of the threshold for :data:`REARM_WINDOW`
REARM = 0.1
#: how long (``T``) the kinetic energy stays below ``REARM`` of the threshold before a
#: later snap is armed: several periods of the strip's lowest modes (about 0.2-0.3 T in
#: Sim. I and II), shorter than the time between the snaps of a Sim. I cycle (3.1 T at
#: Omega = 1)
REARM_WINDOW = 1.0


def dynamic(scene: Scene, qs: QuasiStatic, progress: Callable[[float], None] | None
            ) -> tuple[dict[str, np.ndarray], tuple[SceneEvent, ...], tuple[SceneShape, ...],
                       Any]:
    """Runs the rod; returns its response in core units, its snaps (each beside its
    quasi-static one), its shapes (the scene's units) and the ``RodHistory``."""
    # the rod's module, imported only for a scene with inertia
    simulate_rod = importlib.import_module("snaprs.dynamics").simulate_rod
    t0 = scene.t[0]
    h = simulate_rod(
        np.asarray(scene.t) - t0, np.asarray(scene.d), np.asarray(scene.theta_0),
        np.asarray(scene.theta_l), qs.branch.states[0],
        effects=scene.effects,
        axial_stiffness=scene.axial_stiffness,
        rayleigh_mass=scene.rayleigh_mass,
        rayleigh_stiffness=scene.rayleigh_stiffness,
        gravity=scene.gravity,
        thickness=scene.thickness or 0.0,
        elements=scene.elements,
        dt=scene.dt,
        snap_kinetic_energy=scene.snap_kinetic_energy,
        sample_every=scene.sample_every,
        shapes_at=[x - t0 for x in scene.outputs.shapes_at],
        progress=progress,
    )
    m0, ml = np.asarray(h.M_0), np.asarray(h.M_l)
    core = {
        "t": np.asarray(h.t) + t0, "d": np.asarray(h.d), "theta_0": np.asarray(h.theta_0),
        "theta_l": np.asarray(h.theta_l), "theta_A": np.asarray(h.theta_A),
        "theta_S": np.asarray(h.theta_S), "M_0": m0, "M_l": ml, "M_A": 0.5 * (m0 - ml),
        "M_S": 0.5 * (m0 + ml), "R_x": np.asarray(h.R_x), "R_y": np.asarray(h.R_y),
        "energy": np.asarray(h.elastic), "kinetic": np.asarray(h.kinetic),
        "dissipated": np.asarray(h.dissipated), "work": np.asarray(h.work),
    }
    qs_snaps = [e for e in qs.events if e.kind == "snap"]
    events = []
    for k, (t, kinetic) in enumerate(snap_times(scene, core, h.snap)):
        d, a, b = (float(x) for x in kinematics.ends_at(scene, t))
        events.append(event_in_units(scene, "dynamic", "snap", t, d, a, b, kinetic=kinetic,
                                     qs=qs_snaps[k] if k < len(qs_snaps) else None))
    u = scene.units
    shapes = tuple(
        SceneShape(t=u.from_core(float(r.t) + t0, "time"),
                   s=np.asarray(r.s) * u.scale("length"),
                   x=np.asarray(r.x) * u.scale("length"),
                   y=np.asarray(r.y) * u.scale("length"),
                   theta=np.asarray(r.theta) / u.radian)
        for r in h.shapes)
    return core, tuple(events), shapes, h


def snap_times(scene: Scene, core: dict[str, np.ndarray], first: Any) -> list[tuple[float,
                                                                                    float]]:
    """``(t, kinetic)`` (core) of the dynamic snaps: the rod's own first snap, then each
    later upward crossing of the threshold by the sampled kinetic energy once it has
    stayed below :data:`REARM` of the threshold for :data:`REARM_WINDOW` (the strip at
    rest again: within a snap's transient the kinetic energy swings through zero twice a
    period as it trades with the elastic energy, which must not count as new snaps)."""
    if first is None:
        return []
    t0 = scene.t[0]
    out = [(float(first.t) + t0, float(first.kinetic))]
    t, ke = core["t"], core["kinetic"]
    limit = scene.snap_kinetic_energy
    quiet_since: float | None = None
    armed = False
    for i in range(int(np.searchsorted(t, out[0][0], side="right")), len(t)):
        if armed:
            if ke[i] > limit:
                f = (limit - ke[i - 1]) / (ke[i] - ke[i - 1])
                out.append((float(t[i - 1] + f * (t[i] - t[i - 1])), float(ke[i])))
                armed, quiet_since = False, None
        elif ke[i] < REARM * limit:
            quiet_since = float(t[i]) if quiet_since is None else quiet_since
            armed = t[i] - quiet_since >= REARM_WINDOW
        else:
            quiet_since = None
    return out
