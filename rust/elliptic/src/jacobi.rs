//! Jacobi elliptic functions `sn, cn, dn`, the amplitude `am` and the Jacobi epsilon
//! `eps(u, k) = int_0^u dn^2(t, k) dt`, for every real `u` and every real modulus.
//!
//! Method, `|k| <= 1`:
//! 1. `u = 2 n K + r`, `|r| <= K` (one fused multiply-add; `sn, cn` change sign with `n`,
//!    `am` gains `n pi`, `eps` gains `2 n E`); `K` is needed only when `|u| > pi/4`.
//! 2. For `|r| <= K/2` the functions are evaluated by *conditional duplication*
//!    (after Fukushima, Numer. Math. 2013): Maclaurin series at `r / 2^N <= 2^-7`, then
//!    `N` doublings, first on `1 - cn`, `1 - dn` (relative accuracy near 0), switching to
//!    `cn`, `dn` themselves once `1 - cn > 1/4`. Every doubling formula is written as
//!    sums of non-negative terms, e.g. `1 - m sn^4 = cn^2 + sn^2 dn^2` and
//!    `dn(2u) (1 - m sn^4) = k'^2 sn^2 + cn^2 dn^2`, so nothing cancels as `k -> 1`.
//! 3. For `K/2 < |r| <= K`, with `t = K - |r|`: `sn = cd(t)`, `cn = k' sd(t)`,
//!    `dn = k' / dn(t)` (DLMF 22.4.3), which keeps `cn` and `dn` relatively accurate at
//!    their small values near `u = K`.
//! 4. `eps(r) = k'^2 r + (k^2 k'^2 / 3) sn^3 R_D(cn^2, 1, dn^2) + k^2 sn cn / dn`
//!    (DLMF 19.25.10 at `phi = am r`, using `F(am r) = r`): non-negative terms.
//!
//! `|k| > 1` (reciprocal-modulus transformation, DLMF 22.17.2-4, Byrd & Friedman 162.01):
//! `sn(u, k) = sn(k u, 1/k) / k`, `cn(u, k) = dn(k u, 1/k)`, `dn(u, k) = cn(k u, 1/k)`,
//! `am(u, k) = atan2(sn, cn)` (it oscillates in `[-arcsin(1/k), arcsin(1/k)]`), and
//! `eps(u, k) = (1/k) int_0^{k u} cn^2(t, 1/k) dt` -- *not* `E(am(u, k), k)`, which is
//! wrong once `|u| > K(1/k)/k`. The rounding of `k u` is carried as a second term.
//! `k = 1`: `sn = tanh`, `cn = dn = sech` (no overflow for large `|u|`), `am = gd`.

use crate::carlson::rf_rd;
use crate::error::{finite, EllipticError};
use crate::modulus::Modulus;
use crate::reduce::{PI_HI, PI_LO};

/// Values of the Jacobi functions at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jacobi {
    pub sn: f64,
    pub cn: f64,
    pub dn: f64,
    pub am: f64,
}

/// `(sn, cn, dn, am)(u, k)`.
pub fn ellipj(u: f64, k: f64) -> Result<Jacobi, EllipticError> {
    let u = finite("u", u)?;
    let md = Modulus::new(k)?;
    if md.is_ordinary() {
        Ok(ellipj_with(u, &md, || md.complete_k()))
    } else {
        let rm = md.reciprocal();
        ellipj_reciprocal(u, &md, &rm, || rm.complete_k())
    }
}

/// `eps(u, k) = int_0^u dn^2(t, k) dt`.
pub fn jacobi_epsilon(u: f64, k: f64) -> Result<f64, EllipticError> {
    let u = finite("u", u)?;
    let md = Modulus::new(k)?;
    if md.is_ordinary() {
        Ok(epsilon_with(u, &md, || md.complete_ke()))
    } else {
        let rm = md.reciprocal();
        epsilon_reciprocal(u, &md, &rm, || (rm.complete_k(), rm.complete_b()))
    }
}

/// Largest argument of the series (step 2 of the method).
const SERIES_MAX: f64 = 1.0 / 128.0;
/// Switch from `1 - cn, 1 - dn` to `cn, dn` once `1 - cn` exceeds this.
const SWITCH: f64 = 0.25;

