"""Degenerate snaps (paper Sect. 4.1, issue 13): where the snapping state is a tight loop
leaving a clamp (type 2 at ``d >~ 0.8``: the end moment there goes to zero and the lowest
eigenvalue to zero quadratically), the loop slides along the strip to the landing. The
landing is a stable equilibrium of the critical ends, of lower energy, and one of
:func:`snaprs.stable_equilibria` there."""

from __future__ import annotations

import math

import numpy as np
import pytest
import snaprs
from snaprs import Path, follow


def _last_snap(d: float) -> snaprs.Event:
    # the path: from the buckled p = 0 state, theta_S 0 -> -0.5 at theta_A = 0,
    # then theta_A up to 2 pi
    path = Path.AS([(d, 0.0, 0.0), (d, 0.0, -0.5), (d, 2.0 * math.pi, -0.5)])
    b = follow(path, "buckled", p=0)
    snaps = [e for e in b.events if e.kind == "snap"]
    assert snaps
    return snaps[-1]


def _check(snap: snaprs.Event) -> None:
    assert snap.bifurcation == "fold-at-clamp"
    assert snap.landing is not None and snap.landing_error is None, snap.landing_error
    assert snap.critical is not None and snap.snap_type == 2
    crit, land = snap.critical, snap.landing
    # a tight loop whose end moment at one clamp vanishes
    assert crit.gamma_l > 10.0 and min(abs(crit.M_0), abs(crit.M_l)) < 1e-3
    # stable, below the critical energy, at the critical ends
    assert land.stability().stable
    assert (land.d, land.theta_0, land.theta_l) == (crit.d, crit.theta_0, crit.theta_l)
    assert max(abs(r) for r in land.residual) < 1e-10
    assert snap.energy_release == pytest.approx(crit.energy - land.energy, abs=1e-9)
    assert snap.energy_release > 1.0
    # one of the stable equilibria at those ends, to 1e-8
    s = np.linspace(0.0, 1.0, 101)
    same = [e for e in snaprs.stable_equilibria(crit.d, crit.theta_0, crit.theta_l)
            if abs(e.energy - land.energy) < 1e-8 and abs(e.beta - land.beta) < 1e-8
            and float(np.max(np.abs(e.theta(s) - land.theta(s)))) < 1e-8]
    assert len(same) == 1
    assert (same[0].m, same[0].p) == (land.m, land.p)


def test_the_degenerate_snap_at_d_0_85_lands():
    snap = _last_snap(0.85)
    _check(snap)
    assert snap.theta_A == pytest.approx(5.76133476, abs=1e-7)
    assert (snap.landing.m, snap.landing.p) == (1, 0)


@pytest.mark.slow
@pytest.mark.parametrize("d", [0.8, 0.9, 0.95])
def test_degenerate_snaps_land_at_large_d(d: float):
    _check(_last_snap(d))
