"""What every benchmark stage shares: a best-of timer, the machine's description, the
table cell of an optional figure and the CPU yardstick (scipy's ``ellipkinc``)."""

from __future__ import annotations

import math
import platform
import time
from collections.abc import Callable
from typing import Any

__all__ = ["YARDSTICK_POINTS", "cell", "ellipkinc_yardstick", "machine", "time_best"]

#: points of the yardstick's batch
YARDSTICK_POINTS = 1_000_000


def time_best(f: Callable[..., object], *args: Any, repeat: int = 3) -> float:
    """Best of ``repeat`` wall times of ``f(*args)``, in seconds, after one warm-up call."""
    f(*args)  # warm-up (pool creation, page faults)
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        f(*args)
        best = min(best, time.perf_counter() - t0)
    return best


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


def ellipkinc_yardstick(points: int = YARDSTICK_POINTS, repeat: int = 3) -> float:
    """CPU seconds (this process, best of ``repeat``) of one ``scipy.special.ellipkinc``
    batch on ``points`` fixed random ``(phi, m)``, ``phi`` in ``(-pi, pi)``, ``m`` in
    ``(0, 1)``: a yardstick a figure is divided by, so that figures taken on different (or
    shared) machines compare; NaN without scipy."""
    try:
        import numpy as np
        from scipy.special import ellipkinc
    except ImportError:  # pragma: no cover - bench extra not installed
        return math.nan
    rng = np.random.default_rng(20261217)
    phi = rng.uniform(-math.pi, math.pi, points)
    m = rng.uniform(0.0, 1.0, points)
    ellipkinc(phi, m)
    best = math.inf
    for _ in range(repeat):
        t0 = time.process_time()
        ellipkinc(phi, m)
        best = min(best, time.process_time() - t0)
    return best
