"""The end kinematics of a scene: its keyframes as a :class:`snaprs.Path` and the map
between the scene's time ``t`` and the path's parameter ``tau`` (paper Sect. 4.1: the
time-like parameter; Sect. 5.2: ``t = T tau``).

A :class:`snaprs.Path` puts vertex ``k`` of ``n`` at ``tau = k / (n - 1)``; the keyframes
are piecewise linear in ``t``, so ``t(tau)`` is the piecewise-linear interpolation of the
keyframe times at those ``tau`` and the path at ``tau(t)`` is the scene's ends at ``t``
exactly (linear in ``t`` on each segment). Core units (``l``, radians, ``T``)."""

from __future__ import annotations

import numpy as np

from snaprs.paths import Path
from snaprs.scenes.scene import Scene

__all__ = ["ends_at", "follow_options", "path", "sub_path", "t_of_tau", "tau_of_t"]


def _taus(scene: Scene) -> np.ndarray:
    return np.linspace(0.0, 1.0, len(scene.t))


def path(scene: Scene) -> Path:
    """The scene's keyframes as a path of ``(d, theta_0, theta_l)``."""
    return Path(list(zip(scene.d, scene.theta_0, scene.theta_l, strict=True)))


def t_of_tau(scene: Scene, tau: np.ndarray | float) -> np.ndarray:
    """The scene's time at path parameters ``tau``."""
    return np.asarray(np.interp(tau, _taus(scene), np.asarray(scene.t)))


def tau_of_t(scene: Scene, t: np.ndarray | float) -> np.ndarray:
    """The path parameter at the scene's times ``t``."""
    return np.asarray(np.interp(t, np.asarray(scene.t), _taus(scene)))


def ends_at(scene: Scene, t: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(d, theta_0, theta_l)`` at times ``t`` (the keyframes interpolated linearly)."""
    ts = np.asarray(scene.t)
    return (np.interp(t, ts, np.asarray(scene.d)), np.interp(t, ts, np.asarray(scene.theta_0)),
            np.interp(t, ts, np.asarray(scene.theta_l)))


def follow_options(scene: Scene) -> tuple[float, float]:
    """``(ds, tol)`` in ``tau`` for :func:`snaprs.follow` from the scene's ``max_step`` and
    ``tol`` in time: the largest step is ``max_step`` on every segment (so ``max_step``
    times the least ``dtau/dt``), the snap located to ``tol`` in time on every segment;
    defaults ``1/64`` and ``1e-10`` in ``tau``."""
    dt = np.diff(np.asarray(scene.t))
    h = 1.0 / (len(scene.t) - 1)
    rate = float(np.min(h / dt))
    ds = 1.0 / 64.0 if scene.max_step is None else min(0.25, scene.max_step * rate)
    tol = 1e-10 if scene.tol is None else max(1e-15, scene.tol * rate)
    return ds, tol


def sub_path(scene: Scene, tau_a: float, tau_b: float) -> Path:
    """The piece of the scene's path from ``tau_a`` to ``tau_b > tau_a``: the ends at both
    and the keyframes between."""
    p = path(scene)
    taus = _taus(scene)
    inner = [p.vertices[k] for k in range(len(taus)) if tau_a < taus[k] < tau_b]
    return Path([p.at(tau_a), *inner, p.at(tau_b)])
