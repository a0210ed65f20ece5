"""The ``snaprs`` command line (also ``python -m snaprs``).

One handler per subcommand; every subcommand accepts ``--json`` and then prints exactly one
JSON document on stdout (progress and warnings go to stderr). Exit codes: 0 success,
1 the computation failed (a :class:`snaprs.SnaprsError`), 2 usage error.

Start-up is kept fast: numpy, the native module and matplotlib are imported inside the
handlers that need them, so ``snaprs --help`` loads none of them.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["main"]

DEFAULT_MODULI = (0.0, 0.5, 0.9, 0.99, 1.0 - 1e-6, 1.0 - 1e-12, 1.0, 1.5, 3.0)


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="snaprs",
        description="Snapping of elastic strips with controlled ends (Cazzolli & Dal Corso 2019).",
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    sp = sub.add_parser(
        "special",
        help="evaluate the elliptic functions (modulus k) at a few moduli",
        description=(
            "Evaluate K(k), E(k), F(phi,k), E(phi,k), sn, cn, dn, am and the Jacobi epsilon at "
            "a set of moduli k (paper convention: modulus, not scipy's m = k^2), including "
            "k -> 1 and k > 1, with identity residuals; optionally plot them."
        ),
    )
    sp.add_argument("--table", action="store_true", help="print the table of values (default)")
    sp.add_argument(
        "--k",
        type=float,
        nargs="+",
        default=list(DEFAULT_MODULI),
        metavar="K",
        help="moduli to tabulate (default: %(default)s)",
    )
    sp.add_argument("--u", type=float, default=1.0, help="argument of the Jacobi functions")
    sp.add_argument("--plot", metavar="PNG", help="write a figure of sn, cn, dn, am and F, E")
    sp.add_argument("--json", action="store_true", help="print one JSON document")
    sp.set_defaults(handler=_cmd_special)

    so = sub.add_parser(
        "solve",
        help="every equilibrium for end conditions (d, theta_0, theta_l)",
        description=(
            "List every equilibrium of the strip with at most M_MAX inflection points for "
            "end distance d (units of l) and end rotations theta_0, theta_l (radians); "
            "energies in B/l, reactions in B/l^2, end moments in B/l."
        ),
    )
    so.add_argument("--d", type=float, required=True, help="end distance, 0 <= d <= 1")
    so.add_argument("--theta0", type=float, default=0.0, help="rotation at s = 0 (rad)")
    so.add_argument("--thetal", type=float, default=0.0, help="rotation at s = l (rad)")
    so.add_argument("--thetaA", type=float, default=None,
                    help="antisymmetric rotation (theta_0 + theta_l)/2; with --thetaS "
                         "replaces --theta0/--thetal")
    so.add_argument("--thetaS", type=float, default=None,
                    help="symmetric rotation (theta_l - theta_0)/2")
    so.add_argument("--m-max", type=int, default=2, help="largest number of inflections")
    so.add_argument("--stability", action="store_true",
                    help="judge each equilibrium stable/unstable/critical (det A scan, "
                         "Galerkin cross-check)")
    so.add_argument("--plot", metavar="PNG", help="draw the shapes")
    so.add_argument("--json", action="store_true", help="print one JSON document")
    so.set_defaults(handler=_cmd_solve)

    mp = sub.add_parser(
        "map",
        help="map of the number of stable equilibria over a plane of end rotations",
        description=(
            "The stable equilibria at every point of a grid of end rotations at end distance "
            "d (paper Sect. 4, Figs. fig_map06inclined, fig_map06abs): regions I, II, III "
            "labelled with the inflection numbers of their stable states, and the grey lines "
            "where one of them changes (null end moment). Writes a PNG."
        ),
    )
    mp.add_argument("--d", type=float, required=True, help="end distance, 0 <= d <= 1")
    mp.add_argument("--plane", choices=["thetaA-thetaS", "theta0-thetal"],
                    default="thetaA-thetaS", help="axes of the map (default: %(default)s)")
    mp.add_argument("--res", type=int, default=128,
                    help="points per axis (default: %(default)s)")
    mp.add_argument("--extent", type=_angle, nargs=4, metavar=("A0", "A1", "B0", "B1"),
                    help="axis ranges in radians, 'pi' allowed (e.g. 0 pi 0 pi, the default "
                         "for thetaA-thetaS; -2pi 2pi -2pi 2pi for theta0-thetal)")
    mp.add_argument("--m-max", type=int, default=2, help="largest number of inflections")
    mp.add_argument("--coarse", type=int, default=16,
                    help="cell size of the adaptive scheme in points; 1 enumerates every "
                         "point (default: %(default)s)")
    mp.add_argument("--threads", type=int, default=None, help="Rust threads (default: all)")
    mp.add_argument("-o", "--output", default="map.png", metavar="PNG",
                    help="figure to write (default: %(default)s)")
    mp.add_argument("--npz", metavar="NPZ", help="also write every array to a .npz")
    mp.add_argument("--csv", metavar="CSV", help="also write one row per point to a .csv")
    mp.add_argument("--no-progress", action="store_true", help="no progress bar")
    mp.add_argument("--json", action="store_true", help="print one JSON document")
    mp.set_defaults(handler=_cmd_map)

    fp = sub.add_parser(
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
    fp.add_argument("--d", type=_range(float), required=True, help="end distance (or D0:D1)")
    fp.add_argument("--thetaA", type=_range(_angle), default=(0.0, 0.0),
                    help="antisymmetric rotation (theta_0 + theta_l)/2, or A0:A1")
    fp.add_argument("--thetaS", type=_range(_angle), default=(0.0, 0.0),
                    help="symmetric rotation (theta_l - theta_0)/2, or S0:S1")
    fp.add_argument("--start", choices=["buckled"], default="buckled",
                    help="the start: the buckled shape of curvature sign --p at s = 0")
    fp.add_argument("--p", type=int, choices=[0, 1], default=0,
                    help="curvature sign of the buckled start at s = 0 (default: %(default)s)")
    fp.add_argument("--branch", type=int, default=0,
                    help="branch followed at a pitchfork (default: %(default)s)")
    fp.add_argument("--ds", type=float, default=1.0 / 64.0, help="largest step in tau")
    fp.add_argument("--tol", type=float, default=1e-10,
                    help="width in tau to which a snap is located (default: %(default)s)")
    fp.add_argument("--m-max", type=int, default=2, help="largest number of inflections")
    fp.add_argument("--y", nargs="+", default=["M_0", "M_l"],
                    help="quantities drawn (M_0 M_l M_S M_A R_x R_y energy)")
    fp.add_argument("-o", "--output", metavar="PNG", help="draw the response and the shapes")
    fp.add_argument("--json", action="store_true", help="print one JSON document")
    fp.set_defaults(handler=_cmd_follow)

    cp = sub.add_parser(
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
    cp.add_argument("--d", type=float, required=True, help="end distance, 0 < d < 1")
    cp.add_argument("--spacing", type=float, default=0.05,
                    help="target step of the trace, radians (default: %(default)s)")
    cp.add_argument("--points", type=int, default=0,
                    help="points per curve, evenly spaced (default: as traced)")
    cp.add_argument("--no-type2", action="store_true", help="trace type 1 only")
    cp.add_argument("--wrap", action="store_true", help="draw theta_A shifted into [-pi, pi]")
    cp.add_argument("--threads", type=int, default=None, help="Rust threads (default: all)")
    cp.add_argument("-o", "--output", metavar="PNG", help="draw the curves")
    cp.add_argument("--json", action="store_true", help="print one JSON document")
    cp.set_defaults(handler=_cmd_curves)
    return p


def _cmd_curves(args: argparse.Namespace) -> int:
    from snaprs.curves import snap_curves

    t = time.perf_counter()
    c = snap_curves(args.d, spacing=args.spacing, points=args.points, threads=args.threads,
                    type2=not args.no_type2)
    seconds = time.perf_counter() - t
    figure = None
    if args.output:
        ax = c.plot(wrap=args.wrap)
        ax.get_figure(root=True).savefig(args.output, dpi=130)  # type: ignore[union-attr]
        figure = args.output
    spots = [{"colour": name, "type": s.type, "p": s.p, "theta_A": s.theta_A,
              "theta_S": s.theta_S, "state": _state(s.state)}
             for name in ("red", "yellow") for s in getattr(c, name)]
    if args.json:
        doc = {"command": "curves", "d": c.d, "seconds": seconds, "figure": figure,
               "curves": [{"type": x.type, "p": x.p, "theta_A": x.theta_A.tolist(),
                           "theta_S": x.theta_S.tolist(), "M_0": x.M_0.tolist(),
                           "M_l": x.M_l.tolist(), "energy": x.energy.tolist(),
                           "m": x.m.tolist()} for x in c.curves],
               "spots": spots, "missing": [list(x) for x in c.missing]}
        print(json.dumps(_jsonable(doc), allow_nan=False))
        return 0
    print(f"snap curves at d = {c.d:g}: {len(c.curves)} curves in {seconds:.2f} s")
    for t, p in c.missing:
        print(f"  type {t}, p = {p}: not traced (no seed ray gave a resolvable critical state)")
    for x in c.curves:
        print(f"  type {x.type}, p = {x.p}: {len(x.theta_A)} points, theta_A in "
              f"[{x.theta_A.min():.6f}, {x.theta_A.max():.6f}], theta_S in "
              f"[{x.theta_S.min():.6f}, {x.theta_S.max():.6f}]")
    for r in spots:
        st = r["state"]
        print(f"  {r['colour']:<6} spot, type {r['type']}, p = {r['p']}: theta_A = "
              f"{r['theta_A']:.9f}, theta_S = {r['theta_S']:.9f}  (m = {st['m']}, M_0 = "
              f"{st['M_0']:.3g}, M_l = {st['M_l']:.3g})")
    if figure:
        print(f"figure written to {figure}", file=sys.stderr)
    return 0


def _range(parse: Callable[[str], float]) -> Callable[[str], tuple[float, float]]:
    """A value ``X`` (as ``X:X``) or a range ``FROM:TO``, each parsed by ``parse``."""

    def read(text: str) -> tuple[float, float]:
        a, sep, b = text.partition(":")
        lo = parse(a)
        return (lo, parse(b) if sep else lo)

    read.__name__ = getattr(parse, "__name__", "value")
    return read


def _state(e: Any) -> dict[str, Any] | None:
    """An equilibrium as a JSON object."""
    if e is None:
        return None
    return {"family": e.family, "m": e.m, "p": e.p, "beta": e.beta, "eta": e.eta, "xi": e.xi,
            "energy": e.energy, "M_0": e.M_0, "M_l": e.M_l, "R_x": e.R_x, "R_y": e.R_y,
            "d": e.d, "theta_0": e.theta_0, "theta_l": e.theta_l}


def _event_row(e: Any) -> dict[str, Any]:
    row = {"kind": e.kind, "tau": e.tau, "d": e.d, "theta_0": e.theta_0, "theta_l": e.theta_l,
           "theta_A": e.theta_A, "theta_S": e.theta_S, "before": _state(e.before),
           "after": _state(e.after), "branches": [_state(x) for x in e.branches]}
    for k in ("tau_upper", "tau_critical", "snap_type", "energy_release"):
        if getattr(e, k, None) is not None:
            row[k] = getattr(e, k)
    for k in ("critical", "landing"):
        if getattr(e, k, None) is not None:
            row[k] = _state(getattr(e, k))
    return row


def _cmd_follow(args: argparse.Namespace) -> int:
    from snaprs.paths import Path, follow

    (d0, d1), (a0, a1), (s0, s1) = args.d, args.thetaA, args.thetaS
    path = Path.AS([(d0, a0, s0), (d1, a1, s1)])
    t = time.perf_counter()
    b = follow(path, args.start, p=args.p, ds=args.ds, tol=args.tol, m_max=args.m_max,
               branch=args.branch)
    seconds = time.perf_counter() - t
    figure = None
    if args.output:
        from snaprs.plotting import save_branch

        figure = save_branch(b, args.output, y=args.y)
    rows = [_event_row(e) for e in b.events]
    if args.json:
        doc = {"command": "follow", "path": path.vertices, "start": args.start, "p": args.p,
               "end": b.end, "steps": len(b.tau), "seconds": seconds, "events": rows,
               "final": _state(b.states[-1]), "figure": figure}
        print(json.dumps(_jsonable(doc), allow_nan=False))
        return 0
    print(f"followed the buckled shape p = {args.p} from (d, theta_A, theta_S) = "
          f"({d0:g}, {a0:.6g}, {s0:.6g}) to ({d1:g}, {a1:.6g}, {s1:.6g}): {len(b.tau)} steps "
          f"in {seconds * 1e3:.1f} ms, {b.end}")
    for r in rows:
        before, after = r["before"], r["after"]
        change = ""
        if before and after:
            change = f"  (m, p) {before['m']},{before['p']} -> {after['m']},{after['p']}"
        extra = ""
        if r["kind"] == "snap":
            if "tau_critical" in r:
                extra += f"  direct solve tau = {r['tau_critical']:.12f}"
            if "snap_type" in r:
                extra += f"  type {r['snap_type']}"
            if "energy_release" in r:
                extra += f"  energy released {r['energy_release']:.6g} B/l"
            if "landing" in r:
                la = r["landing"]
                change = f"  (m, p) {before['m']},{before['p']} -> {la['m']},{la['p']} (landing)"
        if r["kind"] == "bifurcation":
            extra += f"  {len(r['branches'])} stable branches, followed {args.branch}"
        print(f"  {r['kind']:<12} tau = {r['tau']:.12f}  d = {r['d']:.6g}  theta_A = "
              f"{r['theta_A']:.10f}  theta_S = {r['theta_S']:.10f}{change}{extra}")
    if not rows:
        print("  no events")
    if figure:
        print(f"figure written to {figure}", file=sys.stderr)
    return 0


def _angle(text: str) -> float:
    """An angle in radians: a number, or a multiple/fraction of pi ('pi', '-2pi', 'pi/2',
    '0.16pi', '3*pi/4')."""
    t = text.strip().replace(" ", "").replace("*", "")
    try:
        if "pi" not in t:
            return float(t)
        num, _, den = t.partition("pi")
        den = den.lstrip("/")
        coef = {"": 1.0, "-": -1.0, "+": 1.0}.get(num)
        value = (coef if coef is not None else float(num)) * math.pi
        return value / float(den) if den else value
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an angle: {text!r}") from None


def _cmd_map(args: argparse.Namespace) -> int:
    from snaprs.maps import stable_map

    m = stable_map(args.d, plane=args.plane, extent=args.extent, shape=(args.res, args.res),
                   m_max=args.m_max, threads=args.threads, coarse=args.coarse,
                   progress=False if (args.no_progress or args.json) else None)
    from snaprs.plotting import save_stable_map

    figure = save_stable_map(m, args.output) if args.output else None
    if args.npz:
        m.to_npz(args.npz)
    if args.csv:
        m.to_csv(args.csv)
    if args.json:
        doc = {"command": "map", **m.to_dict(), "figure": figure, "npz": args.npz,
               "csv": args.csv}
        print(json.dumps(_jsonable(doc), allow_nan=False))
        return 0
    counts = {int(c): int((m.count == c).sum()) for c in sorted(set(m.count.ravel().tolist()))}
    print(f"stable equilibria at d = {m.d:g} on a {args.res} x {args.res} grid of the "
          f"{m.plane} plane in {m.seconds:.2f} s")
    print("points per number of stable states: "
          + ", ".join(f"{c}: {n}" for c, n in counts.items()))
    print("regions: " + ", ".join(f"{k} ({v} points)" for k, v in m.regions().items()))
    if figure:
        print(f"figure written to {figure}", file=sys.stderr)
    return 0


def _cmd_solve(args: argparse.Namespace) -> int:
    from snaprs.equilibria import equilibria

    if args.thetaA is not None or args.thetaS is not None:
        ta = args.thetaA if args.thetaA is not None else 0.0
        ts = args.thetaS if args.thetaS is not None else 0.0
        args.theta0, args.thetal = ta - ts, ta + ts
    eqs = equilibria(args.d, args.theta0, args.thetal, m_max=args.m_max)
    rows: list[dict[str, Any]] = [
        {
            "family": e.family,
            "m": e.m,
            "p": e.p,
            "beta": e.beta,
            "eta": e.eta,
            "xi": e.xi,
            "k_complement": e.k_complement,
            "gamma_l": e.gamma_l,
            "energy": e.energy,
            "R_x": e.R_x,
            "R_y": e.R_y,
            "M_0": e.M_0,
            "M_l": e.M_l,
            "continuum": e.continuum,
        }
        for e in eqs
    ]
    if args.stability:
        for r, e in zip(rows, eqs, strict=True):
            st = e.stability()
            r.update({"verdict": st.verdict, "stable": st.stable, "zeta_roots": st.zeta_roots,
                      "n_unstable": st.n_unstable, "min_eigenvalue": st.min_eigenvalue})
    figure = None
    if args.plot:
        from snaprs.plotting import plot_shapes

        figure = plot_shapes(eqs, args.plot)
    if args.json:
        doc = {
            "command": "solve",
            "d": args.d,
            "theta_0": args.theta0,
            "theta_l": args.thetal,
            "equilibria": rows,
            "figure": figure,
        }
        print(json.dumps(_jsonable(doc), allow_nan=False))
        return 0
    print(f"{len(rows)} equilibria for d = {args.d:g}, theta_0 = {args.theta0:g}, "
          f"theta_l = {args.thetal:g} (m <= {args.m_max})")
    cols = ["family", "m", "p", "beta", "eta", "xi", "gamma_l", "energy", "R_x", "R_y",
            "M_0", "M_l"] + (["verdict", "n_unstable"] if args.stability else [])
    print("  ".join(f"{c:>18}" for c in cols))
    for r in rows:
        print("  ".join(f"{_fmt(r[c]):>18}" for c in cols))
    if any(r["continuum"] for r in rows):
        print("note: at d = 0 with theta_0 = theta_l the closed figure-eight can be clamped at "
              "any of its points; one representative (clamped at its largest curvature) is "
              "listed per (m, p)")
    if figure:
        print(f"figure written to {figure}", file=sys.stderr)
    return 0


def _special_rows(moduli: Sequence[float], u: float) -> list[dict[str, Any]]:
    from snaprs import special as sp
    from snaprs.errors import DomainError

    rows: list[dict[str, Any]] = []
    for k in moduli:
        if not math.isfinite(k):
            raise DomainError(f"--k: modulus k={k} must be finite")
        row: dict[str, Any] = {"k": k}
        if abs(k) <= 1.0:
            row["K"] = sp.ellipk(k=k)
            row["E"] = sp.ellipe(k=k)
            phi = math.pi / 3
        else:
            row["K"] = row["E"] = None
            phi = 0.5 * math.asin(1.0 / abs(k))
        row["phi"] = phi
        row["F(phi)"] = sp.ellipf(phi, k=k)
        row["E(phi)"] = sp.ellipeinc(phi, k=k)
        sn, cn, dn, am = sp.ellipj(u, k=k)
        row.update({"u": u, "sn": sn, "cn": cn, "dn": dn, "am": am})
        row["eps"] = sp.jacobi_epsilon(u, k=k)
        # identities: sn^2 + cn^2 = 1, dn^2 + k^2 sn^2 = 1
        row["res_sn_cn"] = sn * sn + cn * cn - 1.0
        row["res_dn_sn"] = dn * dn + k * k * sn * sn - 1.0
        rows.append(row)
    return rows


def _fmt(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.16g}"
    return str(v)


def _cmd_special(args: argparse.Namespace) -> int:
    rows = _special_rows(args.k, args.u)
    figure = None
    if args.plot:
        from snaprs.plotting import plot_special

        figure = plot_special(args.plot)
    if args.json:
        doc = {"command": "special", "rows": rows, "figure": figure}
        print(json.dumps(_jsonable(doc), allow_nan=False))
        return 0
    cols = ["k", "K", "E", "F(phi)", "E(phi)", "sn", "cn", "dn", "am", "eps", "res_sn_cn"]
    print(
        f"Elliptic functions, modulus k (u = {args.u:g}; phi = pi/3, or arcsin(1/k)/2 for k > 1)"
    )
    print("  ".join(f"{c:>22}" for c in cols))
    for r in rows:
        print("  ".join(f"{_fmt(r[c]):>22}" for c in cols))
    if figure:
        print(f"figure written to {figure}", file=sys.stderr)
    return 0


def _jsonable(v: Any) -> Any:
    """Strict JSON: non-finite floats become the strings "inf", "-inf", "nan"."""
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)
    if isinstance(v, dict):
        return {k: _jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_jsonable(x) for x in v]
    return v


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command line; returns the exit code (0 ok, 1 computation failed, 2 usage)."""
    args = _parser().parse_args(argv)
    handler: Callable[[argparse.Namespace], int] = args.handler
    from snaprs.errors import SnaprsError

    try:
        return handler(args)
    except SnaprsError as e:
        print(f"snaprs: error: {e}", file=sys.stderr)
        return 1
