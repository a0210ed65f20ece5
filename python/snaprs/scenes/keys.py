"""The keys of a scene (TOML file or dict; the same names in both), the effects, what each
effect needs, and the quantities an output may ask for (paper Sect. 5.2; issue 14).

```toml
name = "sim1_d04_omega0.1"
effects = ["inertia", "damping", "extensibility"]   # [] = quasi-static
snap_kinetic_energy = 0.5                           # B/l (default), dynamic snaps
snap_rearm = [0.1, 1.0]                             # (fraction, window in time), or false
units = "dimensionless"                             # or [units] length = "mm", force = "N", ...
[strip]          # length, bending_stiffness; mass_per_length, axial_stiffness,
                 # weight_per_length, thickness where an effect needs them
[ends]           # frame = "AS" | "0l", start = "buckled", p = 0 | 1,
                 # segments = [{t = 0.0, d = 0.4, theta_A = "0.16pi", theta_S = 0.0}, ...]
[damping]        # mass = 8.25e-3 (1/T), stiffness = 6.06e-3 (T)
[discretisation] # elements, dt, sample_every, newton_tolerance (dynamic);
                 # max_step, tol (quasi-static)
[outputs]        # dir, curves, curves_file, events, shapes_at, shapes, energies, npz, figures
```
Standard library only.
"""

from __future__ import annotations

__all__ = ["CURVE_KINDS", "DYNAMIC_ONLY", "EFFECTS", "FRAMES", "QUASI_STATIC_ONLY", "SNAP_REARM",
           "TABLES"]

#: ``snap_rearm`` where a scene does not give it: the rod's own default
#: (``snaprs.dynamics.DEFAULT_SNAP_REARM``, not imported here: a quasi-static scene never
#: imports the rod; a test holds the two equal)
SNAP_REARM = (0.1, 1.0)

#: the effects a scene may name; ``[]`` is the quasi-static elastica
EFFECTS = ("inertia", "damping", "extensibility", "gravity", "self_contact")

#: the end frames: ``"AS"`` gives ``(d, theta_A, theta_S)``, ``"0l"`` ``(d, theta_0,
#: theta_l)`` (eqn thetasymeasym)
FRAMES = {"AS": ("d", "theta_A", "theta_S"), "0l": ("d", "theta_0", "theta_l")}

#: the keys of each table (``[]`` marks the tables of an array); a value is its doc
TABLES: dict[str, dict[str, str]] = {
    "": {
        "name": "the scene's name (default: the file's stem)",
        "description": "free text",
        "units": '"dimensionless" or a table of unit names',
        "effects": "the effects simulated, a list from " + ", ".join(EFFECTS),
        "snap_kinetic_energy": "kinetic energy above which a dynamic snap is reported "
                               "(energy; default 0.5 B/l)",
        "snap_rearm": "[fraction, window]: a later dynamic snap is reported once the kinetic "
                      "energy stayed below fraction x snap_kinetic_energy for window (time) "
                      "since the last (default [0.1, 1 T]); false: at every upward crossing",
        "strip": "the strip's properties",
        "ends": "the end kinematics and the start",
        "damping": "Rayleigh damping coefficients",
        "discretisation": "elements, time step, sampling, continuation step",
        "outputs": "files written",
    },
    "units": {
        "system": '"dimensionless" (then only angle may be given besides)',
        "length": "unit of lengths", "force": "unit of forces", "mass": "unit of masses",
        "time": "unit of time", "angle": '"rad" (default) or "deg"',
    },
    "strip": {
        "length": "l", "bending_stiffness": "B (force x length^2)",
        "mass_per_length": "rho (inertia)", "axial_stiffness": "EA (extensibility)",
        "weight_per_length": "w, or [w_x, w_y] (gravity; a number is along -y)",
        "thickness": "h (self_contact of the dynamic rod)",
    },
    "ends": {
        "frame": '"AS" or "0l"', "start": '"buckled"', "p": "0 or 1",
        "segments": "the keyframes, at least two, t increasing",
    },
    "ends.segments[]": {
        "t": "time (or a time-like parameter)", "d": "end distance",
        "theta_A": "(theta_0 + theta_l)/2", "theta_S": "(theta_l - theta_0)/2",
        "theta_0": "rotation at s = 0", "theta_l": "rotation at s = l",
    },
    "damping": {"mass": "alpha (1/time)", "stiffness": "beta (time)"},
    "discretisation": {
        "elements": "rod elements (default 100)", "dt": "time step (default: the rod's)",
        "sample_every": "output interval in time (default: every step)",
        "newton_tolerance": "the rod's Newton iteration stops when its largest correction "
                            "is below this, in l and radians whatever the units (default "
                            "1e-10)",
        "max_step": "largest quasi-static continuation step, in time",
        "tol": "width in time to which a quasi-static snap is located (default 1e-10 of "
               "the path's duration)",
    },
    "outputs": {
        "dir": "directory (relative to the working directory; run_scene(out=...) and "
               "snaprs run -o override it)",
        "curves": "quantities written against t", "curves_file": 'default "curves.csv"',
        "events": 'file name, or true for "events.json"',
        "shapes_at": "times of the shapes written", "shapes": 'default "shapes.npz"',
        "energies": 'file name, or true for "energies.csv"',
        "npz": "file name of every response array",
        "summary": 'file name, or true for "summary.json" (default true)',
        "figures": "figures: a list of file names or of {file, x, y}",
    },
    "outputs.figures[]": {"file": "PNG file name", "x": "quantity along x",
                          "y": "quantity or list of quantities along y"},
}

#: the quantities of the response, and the kind of unit each is in (None: a pure number)
CURVE_KINDS: dict[str, str | None] = {
    "t": "time", "d": "length", "theta_0": "angle", "theta_l": "angle",
    "theta_A": "angle", "theta_S": "angle", "M_0": "moment", "M_l": "moment",
    "M_A": "moment", "M_S": "moment", "R_x": "force", "R_y": "force", "energy": "energy",
    "stable": None, "segment": None,
    "kinetic": "energy", "dissipated": "energy", "work": "energy",
}

#: quantities only the quasi-static engine has
QUASI_STATIC_ONLY = frozenset({"stable", "segment"})
#: quantities only the dynamic engine has
DYNAMIC_ONLY = frozenset({"kinetic", "dissipated", "work"})
