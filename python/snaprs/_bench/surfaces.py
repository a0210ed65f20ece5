"""``surfaces``: the type 1 snap surface (issue 13) - what accuracy costs in time, and one
evaluation."""

from __future__ import annotations

import time
import timeit
from typing import Any

import numpy as np

__all__ = ["bench_surfaces", "print_surfaces"]


def bench_surfaces(tols: tuple[float, ...] = (1e-4, 1e-6, 1e-8),
                   threads: tuple[int, ...] = (1, 2), landing: bool = True,
                   d: tuple[float, ...] | None = None) -> dict[str, Any]:
    """The type 1 surface (its dataset) at each ``tol`` on each thread count: wall time,
    sections, points, points a second, and the accuracy: the largest estimated error and
    the largest true error on held-back sections (solved on their own at d the surface
    did not see, tol 1e-10, every node compared, for d <= 0.9 and for d > 0.9); then the
    time of one scalar ``SnapSurface.theta_S`` and of a vectorised one per point."""
    from snaprs import _core
    from snaprs.surface import snap_surface

    held = [0.0537, 0.1311, 0.2459, 0.3713, 0.5237, 0.6661, 0.7919, 0.8833, 0.9417, 0.9671]
    ref = {s["d"]: s for s in _core.surface_sections(1, held, 1e-10, landing=False,
                                                     threads=max(threads))}
    rows = []
    last = None
    for tol in tols:
        for th in threads:
            t0 = time.perf_counter()
            s = snap_surface(1, d=d, tol=tol, threads=th, progress=False, landing=landing)
            sec = time.perf_counter() - t0
            err = {"low": 0.0, "high": 0.0}
            est = {"low": 0.0, "high": 0.0}
            for x, r in ref.items():
                if not r["ok"]:
                    continue
                dd = np.full(len(r["z"]), x)
                got = s.theta_S(dd, r["theta_A"])
                e = s.error(dd, r["theta_A"])
                ok = np.isfinite(got)
                if not ok.any():  # outside the surface's d range
                    continue
                key = "low" if x <= 0.9 else "high"
                err[key] = max(err[key], float(np.max(np.abs(got[ok] - r["theta_S"][ok]))))
                est[key] = max(est[key], float(np.max(e[ok])))
            rows.append({"tol": tol, "threads": th, "seconds": sec, "sections": len(s.d),
                         "points": len(s.points), "points_per_s": len(s.points) / sec,
                         "error_low": err["low"], "estimate_low": est["low"],
                         "error_high": err["high"], "estimate_high": est["high"]})
            last = s
    assert last is not None
    n = 20000
    scalar = timeit.timeit(lambda: last.theta_S(0.5, 0.7), number=n) / n
    rng = np.random.default_rng(1)
    dv = rng.uniform(0.05, 0.95, 100_000)
    av = rng.uniform(0.0, 1.0, 100_000) * np.asarray(last.red_spot(dv))
    t0 = time.perf_counter()
    last.theta_S(dv, av)
    vec = (time.perf_counter() - t0) / len(dv)
    return {"rows": rows, "eval_scalar_us": scalar * 1e6, "eval_vector_us": vec * 1e6,
            "landing": landing}


def print_surfaces(r: dict[str, Any]) -> None:
    print("type 1 snap surface (d = 0.02 .. 0.98, the dataset"
          + (", with landings" if r["landing"] else "") + ")")
    print(f"{'tol':>7} {'thr':>3} {'seconds':>8} {'sections':>8} {'points':>7} {'pts/s':>7}"
          f" {'err d<=0.9':>11} {'est d<=0.9':>11} {'err d>0.9':>10} {'est d>0.9':>10}")
    for x in r["rows"]:
        print(f"{x['tol']:>7.0e} {x['threads']:>3} {x['seconds']:>8.1f} {x['sections']:>8}"
              f" {x['points']:>7} {x['points_per_s']:>7.0f} {x['error_low']:>11.2e}"
              f" {x['estimate_low']:>11.2e} {x['error_high']:>10.2e}"
              f" {x['estimate_high']:>10.2e}")
    print(f"one SnapSurface.theta_S: {r['eval_scalar_us']:.2f} us scalar, "
          f"{r['eval_vector_us']:.3f} us a point vectorised")
