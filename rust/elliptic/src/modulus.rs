//! The modulus `k` and the quantities derived from it once.
//!
//! Convention (paper and DLMF): every function takes the **modulus** `k`, not the
//! parameter `m = k^2` of scipy and mpmath. Near `k = 1` the complementary parameter
//! `k'^2 = 1 - k^2` carries the information; rounding `k*k` first and subtracting from 1
//! would lose up to ~1e5 ulp there, so `k'^2` is formed as `(1 - k)(1 + k)` (for
//! `k >= 1/2` the factor `1 - k` is exact by Sterbenz' lemma, so one rounding remains).

use crate::carlson::rf_rd;
use crate::dd::Dd;
use crate::error::{finite, EllipticError};
use crate::pulse::{self, NEAR_ONE};

/// A modulus `k` (its sign is irrelevant: every function depends on `k^2` only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Modulus {
    /// `|k|`
    pub k: f64,
    /// `k^2` (rounded; only ever multiplies non-negative terms)
    pub m: f64,
    /// `k'^2 = (1 - k)(1 + k)`, correctly rounded: negative for `k > 1`
    pub kc2: f64,
    /// low part of `k'^2` as a double-double (`kc2 + kc2_lo` carries ~106 bits)
    pub kc2_lo: f64,
}

impl Modulus {
    /// Checks that `k` is finite and stores `|k|`, `k^2`, `(1 - k)(1 + k)`.
    pub fn new(k: f64) -> Result<Self, EllipticError> {
        let k = finite("k", k)?.abs();
        let kc2 = Dd::from_sum(1.0, -k).mul(Dd::from_sum(1.0, k));
        Ok(Modulus {
            k,
            m: k * k,
            kc2: kc2.hi,
            kc2_lo: kc2.lo,
        })
    }

    /// A modulus given together with its complementary modulus `k' = sqrt(1 - k^2)`
    /// (both in `[0, 1]`, consistent to rounding): near `k = 1` the information is in
    /// `k'`, which stays exact here even where `k` itself rounds to 1 (`k' < 1e-8`).
    /// For example `k = tanh(v)`, `k' = 1/cosh(v)` for any `v >= 0`.
    pub fn from_parts(k: f64, kc: f64) -> Result<Self, EllipticError> {
        let k = finite("k", k)?.abs();
        let kc = finite("kc", kc)?.abs();
        if k > 1.0 || kc > 1.0 {
            return Err(EllipticError::Modulus {
                value: if k > 1.0 { k } else { kc },
                allowed: "[0, 1] for both k and its complement",
            });
        }
        let kc2 = Dd::from_sum(0.0, kc).mul(Dd::from_sum(0.0, kc));
        Ok(Modulus {
            k,
            m: k * k,
            kc2: kc2.hi,
            kc2_lo: kc2.lo,
        })
    }

    /// `k <= 1`: the circular/ordinary range.
    #[inline]
    pub fn is_ordinary(&self) -> bool {
        self.k <= 1.0
    }

    /// The reciprocal modulus `1/k` for `k > 1`, with `k1'^2 = (k - 1)(k + 1)/k^2`
    /// formed from the exact `k` (not from the rounded `1/k`).
    #[inline]
    pub fn reciprocal(&self) -> Modulus {
        let k = self.k;
        let kk = Dd::from_sum(0.0, k).mul(Dd::from_sum(0.0, k));
        let kc2 = Dd::from_sum(k, -1.0).mul(Dd::from_sum(k, 1.0)).div(kk);
        Modulus {
            k: 1.0 / k,
            m: 1.0 / (k * k),
            kc2: kc2.hi,
            kc2_lo: kc2.lo,
        }
    }

    /// Complementary modulus `k' = sqrt(k'^2)` (`k <= 1`).
    #[inline]
    pub fn kc(&self) -> f64 {
        self.kc2.sqrt()
    }

    /// `K(k)` as a double-double `(hi, lo)` (`k < 1`): the argument reductions subtract
    /// `2 n K`, which must not carry `n` roundings of `K`.
    #[inline]
    pub fn complete_k_dd(&self) -> (f64, f64) {
        complete_k_dd_lanes([Some(*self)])[0]
    }

    /// `K(k)` and `E(k)` together: `E = k'^2 K + (k^2 k'^2 / 3) R_D(0, 1, k'^2)`
    /// (DLMF 19.25.1, a sum of non-negative terms: no cancellation as `k -> 1`); for
    /// `k'^2 <= 1/128` `K` in double-double and `E` from Legendre's relation
    /// ([`crate::pulse::complete_e`]).
    #[inline]
    pub fn complete_ke(&self) -> (f64, f64) {
        if self.kc2 == 0.0 {
            return (f64::INFINITY, 1.0);
        }
        if self.kc2 <= NEAR_ONE {
            // next to k = 1: E from Legendre's relation (~0.5 ulp instead of ~2.5)
            let kk = self.complete_k_dd().0;
            return (kk, pulse::complete_e(self.kc2, kk));
        }
        let (kk, rd) = rf_rd(0.0, 1.0, self.kc2);
        (kk, self.complete_e_from(kk, rd))
    }

