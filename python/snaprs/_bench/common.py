"""What every benchmark stage shares: best-of timers (wall and CPU), the machine's
description, the table cell of an optional figure, and the yardstick every figure is also
printed against: scipy's ``ellipkinc`` with a modulus per point, timed in the same run
(issue 15: machines differ several-fold on this code; a ratio to scipy on the same machine
travels better than a time)."""

from __future__ import annotations

import math
import platform
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

__all__ = ["YARDSTICK_POINTS", "cell", "cpu_best", "ellipkinc_yardstick", "in_yardstick",
           "machine", "print_yardstick", "shipped_scenes", "time_best", "yardstick_ns"]

#: points of the yardstick's batch
YARDSTICK_POINTS = 1_000_000


def _best(clock: Callable[[], float], f: Callable[..., object], *args: Any,
          repeat: int) -> float:
    """Best of ``repeat`` differences of ``clock`` over ``f(*args)``, after one warm-up
    call (pool creation, page faults)."""
    f(*args)
    best = math.inf
    for _ in range(repeat):
        t0 = clock()
        f(*args)
        best = min(best, clock() - t0)
    return best


def time_best(f: Callable[..., object], *args: Any, repeat: int = 3) -> float:
    """Best of ``repeat`` wall times of ``f(*args)``, in seconds, after one warm-up call."""
    return _best(time.perf_counter, f, *args, repeat=repeat)


def cpu_best(f: Callable[..., object], *args: Any, repeat: int = 3) -> float:
    """Best of ``repeat`` CPU times of ``f(*args)`` (``time.process_time``: every thread of
    the process, so a one-thread call is timed on one core whatever else the machine runs),
    in seconds, after one warm-up call."""
    return _best(time.process_time, f, *args, repeat=repeat)


_YARDSTICK: list[float] = []


def yardstick_ns(n: int = YARDSTICK_POINTS, seed: int = 20261217) -> float:
    """CPU nanoseconds a point of ``scipy.special.ellipkinc(phi, m)`` on ``n`` random
    points, ``phi ~ U(-pi, pi)``, a parameter ``m = k^2``, ``k ~ U(0, 1)``, per point (best
    of 3, one thread), measured once per run; NaN without scipy."""
    if _YARDSTICK:
        return _YARDSTICK[0]
    try:
        import numpy as np
        import scipy.special as ss
    except ImportError:  # pragma: no cover - bench extra not installed
        return math.nan
    rng = np.random.default_rng(seed)
    phi = rng.uniform(-math.pi, math.pi, n)
    m = rng.uniform(0.0, 1.0, n) ** 2
    _YARDSTICK.append(cpu_best(ss.ellipkinc, phi, m) / n * 1e9)
    return _YARDSTICK[0]


def ellipkinc_yardstick() -> float:
    """CPU seconds of one ``scipy.special.ellipkinc`` batch of :data:`YARDSTICK_POINTS`
    points on this machine ([`yardstick_ns`] times the points); NaN without scipy."""
    return yardstick_ns() * YARDSTICK_POINTS * 1e-9


def in_yardstick(seconds: float) -> float:
    """``seconds`` in units of one scipy ``ellipkinc`` evaluation on this machine
    ([`yardstick_ns`])."""
    return seconds * 1e9 / yardstick_ns()


# units of the timing figures in the stages' results, by the last word of their keys
# that names one (``median_us_per_point``: microseconds; ``points_per_s``: a rate)
_UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0, "seconds": 1.0, "secs": 1.0}


def _timings(r: Any, path: str = "") -> list[tuple[str, float]]:
    out: list[tuple[str, float]] = []
    if isinstance(r, dict):
        label = ", ".join(f"{k}={v}" for k, v in r.items()
                          if k in ("resolution", "ds", "tol", "spacing", "function", "d",
                                   "omega", "elements", "dt", "scene", "steps_per_gamma_l",
                                   "samples")
                          and isinstance(v, int | float | str))
        here = f"{path}[{label}]" if label else path
        for k, v in r.items():
            if isinstance(v, dict | list):
                out += _timings(v, f"{here}.{k}" if here else k)
                continue
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                continue
            words = k.split("_")
            if "per" in words and words[-1] == "s" and words.index("per") == len(words) - 2:
                out.append((f"{here} {k}" if here else k, 1.0 / v if v else math.nan))
                continue
            unit = next((_UNITS[w] for w in words if w in _UNITS), None)
            if unit is not None and "scipy" not in words:
                out.append((f"{here} {k}" if here else k, v * unit))
    elif isinstance(r, list):
        for x in r:
            out += _timings(x, path)
    return out


def print_yardstick(r: Any) -> None:
    """Every timing figure of a stage's result ``r`` again, in units of one scipy
    ``ellipkinc`` evaluation with a modulus per point timed in this run (rates as the time
    of one item)."""
    ns = yardstick_ns()
    print(f"the same figures in scipy ellipkinc evaluations (per-point modulus, "
          f"{ns:.1f} ns each on this machine, CPU time, this run):")
    for name, secs in _timings(r):
        print(f"  {name:<70} {secs * 1e9 / ns:>14.4g}")


def machine() -> str:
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


def cell(row: dict[str, Any], key: str, fmt: str) -> str:
    """``row[key]`` formatted with ``fmt``, or ``-`` where the row has no such figure."""
    v = row.get(key)
    return "-" if v is None else format(v, fmt)


def shipped_scenes() -> Path | None:
    """The repository's ``scenes/`` directory: beside the package's source tree (an
    editable install), else in the working directory (an installed wheel run from a
    checkout, as the README's test command does); None where neither has it."""
    for root in (Path(__file__).resolve().parents[3], Path.cwd()):
        if (root / "scenes").is_dir():
            return root / "scenes"
    return None
