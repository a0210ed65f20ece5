"""``snaprs energy``: the energy released at snap type 1 (paper Sect. 3.5).

The handler; its arguments are defined in :mod:`snaprs.cli`.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from snaprs.cli._common import jsonable

__all__ = ["run"]


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from snaprs.energy import energy_release, max_symmetric_release, symmetric_release

    t = time.perf_counter()
    rows = []
    for d in args.d:
        s = symmetric_release(d)
        rows.append({"d": d, "theta_S": s.theta_S, "E_0": s.E_0, "E_1": s.E_1,
                     "delta_E": s.delta_E, "relative": s.relative})
    best: dict[str, float] | None = None
    if not args.no_max:
        b = max_symmetric_release()
        best = {"d": b.d, "delta_E": b.delta_E, "relative": b.relative, "theta_S": b.theta_S}
    figure = None
    if args.output:
        from snaprs.plot_statics import plot_energy

        curves = [energy_release(d, points=args.points) for d in args.d]
        grid = np.linspace(0.02, 0.98, max(2, args.grid))
        sym = [symmetric_release(float(x)) for x in grid]
        fig = plot_energy(curves, grid, np.array([s.delta_E for s in sym]),
                          np.array([s.relative for s in sym]),
                          best=None if best is None else (best["d"], best["delta_E"]))
        fig.savefig(args.output, dpi=130)
        figure = args.output
    seconds = time.perf_counter() - t
    if args.json:
        doc = {"command": "energy", "seconds": seconds, "figure": figure,
               "symmetric": rows, "maximum": best}
        print(json.dumps(jsonable(doc), allow_nan=False))
        return 0
    print(f"energy released at snap type 1, theta_A = 0 ({seconds:.2f} s; B/l)")
    print(f"  {'d/l':>6} {'|theta_S|':>12} {'E_0':>12} {'E_1':>12} {'Delta E':>12} "
          f"{'Delta E/E_0':>12}")
    for r in rows:
        print(f"  {r['d']:6.3f} {abs(r['theta_S']):12.8f} {r['E_0']:12.6f} {r['E_1']:12.6f} "
              f"{r['delta_E']:12.6f} {r['relative']:12.8f}")
    if best is not None:
        print(f"  largest Delta E = {best['delta_E']:.6f} B/l at d = {best['d']:.6f} l "
              f"(Delta E / E_0 = {best['relative']:.6f})")
    if figure:
        print(f"figure written to {figure}", file=sys.stderr)
    return 0
