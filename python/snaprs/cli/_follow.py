"""``snaprs follow``: a stable state followed along a straight loading path, and its events.

The handler; its arguments are defined in :mod:`snaprs.cli`.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

from snaprs.cli._common import jsonable, state

__all__ = ["run"]


def _event_row(e: Any) -> dict[str, Any]:
    row = {"kind": e.kind, "tau": e.tau, "d": e.d, "theta_0": e.theta_0, "theta_l": e.theta_l,
           "theta_A": e.theta_A, "theta_S": e.theta_S, "before": state(e.before),
           "after": state(e.after), "branches": [state(x) for x in e.branches]}
    for k in ("tau_upper", "tau_critical", "snap_type", "energy_release"):
        if getattr(e, k, None) is not None:
            row[k] = getattr(e, k)
    for k in ("critical", "landing"):
        if getattr(e, k, None) is not None:
            row[k] = state(getattr(e, k))
    return row


def run(args: argparse.Namespace) -> int:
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
               "final": state(b.states[-1]), "figure": figure}
        print(json.dumps(jsonable(doc), allow_nan=False))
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
