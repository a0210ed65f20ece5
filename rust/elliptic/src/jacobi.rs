//! Jacobi elliptic functions `sn, cn, dn`, the amplitude `am` and the Jacobi epsilon
//! `eps(u, k) = int_0^u dn^2(t, k) dt`, for every real `u` and every real modulus.
//!
//! Method, `|k| <= 1`:
//! 1. `u = 2 n K + r`, `|r| <= K`, with `K` in double-double so that `r` is exact to
//!    ~1 ulp whatever `n` (`sn, cn` change sign with `n`,
//!    `am` gains `n pi`, `eps` gains `2 n E`); `K` is needed only when `|u| > pi/4`.
//! 2. For `|r| <= K/2` the functions are evaluated by *conditional duplication*
//!    (after Fukushima, Numer. Math. 2013): Maclaurin series at `r / 2^N <= 2^-5`, then
//!    `N` doublings, first on `1 - cn`, `1 - dn` (relative accuracy near 0), switching to
//!    `cn`, `dn` themselves once `1 - cn > 1/4`. Every doubling formula is written as
//!    sums of non-negative terms, e.g. `1 - m sn^4 = cn^2 + sn^2 dn^2` and
//!    `dn(2u) (1 - m sn^4) = k'^2 sn^2 + cn^2 dn^2`, so nothing cancels as `k -> 1`.
//! 3. For `K/2 < |r| <= K`, with `t = K - |r|`: `sn = cd(t)`, `cn = k' sd(t)`,
//!    `dn = k' / dn(t)` (DLMF 22.4.3), which keeps `cn` and `dn` relatively accurate at
//!    their small values near `u = K`.
//! 4. `eps(r) = k'^2 r + (k^2 k'^2 / 3) sn^3 R_D(cn^2, 1, dn^2) + k^2 sn cn / dn`
//!    (DLMF 19.25.10 at `phi = am r`, using `F(am r) = r`): non-negative terms; for
//!    `k^2 sn^2 <= 1/4`, `eps(r) = r - (k^2/3) sn^3 R_D(cn^2, dn^2, 1)` (19.25.9).
//!
//! `|k| > 1` (reciprocal-modulus transformation, DLMF 22.17.2-4, Byrd & Friedman 162.01):
//! `sn(u, k) = sn(k u, 1/k) / k`, `cn(u, k) = dn(k u, 1/k)`, `dn(u, k) = cn(k u, 1/k)`,
//! `am(u, k) = atan2(sn, cn)` (it oscillates in `[-arcsin(1/k), arcsin(1/k)]`), and
//! `eps(u, k) = (1/k) int_0^{k u} cn^2(t, 1/k) dt` -- *not* `E(am(u, k), k)`, which is
//! wrong once `|u| > K(1/k)/k`. The rounding of `k u` is carried as a second term.
//! `k = 1`: `sn = tanh`, `cn = dn = sech` (no overflow for large `|u|`), `am = gd`.

use crate::angle::atan2_first_quadrant;
use crate::carlson::rf_rd;
use crate::error::{finite, EllipticError};
use crate::legendre::SMALL_AMPLITUDE;
use crate::modulus::Modulus;
use crate::pulse::{self, NEAR_ONE, PULSE_MIN};
use crate::reduce::{PI_HI, PI_LO};

mod duplication;
pub(crate) use duplication::duplicate_lanes;
pub use duplication::Series;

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
        Ok(ellipj_with(u, &md, &Series::new(&md), || {
            md.complete_k_dd()
        }))
    } else {
        let rm = md.reciprocal();
        ellipj_reciprocal(u, &md, &rm, &Series::new(&rm), || rm.complete_k_dd())
    }
}

/// `eps(u, k) = int_0^u dn^2(t, k) dt`.
pub fn jacobi_epsilon(u: f64, k: f64) -> Result<f64, EllipticError> {
    let u = finite("u", u)?;
    let md = Modulus::new(k)?;
    if md.is_ordinary() {
        Ok(epsilon_with(u, &md, &Series::new(&md), || {
            (md.complete_k_dd(), md.complete_ke().1)
        }))
    } else {
        let rm = md.reciprocal();
        epsilon_reciprocal(u, &md, &rm, &Series::new(&rm), || {
            (rm.complete_k_dd(), rm.complete_b())
        })
    }
}

