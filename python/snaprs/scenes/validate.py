"""Reading and validating a scene: a TOML file (``tomllib``) or the same content as a dict
becomes a :class:`~snaprs.scenes.scene.Scene` in core units, or one
:class:`snaprs.SceneError` naming the key and, for a file, its line. Checked before
anything runs: unknown keys (with a did-you-mean), types, ranges, an effect whose
property is missing, a path leaving ``0 <= d <= l``, inconsistent units. Standard library
only (no numpy), so validating costs microseconds."""

from __future__ import annotations

import difflib
import math
import os
import re
import tomllib
import warnings
from collections.abc import Mapping
from pathlib import Path
from typing import Any, NoReturn

from snaprs.errors import SceneError, SceneWarning
from snaprs.scenes.keys import (
    CURVE_KINDS,
    DYNAMIC_ONLY,
    EFFECTS,
    FRAMES,
    QUASI_STATIC_ONLY,
    SNAP_REARM,
    TABLES,
)
from snaprs.scenes.lines import line_of
from snaprs.scenes.scene import FigureSpec, Outputs, Scene
from snaprs.scenes.units import UNITS, Units, angle_value

__all__ = ["load", "scene_from"]

Key = tuple[str | int, ...]


def load(scene: str | os.PathLike[str] | Mapping[str, Any]) -> Scene:
    """The validated :class:`Scene` of a TOML file (a path) or of a dict of the same
    content. Raises :class:`snaprs.SceneError`."""
    if isinstance(scene, Mapping):
        return scene_from(scene)
    path = Path(scene)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise SceneError(f"cannot read the scene: {e.strerror or e}", source=str(path)) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        m = re.search(r"at line (\d+)", str(e))
        raise SceneError(f"not valid TOML: {e}", line=int(m.group(1)) if m else None,
                         source=str(path)) from None
    return scene_from(data, text=text, source=str(path))


def scene_from(data: Mapping[str, Any], *, text: str | None = None,
               source: str | None = None) -> Scene:
    """The validated :class:`Scene` of a scene's content (``text``: its TOML, for line
    numbers; ``source``: its file); a :class:`snaprs.SceneWarning` where it gives keys no
    named effect uses."""
    s = _Check(data, text, source).scene()
    if s.ignored:
        notes = ", ".join(f"{k} ({_UNUSED.get(k, _UNUSED_DEFAULT)})" for k in s.ignored)
        warnings.warn(SceneWarning(f"{source or s.name}: keys not used by the effects named "
                                   f"{list(s.effects)}: {notes}"), stacklevel=3)
    return s


#: why a key given is not used: the effect that would use it
_UNUSED = {
    "strip.axial_stiffness": "only with the effect 'extensibility' on the dynamic rod; "
                             "without it the strip is inextensible",
    "strip.weight_per_length": "only with the effect 'gravity'",
    "strip.thickness": "only with the effect 'self_contact' on the dynamic rod",
    "damping": "only with the effect 'damping'",
    "discretisation.elements": "only for the dynamic rod, 'inertia'",
    "discretisation.dt": "only for the dynamic rod, 'inertia'",
    "discretisation.sample_every": "only for the dynamic rod, 'inertia'",
    "snap_kinetic_energy": "only for the dynamic rod, 'inertia'",
    "snap_rearm": "only for the dynamic rod, 'inertia'",
    "discretisation.newton_tolerance": "only for the dynamic rod, 'inertia'",
}
_UNUSED_DEFAULT = "not used by the effects named"


def _dotted(key: Key) -> str:
    out = ""
    for k in key:
        out += f"[{k}]" if isinstance(k, int) else (f".{k}" if out else k)
    return out


def _hint(name: str, choices: list[str] | tuple[str, ...], cutoff: float = 0.6) -> str:
    """`` (did you mean 'x'?)`` for the closest of ``choices`` (a match but for case
    first), or ``""``."""
    same = [c for c in choices if c.lower() == name.lower()]
    close = same or difflib.get_close_matches(name, list(choices), n=1, cutoff=cutoff)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


