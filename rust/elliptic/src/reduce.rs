//! Exact reduction of an amplitude by multiples of `pi`.
//!
//! `F(phi + n pi, k) = F(phi, k) + 2 n K(k)` and likewise for `E` (DLMF 19.2.10). The
//! reduced amplitude `r = phi - n pi` is never formed by subtraction: its sine and cosine
//! are `(-1)^n sin(phi)` and `(-1)^n cos(phi)`, and libm evaluates those correctly for
//! every double (with its own exact reduction), so amplitudes of thousands of turns and
//! amplitudes within 1e-16 of `(j + 1/2) pi` keep full relative accuracy.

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
    let (mut sp, mut cp) = phi.sin_cos();
    let mut n = (phi / PI_HI).round();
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

#[cfg(test)]
mod tests {
    use super::*;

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
