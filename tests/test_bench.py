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
    for f in r["follow_steps"]:  # none from an installed wheel (no scenes/ directory)
        assert f["steps"] > 2 and f["ms_per_step"] > 0


def test_every_timing_figure_is_found_in_its_unit() -> None:
    # the yardstick table (issue 15) converts each timing of a stage's result by the unit
    # its key names; counts, errors and scipy's own figures are not timings
    from snaprs._bench.common import _timings

    r = {"median_us_per_point": 2.0, "batch_points_per_s": 4.0, "scipy_ns": 5.0,
         "max_residual": 1e-13, "rows": [{"resolution": 8, "seconds_1t": 1.5, "found": 3,
                                          "s_per_T": 0.25, "follow_ms": 7.0}]}
    assert dict(_timings(r)) == {
        "median_us_per_point": 2e-6, "batch_points_per_s": 0.25,
        "rows[resolution=8] seconds_1t": 1.5, "rows[resolution=8] s_per_T": 0.25,
        "rows[resolution=8] follow_ms": 7e-3}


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
