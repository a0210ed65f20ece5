"""Regression tests for traps seen in scipy 1.17, Boost 1.74 and GSL (issue 2).

Each reference value is computed here with mpmath at 50 digits from the exact double
inputs (mpmath is a test dependency).
"""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
from snaprs import DomainError
from snaprs import special as sp

mp.mp.dps = 50


def rel(y: float, ref: mp.mpf) -> float:
    return float(abs((mp.mpf(y) - ref) / ref))


def ulps(y: float, ref: mp.mpf) -> float:
    return float(abs(mp.mpf(y) - ref)) / math.ulp(float(ref))


def test_modulus_above_one_inside_real_domain_is_finite() -> None:
    # scipy: any m > 1 gives NaN even where the integral is real
    phi, k = 0.5, 1.5
    ref = mp.re(mp.ellipf(phi, mp.mpf(k) ** 2))
    assert ulps(sp.ellipf(phi, k=k), ref) <= 4
    ref = mp.re(mp.ellipe(phi, mp.mpf(k) ** 2))
    assert ulps(sp.ellipeinc(phi, k=k), ref) <= 16


@pytest.mark.parametrize("factor", [1.5, 3.7, 100.25])
def test_ellipj_near_separatrix_beyond_a_quarter_period(factor: float) -> None:
    # scipy: ellipj is garbage when 1 - m < 1e-9 and |u| > K
    k = 1.0 - 1e-12
    m = mp.mpf(k) ** 2
    kk = mp.ellipk(m)
    u = float(factor * kk)
    sn, cn, dn, _ = sp.ellipj(u, k=k)
    r = mp.mpf(u) - 4 * kk * mp.nint(mp.mpf(u) / (4 * kk))
    for y, name in [(sn, "sn"), (cn, "cn"), (dn, "dn")]:
        ref = mp.ellipfun(name, r, m=m)
        # condition number in u absorbs the unavoidable error of reducing u
        s, c, d = (mp.ellipfun(n, r, m=m) for n in ("sn", "cn", "dn"))
        cond = abs(u * {"sn": c * d / s, "cn": s * d / c, "dn": m * s * c / d}[name])
        assert ulps(y, ref) / max(1.0, float(cond)) <= 4, name


@pytest.mark.parametrize("u", [700.5, 800.0, -1e4, 1e300])
def test_ellipj_at_k_equal_one_for_large_arguments(u: float) -> None:
    # scipy: ellipj(u, 1) is NaN for |u| > ~700
    sn, cn, dn, am = sp.ellipj(u, k=1.0)
    assert sn == math.copysign(1.0, u)
    ref = 1 / mp.cosh(mp.mpf(u))
    assert cn == dn == pytest.approx(float(ref), rel=1e-15, abs=0.0)
    assert am == math.copysign(math.pi / 2, u)


def test_am_of_tiny_argument_is_not_zero() -> None:
    # scipy: am(1e-300) returns 0
    for k in (0.0, 0.5, 1.0, 3.0):
        sn, cn, dn, am = sp.ellipj(1e-300, k=k)
        assert am == 1e-300
        assert sn == 1e-300
        assert cn == dn == 1.0
    assert sp.jacobi_epsilon(1e-300, k=0.9) == 1e-300


@pytest.mark.parametrize("k", [1.0 - 1e-6, 1.0 - 1e-12, 1.0 - 2.0**-52])
def test_complete_integrals_near_one_keep_the_exact_modulus(k: float) -> None:
    # squaring k to scipy's m first costs up to 1e5 ulp near k = 1
    m = mp.mpf(k) ** 2
    assert ulps(sp.ellipk(k=k), mp.ellipk(m)) <= 4
    assert ulps(sp.ellipe(k=k), mp.ellipe(m)) <= 16
    # what a caller of scipy computes: K from the rounded parameter fl(k*k), whose error
    # is amplified by 1 / (1 - k^2) (where k*k happens to be exact there is nothing lost)
    lost = abs((1 - mp.mpf(k * k)) / (1 - m) - 1)
    if lost > 1e-10:
        rounded = mp.ellipk(mp.mpf(k * k))
        assert ulps(float(rounded), mp.ellipk(m)) > 100


@pytest.mark.parametrize("k", [0.5, 0.99, 1.0 - 1e-9, 1.0 - 1e-15])
def test_dn_at_the_quarter_period_is_the_complementary_modulus(k: float) -> None:
    # Boost: dn is wrong at u = K
    kk = sp.ellipk(k=k)
    _, cn, dn, am = sp.ellipj(kk, k=k)
    kc = mp.sqrt((1 - mp.mpf(k)) * (1 + mp.mpf(k)))
    assert rel(dn, kc) < 4e-16 * max(1.0, kk)
    assert am == pytest.approx(math.pi / 2, rel=1e-15)
    assert abs(cn) < 1e-15 * kk


def test_F_at_rounded_half_pi_and_unit_modulus_is_finite() -> None:
    # F(fl(pi/2), 1) = asinh(tan(fl(pi/2))) = 38.025..., not inf
    phi = math.pi / 2
    y = sp.ellipf(phi, k=1.0)
    assert math.isfinite(y)
    assert ulps(y, mp.asinh(mp.tan(mp.mpf(phi)))) <= 4
    assert y == pytest.approx(38.025, abs=1e-3)
    # beyond pi/2 the integral diverges: +-inf, never NaN
    assert sp.ellipf(2.0, k=1.0) == math.inf
    assert sp.ellipf(-2.0, k=1.0) == -math.inf
    assert sp.ellipk(k=1.0) == math.inf
    assert sp.ellipeinc(100.0, k=1.0) == pytest.approx(float(mp.ellipe(100, 1)), rel=1e-15)


def test_outside_the_real_branch_is_a_domain_error() -> None:
    with pytest.raises(DomainError, match=r"phi.*arcsin\(1/k\)"):
        sp.ellipf(1.0, k=1.5)
    with pytest.raises(ValueError, match="modulus"):
        sp.ellipk(k=1.5)
    with pytest.raises(DomainError, match=r"flat index 2"):
        sp.ellipeinc(np.array([0.1, 0.2, 0.9]), k=1.5)
