"""``snaprs surface``: the universal snap surface of one type, its figure and dataset.

The handler; its arguments are defined in :mod:`snaprs.cli`.
"""

from __future__ import annotations

import argparse
import json
import sys

from snaprs.cli._common import jsonable

__all__ = ["run"]


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from snaprs.surface import snap_surface

    s = snap_surface(args.kind, d=args.d, tol=args.tol, threads=args.threads,
                     max_rounds=args.max_rounds, progress=False if args.no_progress else None)
    figure = None
    if args.output:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(11, 5))
        s.plot(fig.add_subplot(1, 2, 1, projection="3d"))
        s.plot(fig.add_subplot(1, 2, 2), view="top")
        fig.tight_layout()
        fig.savefig(args.output, dpi=130)
        figure = args.output
    if args.csv:
        s.to_csv(args.csv)
    if args.npz:
        s.to_npz(args.npz)
    finite = s.d_error[np.isfinite(s.d_error)]
    summary = {
        "command": "surface", "kind": s.kind, "tol": s.tol, "seconds": s.seconds,
        "sections": len(s.d), "points": len(s.points),
        "d_range": list(s.d_range),
        "largest_error_estimate": float(finite.max(initial=0.0)),
        "missing": [[d, why] for d, why in s.missing],
        "figure": figure, "csv": args.csv, "npz": args.npz,
    }
    if args.json:
        print(json.dumps(jsonable(summary), allow_nan=False))
        return 0
    print(f"snap surface type {s.kind}: {len(s.points)} critical conditions on {len(s.d)} "
          f"sections d = {s.d_range[0]:g} .. {s.d_range[1]:g} in {s.seconds:.1f} s "
          f"(largest error estimate in d {summary['largest_error_estimate']:.2g} rad)")
    for d, why in s.missing:
        print(f"  d = {d:g}: no section ({why})")
    for name in ("figure", "csv", "npz"):
        if summary[name]:
            print(f"{name} written to {summary[name]}", file=sys.stderr)
    return 0
