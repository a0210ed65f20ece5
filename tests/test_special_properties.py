"""Identities of the elliptic functions, as hypothesis properties (DLMF 19.2, 22.6, 22.8)."""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from snaprs import special as sp

EPS = 2.0**-52


@st.composite
def ordinary_moduli(draw: st.DrawFn) -> float:
    """k in [0, 1), with a good share of values within 1e-16..1e-2 of 1."""
    if draw(st.booleans()):
        return draw(st.floats(0.0, 1.0, exclude_max=True))
    return 1.0 - 10.0 ** draw(st.floats(-15.5, -2.0))


moduli_above = st.floats(1.0, 10.0, exclude_min=True)
args = st.floats(-60.0, 60.0)


@given(u=args, k=st.one_of(ordinary_moduli(), moduli_above))
def test_pythagorean_identities(u: float, k: float) -> None:
    sn, cn, dn, am = sp.ellipj(u, k=k)
    assert abs(sn * sn + cn * cn - 1.0) <= 4 * EPS
    assert abs(dn * dn + k * k * sn * sn - 1.0) <= 8 * EPS * max(1.0, k * k)
    # sin/cos of the rounded am carry its rounding, ~|am| eps
    tol = 4 * EPS * max(1.0, abs(am))
    assert abs(math.sin(am) - sn) <= tol and abs(math.cos(am) - cn) <= tol


@given(u=args, k=st.one_of(ordinary_moduli(), moduli_above))
def test_parities_hold_exactly(u: float, k: float) -> None:
    sn, cn, dn, am = sp.ellipj(u, k=k)
    msn, mcn, mdn, mam = sp.ellipj(-u, k=k)
    assert (msn, mcn, mdn, mam) == (-sn, cn, dn, -am)
    assert sp.jacobi_epsilon(-u, k=k) == -sp.jacobi_epsilon(u, k=k)


@given(phi=st.floats(-300.0, 300.0), k=ordinary_moduli())
def test_F_and_E_are_odd_and_invert_am(phi: float, k: float) -> None:
    f = sp.ellipf(phi, k=k)
    assert sp.ellipf(-phi, k=k) == -f
    assert sp.ellipeinc(-phi, k=k) == -sp.ellipeinc(phi, k=k)
    # am(F(phi)) = phi; the round trip is conditioned by dF/dphi = 1/dn
    am = sp.ellipj(f, k=k)[3]
    dn = math.sqrt(max(0.0, 1.0 - (k * math.sin(phi)) ** 2))
    assert abs(am - phi) <= 8 * EPS * (abs(phi) + abs(f) / max(dn, 1e-300) * (1 + abs(phi)) ** 0)


@given(phi=st.floats(-3.0, 3.0), n=st.integers(-50, 50), k=ordinary_moduli())
def test_quasi_periodicity_of_the_legendre_integrals(phi: float, n: int, k: float) -> None:
    shifted = phi + n * math.pi  # rounded: account for the exact change of amplitude
    delta = abs(float(mp.mpf(shifted) - n * mp.pi - phi))
    kk, ee = sp.ellipk(k=k), sp.ellipe(k=k)
    dn = math.sqrt(max(1e-300, 1.0 - (k * math.sin(phi)) ** 2))
    lhs = sp.ellipf(shifted, k=k)
    rhs = 2 * n * kk + sp.ellipf(phi, k=k)
    assert abs(lhs - rhs) <= 16 * EPS * (abs(lhs) + 1) + 1.01 * delta / dn
    lhs = sp.ellipeinc(shifted, k=k)
    rhs = 2 * n * ee + sp.ellipeinc(phi, k=k)
    assert abs(lhs - rhs) <= 64 * EPS * (abs(lhs) + 1) + 1.01 * delta


@given(u=st.floats(-20.0, 20.0), v=st.floats(-20.0, 20.0), k=ordinary_moduli())
def test_addition_theorem_for_sn(u: float, v: float, k: float) -> None:
    # DLMF 22.8.1; evaluated where the sum u + v is exact
    w = u + v
    if w - u != v:
        return
    su, cu, du, _ = sp.ellipj(u, k=k)
    sv, cv, dv, _ = sp.ellipj(v, k=k)
    sw = sp.ellipj(w, k=k)[0]
    den = 1.0 - (k * su * sv) ** 2
    rhs = (su * cv * dv + sv * cu * du) / den
    assert abs(sw - rhs) <= 64 * EPS / den * (1 + abs(w))


@given(k=st.floats(0.01, 0.99))
def test_legendre_relation(k: float) -> None:
    kc = math.sqrt((1 - k) * (1 + k))
    kk, ee = sp.ellipk(k=k), sp.ellipe(k=k)
    kp, ep = sp.ellipk(k=kc), sp.ellipe(k=kc)
    # DLMF 19.7.1; k' is rounded, so allow for its sensitivity
    assert abs(ee * kp + ep * kk - kk * kp - math.pi / 2) <= 32 * EPS * kk * kp


def _gauss_dn2(u: float, k: float, n: int = 400) -> float:
    """int_0^u dn^2 by composite Gauss-Legendre, from snaprs' own dn (independent of eps)."""
    x, w = np.polynomial.legendre.leggauss(16)
    edges = np.linspace(0.0, u, n + 1)
    a, b = edges[:-1, None], edges[1:, None]
    t = (0.5 * (b - a) * x + 0.5 * (a + b)).ravel()
    dn = np.asarray(sp.ellipj(t, k=k)[2])
    return float((dn.reshape(n, -1) ** 2 * (0.5 * (b - a) * w)).sum())


@given(u=st.floats(-30.0, 30.0), k=st.one_of(st.floats(0.0, 0.999), st.floats(1.001, 8.0)))
def test_jacobi_epsilon_is_the_integral_of_dn_squared(u: float, k: float) -> None:
    # for k > 1 this is not E(am(u), k): only the integral definition is right there
    ref = _gauss_dn2(u, k)
    assert abs(sp.jacobi_epsilon(u, k=k) - ref) <= 1e-12 * (1 + abs(u))


@given(u=st.floats(-30.0, 30.0), k=ordinary_moduli())
def test_jacobi_epsilon_equals_E_of_am_for_ordinary_moduli(u: float, k: float) -> None:
    am = sp.ellipj(u, k=k)[3]
    assert abs(sp.jacobi_epsilon(u, k=k) - sp.ellipeinc(am, k=k)) <= 64 * EPS * (1 + abs(u))


def test_no_nan_or_inf_inside_the_domain() -> None:
    rng = np.random.default_rng(2026)
    n = 200_000
    k = np.concatenate([rng.uniform(0, 1, n // 2), 1 - 10.0 ** rng.uniform(-16, 0, n // 4),
                        rng.uniform(1, 20, n // 4)])
    u = rng.uniform(-1e4, 1e4, k.size) * rng.choice([1e-300, 1e-5, 1.0], k.size)
    for out in (*sp.ellipj(u, k=k), sp.jacobi_epsilon(u, k=k)):
        assert np.isfinite(out).all()
    lo = k <= 1
    phi = rng.uniform(-1e3, 1e3, lo.sum())
    kk = np.minimum(k[lo], np.nextafter(1.0, 0.0))
    assert np.isfinite(sp.ellipf(phi, k=kk)).all()
    assert np.isfinite(sp.ellipeinc(phi, k=k[lo])).all()
    hi = k[~lo]
    phi = rng.uniform(-1, 1, hi.size) * np.arcsin(1 / hi) * (1 - 1e-15)
    assert np.isfinite(sp.ellipf(phi, k=hi)).all() and np.isfinite(sp.ellipeinc(phi, k=hi)).all()