/// The argument reduced to `[0, K]` and the functions there.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Quarter {
    /// `sign(u) * sign(r)`: sign of `sn` and `am` before the half-period parity
    sign: f64,
    /// number of half periods `2K` removed
    pub(crate) n: f64,
    /// `|r|`
    r: f64,
    s: f64,
    c: f64,
    d: f64,
    /// `am(|r|)` in `[0, pi/2]`
    am: f64,
    /// `cd = cn / dn` next to `k = 1` (`k'^2 <= NEAR_ONE`, else NaN: `c / d` serves)
    cd: f64,
}

impl Quarter {
    /// `cn / dn` at the reduced point: next to `k = 1` from [`Quarter::cd`] (`cn` and `dn`
    /// nearly equal there, each with its own rounding).
    #[inline]
    fn cd_ratio(&self) -> f64 {
        if self.cd.is_nan() {
            self.c / self.d
        } else {
            self.cd
        }
    }
}

/// Step 1 of the method: `u + u_lo` (with `u_lo` a tiny correction, 0 unless `u` is a
/// rounded product) reduced by multiples of `2K`, and the argument `t` of the duplication.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Reduction {
    sign: f64,
    n: f64,
    r: f64,
    /// `|r| > K/2`: the functions come from `t = K - |r|` (step 3)
    reflect: bool,
    /// the argument of the duplication
    pub(crate) t: f64,
}

impl Reduction {
    /// Whether the reduction needs `K` (`K >= pi/2`, so `|u| <= pi/4` needs none).
    #[inline]
    pub(crate) fn needs_k(u: f64) -> bool {
        u.abs() > std::f64::consts::FRAC_PI_4
    }

    /// `kk = (K_hi, K_lo)`, ignored unless [`Reduction::needs_k`].
    #[inline]
    pub(crate) fn new(u: f64, u_lo: f64, kk: (f64, f64)) -> Reduction {
        let su = if u < 0.0 { -1.0 } else { 1.0 };
        let (au, alo) = (u.abs(), su * u_lo);
        let (n, r, kk, kk_lo) = if Reduction::needs_k(u) {
            let (kk, kk_lo) = kk;
            let n = (au / (2.0 * kk)).round_ties_even();
            (
                n,
                ((-2.0 * n).mul_add(kk, au) - 2.0 * n * kk_lo) + alo,
                kk,
                kk_lo,
            )
        } else {
            (0.0, au + alo, f64::INFINITY, 0.0)
        };
        let sign = if r < 0.0 { -su } else { su };
        // |r| <= K up to the rounding of the reduction
        let ar = r.abs().min(kk);
        let reflect = ar > 0.5 * kk;
        Reduction {
            sign,
            n,
            r: ar,
            reflect,
            t: if reflect { (kk - ar) + kk_lo } else { ar },
        }
    }

    /// `(sn, cn, dn, am)` at `|r|` from `(sn, cn, dn)(t)`.
    #[inline]
    pub(crate) fn quarter(&self, md: &Modulus, dup: (f64, f64, f64)) -> Quarter {
        let near_one = md.kc2 <= NEAR_ONE;
        let (s, c, d, am, cd) = if !self.reflect {
            let (s, c, d) = dup;
            let (c, d, cd) = if near_one {
                // next to k = 1 the doublings double the error of cn ~ sech r at every
                // step: the pulse sums instead (for r >= PULSE_MIN; below, the doublings
                // are few and more accurate), and cd = 1 - k'^2 sn^2 / (dn (dn + cn))
                // (from dn^2 - cn^2 = k'^2 sn^2), whose correction is at most k'
                let (c, d) = if self.r >= PULSE_MIN {
                    pulse::cn_dn(self.r, md)
                } else {
                    (c, d)
                };
                (c, d, 1.0 - md.kc2 * s * s / (d * (d + c)))
            } else {
                (c, d, f64::NAN)
            };
            (s, c, d, atan2_first_quadrant(s, c), cd)
        } else {
            let (st, ct, dt) = dup;
            // next to k = 1, cn(t) and dn(t) from the pulses as above: 1/dn(t) carries
            // their error into cn and dn at r
            let (ct, dt) = if near_one && self.t >= PULSE_MIN {
                pulse::cn_dn(self.t, md)
            } else {
                (ct, dt)
            };
            let kc = md.kc();
            let inv = 1.0 / dt;
            // sn = cd(t) = 1 - k'^2 sn^2(t) / (dn(t) (dn(t) + cn(t))): the correction is
            // at most 1 - 1/sqrt(1 + k') < 0.3, so sn keeps full accuracy as it nears 1
            let sn = 1.0 - md.kc2 * st * st * inv / (dt + ct);
            (
                sn,
                kc * st * inv,
                kc * inv,
                atan2_first_quadrant(ct, kc * st),
                // cd(r) = sn(K - r), without the roundings of k' and 1 / dn(t)
                if near_one { st } else { f64::NAN },
            )
        };
        Quarter {
            sign: self.sign,
            n: self.n,
            r: self.r,
            s,
            c,
            d,
            am,
            cd,
        }
    }
}

