"""A validated scene in the core's units (``l = B = 1``, ``rho = 1``, time in ``T``): what
:func:`snaprs.scenes.validate.scene_from` builds from a TOML file or a dict and the
engines run. Plain Python values only (picklable, no numpy), so a scene can travel to a
process executor."""

from __future__ import annotations

from dataclasses import dataclass

from snaprs.scenes.units import Units

__all__ = ["FigureSpec", "Outputs", "Scene"]


@dataclass(frozen=True)
class FigureSpec:
    """One figure: ``y`` (quantities) against ``x`` (None: the end parameter that varies
    most), written to ``file`` (a PNG)."""

    file: str
    x: str | None
    y: tuple[str, ...]


@dataclass(frozen=True)
class Outputs:
    """The files a scene writes (names relative to ``dir``; None: not written):
    ``curves_file`` (CSV of ``t`` and ``curves``), ``events`` (JSON), ``shapes`` (NPZ of the
    centrelines at ``shapes_at``, core time), ``energies`` (CSV), ``npz`` (every response
    array), ``summary`` (JSON), ``figures``."""

    dir: str | None = None
    curves: tuple[str, ...] = ()
    curves_file: str = "curves.csv"
    events: str | None = None
    shapes_at: tuple[float, ...] = ()
    shapes: str = "shapes.npz"
    energies: str | None = None
    npz: str | None = None
    summary: str | None = "summary.json"
    figures: tuple[FigureSpec, ...] = ()

    @property
    def any(self) -> bool:
        """Whether the scene asks for any file."""
        return bool(self.curves or self.events or self.shapes_at or self.energies
                    or self.npz or self.figures)


@dataclass(frozen=True)
class Scene:
    """A validated scene (paper Sect. 5.2; issue 14), in core units.

    ``t``, ``d``, ``theta_0``, ``theta_l``: the keyframes of the ends (time in ``T``, or a
    time-like parameter as given where the strip has no mass per length; ``d`` in ``l``,
    rotations in radians), piecewise-linear in between; ``start`` and ``p`` the start
    (the buckled shape, brought to the first keyframe). ``effects`` as named;
    ``axial_stiffness`` (``B/l^2``), ``rayleigh_mass`` (``1/T``), ``rayleigh_stiffness``
    (``T``), ``gravity`` (weight per length ``(g_x, g_y)``, ``B/l^3``) and ``thickness``
    (``l``) as the effects use them; ``elements``, ``dt``, ``sample_every`` (``T``) of the
    rod; ``max_step`` and ``tol`` (time) of the quasi-static continuation;
    ``snap_kinetic_energy`` (``B/l``), ``snap_rearm`` (``(fraction, window in T)`` or None)
    and ``newton_tolerance`` (``l``, rad; None: the rod's default) of the rod's snaps and
    steps. ``units`` converts back; ``ignored`` lists the keys
    given that no named effect uses."""

    name: str
    source: str | None
    units: Units
    effects: tuple[str, ...]
    frame: str
    start: str
    p: int
    t: tuple[float, ...]
    d: tuple[float, ...]
    theta_0: tuple[float, ...]
    theta_l: tuple[float, ...]
    axial_stiffness: float | None = None
    rayleigh_mass: float = 0.0
    rayleigh_stiffness: float = 0.0
    gravity: tuple[float, float] = (0.0, 0.0)
    thickness: float | None = None
    elements: int = 100
    dt: float | None = None
    sample_every: float | None = None
    max_step: float | None = None
    tol: float | None = None
    snap_kinetic_energy: float = 0.5
    snap_rearm: tuple[float, float] | None = (0.1, 1.0)
    newton_tolerance: float | None = None
    outputs: Outputs = Outputs()
    ignored: tuple[str, ...] = ()

    @property
    def dynamic(self) -> bool:
        """Whether the scene asks for inertia (the dynamic rod) or not (the quasi-static
        elastica)."""
        return "inertia" in self.effects

    @property
    def engine(self) -> str:
        """``"dynamic"`` or ``"quasi-static"``."""
        return "dynamic" if self.dynamic else "quasi-static"

    @property
    def theta_A(self) -> tuple[float, ...]:
        """``(theta_0 + theta_l)/2`` at the keyframes."""
        return tuple(0.5 * (a + b) for a, b in zip(self.theta_0, self.theta_l, strict=True))

    @property
    def theta_S(self) -> tuple[float, ...]:
        """``(theta_l - theta_0)/2`` at the keyframes."""
        return tuple(0.5 * (b - a) for a, b in zip(self.theta_0, self.theta_l, strict=True))
