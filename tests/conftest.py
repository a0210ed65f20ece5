"""Shared test configuration: hypothesis profiles, the slow marker, Ctrl-C, and the mpmath
reference table.

Plain ``pytest`` runs the short deterministic hypothesis profile ``ci`` and leaves out the
tests marked ``slow``; ``SNAPRS_HYPOTHESIS=dev`` selects the long random profile and
``--runslow`` adds the slow sweeps (see the README, Development).
"""

from __future__ import annotations

import math
import os
import signal
import threading
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

# One BLAS thread (unless the caller chose): the oracle's SLSQP works on small matrices, where
# OpenBLAS's spinning threads cost ~10x in wall time on a busy 2-core machine. Set before
# numpy is imported; snaprs itself uses no BLAS.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from hypothesis import HealthCheck, settings  # noqa: E402

DATA = Path(__file__).parent / "data"

# The default, locally and on CI: deterministic examples and a fixed budget, so that plain
# `pytest` finishes in a few minutes and a rare example never blocks a landing.
settings.register_profile(
    "ci",
    derandomize=True,
    max_examples=150,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
# opt-in long run, SNAPRS_HYPOTHESIS=dev: more (random) examples; every failure found
# becomes a regression test.
settings.register_profile(
    "dev", max_examples=2000, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
PROFILE = os.environ.get("SNAPRS_HYPOTHESIS", "ci")
settings.load_profile(PROFILE)

#: hypothesis examples for tests that enumerate equilibria (~0.3 s an example today)
SLOW_EXAMPLES = 60 if PROFILE == "dev" else 12


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--runslow", action="store_true", default=False,
                     help="also run the tests marked slow (the oracle's full sweep of 200 "
                          "points, ~1 s each)")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Without ``--runslow`` the tests marked slow are deselected (not skipped one by one);
    a ``-m`` expression that names ``slow`` (``pytest -m slow``) decides on its own."""
    if config.getoption("--runslow") or "slow" in (config.getoption("markexpr") or ""):
        return
    slow = [item for item in items if item.get_closest_marker("slow") is not None]
    if slow:
        config.hook.pytest_deselected(items=slow)
        items[:] = [item for item in items if item.get_closest_marker("slow") is None]


@pytest.fixture(autouse=True)
def _sigint_raises_keyboard_interrupt() -> Iterator[None]:
    """Every test runs with Python's own SIGINT handler, so that a test of Ctrl-C (which
    sends itself SIGINT) also works where the shell started pytest with SIGINT ignored
    (a background job, ``pytest &``, inherits SIG_IGN); the handler found is restored."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    found = signal.getsignal(signal.SIGINT)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, found)


#: ulp budgets (after division by the condition number), as in rust/elliptic/tests/accuracy.rs
BUDGET = {"F": 4.0, "K": 4.0, "am": 4.0, "sn": 4.0, "cn": 4.0, "dn": 4.0,
          "E": 16.0, "Ec": 16.0, "eps": 16.0}


@dataclass(frozen=True)
class Reference:
    func: np.ndarray
    region: np.ndarray
    x: np.ndarray
    k: np.ndarray
    hi: np.ndarray
    lo: np.ndarray
    cond: np.ndarray


def load_reference() -> Reference:
    cols: list[list[str]] = [[] for _ in range(7)]
    with open(DATA / "elliptic_reference.tsv", encoding="ascii") as fh:
        header = None
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            fields = line.rstrip("\n").split("\t")
            if header is None:
                header = fields
                assert header == ["func", "region", "x", "k", "ref_hi", "ref_lo", "cond"]
                continue
            for c, v in zip(cols, fields, strict=True):
                c.append(v)
    f = lambda c: np.array([float(v) for v in c])  # noqa: E731
    return Reference(np.array(cols[0]), np.array(cols[1]), f(cols[2]), f(cols[3]),
                     f(cols[4]), f(cols[5]), f(cols[6]))


@pytest.fixture(scope="session")
def reference() -> Reference:
    return load_reference()


def ulp_error(y: np.ndarray, hi: np.ndarray, lo: np.ndarray, cond: np.ndarray) -> np.ndarray:
    """``|y - (hi + lo)| / ulp(hi) / max(1, cond)``; infinite references must match exactly."""
    y = np.asarray(y, dtype=np.float64)
    inf = np.isinf(hi)
    with np.errstate(invalid="ignore"):
        diff = np.abs((y - hi) - lo)
    spacing = np.spacing(np.abs(np.where(inf, 1.0, hi)))
    spacing = np.where(spacing == 0, math.ulp(0.0), spacing)
    err = diff / spacing / np.maximum(1.0, cond)
    err = np.where(inf, np.where(y == hi, 0.0, np.inf), err)
    return np.where(np.isfinite(y) | inf, err, np.inf)