class _Check:
    """One validation: each ``fail`` raises the one :class:`SceneError`."""

    def __init__(self, data: Mapping[str, Any], text: str | None, source: str | None) -> None:
        if not isinstance(data, Mapping):
            raise SceneError(f"a scene is a table (a dict), not {type(data).__name__}",
                             source=source)
        self.data = data
        self.text = text
        self.source = source

    # -- errors ------------------------------------------------------------------------
    def fail(self, key: Key, message: str, *, at: Key | None = None) -> NoReturn:
        line = None
        if self.text is not None:
            line = line_of(self.text, at if at is not None else key)
            if line is None and len(key) > 1:
                line = line_of(self.text, key[:1])
        raise SceneError(message, key=_dotted(key), line=line, source=self.source)

    def get(self, key: Key) -> Any:
        v: Any = self.data
        for k in key:
            if isinstance(k, int):
                v = v[k]
            elif isinstance(v, Mapping) and k in v:
                v = v[k]
            else:
                return None
        return v

    # -- generic checks ----------------------------------------------------------------
    def known(self, key: Key, table: str, value: Any) -> None:
        if not isinstance(value, Mapping):
            self.fail(key, f"must be a table, not {type(value).__name__}")
        allowed = TABLES[table]
        for k in value:
            if k not in allowed:
                hint = _hint(str(k), list(allowed))
                self.fail((*key, k), f"unknown key{hint}; known: {', '.join(allowed)}")

    def number(self, key: Key, *, positive: bool = False, nonnegative: bool = False,
               default: float | None = None) -> float | None:
        v = self.get(key)
        if v is None:
            return default
        if not _is_number(v) or not math.isfinite(v):
            self.fail(key, f"must be a finite number, not {v!r}")
        if positive and not v > 0:
            self.fail(key, f"must be > 0, not {v!r}")
        if nonnegative and not v >= 0:
            self.fail(key, f"must be >= 0, not {v!r}")
        return float(v)

    def string(self, key: Key, choices: tuple[str, ...] | None = None,
               default: str | None = None) -> str | None:
        v = self.get(key)
        if v is None:
            return default
        if not isinstance(v, str):
            self.fail(key, f"must be a string, not {v!r}")
        if choices is not None and v not in choices:
            hint = _hint(v, choices, 0.5)
            self.fail(key, f"{v!r} is not one of {', '.join(map(repr, choices))}{hint}")
        return v

    def angle(self, key: Key, units: Units) -> float:
        v = self.get(key)
        if isinstance(v, str):
            try:
                return angle_value(v)
            except ValueError:
                self.fail(key, f"{v!r} is not an angle (a number, or a multiple of pi such "
                               "as \"0.16pi\" or \"pi/8\")")
        if not _is_number(v) or not math.isfinite(v):
            self.fail(key, f"must be an angle (a number or a string with pi), not {v!r}")
        return units.angle_to_core(float(v))

    def filename(self, key: Key, default: str) -> str | None:
        v = self.get(key)
        if v is None or v is False:
            return None
        if v is True:
            return default
        return self.relative(key, v)

    def relative(self, key: Key, v: Any) -> str:
        if not isinstance(v, str) or not v:
            self.fail(key, f"must be a file name (or true/false), not {v!r}")
        p = Path(v)
        if p.is_absolute() or ".." in p.parts:
            self.fail(key, f"{v!r}: a file name inside the output directory")
        return v

    # -- the scene ---------------------------------------------------------------------
    def scene(self) -> Scene:
        self.known((), "", self.data)
        for table in ("strip", "ends", "damping", "discretisation", "outputs"):
            if table in self.data:
                self.known((table,), table, self.data[table])
        effects = self.effects()
        units = self.units(effects)
        dynamic = "inertia" in effects
        ignored: list[str] = []
        strip = self.data.get("strip", {})
        ea = self.property(effects, "extensibility", "axial_stiffness", units, "force",
                           ignored)
        weight = self.weight(effects, units, ignored)
        thickness = None
        if "thickness" in strip:
            thickness = units.to_core(self.number(("strip", "thickness"),
                                                  nonnegative=True) or 0.0, "length")
            if not (dynamic and "self_contact" in effects):
                ignored.append("strip.thickness")
        elif dynamic and "self_contact" in effects:
            self.fail(("strip", "thickness"), "missing: the effect 'self_contact' of the "
                      "dynamic rod needs it", at=("effects",))
        alpha, beta = self.damping(effects, units, ignored)
        frame, start, p, keyframes = self.ends(units)
        t = keyframes[0]
        disc = self.discretisation(dynamic, units, t, ignored)
        ske = self.number(("snap_kinetic_energy",), positive=True)
        if ske is not None and not dynamic:
            ignored.append("snap_kinetic_energy")
        rearm = self.rearm(units)
        if "snap_rearm" in self.data and not dynamic:
            ignored.append("snap_rearm")
        outputs = self.outputs(dynamic, units, t)
        name = self.string(("name",)) or (Path(self.source).stem if self.source else "scene")
        self.string(("description",))
        return Scene(
            name=name, source=self.source, units=units, effects=effects, frame=frame,
            start=start, p=p, t=t, d=keyframes[1], theta_0=keyframes[2],
            theta_l=keyframes[3], axial_stiffness=ea,
            rayleigh_mass=alpha, rayleigh_stiffness=beta, gravity=weight,
            thickness=thickness, elements=int(disc["elements"]), dt=disc["dt"],
            sample_every=disc["sample_every"], max_step=disc["max_step"], tol=disc["tol"],
            snap_kinetic_energy=0.5 if ske is None else units.to_core(ske, "energy"),
            snap_rearm=rearm, newton_tolerance=disc["newton_tolerance"],
            outputs=outputs, ignored=tuple(ignored))

    def rearm(self, units: Units) -> tuple[float, float] | None:
        """``snap_rearm``: ``[fraction, window]`` (``0 < fraction < 1``, ``window >= 0`` in
        time), ``false`` for none; the rod's default where it is not given."""
        key: Key = ("snap_rearm",)
        v = self.get(key)
        if v is None:
            return SNAP_REARM
        if v is False:
            return None
        if (not isinstance(v, list) or len(v) != 2 or not all(_is_number(x) for x in v)
                or not all(math.isfinite(x) for x in v)):
            self.fail(key, f"must be [fraction, window] (two numbers) or false, not {v!r}")
        fraction, window = float(v[0]), float(v[1])
        if not 0.0 < fraction < 1.0:
            self.fail(key, f"fraction must be in (0, 1), not {fraction!r}")
        if window < 0.0:
            self.fail(key, f"window must be >= 0, not {window!r}")
        return fraction, units.to_core(window, "time")

    def effects(self) -> tuple[str, ...]:
        v = self.get(("effects",))
        if v is None:
            self.fail(("effects",), "missing: a list of effects from " + ", ".join(EFFECTS)
                      + " ([] for the quasi-static elastica)")
        if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
            self.fail(("effects",), f"must be a list of strings, not {v!r}")
        for i, e in enumerate(v):
            if e not in EFFECTS:
                hint = _hint(e, EFFECTS, 0.5)
                self.fail(("effects", i), f"unknown effect {e!r}{hint}; known: "
                          + ", ".join(EFFECTS), at=("effects",))
            if v.index(e) != i:
                self.fail(("effects", i), f"{e!r} named twice", at=("effects",))
        for e in ("damping", "extensibility", "gravity"):
            if e in v and "inertia" not in v:
                self.fail(("effects",), f"the effect {e!r} needs 'inertia' (the quasi-static "
                          "engine is the exact inextensible elastica without self-weight)")
        return tuple(v)

    def units(self, effects: tuple[str, ...]) -> Units:
        u = self.get(("units",))
        strip = self.data.get("strip", {})
        if u is None:
            self.fail(("units",), 'missing: state units = "dimensionless", or [units] '
                      "with length and force (and time, mass where needed)")
        if isinstance(u, str):
            if u != "dimensionless":
                self.fail(("units",), f'{u!r}: a string must be "dimensionless"; dimensional '
                          "units are a table [units] with length, force, ...")
            u = {"system": "dimensionless"}
        self.known(("units",), "units", u)
        angle = self.string(("units", "angle"), tuple(UNITS["angle"]), "rad") or "rad"
        if isinstance(self.get(("units",)), Mapping) and "system" in u:
            self.string(("units", "system"), ("dimensionless",))
        if u.get("system") == "dimensionless":
            for base in ("length", "force", "mass", "time"):
                if base in u:
                    self.fail(("units", base), "inconsistent units: a dimensionless scene "
                              "states no unit of " + base)
            for key in ("length", "bending_stiffness", "mass_per_length"):
                v = self.number(("strip", key), positive=True)
                if v is not None and v != 1.0:
                    self.fail(("strip", key), f"inconsistent units: {v!r} in a "
                              "dimensionless scene, where l = B = rho = 1; state [units] for "
                              "dimensional values")
            return Units(True, (), angle, 1.0, 1.0, 1.0)
        names = []
        for base in ("length", "force", "mass", "time"):
            name = self.string(("units", base), tuple(UNITS[base]))
            if name is not None:
                names.append((base, name))
        given = dict(names)
        for base in ("length", "force"):
            if base not in given:
                self.fail(("units", base), "missing: a dimensional scene states the units "
                          'of length and force (or units = "dimensionless")', at=("units",))
        if "inertia" in effects and "time" not in given:
            self.fail(("units", "time"), "missing: the effect 'inertia' needs the unit of "
                      "time", at=("units",))
        for key in ("length", "bending_stiffness"):
            if key not in strip:
                self.fail(("strip", key), "missing: a dimensional scene gives the strip's "
                          "length and bending_stiffness", at=("strip",))
        length = self.number(("strip", "length"), positive=True)
        b = self.number(("strip", "bending_stiffness"), positive=True)
        rho = self.number(("strip", "mass_per_length"), positive=True)
        units = Units(False, tuple(names), angle, float(length or 1.0), float(b or 1.0), rho)
        if rho is not None and units.missing("mass_per_length"):
            self.fail(("strip", "mass_per_length"), "inconsistent units: a mass per length "
                      f"needs the unit of {units.missing('mass_per_length')} in [units] (or "
                      "of time, with force and length)")
        if rho is not None and "time" not in given:
            self.fail(("units", "time"), "inconsistent units: a mass per length sets the "
                      "time scale T = sqrt(rho l^4 / B); state the unit of time",
                      at=("units",))
        if "inertia" in effects and rho is None:
            self.fail(("strip", "mass_per_length"), "missing: the effect 'inertia' needs it",
                      at=("effects",))
        return units

    def property(self, effects: tuple[str, ...], effect: str, key: str, units: Units,
                 kind: str, ignored: list[str]) -> float | None:
        v = self.number(("strip", key), positive=True)
        if effect not in effects:
            if v is not None:
                ignored.append(f"strip.{key}")
            return None
        if v is None:
            self.fail(("strip", key), f"missing: the effect {effect!r} needs it",
                      at=("effects",))
        self.need(("strip", key), units, kind)
        return units.to_core(v, kind)

    def need(self, key: Key, units: Units, kind: str) -> None:
        base = units.missing(kind)
        if base is not None:
            self.fail(key, f"inconsistent units: this value needs the unit of {base} in "
                      "[units]")

    def weight(self, effects: tuple[str, ...], units: Units,
               ignored: list[str]) -> tuple[float, float]:
        key: Key = ("strip", "weight_per_length")
        v = self.get(key)
        if "gravity" not in effects:
            if v is not None:
                ignored.append("strip.weight_per_length")
            return (0.0, 0.0)
        if v is None:
            self.fail(key, "missing: the effect 'gravity' needs it", at=("effects",))
        if _is_number(v):
            w = (0.0, -float(v))
        elif (isinstance(v, list) and len(v) == 2 and all(_is_number(x) for x in v)):
            w = (float(v[0]), float(v[1]))
        else:
            self.fail(key, f"must be a number (along -y) or [w_x, w_y], not {v!r}")
        if not all(math.isfinite(x) for x in w):
            self.fail(key, f"must be finite, not {v!r}")
        self.need(key, units, "force_per_length")
        return (units.to_core(w[0], "force_per_length"),
                units.to_core(w[1], "force_per_length"))

    def damping(self, effects: tuple[str, ...], units: Units,
                ignored: list[str]) -> tuple[float, float]:
        if "damping" not in effects:
            if "damping" in self.data:
                ignored.append("damping")
            return (0.0, 0.0)
        if "damping" not in self.data:
            self.fail(("damping",), "missing: the effect 'damping' needs the table [damping] "
                      "with mass and stiffness", at=("effects",))
        out = []
        for key, kind in (("mass", "rate"), ("stiffness", "time")):
            v = self.number(("damping", key), nonnegative=True)
            if v is None:
                self.fail(("damping", key), "missing: Rayleigh damping needs both "
                          "coefficients (0 for none)", at=("damping",))
            out.append(units.to_core(v, kind))
        return (out[0], out[1])

    def ends(self, units: Units) -> tuple[str, str, int, tuple[tuple[float, ...], ...]]:
        if "ends" not in self.data:
            self.fail(("ends",), "missing: the table [ends] with frame, start, p, segments")
        frame = self.string(("ends", "frame"), tuple(FRAMES), "AS") or "AS"
        start = self.string(("ends", "start"), ("buckled",), "buckled") or "buckled"
        p = self.get(("ends", "p"))
        if p is None:
            p = 0
        if isinstance(p, bool) or p not in (0, 1):
            self.fail(("ends", "p"), f"must be 0 or 1 (the curvature sign at s = 0), not {p!r}")
        segs = self.get(("ends", "segments"))
        if not isinstance(segs, list) or len(segs) < 2:
            self.fail(("ends", "segments"), "must be a list of at least two keyframes "
                      "{t = ..., d = ..., ...}")
        names = FRAMES[frame]
        other = FRAMES["0l" if frame == "AS" else "AS"]
        last: dict[str, float] = {}
        rows: list[tuple[float, float, float, float]] = []
        for i, seg in enumerate(segs):
            key: Key = ("ends", "segments", i)
            self.known(key, "ends.segments[]", seg)
            for k in seg:
                if k in other and k not in names:
                    self.fail((*key, k), f'frame "{frame}" takes {", ".join(names)} ({k} is '
                              f'of frame "{"0l" if frame == "AS" else "AS"}")')
            if "t" not in seg:
                self.fail((*key, "t"), "missing: every keyframe has its time t", at=key)
            t = self.number((*key, "t"))
            vals = {"t": float(t if t is not None else 0.0)}
            for n in names:
                if n in seg:
                    vals[n] = (self.angle((*key, n), units) if n != "d"
                               else float(self.number((*key, n)) or 0.0))
                elif n in last:
                    vals[n] = last[n]
                else:
                    self.fail((*key, n), "missing in the first keyframe (later ones keep "
                              "the previous value)", at=key)
            if rows and not vals["t"] > last["t"]:
                self.fail((*key, "t"), f"t = {vals['t']!r} does not increase (previous "
                          f"{last['t']!r})")
            l_file = units.strip_length
            d_core = units.to_core(vals["d"], "length")
            if not 0.0 <= d_core <= 1.0:
                self.fail((*key, "d"), f"d = {vals['d']!r} leaves 0 <= d <= l = {l_file!r}",
                          at=(*key, "d") if "d" in seg else key)
            if i == 0 and start == "buckled" and not 0.0 < d_core < 1.0:
                self.fail((*key, "d"), f"d = {vals['d']!r}: the buckled start needs 0 < d < l")
            last = vals
            a, b = vals[names[1]], vals[names[2]]
            t0, tl = (a - b, a + b) if frame == "AS" else (a, b)
            rows.append((units.to_core(vals["t"], "time"), d_core, t0, tl))
        cols = tuple(tuple(r[j] for r in rows) for j in range(4))
        return frame, start, int(p), cols

    def discretisation(self, dynamic: bool, units: Units, t: tuple[float, ...],
                       ignored: list[str]) -> dict[str, Any]:
        key: Key = ("discretisation",)
        out: dict[str, Any] = {"elements": 100}
        v = self.get((*key, "elements"))
        if v is not None:
            if isinstance(v, bool) or not isinstance(v, int) or v < 2:
                self.fail((*key, "elements"), f"must be an integer >= 2, not {v!r}")
            out["elements"] = v
        for k in ("dt", "sample_every", "max_step", "tol"):
            x = self.number((*key, k), positive=True)
            out[k] = None if x is None else units.to_core(x, "time")
            if x is not None and dynamic is False and k in ("dt", "sample_every"):
                ignored.append(f"discretisation.{k}")
        if not dynamic and "elements" in self.data.get("discretisation", {}):
            ignored.append("discretisation.elements")
        # a correction of the rod's unknowns: positions in l, rotations in radians
        tol = self.number((*key, "newton_tolerance"), positive=True)
        if tol is not None and not tol < 1e-2:
            self.fail((*key, "newton_tolerance"), f"must be < 1e-2, not {tol!r}")
        if tol is not None and not dynamic:
            ignored.append("discretisation.newton_tolerance")
        out["newton_tolerance"] = tol
        span = t[-1] - t[0]
        for k in ("dt", "sample_every", "max_step"):
            if out[k] is not None and out[k] > span:
                self.fail((*key, k), "longer than the whole path")
        return out

    def outputs(self, dynamic: bool, units: Units, t: tuple[float, ...]) -> Outputs:
        key: Key = ("outputs",)
        if "outputs" not in self.data:
            return Outputs(summary=None)
        o = self.data["outputs"]
        d = o.get("dir")
        if d is not None and (not isinstance(d, str) or not d):
            self.fail((*key, "dir"), f"must be a directory name, not {d!r}")
        curves = tuple(self.quantities((*key, "curves"), o.get("curves", []), dynamic))
        shapes_at: list[float] = []
        v = o.get("shapes_at", [])
        if not isinstance(v, list) or not all(_is_number(x) for x in v):
            self.fail((*key, "shapes_at"), f"must be a list of times, not {v!r}")
        for i, x in enumerate(v):
            tc = units.to_core(float(x), "time")
            slack = 1e-12 * (t[-1] - t[0])
            if not t[0] - slack <= tc <= t[-1] + slack:
                self.fail((*key, "shapes_at", i), f"t = {x!r} outside the path's times",
                          at=(*key, "shapes_at"))
            shapes_at.append(min(max(tc, t[0]), t[-1]))
        figures = []
        figs = o.get("figures", [])
        if not isinstance(figs, list):
            self.fail((*key, "figures"), f"must be a list, not {figs!r}")
        for i, f in enumerate(figs):
            fk: Key = (*key, "figures", i)
            if isinstance(f, str):
                f = {"file": f}
            self.known(fk, "outputs.figures[]", f)
            if "file" not in f:
                self.fail((*fk, "file"), "missing: the figure's file name", at=fk)
            x = None if "x" not in f else self.quantities((*fk, "x"), [f["x"]], dynamic)[0]
            ys = f.get("y", ["M_l"])
            ys = [ys] if isinstance(ys, str) else ys
            y = tuple(self.quantities((*fk, "y"), ys, dynamic))
            figures.append(FigureSpec(self.relative((*fk, "file"), f["file"]), x, y))
        return Outputs(
            dir=d, curves=curves,
            curves_file=self.relative((*key, "curves_file"), o.get("curves_file",
                                                                   "curves.csv")),
            events=self.filename((*key, "events"), "events.json"), shapes_at=tuple(shapes_at),
            shapes=self.relative((*key, "shapes"), o.get("shapes", "shapes.npz")),
            energies=self.filename((*key, "energies"), "energies.csv"),
            npz=self.filename((*key, "npz"), "result.npz"),
            summary=self.filename((*key, "summary"), "summary.json") if "summary" in o
            else "summary.json",
            figures=tuple(figures))

    def quantities(self, key: Key, names: Any, dynamic: bool) -> list[str]:
        if not isinstance(names, list) or not all(isinstance(x, str) for x in names):
            self.fail(key, f"must be a list of quantity names, not {names!r}")
        for n in names:
            if n not in CURVE_KINDS:
                hint = _hint(n, list(CURVE_KINDS), 0.5)
                self.fail(key, f"unknown quantity {n!r}{hint}; known: "
                          + ", ".join(CURVE_KINDS))
            if dynamic and n in QUASI_STATIC_ONLY:
                self.fail(key, f"{n!r} is a quantity of the quasi-static engine only")
            if not dynamic and n in DYNAMIC_ONLY:
                self.fail(key, f"{n!r} needs the effect 'inertia'")
        return list(names)
