"""``snaprs map``: the map of the stable states over a plane of end rotations.

The handler; its arguments are defined in :mod:`snaprs.cli`.
"""

from __future__ import annotations

import argparse
import json
import sys

from snaprs.cli._common import jsonable

__all__ = ["run"]


def run(args: argparse.Namespace) -> int:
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
        print(json.dumps(jsonable(doc), allow_nan=False))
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
