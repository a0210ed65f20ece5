"""Writes the shipped scenes (``scenes/*.toml``): the paper's Exp. A and B (Sect. 5.1) and
Sim. I and II (Sect. 5.2, Fig. snapex1) with its parameters, each also quasi-static
(``effects = []``). Run from the repository root: ``python scripts/scenes_make.py``;
``tests/test_scenes_shipped.py`` checks that the files are what this writes.

The times are computed here (TOML has no arithmetic): Sim. I turns theta_S at
``|d theta_S/dt| = Omega / T`` through 0 -> pi/2 -> -pi/2 -> 0 (``t_f = 4 T_r``,
``T_r = pi T / (2 Omega)``); Sim. II moves d at ``|dd/dt| = Delta l / T`` from 0.336 for
``T_r = 0.637 T / Delta`` when lengthening (to d = 0.973) and, when shortening, to
:data:`SHORTEN_TO` (the paper's duration would make d negative).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "scenes"

#: the paper's ABAQUS parameters (Sect. 5.2): Rayleigh damping and axial stiffness
RAYLEIGH_MASS = 8.25e-3  # 1/T
RAYLEIGH_STIFFNESS = 6.06e-3  # T
AXIAL_STIFFNESS = 1e6  # B/l^2
THETA_A = "0.16pi"
OMEGAS = (0.01, 0.1, 1.0)
DELTAS = (0.001, 0.01, 0.1)
SIM2_D0 = 0.336
SIM2_THETA_S = {"pi8": "pi/8", "pi4": "pi/4"}
#: where a shortening Sim. II stops: past the quasi-static snaps (d = 0.0841 l at
#: theta_S = pi/8, 0.2017 l at pi/4; snaprs.follow) with room for the delayed dynamic snap
SHORTEN_TO = 0.03
#: sampling of the dynamic response (T)
SAMPLE_EVERY = 0.02

# The physical strip of Exp. A and B (Sect. 5.1): a transparency film 200 mm x 12 mm x
# 0.1 mm. The paper gives no modulus or density: assumed a polyester film, E = 4.5 GPa,
# 1.39 g/cm^3 (so B = E b h^3 / 12 = 4.5 N mm^2, rho = 1.668e-3 g/mm, T = 0.77 s).
EXP_LENGTH = 200.0  # mm
EXP_B = 4500.0 * 12.0 * 0.1**3 / 12.0  # N mm^2
EXP_RHO = 1.39e-3 * 12.0 * 0.1  # g/mm


def _num(x: float) -> str:
    """A number as TOML, to 15 significant digits (no binary noise in the files)."""
    return repr(float(f"{float(x):.15g}"))


def _segments(rows: list[dict[str, object]]) -> str:
    def value(v: object) -> str:
        return f'"{v}"' if isinstance(v, str) else _num(float(v))  # type: ignore[arg-type]

    lines = ["segments = ["]
    for r in rows:
        lines.append("  {" + ", ".join(f"{k} = {value(v)}" for k, v in r.items()) + "},")
    lines.append("]")
    return "\n".join(lines)


def _outputs(name: str, curves: list[str], figures: list[tuple[str, str, str]],
             shapes_at: list[float], dynamic: bool) -> str:
    figs = ", ".join(f'{{file = "{f}", x = "{x}", y = "{y}"}}' for f, x, y in figures)
    return "\n".join([
        "[outputs]",
        f'dir = "out/{name}"',
        "curves = [" + ", ".join(f'"{c}"' for c in curves) + "]",
        "events = true",
        "energies = true",
        "shapes_at = [" + ", ".join(_num(t) for t in shapes_at) + "]",
        f"figures = [{figs}]",
        *(['npz = "response.npz"'] if dynamic else []),
    ])


def _dimensionless_dynamic() -> str:
    return f"""[strip]
length = 1.0
bending_stiffness = 1.0
mass_per_length = 1.0
axial_stiffness = {_num(AXIAL_STIFFNESS)}   # EA = 1e6 B/l^2, as in ABAQUS

