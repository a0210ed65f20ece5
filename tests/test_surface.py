"""The universal snap surfaces (paper Sect. 4.2, Fig. snap3d), their packaged dataset and
command, checked against independent computations: followed paths, the traced curves of
the other octants, the closed-form red spots, and sections held back from the surface."""

from __future__ import annotations

import concurrent.futures as cf
import functools
import math

import numpy as np
import pytest
import snaprs
from hypothesis import given, settings
from hypothesis import strategies as st
from snaprs import _core
from snaprs.special import ellipe, ellipk

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


@functools.lru_cache(maxsize=4)
def surface(kind: int) -> snaprs.SnapSurface:
    """A small surface: d in [0.40, 0.50] (type 1, tol 1e-6) or [0.42, 0.44] (type 2, tol
    1e-4: type 2 is smooth there; see docs/accuracy.md for where it is not)."""
    if kind == 1:
        return snaprs.snap_surface(1, d=[0.40, 0.45, 0.50], tol=1e-6, progress=False)
    return snaprs.snap_surface(2, d=[0.42, 0.44], tol=1e-4, progress=False,
                               landing=False, max_rounds=1)


def _null_moment_theta_A(d: float) -> float:
    """The type 1 red spot in closed form (Sect. 4.3): a full period of the inflectional
    elastica with null end curvatures, chord 2E(eta)/K(eta) - 1 = d, theta_A = 2 arcsin eta
    (bisection on eta, independent of the Rust solver)."""
    lo, hi = 1e-9, 0.9089
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if 2 * ellipe(k=mid) / ellipk(k=mid) - 1 > d:
            lo = mid
        else:
            hi = mid
    return 2 * math.asin(0.5 * (lo + hi))


def test_the_surface_evaluates_where_it_is_and_nowhere_else() -> None:
    s = surface(1)
    assert s.missing == ()
    x = s.red_spot(0.43)
    v = s.theta_S(0.43, 0.5 * x)
    assert isinstance(v, float) and 0 < v < math.pi
    # vectorised, broadcast, the shifting rule and the mirror in theta_A
    a = np.array([0.0, 0.3 * x, 0.9 * x, 1.01 * x])
    got = s.theta_S(0.43, a)
    assert got.shape == (4,) and np.isnan(got[3]) and np.all(np.diff(got[:3]) < 0)
    assert np.array_equal(s.theta_S(0.43, -a), got, equal_nan=True)
    assert np.allclose(s.theta_S(0.43, a + 2 * math.pi), got, rtol=1e-12, atol=1e-12,
                       equal_nan=True)
    assert math.isnan(s.theta_S(0.39, 0.1)) and math.isnan(s.theta_S(0.51, 0.1))
    assert 0 < s.error(0.43, 0.5 * x) < 1e-5
    with pytest.raises(snaprs.DomainError, match="type 2"):
        s.theta_A(0.43, 0.1)
    with pytest.raises(snaprs.DomainError, match="kind"):
        snaprs.snap_surface(3)
    with pytest.raises(snaprs.DomainError, match="argument d"):
        snaprs.snap_surface(1, d=[1.2])


def test_the_red_spots_sit_where_the_closed_form_puts_them() -> None:
    s = surface(1)
    for d in (0.40, 0.425, 0.4625, 0.5):
        assert abs(s.red_spot(d) - _null_moment_theta_A(d)) < 1e-8, d
        # and the surface meets theta_S = 0 there
        assert s.theta_S(d, s.red_spot(d)) < 1e-6


def test_the_error_estimate_is_honest_on_held_back_points() -> None:
    # sections at d the surface never saw, solved on their own; every node within the
    # estimate (the estimate is an upper bound, so also not absurdly loose)
    s = surface(1)
    held = [0.4111, 0.4379, 0.4833]
    worst = 0.0
    for sec in _core.surface_sections(1, held, 1e-9, landing=False, threads=1):
        assert sec["ok"]
        d = sec["d"]
        got = s.theta_S(np.full(len(sec["z"]), d), sec["theta_A"])
        est = s.error(np.full(len(sec["z"]), d), sec["theta_A"])
        inside = np.isfinite(got)
        assert inside.sum() >= len(got) - 1
        err = np.abs(got[inside] - sec["theta_S"][inside])
        assert np.all(err <= est[inside] + 1e-10), (d, err.max(), est[inside].min())
        worst = max(worst, float(err.max()))
    assert worst < s.tol


@settings(max_examples=3, deadline=None)
@given(u=st.floats(0.15, 0.85), dd=st.floats(0.405, 0.495))
def test_type1_points_are_snap_points(u: float, dd: float) -> None:
    # the ray from the origin through the sampled point (d, theta_A, theta_S) snaps there
    s = surface(1)
    a = u * s.red_spot(dd)
    v = s.theta_S(dd, a)
    path = snaprs.Path.AS([(dd, 0.0, 0.0), (dd, 1.1 * a, 1.1 * v)])
    snaps = [e for e in snaprs.follow(path, "buckled", p=0).events if e.kind == "snap"]
    assert snaps, (dd, a, v)
    e = snaps[0]
    assert abs(e.theta_A - a) < 1e-6 * max(1.0, a) * 20 and abs(e.theta_S - v) < 2e-5
    # the snap point lies on the surface to its estimate (+ the follow's tau tolerance)
    assert abs(s.theta_S(dd, e.theta_A) - e.theta_S) <= s.error(dd, e.theta_A) + 1e-8
    assert e.snap_type == 1


