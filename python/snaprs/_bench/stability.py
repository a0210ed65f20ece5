"""``stability``: what accuracy costs in time for the stability verdict."""

from __future__ import annotations

import math
import statistics
import time
from typing import Any

import numpy as np

from snaprs._bench.common import machine

__all__ = ["bench_stability", "print_stability"]


def bench_stability(n_points: int = 150, seed: int = 20261215) -> dict[str, Any]:
    """What accuracy costs in time for the stability verdict: on the equilibria (``m <= 3``,
    ``gamma l <= 200``) of ``n_points`` random end conditions, for integration steps per
    unit load (``steps = max(128, c gamma l)``) and zeta samples, the verdicts that differ
    from a converged reference (``c = 96``, 128 samples; the set holds its share of
    near-critical equilibria, counted separately) and the microseconds per equilibrium on
    one thread; and the det-scan and Galerkin timings side by side."""
    import snaprs

    rng = np.random.default_rng(seed)
    d = rng.uniform(0.02, 0.95, n_points)
    ta = rng.uniform(-np.pi, np.pi, n_points)
    ts = rng.uniform(-np.pi, np.pi, n_points)
    eqs = [e for row in snaprs.equilibria_batch(d, ta - ts, ta + ts, m_max=3) for e in row
           if e.gamma_l <= 200]

    def run(c: float | None, samples: int) -> tuple[float, list[tuple[str, int]]]:
        out = []
        t = time.perf_counter()
        for e in eqs:
            steps = None if c is None else max(128, math.ceil(c * e.gamma_l))
            s = e.stability(cross_check=False, samples=samples, steps=steps)
            out.append((s.verdict, s.n_unstable))
        return (time.perf_counter() - t) / len(eqs) * 1e6, out

    _, ref = run(96.0, 128)
    near = set()
    for i, e in enumerate(eqs):
        s = e.stability(cross_check=False, samples=128, steps=max(128, int(96 * e.gamma_l)))
        if any(abs(z - 1) < 1e-3 for z in s.zeta_roots):
            near.add(i)
    def wrong(got: list[tuple[str, int]]) -> tuple[list[int], int]:
        # a misclassification: stable where the reference says unstable or the reverse, or
        # another number of unstable modes; "critical" (a root at 1 within the estimated
        # accuracy) is counted apart, as undecided
        bad, undecided = [], 0
        for i, ((g, gn), (r, rn)) in enumerate(zip(got, ref, strict=True)):
            if "critical" in (g, r):
                undecided += g != r
            elif g != r or gn != rn:
                bad.append(i)
        return bad, undecided

    grid = []
    for c in (8.0, 12.0, 24.0, 48.0):
        for samples in (8, 16, 32, 64):
            us, got = run(c, samples)
            bad, undecided = wrong(got)
            grid.append({"steps_per_gamma_l": c, "samples": samples, "us_per_equilibrium": us,
                         "misclassified": len(bad),
                         "misclassified_near_critical": sum(i in near for i in bad),
                         "critical_vs_decided": undecided})
    us_default, got = run(None, 32)
    each = []
    for e in eqs:
        # CPU time, best of 3 (the machine may be shared)
        best = math.inf
        for _ in range(3):
            t = time.process_time()
            e.stability(cross_check=False)
            best = min(best, time.process_time() - t)
        each.append(best * 1e6)
    stable_each = [u for u, (v, _) in zip(each, got, strict=True) if v == "stable"]
    default_bad, default_undecided = wrong(got)
    default_wrong = len(default_bad)
    t = time.perf_counter()
    for e in eqs:
        e.stability(cross_check=True)
    both = (time.perf_counter() - t) / len(eqs) * 1e6
    return {
        "equilibria": len(eqs),
        "near_critical": len(near),
        "default_us_per_equilibrium": us_default,
        "default_median_us": statistics.median(each),
        "default_median_us_stable": statistics.median(stable_each) if stable_each else 0.0,
        "default_misclassified": default_wrong,
        "default_critical_vs_decided": default_undecided,
        "galerkin_us_per_equilibrium": both - us_default,
        "grid": grid,
    }


def print_stability(r: dict[str, Any]) -> None:
    print(f"stability verdicts on {r['equilibria']} equilibria "
          f"({r['near_critical']} near critical); {machine()}")
    print(f"default (24 steps per gamma l, 32 samples): "
          f"{r['default_us_per_equilibrium']:.0f} us mean, "
          f"{r['default_median_us']:.0f} us median "
          f"({r['default_median_us_stable']:.0f} us for the stable ones), "
          f"{r['default_misclassified']} misclassified, "
          f"{r['default_critical_vs_decided']} critical vs decided; Galerkin "
          f"cross-check {r['galerkin_us_per_equilibrium']:.0f} us")
    print(f"{'steps/gl':>9} {'samples':>8} {'us/eq':>8} {'wrong':>6} {'near':>5} "
          f"{'crit/dec':>9}")
    for g in r["grid"]:
        print(f"{g['steps_per_gamma_l']:>9.0f} {g['samples']:>8} "
              f"{g['us_per_equilibrium']:>8.0f} {g['misclassified']:>6} "
              f"{g['misclassified_near_critical']:>5} {g['critical_vs_decided']:>9}")
