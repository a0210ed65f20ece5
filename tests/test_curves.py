"""Snap curves at fixed d and their red and yellow spots (paper Sects. 4.1 and 4.3)."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import snaprs
from conftest import SLOW_EXAMPLES
from hypothesis import given, settings
from hypothesis import strategies as st


@functools.lru_cache(maxsize=16)
def curves(d: float) -> snaprs.SnapCurves:
    return snaprs.snap_curves(d)


def _distance_to(curve: snaprs.SnapCurve, a: float, s: float) -> float:
    """Distance from (a, s) to the polyline of the curve."""
    pa, ps = curve.theta_A, curve.theta_S
    best = math.inf
    for k in range(len(pa) - 1):
        x0, y0, x1, y1 = pa[k], ps[k], pa[k + 1], ps[k + 1]
        dx, dy = x1 - x0, y1 - y0
        t = 0.0 if dx == dy == 0 else min(max(((a - x0) * dx + (s - y0) * dy)
                                              / (dx * dx + dy * dy), 0.0), 1.0)
        best = min(best, math.hypot(a - x0 - t * dx, s - y0 - t * dy))
    return best


@settings(max_examples=max(3, SLOW_EXAMPLES // 3))
@given(d=st.sampled_from([0.15, 0.25, 0.35, 0.45, 0.55, 0.65, 0.75]),
       k=st.integers(min_value=0, max_value=10_000))
def test_the_curves_obey_the_mirror_symmetries(d: float, k: int) -> None:
    # eqn mirrorconds, each p traced on its own: theta_A -> -theta_A keeps p for an even m
    # of the critical state and flips it for an odd m; (theta_A, theta_S) -> (-theta_A,
    # -theta_S) flips p; the curves of a type map onto each other
    c = curves(d)
    for curve in c.of(type=1):
        i = k % len(curve.theta_A)
        a, s, m = curve.theta_A[i], curve.theta_S[i], int(curve.m[i])
        p_b = curve.p if m % 2 == 0 else 1 - curve.p
        for (ma, ms, p) in ((-a, s, p_b), (-a, -s, 1 - curve.p)):
            (target,) = c.of(type=1, p=p)
            assert _distance_to(target, ma, ms) < 5e-3, (d, a, s, m)


@pytest.mark.parametrize("d", [0.2, 0.4, 0.6])
def test_red_spots_of_type_1_lie_on_theta_s_0_with_null_end_moments(d: float) -> None:
    # Fig. bifurcation1: the pitchfork at the red spot, the m = 1 state with null
    # curvature at both ends; the yellow spot is the cusp on theta_A = 0
    c = curves(d)
    red1 = [s for s in c.red if s.type == 1]
    assert len(red1) == 4
    for s in red1:
        assert s.theta_S == 0.0 and abs(s.state.M_0) < 1e-6 and abs(s.state.M_l) < 1e-6
        assert s.state.m == 1 and s.state.stability().stable
    yellow1 = [s for s in c.yellow if s.type == 1]
    assert len(yellow1) == 2 and all(s.theta_A == 0.0 for s in yellow1)
    # the paper's response at d = 0.4 (Fig. fig_mom3D): the symmetric snap at 1.621
    if d == 0.4:
        assert abs(yellow1[0].theta_S) == pytest.approx(1.621, abs=5e-4)
        assert abs(red1[0].theta_A) == pytest.approx(1.6637943, abs=1e-6)


def test_red_spots_of_type_2_lie_on_theta_a_pi() -> None:
    c = curves(0.4)
    red2 = [s for s in c.red if s.type == 2]
    assert len(red2) == 4
    for s in red2:
        assert abs(abs(s.theta_A) - math.pi) < 1e-9
        # the symmetric loop of Fig. bifurcation2: M_0 = M_l
        assert s.state.M_0 == pytest.approx(s.state.M_l, rel=1e-4)
        assert abs(s.theta_S) == pytest.approx(2.5450125, abs=1e-5)


def test_yellow_spots_on_type_2_only_at_small_d() -> None:
    # Sect. 4.3: yellow spots on the type 2 curve (theta_S = 0) only for d <= 0.369 (the
    # paper's value; snaprs.curves.yellow_threshold() finds 0.36994, docs/yellow_spots.md)
    assert [s for s in curves(0.2).yellow if s.type == 2]
    assert not [s for s in curves(0.45).yellow if s.type == 2]


def test_the_paper_limits() -> None:
    # d -> 0: type 1 tends to theta_S = 0, |theta_A| <~ 0.726 pi; d -> 1: it shrinks to
    # the origin
    small = snaprs.snap_curves(0.02, type2=False)
    red = max(abs(s.theta_A) for s in small.red if s.type == 1)
    assert 0.70 * math.pi < red < 0.7276 * math.pi
    assert max(np.max(np.abs(c.theta_S)) for c in small.of(type=1)) < 0.2
    assert small.missing == ()
    large = snaprs.snap_curves(0.98, type2=False)
    radius = max(np.max(np.hypot(c.theta_A, c.theta_S)) for c in large.of(type=1))
    assert radius < 0.3


def test_threads_and_bad_input() -> None:
    a = snaprs.snap_curves(0.3, threads=1, type2=False)
    b = snaprs.snap_curves(0.3, threads=2, type2=False)
    for x, y in zip(a.curves, b.curves, strict=True):
        assert np.array_equal(x.theta_A, y.theta_A) and np.array_equal(x.theta_S, y.theta_S)
    for kw, arg in (({"d": 0.0}, "d"), ({"d": math.nan}, "d"), ({"d": 0.5, "spacing": 0.0},
                                                                 "spacing")):
        with pytest.raises(snaprs.DomainError, match=f"argument {arg}"):
            snaprs.snap_curves(**kw)  # type: ignore[arg-type]


def test_resampled_curves_have_the_points_asked_for(tmp_path) -> None:
    c = snaprs.snap_curves(0.5, points=200)
    assert all(len(x.theta_A) == 200 for x in c.curves) and c.missing == ()
    ax = c.plot(wrap=True)
    ax.figure.savefig(tmp_path / "c.png")
    assert (tmp_path / "c.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("d", [0.3, 0.6])
def test_every_snap_lies_on_the_snap_curve_of_its_type(d: float) -> None:
    # rays from the origin, both buckled starts: each snap's type (from the landing) is
    # the type of the traced curve it lies on (two independent computations)
    c = snaprs.snap_curves(d, points=2000)
    seen = set()
    for p in (0, 1):
        for ang in np.linspace(-math.pi, math.pi, 7)[:-1] + 0.5:
            path = snaprs.Path.AS([(d, 0.0, 0.0), (d, 6 * math.cos(ang), 6 * math.sin(ang))])
            for e in snaprs.follow(path, "buckled", p=p).events:
                if e.kind != "snap":
                    continue
                assert e.snap_type in (1, 2), e.landing_error
                dist = min(_distance_to(x, e.theta_A, e.theta_S) for x in c.of(type=e.snap_type))
                assert dist < 2e-3, (d, e.theta_A, e.theta_S, e.snap_type)
                seen.add(e.snap_type)
    assert seen == {1, 2}


@pytest.mark.parametrize("d", [0.93125, 0.94, 0.97125])
def test_the_type_1_cusp_is_the_symmetric_snap_of_the_followed_branch(d: float) -> None:
    """Regression (found by the surface's held-back sections): for d >~ 0.93 the solve on
    theta_A = 0 from the symmetric guess converged to a second critical state of the
    symmetric branch ~4e-3 above the snap; the cusp must be where the branch followed
    from the buckled start along theta_A = 0 loses stability."""
    c = snaprs.snap_curves(d, type2=False)
    b = snaprs.follow(snaprs.Path.AS([(d, 0.0, 0.0), (d, 0.0, 1.9)]), "buckled", p=0)
    snap = next(e for e in b.events if e.kind == "snap")
    ys = sorted(y.theta_S for y in c.yellow if y.type == 1)
    assert ys[-1] == pytest.approx(snap.theta_S, abs=1e-8)
    assert ys[0] == pytest.approx(-snap.theta_S, abs=1e-8)
