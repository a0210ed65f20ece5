"""The yellow spots of type 2 on theta_S = 0 and the threshold d = 0.36994 where they stop
existing (paper Sect. 4.3 and its footnote, d <= 0.369 l; docs/yellow_spots.md)."""

from __future__ import annotations

import functools
import math

import pytest
import snaprs
from snaprs import special


@functools.lru_cache(maxsize=8)
def curves(d: float) -> snaprs.SnapCurves:
    return snaprs.snap_curves(d)


def null_moment_state(d: float) -> snaprs.Equilibrium:
    """The state with null curvature at both ends on the reversed resultant, chord
    ``1 - 2E/K = d`` (a full period of the inflectional elastica, theta_S = 0)."""
    lo, hi = 0.9089, 1.0 - 1e-12
    for _ in range(100):
        eta = 0.5 * (lo + hi)
        chord = 1.0 - 2.0 * special.ellipe(k=eta) / special.ellipk(k=eta)
        lo, hi = (eta, hi) if chord < d else (lo, eta)
    ta = math.pi + 2.0 * math.asin(0.5 * (lo + hi))
    for res in [(24, 24), (96, 96)]:
        eqs = [e for e in snaprs.equilibria(d, ta, ta, m_max=2, resolution=res)
               if abs(e.M_0) < 1e-6 and abs(e.M_l) < 1e-6]
        if eqs:
            return eqs[0]
    raise AssertionError(f"no null-moment state at d = {d}")


@pytest.mark.parametrize(("d", "yellow"), [(0.30, True), (0.36, True), (0.38, False),
                                            (0.45, False)])
def test_yellow_spots_on_type_2_exactly_below_the_threshold(d: float, yellow: bool) -> None:
    c = curves(d)
    two = [s for s in c.yellow if s.type == 2]
    if yellow:
        want = null_moment_state(d).theta_0
        # both p, both signs of theta_A: the null-moment state
        assert len(two) == 4
        for s in two:
            assert s.theta_S == 0.0
            assert abs(s.theta_A) == pytest.approx(want, abs=1e-9)
            assert abs(s.state.M_0) < 1e-6 and abs(s.state.M_l) < 1e-6
    else:
        assert not two
    # every type 2 curve reaches theta_S = 0 (at the spot, or the crossing on the axis)
    for k in c.of(type=2):
        assert min(abs(k.theta_S)) == 0.0, (d, k.p)


def test_the_threshold_flips_the_verdict() -> None:
    t = snaprs.yellow_threshold()
    assert t.error < 1e-4
    # the paper's 0.369 (truncated), not the 0.3474 of the paper's delta^4 rule
    assert 0.369 <= t.d < 0.3700
    below, above = null_moment_state(t.d - 1e-4), null_moment_state(t.d + 1e-4)
    for s, critical in [(below, True), (above, False)]:
        st = s.stability()
        # the sliding mode: a root of det A at zeta = 1
        assert any(abs(z - 1.0) < 1e-6 for z in st.zeta_roots)
        if critical:
            assert st.n_unstable == 0 or st.ambiguous
        else:
            assert st.n_unstable >= 1
    # and farther out the det A scan decides cleanly
    for d, critical in [(t.d - 3e-4, True), (t.d + 3e-4, False)]:
        st = null_moment_state(d).stability()
        assert (st.verdict, st.n_unstable) == (("critical", 0) if critical
                                               else ("unstable", 1))


def test_the_reduced_quartic_decides_the_full_periods() -> None:
    # the yellow state: critical, the energy reduced onto the constraint manifold falls as
    # eps^4 (subcritical: unstable-symmetric, Sect. 4.3), although the paper's delta^4 V > 0
    st = null_moment_state(0.3).stability()
    assert st.verdict == "critical" and st.n_unstable == 0
    assert st.reduced_quartic is not None and st.reduced_quartic < 0.0
    assert st.variations is not None and st.variations[1] > 0.0
    assert st.critical_stable is False and not st.stable
