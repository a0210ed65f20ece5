"""Stability (paper Sect. 3.1): closed-form cases, the det A scan against the independent
Galerkin cross-check, the paper's claims, and the batch API."""

from __future__ import annotations

import math

import numpy as np
import pytest
import snaprs
from conftest import SLOW_EXAMPLES
from hypothesis import given, settings
from hypothesis import strategies as st
from snaprs import DomainError

#: the Galerkin basis (at most 320 sine modes) resolves the boundary layers up to here
RESOLVED_GAMMA_L = 25.0
#: "near critical": a root of det A, or a Galerkin eigenvalue 1 - 1/zeta, this close to
#: zeta = 1 (lambda = 0), where the two discretisations may legitimately disagree
NEAR_CRITICAL = 0.02


@pytest.mark.parametrize("d", [0.05, 0.3, 0.5, 0.6, 0.8, 0.95, 0.999])
def test_buckled_strip_is_stable(d: float) -> None:
    buckled = [e for e in snaprs.equilibria(d, 0.0, 0.0) if e.m == 2 and abs(e.beta) < 1e-9]
    assert sorted(e.p for e in buckled) == [0, 1]
    for e in buckled:
        s = e.stability()
        assert s.verdict == "stable" and s.stable and s.n_unstable == 0 and s.zeta_roots == []
        assert s.morse_index == 0 and s.min_eigenvalue is not None and s.min_eigenvalue > 0


@pytest.mark.parametrize("d", [0.3, 0.6])
def test_buckled_pair_is_all_that_is_stable(d: float) -> None:
    stable = snaprs.stable_equilibria(d, 0.0, 0.0)
    assert [(e.m, e.p) for e in stable] == [(2, 0), (2, 1)]
    assert all(abs(e.beta) < 1e-9 for e in stable)


def agree(e: snaprs.Equilibrium) -> bool | None:
    """Whether scan and Galerkin agree on ``e`` (None: excluded as near critical or
    beyond the Galerkin resolution)."""
    if e.gamma_l > RESOLVED_GAMMA_L:
        return None
    s = e.stability(cross_check=True)
    lam = s.min_eigenvalue
    assert lam is not None and s.morse_index is not None
    if any(abs(z - 1) < NEAR_CRITICAL for z in s.zeta_roots) or abs(lam) < NEAR_CRITICAL:
        return None
    return s.n_unstable == s.morse_index and (s.n_unstable > 0) == (lam < 0)


