"""Which engine runs a scene: the effects it names decide (issue 14, "simulate only the
effects a scene calls for"). Without ``inertia`` the quasi-static engine
(:mod:`snaprs.scenes.quasistatic`, the exact elastica, milliseconds); with it the dynamic
rod (:mod:`snaprs.scenes.dynamic`, imported only then), which also gets the
quasi-static run of the same path for its snaps and its first state."""

from __future__ import annotations

import time
from collections.abc import Callable

from snaprs.scenes.quasistatic import in_units, quasi_static, shape_at
from snaprs.scenes.result import SceneResult
from snaprs.scenes.scene import Scene

__all__ = ["run"]


def run(scene: Scene, progress: Callable[[float], None] | None = None) -> SceneResult:
    """Runs a validated scene on its engine (nothing written); ``progress`` is called with
    the fraction done."""
    start = time.perf_counter()
    if progress is not None:
        progress(0.0)
    qs = quasi_static(scene)
    qs_curves = in_units(scene, qs.core)
    if scene.dynamic:
        from snaprs.scenes.dynamic import dynamic

        core, events, shapes, history = dynamic(scene, qs, progress)
        curves = in_units(scene, core)
    else:
        events, history = qs.events, None
        curves = qs_curves
        shapes = tuple(shape_at(scene, qs, t) for t in scene.outputs.shapes_at)
    if progress is not None:
        progress(1.0)
    return SceneResult(scene=scene, curves=curves, events=events, shapes=shapes,
                       quasi_static=qs_curves, quasi_static_events=qs.events,
                       branch=qs.branch, history=history,
                       seconds=time.perf_counter() - start)
