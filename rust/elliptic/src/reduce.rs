//! Exact reduction of an amplitude by multiples of `pi`.
//!
//! `F(phi + n pi, k) = F(phi, k) + 2 n K(k)` and likewise for `E` (DLMF 19.2.10). The
//! reduced amplitude `r = phi - n pi` is never formed by subtraction: its sine and cosine
//! are `(-1)^n sin(phi)` and `(-1)^n cos(phi)`, and libm evaluates those correctly for
//! every double (with its own exact reduction), so amplitudes of thousands of turns and
//! amplitudes within 1e-16 of `(j + 1/2) pi` keep full relative accuracy. Below
//! `|phi| < 1.6e6` a faster reduction by `pi/2` in double-double with fdlibm's kernels
//! ([`crate::trig`]) gives the same accuracy.

use crate::trig::{cos_kernel, reduce_half_pi, sin_kernel, FAST_LIMIT};

/// `pi` as a double-double: `PI_HI + PI_LO` carries ~107 bits.
pub const PI_HI: f64 = std::f64::consts::PI;
pub const PI_LO: f64 = 1.224_646_799_147_353_2e-16;

/// An amplitude split as `phi = n pi + r` with `|r| <= pi/2`.
#[derive(Debug, Clone, Copy)]
pub struct Reduced {
    /// number of half turns (a whole number, as a float)
    pub n: f64,
    /// sign of `r` (+1 or -1)
    pub sign: f64,
    /// `|sin r|`
    pub s: f64,
    /// `cos r >= 0`
    pub c: f64,
}

/// Splits `phi` (finite) as `n pi + r`, `|r| <= pi/2`, returning `n`, `sign(r)`, `|sin r|`,
/// `cos r`.
#[inline]
pub fn reduce_pi(phi: f64) -> Reduced {
    if phi.abs() < FAST_LIMIT {
        return reduce_pi_fast(phi);
    }
    let (mut sp, mut cp) = phi.sin_cos();
    let mut n = (phi / PI_HI).round_ties_even();
    if n % 2.0 != 0.0 {
        sp = -sp;
        cp = -cp;
    }
    // phi / pi was rounded: near r = +-pi/2 the nearest whole number can be off by one,
    // which the sign of cos r (exact from libm) reveals.
    if cp < 0.0 {
        n += if sp > 0.0 { 1.0 } else { -1.0 };
        sp = -sp;
        cp = -cp;
    }
    Reduced {
        n,
        sign: if sp < 0.0 { -1.0 } else { 1.0 },
        s: sp.abs(),
        c: cp,
    }
}

/// [`reduce_pi`] through the reduction by `pi/2` of [`crate::trig`] (`|phi| < FAST_LIMIT`).
#[inline]
fn reduce_pi_fast(phi: f64) -> Reduced {
    let (j, y, y_lo) = reduce_half_pi(phi);
    let (sy, cy) = (sin_kernel(y, y_lo), cos_kernel(y, y_lo));
    // phi = j pi/2 + y: for even j, r = y; for odd j, r = y -+ pi/2 keeps |r| <= pi/2.
    // Written as selects: with random amplitudes these branches would mispredict half
    // the time.
    let odd = (j as i64) & 1 != 0;
    let up = y > 0.0;
    let shift = if up { 0.5 } else { -0.5 };
    let n = 0.5 * j + if odd { shift } else { 0.0 };
    let sr = if odd {
        if up {
            -cy
        } else {
            cy
        }
    } else {
        sy
    };
    let cr = if odd {
        if up {
            sy
        } else {
            (-sy).max(0.0)
        }
    } else {
        cy
    };
    Reduced {
        n,
        sign: if sr < 0.0 { -1.0 } else { 1.0 },
        s: sr.abs(),
        c: cr,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_and_libm_paths_agree() {
        let mut worst: f64 = 0.0;
        for i in 0..200_000 {
            let f = ((i as f64) * 0.618_033_988_749_894_8).fract();
            for scale in [1e-9, 3.0, 40.0, 3e3, 3e5] {
                let phi = (f - 0.5) * scale;
                let a = reduce_pi_fast(phi);
                let (mut sp, mut cp) = phi.sin_cos();
                if a.n % 2.0 != 0.0 {
                    sp = -sp;
                    cp = -cp;
                }
                let ulp = crate::accuracy::ulp;
                worst = worst.max((a.sign * a.s - sp).abs() / ulp(sp));
                worst = worst.max((a.c - cp).abs() / ulp(cp));
                assert!(a.c >= 0.0 && (phi - a.n * PI_HI).abs() <= 1.6, "{phi}");
            }
        }
        assert!(worst <= 1.0, "worst {worst} ulp");
    }

    #[test]
    fn reduction_of_points_next_to_half_turns() {
        let r = reduce_pi(std::f64::consts::FRAC_PI_2);
        assert_eq!(r.n, 0.0);
        assert_eq!(r.sign, 1.0);
        assert!(r.c > 0.0 && r.c < 1e-16);
        let r = reduce_pi(-std::f64::consts::FRAC_PI_2);
        assert_eq!((r.n, r.sign), (0.0, -1.0));
        for j in [-7.0, -3.0, -1.0, 1.0, 3.0, 5.0, 201.0] {
            let phi = j * std::f64::consts::FRAC_PI_2;
            let r = reduce_pi(phi);
            assert!(r.c >= 0.0 && r.s <= 1.0);
            let back = r.n * PI_HI + r.sign * r.s.atan2(r.c);
            assert!(
                (back - phi).abs() <= 4.0 * f64::EPSILON * phi.abs(),
                "{j}: {back} {phi}"
            );
        }
        let r = reduce_pi(100.0 * PI_HI);
        assert_eq!(r.n, 100.0);
        assert!(r.s < 1e-12);
    }
}
