//! Carlson's symmetric integrals `R_F` and `R_D` by the duplication theorem.
//!
//! Method: Carlson, "Numerical computation of real or complex elliptic integrals",
//! Numer. Algorithms 10 (1995), DLMF 19.36.1 (R_F, series to 7th order) and 19.36.2
//! (R_D, 5th order). The stopping rule is Carlson's a-priori bound
//! `4^-n Q < |A_n|` and the final deviations use `X = (A_0 - x_0) / (4^n A_n)`, which
//! avoids the cancellation of `A_n - x_n`.
//!
//! Domain: `x, y, z >= 0`, at most one of them zero (`z > 0` for `R_D`). The callers in
//! this crate guarantee it, so these functions do not check (they are on the hot path).
//! Measured accuracy: see `tests/accuracy.rs` (through `F`, `E`, `K`, `E(k)`).

/// `(3 eps)^(-1/8)`: the 7th-order `R_F` series then has truncation error below `eps`.
const RF_Q: f64 = 78.895_969_078_640_8;
/// `(eps / 4)^(-1/6)` for the 5th-order `R_D` series.
const RD_Q: f64 = 512.0;
/// Every loop is capped; the a-priori bound needs at most ~40 steps for any doubles.
const MAX_STEPS: usize = 80;

#[inline]
fn max3(a: f64, b: f64, c: f64) -> f64 {
    a.max(b).max(c)
}

/// Carlson's `R_F(x, y, z) = 1/2 int_0^inf dt / sqrt((t+x)(t+y)(t+z))`.
#[inline]
pub fn rf(x: f64, y: f64, z: f64) -> f64 {
    let (x0, y0) = (x, y);
    let (mut x, mut y, mut z) = (x, y, z);
    let a0 = (x + y + z) / 3.0;
    let mut a = a0;
    let mut q = RF_Q * max3((a0 - x).abs(), (a0 - y).abs(), (a0 - z).abs());
    let mut f = 1.0;
    for _ in 0..MAX_STEPS {
        if q < a {
            break;
        }
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        a = (a + lam) * 0.25;
        x = (x + lam) * 0.25;
        y = (y + lam) * 0.25;
        z = (z + lam) * 0.25;
        q *= 0.25;
        f *= 4.0;
    }
    let fa = a * f;
    let xx = (a0 - x0) / fa;
    let yy = (a0 - y0) / fa;
    let zz = -xx - yy;
    let e2 = xx * yy - zz * zz;
    let e3 = xx * yy * zz;
    let poly = 1.0
        + e3 * (1.0 / 14.0 + 3.0 / 104.0 * e3)
        + e2 * (-1.0 / 10.0 + e2 / 24.0 - 3.0 / 44.0 * e3 - 5.0 / 208.0 * e2 * e2 + e2 * e3 / 16.0);
    poly / a.sqrt()
}

/// `R_F(x, y, z)` and `R_D(x, y, z)` together: both share the duplication of `(x, y, z)`,
/// so the pair costs about one `R_D`. `R_D(x, y, z) = 3/2 int_0^inf dt /
/// (sqrt((t+x)(t+y)) (t+z)^(3/2))` is symmetric in `x, y` only: `z` is its third argument.
#[inline]
pub fn rf_rd(x: f64, y: f64, z: f64) -> (f64, f64) {
    let (x0, y0) = (x, y);
    let (mut x, mut y, mut z) = (x, y, z);
    let af0 = (x + y + z) / 3.0;
    let ad0 = (x + y + 3.0 * z) / 5.0;
    let mut af = af0;
    let mut ad = ad0;
    let mut qf = RF_Q * max3((af0 - x).abs(), (af0 - y).abs(), (af0 - z).abs());
    let mut qd = RD_Q * max3((ad0 - x).abs(), (ad0 - y).abs(), (ad0 - z).abs());
    let mut f = 1.0;
    let mut sum = 0.0;
    for _ in 0..MAX_STEPS {
        if qf < af && qd < ad {
            break;
        }
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        sum += 1.0 / (f * sz * (z + lam));
        af = (af + lam) * 0.25;
        ad = (ad + lam) * 0.25;
        x = (x + lam) * 0.25;
        y = (y + lam) * 0.25;
        z = (z + lam) * 0.25;
        qf *= 0.25;
        qd *= 0.25;
        f *= 4.0;
    }
    // R_F, 7th order
    let fa = af * f;
    let xx = (af0 - x0) / fa;
    let yy = (af0 - y0) / fa;
    let zz = -xx - yy;
    let e2 = xx * yy - zz * zz;
    let e3 = xx * yy * zz;
    let poly = 1.0
        + e3 * (1.0 / 14.0 + 3.0 / 104.0 * e3)
        + e2 * (-1.0 / 10.0 + e2 / 24.0 - 3.0 / 44.0 * e3 - 5.0 / 208.0 * e2 * e2 + e2 * e3 / 16.0);
    let rf = poly / af.sqrt();
    // R_D, 5th order: X + Y + 3Z = 0
    let fa = ad * f;
    let xx = (ad0 - x0) / fa;
    let yy = (ad0 - y0) / fa;
    let zz = -(xx + yy) / 3.0;
    let ea = xx * yy;
    let eb = zz * zz;
    let ec = ea - eb;
    let ed = ea - 6.0 * eb;
    let ee = ed + ec + ec;
    let s1 = ed * (ed * (9.0 / 88.0) - zz * ee * (9.0 / 52.0) - 3.0 / 14.0);
    let s2 = zz * (ee / 6.0 + zz * (-ec * (9.0 / 22.0) + zz * ea * (3.0 / 26.0)));
    let rd = 3.0 * sum + (1.0 + s1 + s2) / (f * ad * ad.sqrt());
    (rf, rd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_are_the_stated_powers_of_eps() {
        let eps = f64::EPSILON;
        assert!((RF_Q - (3.0 * eps).powf(-1.0 / 8.0)).abs() < 1e-9 * RF_Q);
        assert!((RD_Q - (eps / 4.0).powf(-1.0 / 6.0)).abs() < 1e-9 * RD_Q);
    }

    #[test]
    fn closed_forms() {
        // R_F(x, x, x) = x^-1/2, R_D(x, x, x) = x^-3/2
        let (f, d) = rf_rd(4.0, 4.0, 4.0);
        assert_eq!(f, 0.5);
        assert_eq!(d, 0.125);
        // R_F(0, 1, 1) = pi/2 (DLMF 19.20.1)
        assert!((rf(0.0, 1.0, 1.0) - std::f64::consts::FRAC_PI_2).abs() < 4e-16);
        // R_D(0, 2, 1) = 3 Gamma(3/4)^2 / sqrt(2 pi) (DLMF 19.20.22): 1.7972103521033884...
        let (_, d) = rf_rd(0.0, 2.0, 1.0);
        assert!((d - 1.797_210_352_103_388_4).abs() < 8e-16);
    }

    #[test]
    fn joint_rf_equals_rf() {
        for &(x, y, z) in &[(0.0, 0.3, 1.0), (1e-12, 1.0, 1e-9), (2.0, 3.0, 4.0)] {
            let (f, _) = rf_rd(x, y, z);
            let g = rf(x, y, z);
            assert!(
                (f - g).abs() <= 4.0 * f64::EPSILON * g,
                "{x} {y} {z}: {f} {g}"
            );
        }
    }
}