/// Reduces `u + u_lo` by multiples of `2K` and evaluates the functions there.
#[inline]
fn quarter(
    u: f64,
    u_lo: f64,
    md: &Modulus,
    ser: &Series,
    big_k: impl FnOnce() -> (f64, f64),
) -> Quarter {
    let kk = if Reduction::needs_k(u) {
        big_k()
    } else {
        (f64::INFINITY, 0.0)
    };
    let red = Reduction::new(u, u_lo, kk);
    let [dup] = duplicate_lanes([red.t], [ser]);
    red.quarter(md, dup)
}

/// `(sn, cn, dn, am)(u, k)` for `|k| <= 1`, with `K(k)` supplied lazily as a
/// double-double `(hi, lo)` ([`Modulus::complete_k_dd`]).
#[inline]
pub fn ellipj_with(
    u: f64,
    md: &Modulus,
    ser: &Series,
    big_k: impl FnOnce() -> (f64, f64),
) -> Jacobi {
    ellipj_lo(u, 0.0, md, ser, big_k)
}

#[inline]
fn ellipj_lo(
    u: f64,
    u_lo: f64,
    md: &Modulus,
    ser: &Series,
    big_k: impl FnOnce() -> (f64, f64),
) -> Jacobi {
    if md.m == 0.0 {
        return circular(u);
    }
    if md.kc2 == 0.0 {
        return hyperbolic(u);
    }
    assemble(u, &quarter(u, u_lo, md, ser, big_k))
}

/// `(sn, cn, dn, am)(u)` from the functions at the reduced point.
#[inline]
pub(crate) fn assemble(u: f64, q: &Quarter) -> Jacobi {
    let parity = if q.n % 2.0 != 0.0 { -1.0 } else { 1.0 };
    let su = if u < 0.0 { -1.0 } else { 1.0 };
    Jacobi {
        sn: parity * q.sign * q.s,
        cn: parity * q.c,
        dn: q.d,
        am: su * q.n.mul_add(PI_HI, q.n.mul_add(PI_LO, su * q.sign * q.am)),
    }
}

/// The values at `u = k v` for `k > 1` from those at `(v, 1/k)` (DLMF 22.17.2-4).
#[inline]
pub(crate) fn from_reciprocal(k: f64, j: Jacobi) -> Jacobi {
    let sn = j.sn / k;
    Jacobi {
        sn,
        cn: j.dn,
        dn: j.cn,
        am: sn.signum() * atan2_first_quadrant(sn.abs(), j.dn),
    }
}

/// `k = 0`: `sn = sin u`, `cn = cos u`, `dn = 1`, `am = u`.
#[inline]
pub(crate) fn circular(u: f64) -> Jacobi {
    let (sn, cn) = u.sin_cos();
    Jacobi {
        sn,
        cn,
        dn: 1.0,
        am: u,
    }
}

