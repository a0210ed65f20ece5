"""The type 2 (brown) snap surface (paper Sect. 4.2, Fig. snap3d right) over the range its
curves are traced, and its packaged dataset: every sampled point is a snap point (a ray
from the origin through it snaps there), sections never seen lie on the surface within its
error estimate, and the file is regenerated line for line."""

from __future__ import annotations

import functools
import math
from importlib import resources

import numpy as np
import pytest
import snaprs
from hypothesis import given, settings
from hypothesis import strategies as st
from snaprs import _core

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


@functools.lru_cache(maxsize=1)
def dataset() -> np.ndarray:
    from snaprs.data import snap_surface_type2

    return snap_surface_type2()


@functools.lru_cache(maxsize=1)
def header() -> str:
    from snaprs.data import TYPE2_CSV

    text = resources.files("snaprs.data").joinpath(TYPE2_CSV).read_text(encoding="ascii")
    return "\n".join(ln for ln in text.splitlines() if ln.startswith("#"))


def test_the_packaged_dataset_covers_its_range_with_critical_states() -> None:
    data = dataset()
    assert len(data) >= 1000
    # the sections the header lists as missing have no rows (d = 0.045, 0.05 in the file
    # made on this branch: a node next to the yellow spot converged to another fold, see
    # docs/accuracy.md), the others are whole sections
    line = next(ln for ln in header().splitlines() if "missing sections:" in ln)
    missing = [float(x.split("=")[1]) for x in line.split(": ")[-1].split(", ") if "=" in x]
    assert not np.isin(data["d"], missing).any()
    assert data["d"].min() <= 0.02 + 1e-12 and data["d"].max() >= 0.70 - 1e-12
    # the octant p = 0, theta_A >= 0: theta_A in [pi, 2 pi), theta_S <= 0
    assert np.all(data["theta_A"] >= math.pi - 1e-12) and np.all(data["theta_A"] < 2 * math.pi)
    assert np.all(data["theta_S"] <= 0)
    assert np.all(data["residual"] < 1e-8)
    # each section: theta_A falls as |theta_S| grows, from the axis to the red spot on pi
    for d in np.unique(data["d"]):
        sec = data[data["d"] == d]
        order = np.argsort(-sec["theta_S"])
        assert np.all(np.diff(sec["theta_A"][order]) <= 1e-12), d
        assert sec["theta_S"][order][0] == 0.0
        assert abs(sec["theta_A"][order][-1] - math.pi) < 1e-10  # (12 digits in the file)
    ok = np.isfinite(data["energy_after"])
    assert ok.mean() > 0.8
    # the landing releases energy, and the strip turns over (snap type 2) away from the red
    # spot (within 10% of it, a weak snap next to the pitchfork, the landing's type is 1 by
    # the mean-rotation rule for most nodes: noted in docs/accuracy.md)
    assert np.all(data["energy_after"][ok] <= data["energy"][ok] + 1e-9)
    red = {d: -data["theta_S"][data["d"] == d].min() for d in np.unique(data["d"])}
    frac = -data["theta_S"] / np.array([red[d] for d in data["d"]])
    away = ok & (frac < 0.9)
    assert np.mean(data["snap_type"][away] == 2) > 0.97  # (0.987 in the file)


@settings(max_examples=3, deadline=None)
@given(k=st.integers(min_value=0, max_value=10**9))
def test_type2_dataset_points_are_snap_points(k: int) -> None:
    # a random critical condition of the file (not a spot: z in (0, 1)), at a random d of
    # its range; the ray from the origin through it, followed from the buckled start p = 0,
    # snaps there (the follow's snap to 1e-9 in tau, the point to its residual)
    data = dataset()
    inner = data[(data["theta_S"] < -1e-3) & (data["theta_A"] > math.pi + 1e-3)]
    row = inner[k % len(inner)]
    d, a, s = float(row["d"]), float(row["theta_A"]), float(row["theta_S"])
    path = snaprs.Path.AS([(d, 0.0, 0.0), (d, 1.05 * a, 1.05 * s)])
    snaps = [e for e in snaprs.follow(path, "buckled", p=0).events if e.kind == "snap"]
    assert snaps, (d, a, s)
    e = snaps[0]
    assert math.hypot(e.theta_A - a, e.theta_S - s) < 1e-7, (d, a, s, e.theta_A, e.theta_S)
    assert e.snap_type == 2


@functools.lru_cache(maxsize=1)
def small() -> snaprs.SnapSurface:
    """d in [0.30, 0.34] (the yellow spots, the critical state along a grey line) at tol
    1e-6, without landings."""
    return snaprs.snap_surface(2, d=[0.30, 0.32, 0.34], tol=1e-6, progress=False,
                               landing=False, max_rounds=1, threads=1)


def test_the_error_estimate_is_honest_on_held_back_sections() -> None:
    s = small()
    assert s.missing == ()
    worst = 0.0
    for sec in _core.surface_sections(2, [0.3137, 0.3291], 1e-9, landing=False, threads=1):
        assert sec["ok"], sec["message"]
        d = sec["d"]
        x = -np.asarray(sec["theta_S"])
        got = s.theta_A(np.full(len(x), d), x)
        est = s.error(np.full(len(x), d), x)
        inside = np.isfinite(got)
        assert inside.sum() >= len(got) - 1
        err = np.abs(got[inside] - np.asarray(sec["theta_A"])[inside])
        assert np.all(err <= est[inside] + 1e-10), (d, err.max(), est[inside].min())
        worst = max(worst, float(err.max()))
        # and not vacuous (one refinement round here: the interpolation in d across the
        # yellow-spot band d = 0.31 - 0.37 is the surface's hardest part, ~2e-4)
        assert float(np.median(est[inside])) < 1e3 * float(err.max()) + 1e-8
    assert worst > 0.0


def test_the_dataset_is_regenerated_line_for_line() -> None:
    from snaprs.data import TYPE2_CSV, _fmt
    from snaprs.surface import POINT_DTYPE, _assemble

    text = resources.files("snaprs.data").joinpath(TYPE2_CSV).read_text(encoding="ascii")
    lines = [ln for ln in text.splitlines() if not ln.startswith("#")]
    tol = float(next(ln for ln in text.splitlines() if "--tol" in ln)
                .split("--tol ")[1].split()[0])
    ds = sorted(set(dataset()["d"].tolist()))
    pick = [ds[len(ds) // 2]]
    secs = {x["d"]: x for x in _core.surface_sections(2, pick, tol, threads=1)}
    part = _assemble(2, tol, secs, {}, 0.0).points
    names = POINT_DTYPE.names or ()
    kinds = [POINT_DTYPE[n].str[1:] for n in names]
    mine = [",".join(_fmt(r[n], k) for n, k in zip(names, kinds, strict=True)) for r in part]
    theirs = [ln for ln in lines[1:] if float(ln.split(",")[0]) in pick]
    assert mine == theirs
