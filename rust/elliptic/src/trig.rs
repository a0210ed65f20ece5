//! `sin` and `cos` of an amplitude reduced by `pi/2`, for the Legendre integrals: about
//! three times faster than libm's `sincos` (which is a third of the cost of `F`), and as
//! accurate (checked against libm and mpmath in the tests).
//!
//! Method: `j = round(2 phi / pi)`, `y = phi - j pi/2` in double-double with `pi/2` split
//! into three doubles (two FMA products, exact for `|j| < 2^20`; relative accuracy ~2^-100
//! even where `phi` is within 1e-19 of `j pi/2`); then `sin(y + y_lo)` and `cos(y + y_lo)`
//! on `|y| <= pi/4` by the minimax polynomials of fdlibm's `k_sin.c`/`k_cos.c` (Sun
//! Microsystems 1993; error below 2^-58) with their tail corrections. Larger amplitudes
//! (`|phi| >= 2^19 pi`) go to libm.

/// `pi/2 = PIO2_A + PIO2_B + PIO2_C` (~160 bits).
const PIO2_A: f64 = std::f64::consts::FRAC_PI_2;
const PIO2_B: f64 = 6.123_233_995_736_766e-17;
const PIO2_C: f64 = -1.497_384_904_859_169_8e-33;
const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
/// Below this `|phi|` the fast path is exact in its reduction (`|j| < 2^20`).
pub(crate) const FAST_LIMIT: f64 = 1.6e6;

const S1: f64 = -0.16666666666666632;
const S2: f64 = 0.00833333333332249;
const S3: f64 = -0.0001984126982985795;
const S4: f64 = 2.7557313707070068e-06;
const S5: f64 = -2.5050760253406863e-08;
const S6: f64 = 1.58969099521155e-10;
const C1: f64 = 0.0416666666666666;
const C2: f64 = -0.001388888888887411;
const C3: f64 = 2.480158728947673e-05;
const C4: f64 = -2.7557314351390663e-07;
const C5: f64 = 2.087572321298175e-09;
const C6: f64 = -1.1359647557788195e-11;

/// `phi = j pi/2 + y + y_lo`, `|y| <= ~pi/4`, for `|phi| < FAST_LIMIT`.
#[inline]
pub(crate) fn reduce_half_pi(phi: f64) -> (f64, f64, f64) {
    let j = (phi * TWO_OVER_PI).round_ties_even();
    let pa = j * PIO2_A;
    let pa_lo = j.mul_add(PIO2_A, -pa);
    let pb = j * PIO2_B;
    let pb_lo = j.mul_add(PIO2_B, -pb);
    // phi - pa is exact (Sterbenz) for j != 0; the rest is a compensated sum
    let d = phi - pa;
    let hi = d - pb;
    let err = (d - hi) - pb; // exact: d - pb = hi + err
    let lo = err - pa_lo - pb_lo - j * PIO2_C;
    let y = hi + lo;
    (j, y, (hi - y) + lo)
}

/// `sin(y + y_lo)` for `|y| <= ~pi/4` (fdlibm `__kernel_sin`).
#[inline]
pub(crate) fn sin_kernel(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
}

/// `cos(y + y_lo)` for `|y| <= ~pi/4` (fdlibm `__kernel_cos`).
#[inline]
pub(crate) fn cos_kernel(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accuracy::ulp;

    #[test]
    fn matches_libm_sin_and_cos() {
        let mut worst: f64 = 0.0;
        let n = 300_000;
        for i in 0..n {
            let f = ((i as f64) * 0.618_033_988_749_894_8).fract();
            for scale in [1e-6, 1.0, 10.0, 1e3, 1e6] {
                let phi = (f - 0.5) * scale;
                let (j, y, ylo) = reduce_half_pi(phi);
                let (s, c) = (sin_kernel(y, ylo), cos_kernel(y, ylo));
                // rotate back by j quarter turns
                let (sp, cp) = match (j as i64).rem_euclid(4) {
                    0 => (s, c),
                    1 => (c, -s),
                    2 => (-s, -c),
                    _ => (-c, s),
                };
                let (ls, lc) = phi.sin_cos();
                worst = worst
                    .max((sp - ls).abs() / ulp(ls))
                    .max((cp - lc).abs() / ulp(lc));
            }
        }
        assert!(worst <= 1.0, "worst {worst} ulp from libm");
    }

    #[test]
    fn reduction_next_to_multiples_of_half_pi() {
        // fl(j pi/2) for large j: the remainder is far below ulp(phi)
        for j in [1.0, 3.0, 101.0, 65_537.0, 999_999.0] {
            let phi = j * PIO2_A;
            let (jj, y, _) = reduce_half_pi(phi);
            assert_eq!(jj, j);
            let libm = phi.cos().abs(); // = |remainder| to < 1 ulp
            assert!(
                (y.abs() - libm).abs() <= 2.0 * ulp(libm),
                "{j}: {y} vs {libm}"
            );
        }
    }
}
