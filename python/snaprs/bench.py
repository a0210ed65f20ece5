"""Benchmarks: ``python -m snaprs.bench special|import|equilibria|stability|maps|paths``.

Benchmarks print figures; they assert nothing (tests check correctness). Needs the
``bench`` extra (scipy for the side-by-side comparison, mpmath for the error column).

``special``: for each elliptic function, nanoseconds per evaluation over ``N`` random
points through the vectorised API on ``--threads`` threads (default 1, i.e. one core),
with one modulus shared by all points and with a modulus per point, and the worst error
in ulp (divided by the condition number, as in the test suite) on a random subsample
checked against mpmath; scipy.special on the same points, called as its users call it
(with ``m = k*k``), side by side.
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import statistics
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from snaprs import special as sp

__all__ = ["bench_equilibria", "bench_import", "bench_maps", "bench_paths", "bench_special",
           "bench_stability", "main"]

Arr = NDArray[np.float64]


def _time(f: Callable[..., object], *args: Any, repeat: int = 3) -> float:
    """Best of ``repeat`` wall times of ``f(*args)``, in seconds, after one warm-up call."""
    f(*args)  # warm-up (pool creation, page faults)
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        f(*args)
        best = min(best, time.perf_counter() - t0)
    return best


def _mp_reference(func: str, x: float, k: float) -> tuple[float, float, float]:
    """(hi, lo, cond) of ``func`` at exact doubles ``(x, k)``, ``0 <= k < 1``, mpmath 60 dps."""
    import mpmath as mp

    with mp.workdps(60):
        X, m = mp.mpf(x), mp.mpf(k) ** 2
        if func in ("F", "E"):
            delta = mp.sqrt(1 - m * mp.sin(X) ** 2)
            v = mp.ellipf(X, m) if func == "F" else mp.ellipe(X, m)
            cond = abs(X / (delta * v)) if func == "F" else abs(X * delta / v)
        else:
            kk = mp.ellipk(m)
            n = mp.nint(X / (2 * kk))
            r = X - 2 * n * kk
            s, c, d = (mp.ellipfun(f, r, m=m) for f in ("sn", "cn", "dn"))
            if n % 2:
                s, c = -s, -c
            am = n * mp.pi + mp.atan2(s * (-1 if n % 2 else 1), c * (-1 if n % 2 else 1))
            values = {"sn": s, "cn": c, "dn": d, "am": am, "eps": mp.ellipe(am, m)}
            v = values[func]
            conds = {"sn": c * d / s, "cn": s * d / c, "dn": m * s * c / d, "am": d / am,
                     "eps": d * d / v}
            cond = abs(X * conds[func]) if v != 0 else mp.mpf(1)
        hi = float(v)
        return hi, float(v - hi), float(cond)


def _ulp_errors(func: str, y: Arr, x: Arr, k: Arr) -> float:
    worst = 0.0
    for yi, xi, ki in zip(y, x, k, strict=True):
        hi, lo, cond = _mp_reference(func, float(xi), float(ki))
        if not math.isfinite(float(yi)):
            return math.inf
        err = abs((float(yi) - hi) - lo) / math.ulp(hi) / max(1.0, cond)
        worst = max(worst, err)
    return worst


def bench_special(n: int = 1_000_000, n_ref: int = 1000, threads: int = 1,
                  seed: int = 20261214) -> list[dict[str, Any]]:
    """Times every function on ``n`` random points; returns one row per function."""
    rng = np.random.default_rng(seed)
    k_pt = rng.uniform(0.0, 1.0, n)
    k_sh = 0.8
    phi = rng.uniform(-math.pi, math.pi, n)
    u = rng.uniform(-10.0, 10.0, n)
    sel = rng.choice(n, size=min(n_ref, n), replace=False)
    try:
        import scipy.special as ss
    except ImportError:  # pragma: no cover - bench extra not installed
        ss = None

    ours: dict[str, Callable[[Arr, Any], Arr]] = {
        "F": lambda x, k: np.asarray(sp.ellipf(x, k=k, threads=threads)),
        "E": lambda x, k: np.asarray(sp.ellipeinc(x, k=k, threads=threads)),
        "ellipj": lambda x, k: np.asarray(sp.ellipj(x, k=k, threads=threads)[0]),
        "eps": lambda x, k: np.asarray(sp.jacobi_epsilon(x, k=k, threads=threads)),
        "K": lambda x, k: np.asarray(sp.ellipk(k=k, threads=threads)),
    }
    theirs: dict[str, Callable[[Arr, Arr], Any]] = {}
    if ss is not None:
        theirs = {
            "F": lambda x, k: ss.ellipkinc(x, k * k),
            "E": lambda x, k: ss.ellipeinc(x, k * k),
            "ellipj": lambda x, k: ss.ellipj(x, k * k),
            "eps": lambda x, k: ss.ellipeinc(ss.ellipj(x, k * k)[3], k * k),
            "K": lambda x, k: ss.ellipk(k * k),
        }
    rows = []
    for name, f in ours.items():
        x = phi if name in ("F", "E") else u
        row: dict[str, Any] = {"function": name, "points": n}
        if name != "K":
            row["ns_shared_k"] = _time(f, x, k_sh) / n * 1e9
        row["ns_per_point_k"] = _time(f, x, k_pt) / n * 1e9
        if name == "ellipj":
            outs = sp.ellipj(x[sel], k=k_pt[sel])
            row["worst_ulp"] = max(
                _ulp_errors(fn, np.asarray(o), x[sel], k_pt[sel])
                for fn, o in zip(("sn", "cn", "dn", "am"), outs, strict=True)
            )
        elif name == "K":
            row["worst_ulp"] = _k_errors(np.asarray(sp.ellipk(k=k_pt[sel])), k_pt[sel])
        else:
            row["worst_ulp"] = _ulp_errors(name, f(x[sel], k_pt[sel]), x[sel], k_pt[sel])
        if name in theirs:
            g = theirs[name]
            row["scipy_ns"] = _time(g, x, k_pt) / n * 1e9
            if name != "K":
                row["scipy_ns_shared_k"] = _time(g, x, np.float64(k_sh)) / n * 1e9
            if name == "ellipj":
                outs = g(x[sel], k_pt[sel])
                row["scipy_worst_ulp"] = max(
                    _ulp_errors(fn, np.asarray(o), x[sel], k_pt[sel])
                    for fn, o in zip(("sn", "cn", "dn", "am"), outs, strict=True)
                )
            elif name == "K":
                row["scipy_worst_ulp"] = _k_errors(np.asarray(g(x[sel], k_pt[sel])), k_pt[sel])
            else:
                row["scipy_worst_ulp"] = _ulp_errors(
                    name, np.asarray(g(x[sel], k_pt[sel])), x[sel], k_pt[sel])
            row["speedup_per_point_k"] = row["scipy_ns"] / row["ns_per_point_k"]
            if "ns_shared_k" in row:
                row["speedup_shared_k"] = row["scipy_ns_shared_k"] / row["ns_shared_k"]
        rows.append(row)
    return rows


def _k_errors(y: Arr, k: Arr) -> float:
    import mpmath as mp

    worst = 0.0
    with mp.workdps(60):
        for yi, ki in zip(y, k, strict=True):
            ref = mp.ellipk(mp.mpf(float(ki)) ** 2)
            hi = float(ref)
            worst = max(worst, abs((float(yi) - hi) - float(ref - hi)) / math.ulp(hi))
    return worst


def bench_import(repeat: int = 7) -> dict[str, float]:
    """Median wall time of ``python -c 'import snaprs'`` (and of ``snaprs --help``) minus
    that of a bare interpreter, in milliseconds."""

    def run(code: str) -> float:
        times = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-c", code], check=True, capture_output=True)
            times.append(time.perf_counter() - t0)
        return statistics.median(times) * 1e3

    base = run("pass")
    return {
        "import_snaprs_ms": run("import snaprs") - base,
        "cli_help_ms": run("import sys; sys.argv=['snaprs','--help']\n"
                           "from snaprs.cli import main\ntry: main()\nexcept SystemExit: pass")
        - base,
        "import_numpy_ms": run("import numpy") - base,
    }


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
        "batch_points": n_batch,
        "batch_threads": threads,
        "batch_points_per_s": n_batch / batch,
        "max_residual": worst,
        "sweep_points": n_sweep,
        "sweep": sweep,
    }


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
        t = time.perf_counter()
        e.stability(cross_check=False)
        each.append((time.perf_counter() - t) * 1e6)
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


def bench_maps(resolutions: Sequence[int] = (64, 128, 256, 512), d: float = 0.6,
               threads: Sequence[int] = (1, 2), finer_up_to: int = 256,
               exact_up_to: int = 128) -> dict[str, Any]:
    """Time of the ``|theta_A| - |theta_S|`` map on ``[0, pi]^2`` at ``d`` per resolution and
    thread count; its region boundaries against the map on a 2x finer grid (``2n - 1``
    points per axis, so every point of the coarse grid is one of the fine grid); and the
    adaptive scheme against enumerating every point (``coarse=1``)."""
    from snaprs.maps import WARM, stable_map

    rows: list[dict[str, Any]] = []
    for n in resolutions:
        row: dict[str, Any] = {"resolution": n}
        m = None
        for t in threads:
            m = stable_map(d, shape=(n, n), threads=t, progress=False)
            row[f"seconds_{t}t"] = m.seconds
        assert m is not None
        row["warm_fraction"] = float(((m.status & WARM) != 0).mean())
        row["regions"] = m.regions()
        if n <= finer_up_to:
            fine = stable_map(d, shape=(2 * n - 1, 2 * n - 1), threads=max(threads),
                              progress=False)
            shared = fine.labels[::2, ::2]
            row["shared_points_differing"] = int((shared != m.labels).sum())
            # area of each region (fraction of the square) on both grids: what the boundary
            # error costs at this resolution
            a_coarse, a_fine = m.regions(), fine.regions()
            keys = set(a_coarse) | set(a_fine)
            row["area_error"] = 0.5 * sum(abs(a_coarse.get(k, 0) / m.count.size
                                              - a_fine.get(k, 0) / fine.count.size)
                                          for k in keys)
            row["boundary_points"] = int(_boundary(m.labels).sum())
        if n <= exact_up_to:
            exact = stable_map(d, shape=(n, n), threads=max(threads), coarse=1,
                               progress=False)
            row["seconds_every_point"] = exact.seconds
            row["differ_from_every_point"] = int((exact.labels != m.labels).sum())
            ok = np.isfinite(exact.energy)
            row["energy_max_diff"] = float(np.max(np.abs(exact.energy[ok] - m.energy[ok]),
                                                  initial=0.0))
        rows.append(row)
    return {"d": d, "rows": rows}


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
    from snaprs.paths import Path, _buckled, follow

    path = Path.AS([(0.5, 0.0, 0.0), (0.5, 0.1, 0.0), (0.5, 0.1, 1.3)])
    start = _buckled(0.5, 0)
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
            "curve_points": curve_points}


def _boundary(labels: np.ndarray) -> np.ndarray:
    """Points with a neighbour of another label."""
    b = np.zeros(labels.shape, dtype=bool)
    b[1:, :] |= labels[1:, :] != labels[:-1, :]
    b[:-1, :] |= labels[1:, :] != labels[:-1, :]
    b[:, 1:] |= labels[:, 1:] != labels[:, :-1]
    b[:, :-1] |= labels[:, 1:] != labels[:, :-1]
    return b


def _machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="ascii", errors="replace") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    import os

    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def _print_special(rows: list[dict[str, Any]], threads: int) -> None:
    print(f"snaprs.special, {rows[0]['points']} random points, {threads} thread(s); "
          f"{_machine()}")
    print("points: phi ~ U(-pi, pi) for F, E; u ~ U(-10, 10) for ellipj, eps; k ~ U(0, 1) "
          "per point, or k = 0.8 shared")
    print("errors: worst |y - ref| / ulp / max(1, cond) on a random subsample vs mpmath")
    head = (f"{'function':<8} {'ns shared k':>12} {'ns per-point k':>15} {'worst ulp':>10} "
            f"{'scipy shared':>13} {'scipy per-pt':>13} {'scipy ulp':>10} "
            f"{'x shared':>9} {'x per-pt':>9}")
    print(head)
    for r in rows:
        def g(key: str, fmt: str, r: dict[str, Any] = r) -> str:
            v = r.get(key)
            return "-" if v is None else format(v, fmt)

        print(f"{r['function']:<8} {g('ns_shared_k', '12.1f')} {g('ns_per_point_k', '15.1f')} "
              f"{g('worst_ulp', '10.2f')} {g('scipy_ns_shared_k', '13.1f')} "
              f"{g('scipy_ns', '13.1f')} {g('scipy_worst_ulp', '10.3g')} "
              f"{g('speedup_shared_k', '8.2f')}x {g('speedup_per_point_k', '8.2f')}x")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m snaprs.bench", description=__doc__.split("\n")[0])
    p.add_argument("what",
                   choices=["special", "import", "equilibria", "stability", "maps", "paths"])
    p.add_argument("--res", type=int, nargs="+", default=[64, 128, 256, 512],
                   help="maps: resolutions")
    p.add_argument("--n", type=int, default=1_000_000, help="points per function")
    p.add_argument("--ref", type=int, default=1000, help="points checked against mpmath")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    if a.what == "special":
        rows = bench_special(a.n, a.ref, a.threads)
        if a.json:
            print(json.dumps({"machine": _machine(), "rows": rows}))
        else:
            _print_special(rows, a.threads)
    elif a.what == "equilibria":
        eq = bench_equilibria(threads=max(a.threads, 2))
        if a.json:
            print(json.dumps({"machine": _machine(), **eq}))
        else:
            print(f"snaprs.equilibria (m <= 2), random (d, theta_A, theta_S); {_machine()}")
            for key, v in eq.items():
                if key != "sweep":
                    print(f"{key:<22} {v:12.4g}")
            print(f"resolution sweep on {eq['sweep_points']} points (1 thread):")
            print(f"{'resolution':>10} {'us/point':>10} {'found':>7} {'missed vs 2x':>13}")
            for r in eq["sweep"]:
                print(f"{r['resolution']:>10} {r['us_per_point']:>10.0f} {r['found']:>7} "
                      f"{r['missed_vs_2x']:>13}")
    elif a.what == "stability":
        r = bench_stability()
        if a.json:
            print(json.dumps({"machine": _machine(), **r}))
        else:
            print(f"stability verdicts on {r['equilibria']} equilibria "
                  f"({r['near_critical']} near critical); {_machine()}")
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
    elif a.what == "maps":
        r = bench_maps(a.res)
        if a.json:
            print(json.dumps({"machine": _machine(), **r}))
        else:
            print(f"stable_map, |theta_A|-|theta_S| on [0, pi]^2, d = {r['d']}, coarse = 16; "
                  f"{_machine()}")
            print(f"{'res':>5} {'s 1 thr':>8} {'s 2 thr':>8} {'warm':>6} {'bdry pts':>9} "
                  f"{'area err':>9} {'shared diff':>12} {'s every pt':>11} {'diff':>5}")
            for w in r["rows"]:
                def g(key: str, fmt: str, w: dict[str, Any] = w) -> str:
                    v = w.get(key)
                    return "-" if v is None else format(v, fmt)

                print(f"{w['resolution']:>5} {g('seconds_1t', '8.2f')} {g('seconds_2t', '8.2f')} "
                      f"{g('warm_fraction', '6.3f')} {g('boundary_points', '9d')} "
                      f"{g('area_error', '9.2e')} {g('shared_points_differing', '12d')} "
                      f"{g('seconds_every_point', '11.2f')} {g('differ_from_every_point', '5d')}")
            for w in r["rows"]:
                print(f"regions at {w['resolution']}: {w['regions']}")
    elif a.what == "paths":
        r = bench_paths(threads=a.threads if a.threads > 1 else 2)
        if a.json:
            print(json.dumps({"machine": _machine(), **r}))
        else:
            print(f"snaprs.follow, d = 0.5, theta_A 0 -> 0.1, theta_S 0 -> 1.3 (one snap, its "
                  f"landing, to the end); {_machine()}")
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
    else:
        res = bench_import()
        if a.json:
            print(json.dumps(res))
        else:
            for key, v in res.items():
                print(f"{key:<20} {v:8.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
