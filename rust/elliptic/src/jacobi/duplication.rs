//! Step 2 of the Jacobi functions' method (see [`crate::jacobi`]): the Maclaurin series of
//! `sn`, `1 - cn`, `1 - dn` at `|u| <= 2^-5` for one modulus `k <= 1` ([`Series`], computed
//! once per modulus and shared by a batch), and the conditional duplication (after
//! Fukushima, Numer. Math. 2013) back to `0 <= t <= K/2` on independent lanes
//! ([`duplicate_lanes`]), every doubling written as sums of non-negative terms (DLMF
//! 22.13.1-3, 22.10.1-3 for the coefficients).

use crate::modulus::Modulus;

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
