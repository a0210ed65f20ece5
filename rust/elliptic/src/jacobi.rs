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

/// Largest argument of the series (step 2 of the method): with the terms below, the
/// truncation error is under 1e-20 relative for every `m` in `[0, 1]`.
const SERIES_MAX: f64 = 1.0 / 32.0;
/// Switch from `1 - cn, 1 - dn` to `cn, dn` once `1 - cn` exceeds this.
const SWITCH: f64 = 0.25;

/// `p(m) = sum c_i m^i` (Horner).
#[inline]
fn poly(m: f64, c: &[f64]) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ci| acc.mul_add(m, ci))
}

/// Maclaurin coefficients times `j!` as polynomials in `m` (lowest degree first), derived
/// from `sn' = cn dn`, `cn' = -sn dn`, `dn' = -m sn cn` (DLMF 22.13.1-3, 22.10.1-3).
const SN: [&[f64]; 6] = [
    &[-1.0, -1.0],
    &[1.0, 14.0, 1.0],
    &[-1.0, -135.0, -135.0, -1.0],
    &[1.0, 1228.0, 5478.0, 1228.0, 1.0],
    &[-1.0, -11069.0, -165_826.0, -165_826.0, -11069.0, -1.0],
    &[
        1.0,
        99642.0,
        4_494_351.0,
        13_180_268.0,
        4_494_351.0,
        99642.0,
        1.0,
    ],
];
/// `1 - cn`: coefficients of `u^4 .. u^12` (times `j!`).
const CN: [&[f64]; 5] = [
    &[-1.0, -4.0],
    &[1.0, 44.0, 16.0],
    &[-1.0, -408.0, -912.0, -64.0],
    &[1.0, 3688.0, 30768.0, 15808.0, 256.0],
    &[
        -1.0,
        -33212.0,
        -870_640.0,
        -1_538_560.0,
        -259_328.0,
        -1024.0,
    ],
];
/// `1 - dn`: coefficients of `u^4 .. u^12` divided by `m` (times `j!`).
const DN: [&[f64]; 5] = [
    &[-4.0, -1.0],
    &[16.0, 44.0, 1.0],
    &[-64.0, -912.0, -408.0, -1.0],
    &[256.0, 15808.0, 30768.0, 3688.0, 1.0],
    &[
        -1024.0,
        -259_328.0,
        -1_538_560.0,
        -870_640.0,
        -33212.0,
        -1.0,
    ],
];
/// `1 / j!` for `j = 0..=13`.
const INV_FACT: [f64; 14] = [
    1.0,
    1.0,
    0.5,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5040.0,
    1.0 / 40320.0,
    1.0 / 362_880.0,
    1.0 / 3_628_800.0,
    1.0 / 39_916_800.0,
    1.0 / 479_001_600.0,
    1.0 / 6_227_020_800.0,
];

/// The Maclaurin coefficients of `sn` (`u^3 .. u^13`), `1 - cn` and `(1 - dn)/m`
/// (`u^4 .. u^12`) for one modulus `k <= 1`, with `m = k^2` and `k'^2`: computed once per
/// modulus and shared by every point of a batch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Series {
    sn: [f64; 6],
    cn: [f64; 5],
    dn: [f64; 5],
    m: f64,
    kc2: f64,
}

impl Series {
    /// Coefficients for the modulus `md` (`k <= 1`; for `k > 1` pass its reciprocal).
    pub fn new(md: &Modulus) -> Series {
        let m = md.m;
        let mut sn = [0.0; 6];
        let mut cn = [0.0; 5];
        let mut dn = [0.0; 5];
        for j in 0..6 {
            sn[j] = poly(m, SN[j]) * INV_FACT[2 * j + 3];
        }
        for j in 0..5 {
            cn[j] = poly(m, CN[j]) * INV_FACT[2 * j + 4];
            dn[j] = poly(m, DN[j]) * INV_FACT[2 * j + 4];
        }
        Series {
            sn,
            cn,
            dn,
            m,
            kc2: md.kc2,
        }
    }

