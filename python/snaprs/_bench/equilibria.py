"""``equilibria``: the enumerator's time a point, its batch throughput, and what the
sampling resolution costs and buys."""

from __future__ import annotations

import statistics
import time
from typing import Any

import numpy as np
from numpy.typing import NDArray

from snaprs._bench.common import machine

__all__ = ["bench_equilibria", "print_equilibria"]

Arr = NDArray[np.float64]


def bench_equilibria(n_single: int = 200, n_batch: int = 10_000, threads: int = 2,
                     n_sweep: int = 200, seed: int = 20261214) -> dict[str, Any]:
    """All equilibria with ``m <= 2`` at random end conditions (``0 <= d <= 1``,
    ``theta_A``, ``theta_S`` uniform in ``[-pi, pi]``): the median time per point on one
    thread, the throughput of :func:`snaprs.equilibria_batch` on ``threads`` threads over
    ``n_batch`` points, the largest end-condition residual reached, and what the sampling
    resolution costs and buys: time per point and equilibria missed against a 2x finer
    sampling, for resolutions 8 to 32."""
    import snaprs

    rng = np.random.default_rng(seed)

    def points(n: int) -> tuple[Arr, Arr, Arr]:
        d = rng.uniform(0.0, 1.0, n)
        ta = rng.uniform(-np.pi, np.pi, n)
        ts = rng.uniform(-np.pi, np.pi, n)
        return d, ta - ts, ta + ts

    d, t0, tl = points(n_single)
    times = []
    worst = 0.0
    for i in range(n_single):
        t = time.perf_counter()
        eqs = snaprs.equilibria(float(d[i]), float(t0[i]), float(tl[i]))
        times.append(time.perf_counter() - t)
        for e in eqs:
            worst = max(worst, *(abs(r) for r in e.residual))
    # the new user: equilibria_batch of n_single random points on one thread, CPU
    cpu = time.process_time()
    snaprs.equilibria_batch(d, t0, tl, threads=1)
    cpu_batch = (time.process_time() - cpu) / n_single
    cpu_each = []
    for i in range(n_single):
        c = time.process_time()
        snaprs.equilibria(float(d[i]), float(t0[i]), float(tl[i]))
        cpu_each.append(time.process_time() - c)
    d, t0, tl = points(n_batch)
    t = time.perf_counter()
    found = snaprs.equilibria_batch(d, t0, tl, threads=threads)
    batch = time.perf_counter() - t
    for eqs in found:
        for e in eqs:
            worst = max(worst, *(abs(r) for r in e.residual))

    d, t0, tl = points(n_sweep)

    def run(res: int) -> tuple[float, list[list[tuple[int, int, float]]]]:
        t = time.perf_counter()
        out = snaprs.equilibria_batch(d, t0, tl, threads=1, resolution=(res, res))
        dt = (time.perf_counter() - t) / n_sweep
        return dt, [[(e.m, e.p, e.energy) for e in eqs] for eqs in out]

    def missed(got: list[list[tuple[int, int, float]]],
               ref: list[list[tuple[int, int, float]]]) -> int:
        n = 0
        for g, r in zip(got, ref, strict=True):
            for m, p, en in r:
                n += not any(m == m2 and p == p2 and abs(en - e2) <= 1e-8 * (1 + abs(en))
                             for m2, p2, e2 in g)
        return n

    sweep = []
    for res in (8, 12, 16, 24, 32):
        dt, got = run(res)
        _, ref = run(2 * res)
        sweep.append({"resolution": res, "us_per_point": dt * 1e6,
                      "missed_vs_2x": missed(got, ref),
                      "found": sum(len(g) for g in got)})
    return {
        "median_us_per_point": statistics.median(times) * 1e6,
        "cpu_median_us_per_point": statistics.median(cpu_each) * 1e6,
        "cpu_mean_us_per_point": statistics.fmean(cpu_each) * 1e6,
        "cpu_batch_1t_us_per_point": cpu_batch * 1e6,
        "batch_points": n_batch,
        "batch_threads": threads,
        "batch_points_per_s": n_batch / batch,
        "max_residual": worst,
        "sweep_points": n_sweep,
        "sweep": sweep,
    }


def print_equilibria(eq: dict[str, Any]) -> None:
    print(f"snaprs.equilibria (m <= 2), random (d, theta_A, theta_S); {machine()}")
    for key, v in eq.items():
        if key != "sweep":
            print(f"{key:<26} {v:12.4g}")
    print(f"resolution sweep on {eq['sweep_points']} points (1 thread):")
    print(f"{'resolution':>10} {'us/point':>10} {'found':>7} {'missed vs 2x':>13}")
    for r in eq["sweep"]:
        print(f"{r['resolution']:>10} {r['us_per_point']:>10.0f} {r['found']:>7} "
              f"{r['missed_vs_2x']:>13}")