    /// `E(k)` bitwise as [`Modulus::complete_ke`] forms it, from `R_F(0, 1, k'^2)` and
    /// `R_D(0, 1, k'^2)` computed elsewhere (e.g. on SIMD lanes); next to `k = 1`
    /// (`k'^2 <= 1/128`) from Legendre's relation instead, the two values unused.
    #[inline]
    pub fn complete_e_from(&self, rf: f64, rd: f64) -> f64 {
        if self.kc2 == 0.0 {
            return 1.0;
        }
        if self.kc2 <= NEAR_ONE {
            return pulse::complete_e(self.kc2, self.complete_k_dd().0);
        }
        self.kc2 * rf + self.m * self.kc2 / 3.0 * rd
    }

    /// `B(k) = (E - k'^2 K) / k^2 = int_0^K cn^2 = (k'^2 / 3) R_D(0, 1, k'^2)`
    /// (DLMF 19.25.1 rearranged), finite also at `k = 0` (`pi/4`) and `k = 1` (1).
    #[inline]
    pub fn complete_b(&self) -> f64 {
        if self.kc2 == 0.0 {
            return 1.0;
        }
        if self.kc2 <= NEAR_ONE {
            let kk = self.complete_k_dd().0;
            return self.kc2.mul_add(-kk, pulse::complete_e(self.kc2, kk)) / self.m;
        }
        let (_, rd) = rf_rd(0.0, 1.0, self.kc2);
        self.kc2 / 3.0 * rd
    }
}

/// [`Modulus::complete_k_dd`] for up to `L` moduli at once (`None`: an unused lane),
/// each lane bitwise equal to a single call.
pub fn complete_k_dd_lanes<const L: usize>(mds: [Option<Modulus>; L]) -> [(f64, f64); L] {
    let kc2 = mds.map(|md| match md {
        Some(md) => Dd {
            hi: md.kc2,
            lo: md.kc2_lo,
        },
        None => Dd { hi: 1.0, lo: 0.0 },
    });
    crate::dd::complete_k_dd_lanes(kc2).map(|k| (k.hi, k.lo))
}

/// [`complete_k_dd_lanes`] for four moduli in one SIMD register (bitwise the same).
pub fn complete_k_dd_x4(mds: [Option<Modulus>; 4]) -> [(f64, f64); 4] {
    let kc2 = mds.map(|md| match md {
        Some(md) => Dd {
            hi: md.kc2,
            lo: md.kc2_lo,
        },
        None => Dd { hi: 1.0, lo: 0.0 },
    });
    crate::dd::complete_k_dd_x4(kc2).map(|k| (k.hi, k.lo))
}

/// Complete integral of the first kind `K(k)`, `0 <= |k| <= 1`; `K(1) = +inf`.
/// Computed in double-double and rounded once (the Carlson value alone errs by up to
/// ~3.6 ulp).
pub fn ellipk(k: f64) -> Result<f64, EllipticError> {
    let md = ordinary(k)?;
    if md.kc2 == 0.0 {
        return Ok(f64::INFINITY);
    }
    Ok(md.complete_k_dd().0)
}

/// Complete integral of the second kind `E(k)`, `0 <= |k| <= 1`; `E(1) = 1`.
pub fn ellipe(k: f64) -> Result<f64, EllipticError> {
    let md = ordinary(k)?;
    Ok(md.complete_ke().1)
}

pub(crate) fn ordinary(k: f64) -> Result<Modulus, EllipticError> {
    let md = Modulus::new(k)?;
    if md.is_ordinary() {
        Ok(md)
    } else {
        Err(EllipticError::Modulus {
            value: k,
            allowed: "[-1, 1] (the complete integrals are not real for |k| > 1)",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn complementary_modulus_beyond_the_resolution_of_k() {
        // moderate: the same as from k alone
        let v: f64 = 0.7;
        let a = Modulus::from_parts(v.tanh(), 1.0 / v.cosh()).unwrap();
        let b = Modulus::new(v.tanh()).unwrap();
        assert!((a.complete_k_dd().0 - b.complete_k_dd().0).abs() < 4e-16 * b.complete_k_dd().0);
        // k rounds to 1 but k' = 1/cosh(40) ~ 8.5e-18 is kept: K = ln(4/k') + O(k'^2)
        let v: f64 = 40.0;
        let kc = 1.0 / v.cosh();
        let md = Modulus::from_parts(v.tanh(), kc).unwrap();
        assert_eq!(md.k, 1.0);
        assert!(md.kc2 > 0.0);
        let kk = md.complete_k_dd().0;
        assert!((kk - (4.0 / kc).ln()).abs() < 1e-14 * kk, "{kk}");
        assert!(Modulus::from_parts(1.5, 0.1).is_err());
    }
}
