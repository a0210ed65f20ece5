//! Double-double arithmetic (a value `hi + lo` with ~106 bits), just enough to compute
//! the quarter period `K(k)` beyond double precision for the argument reduction of the
//! Jacobi functions: `u - 2 n K` must not carry `n` times the rounding error of `K`.
//! Algorithms: Dekker/Knuth error-free transformations (two-sum, FMA two-product).

/// `hi + lo` with `|lo| <= ulp(hi) / 2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dd {
    pub hi: f64,
    pub lo: f64,
}

#[inline]
fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd {
        hi: s,
        lo: (a - (s - bb)) + (b - bb),
    }
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd {
        hi: s,
        lo: b - (s - a),
    }
}

impl Dd {
    #[inline]
    pub fn from_sum(a: f64, b: f64) -> Dd {
        two_sum(a, b)
    }

    #[inline]
    pub fn add(self, y: Dd) -> Dd {
        let s = two_sum(self.hi, y.hi);
        let t = two_sum(self.lo, y.lo);
        let s = quick_two_sum(s.hi, s.lo + t.hi);
        quick_two_sum(s.hi, s.lo + t.lo)
    }

    #[inline]
    pub fn mul(self, y: Dd) -> Dd {
        let p = self.hi * y.hi;
        let e = self.hi.mul_add(y.hi, -p);
        quick_two_sum(p, e + (self.hi * y.lo + self.lo * y.hi))
    }

    #[inline]
    pub fn scale(self, f: f64) -> Dd {
        // exact for powers of two
        Dd {
            hi: self.hi * f,
            lo: self.lo * f,
        }
    }

    #[inline]
    pub fn div(self, y: Dd) -> Dd {
        let q1 = self.hi / y.hi;
        let p = y.mul(Dd { hi: q1, lo: 0.0 });
        let r = self.add(Dd {
            hi: -p.hi,
            lo: -p.lo,
        });
        let q2 = r.hi / y.hi;
        let q = quick_two_sum(q1, q2);
        let p = y.mul(Dd { hi: q2, lo: 0.0 });
        let r = r.add(Dd {
            hi: -p.hi,
            lo: -p.lo,
        });
        quick_two_sum(q.hi, q.lo + r.hi / y.hi)
    }
}

/// `pi` as a double-double.
pub const PI: Dd = Dd {
    hi: std::f64::consts::PI,
    lo: 1.224_646_799_147_353_2e-16,
};

/// `K = pi / (2 M(1, k'))` (arithmetic-geometric mean, DLMF 19.8.5) to double-double
/// accuracy, from the complementary parameter `k'^2 > 0` given as a double-double.
///
/// The mean runs in plain doubles while the rounding error of every step is captured
/// exactly (two-sum, FMA residuals) and propagated to first order alongside; the
/// corrections are off the critical path, so this costs about one double AGM. The
/// neglected second-order terms are ~1e-32 relative.
///
/// `L` independent lanes run together; each lane is bitwise equal to a one-lane call (a
/// converged lane stops updating): the lanes only share the processor's pipelines.
pub fn complete_k_dd_lanes<const L: usize>(kc2: [Dd; L]) -> [Dd; L] {
    let mut a = [1.0; L];
    let mut da = [0.0; L];
    let mut b = [0.0; L];
    let mut db = [0.0; L];
    for l in 0..L {
        b[l] = kc2[l].hi.sqrt();
        db[l] = (b[l].mul_add(-b[l], kc2[l].hi) + kc2[l].lo) / (2.0 * b[l]);
    }
    let mut running = [true; L];
    for _ in 0..64 {
        if !running.contains(&true) {
            break;
        }
        for l in 0..L {
            let diff = (a[l] - b[l]) + (da[l] - db[l]);
            let sum = two_sum(a[l], b[l]);
            // the next mean differs from (a + b)/2 by (a - b)^2 / (16 a): below 1e-35 a
            let done = diff.abs() <= 1e-17 * a[l];
            let next_a = 0.5 * sum.hi;
            let next_da = 0.5 * (sum.lo + da[l] + db[l]);
            let p = a[l] * b[l];
            let pe = a[l].mul_add(b[l], -p);
            let g = p.sqrt();
            // sqrt((a + da)(b + db)) = g + (residual of g^2 = ab + (b da + a db)) / (2 g)
            let next_db = ((g.mul_add(-g, p) + pe) + (da[l] * b[l] + db[l] * a[l])) / (2.0 * g);
            if running[l] {
                if !done {
                    b[l] = g;
                    db[l] = next_db;
                }
                a[l] = next_a;
                da[l] = next_da;
                running[l] = !done;
            }
        }
    }
    let mut out = [PI; L];
    for l in 0..L {
        out[l] = PI.div(quick_two_sum(a[l], da[l]).scale(2.0));
    }
    out
}

