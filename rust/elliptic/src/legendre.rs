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
    let plan = FPlan::new(phi, md)?;
    let rf_value = if plan.needs_carlson() {
        rf(plan.x, plan.y, 1.0)
    } else {
        0.0
    };
    Ok(plan.finish(rf_value, big_k))
}

/// `E(phi, k)` with the complete integral `E(k)` supplied lazily.
#[inline]
pub fn e_with(phi: f64, md: &Modulus, big_e: impl FnOnce() -> f64) -> Result<f64, EllipticError> {
    let plan = EPlan::new(phi, md)?;
    let (rff, rd) = if plan.needs_carlson() {
        rf_rd(plan.x, plan.y, plan.z)
    } else {
        (0.0, 0.0)
    };
    Ok(plan.finish(rff, rd, big_e))
}

/// `F(phi, k)` split around its Carlson integral: [`FPlan::new`] reduces the amplitude and
/// checks the domain, `R_F(x, y, 1)` is evaluated (alone, or with other points on
/// parallel lanes, [`crate::rf_lanes`]), and [`FPlan::finish`] assembles the result. The
/// split changes no operation, so every route gives bitwise the same value.
#[derive(Debug, Clone, Copy)]
pub struct FPlan {
    /// first Carlson argument, `cos^2 r`
    pub x: f64,
    /// second Carlson argument, `1 - k^2 sin^2 r`
    pub y: f64,
    s: f64,
    sign: f64,
    n: f64,
    kind: FKind,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum FKind {
    /// `F(r) = 0` (`r = 0`)
    Zero,
    /// `F(r) = s R_F(x, y, 1)`
    Carlson,
    /// `k = 1` past `pi/2`: divergent
    Infinite,
}

impl FPlan {
    /// Reduces `phi` (finite) and checks the real branch for `k > 1`.
    #[inline]
    pub fn new(phi: f64, md: &Modulus) -> Result<FPlan, EllipticError> {
        FPlan::with_reduced(phi, md, reduce_pi(phi))
    }

    /// [`FPlan::new`] with `red = reduce_pi(phi)` already known (an [`EPlan`] of the same
    /// amplitude shares it).
    #[inline]
    pub fn with_reduced(phi: f64, md: &Modulus, red: Reduced) -> Result<FPlan, EllipticError> {
        let c2 = red.c * red.c;
        if !md.is_ordinary() {
            let d2 = real_branch(phi, md, &red)?;
            return Ok(FPlan {
                x: c2,
                y: d2,
                s: red.sign * red.s,
                sign: 1.0,
                n: 0.0,
                kind: FKind::Carlson,
            });
        }
        let kind = if red.n != 0.0 && md.kc2 == 0.0 {
            FKind::Infinite
        } else if red.s == 0.0 {
            FKind::Zero
        } else {
            FKind::Carlson
        };
        Ok(FPlan {
            x: c2,
            y: (md.kc2 * red.s).mul_add(red.s, c2),
            s: red.s,
            sign: red.sign,
            n: red.n,
            kind,
        })
    }

    /// Whether [`FPlan::finish`] calls for `K(k)` (`|phi| > pi/2`, `k < 1`).
    #[inline]
    pub fn needs_k(&self) -> bool {
        self.n != 0.0 && self.kind != FKind::Infinite
    }

    /// The reduced amplitude `phi = sign (n pi + r)`: `(sin r, sign, n)` (`k <= 1`), for
    /// callers that form other integrals of the same amplitude from the same Carlson
    /// arguments (`D = s^3 R_D(x, y, 1) / 3` of the elastica's chord).
    #[inline]
    pub fn reduced(&self) -> (f64, f64, f64) {
        (self.s, self.sign, self.n)
    }

    /// Whether [`FPlan::finish`] needs `R_F(x, y, 1)`.
    #[inline]
    pub fn needs_carlson(&self) -> bool {
        self.kind == FKind::Carlson
    }

    /// [`FPlan::finish`] with `K(k)` already known and finite: the same value, without a
    /// branch on `n` (with random amplitudes that branch mispredicts half the time);
    /// `2 n K` vanishes exactly for `n = 0`.
    #[inline]
    pub fn finish_known_k(&self, rf_value: f64, big_k: (f64, f64)) -> f64 {
        let fr = match self.kind {
            FKind::Zero => 0.0,
            FKind::Carlson => self.s * rf_value,
            FKind::Infinite => return self.n.signum() * f64::INFINITY,
        };
        let v = self.sign * fr;
        if v == 0.0 {
            return if self.n == 0.0 {
                v
            } else {
                self.finish(rf_value, || big_k)
            };
        }
        let two_n = 2.0 * self.n;
        two_n.mul_add(big_k.0, two_n.mul_add(big_k.1, v))
    }

