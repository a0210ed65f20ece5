"""The dynamic engine (a scene with ``inertia``): the planar rod of
:func:`snaprs.dynamics.simulate_rod` (paper Sect. 5.2: Sim. I and II), imported only here
and only when a scene asks for inertia, driven by the scene's keyframes from the exact
equilibrium the quasi-static engine holds at the path's start. Only the effects the scene
names are passed on (``damping``: Rayleigh ``alpha M + beta K``; ``extensibility``: the
axial stiffness; ``gravity``: the weight per length; ``self_contact``: the thickness).

The dynamic snaps are the rod's own (``RodHistory.snaps``, found at the integrator's steps:
the kinetic energy first exceeds ``snap_kinetic_energy``; a later snap where it exceeds it
again after staying below a tenth of it for one ``T``, the rod's default ``snap_rearm``,
which the scene's ``snap_rearm`` replaces), so
the two snaps of a Sim. I cycle are both reported and the swings of a snap's transient are
not. Each is paired, in order along the path, with the quasi-static snap of the same
path."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

import numpy as np

from snaprs.scenes import kinematics
from snaprs.scenes.keys import SNAP_REARM
from snaprs.scenes.quasistatic import QuasiStatic
from snaprs.scenes.result import SceneEvent, SceneShape, event_in_units
from snaprs.scenes.scene import Scene

__all__ = ["dynamic"]


def _rod_rules(scene: Scene) -> dict[str, Any]:
    """The scene's ``snap_rearm`` and ``newton_tolerance``, only where they differ from the
    rod's defaults (the rod's own rule otherwise)."""
    out: dict[str, Any] = {}
    if scene.snap_rearm != SNAP_REARM:
        out["snap_rearm"] = scene.snap_rearm
    if scene.newton_tolerance is not None:
        out["newton_tolerance"] = scene.newton_tolerance
    return out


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
        **_rod_rules(scene),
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
    for k, snap in enumerate(h.snaps):
        t = float(snap.t) + t0
        d, a, b = (float(x) for x in kinematics.ends_at(scene, t))
        events.append(event_in_units(scene, "dynamic", "snap", t, d, a, b,
                                     kinetic=float(snap.kinetic),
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

