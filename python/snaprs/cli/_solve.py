"""``snaprs solve``: every equilibrium at one end condition, optionally judged.

The handler; its arguments are defined in :mod:`snaprs.cli`.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from snaprs.cli._common import fmt, jsonable

__all__ = ["run"]


def run(args: argparse.Namespace) -> int:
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
        print(json.dumps(jsonable(doc), allow_nan=False))
        return 0
    print(f"{len(rows)} equilibria for d = {args.d:g}, theta_0 = {args.theta0:g}, "
          f"theta_l = {args.thetal:g} (m <= {args.m_max})")
    cols = ["family", "m", "p", "beta", "eta", "xi", "gamma_l", "energy", "R_x", "R_y",
            "M_0", "M_l"] + (["verdict", "n_unstable"] if args.stability else [])
    print("  ".join(f"{c:>18}" for c in cols))
    for r in rows:
        print("  ".join(f"{fmt(r[c]):>18}" for c in cols))
    if any(r["continuum"] for r in rows):
        print("note: at d = 0 with theta_0 = theta_l the closed figure-eight can be clamped at "
              "any of its points; one representative (clamped at its largest curvature) is "
              "listed per (m, p)")
    if figure:
        print(f"figure written to {figure}", file=sys.stderr)
    return 0