/// `(sn, cn, dn)(t)` for `0 <= t <= K/2`, `m = k^2 <= 1`, `kc2 = k'^2`.
#[inline]
fn duplicate(t: f64, m: f64, kc2: f64) -> (f64, f64, f64) {
    let mut u = t;
    let mut n = 0u32;
    while u > SERIES_MAX {
        u *= 0.5;
        n += 1;
    }
    let u2 = u * u;
    let m2 = m * m;
    let m3 = m2 * m;
    // Maclaurin series (DLMF 22.10.1-3 extended; coefficients checked against mpmath)
    let s = u
        * (1.0
            + u2 * (-(1.0 + m) / 6.0
                + u2 * ((1.0 + 14.0 * m + m2) / 120.0
                    + u2 * (-(1.0 + 135.0 * m + 135.0 * m2 + m3) / 5040.0
                        + u2 * (1.0 + 1228.0 * m + 5478.0 * m2 + 1228.0 * m3 + m2 * m2)
                            / 362_880.0))));
    let a = 0.5
        * u2
        * (1.0
            + u2 * (-(1.0 + 4.0 * m) / 12.0
                + u2 * ((1.0 + 44.0 * m + 16.0 * m2) / 360.0
                    - u2 * (1.0 + 408.0 * m + 912.0 * m2 + 64.0 * m3) / 20_160.0)));
    let b = 0.5
        * m
        * u2
        * (1.0
            + u2 * (-(4.0 + m) / 12.0
                + u2 * ((16.0 + 44.0 * m + m2) / 360.0
                    - u2 * (64.0 + 912.0 * m + 408.0 * m2 + m3) / 20_160.0)));
    let (mut s, mut a, mut b) = (s, a, b);
    let mut i = 0;
    // doublings on (sn, 1 - cn, 1 - dn)
    while i < n && a <= SWITCH {
        let c = 1.0 - a;
        let d = 1.0 - b;
        let s2 = s * s;
        let den = 1.0 / (c * c + s2 * d * d);
        let sn = 2.0 * s * c * d * den;
        a = 2.0 * s2 * d * d * den;
        b = 2.0 * m * s2 * c * c * den;
        s = sn;
        i += 1;
    }
    let (mut c, mut d) = (1.0 - a, 1.0 - b);
    // doublings on (sn, cn, dn)
    while i < n {
        let s2 = s * s;
        let c2 = c * c;
        let d2 = d * d;
        let den = 1.0 / (c2 + s2 * d2);
        let sn = 2.0 * s * c * d * den;
        c = (m * c2 * c2 + kc2 * (2.0 * c2 - 1.0)) * den;
        d = (kc2 * s2 + c2 * d2) * den;
        s = sn;
        i += 1;
    }
    (s, c, d)
}

/// The argument reduced to `[0, K]` and the functions there.
#[derive(Debug, Clone, Copy)]
struct Quarter {
    /// `sign(u) * sign(r)`: sign of `sn` and `am` before the half-period parity
    sign: f64,
    /// number of half periods `2K` removed
    n: f64,
    /// `|r|`
    r: f64,
    s: f64,
    c: f64,
    d: f64,
    /// `am(|r|)` in `[0, pi/2]`
    am: f64,
}

/// Reduces `u + u_lo` (with `u_lo` a tiny correction, 0 unless `u` is a rounded product)
/// by multiples of `2K` and evaluates the functions at the reduced point.
#[inline]
fn quarter(u: f64, u_lo: f64, md: &Modulus, big_k: impl FnOnce() -> f64) -> Quarter {
    let su = if u < 0.0 { -1.0 } else { 1.0 };
    let (au, alo) = (u.abs(), su * u_lo);
    // K >= pi/2: for |u| <= pi/4 no reduction (and no K) is needed
    let reduced = au > std::f64::consts::FRAC_PI_4;
    let (n, r, kk) = if reduced {
        let kk = big_k();
        let n = (au / (2.0 * kk)).round();
        (n, (-2.0 * n).mul_add(kk, au) + alo, kk)
    } else {
        (0.0, au + alo, f64::INFINITY)
    };
    let sign = if r < 0.0 { -su } else { su };
    // |r| <= K up to the rounding of the reduction
    let ar = r.abs().min(kk);
    let (s, c, d, am) = if ar <= 0.5 * kk {
        let (s, c, d) = duplicate(ar, md.m, md.kc2);
        (s, c, d, s.atan2(c))
    } else {
        let kc = md.kc();
        let (st, ct, dt) = duplicate(kk - ar, md.m, md.kc2);
        let inv = 1.0 / dt;
        // sn = cd(t) = 1 - k'^2 sn^2(t) / (dn(t) (dn(t) + cn(t))): the correction is at
        // most 1 - 1/sqrt(1 + k') < 0.3, so sn keeps full accuracy as it nears 1
        let sn = 1.0 - md.kc2 * st * st * inv / (dt + ct);
        (sn, kc * st * inv, kc * inv, ct.atan2(kc * st))
    };
    Quarter {
        sign,
        n,
        r: ar,
        s,
        c,
        d,
        am,
    }
}

/// `(sn, cn, dn, am)(u, k)` for `|k| <= 1`, with `K(k)` supplied lazily.
#[inline]
pub fn ellipj_with(u: f64, md: &Modulus, big_k: impl FnOnce() -> f64) -> Jacobi {
    ellipj_lo(u, 0.0, md, big_k)
}

