"""A loop between straight tails whose one root of det A at zeta = 1 is its slide along the
strip (paper Sect. 3.1, the critical case; issue 15): decided by the energy reduced along
that slide (rust/stability/src/slide.rs), not left critical."""

from __future__ import annotations

import math

import numpy as np
import pytest
import snaprs
from scipy.linalg import solve_banded

PI = math.pi


def pinned_energy(d: float, theta_0: float, theta_l: float, n: int, p: int, gamma: float) -> float:
    """Energy (B/l) of a discrete strip of n equal elements, clamped at theta_0, theta_l,
    its chord (d, 0) by the nodal trapezoid rule, with the loop's centre pinned at node p
    (theta_p = theta_0 + pi) and every other node relaxed: Newton on the Lagrangian from
    the loop soliton 4 atan(exp(gamma (s - s_p))), the multipliers (tension, shear) by the
    Schur complement of the tridiagonal Hessian. An independent check of the reduced
    energy along the loop's slide (rust/stability/src/slide.rs)."""
    h = 1.0 / n
    s = np.arange(n + 1) * h
    th = theta_0 + 4.0 * np.arctan(np.exp(gamma * (s - p * h)))
    th[0], th[n], th[p] = theta_0, theta_l, theta_0 + PI
    w = np.ones(n + 1)
    w[0] = w[n] = 0.5
    lam = np.array([gamma**2, 0.0])
    free = np.ones(n + 1, dtype=bool)
    free[[0, n, p]] = False
    idx = np.nonzero(free)[0]
    cons = np.diff(idx) == 1
    for _ in range(40):
        st, ct = np.sin(th), np.cos(th)
        g = np.zeros(n + 1)
        g[1:-1] = (2.0 * th[1:-1] - th[:-2] - th[2:]) / h
        g += h * w * (lam[0] * st - lam[1] * ct)
        c = np.array([h * np.sum(w * ct) - d, h * np.sum(w * st)])
        if max(np.abs(g[idx]).max(), np.abs(c).max()) < 1e-11:
            break
        band = np.zeros((3, len(idx)))
        band[0, 1:] = np.where(cons, -1.0 / h, 0.0)
        band[1] = 2.0 / h + h * w[idx] * (lam[0] * ct[idx] + lam[1] * st[idx])
        band[2, :-1] = np.where(cons, -1.0 / h, 0.0)
        a = np.stack([h * w[idx] * st[idx], -h * w[idx] * ct[idx]], axis=1)
        sol = solve_banded((1, 1), band, np.column_stack([-g[idx], a]))
        dlam = np.linalg.solve(a.T @ sol[:, 1:], a.T @ sol[:, 0] - c)
        th[idx] += sol[:, 0] - sol[:, 1:] @ dlam
        lam += dlam
    else:
        raise AssertionError("the pinned strip did not converge")
    return float(np.sum(np.diff(th) ** 2) / (2.0 * h))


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


@pytest.mark.parametrize(
    ("d", "a", "n", "moves"),
    [
        # clamps at the tails: each repels the loop, V ~ exp(-2 gamma x)
        (0.9, 0.0, 2000, (0.2, 0.3)),
        (0.95, 0.0, 4000, (0.35,)),
        # clamps turned towards the loop by 0.05: an inflection in each tail, each attracts
        # it, V ~ -exp(-gamma x): the centred loop (m = 2) is unstable
        (0.9, 0.05, 2000, (0.1, 0.2)),
    ],
)
def test_the_slide_against_a_discrete_strip_with_the_loop_moved(
    d: float, a: float, n: int, moves: tuple[float, ...]
) -> None:
    loops = [
        e
        for e in snaprs.equilibria(d, a, 2 * PI - a)
        if e.stability().decided_by == "loop slide"
    ]
    assert len(loops) == 1
    e = loops[0]
    st = e.stability()
    k = st.loop_slide
    assert k is not None and st.stable == (k > 0.0) == (a == 0.0)
    g = e.gamma_l
    # the reduced energy along the slide by delta: sum over the clamps of A exp(-q gamma x)
    # (q = 2 at the tails, 1 past an inflection), K = 2 A (q gamma)^2 exp(-q gamma / 2)
    q = 2.0 if a == 0.0 else 1.0
    centre = pinned_energy(d, a, 2 * PI - a, n, n // 2, g)
    for delta in moves:
        moved = pinned_energy(d, a, 2 * PI - a, n, round((0.5 - delta) * n), g)
        want = k / (q * g) ** 2 * (math.cosh(q * g * delta) - 1.0)
        assert (moved - centre) == pytest.approx(want, rel=0.1)


def test_decided_by_names_the_rule() -> None:
    st = snaprs.equilibria(0.5, 0.0, 0.0)[0].stability()
    assert st.decided_by == "eigenvalues"
    assert st.loop_slide is None and st.loop_slide_ln is None
