"""Loading paths (paper Sect. 4.1): the strip followed while stable, and where it snaps."""

from __future__ import annotations

import math

import numpy as np
import pytest
import snaprs
from snaprs import Path, follow


def test_a_path_is_piecewise_linear_in_both_parametrisations():
    p = Path.AS([(0.5, 0.0, 0.0), (0.5, 0.4, 0.0), (0.3, 0.4, 1.0)])
    d, t0, tl = p.at(0.75)
    assert d == pytest.approx(0.4) and (t0 + tl) / 2 == pytest.approx(0.4)
    assert (tl - t0) / 2 == pytest.approx(0.5)
    assert p.at(1.0) == p.vertices[-1] and p.at(-1.0) == p.vertices[0]
    with pytest.raises(snaprs.DomainError):
        Path([(0.5, 0.0, 0.0)])


def test_the_snap_at_a_fold_by_bisection_and_by_the_critical_condition():
    # d = 0.5, theta_A = 0.1: the p = 0 buckled shape snaps at theta_S ~ 1.2903467 (a fold)
    path = Path.AS([(0.5, 0.0, 0.0), (0.5, 0.1, 0.0), (0.5, 0.1, 1.5)])
    b = follow(path, "buckled", p=0)
    assert b.end == "snap" and b.stable.all()
    (ev,) = b.events
    assert ev.kind == "snap" and ev.tau == b.tau[-1]
    assert ev.tau_upper - ev.tau <= 1e-10
    assert ev.tau_critical is not None and abs(ev.tau_critical - ev.tau) < 1e-8
    assert ev.theta_A == pytest.approx(0.1) and ev.theta_S == pytest.approx(1.2903467, abs=1e-6)
    # the arrays are the states'
    assert np.allclose(b.energy, [e.energy for e in b.states])
    assert np.allclose(b.M_0, [e.M_0 for e in b.states])
    assert (b.m == 2).all() and (b.p == 0).all()
    # every state is an equilibrium of its end conditions, stable there
    for k in range(0, len(b.tau), 25):
        es = snaprs.stable_equilibria(b.d[k], b.theta_0[k], b.theta_l[k])
        assert any(abs(e.energy - b.energy[k]) < 1e-9 * (1 + b.energy[k]) for e in es)


def test_the_other_buckled_shape_does_not_snap_there():
    path = Path.AS([(0.5, 0.0, 0.0), (0.5, 0.1, 0.0), (0.5, 0.1, 1.5)])
    b = follow(path, "buckled", p=1)
    assert b.end == "completed" and b.tau[-1] == 1.0
    # it crosses a grey line: an inflection point leaves through an end, whose moment
    # vanishes there
    (ev,) = b.events
    assert ev.kind == "m_change" and (ev.before.m, ev.after.m) == (2, 1)
    assert min(abs(ev.before.M_0), abs(ev.before.M_l)) < 1e-9
    k = int(np.searchsorted(b.tau, ev.tau))
    assert b.m[k - 1] == 2 and b.m[k] == 1 and b.p[k - 1] == b.p[k]


def test_a_pitchfork_at_the_red_spot_offers_both_branches():
    # Fig. bifurcation1: d = 0.4, theta_S = 0, theta_A increasing from outside the type 1
    # snap curve: at c (null end moments) the m = 1 state splits into the two m = 2 shapes
    path = Path.AS([(0.4, -2.5, 0.0), (0.4, 2.5, 0.0)])
    start = next(e for e in snaprs.stable_equilibria(*path.at(0.0)) if e.m == 1 and e.p == 0)
    ps = []
    for branch in (0, 1):
        b = follow(path, start, branch=branch)
        assert b.end == "completed" and b.stable.all()
        (bif,) = [e for e in b.events if e.kind == "bifurcation"]
        assert abs(bif.before.M_0) < 1e-5 and abs(bif.before.M_l) < 1e-5
        assert len(bif.branches) == 2
        assert bif.after.M_0 == bif.branches[branch].M_0 and bif.after.p == bif.branches[branch].p
        assert {e.m for e in bif.branches} == {2} and {e.p for e in bif.branches} == {0, 1}
        assert bif.theta_A == pytest.approx(-1.6637943, abs=1e-6) and bif.theta_S == 0.0
        assert bif.tau_upper is not None and bif.tau_upper > bif.tau
        k = int(np.searchsorted(b.tau, 0.5))
        assert b.m[k] == 2 and b.p[k] == bif.after.p
        ps.append(int(b.p[k]))
    assert ps[0] != ps[1]


def test_a_buckled_start_is_brought_to_the_path_start():
    b = follow(Path.AS([(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]), "buckled", p=0)
    direct = follow(Path.AS([(0.5, 0.0, 0.0), (0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]), "buckled", p=0)
    assert b.lead_in is not None and b.lead_in.end == "completed"
    assert b.lead_in.theta_A[-1] == pytest.approx(0.1) and b.lead_in.m[0] == 2
    assert b.states[0].energy == pytest.approx(b.lead_in.states[-1].energy, rel=1e-12)
    (snap,) = [e for e in b.events if e.kind == "snap"]
    (snap_direct,) = [e for e in direct.events if e.kind == "snap"]
    assert snap.theta_S == pytest.approx(snap_direct.theta_S, abs=1e-9)


def test_bad_input():
    with pytest.raises(snaprs.DomainError, match="snaps on the way"):
        # the buckled shape is brought to theta_A = 0.1, theta_S = 1.5: it snaps first
        follow(Path.AS([(0.5, 0.1, 1.5), (0.5, 0.1, 2.0)]), "buckled", p=0)
    with pytest.raises(snaprs.DomainError):
        follow(Path.AS([(0.5, 0.0, 0.0), (0.5, 0.0, 1.0)]), "buckled", p=2)
    with pytest.raises(snaprs.DomainError):
        follow(Path.AS([(0.5, 0.0, 0.0), (1.5, 0.0, 1.0)]), "buckled", p=0)
    with pytest.raises(snaprs.DomainError):
        follow(Path.AS([(0.5, 0.0, 0.0), (0.5, 0.0, 1.0)]), "buckled", p=0, ds=math.inf)
