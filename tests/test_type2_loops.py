"""Type 2 snaps of tight loops leaving a clamp at large d (paper Sect. 4.1; issue 13 Sect. 1):
located by the critical condition in a parametrisation regular at the window edge, not by
the threshold of the stability verdict."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import snaprs
from snaprs import Path, follow


@functools.cache
def _curves_08() -> snaprs.SnapCurves:
    return snaprs.snap_curves(0.8)


def _snap(d: float, theta_s: float, theta_a_end: float, p: int = 0):
    path = Path.AS([(d, 0.0, 0.0), (d, 0.0, theta_s), (d, theta_a_end, theta_s)])
    b = follow(path, "buckled", p=p)
    snaps = [e for e in b.events if e.kind == "snap"]
    assert snaps, "a snap"
    return path, snaps[0]


def test_the_loop_leaving_a_clamp_at_d_0_85_snaps_at_the_fold_of_its_end_amplitude():
    # d = 0.85 from the buckled p = 0 state: theta_S 0 -> -0.5 at theta_A = 0, then
    # theta_A up: the critical state is a tight loop (v ~ 16) whose end moment at s = 0
    # vanishes (to ~1e-5 B/l: the fold sits 1.6e-9 in tau inside its family's window)
    _, ev = _snap(0.85, -0.5, 6.5)
    assert ev.tau_critical is not None and ev.critical is not None
    # the bisection's last stable step is the branch continued up to the critical point
    assert 0.0 < ev.tau_critical - ev.tau <= 1e-9
    assert ev.tau_upper >= ev.tau_critical
    assert ev.theta_A == pytest.approx(5.76133476, abs=1e-7)
    assert ev.theta_S == pytest.approx(-0.5, abs=1e-12)
    c = ev.critical
    assert abs(c.M_0) < 1e-4 < 10.0 < abs(c.M_l)
    assert max(abs(r) for r in c.residual) < 1e-9
    assert c.k_complement < 1e-5  # next to the separatrix: a tight loop
    # type 2 lies beyond |theta_A| = pi, next to the d -> 1 limit |theta_S| = 2 pi - |theta_A|
    assert abs(ev.theta_A + abs(ev.theta_S) - 2.0 * math.pi) < 0.05


@pytest.mark.parametrize("d,theta_s", [(0.8, -0.4), (0.9, -0.6), (0.95, -0.3)])
def test_loops_leaving_a_clamp_snap_at_the_condition(d: float, theta_s: float):
    # the snap is where the condition puts it: the branch continued to within 1e-9 in tau
    # of the critical point, whose state has a null end moment next to the separatrix
    _, ev = _snap(d, theta_s, 6.5)
    assert ev.tau_critical is not None
    assert 0.0 <= ev.tau_critical - ev.tau <= 1e-8
    c = ev.critical
    assert min(abs(c.M_0), abs(c.M_l)) < 1e-3
    assert max(abs(r) for r in c.residual) < 1e-9
    assert abs(ev.theta_A) > math.pi
    # closer to |theta_S| = 2 pi - |theta_A| as d grows (Sect. 4.1, the d -> 1 list)
    assert abs(abs(ev.theta_A) + abs(ev.theta_S) - 2.0 * math.pi) < 0.6 * (1.0 - d) + 0.02


def test_type_2_at_d_0_8_is_traced_and_the_followed_snap_lies_on_it():
    """d = 0.8: the type 2 curves of both p are traced on both sides (no `missing`), their
    states are exact critical equilibria, and the snap of the loop leaving a clamp found
    by `follow` lies on the traced p = 0 curve (to the chord error of its points)."""
    r = _curves_08()
    assert r.missing == ()
    for p in (0, 1):
        sides = {np.sign(c.theta_A[0]) for c in r.of(2, p)}
        assert sides == {1.0, -1.0}
    for c in r.of(2):
        for st in c.states[:: max(1, len(c.states) // 8)]:
            assert max(abs(x) for x in st.residual) < 1e-9
    _, ev = _snap(0.8, -0.4, 6.5)
    c = next(c for c in r.of(2, 0) if c.theta_A[0] > 0)
    i = np.argsort(c.theta_S)
    assert ev.theta_A == pytest.approx(np.interp(-0.4, c.theta_S[i], c.theta_A[i]), abs=5e-3)


def test_no_type_2_yellow_spot_at_large_d_where_the_curve_meets_the_axis_as_a_tight_loop():
    """Regression: at d = 0.8 the type 2 curve meets theta_S = 0 next to |theta_A| = 2 pi
    at a tight loop on the separatrix, whose end moments are below the null-moment
    threshold too; it is no yellow spot (the threshold is d = 0.36994)."""
    r = _curves_08()
    assert not [y for y in r.yellow if y.type == 2]
    assert {y.type for y in r.yellow} == {1}
