"""The strip next to taut (d -> l, paper Sects. 3.1, 4.1 and 4.3): every equilibrium judged
on the stability scan's graded grid, maps at d = 0.9 .. 0.99 with no unresolved point and
the symmetries of eqn mirrorconds, and the Sim. II lengthening path followed to d = 0.9999."""

from __future__ import annotations

import math

import numpy as np
import pytest
import snaprs
from snaprs.maps import MISSED, UNRESOLVED, stable_map
from snaprs.paths import Path, follow

PI = math.pi


def test_stable_equilibria_next_to_taut():
    # d = 0.999999: loads up to gamma l ~ 1e7, each judged (none raises ResolutionError)
    eqs = snaprs.equilibria(0.999999, 0.16 * PI - PI / 8, 0.16 * PI + PI / 8)
    assert max(e.gamma_l for e in eqs) > 1e6
    stable = snaprs.stable_equilibria(0.999999, 0.16 * PI - PI / 8, 0.16 * PI + PI / 8)
    assert stable
    assert all(e.stability().stable for e in stable)


@pytest.mark.parametrize("d", [0.9, 0.95, 0.99])
def test_maps_next_to_taut_are_resolved_and_symmetric(d):
    # the full plane on an odd grid (0 and -+pi are nodes): counts invariant under
    # theta_A -> -theta_A (Conf. b) and theta_S -> -theta_S (Conf. d)
    m = stable_map(d, extent=(-PI, PI, -PI, PI), shape=(9, 9), progress=False)
    assert not (m.status & UNRESOLVED).any()
    # a stable state at every point, also at the corners theta_A = theta_S = +-pi (the loop
    # centred between straight tails, tests/test_loop_slide.py), and nothing missed
    assert (m.count >= 1).all()
    assert not (m.status & MISSED).any()
    assert np.array_equal(m.count, m.count[::-1, :])
    assert np.array_equal(m.count, m.count[:, ::-1])


@pytest.mark.slow
def test_the_d099_map_of_the_issue_is_resolved():
    m = stable_map(0.99, shape=(48, 48), progress=False)
    assert not (m.status & UNRESOLVED).any()


def test_the_sim2_lengthening_path_reaches_taut():
    # theta_S = pi/8, theta_A = 0.16 pi from d = 0.336: one snap at d = 0.7461, landed,
    # then on to d = 0.9999 (which used to raise ResolutionError at gamma l = 2001)
    path = Path.AS([(0.336, 0.16 * PI, PI / 8), (0.9999, 0.16 * PI, PI / 8)])
    b = follow(path, "buckled", p=0)
    assert b.end == "completed", b.end_reason
    assert b.end_reason == "the end of the path was reached"
    assert b.d[-1] == pytest.approx(0.9999, abs=1e-12)
    snaps = [e for e in b.events if e.kind == "snap"]
    assert len(snaps) == 1
    assert snaps[0].d == pytest.approx(0.7461, abs=5e-4)
    assert snaps[0].landing is not None
    assert max(e.gamma_l for e in b.states) > 1000
