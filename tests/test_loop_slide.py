"""A loop between straight tails whose one root of det A at zeta = 1 is its slide along the
strip (paper Sect. 3.1, the critical case; issue 15): decided by the energy reduced along
that slide (rust/stability/src/slide.rs), not left critical."""

from __future__ import annotations

import math

import pytest
import snaprs

PI = math.pi


def test_the_loop_at_d09_theta_a_theta_s_pi_is_stable_by_its_slide() -> None:
    # theta_A = theta_S = pi: theta_0 = 0, theta_l = 2 pi, the loop centred between
    # straight tails, gamma l = 4/(1 - d) = 40, its root 1 - 3.5e-9 a discretisation error
    eqs = snaprs.equilibria(0.9, 0.0, 2 * PI)
    assert len(eqs) == 1
    e = eqs[0]
    assert e.family == "non-inflectional"
    assert e.gamma_l == pytest.approx(40.0, abs=1e-9)
    assert max(abs(r) for r in e.residual) <= 1e-13
    st = e.stability()
    assert st.verdict == "critical"
    assert st.decided_by == "loop slide"
    assert st.stable
    # independent: a sine-Gordon kink at x from a clamp at the tails' rotation interacts
    # with its image (a kink of the same sense at 2x), V = 16 gamma exp(-2 gamma x) per
    # clamp: K = 64 gamma^3 (exp(-2 gamma x_1) + exp(-2 gamma x_2)), x_1 = x_2 = l/2
    g = e.gamma_l
    asym = 128.0 * g**3 * math.exp(-g)
    assert st.loop_slide == pytest.approx(asym, rel=1e-6)
    assert st.loop_slide_ln == pytest.approx(math.log(asym), abs=1e-6)
    # the four corners theta_A, theta_S = +-pi each have this one stable state
    for ta in (-PI, PI):
        for ts in (-PI, PI):
            assert len(snaprs.stable_equilibria(0.9, ta - ts, ta + ts)) == 1


@pytest.mark.parametrize("d", [0.95, 0.99])
def test_the_loop_between_tails_past_the_amplitudes_rounding(d: float) -> None:
    # gamma l = 80, 400: k' ~ 4 exp(-gamma l / 2) (1e-17, 1e-86) is below the rounding of
    # the end amplitudes chi = -+fl(pi)/2 (6e-17 off +-pi/2): the clamps are taken at the
    # tails (rust/elastica/src/tails.rs), u from -K to K, and the loop found
    eqs = snaprs.equilibria(d, 0.0, 2 * PI)
    assert len(eqs) == 1
    e = eqs[0]
    assert e.family == "non-inflectional"
    g = e.gamma_l
    # 1 - d = 2 E(k) / K(k) with E = 1 to rounding: gamma l = 2 K = 4 / (1 - d)
    assert g == pytest.approx(4.0 / (1.0 - d), rel=1e-12)
    assert e.energy == pytest.approx(4.0 * g, rel=1e-12)
    assert max(abs(r) for r in e.residual) <= 1e-15
    st = e.stability()
    assert (st.verdict, st.decided_by, st.stable) == ("critical", "loop slide", True)
    assert st.loop_slide_ln == pytest.approx(math.log(128.0 * g**3) - g, abs=1e-6)
    for ta in (-PI, PI):
        for ts in (-PI, PI):
            assert len(snaprs.stable_equilibria(d, ta - ts, ta + ts)) == 1


def test_decided_by_names_the_rule() -> None:
    st = snaprs.equilibria(0.5, 0.0, 0.0)[0].stability()
    assert st.decided_by == "eigenvalues"
    assert st.loop_slide is None and st.loop_slide_ln is None