@settings(max_examples=2, deadline=None)
@given(u=st.floats(0.2, 0.8), dd=st.floats(0.421, 0.439))
def test_type2_points_are_snap_points(u: float, dd: float) -> None:
    s = surface(2)
    assert s.missing == ()
    x = u * s.red_spot(dd)  # |theta_S|
    a = s.theta_A(dd, x)
    assert math.pi < a < 2 * math.pi
    path = snaprs.Path.AS([(dd, 0.0, 0.0), (dd, 1.05 * a, -1.05 * x)])
    snaps = [e for e in snaprs.follow(path, "buckled", p=0).events if e.kind == "snap"]
    assert snaps
    e = snaps[0]
    assert e.snap_type == 2
    assert abs(s.theta_A(dd, abs(e.theta_S)) - e.theta_A) <= s.error(dd, e.theta_S) + 1e-8


def test_the_other_octants_follow_by_the_mirror_symmetries() -> None:
    # the curves of both p and both sides traced on their own (snap_curves): each point
    # mirrored into the octant p = 0, theta_A >= 0 lies on the surface
    s = surface(1)
    for d in (0.42, 0.47):
        c = snaprs.snap_curves(d, type2=False, threads=1)
        for cu in c.of(type=1):
            a, v = np.abs(cu.theta_A), np.abs(cu.theta_S)
            keep = a < 0.98 * s.red_spot(d)
            got = s.theta_S(np.full(keep.sum(), d), a[keep])
            tol = s.error(np.full(keep.sum(), d), a[keep]) + 1e-9
            assert np.all(np.abs(got - v[keep]) <= tol), (d, cu.p)
            assert np.all(np.sign(cu.theta_S[keep]) == (1 if cu.p == 0 else -1))


def test_the_surface_is_continuous_in_d() -> None:
    s = surface(1)
    dd = np.linspace(0.40, 0.50, 2001)
    for a in (0.0, 0.5, 1.0):
        v = s.theta_S(dd, np.full_like(dd, a))
        assert np.all(np.isfinite(v))
        # a jump J between sections would show as J in the second differences; the
        # smooth part gives ~ v'' h^2 ~ 1e-8
        assert np.max(np.abs(np.diff(v, 2))) < 1e-7
    # and the sections themselves: the nodes next to each other in d are close
    pts = s.points[s.points["theta_A"] == 0.0]
    assert np.max(np.abs(np.diff(pts["theta_S"]))) < 20 * np.max(np.diff(pts["d"]))


def test_the_limits_of_type1() -> None:
    # d -> 0: the section flattens onto theta_S = 0 over |theta_A| <= 0.726 pi; d -> 1:
    # it shrinks to the origin, theta_A^bif ~ 2 sqrt(1 - d)
    secs = {x["d"]: x for x in _core.surface_sections(1, [0.02, 0.04, 0.97, 0.98], 1e-4,
                                                     landing=False, threads=1)}
    x0 = 2 * secs[0.02]["x_max"] - secs[0.04]["x_max"]
    assert abs(x0 / math.pi - 0.726) < 2e-3
    s0 = [float(np.max(secs[d]["theta_S"])) for d in (0.02, 0.04)]
    assert s0[0] < 0.2 and abs(s0[1] / s0[0] - 2) < 0.1  # theta_S at the cusp ~ d
    for d in (0.97, 0.98):
        assert abs(secs[d]["x_max"] / math.sqrt(1 - d) - 2) < 0.02
        assert np.max(secs[d]["theta_S"]) < 2.1 * math.sqrt(1 - d)


def test_the_limit_of_type2_at_small_d() -> None:
    # d -> 0: type 2 on theta_S ~ 0, |theta_A| in [1, 1.726] pi
    sec = _core.surface_sections(2, [0.02], 1e-4, landing=False, threads=1)[0]
    assert sec["ok"], sec["message"]
    assert sec["x_max"] < 0.3  # |theta_S| of the red spot
    assert abs(np.max(sec["theta_A"]) / math.pi - 1.726) < 0.01


def test_executors_give_the_same_surface_bit_for_bit() -> None:
    kw = dict(d=[0.5, 0.55], tol=1e-4, max_rounds=1, progress=False, landing=True)
    local = snaprs.snap_surface(1, threads=1, **kw)  # type: ignore[arg-type]
    with cf.ThreadPoolExecutor(2) as ex:
        threads = snaprs.snap_surface(1, executor=ex, **kw)  # type: ignore[arg-type]
    with cf.ProcessPoolExecutor(2) as ex:
        procs = snaprs.snap_surface(1, executor=ex, **kw)  # type: ignore[arg-type]
    for other in (threads, procs):
        assert other.points.tobytes() == local.points.tobytes()
        assert np.array_equal(other.d, local.d)
        assert all(np.array_equal(a, b)
                   for a, b in zip(other.coefficients, local.coefficients, strict=True))


