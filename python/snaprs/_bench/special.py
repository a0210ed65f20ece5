"""``special``: the elliptic functions against scipy.special, in ns a point and ulp.

For each elliptic function, nanoseconds per evaluation over ``N`` random points through the
vectorised API on ``--threads`` threads (default 1, i.e. one core; CPU time on one thread,
wall time on more), with one modulus shared
by all points and with a modulus per point, and the worst error in ulp (divided by the
condition number, as in the test suite) on a random subsample checked against mpmath;
scipy.special on the same points, called as its users call it (with ``m = k*k``), side by
side.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from snaprs import special as sp
from snaprs._bench.common import cell, cpu_best, machine, time_best

__all__ = ["bench_special", "print_special"]

Arr = NDArray[np.float64]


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
    # one thread: CPU time (the machine may be shared); more: wall time
    _time = cpu_best if threads == 1 else time_best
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


def print_special(rows: list[dict[str, Any]], threads: int) -> None:
    print(f"snaprs.special, {rows[0]['points']} random points, {threads} thread(s); "
          f"{machine()}")
    print("points: phi ~ U(-pi, pi) for F, E; u ~ U(-10, 10) for ellipj, eps; k ~ U(0, 1) "
          "per point, or k = 0.8 shared")
    print("errors: worst |y - ref| / ulp / max(1, cond) on a random subsample vs mpmath")
    head = (f"{'function':<8} {'ns shared k':>12} {'ns per-point k':>15} {'worst ulp':>10} "
            f"{'scipy shared':>13} {'scipy per-pt':>13} {'scipy ulp':>10} "
            f"{'x shared':>9} {'x per-pt':>9}")
    print(head)
    for r in rows:
        print(f"{r['function']:<8} {cell(r, 'ns_shared_k', '12.1f')} "
              f"{cell(r, 'ns_per_point_k', '15.1f')} "
              f"{cell(r, 'worst_ulp', '10.2f')} {cell(r, 'scipy_ns_shared_k', '13.1f')} "
              f"{cell(r, 'scipy_ns', '13.1f')} {cell(r, 'scipy_worst_ulp', '10.3g')} "
              f"{cell(r, 'speedup_shared_k', '8.2f')}x {cell(r, 'speedup_per_point_k', '8.2f')}x")
