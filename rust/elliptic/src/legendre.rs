//! Incomplete Legendre integrals `F(phi, k)` and `E(phi, k)` for every real amplitude.
//!
//! Method, `|k| <= 1`: `phi = n pi + r` exactly ([`crate::reduce`]), then with
//! `s = sin r`, `c = cos r`, `D^2 = c^2 + k'^2 s^2` (a sum of non-negative terms):
//! - `F(r) = s R_F(c^2, D^2, 1)` (DLMF 19.25.5);
//! - `E(r) = k'^2 F(r) + (k^2 k'^2 / 3) s^3 R_D(c^2, 1, D^2) + k^2 s c / D` (DLMF 19.25.10),
//!   every term non-negative, so `E` does not cancel as `k -> 1`, `r -> pi/2`; for
//!   `k^2 s^2 <= 1/4`, `E(r) = F(r) - (k^2 / 3) s^3 R_D(c^2, D^2, 1)` (19.25.9), which keeps
//!   `E(phi) = phi` exact for tiny amplitudes;
//! - `F(phi) = 2 n K + F(r)` with `K` in double-double, `E(phi) = 2 n E + E(r)`.
//!
//! `|k| > 1` (real branch `|phi| <= arcsin(1/k)`): `D^2 = c^2 + k'^2 s^2` with `k'^2 < 0`
//! is small only next to the turning point, where its absolute error is `O(eps c^2)`;
//! - `F = s R_F(c^2, D^2, 1)`;
//! - `E = (-k'^2 / 3) s^3 R_D(D^2, 1, c^2) + s D / c` (DLMF 19.25.11, non-negative terms).
//!
//! At `k = 1`, `F(phi, 1) = asinh(tan phi)` is finite for `|phi| < pi/2` (so
//! `F(fl(pi/2), 1) = 38.025...`) and `+-inf` beyond, where the integral diverges (like
//! `K(1) = inf`); `E(phi, 1)` is finite for every `phi`.
//! Measured accuracy against mpmath: `tests/accuracy.rs`, `docs/accuracy.md`.

use crate::carlson::{rf, rf_rd};
use crate::error::{finite, EllipticError};
use crate::modulus::Modulus;
use crate::reduce::{reduce_pi, Reduced};

/// `F(phi, k)` (incomplete integral of the first kind, modulus `k`).
pub fn ellipf(phi: f64, k: f64) -> Result<f64, EllipticError> {
    let phi = finite("phi", phi)?;
    let md = Modulus::new(k)?;
    f_with(phi, &md, || md.complete_k_dd())
}

/// `E(phi, k)` (incomplete integral of the second kind, modulus `k`).
pub fn ellipeinc(phi: f64, k: f64) -> Result<f64, EllipticError> {
    let phi = finite("phi", phi)?;
    let md = Modulus::new(k)?;
    e_with(phi, &md, || md.complete_ke().1)
}

/// `F(phi, k)` with the complete integral supplied lazily as a double-double `(hi, lo)`
/// ([`Modulus::complete_k_dd`]; called only when `|phi| > pi/2`, `k < 1`), so a batch over
/// one modulus computes `K(k)` once.
#[inline]
pub fn f_with(
    phi: f64,
    md: &Modulus,
    big_k: impl FnOnce() -> (f64, f64),
) -> Result<f64, EllipticError> {
    let red = reduce_pi(phi);
    if !md.is_ordinary() {
        let d2 = real_branch(phi, md, &red)?;
        return Ok(red.sign * red.s * rf(red.c * red.c, d2, 1.0));
    }
    let fr = f_reduced(&red, md);
    if red.n == 0.0 {
        Ok(red.sign * fr)
    } else if md.kc2 == 0.0 {
        // k = 1: the integral diverges past pi/2
        Ok(red.n.signum() * f64::INFINITY)
    } else {
        // K in double-double: 2 n K - F(r) cancels to ~K next to odd multiples of pi/2,
        // where a rounded K would cost twice its error
        let (kk, kk_lo) = big_k();
        let two_n = 2.0 * red.n;
        Ok(two_n.mul_add(kk, two_n.mul_add(kk_lo, red.sign * fr)))
    }
}

