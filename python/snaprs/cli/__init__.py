"""The ``snaprs`` command line (also ``python -m snaprs``).

One handler per subcommand; every subcommand accepts ``--json`` and then prints exactly one
JSON document on stdout (progress and warnings go to stderr). Exit codes: 0 success,
1 the computation failed (a :class:`snaprs.SnaprsError`), 2 usage error.

Start-up is kept fast: this module builds the parser from the standard library alone (one
small function per subcommand); the handler of the chosen subcommand, in its own module
``snaprs.cli._<command>``, is imported only once the arguments parse, and it imports numpy,
the native module and matplotlib as it needs them. So ``snaprs --help`` and a usage error
load none of them (``import snaprs`` is lazy too, PEP 562).
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    _Subparsers = argparse._SubParsersAction[argparse.ArgumentParser]

__all__ = ["main"]

DEFAULT_MODULI = (0.0, 0.5, 0.9, 0.99, 1.0 - 1e-6, 1.0 - 1e-12, 1.0, 1.5, 3.0)


def _parser() -> argparse.ArgumentParser:
    """The parser of every subcommand; each handler is named by its module, ``_<command>``."""
    p = argparse.ArgumentParser(
        prog="snaprs",
        description="Snapping of elastic strips with controlled ends (Cazzolli & Dal Corso 2019).",
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for add in (_add_special, _add_solve, _add_map, _add_follow, _add_curves, _add_surface,
                _add_energy, _add_run):
        add(sub)
    return p


def _add_special(sub: _Subparsers) -> None:
    """``snaprs special``: the elliptic functions at a few moduli."""
    p = sub.add_parser(
        "special",
        help="evaluate the elliptic functions (modulus k) at a few moduli",
        description=(
            "Evaluate K(k), E(k), F(phi,k), E(phi,k), sn, cn, dn, am and the Jacobi epsilon at "
            "a set of moduli k (paper convention: modulus, not scipy's m = k^2), including "
            "k -> 1 and k > 1, with identity residuals; optionally plot them."
        ),
    )
    p.add_argument("--table", action="store_true", help="print the table of values (default)")
    p.add_argument(
        "--k",
        type=float,
        nargs="+",
        default=list(DEFAULT_MODULI),
        metavar="K",
        help="moduli to tabulate (default: %(default)s)",
    )
    p.add_argument("--u", type=float, default=1.0, help="argument of the Jacobi functions")
    p.add_argument("--plot", metavar="PNG", help="write a figure of sn, cn, dn, am and F, E")
    p.add_argument("--json", action="store_true", help="print one JSON document")


def _add_solve(sub: _Subparsers) -> None:
    """``snaprs solve``: every equilibrium at one end condition."""
    p = sub.add_parser(
        "solve",
        help="every equilibrium for end conditions (d, theta_0, theta_l)",
        description=(
            "List every equilibrium of the strip with at most M_MAX inflection points for "
            "end distance d (units of l) and end rotations theta_0, theta_l (radians); "
            "energies in B/l, reactions in B/l^2, end moments in B/l."
        ),
    )
    p.add_argument("--d", type=float, required=True, help="end distance, 0 <= d <= 1")
    p.add_argument("--theta0", type=float, default=0.0, help="rotation at s = 0 (rad)")
    p.add_argument("--thetal", type=float, default=0.0, help="rotation at s = l (rad)")
    p.add_argument("--thetaA", type=float, default=None,
                   help="antisymmetric rotation (theta_0 + theta_l)/2; with --thetaS "
                        "replaces --theta0/--thetal")
    p.add_argument("--thetaS", type=float, default=None,
                   help="symmetric rotation (theta_l - theta_0)/2")
    p.add_argument("--m-max", type=int, default=2, help="largest number of inflections")
    p.add_argument("--stability", action="store_true",
                   help="judge each equilibrium stable/unstable/critical (det A scan, "
                        "Galerkin cross-check)")
    p.add_argument("--plot", metavar="PNG", help="draw the shapes")
    p.add_argument("--json", action="store_true", help="print one JSON document")


def _add_map(sub: _Subparsers) -> None:
    """``snaprs map``: the map of the stable states over a plane."""
    p = sub.add_parser(
        "map",
        help="map of the number of stable equilibria over a plane of end rotations",
        description=(
            "The stable equilibria at every point of a grid of end rotations at end distance "
            "d (paper Sect. 4, Figs. fig_map06inclined, fig_map06abs): regions I, II, III "
            "labelled with the inflection numbers of their stable states, and the grey lines "
            "where one of them changes (null end moment). Writes a PNG."
        ),
    )
    p.add_argument("--d", type=float, required=True, help="end distance, 0 <= d <= 1")
    p.add_argument("--plane", choices=["thetaA-thetaS", "theta0-thetal"],
                   default="thetaA-thetaS", help="axes of the map (default: %(default)s)")
    p.add_argument("--res", type=int, default=128,
                   help="points per axis (default: %(default)s)")
    p.add_argument("--extent", type=_angle, nargs=4, metavar=("A0", "A1", "B0", "B1"),
                   help="axis ranges in radians, 'pi' allowed (e.g. 0 pi 0 pi, the default "
                        "for thetaA-thetaS; -2pi 2pi -2pi 2pi for theta0-thetal)")
    p.add_argument("--m-max", type=int, default=2, help="largest number of inflections")
    p.add_argument("--coarse", type=int, default=16,
                   help="cell size of the adaptive scheme in points; 1 enumerates every "
                        "point (default: %(default)s)")
    p.add_argument("--threads", type=int, default=None, help="Rust threads (default: all)")
    p.add_argument("-o", "--output", default="map.png", metavar="PNG",
                   help="figure to write (default: %(default)s)")
    p.add_argument("--npz", metavar="NPZ", help="also write every array to a .npz")
    p.add_argument("--csv", metavar="CSV", help="also write one row per point to a .csv")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print one JSON document")


def _add_follow(sub: _Subparsers) -> None:
    """``snaprs follow``: a loading path and its events."""
    p = sub.add_parser(
        "follow",
        help="follow the strip along a loading path and print where it snaps",
        description=(
            "Follow a stable equilibrium quasi-statically along the straight path from "
            "(d, theta_A, theta_S) to (d', theta_A', theta_S') (paper Sect. 4.1) and print its "
            "events: snaps (located to --tol in tau by bisection and by the critical "
            "condition), pitchforks, grey lines crossed (m or p changes) and theta_S = pi. "
            "Each of --d, --thetaA, --thetaS is a value or a range FROM:TO; angles in radians, "
            "'pi' allowed (0.16pi, pi/2). The buckled start is brought from theta_A = "
            "theta_S = 0 to the path's start first."
        ),
    )
    p.add_argument("--d", type=_range(float), required=True, help="end distance (or D0:D1)")
    p.add_argument("--thetaA", type=_range(_angle), default=(0.0, 0.0),
                   help="antisymmetric rotation (theta_0 + theta_l)/2, or A0:A1")
    p.add_argument("--thetaS", type=_range(_angle), default=(0.0, 0.0),
                   help="symmetric rotation (theta_l - theta_0)/2, or S0:S1")
    p.add_argument("--start", choices=["buckled"], default="buckled",
                   help="the start: the buckled shape of curvature sign --p at s = 0")
    p.add_argument("--p", type=int, choices=[0, 1], default=0,
                   help="curvature sign of the buckled start at s = 0 (default: %(default)s)")
    p.add_argument("--branch", type=int, default=0,
                   help="branch followed at a pitchfork (default: %(default)s)")
    p.add_argument("--ds", type=float, default=1.0 / 64.0, help="largest step in tau")
    p.add_argument("--tol", type=float, default=1e-10,
                   help="width in tau to which a snap is located (default: %(default)s)")
    p.add_argument("--m-max", type=int, default=2, help="largest number of inflections")
    p.add_argument("--y", nargs="+", default=["M_0", "M_l"],
                   help="quantities drawn (M_0 M_l M_S M_A R_x R_y energy)")
    p.add_argument("-o", "--output", metavar="PNG", help="draw the response and the shapes")
    p.add_argument("--json", action="store_true", help="print one JSON document")


def _add_curves(sub: _Subparsers) -> None:
    """``snaprs curves``: the snap curves at one ``d``."""
    p = sub.add_parser(
        "curves",
        help="the snap curves (type 1 and 2) at a distance d, with red and yellow spots",
        description=(
            "Trace the snap curves at end distance d in the theta_A - theta_S plane (paper "
            "Sect. 4.1: type 1, orange; type 2, brown) by continuing the fold from a few "
            "seed rays, with the red (pitchfork) and yellow (unstable-symmetric) spots of "
            "Sect. 4.3. theta_A is continued from the origin; --wrap shifts it into "
            "[-pi, pi]."
        ),
    )
    p.add_argument("--d", type=float, required=True, help="end distance, 0 < d < 1")
    p.add_argument("--spacing", type=float, default=0.05,
                   help="target step of the trace, radians (default: %(default)s)")
    p.add_argument("--points", type=int, default=0,
                   help="points per curve, evenly spaced (default: as traced)")
    p.add_argument("--no-type2", action="store_true", help="trace type 1 only")
    p.add_argument("--wrap", action="store_true", help="draw theta_A shifted into [-pi, pi]")
    p.add_argument("--threads", type=int, default=None, help="Rust threads (default: all)")
    p.add_argument("-o", "--output", metavar="PNG", help="draw the curves")
    p.add_argument("--json", action="store_true", help="print one JSON document")


def _add_energy(sub: _Subparsers) -> None:
    """``snaprs energy``: the energy released at snap type 1."""
    p = sub.add_parser(
        "energy",
        help="the energy released at snap type 1 (Sect. 3.5, Fig. deltaenergysnap1)",
        description=(
            "The energy released at snap-back type 1 (paper Sect. 3.5): at theta_A = 0 for "
            "a range of d (the symmetric snap, followed along theta_S from the buckled "
            "start), its maximum over d (a 1-D optimisation), and with -o the figure "
            "deltaenergysnap1: Delta E and Delta E / E_0 along the type 1 snap curves of "
            "--d against |theta_A| / theta_A^{sb1,bif}, and against d at theta_A = 0. "
            "Energies in B/l."
        ),
    )
    p.add_argument("--d", type=float, nargs="+",
                   default=[0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9],
                   help="end distances of the table and the curves (default: %(default)s)")
    p.add_argument("--points", type=int, default=41,
                   help="critical points per snap curve in the figure (default: %(default)s)")
    p.add_argument("--grid", type=int, default=49,
                   help="end distances of the theta_A = 0 column of the figure, evenly in "
                        "[0.02, 0.98] (default: %(default)s)")
    p.add_argument("--no-max", action="store_true",
                   help="skip the optimisation of the largest release over d")
    p.add_argument("-o", "--output", metavar="PNG", help="draw Fig. deltaenergysnap1")
    p.add_argument("--json", action="store_true", help="print one JSON document")


def _add_surface(sub: _Subparsers) -> None:
    """``snaprs surface``: the universal snap surface of one type and its dataset."""
    p = sub.add_parser(
        "surface",
        help="the universal snap surface (type 1 or 2) over d, theta_A, theta_S",
        description=(
            "Build the snap surface of type 1 (orange) or 2 (brown) over d/l - theta_A - "
            "theta_S (paper Sect. 4.2, Fig. snap3d) from sections at many d, refined in d to "
            "--tol; draw it (one octant, and a top view) and write its critical conditions "
            "(d, theta_A, theta_S, m, p, energy before and after the snap, residual) as CSV: "
            "'snaprs surface --kind 1 --csv FILE' regenerates the packaged dataset "
            "(snaprs.data.snap_surface_type1()) byte for byte."
        ),
    )
    p.add_argument("--kind", type=int, choices=[1, 2], default=1,
                   help="snap type (default: %(default)s)")
    p.add_argument("--tol", type=float, default=1e-8,
                   help="target error in radians (default: %(default)s)")
    p.add_argument("--d", type=float, nargs="+", default=None, metavar="D",
                   help="the sections before refinement (default: 0.02 to 0.98 every 0.04)")
    p.add_argument("--max-rounds", type=int, default=8,
                   help="refinement rounds in d (default: %(default)s)")
    p.add_argument("--threads", type=int, default=None, help="Rust threads (default: all)")
    p.add_argument("-o", "--output", metavar="PNG",
                   help="draw the surface (3-D octant and top view)")
    p.add_argument("--csv", metavar="CSV", help="write the critical conditions")
    p.add_argument("--npz", metavar="NPZ", help="write the whole surface (SnapSurface.to_npz)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print one JSON document")


def _add_run(sub: _Subparsers) -> None:
    """``snaprs run``: scenes from TOML files."""
    p = sub.add_parser(
        "run",
        help="run scenes (TOML files): a strip, its ends moving in time, the effects named",
        description=(
            "Run scene files (paper Sect. 5.2): the strip, the end kinematics in time, the "
            "effects simulated (none: the exact quasi-static elastica, milliseconds; "
            "'inertia': the dynamic rod, with damping, extensibility, gravity, self_contact "
            "where named) and the outputs written (curves, events, shapes, energies, "
            "figures). The scene is validated first; a bad key, type, unit or path is one "
            "error naming the key and its line, and nothing is written. Ctrl-C stops a run "
            "(nothing written). Shipped scenes: scenes/ in the repository."
        ),
    )
    p.add_argument("scene", nargs="+", help="scene file(s) (TOML)")
    p.add_argument("-o", "--output", metavar="DIR",
                   help="output directory (default: the scene's outputs.dir; with several "
                        "scenes, DIR/<name> for each)")
    bar = p.add_mutually_exclusive_group()
    bar.add_argument("--no-progress", action="store_true", help="no progress bar")
    bar.add_argument("--progress", action="store_true",
                     help="the progress bar on stderr even when it is not a terminal (a log "
                          "file; default: only on a terminal)")
    p.add_argument("--json", action="store_true", help="print one JSON document")


def _range(parse: Callable[[str], float]) -> Callable[[str], tuple[float, float]]:
    """A value ``X`` (as ``X:X``) or a range ``FROM:TO``, each parsed by ``parse``."""

    def read(text: str) -> tuple[float, float]:
        a, sep, b = text.partition(":")
        lo = parse(a)
        return (lo, parse(b) if sep else lo)

    read.__name__ = getattr(parse, "__name__", "value")
    return read


def _angle(text: str) -> float:
    """An angle in radians: a number, or a multiple/fraction of pi ('pi', '-2pi', 'pi/2',
    '0.16pi', '3*pi/4'); the scenes' parser (standard library only)."""
    from snaprs.scenes.units import angle_value

    try:
        return angle_value(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an angle: {text!r}") from None


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command line; returns the exit code (0 ok, 1 computation failed, 2 usage)."""
    args = _parser().parse_args(argv)
    module = importlib.import_module(f"snaprs.cli._{args.command}")
    handler: Callable[[argparse.Namespace], int] = module.run
    from snaprs.errors import SnaprsError

    try:
        return handler(args)
    except SnaprsError as e:
        print(f"snaprs: error: {e}", file=sys.stderr)
        return 1
