"""Shared test configuration: hypothesis profiles and the mpmath reference table."""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

DATA = Path(__file__).parent / "data"

# CI: deterministic examples and a fixed budget, so a rare example never blocks a landing.
settings.register_profile(
    "ci",
    derandomize=True,
    max_examples=150,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
# local default: more (random) examples; every failure found becomes a regression test.
settings.register_profile(
    "dev", max_examples=2000, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile(
    "ci" if os.environ.get("CI") == "true" else os.environ.get("SNAPRS_HYPOTHESIS", "dev")
)

#: hypothesis examples for tests that enumerate equilibria (~0.3 s an example today)
SLOW_EXAMPLES = 12 if os.environ.get("CI") == "true" else 60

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