/// [`complete_k_dd_lanes`] for four lanes in one SIMD register: the same operations lane
/// by lane (fused multiply-adds only with the FMA target feature, else the scalar lanes),
/// so bitwise equal to it.
pub fn complete_k_dd_x4(kc2: [Dd; 4]) -> [Dd; 4] {
    use wide::f64x4;
    if !cfg!(target_feature = "fma") {
        return complete_k_dd_lanes(kc2);
    }
    let hi = f64x4::new(kc2.map(|k| k.hi));
    let lo = f64x4::new(kc2.map(|k| k.lo));
    let two = f64x4::splat(2.0);
    let half = f64x4::splat(0.5);
    let mut a = f64x4::splat(1.0);
    let mut da = f64x4::splat(0.0);
    let mut b = hi.sqrt();
    let mut db = (b.mul_add(-b, hi) + lo) / (two * b);
    let mut running = f64x4::splat(f64::from_bits(u64::MAX)); // all lanes on
    let tol = f64x4::splat(1e-17);
    for _ in 0..64 {
        if running.none() {
            break;
        }
        let diff = (a - b) + (da - db);
        // two-sum of a and b
        let s = a + b;
        let bb = s - a;
        let s_lo = (a - (s - bb)) + (b - bb);
        let done = diff.abs().simd_le(tol * a);
        let next_a = half * s;
        let next_da = half * ((s_lo + da) + db);
        let p = a * b;
        let pe = a.mul_add(b, -p);
        let g = p.sqrt();
        let next_db = ((g.mul_add(-g, p) + pe) + (da * b + db * a)) / (two * g);
        let update_b = running & !done;
        b = update_b.bitselect(g, b);
        db = update_b.bitselect(next_db, db);
        a = running.bitselect(next_a, a);
        da = running.bitselect(next_da, da);
        running = update_b;
    }
    let (a, da) = (a.to_array(), da.to_array());
    std::array::from_fn(|l| PI.div(quick_two_sum(a[l], da[l]).scale(2.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn k_to_double_double_accuracy() {
        // references: mpmath at 50 digits, split as hi + lo
        let cases = [
            (
                Dd { hi: 1.0, lo: 0.0 },
                std::f64::consts::FRAC_PI_2,
                PI.lo / 2.0,
            ),
            (
                Dd { hi: 0.5, lo: 0.0 },
                1.854_074_677_301_371_9,
                4.220_810_632_962_078_7e-17,
            ),
            (
                Dd {
                    hi: 1.999_955_756_558_757e-12,
                    lo: 9.267_883_041_182_481e-29,
                },
                14.855_242_389_793_775,
                6.340_216_028_440_489e-17,
            ),
        ];
        for (kc2, hi, lo) in cases {
            let k = complete_k_dd_lanes([kc2])[0];
            assert_eq!(k.hi, hi);
            assert!((k.lo - lo).abs() < 1e-31 * hi, "{kc2:?}: {} vs {lo}", k.lo);
        }
    }

    #[test]
    fn simd_lanes_equal_scalar_lanes() {
        let mut x = 0.123_456_789_f64;
        for _ in 0..5000 {
            x = (x * 997.0 + 0.3179).fract();
            let ks = [x, x * x * 1e-10, 1.0 - x, 0.5 * x].map(|v: f64| {
                let v = v.clamp(1e-300, 1.0);
                Dd::from_sum(1.0, -v).mul(Dd::from_sum(1.0, v))
            });
            let ks = ks.map(|k| {
                if k.hi > 0.0 {
                    k
                } else {
                    Dd { hi: 1e-30, lo: 0.0 }
                }
            });
            let a = complete_k_dd_x4(ks);
            let b = complete_k_dd_lanes(ks);
            for l in 0..4 {
                assert_eq!(
                    (a[l].hi.to_bits(), a[l].lo.to_bits()),
                    (b[l].hi.to_bits(), b[l].lo.to_bits())
                );
            }
        }
    }

    #[test]
    fn division_is_double_double_accurate() {
        let q = Dd { hi: 1.0, lo: 0.0 }.div(Dd { hi: 3.0, lo: 0.0 });
        let back = q.mul(Dd { hi: 3.0, lo: 0.0 });
        assert!(((back.hi - 1.0) + back.lo).abs() < 1e-31);
    }
}
