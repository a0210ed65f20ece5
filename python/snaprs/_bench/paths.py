"""``paths``: following a path through a snap, and tracing the snap curves."""

from __future__ import annotations

import math
import statistics
import time
from typing import Any

import numpy as np

from snaprs._bench.common import cpu_best, machine, shipped_scenes

__all__ = ["bench_paths", "print_paths"]


def bench_paths(repeat: int = 5, curves_d: float = 0.5, curve_points: int = 500,
                threads: int = 2, quick: bool = False) -> dict[str, Any]:
    """Loading paths and snap curves (issue 6).

    ``rows``: the time to follow a path with one snap (d = 0.5: theta_A 0 -> 0.1, then
    theta_S 0 -> 1.3 from the p = 0 buckled shape; the fold at theta_S ~ 1.2903467), through
    the snap and its landing to the path's end, and the error of the snap's location
    (bisection against the direct solve of the critical condition) as the largest step
    ``ds`` and the bisection tolerance ``tol`` change.

    ``curves``: the time to trace both snap curves of both ``p`` at ``curves_d`` with
    ``curve_points`` points each on ``threads`` threads, as the trace's ``spacing``
    changes, and the largest distance of the points of each trace from the finest one's
    curves (radians). ``quick``: fewer cases (the smoke test)."""
    from snaprs.curves import snap_curves
    from snaprs.paths import Path, buckled_start, follow

    path = Path.AS([(0.5, 0.0, 0.0), (0.5, 0.1, 0.0), (0.5, 0.1, 1.3)])
    # the p = 0 buckled shape (m = 2) at the path's start, the state follow(path, "buckled",
    # p=0) starts from, found once so that the timings are of the following alone
    start = buckled_start(0.5, 0)
    rows = []
    cases = [(1 / 64, 1e-10)] if quick else [
        (ds, tol) for ds in (1 / 16, 1 / 64, 1 / 256) for tol in (1e-6, 1e-8, 1e-10)]
    for ds, tol in cases:
        times = []
        b = None
        for _ in range(repeat):
            t = time.perf_counter()
            b = follow(path, start, ds=ds, tol=tol)
            times.append(time.perf_counter() - t)
        assert b is not None
        ev = next(e for e in b.events if e.kind == "snap")
        err = abs(ev.tau - ev.tau_critical) if ev.tau_critical is not None else math.nan
        rows.append({"ds": ds, "tol": tol, "ms": 1e3 * statistics.median(times),
                     "steps": len(b.tau), "tau_error": err,
                     "energy_release": ev.energy_release})
    spacings = [0.05] if quick else [0.2, 0.1, 0.05, 0.025]
    traces = []
    for spacing in spacings + ([] if quick else [0.0125]):
        times = []
        c = None
        for _ in range(1 if quick else max(1, repeat // 2)):
            t = time.perf_counter()
            c = snap_curves(curves_d, spacing=spacing, points=curve_points, threads=threads)
            times.append(time.perf_counter() - t)
        assert c is not None
        traces.append((spacing, statistics.median(times), c))
    ref = traces[-1][2]
    curves = []
    for spacing, secs, c in traces[: len(spacings)]:
        worst = 0.0
        for x in c.curves:
            pts = np.stack([x.theta_A, x.theta_S], axis=1)
            best = np.full(len(pts), np.inf)
            for y in ref.of(type=x.type, p=x.p):
                q = np.stack([y.theta_A, y.theta_S], axis=1)
                dist = np.sqrt(((pts[:, None, :] - q[None, :, :]) ** 2).sum(axis=2)).min(axis=1)
                best = np.minimum(best, dist)
            worst = max(worst, float(best.max()))
        curves.append({"spacing": spacing, "seconds": secs, "curves": len(c.curves),
                       "points": sum(len(x.theta_A) for x in c.curves),
                       "max_distance": worst if len(traces) > len(spacings) else math.nan})
    return {"rows": rows, "curves": curves, "curves_d": curves_d, "threads": threads,
            "curve_points": curve_points,
            "follow_steps": follow_steps(*((1, FOLLOW_SCENES[:1]) if quick else (3,)))}


# the shipped quasi-static scenes whose follow is slowest (issue 14's target: 50 ms)
FOLLOW_SCENES = ("sim1_d0.8_qs", "sim2_thetaS_pi4_lengthening_qs", "sim1_d0.4_qs")


def follow_steps(repeat: int = 3,
                 names: tuple[str, ...] = FOLLOW_SCENES) -> list[dict[str, Any]]:
    """The cost of one ``follow`` step (issue 15): the CPU time of the quasi-static engine's
    ``follow`` of shipped scenes (``names``, no outputs), best of ``repeat``, over its
    accepted steps (milliseconds)."""
    from pathlib import Path as FsPath

    from snaprs.scenes import load
    from snaprs.scenes.quasistatic import quasi_static

    root = shipped_scenes()
    out = []
    for name in names:
        f = FsPath(root or ".") / f"{name}.toml"
        if root is None or not f.exists():  # neither the source tree nor the cwd has it
            continue
        scene = load(f)
        qs = quasi_static(scene)
        cpu = cpu_best(quasi_static, scene, repeat=repeat)
        steps = len(qs.branch.tau)
        out.append({"scene": name, "follow_ms": 1e3 * cpu, "steps": steps,
                    "events": len(qs.events), "ms_per_step": 1e3 * cpu / steps})
    return out


def print_paths(r: dict[str, Any]) -> None:
    print(f"snaprs.follow, d = 0.5, theta_A 0 -> 0.1, theta_S 0 -> 1.3 (one snap, its "
          f"landing, to the end); {machine()}")
    print(f"{'ds':>8} {'tol':>8} {'ms':>8} {'steps':>6} {'|tau bisection - direct|':>26}"
          f" {'energy released':>16}")
    for w in r["rows"]:
        print(f"{w['ds']:>8.4f} {w['tol']:>8.0e} {w['ms']:>8.2f} {w['steps']:>6} "
              f"{w['tau_error']:>26.2e} {w['energy_release']:>16.10f}")
    print(f"snaprs.snap_curves, d = {r['curves_d']}, both types and p, "
          f"{r['curve_points']} points a curve, {r['threads']} threads; max distance "
          "from the finest trace (spacing 0.0125), radians")
    print(f"{'spacing':>8} {'s':>8} {'curves':>7} {'points':>7} {'max distance':>13}")
    for w in r["curves"]:
        print(f"{w['spacing']:>8.4f} {w['seconds']:>8.3f} {w['curves']:>7} "
              f"{w['points']:>7} {w['max_distance']:>13.2e}")
    print("one follow step: the quasi-static engine's follow of a shipped scene, CPU time")
    print(f"{'scene':<34} {'follow ms':>10} {'steps':>6} {'events':>7} {'ms/step':>8}")
    for w in r.get("follow_steps", []):
        print(f"{w['scene']:<34} {w['follow_ms']:>10.1f} {w['steps']:>6} {w['events']:>7} "
              f"{w['ms_per_step']:>8.3f}")
