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


def test_a_path_from_a_user_function():
    # a quarter circle in (theta_A, theta_S) sampled as a polyline; and a straight line
    # sampled the same way is followed like the straight path itself
    p = Path.sampled(lambda t: (0.5, 1.45 * math.sin(t * math.pi / 2),
                                1.45 * math.cos(t * math.pi / 2)), n=65, AS=True)
    assert len(p.vertices) == 65
    d, t0, tl = p.at(0.5)
    assert d == 0.5
    assert (t0 + tl) / 2 == pytest.approx(1.45 * math.sin(math.pi / 4))
    line = Path.sampled(lambda t: (0.5, 0.1, 1.5 * t), n=9, AS=True)
    a = follow(line, snaprs.stable_equilibria(0.5, 0.1, 0.1)[0])
    b = follow(Path.AS([(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]), a.states[0])
    assert [e.kind for e in a.events] == [e.kind for e in b.events]
    with pytest.raises(snaprs.DomainError, match="argument f"):
        Path.sampled(lambda t: (0.5, math.nan, 0.0))


def test_the_snap_at_a_fold_by_bisection_and_by_the_critical_condition():
    # d = 0.5, theta_A = 0.1: the p = 0 buckled shape snaps at theta_S ~ 1.2903467 (a fold)
    path = Path.AS([(0.5, 0.0, 0.0), (0.5, 0.1, 0.0), (0.5, 0.1, 1.5)])
    b = follow(path, "buckled", p=0)
    assert b.end == "completed" and b.stable.all()
    (ev,) = [e for e in b.events if e.kind == "snap"]
    first = b.segment == 0
    assert ev.tau == b.tau[first][-1]
    assert ev.tau_upper - ev.tau <= 1e-10
    assert ev.tau_critical is not None and abs(ev.tau_critical - ev.tau) < 1e-8
    assert ev.theta_A == pytest.approx(0.1) and ev.theta_S == pytest.approx(1.2903467, abs=1e-6)
    # type 1 (Sect. 4.1): m = 2 before and after, p flipped; the energy released
    assert ev.snap_type == 1 and ev.landing is not None and ev.landing_error is None
    assert ev.bifurcation is None  # a regular fold
    assert (ev.critical.m, ev.critical.p, ev.landing.m, ev.landing.p) == (2, 0, 2, 1)
    assert ev.energy_release == pytest.approx(ev.critical.energy - ev.landing.energy, abs=1e-9)
    assert ev.energy_release > 1.0
    # followed on from the landing, at the snap's tau, to the end of the path
    assert set(b.segment.tolist()) == {0, 1}
    on = b.segment == 1
    assert b.tau[on][0] == pytest.approx(ev.tau_critical, abs=1e-15)
    assert b.energy[on][0] == pytest.approx(ev.landing.energy, rel=1e-12)
    assert (b.p[on] == 1).all() and b.tau[-1] == 1.0
    # where the p = 1 shape crosses a grey line on the way (m 2 -> 1, p kept)
    assert [(e.kind, e.before.m, e.after.m) for e in b.events if e.tau > ev.tau] == [
        ("m_change", 2, 1)]
    # the arrays are the states'
    assert np.allclose(b.energy, [e.energy for e in b.states])
    assert np.allclose(b.M_0, [e.M_0 for e in b.states])
    assert (b.m[first] == 2).all() and (b.p[first] == 0).all()
    assert np.isnan(b.xi).all() and np.array_equal(b.eta, b.modulus)
    # every state is an equilibrium of its end conditions, stable there
    for k in range(0, len(b.tau), 25):
        es = snaprs.stable_equilibria(b.d[k], b.theta_0[k], b.theta_l[k])
        assert any(abs(e.energy - b.energy[k]) < 1e-9 * (1 + b.energy[k]) for e in es)


def test_the_reversed_path_does_not_snap_back_where_it_snapped():
    # hysteresis: forward, the p = 0 shape snaps onto p = 1 at theta_S* = 1.29; back from
    # there, the p = 1 shape stays stable down to theta_S = 0
    fwd = follow(Path.AS([(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]), "buckled", p=0)
    assert [e.kind for e in fwd.events] == ["snap", "m_change"]
    back = follow(Path.AS([(0.5, 0.1, 1.5), (0.5, 0.1, 0.0)]), fwd.states[-1])
    assert back.end == "completed" and back.stable.all()
    assert [e.kind for e in back.events] == ["m_change"]
    assert back.p[-1] == 1 and fwd.p[0] == 0


@pytest.mark.parametrize(("d", "ratio"), [(0.25, 0.884), (0.5, 0.888)])
def test_the_symmetric_snap_releases_the_papers_energy(d: float, ratio: float):
    # Sect. 4.5: at theta_A = 0 the relative release is about 0.884 at d = l/4, and tends
    # to 0.889 as d -> l
    b = follow(Path.AS([(d, 0.0, 0.0), (d, 0.0, 2.2)]), "buckled", p=0)
    (ev,) = [e for e in b.events if e.kind == "snap"]
    assert ev.snap_type == 1 and ev.energy_release is not None
    assert ev.energy_release / ev.critical.energy == pytest.approx(ratio, abs=1e-3)


def test_the_symmetric_snap_can_land_on_either_side():
    e1, e2 = (next(e for e in follow(Path.AS([(0.5, 0.0, 0.0), (0.5, 0.0, 1.6)]), "buckled",
                                     p=0, direction=k).events if e.kind == "snap")
              for k in (1, -1))
    assert e1.landing is not None and e2.landing is not None
    assert e1.bifurcation == e2.bifurcation == "unstable-symmetric"
    assert e1.landing.energy == pytest.approx(e2.landing.energy, rel=1e-9)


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


@pytest.mark.parametrize("theta_A", [0.05, 0.2, 0.4])
def test_long_steps_do_not_jump_over_a_fold(theta_A: float):
    # d ~ 0.7: steps of a quarter of the path locate the same snap as steps of 1/256 (a
    # step that would land beyond a pair of close folds does not lead back: it is refused)
    path = Path.AS([(0.7, theta_A, 0.0), (0.7, theta_A, 1.6)])
    start = snaprs.follow(Path.AS([(0.7, 0.0, 0.0), (0.7, theta_A, 0.0)]), "buckled", p=0)
    snaps = []
    for ds in (0.25, 1 / 256):
        b = follow(path, start.states[-1], ds=ds)
        snaps.append([e.tau_critical for e in b.events if e.kind == "snap"])
    assert len(snaps[0]) == len(snaps[1]) >= 1
    assert snaps[0] == pytest.approx(snaps[1], abs=1e-9)


def test_a_path_reaches_its_vertices_exactly():
    # the path is Rust's: at a vertex, the vertex itself (no rounding of x + 1 (y - x))
    p = Path.AS([(0.5, 0.1, 0.3), (0.7, -0.37, 1.9), (0.3, 2.2, -0.1)])
    assert p.at(1.0) == p.vertices[-1] and p.at(0.5) == p.vertices[1]
    assert p.at(0.0) == p.vertices[0] and p.at(2.0) == p.vertices[-1]
    # here x + 1.0 * (y - x) is an ulp off y in theta_0
    q = Path([(0.5, -2.4368424793545906, -2.8299151408679624),
              (0.5, 2.0145906235192186, -0.40339759256967955)])
    assert q.at(1.0) == (0.5, 2.0145906235192186, -0.40339759256967955)
    # the events' end conditions are the path's at their tau
    b = follow(Path.AS([(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]), "buckled", p=0)
    for e in b.events:
        d, t0, tl = Path.AS([(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]).at(e.tau)
        assert (e.d, e.theta_0, e.theta_l) == (d, t0, tl)
        assert e.theta_A == 0.5 * (t0 + tl) and e.theta_S == 0.5 * (tl - t0)


def test_a_tight_loop_snap_lands_below_the_critical_energy():
    # d = 0.684, the ray from the origin towards 6 (cos(-3.0985), sin(-3.0985)) in
    # (theta_A, theta_S), buckled p = 0: every snap lands, the last at a loop (m = 1,
    # theta_A* ~ -5.99) whose discrete fold lies beyond the exact one (landed by the
    # forced escape, rust/paths/src/landing/escape.rs), type 2, on a stable m = 2 state
    d, ang = 0.684333, -3.098518
    path = Path.AS([(d, 0.0, 0.0), (d, 6.0 * math.cos(ang), 6.0 * math.sin(ang))])
    b = follow(path, "buckled", p=0)
    snaps = [e for e in b.events if e.kind == "snap"]
    assert snaps and all(e.landing is not None and e.landing_error is None for e in snaps)
    last = snaps[-1]
    assert last.critical is not None and last.critical.m == 1
    assert last.theta_A == pytest.approx(-5.9915, abs=1e-3)
    assert last.snap_type == 2 and last.landing.m == 2
    assert last.landing.stability().stable
    assert last.energy_release == pytest.approx(last.critical.energy - last.landing.energy,
                                                abs=1e-9)
    assert last.energy_release == pytest.approx(189.1058, abs=1e-3)


@pytest.mark.parametrize("d", [0.93, 0.96])
def test_a_step_over_a_fold_next_to_the_cusp_does_not_jump_to_the_landing_branch(d: float) -> None:
    """Regression: at theta_A = 1e-4 next to the type 1 cusp a step of the follow went over
    the fold onto the m = 0 state the snap lands on (energy 6.30 -> 0.70 B/l at d = 0.93)
    and was reported as an m change with no snap; the energy balance of the step rejects
    it, and the snap lies on the snap curve."""
    a = 1e-4
    b = snaprs.follow(snaprs.Path.AS([(d, a, 0.0), (d, a, 1.2)]), "buckled", p=0)
    snaps = [e for e in b.events if e.kind == "snap"]
    assert len(snaps) == 1 and snaps[0].snap_type == 1
    assert not any(e.kind == "m_change" and e.theta_S < snaps[0].theta_S for e in b.events)
    surface = snaprs.snap_surface(1, d=[d], tol=1e-6, max_rounds=0)
    assert snaps[0].theta_S == pytest.approx(float(surface.theta_S(d, a)), abs=1e-6)