/// `E(phi, k)` with the complete integral `E(k)` supplied lazily.
#[inline]
pub fn e_with(phi: f64, md: &Modulus, big_e: impl FnOnce() -> f64) -> Result<f64, EllipticError> {
    let red = reduce_pi(phi);
    if !md.is_ordinary() {
        let d2 = real_branch(phi, md, &red)?;
        if red.s == 0.0 {
            return Ok(0.0);
        }
        let (s, c) = (red.s, red.c);
        if md.m * s * s <= SMALL_AMPLITUDE {
            return Ok(red.sign * e_small(s, c, d2, md.m));
        }
        let (_, rd) = rf_rd(d2, 1.0, c * c);
        let e = (-md.kc2 / 3.0) * s * s * s * rd + s * d2.sqrt() / c;
        return Ok(red.sign * e);
    }
    let er = e_reduced(&red, md);
    if red.n == 0.0 {
        Ok(red.sign * er)
    } else {
        Ok(2.0 * red.n * big_e() + red.sign * er)
    }
}

/// `F(r, k)` for `0 <= r <= pi/2`, `k <= 1`.
#[inline]
fn f_reduced(red: &Reduced, md: &Modulus) -> f64 {
    let (s, c) = (red.s, red.c);
    if s == 0.0 {
        return 0.0;
    }
    let c2 = c * c;
    let d2 = (md.kc2 * s).mul_add(s, c2);
    s * rf(c2, d2, 1.0)
}

/// `E(r, k)` for `0 <= r <= pi/2`, `k <= 1`.
#[inline]
fn e_reduced(red: &Reduced, md: &Modulus) -> f64 {
    let (s, c) = (red.s, red.c);
    if s == 0.0 {
        return 0.0;
    }
    let c2 = c * c;
    let d2 = (md.kc2 * s).mul_add(s, c2);
    if md.kc2 == 0.0 {
        return s; // E(r, 1) = sin r
    }
    if md.m * s * s <= SMALL_AMPLITUDE {
        return e_small(s, c, d2, md.m);
    }
    let (rff, rd) = rf_rd(c2, 1.0, d2);
    md.kc2 * s * rff + md.m * md.kc2 / 3.0 * s * s * s * rd + md.m * s * c / d2.sqrt()
}

/// Below this `k^2 sin^2 phi`, `E = F - (k^2/3) s^3 R_D(c^2, D^2, 1)` (DLMF 19.25.9) is
/// used: the subtracted term is then under 1/10 of `F`, so nothing cancels, and for tiny
/// amplitudes `E(phi) = phi` exactly (the all-positive form rounds each of its terms).
pub(crate) const SMALL_AMPLITUDE: f64 = 0.25;

/// `E(r, k)` for `k^2 sin^2 r <= 1/4`, any `k`.
#[inline]
fn e_small(s: f64, c: f64, d2: f64, m: f64) -> f64 {
    let (rff, rd) = rf_rd(c * c, d2, 1.0);
    s * rff - m / 3.0 * s * s * s * rd
}

/// For `k > 1`: checks `|phi| <= arcsin(1/k)` and returns `D^2 = 1 - k^2 sin^2 phi >= 0`.
/// Within rounding of the turning point (`D^2 >= -4 eps c^2`) the amplitude is taken as
/// the turning point itself.
#[inline]
fn real_branch(phi: f64, md: &Modulus, red: &Reduced) -> Result<f64, EllipticError> {
    let (s, c) = (red.s, red.c);
    let c2 = c * c;
    let d2 = (md.kc2 * s).mul_add(s, c2);
    if red.n != 0.0 || d2 < -4.0 * f64::EPSILON * c2 {
        return Err(EllipticError::Amplitude {
            phi,
            k: md.k,
            limit: (1.0 / md.k).asin(),
        });
    }
    Ok(d2.max(0.0))
}
