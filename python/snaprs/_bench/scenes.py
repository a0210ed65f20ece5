"""``scenes``: the dynamic strip (``snaprs.simulate_rod``, paper Sect. 5.2) against the
quasi-static engine on Sim. I, and what accuracy costs in time.

``quasi_static``: ``snaprs.run_scene`` on every shipped quasi-static scene
(``scenes/*_qs.toml``) without its ``[outputs]``, best of 3 (target <= 50 ms). ``grid``: wall
time per simulated ``T`` for 50/100/200 elements and several steps (the
adaptive scheme's largest step ``dt`` and local error ``tol``) on Sim. I at ``d = 0.4``,
``Omega = 0.1``, with the error of the dynamic snap angle against a converged answer
(400 elements, ``tol = 1e-8``). ``cycles``: the whole Sim. I cycles (``d = 0.4, 0.8``,
``Omega = 0.1, 0.01``) with 100 elements, next to the quasi-static ``follow`` of the same
path. Every figure has its wall time, its CPU time (``time.process_time``: the process's own
threads; the rod and ``follow`` run on one) and two yardsticks: the CPU time over that of
one ``scipy.special.ellipkinc`` batch of 1e6 points (``x ellipkinc``,
:func:`snaprs._bench.common.ellipkinc_yardstick`; it makes figures from shared or other
machines compare, as wall times do not) and the CPU time over that of
``scipy.linalg.solve_banded`` on a band of the same size and width, timed once per Newton
iteration the run made (``x scipy band``, CPU over CPU: the linear algebra alone, in scipy).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from snaprs._bench.common import YARDSTICK_POINTS, ellipkinc_yardstick, machine, shipped_scenes

__all__ = ["bench_quasi_static", "bench_scenes", "print_scenes"]

THETA_A = 0.16 * np.pi
PAPER: dict[str, Any] = {"rayleigh_mass": 8.25e-3, "rayleigh_stiffness": 6.06e-3,
                         "axial_stiffness": 1e6}
EFFECTS = ("inertia", "damping", "extensibility")


def _sim_one(d: float, omega: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    tr = np.pi / (2 * omega)
    ts = np.array([0.0, np.pi / 2, -np.pi / 2, 0.0])
    return (np.array([0.0, tr, 3 * tr, 4 * tr]), np.full(4, d), THETA_A - ts, THETA_A + ts)


def _banded_seconds(elements: int, solves: int) -> float:
    """CPU seconds of scipy.linalg.solve_banded on a symmetric positive definite band of the
    rod's size (3 (N - 1) unknowns, half-bandwidth 5), ``solves`` times (timed on 200 and
    scaled)."""
    from scipy.linalg import solve_banded

    n, w = 3 * (elements - 1), 5
    rng = np.random.default_rng(0)
    ab = rng.standard_normal((2 * w + 1, n))
    ab[w] = 4 * w + 10.0
    b = rng.standard_normal(n)
    reps = 200
    t = time.process_time()
    for _ in range(reps):
        solve_banded((w, w), ab, b)
    return (time.process_time() - t) / reps * solves


def bench_quasi_static(quick: bool = False, repeat: int = 3) -> list[dict[str, Any]]:
    """The shipped quasi-static scenes without their outputs: best wall and CPU time of
    ``repeat`` runs each (after one warm-up run), and the CPU over the yardstick's; none
    where no ``scenes/`` directory is found (:func:`snaprs._bench.common.shipped_scenes`)."""
    import dataclasses

    from snaprs.scenes import load
    from snaprs.scenes.run import run_scene
    from snaprs.scenes.scene import Outputs

    root = shipped_scenes()
    files = [] if root is None else sorted(root.glob("*_qs.toml"))[: 1 if quick else None]
    yard = ellipkinc_yardstick()
    rows = []
    for f in files:
        scene = load(f)
        scene = dataclasses.replace(scene, outputs=Outputs(summary=None))
        run_scene(scene)
        wall, cpu = float("inf"), float("inf")
        for _ in range(repeat):
            t, c = time.perf_counter(), time.process_time()
            run_scene(scene)
            wall = min(wall, time.perf_counter() - t)
            cpu = min(cpu, time.process_time() - c)
        rows.append({"scene": f.stem, "ms": 1e3 * wall, "cpu_ms": 1e3 * cpu,
                     "x_ellipkinc": cpu / yard})
    return rows


def bench_scenes(quick: bool = False) -> dict[str, Any]:
    """The figures (see the module notes); ``quick``: one small case of each (the smoke
    test)."""
    from snaprs import Path, follow, simulate_rod

    def start(d: float) -> Any:
        b = follow(Path.AS([(d, THETA_A, 0.0), (d, THETA_A, 0.01)]), "buckled", p=0)
        return b.states[0]

    def run(d: float, omega: float, **kw: Any) -> tuple[float, float, Any]:
        s = start(d)
        cpu = time.process_time()
        t = time.perf_counter()
        tt, dd, t0, tl = _sim_one(d, omega)
        h = simulate_rod(tt, dd, t0, tl, s, effects=EFFECTS, sample_every=0.5, **PAPER, **kw)
        return time.perf_counter() - t, time.process_time() - cpu, h

    yard = ellipkinc_yardstick()
    omega = 0.1
    duration = 2 * np.pi / omega
    if quick:
        ref = None
        cases = [(20, 0.02, 1e-5)]
    else:
        _, _, href = run(0.4, omega, elements=400, tolerance=1e-8, dt=0.01)
        ref = href.snap.theta_S if href.snap is not None else None
        cases = [(n, dt, tol) for n in (50, 100, 200)
                 for dt, tol in ((0.05, 1e-5), (0.02, 1e-6), (0.01, 1.25e-7))]
    grid = []
    for n, dt, tol in cases:
        secs, cpu, h = run(0.4, omega, elements=n, dt=dt, tolerance=tol)
        snap = h.snap.theta_S if h.snap is not None else float("nan")
        grid.append({"elements": n, "dt": dt, "tol": tol, "s_per_T": secs / duration,
                     "seconds": secs, "cpu": cpu, "cpu_s_per_T": cpu / duration,
                     "x_ellipkinc": cpu / yard, "steps": h.steps,
                     "newton": h.newton_iterations,
                     "snap_theta_S": snap,
                     "snap_error": abs(snap / ref - 1) if ref else float("nan"),
                     "balance": float(np.abs(h.balance_error()).max()),
                     "scipy_band_s": _banded_seconds(n, h.newton_iterations)})
    cycles = []
    for d, om in ([(0.4, 1.0)] if quick else [(0.4, 0.1), (0.8, 0.1), (0.4, 0.01), (0.8, 0.01)]):
        secs, cpu, h = run(d, om, **({"elements": 20} if quick else {}))
        path = Path.AS([(d, THETA_A, 0.0), (d, THETA_A, np.pi / 2), (d, THETA_A, -np.pi / 2),
                        (d, THETA_A, 0.0)])
        t, c0 = time.perf_counter(), time.process_time()
        b = follow(path, "buckled", p=0)
        qs_secs, qs_cpu = time.perf_counter() - t, time.process_time() - c0
        qs = next((e.theta_S for e in b.events if e.kind == "snap"), float("nan"))
        dyn = h.snap.theta_S if h.snap is not None else float("nan")
        cycles.append({"d": d, "omega": om, "T": 2 * np.pi / om, "seconds": secs,
                       "cpu": cpu, "x_ellipkinc": cpu / yard,
                       "steps": h.steps, "snaps": len(h.snaps), "snap_theta_S": dyn,
                       "qs_theta_S": qs,
                       "delay": dyn / qs - 1, "follow_ms": 1e3 * qs_secs,
                       "follow_cpu_ms": 1e3 * qs_cpu, "follow_x_ellipkinc": qs_cpu / yard,
                       "scipy_band_s": _banded_seconds(h.elements, h.newton_iterations)})
    return {"grid": grid, "cycles": cycles, "reference_theta_S": ref, "machine": machine(),
            "ellipkinc_s": yard, "quasi_static": bench_quasi_static(quick)}


def print_scenes(r: dict[str, Any]) -> None:
    print(f"snaprs.simulate_rod, Sim. I d = 0.4, theta_A = 0.16 pi, Omega = 0.1 (62.8 T), "
          f"paper damping, EA = 1e6; 1 core; {r['machine']}")
    print(f"snap angle error against 400 elements, tol 1e-8 (theta_S = "
          f"{r['reference_theta_S']})")
    print("wall and CPU seconds (CPU: the process's own threads; the machine may be shared, "
          "so wall times are noisy); x ellipkinc: CPU over that of scipy.special.ellipkinc "
          f"on {YARDSTICK_POINTS:,} points ({r['ellipkinc_s'] * 1e3:.1f} ms CPU here)")
    print(f"{'N':>4} {'dt':>6} {'tol':>8} {'s/T':>8} {'cpu s/T':>8} {'x ellipkinc':>11} "
          f"{'steps':>7} {'newton':>7} {'theta_S snap':>13} {'error':>9} {'balance':>9} "
          f"{'x scipy band':>12}")
    for w in r["grid"]:
        print(f"{w['elements']:>4} {w['dt']:>6.3f} {w['tol']:>8.1e} {w['s_per_T']:>8.4f} "
              f"{w['cpu_s_per_T']:>8.4f} {w['x_ellipkinc']:>11.1f} "
              f"{w['steps']:>7} {w['newton']:>7} {w['snap_theta_S']:>13.6f} "
              f"{w['snap_error']:>9.1e} {w['balance']:>9.1e} "
              f"{w['cpu'] / w['scipy_band_s']:>12.2f}")
    print("whole Sim. I cycles, 100 elements, defaults; the quasi-static follow of the path")
    print(f"{'d':>4} {'Omega':>6} {'T':>7} {'s':>7} {'cpu s':>7} {'x ellipkinc':>11} "
          f"{'steps':>7} {'snaps':>5} {'dyn snap':>9} {'qs snap':>9} {'delay':>7} "
          f"{'follow ms':>9} {'cpu ms':>7} {'x ellipkinc':>11} {'x scipy band':>12}")
    for w in r["cycles"]:
        print(f"{w['d']:>4} {w['omega']:>6} {w['T']:>7.1f} {w['seconds']:>7.2f} "
              f"{w['cpu']:>7.2f} {w['x_ellipkinc']:>11.1f} "
              f"{w['steps']:>7} {w['snaps']:>5} {w['snap_theta_S']:>9.5f} "
              f"{w['qs_theta_S']:>9.5f} {w['delay']:>7.2%} {w['follow_ms']:>9.1f} "
              f"{w['follow_cpu_ms']:>7.1f} {w['follow_x_ellipkinc']:>11.2f} "
              f"{w['cpu'] / w['scipy_band_s']:>12.2f}")
    print("shipped quasi-static scenes (run_scene without outputs, best of 3; target 50 ms)")
    print(f"{'scene':<40} {'ms':>8} {'cpu ms':>8} {'x ellipkinc':>11}")
    for w in r.get("quasi_static", []):
        print(f"{w['scene']:<40} {w['ms']:>8.1f} {w['cpu_ms']:>8.1f} {w['x_ellipkinc']:>11.3f}")
