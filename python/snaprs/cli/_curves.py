"""``snaprs curves``: the snap curves at one d, with their red and yellow spots.

The handler; its arguments are defined in :mod:`snaprs.cli`.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from snaprs.cli._common import jsonable, state

__all__ = ["run"]


def run(args: argparse.Namespace) -> int:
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
              "theta_S": s.theta_S, "state": state(s.state)}
             for name in ("red", "yellow") for s in getattr(c, name)]
    if args.json:
        doc = {"command": "curves", "d": c.d, "seconds": seconds, "figure": figure,
               "curves": [{"type": x.type, "p": x.p, "theta_A": x.theta_A.tolist(),
                           "theta_S": x.theta_S.tolist(), "M_0": x.M_0.tolist(),
                           "M_l": x.M_l.tolist(), "energy": x.energy.tolist(),
                           "m": x.m.tolist()} for x in c.curves],
               "spots": spots, "missing": [list(x) for x in c.missing]}
        print(json.dumps(jsonable(doc), allow_nan=False))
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
