"""The benchmarks run end to end on tiny sizes (their figures are not checked here)."""

from __future__ import annotations

import math

from snaprs import _bench as bench


def test_bench_equilibria_smoke() -> None:
    r = bench.bench_equilibria(n_single=3, n_batch=8, threads=2, n_sweep=2)
    assert r["batch_points"] == 8 and r["max_residual"] < 1e-10
    assert [row["resolution"] for row in r["sweep"]] == [8, 12, 16, 24, 32]
    for row in r["sweep"]:
        assert math.isfinite(row["us_per_point"]) and row["missed_vs_2x"] >= 0


def test_bench_stability_smoke() -> None:
    r = bench.bench_stability(n_points=3)
    assert r["equilibria"] > 0 and len(r["grid"]) == 16
    assert r["default_misclassified"] >= 0 and r["galerkin_us_per_equilibrium"] > 0


def test_bench_maps_smoke() -> None:
    r = bench.bench_maps(resolutions=(9,), threads=(1,), finer_up_to=9, exact_up_to=9)
    (row,) = r["rows"]
    assert row["resolution"] == 9 and row["seconds_1t"] > 0
    assert row["differ_from_every_point"] >= 0 and row["shared_points_differing"] >= 0
    assert 0 <= row["area_error"] <= 1


def test_bench_paths_smoke() -> None:
    r = bench.bench_paths(repeat=1, curve_points=50, quick=True)
    (row,) = r["rows"]
    assert row["ms"] > 0 and row["steps"] > 2 and row["tau_error"] < 1e-8
    assert row["energy_release"] > 1.0
    (c,) = r["curves"]
    assert c["seconds"] > 0 and c["curves"] >= 2 and c["points"] == 50 * c["curves"]


def test_bench_scenes_smoke() -> None:
    r = bench.bench_scenes(quick=True)
    (row,) = r["grid"]
    assert row["s_per_T"] > 0 and row["steps"] > 0 and row["scipy_band_s"] > 0
    assert r["ellipkinc_s"] > 0 and row["x_ellipkinc"] == row["cpu"] / r["ellipkinc_s"]
    (c,) = r["cycles"]
    assert c["seconds"] > 0 and c["qs_theta_S"] > 0
    assert c["x_ellipkinc"] > 0 and c["follow_cpu_ms"] >= 0 and c["snaps"] == 2
    (q,) = r["quasi_static"]
    assert q["scene"] == "exp_a_qs" and q["ms"] > 0 and q["x_ellipkinc"] > 0