/// `k = 1`: `sn = tanh u`, `cn = dn = sech u`, `am = gd u = atan(sinh u)`.
#[inline]
pub(crate) fn hyperbolic(u: f64) -> Jacobi {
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
pub(crate) fn scaled(u: f64, k: f64) -> Result<(f64, f64), EllipticError> {
    let v = k * u;
    if !v.is_finite() {
        return Err(EllipticError::NotFinite {
            arg: "k*u",
            value: v,
        });
    }
    Ok((v, k.mul_add(u, -v)))
}

/// `(sn, cn, dn, am)(u, k)` for `|k| > 1`; `rm` is `md.reciprocal()`, `ser1` its
/// [`Series`] and `big_k1` supplies `K(1/k)` as a double-double.
#[inline]
pub fn ellipj_reciprocal(
    u: f64,
    md: &Modulus,
    rm: &Modulus,
    ser1: &Series,
    big_k1: impl FnOnce() -> (f64, f64),
) -> Result<Jacobi, EllipticError> {
    let (v, v_lo) = scaled(u, md.k)?;
    Ok(from_reciprocal(md.k, ellipj_lo(v, v_lo, rm, ser1, big_k1)))
}

/// `eps(u, k)` for `|k| <= 1`, with `((K_hi, K_lo), E(k))` supplied lazily.
#[inline]
pub fn epsilon_with(
    u: f64,
    md: &Modulus,
    ser: &Series,
    big_ke: impl FnOnce() -> ((f64, f64), f64),
) -> f64 {
    if md.m == 0.0 {
        return u;
    }
    if md.kc2 == 0.0 {
        return u.tanh();
    }
    let mut ee = f64::NAN;
    let q = quarter(u, 0.0, md, ser, || {
        let (kk, e) = big_ke();
        ee = e;
        kk
    });
    eps_assemble(u, &q, md, ee)
}

/// `eps(u, k)`, `k < 1`, from the functions at the reduced point; `ee = E(k)` is used only
/// if a reduction took place.
#[inline]
pub(crate) fn eps_assemble(u: f64, q: &Quarter, md: &Modulus, ee: f64) -> f64 {
    let er = if q.s == 0.0 {
        0.0
    } else if md.m * q.s * q.s <= SMALL_AMPLITUDE {
        // eps(r) = r - (k^2 / 3) sn^3 R_D(cn^2, dn^2, 1) (DLMF 19.25.9 at phi = am r)
        let (_, rd) = rf_rd(q.c * q.c, q.d * q.d, 1.0);
        q.r - md.m / 3.0 * q.s * q.s * q.s * rd
    } else {
        let (_, rd) = rf_rd(q.c * q.c, 1.0, q.d * q.d);
        let s3 = q.s * q.s * q.s;
        md.kc2 * q.r + md.m * md.kc2 / 3.0 * s3 * rd + md.m * q.s * q.cd_ratio()
    };
    let su = if u < 0.0 { -1.0 } else { 1.0 };
    if q.n == 0.0 {
        q.sign * er
    } else {
        su * (2.0 * q.n).mul_add(ee, su * q.sign * er)
    }
}

/// `eps(u, k)` for `|k| > 1`; `big_kb1` supplies `((K_hi, K_lo)(1/k), B(1/k))`, see
/// [`Modulus::complete_b`].
#[inline]
pub fn epsilon_reciprocal(
    u: f64,
    md: &Modulus,
    rm: &Modulus,
    ser1: &Series,
    big_kb1: impl FnOnce() -> ((f64, f64), f64),
) -> Result<f64, EllipticError> {
    let (v, v_lo) = scaled(u, md.k)?;
    let mut bb = f64::NAN;
    let q = quarter(v, v_lo, rm, ser1, || {
        let (kk, b) = big_kb1();
        bb = b;
        kk
    });
    Ok(eps_reciprocal_assemble(v, &q, rm, bb, md.k))
}

/// `eps(u, k)`, `k > 1`, from the functions at the reduced point of `v = k u` with the
/// reciprocal modulus `rm`; `bb = B(1/k)` is used only if a reduction took place.
#[inline]
pub(crate) fn eps_reciprocal_assemble(v: f64, q: &Quarter, rm: &Modulus, bb: f64, k: f64) -> f64 {
    // H(r) = int_0^r cn^2(t, 1/k) dt = (k1'^2 / 3) sn^3 R_D(cn^2, 1, dn^2) + sn cn / dn
    let h = if q.s == 0.0 {
        0.0
    } else if q.s * q.s <= SMALL_AMPLITUDE {
        // H(r) = r - int_0^r sn^2 = r - (1/3) sn^3 R_D(cn^2, dn^2, 1)
        let (_, rd) = rf_rd(q.c * q.c, q.d * q.d, 1.0);
        q.r - q.s * q.s * q.s / 3.0 * rd
    } else {
        let (_, rd) = rf_rd(q.c * q.c, 1.0, q.d * q.d);
        rm.kc2 / 3.0 * q.s * q.s * q.s * rd + q.s * q.cd_ratio()
    };
    let sv = if v < 0.0 { -1.0 } else { 1.0 };
    let total = if q.n == 0.0 {
        q.sign * h
    } else {
        sv * (2.0 * q.n).mul_add(bb, sv * q.sign * h)
    };
    total / k
}
