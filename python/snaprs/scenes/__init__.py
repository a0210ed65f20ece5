"""Scenes (issue 14; paper Sect. 5.2): a strip, how its ends move in time, the effects to
simulate and the outputs wanted, in a TOML file (or the same content as a dict).

- :mod:`~snaprs.scenes.keys`: the keys, effects and output quantities;
  :mod:`~snaprs.scenes.units`: the units stated once per file and their conversion to the
  core's ``l = B = 1``, ``rho = 1``, ``T = sqrt(rho l^4 / B)``;
  :mod:`~snaprs.scenes.validate` (with :mod:`~snaprs.scenes.lines`, the TOML line of a
  key): a file or dict to a :class:`~snaprs.scenes.scene.Scene`, or one
  :class:`snaprs.SceneError`;
- :mod:`~snaprs.scenes.kinematics`: the keyframes as a :class:`snaprs.Path`, ``t`` and
  ``tau``;
- :mod:`~snaprs.scenes.engines` dispatches: :mod:`~snaprs.scenes.quasistatic` (no
  inertia: :func:`snaprs.follow`, milliseconds) or :mod:`~snaprs.scenes.dynamic` (the rod
  of ``snaprs.dynamics``, imported only for a scene with inertia);
- :mod:`~snaprs.scenes.result` (:class:`SceneResult`), :mod:`~snaprs.scenes.outputs`
  (CSV, JSON, NPZ, figures), :mod:`~snaprs.scenes.plot` (Fig. snapex1);
- :func:`run_scene`, :func:`run_scenes` (:mod:`~snaprs.scenes.run`).

The package imports its modules on first use (PEP 562), so the command line can parse
angles with :mod:`~snaprs.scenes.units` (standard library only) without loading numpy.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from snaprs.scenes.result import SceneEvent, SceneResult, SceneShape
    from snaprs.scenes.run import run_scene, run_scenes
    from snaprs.scenes.scene import Scene
    from snaprs.scenes.validate import load

__all__ = ["Scene", "SceneEvent", "SceneResult", "SceneShape", "load", "run_scene",
           "run_scenes"]

_HOME = {
    "Scene": "snaprs.scenes.scene",
    "SceneEvent": "snaprs.scenes.result",
    "SceneResult": "snaprs.scenes.result",
    "SceneShape": "snaprs.scenes.result",
    "load": "snaprs.scenes.validate",
    "run_scene": "snaprs.scenes.run",
    "run_scenes": "snaprs.scenes.run",
}


def __getattr__(name: str) -> object:
    """Imports a public name on first use (PEP 562) and caches it."""
    home = _HOME.get(name)
    if home is None:
        raise AttributeError(f"module 'snaprs.scenes' has no attribute {name!r}")
    value: object = getattr(importlib.import_module(home), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(__all__) | {n for n in globals() if n.startswith("__")})
