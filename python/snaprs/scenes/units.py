"""The units of a scene, stated once per file, and their conversion to the core's units.

The core works with ``l = B = 1`` and, where inertia enters, a mass per length ``rho = 1``
(paper Sect. 5.2): lengths in ``l``, forces in ``B/l^2``, moments and energies in ``B/l``,
weights per length in ``B/l^3``, time in ``T = sqrt(rho l^4 / B)``. A scene is either

- ``units = "dimensionless"``: every value is already in those units (so ``strip.length``,
  ``strip.bending_stiffness`` and ``strip.mass_per_length`` are 1 where given), or
- ``[units]`` with ``length`` and ``force`` (and ``time``, ``mass`` where a value needs
  them; ``mass`` defaults to ``force time^2 / length``), each a unit name of
  :data:`UNITS`: every dimensional value of the file is in these (``bending_stiffness`` in
  force length^2, ``mass_per_length`` in mass / length, ``axial_stiffness`` in force,
  ``weight_per_length`` in force / length, ``damping.mass`` in 1 / time, ...); the scene
  is converted to the core's units with the strip's own ``l``, ``B`` and ``rho`` and its
  outputs back to the file's units.

Angles are in ``angle`` (``"rad"``, the default, or ``"deg"``) in both; a string with
``pi`` (``"0.16pi"``, ``"pi/8"``, ``"-3*pi/4"``) is radians in either. Without a mass per
length (a quasi-static scene) time has no scale: ``t`` is kept as given, a time-like
parameter.

This module uses the standard library only (the command line parses angles with it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["KINDS", "UNITS", "Units", "angle_value"]

#: the unit names of each base dimension and their size in SI units
UNITS: dict[str, dict[str, float]] = {
    "length": {"m": 1.0, "dm": 1e-1, "cm": 1e-2, "mm": 1e-3, "um": 1e-6, "in": 0.0254,
               "ft": 0.3048},
    "force": {"N": 1.0, "kN": 1e3, "mN": 1e-3, "uN": 1e-6, "dyn": 1e-5, "lbf": 4.4482216152605},
    "mass": {"kg": 1.0, "g": 1e-3, "mg": 1e-6, "t": 1e3, "lb": 0.45359237},
    "time": {"s": 1.0, "ms": 1e-3, "us": 1e-6, "min": 60.0, "h": 3600.0},
    "angle": {"rad": 1.0, "deg": math.pi / 180.0},
}

#: each kind of scene value as exponents of (length, force, mass, time); its core unit is
#: the same product of ``l``, ``B/l^2`` (force), ``rho l`` (mass) and ``T``
KINDS: dict[str, tuple[int, int, int, int]] = {
    "length": (1, 0, 0, 0),
    "bending_stiffness": (2, 1, 0, 0),
    "mass_per_length": (-1, 0, 1, 0),
    "force": (0, 1, 0, 0),
    "force_per_length": (-1, 1, 0, 0),
    "moment": (1, 1, 0, 0),
    "energy": (1, 1, 0, 0),
    "time": (0, 0, 0, 1),
    "rate": (0, 0, 0, -1),
}

#: the base units each kind needs (mass can come from force, time and length)
_BASES = ("length", "force", "mass", "time")


def angle_value(text: str) -> float:
    """An angle in radians from text: a number, or a multiple/fraction of pi (``"pi"``,
    ``"-2pi"``, ``"pi/2"``, ``"0.16pi"``, ``"3*pi/4"``). Raises ValueError otherwise."""
    t = text.strip().replace(" ", "").replace("*", "")
    if "pi" not in t:
        return float(t)
    num, _, den = t.partition("pi")
    den = den.lstrip("/")
    coef = {"": 1.0, "-": -1.0, "+": 1.0}.get(num)
    value = (coef if coef is not None else float(num)) * math.pi
    if not math.isfinite(value):
        raise ValueError(f"not an angle: {text!r}")
    return value / float(den) if den else value


@dataclass(frozen=True)
class Units:
    """A scene's units: ``names`` the unit of each base dimension given (empty for a
    dimensionless scene), ``angle`` the angle unit, and the strip's ``l``
    (``strip_length``, file length unit), ``B`` (``bending_stiffness``, file force x
    length^2) and ``rho`` (``mass_per_length``, file mass / length, None without) that
    scale the core's units. :meth:`to_core` and :meth:`from_core`
    convert one value of a kind of :data:`KINDS`."""

    dimensionless: bool
    names: tuple[tuple[str, str], ...]
    angle: str
    strip_length: float = 1.0
    bending_stiffness: float = 1.0
    mass_per_length: float | None = None

    def si(self, kind: str) -> float:
        """The size of the file's unit of ``kind`` in SI units (1 for a dimensionless
        scene)."""
        if self.dimensionless:
            return 1.0
        sizes = self._base_sizes()
        out = 1.0
        for base, power in zip(_BASES, KINDS[kind], strict=True):
            if power:
                size = sizes.get(base)
                if size is None:
                    raise KeyError(base)
                out *= size**power
        return out

    def missing(self, kind: str) -> str | None:
        """The base unit ``kind`` needs that the file does not state (None if none)."""
        if self.dimensionless:
            return None
        sizes = self._base_sizes()
        for base, power in zip(_BASES, KINDS[kind], strict=True):
            if power and base not in sizes:
                return base
        return None

    def _base_sizes(self) -> dict[str, float]:
        given = dict(self.names)
        sizes = {b: UNITS[b][given[b]] for b in _BASES if b in given}
        if "mass" not in sizes and {"force", "time", "length"} <= sizes.keys():
            sizes["mass"] = sizes["force"] * sizes["time"] ** 2 / sizes["length"]
        return sizes

    @property
    def T(self) -> float | None:
        """``T = sqrt(rho l^4 / B)`` in the file's time unit (None without ``rho``; 1 in a
        dimensionless scene with time in ``T``)."""
        if self.dimensionless:
            return 1.0
        if self.mass_per_length is None:
            return None
        l_si = self.strip_length * self.si("length")
        b_si = self.bending_stiffness * self.si("bending_stiffness")
        rho_si = self.mass_per_length * self.si("mass_per_length")
        return math.sqrt(rho_si * l_si**4 / b_si) / self.si("time")

    def scale(self, kind: str) -> float:
        """The core unit of ``kind`` in the file's unit (a core value times this is the
        file's value): ``l^a (B/l^2)^b (rho l)^c T^e`` over the file's unit of ``kind``.
        Without ``rho`` a time or a rate keeps scale 1 (kept as given, a parameter)."""
        if self.dimensionless:
            return 1.0
        e_l, e_f, e_m, e_t = KINDS[kind]
        if e_t and self.mass_per_length is None:
            return 1.0
        l_si = self.strip_length * self.si("length")
        b_si = self.bending_stiffness * self.si("bending_stiffness")
        core = l_si**e_l * (b_si / l_si**2) ** e_f
        if e_m or e_t:
            if self.mass_per_length is None:
                raise KeyError("mass_per_length")
            rho_si = self.mass_per_length * self.si("mass_per_length")
            core *= (rho_si * l_si) ** e_m * math.sqrt(rho_si * l_si**4 / b_si) ** e_t
        return core / self.si(kind)

    def to_core(self, value: float, kind: str) -> float:
        """A file value of ``kind`` in the core's units."""
        return value / self.scale(kind)

    def from_core(self, value: float, kind: str) -> float:
        """A core value of ``kind`` in the file's units."""
        return value * self.scale(kind)

    @property
    def radian(self) -> float:
        """The size of the file's angle unit in radians (1 for ``"rad"``)."""
        return UNITS["angle"][self.angle]

    def angle_to_core(self, value: float) -> float:
        """A file angle (a number in :attr:`angle`) in radians."""
        return value * self.radian

    def angle_from_core(self, value: float) -> float:
        """Radians in the file's angle unit."""
        return value / self.radian

    def label(self, kind: str) -> str:
        """The unit of ``kind`` for axis labels and file headers (``"B/l"`` ... in a
        dimensionless scene, ``"N mm"`` ... in a dimensional one)."""
        if kind == "angle":
            return self.angle
        if self.dimensionless:
            return {"length": "l", "moment": "B/l", "energy": "B/l", "force": "B/l^2",
                    "force_per_length": "B/l^3", "time": "T", "rate": "1/T",
                    "bending_stiffness": "B", "mass_per_length": "rho"}[kind]
        given = dict(self.names)
        if kind == "time" and self.mass_per_length is None:
            return given.get("time", "")
        parts = []
        for base, power in zip(_BASES, KINDS[kind], strict=True):
            if power:
                name = given.get(base, f"({base})")
                parts.append(name if power == 1 else f"{name}^{power}")
        return " ".join(parts)
