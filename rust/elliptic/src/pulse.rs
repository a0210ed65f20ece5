//! Next to `k = 1`: `E(k)` from Legendre's relation ([`complete_e`]), and `cn`, `dn` as
//! sums of hyperbolic pulses, for the Jacobi functions'
//! reduced argument `PULSE_MIN <= r <= K/2` (and `t = K - r` in the same range) when
//! `k'^2 <= 1/128` ([`NEAR_ONE`]).
//!
//! There the duplication of [`crate::jacobi`] doubles the relative error of `cn ~ sech r`
//! at every step (measured: 4.3 ulp after division by the condition number at
//! `k = 1 - 1e-12`, `r ~ 3`), while the pulse sums are as accurate as `exp`:
//!
//! `dn(r) = lambda sum_n sech(lambda (r - 2 n K))`,
//! `k cn(r) = lambda sum_n (-1)^n sech(lambda (r - 2 n K))`, `lambda = pi / (2 K')`
//!
//! (the Fourier series of DLMF 22.11.2-3 taken through Jacobi's imaginary transformation,
//! DLMF 22.6(iv); checked against mpmath to 1e-40). With the complementary nome
//! `q' = exp(-pi K / K')` the terms `n != 0` are `2 q'^|n| e^(+-x) / (1 + q'^2|n| e^(+-2x))`,
//! `x = lambda r`, at most `q'^(1/2) ~ k' / 4` of the `n = 0` pulse for `r <= K/2`, so the
//! sums neither cancel nor need `K`: `lambda` and `q'` are series in `k'^2` (DLMF 19.5.1
//! for `K'`, the nome series DLMF 22.2.2 with `16 q' = k'^2 + 8 k'^4 / 16 + ...`).

use crate::modulus::Modulus;

/// Largest `k'^2` for which `cn`, `dn` come from the pulses.
pub(crate) const NEAR_ONE: f64 = 1.0 / 128.0;
/// Smallest argument for the pulses: below it the few doublings are more accurate
/// (measured against mpmath: ~0.5 ulp for `r < 0.5`, the pulses ~1.5-2 ulp at every `r`;
/// the doublings' error grows past 4 ulp per unit of condition for `r > 1`).
pub(crate) const PULSE_MIN: f64 = 0.5;

/// `((2n)! / (2^2n n!^2))^2`, `n = 1..=10`: `2 K(k') / pi = 1 + sum c_n k'^2n` (DLMF
/// 19.5.1); the first term left out is under `1e-20` for `k'^2 <= NEAR_ONE`.
const K_SERIES: [f64; 10] = [
    0.25,
    0.140_625,
    0.097_656_25,
    0.074_768_066_406_25,
    0.060_562_133_789_062_5,
    0.050_889_015_197_753_906,
    0.043_878_793_716_430_664,
    0.038_565_346_039_831_64,
    0.034_399_336_436_763_406,
    0.031_045_401_134_178_974,
];

/// The nome `q = e (1 + 8 e + 84 e^2 + ...)`, `e = m / 16` (OEIS A005797); here with
/// `m = k'^2`, so `q = q'` (the first term left out is under `1e-30` relative).
const NOME_SERIES: [f64; 9] = [
    1.0,
    8.0,
    84.0,
    992.0,
    12514.0,
    164_688.0,
    2_232_200.0,
    30_920_128.0,
    435_506_703.0,
];

/// `c_n 2n / (2n - 1)`, `n = 1..=10`: `2 (K' - E') / pi = sum` of them times `k'^2n`
/// (DLMF 19.5.1-2).
const KE_SERIES: [f64; 10] = [
    0.5,
    0.1875,
    0.117_187_5,
    0.085_449_218_75,
    0.067_291_259_765_625,
    0.055_515_289_306_640_625,
    0.047_254_085_540_771_484,
    0.041_136_369_109_153_75,
    0.036_422_826_815_396_55,
    0.032_679_369_614_925_236,
];