[damping]           # Rayleigh C = alpha M + beta K: the paper's A_d and B_d
mass = {_num(RAYLEIGH_MASS)}        # alpha = 8.25e-3 / T
stiffness = {_num(RAYLEIGH_STIFFNESS)}   # beta = 6.06e-3 T

[discretisation]
elements = 100      # as the paper's 100 planar beam elements
sample_every = {_num(SAMPLE_EVERY)}  # T
"""


def _dimensionless(head: list[str], name: str, effects: str, dynamic: bool,
                   rows: list[dict[str, object]], outputs: str) -> str:
    """A dimensionless Sim. scene: the comments, the keys, the AS keyframes from the
    buckled start p = 0, the outputs."""
    return "\n".join([
        *head,
        f'name = "{name}"',
        'units = "dimensionless"   # l = B = rho = 1, t in T = sqrt(rho l^4 / B)',
        f"effects = {effects}",
        "",
        *([_dimensionless_dynamic()] if dynamic else []),
        "[ends]",
        'frame = "AS"',
        'start = "buckled"',
        "p = 0",
        _segments(rows),
        "",
        outputs,
        "",
    ])


def sim1(d: float, omega: float | None) -> tuple[str, str]:
    """Sim. I at ``d`` and ``Omega`` (None: quasi-static, timed as Omega = 0.1)."""
    om = 0.1 if omega is None else omega
    tr = math.pi / (2.0 * om)
    name = f"sim1_d{d}_" + ("qs" if omega is None else f"omega{omega:g}")
    rows: list[dict[str, object]] = [
        {"t": 0.0, "d": d, "theta_A": THETA_A, "theta_S": 0.0},
        {"t": tr, "theta_S": "pi/2"},
        {"t": 3.0 * tr, "theta_S": "-pi/2"},
        {"t": 4.0 * tr, "theta_S": 0.0},
    ]
    dynamic = omega is not None
    head = [
        f"# Sim. I of Cazzolli & Dal Corso (2019), Sect. 5.2, Fig. snapex1 (left, d/l = {d}):",
        "# the clamps rotate cyclically with opposite velocity at fixed d and theta_A = "
        "0.16 pi,",
        "# theta_S: 0 -> pi/2 -> -pi/2 -> 0 at |d theta_S / dt| = Omega / T, t_f = 4 T_r,",
        "# T_r = pi T / (2 Omega). Two type 1 snaps at the same |theta_S| on the quasi-static "
        "path.",
    ]
    if dynamic:
        head += [
            f"# Omega = {omega:g}. The paper's ABAQUS model: 100 planar beam elements, "
            "Rayleigh",
            "# damping 8.25e-3 / T and 6.06e-3 T, EA = 1e6 B/l^2; here the rod starts from "
            "the",
            "# exact equilibrium at t = 0 (the buckled shape p = 0 brought quasi-statically "
            "to",
            "# theta_A = 0.16 pi) instead of the paper's two static steps.",
        ]
        effects = '["inertia", "damping", "extensibility"]'
        curves = ["d", "theta_A", "theta_S", "M_0", "M_l", "R_x", "R_y", "kinetic"]
    else:
        head += ["# Quasi-static (effects = []): the exact elastica along the same path, "
                 "timed as",
                 "# at Omega = 0.1 (t in T; the quasi-static answer does not depend on the "
                 "rate)."]
        effects = "[]"
        curves = ["d", "theta_A", "theta_S", "M_0", "M_l", "R_x", "R_y", "energy", "stable"]
    outputs = _outputs(name, curves, [("M_l-theta_S.png", "theta_S", "M_l")],
                       [0.0, 0.5 * tr, tr, 2.0 * tr, 3.0 * tr, 4.0 * tr], dynamic)
    return name, _dimensionless(head, name, effects, dynamic, rows, outputs)


def sim2(theta_s: str, delta: float | None, lengthen: bool) -> tuple[str, str]:
    """Sim. II at ``theta_S`` (key of :data:`SIM2_THETA_S`), ``Delta`` (None: quasi-static,
    timed as Delta = 0.01), lengthening or shortening."""
    dl = 0.01 if delta is None else delta
    d1 = SIM2_D0 + 0.637 if lengthen else SHORTEN_TO
    duration = abs(d1 - SIM2_D0) / dl
    way = "lengthening" if lengthen else "shortening"
    name = f"sim2_thetaS_{theta_s}_{way}_" + ("qs" if delta is None else f"delta{delta:g}")
    rows: list[dict[str, object]] = [
        {"t": 0.0, "d": SIM2_D0, "theta_A": THETA_A, "theta_S": SIM2_THETA_S[theta_s]},
        {"t": duration, "d": round(d1, 12)},
    ]
    dynamic = delta is not None
    head = [
        "# Sim. II of Cazzolli & Dal Corso (2019), Sect. 5.2, Fig. snapex1 (right, theta_S = "
        f"{SIM2_THETA_S[theta_s]}):",
        f"# the clamp distance changes monotonically ({way}) from d = 0.336 l at "
        "|dd/dt| = Delta l / T",
        "# with fixed rotations, theta_A = 0.16 pi.",
    ]
    if lengthen:
        head.append("# The paper's duration T_r = 0.637 T / Delta: d = 0.336 -> 0.973.")
    else:
        head += [
            "# The paper's duration T_r = 0.637 T / Delta cannot be run when shortening "
            "from",
            f"# d = 0.336 (d would reach -0.301 l): this scene stops at d = {SHORTEN_TO} l, "
            "past the",
            "# quasi-static snap (d = 0.0841 l at theta_S = pi/8, 0.2017 l at pi/4), after "
            f"{duration:.6g} T.",
        ]
    if dynamic:
        head += [f"# Delta = {delta:g}. The paper's ABAQUS parameters: Rayleigh 8.25e-3 / T "
                 "and 6.06e-3 T,", "# EA = 1e6 B/l^2, 100 elements."]
        effects = '["inertia", "damping", "extensibility"]'
        curves = ["d", "theta_S", "M_0", "M_l", "R_x", "R_y", "kinetic"]
    else:
        head += ["# Quasi-static (effects = []): the exact elastica along the same path, "
                 "timed as at", "# Delta = 0.01 (t in T)."]
        effects = "[]"
        curves = ["d", "theta_S", "M_0", "M_l", "R_x", "R_y", "energy", "stable"]
    outputs = _outputs(name, curves, [("R_x-d.png", "d", "R_x"), ("M_l-d.png", "d", "M_l")],
                       [0.0, 0.5 * duration, duration], dynamic)
    return name, _dimensionless(head, name, effects, dynamic, rows, outputs)


def _exp_T() -> float:
    """``T = sqrt(rho l^4 / B)`` of the experiments' strip, in s."""
    rho = EXP_RHO * 1e-3 / 1e-3  # g/mm = kg/m
    return math.sqrt(rho * (EXP_LENGTH * 1e-3) ** 4 / (EXP_B * 1e-9 * 1e3))


