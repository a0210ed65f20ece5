"""Accuracy of the vectorised API against the committed mpmath table, region by region."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import BUDGET, Reference, ulp_error
from snaprs import special as sp

FUNCS = ["F", "E", "K", "Ec", "sn", "cn", "dn", "am", "eps"]


def evaluate(func: str, x: np.ndarray, k: np.ndarray) -> np.ndarray:
    if func == "F":
        return np.asarray(sp.ellipf(x, k=k))
    if func == "E":
        return np.asarray(sp.ellipeinc(x, k=k))
    if func == "K":
        return np.asarray(sp.ellipk(k=k))
    if func == "Ec":
        return np.asarray(sp.ellipe(k=k))
    if func == "eps":
        return np.asarray(sp.jacobi_epsilon(x, k=k))
    sn, cn, dn, am = sp.ellipj(x, k=k)
    return np.asarray({"sn": sn, "cn": cn, "dn": dn, "am": am}[func])


@pytest.mark.parametrize("func", FUNCS)
def test_every_region_within_budget(reference: Reference, func: str) -> None:
    sel = reference.func == func
    assert sel.sum() >= 50, f"too few reference rows for {func}"
    y = evaluate(func, reference.x[sel], reference.k[sel])
    assert not np.isnan(y).any()
    err = ulp_error(y, reference.hi[sel], reference.lo[sel], reference.cond[sel])
    regions = reference.region[sel]
    report = {r: float(err[regions == r].max()) for r in np.unique(regions)}
    bad = err > BUDGET[func]
    assert not bad.any(), (
        f"{func}: {bad.sum()} points over {BUDGET[func]} ulp; peak per region {report}; "
        f"first: x={reference.x[sel][bad][:5]}, k={reference.k[sel][bad][:5]}"
    )


@pytest.mark.parametrize("func", ["F", "E", "sn", "eps"])
def test_shared_modulus_path_matches_per_point_path(reference: Reference, func: str) -> None:
    # one modulus for a whole array uses precomputed complete integrals: must be bitwise equal
    sel = reference.func == func
    x, k = reference.x[sel], reference.k[sel]
    for kv in np.unique(k)[:12]:
        xs = x[k == kv]
        shared = evaluate(func, xs, np.array(kv))
        per_point = evaluate(func, xs, np.full(xs.shape, kv))
        assert np.array_equal(shared.view(np.int64), per_point.view(np.int64))
