//! Elliptic functions of a modulus next to the separatrix, given by `v = atanh k` where
//! `k' = 1/cosh v` is too small for a double (`v >= V_SEPARATRIX`, `k' < 1e-130`).
//!
//! High tension (`d -> l` with rotated ends) makes the shapes boundary layers joined by
//! straight parts, with `K(k) ~ gamma l / (2 m)`: at `d = 0.999999` that is `v ~ 1e6`,
//! `k' ~ e^(-1e6)`. Every correction to the `k = 1` forms below is `O(k'^2 K)` in the
//! integrals and `O(k')` in the functions, below `1e-120`, so these are exact in double:
//! - `K = ln(4/k') = v + ln 2`, `E(k) = 1`;
//! - `F(n pi + r) = 2 n K + gd^-1(r)`, `E(n pi + r) = 2 n + sin r` (`|r| <= pi/2`);
//! - with `u = 2 n K + w`, `|w| <= K`: `sn = (-1)^n tanh w`, `cn = (-1)^n sech w`,
//!   `dn = sech w`, `am = n pi + gd(w)`, `eps = 2 n + tanh w`.

use snaprs_elliptic::reduce_pi;
use std::f64::consts::{LN_2, PI};

/// Smallest `v = atanh k` handled here rather than by the ordinary elliptic functions
/// (the two agree to rounding there: `k'^2 ~ 1e-260`).
pub const V_SEPARATRIX: f64 = 300.0;

/// `K(k)` for `k = tanh v`, `v >= V_SEPARATRIX`.
#[inline]
pub fn complete_k(v: f64) -> f64 {
    v + LN_2
}

/// An argument `u = 2 n K + w` of the Jacobi functions, `|w| <= K`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phase {
    /// whole number of half periods `2K`
    pub n: f64,
    pub w: f64,
}

impl Phase {
    /// `self + delta` reduced again to `|w| <= K` (`delta` small against `2K` keeps `w`
    /// exact where the shape bends: the boundary layers have `|w| = O(1)`).
    #[inline]
    pub fn shifted(self, delta: f64, big_k: f64) -> Phase {
        let w = self.w + delta;
        let j = (w / (2.0 * big_k)).round();
        Phase {
            n: self.n + j,
            w: (-2.0 * j).mul_add(big_k, w),
        }
    }

    /// `u` itself (rounded: `2 n K` dominates).
    #[inline]
    pub fn u(self, big_k: f64) -> f64 {
        (2.0 * self.n).mul_add(big_k, self.w)
    }

    fn parity(self) -> f64 {
        if self.n % 2.0 == 0.0 {
            1.0
        } else {
            -1.0
        }
    }

    /// `(sn, cn, dn, am)` at `k = 1 - 0`.
    #[inline]
    pub fn jacobi(self) -> (f64, f64, f64, f64) {
        let sech = 1.0 / self.w.cosh();
        let par = self.parity();
        let gd = self.w.sinh().atan();
        (
            par * self.w.tanh(),
            par * sech,
            sech,
            self.n.mul_add(PI, gd),
        )
    }

    /// `eps(u) = int_0^u dn^2 = 2 n E + tanh w` with `E = 1`.
    #[inline]
    pub fn epsilon(self) -> f64 {
        2.0f64.mul_add(self.n, self.w.tanh())
    }
}

/// `F(phi)` as a [`Phase`] and `E(phi)`: `phi = n pi + r`, `F = 2 n K + gd^-1(r)`,
/// `E = 2 n + sin r`. `|r| = pi/2` gives an infinite `w` (an end at the straight part,
/// infinitely far along the separatrix).
#[inline]
pub fn f_e(phi: f64) -> (Phase, f64) {
    let red = reduce_pi(phi);
    let w = red.sign * (red.s / red.c).asinh();
    (
        Phase { n: red.n, w },
        2.0f64.mul_add(red.n, red.sign * red.s),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use snaprs_elliptic::{e_with, ellipj_with, epsilon_with, f_with, Modulus, Series};

    /// At `v = 300` the ordinary functions (with `k'` exact) are still representable: the
    /// two must agree to rounding.
    #[test]
    fn matches_the_ordinary_functions_at_the_switch() {
        let v = V_SEPARATRIX;
        let md = Modulus::from_parts(v.tanh(), 1.0 / v.cosh()).unwrap();
        let kk = md.complete_k_dd();
        assert!((kk.0 - complete_k(v)).abs() < 1e-13 * kk.0);
        let ser = Series::new(&md);
        for &phi in &[0.3, -1.2, 1.5, 4.0, -7.7, 10.9] {
            let (ph, e) = f_e(phi);
            let f_ord = f_with(phi, &md, || kk).unwrap();
            let e_ord = e_with(phi, &md, || md.complete_ke().1).unwrap();
            assert!((ph.u(complete_k(v)) - f_ord).abs() < 1e-13 * f_ord.abs().max(1.0));
            assert!(
                (e - e_ord).abs() < 1e-14 * e.abs().max(1.0),
                "{phi}: {e} {e_ord}"
            );
        }
        // Jacobi functions at u = 2 n K + w, including next to the turning points u = K
        for &(n, w) in &[
            (0.0, 0.4),
            (1.0, -2.0),
            (-1.0, 30.0),
            (2.0, -299.0),
            (0.0, 299.5),
        ] {
            let ph = Phase { n, w };
            let u = ph.u(complete_k(v));
            let j = ellipj_with(u, &md, &ser, || kk);
            let (sn, cn, dn, am) = ph.jacobi();
            let tol = 1e-13 * u.abs().max(1.0);
            assert!((sn - j.sn).abs() < tol, "sn {n} {w}: {sn} {}", j.sn);
            assert!((cn - j.cn).abs() < tol, "cn {n} {w}: {cn} {}", j.cn);
            assert!((dn - j.dn).abs() < tol, "dn {n} {w}: {dn} {}", j.dn);
            assert!((am - j.am).abs() < tol, "am {n} {w}: {am} {}", j.am);
            let eps = epsilon_with(u, &md, &ser, || (kk, md.complete_ke().1));
            assert!((ph.epsilon() - eps).abs() < tol, "eps {n} {w}");
        }
    }

    #[test]
    fn shifting_keeps_w_within_half_a_period() {
        let kk = complete_k(1e6);
        let ph = Phase { n: 0.0, w: -0.7 }.shifted(4.0 * kk + 0.2, kk);
        assert_eq!(ph.n, 2.0);
        assert!((ph.w + 0.5).abs() < 1e-9);
        let ph = Phase { n: 2.0, w: 0.3 }.shifted(-0.3 - 1e-3, kk);
        assert_eq!(ph.n, 2.0);
        assert!((ph.w + 1e-3).abs() < 1e-15);
    }
}
