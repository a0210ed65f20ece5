"""What a scene run returns (:func:`snaprs.run_scene`): the response arrays, the events
and the shapes, in the scene's own units (those its file states; the core's ``l``,
``B/l``, ``T`` for a dimensionless scene), with the core values a call away.

Picklable whole (a process executor sends it back): the quasi-static :class:`snaprs.Branch`
travels too, its equilibria rebuilt bit for bit from their exact parameters
(``Equilibrium.__reduce__``, no new solve)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from snaprs.scenes.keys import CURVE_KINDS
from snaprs.scenes.scene import Scene

if TYPE_CHECKING:
    from snaprs.paths import Branch

__all__ = ["SceneEvent", "SceneResult", "SceneShape"]


@dataclass(frozen=True)
class SceneEvent:
    """An event of a scene run, in the scene's units: ``kind`` (the kinds of
    :data:`snaprs.paths.EVENT_KINDS`; the dynamic engine's snaps are ``"snap"`` too), the
    time ``t`` and the ends there (``d``, ``theta_0``, ``theta_l``, ``theta_A``,
    ``theta_S``). Snaps also carry ``snap_type`` and ``energy_release`` (quasi-static),
    ``kinetic`` (dynamic: the kinetic energy that crossed ``snap_kinetic_energy``) and
    :attr:`quasi_static`, the quasi-static snap of the same path beside it."""

    kind: str
    engine: str
    t: float
    d: float
    theta_0: float
    theta_l: float
    theta_A: float
    theta_S: float
    snap_type: int | None = None
    energy_release: float | None = None
    kinetic: float | None = None
    qs: SceneEvent | None = field(default=None, repr=False)

    @property
    def quasi_static(self) -> SceneEvent | None:
        """For a snap: the quasi-static snap of the same path (for the quasi-static engine
        the snap itself; for the dynamic one the quasi-static snap it is paired with, in
        order along the path, None where the quasi-static path has fewer snaps)."""
        if self.kind != "snap":
            return None
        return self if self.engine == "quasi-static" else self.qs

    def as_dict(self) -> dict[str, Any]:
        """The event as a JSON-ready dict (the quasi-static snap nested for a dynamic one)."""
        out: dict[str, Any] = {k: getattr(self, k) for k in (
            "kind", "engine", "t", "d", "theta_0", "theta_l", "theta_A", "theta_S")}
        for k in ("snap_type", "energy_release", "kinetic"):
            if getattr(self, k) is not None:
                out[k] = getattr(self, k)
        if self.kind == "snap" and self.engine == "dynamic":
            out["quasi_static"] = None if self.qs is None else self.qs.as_dict()
        return out


@dataclass(frozen=True, eq=False)
class SceneShape:
    """The centreline at time ``t``: arclength ``s``, ``x``, ``y`` (lengths, the chord frame:
    the end ``s = 0`` at the origin, the other at ``(d, 0)``) and the rotation ``theta``."""

    t: float
    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray


@dataclass(frozen=True, eq=False)
class SceneResult:
    """The result of :func:`snaprs.run_scene` (paper Sect. 5.2, Fig. snapex1).

    ``curves``: the response arrays by name (:data:`snaprs.scenes.keys.CURVE_KINDS`:
    ``t``, ``d``, ``theta_0``, ``theta_l``, ``theta_A``, ``theta_S``, ``M_0``, ``M_l``,
    ``M_A``, ``M_S``, ``R_x``, ``R_y``, ``energy`` (elastic); ``stable``, ``segment`` of the
    quasi-static engine; ``kinetic``, ``dissipated``, ``work`` of the dynamic one), in the
    scene's units, also as attributes (``result.M_l``); :meth:`core` gives one in core
    units. ``events`` (:class:`SceneEvent`), ``shapes`` (:class:`SceneShape`, at
    ``outputs.shapes_at``), ``quasi_static`` (the quasi-static response of the same path as
    a dict like ``curves``: for the quasi-static engine, ``curves`` itself) and
    ``quasi_static_events`` (every event of that run, ``events`` itself for the
    quasi-static engine; the dynamic engine's ``events`` are its snaps), ``branch``
    (the :class:`snaprs.Branch` followed, core units), ``history``
    (the dynamic engine's ``RodHistory``, core units), ``seconds`` (wall time of the run)
    and ``files`` (written, absolute paths)."""

    scene: Scene
    curves: dict[str, np.ndarray]
    events: tuple[SceneEvent, ...]
    shapes: tuple[SceneShape, ...] = ()
    quasi_static: dict[str, np.ndarray] = field(default_factory=dict)
    quasi_static_events: tuple[SceneEvent, ...] = ()
    branch: Branch | None = None
    history: Any = None
    seconds: float = 0.0
    files: tuple[str, ...] = ()

    @property
    def engine(self) -> str:
        """``"quasi-static"`` or ``"dynamic"``."""
        return self.scene.engine

    @property
    def snaps(self) -> tuple[SceneEvent, ...]:
        """The events of kind ``"snap"``."""
        return tuple(e for e in self.events if e.kind == "snap")

    def __getattr__(self, name: str) -> np.ndarray:
        curves = self.__dict__.get("curves")
        if curves is not None and name in curves:
            return np.asarray(curves[name])
        raise AttributeError(f"SceneResult has no attribute {name!r}")

    def core(self, name: str) -> np.ndarray:
        """The response ``name`` in core units (``l``, radians, ``B/l``, ``B/l^2``, ``T``)."""
        return to_core(self.scene, name, self.curves[name])

    def with_files(self, files: tuple[str, ...]) -> SceneResult:
        """The same result, with the files written."""
        return SceneResult(self.scene, self.curves, self.events, self.shapes,
                           self.quasi_static, self.quasi_static_events, self.branch,
                           self.history, self.seconds, files)

    def plot(self, output: str | None = None, *, x: str | None = None,
             y: str | tuple[str, ...] | list[str] = ("M_l",)) -> Any:
        """Draws ``y`` against ``x`` (default: the end parameter that varies most; paper
        Fig. snapex1: ``M_l`` against ``theta_S`` for Sim. I, against ``d`` for Sim. II),
        the dynamic response over the quasi-static one, the snaps marked (a dynamic snap
        beside its quasi-static one). With ``output`` (a PNG path) writes it there and
        returns the path; without, returns the matplotlib axes."""
        from snaprs.scenes import plot

        names = (y,) if isinstance(y, str) else tuple(y)
        if output is not None:
            return plot.save(self, output, x=x, y=names)
        return plot.draw(self, x=x, y=names)


def from_core(scene: Scene, name: str, values: np.ndarray) -> np.ndarray:
    """A core response array ``name`` in the scene's units."""
    kind = CURVE_KINDS[name]
    v = np.asarray(values)
    if kind is None:
        return v
    if kind == "angle":
        return v / scene.units.radian
    return v * scene.units.scale(kind)


def to_core(scene: Scene, name: str, values: np.ndarray) -> np.ndarray:
    """A response array ``name`` in the scene's units, in core units."""
    kind = CURVE_KINDS[name]
    v = np.asarray(values)
    if kind is None:
        return v
    if kind == "angle":
        return v * scene.units.radian
    return v / scene.units.scale(kind)


def event_in_units(scene: Scene, engine: str, kind: str, t: float, d: float, theta_0: float,
                   theta_l: float, *, snap_type: int | None = None,
                   energy_release: float | None = None, kinetic: float | None = None,
                   qs: SceneEvent | None = None) -> SceneEvent:
    """A :class:`SceneEvent` from core values."""
    u = scene.units
    a, s = 0.5 * (theta_0 + theta_l), 0.5 * (theta_l - theta_0)

    def energy(x: float | None) -> float | None:
        return None if x is None or not math.isfinite(x) else u.from_core(x, "energy")

    return SceneEvent(kind=kind, engine=engine, t=u.from_core(t, "time"),
                      d=u.from_core(d, "length"), theta_0=u.angle_from_core(theta_0),
                      theta_l=u.angle_from_core(theta_l), theta_A=u.angle_from_core(a),
                      theta_S=u.angle_from_core(s), snap_type=snap_type,
                      energy_release=energy(energy_release), kinetic=energy(kinetic), qs=qs)