    /// `(sn, 1 - cn, 1 - dn)(u)`, `|u| <= SERIES_MAX`.
    #[inline]
    fn eval(&self, u: f64) -> (f64, f64, f64) {
        let u2 = u * u;
        let mut ps = 0.0_f64;
        for j in (0..6).rev() {
            ps = ps.mul_add(u2, self.sn[j]);
        }
        let (mut pc, mut pd) = (0.0_f64, 0.0_f64);
        for j in (0..5).rev() {
            pc = pc.mul_add(u2, self.cn[j]);
            pd = pd.mul_add(u2, self.dn[j]);
        }
        let s = (u * u2).mul_add(ps, u);
        let a = 0.5 * u2 + u2 * u2 * pc;
        let b = self.m * (0.5 * u2 + u2 * u2 * pd);
        (s, a, b)
    }
}

/// `(sn, cn, dn)(t)` for `0 <= t <= K/2` (`m = k^2 <= 1`), on `L` independent lanes,
/// each with its own modulus. A lane performs exactly the operations of a one-lane call
/// (lanes that have finished their doublings, or not yet switched mode, keep their
/// values), so results are bitwise independent of the other lanes.
#[inline]
pub(crate) fn duplicate_lanes<const L: usize>(
    t: [f64; L],
    ser: [&Series; L],
) -> [(f64, f64, f64); L] {
    let mut n = [0u32; L];
    let (mut s, mut a, mut b) = ([0.0; L], [0.0; L], [0.0; L]);
    for l in 0..L {
        let mut u = t[l];
        while u > SERIES_MAX {
            u *= 0.5;
            n[l] += 1;
        }
        (s[l], a[l], b[l]) = ser[l].eval(u);
    }
    let steps = n.iter().copied().max().unwrap_or(0);
    let (mut c, mut d) = ([0.0; L], [0.0; L]);
    let mut complementary = [true; L];
    for i in 0..steps {
        for l in 0..L {
            if i >= n[l] {
                continue;
            }
            let (m, kc2) = (ser[l].m, ser[l].kc2);
            if complementary[l] && a[l] <= SWITCH {
                // doublings on (sn, 1 - cn, 1 - dn), with 1 - cn dn = a + b - ab and
                // 1 - m sn^4 = cn^2 + sn^2 dn^2: sn(2u) = 2 sn (1 + (w - t)/(1 - w))
                // rounds once
                let s2 = s[l] * s[l];
                let t1 = a[l] + b[l] - a[l] * b[l];
                let w = m * s2 * s2;
                let den = 1.0 / (1.0 - w);
                let cc = 1.0 - a[l];
                let dd = 1.0 - b[l];
                let two_s = 2.0 * s[l];
                let s2den = 2.0 * s2 * den;
                a[l] = s2den * dd * dd;
                b[l] = s2den * m * cc * cc;
                s[l] = two_s.mul_add((w - t1) * den, two_s);
            } else {
                if complementary[l] {
                    (c[l], d[l]) = (1.0 - a[l], 1.0 - b[l]);
                    complementary[l] = false;
                }
                // doublings on (sn, cn, dn): every numerator is a sum of non-negative terms
                let s2 = s[l] * s[l];
                let c2 = c[l] * c[l];
                let d2 = d[l] * d[l];
                let den = 1.0 / s2.mul_add(d2, c2);
                let sn = 2.0 * s[l] * c[l] * d[l] * den;
                c[l] = (m * c2).mul_add(c2, kc2 * (2.0 * c2 - 1.0)) * den;
                d[l] = kc2.mul_add(s2, c2 * d2) * den;
                s[l] = sn;
            }
        }
    }
    let mut out = [(0.0, 0.0, 0.0); L];
    for l in 0..L {
        if complementary[l] {
            (c[l], d[l]) = (1.0 - a[l], 1.0 - b[l]);
        }
        out[l] = (s[l], c[l], d[l]);
    }
    out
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