/// `E(k)` for `0 < k'^2 <= NEAR_ONE` from Legendre's relation (DLMF 19.7.1),
/// `E = (pi/2 + K (K' - E')) / K' = 1 + (K D - y) / (1 + y)` with `K' = (pi/2)(1 + y)` and
/// `K' - E' = (pi/2) D` series in `k'^2` and `K = big_k` (its rounding enters only the
/// small term `K D`): within ~0.5 ulp, where `k'^2 K + (k^2 k'^2 / 3) R_D` errs by ~2.5 ulp
/// (and `eps = 2 n E + ...` carries it `2n` times).
#[inline]
pub(crate) fn complete_e(kc2: f64, big_k: f64) -> f64 {
    let y = kc2 * poly(kc2, &K_SERIES);
    let d = kc2 * poly(kc2, &KE_SERIES);
    1.0 + big_k.mul_add(d, -y) / (1.0 + y)
}

#[inline]
fn poly(x: f64, c: &[f64]) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ci| acc.mul_add(x, ci))
}

/// `(lambda, q') = (pi / (2 K'), exp(-pi K / K'))` for `k'^2 <= NEAR_ONE`.
#[inline]
fn lambda_nome(kc2: f64) -> (f64, f64) {
    let y = kc2 * poly(kc2, &K_SERIES);
    // 1 / (1 + y) as 1 - y / (1 + y): the rounding of 1 + y costs only y ulp
    let lambda = 1.0 - y / (1.0 + y);
    let e = kc2 / 16.0;
    (lambda, e * poly(e, &NOME_SERIES))
}

/// `(cn, dn)(r, k)` for `0 <= r <= K/2` and `k'^2 <= NEAR_ONE` (`k'^2 > 0`).
#[inline]
pub(crate) fn cn_dn(r: f64, md: &Modulus) -> (f64, f64) {
    let (lambda, q) = lambda_nome(md.kc2);
    let x = lambda * r;
    let e = (-x).exp();
    let p = x.exp();
    // the pulse n = 0, sech x = 2 e^-x / (1 + e^-2x)
    let main = 2.0 * e / e.mul_add(e, 1.0);
    let (mut even, mut odd) = (0.0_f64, 0.0_f64);
    let mut qn = q;
    for n in 1..=12 {
        let q2 = qn * qn;
        let a = 2.0 * qn * (p / q2.mul_add(p * p, 1.0) + e / q2.mul_add(e * e, 1.0));
        if n % 2 == 0 {
            even += a;
        } else {
            odd += a;
        }
        if a <= 1e-18 * main {
            break;
        }
        qn *= q;
    }
    let dn = lambda * (main + (odd + even));
    let cn = lambda / md.k * (main + (even - odd));
    (cn, dn)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn complete_e_matches_mpmath() {
        // mpmath (50 digits): E(k) at k = 1 - 1e-12 and k = 0.997
        for (k, e) in [
            (1.0 - 1e-12, 1.000_000_000_014_355),
            (0.997, 1.010_338_953_897_006_5),
        ] {
            let md = Modulus::new(k).unwrap();
            let got = complete_e(md.kc2, md.complete_k_dd().0);
            assert!((got - e).abs() <= f64::EPSILON, "{k}: {got} vs {e}");
        }
    }

    #[test]
    fn pulses_match_mpmath() {
        // mpmath (50 digits): cn, dn at k = 1 - 1e-12 (u = 3) and k = 0.999 (u = 2)
        let md = Modulus::new(1.0 - 1e-12).unwrap();
        let (c, d) = cn_dn(3.0, &md);
        assert!((c / 0.099_327_927_414_597_41 - 1.0).abs() < 4e-16, "{c}");
        assert!((d / 0.099_327_927_424_565_52 - 1.0).abs() < 4e-16, "{d}");
        let md = Modulus::new(0.999).unwrap();
        let (c, d) = cn_dn(2.0, &md);
        assert!((c / 0.264_310_832_064_475_3 - 1.0).abs() < 4e-16, "{c}");
        assert!((d / 0.267_805_088_403_745_56 - 1.0).abs() < 4e-16, "{d}");
    }
}
