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

use std::cmp::Ordering;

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
    rf_lanes([x], [y], [z])[0]
}

/// `R_F(x, y, z)` and `R_D(x, y, z)` together: both share the duplication of `(x, y, z)`,
/// so the pair costs about one `R_D`. `R_D(x, y, z) = 3/2 int_0^inf dt /
/// (sqrt((t+x)(t+y)) (t+z)^(3/2))` is symmetric in `x, y` only: `z` is its third argument.
#[inline]
pub fn rf_rd(x: f64, y: f64, z: f64) -> (f64, f64) {
    let (f, d) = rf_rd_lanes([x], [y], [z]);
    (f[0], d[0])
}

/// `R_F` on `L` independent lanes. Each lane performs exactly the operations of the
/// one-lane call (a lane that has converged stops updating), so the result of a lane is
/// bitwise the same whatever the other lanes hold; running lanes together only lets the
/// processor overlap their (latency-bound) square-root chains.
#[inline]
pub fn rf_lanes<const L: usize>(x: [f64; L], y: [f64; L], z: [f64; L]) -> [f64; L] {
    let (x0, y0) = (x, y);
    let (mut x, mut y, mut z) = (x, y, z);
    let mut a0 = [0.0; L];
    let mut q = [0.0; L];
    for l in 0..L {
        a0[l] = (x[l] + y[l] + z[l]) / 3.0;
        q[l] = RF_Q
            * max3(
                (a0[l] - x[l]).abs(),
                (a0[l] - y[l]).abs(),
                (a0[l] - z[l]).abs(),
            );
    }
    let mut a = a0;
    let mut f = [1.0; L];
    for _ in 0..MAX_STEPS {
        let mut active = [false; L];
        for l in 0..L {
            active[l] = !matches!(q[l].partial_cmp(&a[l]), Some(Ordering::Less));
        }
        if !active.contains(&true) {
            break;
        }
        for l in 0..L {
            let (sx, sy, sz) = (x[l].sqrt(), y[l].sqrt(), z[l].sqrt());
            let lam = sx * (sy + sz) + sy * sz;
            if active[l] {
                a[l] = (a[l] + lam) * 0.25;
                x[l] = (x[l] + lam) * 0.25;
                y[l] = (y[l] + lam) * 0.25;
                z[l] = (z[l] + lam) * 0.25;
                q[l] *= 0.25;
                f[l] *= 4.0;
            }
        }
    }
    let mut out = [0.0; L];
    for l in 0..L {
        out[l] = rf_series(a0[l], x0[l], y0[l], a[l] * f[l]) / a[l].sqrt();
    }
    out
}