def random_points(n: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    d = rng.uniform(0.02, 0.95, n)
    ta = rng.uniform(-np.pi, np.pi, n)
    ts = rng.uniform(-np.pi, np.pi, n)
    return d, ta - ts, ta + ts


def test_scan_agrees_with_galerkin_on_1000_equilibria() -> None:
    d, t0, tl = random_points(700, 1)
    eqs = [e for row in snaprs.equilibria_batch(d, t0, tl, m_max=3) for e in row]
    judged = [e for e in eqs if e.gamma_l <= RESOLVED_GAMMA_L]
    scans = snaprs.stability_batch(judged, cross_check=True)
    compared = 0
    for e, s in zip(judged, scans, strict=True):
        lam = s.min_eigenvalue
        assert lam is not None
        if any(abs(z - 1) < NEAR_CRITICAL for z in s.zeta_roots) or abs(lam) < NEAR_CRITICAL:
            continue
        compared += 1
        assert s.n_unstable == s.morse_index, (e, s, lam)
        if s.zeta_roots:
            # the smallest root zeta_1 is the smallest eigenvalue 1 - 1/zeta_1
            assert abs(1 - 1 / s.zeta_roots[0] - lam) < 1e-3 * (1 + abs(lam)), (e, s, lam)
    assert compared >= 1000, compared


@settings(max_examples=SLOW_EXAMPLES)
@given(
    st.floats(0.02, 0.95),
    st.floats(-math.pi, math.pi),
    st.floats(-math.pi, math.pi),
)
def test_scan_agrees_with_galerkin_property(d: float, ta: float, ts: float) -> None:
    for e in snaprs.equilibria_AS(d, ta, ts, m_max=3):
        assert agree(e) is not False, e


def test_three_or_more_inflections_are_unstable() -> None:
    # paper, Sect. 4 (numerically), checked with m_max = 4
    d, t0, tl = random_points(150, 2)
    eqs = [e for row in snaprs.equilibria_batch(d, t0, tl, m_max=4) for e in row
           if e.m >= 3 and e.gamma_l <= 1024]
    assert len(eqs) > 100
    for e, s in zip(eqs, snaprs.stability_batch(eqs), strict=True):
        assert not s.stable, (e, s)


def test_one_to_three_stable_states() -> None:
    d, t0, tl = random_points(200, 3)
    rows = snaprs.stable_equilibria_batch(d, t0, tl)
    counts = [len(r) for r in rows]
    assert min(counts) >= 1 and max(counts) <= 3, sorted(set(counts))


def test_batches_do_not_depend_on_threads() -> None:
    d, t0, tl = random_points(24, 4)
    one = snaprs.stable_equilibria_batch(d, t0, tl, threads=1)
    two = snaprs.stable_equilibria_batch(d, t0, tl, threads=2)
    assert [[(e.m, e.p, e.energy) for e in r] for r in one] == [
        [(e.m, e.p, e.energy) for e in r] for r in two
    ]
    eqs = [e for r in snaprs.equilibria_batch(d, t0, tl) for e in r]
    a = snaprs.stability_batch(eqs, threads=1)
    b = snaprs.stability_batch(eqs, threads=2)
    assert [(s.verdict, s.zeta_roots) for s in a] == [(s.verdict, s.zeta_roots) for s in b]


def test_bad_arguments_and_unresolved_loads() -> None:
    e = snaprs.equilibria(0.5, 0.0, 0.0)[0]
    with pytest.raises(DomainError, match="samples"):
        e.stability(samples=2)
    with pytest.raises(DomainError, match="steps"):
        e.stability(steps=3)
    loops = [e for e in snaprs.equilibria(0.999999, 0.5, 0.3) if e.gamma_l > 1e6]
    assert loops
    # judged on the graded grid since issue 15 (it used to raise ResolutionError)
    st = loops[0].stability()
    assert st.verdict in ("stable", "unstable", "critical")


def test_next_to_a_fold_verdicts_are_finite_and_deterministic() -> None:
    # d = 0.5, theta_A = 0.1: two m = 2, p = 0 equilibria merge at theta_S ~ 1.2903467054468
    # (found by bisection on their count); there the fold mode has zeta within ~1e-5 of 1
    d, ta, ts = 0.5, 0.1, 1.2903467054468234
    pair = [e for e in snaprs.equilibria_AS(d, ta, ts) if (e.m, e.p) == (2, 0)]
    assert len(pair) == 2
    assert abs(pair[0].beta - pair[1].beta) < 1e-5
    for e in pair:
        a, b = e.stability(), e.stability()
        assert (a.verdict, a.zeta_roots) == (b.verdict, b.zeta_roots)
        assert all(abs(z - 1) < 1e-3 for z in a.zeta_roots)
        assert a.min_eigenvalue is not None and abs(a.min_eigenvalue) < 1e-4
        # the default agrees with eight times the steps (the fold mode's side of zeta = 1
        # is decided by det A, fourth order, not by the second-order count)
        fine = e.stability(cross_check=False, steps=8 * a.steps)
        assert fine.verdict == a.verdict, (a, fine)
    # the branch that ends at the fold is stable up to it, its partner unstable
    assert sorted(e.stability().verdict for e in pair) == ["stable", "unstable"]


def symmetric_buckled(d: float, theta_s: float) -> snaprs.Equilibrium:
    """The m = 2, p = 0 equilibrium with beta = 0 at theta_A = 0 (next to the bifurcation
    the asymmetric pair has beta ~ sqrt of the distance to it: the smallest |beta|)."""
    cands = [e for e in snaprs.equilibria_AS(d, 0.0, theta_s) if (e.m, e.p) == (2, 0)]
    e = min(cands, key=lambda e: abs(e.beta))
    assert abs(e.beta) < 1e-9, [c.beta for c in cands]
    return e


def test_symmetric_bifurcation_is_critical_with_odd_variations_null() -> None:
    # theta_A = 0, d = 0.5: the symmetric buckled branch loses stability at
    # theta_S* = 1.4774570738996 (bisection on its verdict); there det A has its root at
    # zeta = 1, the eigenfunction is antisymmetric, so delta^3 V and delta^5 V vanish and
    # the even variations decide
    ts = 1.477457073899635
    assert symmetric_buckled(0.5, ts - 1e-6).stability().verdict == "stable"
    assert symmetric_buckled(0.5, ts + 1e-6).stability().verdict == "unstable"
    s = symmetric_buckled(0.5, ts).stability()
    assert s.verdict == "critical" and not s.ambiguous, s
    assert s.min_eigenvalue is not None and abs(s.min_eigenvalue) < 1e-6
    assert s.variations is not None
    d3, d4, d5, d6 = s.variations
    assert abs(d3) < 1e-6 * abs(d4) and abs(d5) < 1e-6 * abs(d6)
    assert s.critical_stable is (d4 > 0)


def test_a_numerical_failure_is_a_snaprs_error_and_an_arithmetic_error():
    from snaprs.errors import NumericalError, SnaprsError

    assert issubclass(NumericalError, SnaprsError)
    assert issubclass(NumericalError, ArithmeticError)