def test_files_round_trip(tmp_path: object) -> None:
    import pathlib
    import pickle

    s = surface(1)
    p = pathlib.Path(str(tmp_path))
    s.to_npz(str(p / "s.npz"))
    back = snaprs.SnapSurface.from_npz(str(p / "s.npz"))
    assert back.points.tobytes() == s.points.tobytes()
    assert back.theta_S(0.43, 0.4) == s.theta_S(0.43, 0.4)
    again = pickle.loads(pickle.dumps(s))
    assert again.theta_S(0.43, 0.4) == s.theta_S(0.43, 0.4)
    s.to_csv(str(p / "s.csv"))
    from snaprs.data import read_points_csv

    rows = read_points_csv(str(p / "s.csv"))
    assert len(rows) == len(s.points)
    assert np.allclose(rows["theta_S"], s.points["theta_S"], rtol=1e-11, atol=1e-13)
    secs = s.sections(d=[0.45], theta_A=[0.5], theta_S=[0.5])
    assert [x.plane for x in secs] == ["d", "theta_A", "theta_S"]
    assert all(len(x.x) > 10 for x in secs)
    # the constant-theta_S section inverts the surface
    x = secs[2]
    assert np.allclose(s.theta_S(x.x, x.y), 0.5, atol=1e-9)


def test_the_packaged_dataset() -> None:
    from snaprs.data import TYPE1_CSV, snap_surface_type1

    data = snap_surface_type1()
    assert len(data) >= 2000
    assert set(data.dtype.names or ()) >= {"d", "theta_A", "theta_S", "m", "p", "energy",
                                           "energy_after", "residual"}
    assert data["d"].min() <= 0.02 + 1e-12 and data["d"].max() >= 0.98 - 1e-12
    assert np.all(data["theta_A"] >= 0) and np.all(data["theta_S"] >= 0)
    assert np.all(data["residual"] < 1e-8)
    ok = np.isfinite(data["energy_after"])
    # the landing releases energy, and type 1 lands on the other buckled shape
    assert ok.mean() > 0.9
    assert np.all(data["energy_after"][ok] <= data["energy"][ok] + 1e-9)
    # regenerated: two sections of the file, solved again, give the same lines
    from importlib import resources

    text = resources.files("snaprs.data").joinpath(TYPE1_CSV).read_text(encoding="ascii")
    lines = [ln for ln in text.splitlines() if not ln.startswith("#")]
    tol = float(next(ln for ln in text.splitlines() if "--tol" in ln)
                .split("--tol ")[1].split()[0])
    ds = sorted(set(data["d"].tolist()))
    pick = [ds[len(ds) // 3], ds[2 * len(ds) // 3]]
    from snaprs.data import _fmt
    from snaprs.surface import POINT_DTYPE, _assemble

    secs = {x["d"]: x for x in _core.surface_sections(1, pick, tol, threads=1)}
    part = _assemble(1, tol, secs, {}, 0.0).points
    names = POINT_DTYPE.names or ()
    kinds = [POINT_DTYPE[n].str[1:] for n in names]
    mine = [",".join(_fmt(r[n], k) for n, k in zip(names, kinds, strict=True)) for r in part]
    theirs = [ln for ln in lines[1:] if float(ln.split(",")[0]) in pick]
    assert mine == theirs


def test_the_command(tmp_path: object, capsys: pytest.CaptureFixture[str]) -> None:
    import json
    import pathlib

    from snaprs.cli import main

    out = pathlib.Path(str(tmp_path))
    argv = ["surface", "--kind", "1", "--tol", "1e-3", "--d", "0.5", "0.55", "--max-rounds",
            "1", "--threads", "1", "--no-progress", "--csv", str(out / "a.csv"), "-o",
            str(out / "a.png"), "--json"]
    assert main(argv) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["sections"] == 3 and doc["points"] > 20 and doc["missing"] == []
    assert (out / "a.png").read_bytes()[:4] == b"\x89PNG"
    first = (out / "a.csv").read_bytes()
    # the same command writes the same bytes (with 2 threads too)
    argv[argv.index("--threads") + 1] = "2"
    argv[argv.index("--csv") + 1] = str(out / "b.csv")
    assert main(argv) == 0
    assert (out / "b.csv").read_bytes() == first


def test_the_benchmark_stage_runs() -> None:
    from snaprs._bench.surfaces import bench_surfaces, print_surfaces

    r = bench_surfaces(tols=(1e-3,), threads=(1,), landing=False, d=(0.5, 0.55))
    (row,) = r["rows"]
    assert row["sections"] >= 3 and row["points"] > 20
    assert r["eval_scalar_us"] > 0
    print_surfaces(r)