def exp(which: str, dynamic: bool) -> tuple[str, str]:
    """Exp. A (``d`` fixed at 100 mm, theta_0 raised to 90 deg at 10 deg/s) or Exp. B
    (theta_0 = 60 deg, d from 60 to 160 mm at 5 mm/s), dimensional, theta_l = 0."""
    name = f"exp_{which.lower()}" + ("" if dynamic else "_qs")
    if which == "A":
        rows: list[dict[str, object]] = [{"t": 0.0, "d": 100.0, "theta_0": 0.0,
                                          "theta_l": 0.0}, {"t": 9.0, "theta_0": 90.0}]
        what = ["# Exp. A: the distance is kept (d = 100 mm = l/2) and theta_0 raised by hand "
                "(here at", "# 10 deg/s) to the snap (type 1 at theta_0 = 71.1 deg, "
                "snaprs.validation.exp_a(0.5))."]
        x, shapes = "theta_0", [0.0, 4.5, 9.0]
    else:
        rows = [{"t": 0.0, "d": 60.0, "theta_0": 60.0, "theta_l": 0.0},
                {"t": 20.0, "d": 160.0}]
        what = ["# Exp. B: theta_0 = 60 deg is kept and the forks moved apart by hand (here at "
                "5 mm/s)", "# from d = 60 mm to the snap (type 1 at d = 0.6547 l = 130.9 mm, "
                "snaprs.validation.exp_b)."]
        x, shapes = "d", [0.0, 10.0, 20.0]
    T = _exp_T()
    head = [
        "# Exp. A/B of Cazzolli & Dal Corso (2019), Sect. 5.1, Fig. exp: a transparency film "
        "strip,",
        "# 200 mm x 12 mm x 0.1 mm, clamped by two forks; the right fork keeps theta_l = 0, "
        "so",
        "# theta_A = -theta_S = theta_0 / 2, and the buckled start p = 1 snaps type 1.",
        *what,
        "# Dimensional (mm, N, g, s, degrees). The paper gives no modulus or density: "
        "assumed a",
        "# polyester film, E = 4.5 GPa and 1.39 g/cm^3, so B = E b h^3 / 12 = 4.5 N mm^2, "
        "rho = 1.668e-3 g/mm",
        f"# and T = sqrt(rho l^4 / B) = {T:.4f} s.",
    ]
    if dynamic:
        head += ["# With inertia: the paper's Rayleigh coefficients of Sim. I/II (8.25e-3 / T, "
                 "6.06e-3 T) are", "# assumed for the film in air (converted to 1/s and s "
                 "with this T); no gravity (the strip's",
                 "# plane is horizontal in the device)."]
        effects = '["inertia", "damping"]'
        curves = ["d", "theta_0", "M_0", "M_l", "R_x", "kinetic"]
    else:
        head.append("# Quasi-static (effects = []): the exact elastica along the same path.")
        effects = "[]"
        curves = ["d", "theta_0", "M_0", "M_l", "R_x", "energy", "stable"]
    damping = (f"\n[damping]\nmass = {_num(RAYLEIGH_MASS / T)}   # 1/s (8.25e-3 / T)\n"
               f"stiffness = {_num(RAYLEIGH_STIFFNESS * T)}   # s (6.06e-3 T)\n\n"
               "[discretisation]\nelements = 100\n"
               f"sample_every = {_num(SAMPLE_EVERY * T)}   # s (0.02 T)\n") if dynamic else ""
    body = [
        *head,
        f'name = "{name}"',
        f"effects = {effects}",
        "",
        "[units]",
        'length = "mm"',
        'force = "N"',
        'mass = "g"',
        'time = "s"',
        'angle = "deg"',
        "",
        "[strip]",
        f"length = {_num(EXP_LENGTH)}",
        f"bending_stiffness = {_num(EXP_B)}   # N mm^2 (assumed E, see above)",
        f"mass_per_length = {_num(EXP_RHO)}   # g/mm (assumed density)",
        damping,
        "[ends]",
        'frame = "0l"',
        'start = "buckled"',
        "p = 1",
        _segments(rows),
        "",
        _outputs(name, curves, [(f"M_0-{x}.png", x, "M_0")], shapes, dynamic),
        "",
    ]
    return name, "\n".join(body)


def scenes() -> dict[str, str]:
    """Every shipped scene, file name -> text."""
    out = {}
    for d in (0.4, 0.8):
        for omega in (*OMEGAS, None):
            name, text = sim1(d, omega)
            out[name + ".toml"] = text
    for s in SIM2_THETA_S:
        for lengthen in (True, False):
            for delta in (*DELTAS, None):
                name, text = sim2(s, delta, lengthen)
                out[name + ".toml"] = text
    for which in ("A", "B"):
        for dynamic in (True, False):
            name, text = exp(which, dynamic)
            out[name + ".toml"] = text
    return out


def main() -> int:
    OUT.mkdir(exist_ok=True)
    for name, text in scenes().items():
        (OUT / name).write_text(text, encoding="utf-8")
    print(f"wrote {len(scenes())} scenes to {OUT}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