#[inline]
fn ellipj_lo(u: f64, u_lo: f64, md: &Modulus, big_k: impl FnOnce() -> f64) -> Jacobi {
    if md.m == 0.0 {
        let (sn, cn) = u.sin_cos();
        return Jacobi { sn, cn, dn: 1.0, am: u };
    }
    if md.kc2 == 0.0 {
        return hyperbolic(u);
    }
    let q = quarter(u, u_lo, md, big_k);
    let parity = if q.n % 2.0 != 0.0 { -1.0 } else { 1.0 };
    let su = if u < 0.0 { -1.0 } else { 1.0 };
    Jacobi {
        sn: parity * q.sign * q.s,
        cn: parity * q.c,
        dn: q.d,
        am: su * q.n.mul_add(PI_HI, q.n.mul_add(PI_LO, su * q.sign * q.am)),
    }
}

/// `k = 1`: `sn = tanh u`, `cn = dn = sech u`, `am = gd u = atan(sinh u)`.
#[inline]
fn hyperbolic(u: f64) -> Jacobi {
    let a = u.abs();
    // sech u = 2 e^-|u| / (1 + e^-2|u|): no overflow of cosh for |u| > 710
    let e = (-a).exp();
    let sech = 2.0 * e / (1.0 + e * e);
    Jacobi {
        sn: u.tanh(),
        cn: sech,
        dn: sech,
        am: u.sinh().atan(),
    }
}

/// Product `k u` as `hi + lo` exactly (or an error if it overflows).
#[inline]
fn scaled(u: f64, k: f64) -> Result<(f64, f64), EllipticError> {
    let v = k * u;
    if !v.is_finite() {
        return Err(EllipticError::NotFinite {
            arg: "k*u",
            value: v,
        });
    }
    Ok((v, k.mul_add(u, -v)))
}

/// `(sn, cn, dn, am)(u, k)` for `|k| > 1`; `rm` is `md.reciprocal()` and `big_k1`
/// supplies `K(1/k)`.
#[inline]
pub fn ellipj_reciprocal(
    u: f64,
    md: &Modulus,
    rm: &Modulus,
    big_k1: impl FnOnce() -> f64,
) -> Result<Jacobi, EllipticError> {
    let (v, v_lo) = scaled(u, md.k)?;
    let j = ellipj_lo(v, v_lo, rm, big_k1);
    let sn = j.sn / md.k;
    Ok(Jacobi {
        sn,
        cn: j.dn,
        dn: j.cn,
        am: sn.atan2(j.dn),
    })
}

/// `eps(u, k)` for `|k| <= 1`, with `(K(k), E(k))` supplied lazily.
#[inline]
pub fn epsilon_with(u: f64, md: &Modulus, big_ke: impl FnOnce() -> (f64, f64)) -> f64 {
    if md.m == 0.0 {
        return u;
    }
    if md.kc2 == 0.0 {
        return u.tanh();
    }
    let mut ee = f64::NAN;
    let q = quarter(u, 0.0, md, || {
        let (kk, e) = big_ke();
        ee = e;
        kk
    });
    let er = if q.s == 0.0 {
        0.0
    } else {
        let (_, rd) = rf_rd(q.c * q.c, 1.0, q.d * q.d);
        let s3 = q.s * q.s * q.s;
        md.kc2 * q.r + md.m * md.kc2 / 3.0 * s3 * rd + md.m * q.s * q.c / q.d
    };
    let su = if u < 0.0 { -1.0 } else { 1.0 };
    if q.n == 0.0 {
        q.sign * er
    } else {
        su * (2.0 * q.n).mul_add(ee, su * q.sign * er)
    }
}

/// `eps(u, k)` for `|k| > 1`; `big_kb1` supplies `(K(1/k), B(1/k))`, see
/// [`Modulus::complete_b`].
#[inline]
pub fn epsilon_reciprocal(
    u: f64,
    md: &Modulus,
    rm: &Modulus,
    big_kb1: impl FnOnce() -> (f64, f64),
) -> Result<f64, EllipticError> {
    let (v, v_lo) = scaled(u, md.k)?;
    let mut bb = f64::NAN;
    let q = quarter(v, v_lo, rm, || {
        let (kk, b) = big_kb1();
        bb = b;
        kk
    });
    // H(r) = int_0^r cn^2(t, 1/k) dt = (k1'^2 / 3) sn^3 R_D(cn^2, 1, dn^2) + sn cn / dn
    let h = if q.s == 0.0 {
        0.0
    } else {
        let (_, rd) = rf_rd(q.c * q.c, 1.0, q.d * q.d);
        rm.kc2 / 3.0 * q.s * q.s * q.s * rd + q.s * q.c / q.d
    };
    let sv = if v < 0.0 { -1.0 } else { 1.0 };
    let total = if q.n == 0.0 {
        q.sign * h
    } else {
        sv * (2.0 * q.n).mul_add(bb, sv * q.sign * h)
    };
    Ok(total / md.k)
}
