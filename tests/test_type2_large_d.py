"""Type 2 snap curves at large d (paper Sect. 4.1, 4.3; issue 13 Sect. 1), where the snapping
states are tight loops leaving a clamp: each curve traced from theta_S = 0 to its red spot on
|theta_A| = pi, its points exact critical equilibria, and the snap of a followed straight path
where the traced curve's critical state puts it."""

from __future__ import annotations

import functools
import math

import mpmath
import numpy as np
import pytest
import snaprs
from snaprs import Path, follow


@functools.cache
def _curves(d: float) -> snaprs.SnapCurves:
    return snaprs.snap_curves(d)


def _half_period_theta_s(d: float) -> float:
    """|theta_S| of the half period with null curvature at both ends on the reversed
    resultant, 2 arcsin(eta) with 1 - 2E(eta)/K(eta) = d (mpmath, in x = -ln(1 - eta)): the
    state the type 2 red spot tends to as d -> 1."""
    mpmath.mp.dps = 40

    def f(x: mpmath.mpf) -> mpmath.mpf:
        m = (1 - mpmath.e ** (-x)) ** 2
        return 1 - 2 * mpmath.ellipe(m) / mpmath.ellipk(m) - d

    eta = 1 - mpmath.e ** (-mpmath.findroot(f, 20))
    return float(2 * mpmath.asin(eta))


def _check_complete(d: float, red_tol: float) -> snaprs.SnapCurves:
    r = _curves(d)
    assert r.missing == ()
    reds = [s for s in r.red if s.type == 2]
    # one red spot at each end on |theta_A| = pi: both p, both sides
    assert len(reds) == 4
    assert {(s.p, math.copysign(1.0, s.theta_A)) for s in reds} == {
        (p, s) for p in (0, 1) for s in (1.0, -1.0)}
    want = _half_period_theta_s(d)
    for s in reds:
        assert abs(s.theta_A) == math.pi
        m0, ml = s.state.M_0, s.state.M_l
        assert abs(m0 - ml) < 1e-6 * max(abs(m0), 1.0)  # symmetric (mirror b with the shift)
        assert max(abs(x) for x in s.state.residual) < 1e-9
        # the same |theta_S| on all four, next to the half period (exponentially in 1/(1-d))
        assert abs(abs(s.theta_S) - abs(reds[0].theta_S)) < 1e-9
        assert abs(want - abs(s.theta_S)) < red_tol
    for p in (0, 1):
        curves = r.of(2, p)
        assert {np.sign(c.theta_A[0]) for c in curves} == {1.0, -1.0}
        for c in curves:
            # from theta_S = 0 (next to |theta_A| = 2 pi) to |theta_A| = pi, no gap
            ends = sorted([(abs(c.theta_A[0]), c.theta_S[0]), (abs(c.theta_A[-1]), c.theta_S[-1])])
            assert ends[0][0] == math.pi
            assert ends[1][1] == 0.0 and abs(ends[1][0] - 2.0 * math.pi) < 2e-3
            gaps = np.hypot(np.diff(c.theta_A), np.diff(c.theta_S))
            assert gaps.max() < 0.1  # twice the target spacing
            for st in c.states[:: max(1, len(c.states) // 10)]:
                assert max(abs(x) for x in st.residual) < 1e-9
            # the d -> 1 limit |theta_S| = 2 pi - |theta_A|, closer as d grows
            off = np.abs(np.abs(c.theta_A) + np.abs(c.theta_S) - 2.0 * math.pi)
            assert off.max() < 0.6 * (1.0 - d) + 0.02
    return r


def _followed_snap_on_curve(d: float, r: snaprs.SnapCurves, p: int, side: float) -> None:
    """follow along the straight path from the origin through a traced vertex (an exact
    critical state, solved on its own normal) snaps there: to 1e-8."""
    c = next(c for c in r.of(2, p) if np.sign(c.theta_A[0]) == side)
    k = len(c.theta_A) // 2
    q = np.array([c.theta_A[k], c.theta_S[k]])
    end = 1.05 * q
    b = follow(Path.AS([(d, 0.0, 0.0), (d, float(end[0]), float(end[1]))]), "buckled", p=p)
    ev = next(e for e in b.events if e.kind == "snap")
    assert ev.tau_critical is not None
    hit = ev.tau_critical * end
    # the vertex need not lie on this ray's snap exactly: the ray through it meets the
    # curve there, so the two agree to the accuracy of the two critical solves
    assert float(np.hypot(*(hit - q))) < 1e-8


def test_type_2_at_d_0_8_ends_at_four_red_spots_and_the_followed_ray_snaps_on_it():
    r = _check_complete(0.8, 3e-5)
    _followed_snap_on_curve(0.8, r, 0, 1.0)


@pytest.mark.slow
@pytest.mark.parametrize("d,red_tol", [(0.78, 1e-4), (0.85, 2e-6)])
def test_type_2_is_traced_completely_at_large_d(d: float, red_tol: float):
    r = _check_complete(d, red_tol)
    _followed_snap_on_curve(d, r, 1, -1.0)
