"""Hard cases of the enumerator (issue 15): the loop hinged at both ends next to
``theta_A = pi`` and the double root of a critical state (``snaprs.equilibria``, paper
eqn sistPOSnoflex; the critical states of the snap curves, Sect. 4.1)."""

from __future__ import annotations

import math

import numpy as np
import snaprs

PI = math.pi


def test_a_critical_state_is_one_equilibrium() -> None:
    # a point of the type 1 snap curve at d = 0.5 (snaprs.snap_curves(0.5)), where the
    # critical state (2, 0) is a double root of the end conditions: Newton stops anywhere
    # along the fold within ~sqrt(residual), and the enumerator gave 25 copies of it
    curves = snaprs.snap_curves(0.5)
    c = curves.of(type=1, p=0)[0]
    checked = 0
    # (theta_A = 0, the cusp of the curve, is the next test)
    for k in (len(c.theta_A) // 3, len(c.theta_A) // 4):
        ta, ts = float(c.theta_A[k]), float(c.theta_S[k])
        crit = c.states[k]
        eqs = snaprs.equilibria(0.5, ta - ts, ta + ts)
        near = [e for e in eqs if (e.m, e.p) == (crit.m, crit.p)
                and abs(e.energy - crit.energy) < 1e-6 * crit.energy]
        assert len(near) == 1, (ta, ts, len(near), len(eqs))
        # no two equilibria of the answer are one state
        sig = {(e.m, e.p, round(e.energy, 6), round(e.M_0, 5), round(e.M_l, 5)) for e in eqs}
        assert len(sig) == len(eqs), (ta, ts)
        checked += 1
    assert checked == 2


def test_the_cusp_of_the_snap_curve_is_one_equilibrium() -> None:
    # where the type 1 curve of (2, 0) meets theta_A = 0 the asymmetric pair merges with the
    # symmetric state: a triple root, whose copies Newton leaves along a curved valley
    # (v - v_c ~ beta^2) with beta up to ~3e-6 apart (63 copies, then 3, then 2)
    c = snaprs.snap_curves(0.5).of(type=1, p=0)[0]
    k = int(np.argmin(np.abs(c.theta_A)))
    assert c.theta_A[k] == 0.0
    ts = float(c.theta_S[k])
    crit = c.states[k]
    eqs = snaprs.equilibria_AS(0.5, 0.0, ts)
    same = [e for e in eqs if (e.m, e.p) == (crit.m, crit.p)]
    assert len(same) == 1, [e.beta for e in same]
    assert abs(same[0].energy - crit.energy) < 1e-9 * crit.energy
    assert abs(same[0].beta) < 1e-5
    # a little inside the cusp the three roots (beta = 0, +-3.3e-5) stay three
    assert sum((e.m, e.p) == (2, 0) for e in snaprs.equilibria_AS(0.5, 0.0, ts - 3.6e-9)) == 3


def test_no_point_of_the_maps_next_to_the_hinged_loop_is_missed() -> None:
    # d = 0.6: the grey lines of both ends meet on theta_A = pi at theta_S = 3.08808; the
    # map's points within 1e-4 of it had no stable state (flagged MISSED)
    m = snaprs.stable_map(0.6, extent=(PI - 2e-4, PI, 3.0880774511404 - 1e-4,
                                        3.0880774511404 + 1e-4),
                          shape=(5, 5), coarse=1, progress=False)
    assert not np.any(m.status & snaprs.maps.MISSED), m.status
    assert np.all(m.count >= 1)
