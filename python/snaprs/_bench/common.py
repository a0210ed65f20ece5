"""What every benchmark stage shares: a best-of timer, the machine's description and the
table cell of an optional figure."""

from __future__ import annotations

import math
import platform
import time
from collections.abc import Callable
from typing import Any

__all__ = ["cell", "machine", "time_best"]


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
