"""Running scenes: :func:`run_scene` (one, its outputs written) and :func:`run_scenes` (a
sweep on any :class:`concurrent.futures.Executor`)."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Mapping
from concurrent.futures import Executor
from pathlib import Path
from typing import Any

from snaprs.scenes import engines
from snaprs.scenes.result import SceneResult
from snaprs.scenes.scene import Outputs, Scene
from snaprs.scenes.validate import load

__all__ = ["run_scene", "run_scenes"]

SceneLike = str | os.PathLike[str] | Mapping[str, Any] | Scene


def _scene(scene: SceneLike) -> Scene:
    return scene if isinstance(scene, Scene) else load(scene)


def _target(scene: Scene, out: str | os.PathLike[str] | None) -> tuple[Path | None, Outputs]:
    """Where the outputs go and which: ``out`` (or ``outputs.dir``, relative to the working
    directory, default ``out/<name>``) for a scene with an ``[outputs]`` table; with
    ``out`` and no table, the events and the summary."""
    o = scene.outputs
    has_table = o.summary is not None or o.any
    if out is not None:
        return Path(out), o if has_table else Outputs(events="events.json")
    if not has_table:
        return None, o
    return Path(o.dir if o.dir is not None else os.path.join("out", scene.name)), o


def run_scene(scene: SceneLike, *, out: str | os.PathLike[str] | None = None,
              progress: Callable[[float], None] | None = None) -> SceneResult:
    """Runs a scene (paper Sect. 5.2; issue 14): a TOML file, the same content as a dict,
    or a validated :class:`~snaprs.scenes.scene.Scene`.

    The scene is validated first (one :class:`snaprs.SceneError` naming the key and line;
    nothing runs or is written then); a scene without ``inertia`` runs on the exact
    quasi-static elastica (:func:`snaprs.follow` with its snaps and landings,
    milliseconds), one with it on the dynamic rod (``snaprs.dynamics.simulate_rod``,
    imported only then). The outputs of its ``[outputs]`` table are written after the run
    to ``out`` (default ``outputs.dir``, relative to the working directory, or
    ``out/<name>``); a scene without the table writes nothing unless ``out`` is given
    (then its events and summary).

    Args:
        scene: the scene.
        out: the output directory (overrides ``outputs.dir``).
        progress: called with the fraction done (0 to 1).

    Returns:
        A :class:`~snaprs.scenes.result.SceneResult`, in the scene's units.

    Raises:
        SceneError: the scene does not validate. DomainError, ConvergenceError, ...: the
            engine failed on it (nothing written). KeyboardInterrupt: Ctrl-C (nothing
            written).
    """
    from snaprs.scenes.outputs import write

    s = _scene(scene)
    target, outputs = _target(s, out)
    result = engines.run(s, progress)
    if target is None:
        return result
    return result.with_files(tuple(write(result, target, outputs)))


def _run_one(scene: Scene, out: str | None) -> SceneResult:
    """One scene of a sweep (a module-level function: process executors pickle it)."""
    return run_scene(scene, out=out)


def run_scenes(scenes: Iterable[SceneLike], executor: Executor | None = None, *,
               out: str | os.PathLike[str] | None = None) -> list[SceneResult]:
    """Runs a sweep of scenes, in order, on ``executor`` (any
    :class:`concurrent.futures.Executor`: a thread or process pool, or a Dask
    ``distributed`` client's executor for a cluster; None runs them here, one after the
    other). Every scene is validated before any runs (the first that fails raises its
    :class:`snaprs.SceneError` and nothing runs or is written). With ``out``, each
    scene's outputs go to ``out/<name>``; without, each goes where its own file says.
    The results are the same for any executor (each scene is computed alone)."""
    validated = [_scene(s) for s in scenes]
    names = [s.name for s in validated]
    if out is not None and len(set(names)) != len(names):
        from snaprs.errors import SceneError

        dup = next(n for n in names if names.count(n) > 1)
        raise SceneError(f"two scenes named {dup!r} would write to the same directory",
                         key="name")
    dirs = [None if out is None else str(Path(out) / s.name) for s in validated]
    if executor is None:
        return [_run_one(s, d) for s, d in zip(validated, dirs, strict=True)]
    futures = [executor.submit(_run_one, s, d) for s, d in zip(validated, dirs, strict=True)]
    return [f.result() for f in futures]