/// [`rf_lanes`] for four lanes in one SIMD register ([`wide::f64x4`]): the same IEEE
/// operations lane by lane (no fused operations), so bitwise equal to four one-lane calls.
#[inline]
pub fn rf_x4(x: [f64; 4], y: [f64; 4], z: [f64; 4]) -> [f64; 4] {
    use wide::f64x4;
    let (x0, y0) = (f64x4::new(x), f64x4::new(y));
    let (mut xv, mut yv, mut zv) = (x0, y0, f64x4::new(z));
    let a0 = (xv + yv + zv) / f64x4::splat(3.0);
    // max of non-negative numbers: the order of the two max operations does not matter
    let mut q = f64x4::splat(RF_Q) * (a0 - xv).abs().max((a0 - yv).abs()).max((a0 - zv).abs());
    let mut a = a0;
    let mut f = f64x4::splat(1.0);
    let quarter = f64x4::splat(0.25);
    let four = f64x4::splat(4.0);
    for _ in 0..MAX_STEPS {
        // a lane is done once q < a (NaN lanes never finish, as in the one-lane loop)
        let done = q.simd_lt(a);
        if done.all() {
            break;
        }
        let (sx, sy, sz) = (xv.sqrt(), yv.sqrt(), zv.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        a = done.bitselect(a, (a + lam) * quarter);
        xv = done.bitselect(xv, (xv + lam) * quarter);
        yv = done.bitselect(yv, (yv + lam) * quarter);
        zv = done.bitselect(zv, (zv + lam) * quarter);
        q = done.bitselect(q, q * quarter);
        f = done.bitselect(f, f * four);
    }
    // the 7th-order series, as in `rf_series`, on all lanes at once
    let fa = a * f;
    let xx = (a0 - x0) / fa;
    let yy = (a0 - y0) / fa;
    let zz = -xx - yy;
    let e2 = xx * yy - zz * zz;
    let e3 = xx * yy * zz;
    let c = f64x4::splat;
    let poly = c(1.0)
        + e3 * (c(1.0 / 14.0) + c(3.0 / 104.0) * e3)
        + e2 * (c(-1.0 / 10.0) + e2 / c(24.0) - c(3.0 / 44.0) * e3 - c(5.0 / 208.0) * e2 * e2
            + e2 * e3 / c(16.0));
    (poly / a.sqrt()).to_array()
}

/// 7th-order series of `R_F` (DLMF 19.36.1) times `sqrt(A_n)`, from `X = (A0 - x0)/(4^n A_n)`.
#[inline]
fn rf_series(a0: f64, x0: f64, y0: f64, fa: f64) -> f64 {
    let xx = (a0 - x0) / fa;
    let yy = (a0 - y0) / fa;
    let zz = -xx - yy;
    let e2 = xx * yy - zz * zz;
    let e3 = xx * yy * zz;
    1.0 + e3 * (1.0 / 14.0 + 3.0 / 104.0 * e3)
        + e2 * (-1.0 / 10.0 + e2 / 24.0 - 3.0 / 44.0 * e3 - 5.0 / 208.0 * e2 * e2 + e2 * e3 / 16.0)
}

/// `(R_F, R_D)` on `L` independent lanes, bitwise equal to one-lane calls (see
/// [`rf_lanes`]).
#[inline]
pub fn rf_rd_lanes<const L: usize>(x: [f64; L], y: [f64; L], z: [f64; L]) -> ([f64; L], [f64; L]) {
    let (x0, y0) = (x, y);
    let (mut x, mut y, mut z) = (x, y, z);
    let mut af0 = [0.0; L];
    let mut ad0 = [0.0; L];
    let mut qf = [0.0; L];
    let mut qd = [0.0; L];
    for l in 0..L {
        af0[l] = (x[l] + y[l] + z[l]) / 3.0;
        ad0[l] = (x[l] + y[l] + 3.0 * z[l]) / 5.0;
        qf[l] = RF_Q
            * max3(
                (af0[l] - x[l]).abs(),
                (af0[l] - y[l]).abs(),
                (af0[l] - z[l]).abs(),
            );
        qd[l] = RD_Q
            * max3(
                (ad0[l] - x[l]).abs(),
                (ad0[l] - y[l]).abs(),
                (ad0[l] - z[l]).abs(),
            );
    }
    let (mut af, mut ad) = (af0, ad0);
    let mut f = [1.0; L];
    let mut sum = [0.0; L];
    for _ in 0..MAX_STEPS {
        let mut active = [false; L];
        for l in 0..L {
            let f_done = matches!(qf[l].partial_cmp(&af[l]), Some(Ordering::Less));
            let d_done = matches!(qd[l].partial_cmp(&ad[l]), Some(Ordering::Less));
            active[l] = !(f_done && d_done);
        }
        if !active.contains(&true) {
            break;
        }
        for l in 0..L {
            let (sx, sy, sz) = (x[l].sqrt(), y[l].sqrt(), z[l].sqrt());
            let lam = sx * (sy + sz) + sy * sz;
            if active[l] {
                sum[l] += 1.0 / (f[l] * sz * (z[l] + lam));
                af[l] = (af[l] + lam) * 0.25;
                ad[l] = (ad[l] + lam) * 0.25;
                x[l] = (x[l] + lam) * 0.25;
                y[l] = (y[l] + lam) * 0.25;
                z[l] = (z[l] + lam) * 0.25;
                qf[l] *= 0.25;
                qd[l] *= 0.25;
                f[l] *= 4.0;
            }
        }
    }
    let mut rf = [0.0; L];
    let mut rd = [0.0; L];
    for l in 0..L {
        rf[l] = rf_series(af0[l], x0[l], y0[l], af[l] * f[l]) / af[l].sqrt();
        rd[l] = 3.0 * sum[l] + rd_series(ad0[l], x0[l], y0[l], ad[l], f[l]);
    }
    (rf, rd)
}

/// [`rf_rd_lanes`] for four lanes in one SIMD register ([`wide::f64x4`]): the duplication
/// of all four lanes at once with the same IEEE operations lane by lane (no fused
/// operations; a finished lane keeps its values), then the series lane by lane as in
/// [`rf_rd_lanes`], so bitwise equal to four one-lane calls (tested).
#[inline]
pub fn rf_rd_x4(x: [f64; 4], y: [f64; 4], z: [f64; 4]) -> ([f64; 4], [f64; 4]) {
    use wide::f64x4;
    let (x0, y0) = (x, y);
    let (mut af0, mut ad0, mut qf, mut qd) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);
    for l in 0..4 {
        af0[l] = (x[l] + y[l] + z[l]) / 3.0;
        ad0[l] = (x[l] + y[l] + 3.0 * z[l]) / 5.0;
        qf[l] = RF_Q
            * max3(
                (af0[l] - x[l]).abs(),
                (af0[l] - y[l]).abs(),
                (af0[l] - z[l]).abs(),
            );
        qd[l] = RD_Q
            * max3(
                (ad0[l] - x[l]).abs(),
                (ad0[l] - y[l]).abs(),
                (ad0[l] - z[l]).abs(),
            );
    }
    let (mut xv, mut yv, mut zv) = (f64x4::new(x), f64x4::new(y), f64x4::new(z));
    let (mut af, mut ad) = (f64x4::new(af0), f64x4::new(ad0));
    let (mut qfv, mut qdv) = (f64x4::new(qf), f64x4::new(qd));
    let mut f = f64x4::splat(1.0);
    let mut sum = f64x4::splat(0.0);
    let quarter = f64x4::splat(0.25);
    let four = f64x4::splat(4.0);
    let one = f64x4::splat(1.0);
    for _ in 0..MAX_STEPS {
        // a lane is done once both q < A (NaN lanes never finish, as in the one-lane loop)
        let done = qfv.simd_lt(af) & qdv.simd_lt(ad);
        if done.all() {
            break;
        }
        let (sx, sy, sz) = (xv.sqrt(), yv.sqrt(), zv.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        sum = done.bitselect(sum, sum + one / (f * sz * (zv + lam)));
        af = done.bitselect(af, (af + lam) * quarter);
        ad = done.bitselect(ad, (ad + lam) * quarter);
        xv = done.bitselect(xv, (xv + lam) * quarter);
        yv = done.bitselect(yv, (yv + lam) * quarter);
        zv = done.bitselect(zv, (zv + lam) * quarter);
        qfv = done.bitselect(qfv, qfv * quarter);
        qdv = done.bitselect(qdv, qdv * quarter);
        f = done.bitselect(f, f * four);
    }
    let (af, ad, f, sum) = (af.to_array(), ad.to_array(), f.to_array(), sum.to_array());
    let mut rf = [0.0; 4];
    let mut rd = [0.0; 4];
    for l in 0..4 {
        rf[l] = rf_series(af0[l], x0[l], y0[l], af[l] * f[l]) / af[l].sqrt();
        rd[l] = 3.0 * sum[l] + rd_series(ad0[l], x0[l], y0[l], ad[l], f[l]);
    }
    (rf, rd)
}

/// The 5th-order `R_D` series (DLMF 19.36.2, `X + Y + 3Z = 0`) over `4^n A_n^(3/2)`.
#[inline]
fn rd_series(ad0: f64, x0: f64, y0: f64, ad: f64, f: f64) -> f64 {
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
    (1.0 + s1 + s2) / (fa * ad.sqrt())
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
    fn lanes_are_bitwise_independent_of_their_neighbours() {
        let xs = [0.0, 1e-12, 0.3, 2.0];
        let ys = [0.7, 1.0, 1e-9, 3.0];
        let zs = [1.0, 1e-9, 1.0, 4.0];
        let f4 = rf_lanes(xs, ys, zs);
        let (g4, d4) = rf_rd_lanes(xs, ys, zs);
        for l in 0..4 {
            assert_eq!(f4[l].to_bits(), rf(xs[l], ys[l], zs[l]).to_bits());
            let (g, d) = rf_rd(xs[l], ys[l], zs[l]);
            assert_eq!(
                (g4[l].to_bits(), d4[l].to_bits()),
                (g.to_bits(), d.to_bits())
            );
        }
    }

    /// A reproducible stream of uniform numbers in `[0, 1)` (xorshift64).
    fn uniform() -> impl FnMut() -> f64 {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn simd_lanes_equal_one_lane_calls() {
        let mut next = uniform();
        for _ in 0..20_000 {
            let x = [0, 1, 2, 3].map(|i| {
                if i == 0 {
                    0.0
                } else {
                    next() * 10f64.powi(-(i * 3))
                }
            });
            let y = [0; 4].map(|_| next());
            let z = [0; 4].map(|_| 1.0 + next());
            let v = rf_x4(x, y, z);
            for l in 0..4 {
                assert_eq!(
                    v[l].to_bits(),
                    rf(x[l], y[l], z[l]).to_bits(),
                    "{:?}",
                    (x[l], y[l], z[l])
                );
            }
        }
    }

    #[test]
    fn simd_pairs_equal_one_lane_calls() {
        let mut next = uniform();
        for i in 0..20_000 {
            let x = [0, 1, 2, 3].map(|j| {
                if j == 0 {
                    0.0
                } else {
                    next() * 10f64.powi(-((i + j) % 7 * 3))
                }
            });
            let y = [0; 4].map(|_| next());
            let z = [0; 4].map(|_| {
                if i % 3 == 0 {
                    1.0
                } else {
                    next() * 1e3 + 1e-12
                }
            });
            let (f, d) = rf_rd_x4(x, y, z);
            for l in 0..4 {
                let (g, e) = rf_rd(x[l], y[l], z[l]);
                assert_eq!(
                    (f[l].to_bits(), d[l].to_bits()),
                    (g.to_bits(), e.to_bits()),
                    "{:?}",
                    (x[l], y[l], z[l])
                );
            }
        }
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
