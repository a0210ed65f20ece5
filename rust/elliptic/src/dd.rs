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
    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd { hi: 0.0, lo: 0.0 };
        }
        let s = self.hi.sqrt();
        let p = s * s;
        let pe = s.mul_add(s, -p);
        let e = ((self.hi - p) - pe + self.lo) / (2.0 * s);
        quick_two_sum(s, e)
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

/// `K = pi / (2 M(1, k'))` (arithmetic-geometric mean, DLMF 19.8.5) in double-double,
/// from the complementary parameter `k'^2 > 0` given as a double-double.
pub fn complete_k_dd(kc2: Dd) -> Dd {
    let mut a = Dd { hi: 1.0, lo: 0.0 };
    let mut b = kc2.sqrt();
    for _ in 0..64 {
        let diff = (a.hi - b.hi) + (a.lo - b.lo);
        let next_a = a.add(b).scale(0.5);
        if diff.abs() <= 1e-17 * a.hi {
            // the next mean differs from (a + b)/2 by (a - b)^2 / (16 a) < 1e-35 a
            a = next_a;
            break;
        }
        b = a.mul(b).sqrt();
        a = next_a;
    }
    PI.div(a.scale(2.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn k_of_zero_and_a_known_value() {
        let one = Dd { hi: 1.0, lo: 0.0 };
        let k0 = complete_k_dd(one);
        assert_eq!(k0.hi, std::f64::consts::FRAC_PI_2);
        assert!((k0.lo - PI.lo / 2.0).abs() < 1e-32);
        // K(1/sqrt 2) = Gamma(1/4)^2 / (4 sqrt(pi)) = 1.8540746773013719184...
        let k = complete_k_dd(Dd { hi: 0.5, lo: 0.0 });
        assert!((k.hi - 1.854_074_677_301_372).abs() < 4e-16);
    }

    #[test]
    fn division_and_sqrt_are_double_double_accurate() {
        let x = Dd { hi: 2.0, lo: 0.0 }.sqrt();
        let back = x.mul(x);
        assert!((back.hi - 2.0).abs() + back.lo.abs() < 1e-30);
        let q = Dd { hi: 1.0, lo: 0.0 }.div(Dd { hi: 3.0, lo: 0.0 });
        let back = q.mul(Dd { hi: 3.0, lo: 0.0 });
        assert!(((back.hi - 1.0) + back.lo).abs() < 1e-31);
    }
}
