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
    assert b.end == "completed" and b.events == () and b.tau[-1] == 1.0


def test_bad_input():
    path = Path.AS([(0.5, 0.1, 0.0), (0.5, 0.1, 1.0)])
    with pytest.raises(snaprs.DomainError):
        follow(path, "buckled", p=0)  # does not start at theta_0 = theta_l = 0
    with pytest.raises(snaprs.DomainError):
        follow(Path.AS([(0.5, 0.0, 0.0), (0.5, 0.0, 1.0)]), "buckled", p=2)
    with pytest.raises(snaprs.DomainError):
        follow(Path.AS([(0.5, 0.0, 0.0), (1.5, 0.0, 1.0)]), "buckled", p=0)
    with pytest.raises(snaprs.DomainError):
        follow(Path.AS([(0.5, 0.0, 0.0), (0.5, 0.0, 1.0)]), "buckled", p=0, ds=math.inf)