    /// `F(phi)` from `rf_value = R_F(x, y, 1)` (ignored unless [`FPlan::needs_carlson`]).
    #[inline]
    pub fn finish(&self, rf_value: f64, big_k: impl FnOnce() -> (f64, f64)) -> f64 {
        let fr = match self.kind {
            FKind::Zero => 0.0,
            FKind::Carlson => self.s * rf_value,
            // k = 1: the integral diverges past pi/2
            FKind::Infinite => return self.n.signum() * f64::INFINITY,
        };
        if self.n == 0.0 {
            self.sign * fr
        } else {
            // K in double-double: 2 n K - F(r) cancels to ~K next to odd multiples of
            // pi/2, where a rounded K would cost twice its error
            let (kk, kk_lo) = big_k();
            let two_n = 2.0 * self.n;
            two_n.mul_add(kk, two_n.mul_add(kk_lo, self.sign * fr))
        }
    }
}

/// `E(phi, k)` split around its Carlson pair `R_F(x, y, z)`, `R_D(x, y, z)` (see [`FPlan`]).
#[derive(Debug, Clone, Copy)]
pub struct EPlan {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    s: f64,
    c: f64,
    d2: f64,
    m: f64,
    kc2: f64,
    sign: f64,
    n: f64,
    form: EForm,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum EForm {
    /// `E(r) = 0`
    Zero,
    /// `k = 1`: `E(r) = sin r`
    Sine,
    /// `E = s R_F(c^2, D^2, 1) - (k^2/3) s^3 R_D(c^2, D^2, 1)` for `k^2 s^2 <= 1/4`
    Small,
    /// `E = k'^2 s R_F + (k^2 k'^2 / 3) s^3 R_D(c^2, 1, D^2) + k^2 s c / D`, `k < 1`
    Positive,
    /// `E = (-k'^2 / 3) s^3 R_D(D^2, 1, c^2) + s D / c`, `k > 1`
    Reciprocal,
}

impl EPlan {
    /// Reduces `phi` (finite), checks the real branch for `k > 1`, picks the form of `E`.
    #[inline]
    pub fn new(phi: f64, md: &Modulus) -> Result<EPlan, EllipticError> {
        EPlan::with_reduced(phi, md, reduce_pi(phi))
    }

    /// [`EPlan::new`] with `red = reduce_pi(phi)` already known.
    #[inline]
    pub fn with_reduced(phi: f64, md: &Modulus, red: Reduced) -> Result<EPlan, EllipticError> {
        let (s, c) = (red.s, red.c);
        let c2 = c * c;
        let (d2, n) = if md.is_ordinary() {
            ((md.kc2 * s).mul_add(s, c2), red.n)
        } else {
            (real_branch(phi, md, &red)?, 0.0)
        };
        let small = md.m * s * s <= SMALL_AMPLITUDE;
        let (form, (x, y, z)) = if s == 0.0 {
            (EForm::Zero, (1.0, 1.0, 1.0))
        } else if md.is_ordinary() && md.kc2 == 0.0 {
            (EForm::Sine, (1.0, 1.0, 1.0))
        } else if small {
            (EForm::Small, (c2, d2, 1.0))
        } else if md.is_ordinary() {
            (EForm::Positive, (c2, 1.0, d2))
        } else {
            (EForm::Reciprocal, (d2, 1.0, c2))
        };
        Ok(EPlan {
            x,
            y,
            z,
            s,
            c,
            d2,
            m: md.m,
            kc2: md.kc2,
            sign: red.sign,
            n,
            form,
        })
    }

    /// Whether [`EPlan::finish`] needs `R_F(x, y, z)` and `R_D(x, y, z)`.
    #[inline]
    pub fn needs_carlson(&self) -> bool {
        !matches!(self.form, EForm::Zero | EForm::Sine)
    }

    /// `E(phi)` from the Carlson pair (ignored unless [`EPlan::needs_carlson`]).
    #[inline]
    pub fn finish(&self, rff: f64, rd: f64, big_e: impl FnOnce() -> f64) -> f64 {
        let (s, c, m, kc2) = (self.s, self.c, self.m, self.kc2);
        let er = match self.form {
            EForm::Zero => {
                return if self.n == 0.0 {
                    0.0
                } else {
                    2.0 * self.n * big_e()
                }
            }
            EForm::Sine => s,
            EForm::Small => s * rff - m / 3.0 * s * s * s * rd,
            EForm::Positive => {
                kc2 * s * rff + m * kc2 / 3.0 * s * s * s * rd + m * s * c / self.d2.sqrt()
            }
            EForm::Reciprocal => (-kc2 / 3.0) * s * s * s * rd + s * self.d2.sqrt() / c,
        };
        if self.n == 0.0 {
            self.sign * er
        } else {
            2.0 * self.n * big_e() + self.sign * er
        }
    }
}

/// Below this `k^2 sin^2 phi`, `E = F - (k^2/3) s^3 R_D(c^2, D^2, 1)` (DLMF 19.25.9) is
/// used: the subtracted term is then under 1/10 of `F`, so nothing cancels, and for tiny
/// amplitudes `E(phi) = phi` exactly (the all-positive form rounds each of its terms).
pub(crate) const SMALL_AMPLITUDE: f64 = 0.25;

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
