//! `atan2(y, x)` for `x, y >= 0` (the amplitude `am` on a quarter period), about twice as
//! fast as libm's general `atan2`, with an error under ~1.5 ulp.
//!
//! Method: with the nearest `c_j = j/8` to `y/x` (or `x/y` past `pi/4`), the tangent
//! subtraction formula gives `atan(y/x) = atan(c_j) + atan(v)`,
//! `v = (y - c_j x) / (x + c_j y)`, `|v| <= 1/16`: both fused multiply-adds round once and
//! `y/x` itself is never rounded. `atan(c_j)` is tabulated as a double-double (mpmath,
//! 50 digits) and `atan(v)` is its Taylor series to `v^13` (truncation below 1e-19).

/// `atan(j/8)` as `(hi, lo)`, `j = 0..=8`.
const ATAN_J8: [(f64, f64); 9] = [
    (0.0, 0.0),
    (0.124_354_994_546_761_44, -3.125_324_142_453_938_3e-18),
    (0.244_978_663_126_864_14, 1.069_875_561_873_445_1e-17),
    (0.358_770_670_270_572_25, -2.462_381_558_263_863_5e-17),
    (0.463_647_609_000_806_1, 2.269_877_745_296_168_7e-17),
    (0.558_599_315_343_562_4, -5.455_630_548_591_626_4e-18),
    (0.643_501_108_793_284_4, 1.583_478_505_144_428_6e-17),
    (0.718_829_999_621_624_5, -2.147_838_844_445_698_3e-17),
    (std::f64::consts::FRAC_PI_4, 3.061_616_997_868_383e-17),
];
const PIO2_HI: f64 = std::f64::consts::FRAC_PI_2;
const PIO2_LO: f64 = 6.123_233_995_736_766e-17;

/// `atan2(y, x)` for `y >= 0`, `x >= 0` (not both zero), in `[0, pi/2]`.
#[inline]
pub fn atan2_first_quadrant(y: f64, x: f64) -> f64 {
    let flip = y > x;
    let (num, den) = if flip { (x, y) } else { (y, x) };
    let j = (8.0 * num / den).round_ties_even();
    let cj = 0.125 * j;
    let v = (-cj).mul_add(den, num) / cj.mul_add(num, den);
    let z = v * v;
    let series = v
        * z
        * (-1.0 / 3.0
            + z * (1.0 / 5.0
                + z * (-1.0 / 7.0 + z * (1.0 / 9.0 + z * (-1.0 / 11.0 + z * (1.0 / 13.0))))));
    let (hi, lo) = ATAN_J8[j as usize];
    if flip {
        (PIO2_HI - hi) + (((PIO2_LO - lo) - series) - v)
    } else {
        hi + (v + (series + lo))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accuracy::ulp;

    #[test]
    fn agrees_with_libm_to_a_couple_of_ulp() {
        let mut worst = 0.0_f64;
        let n = 400_000;
        for i in 0..n {
            let t = (i as f64 + 0.5) / n as f64;
            let ang = t * std::f64::consts::FRAC_PI_2;
            let (y, x) = ang.sin_cos();
            for (yy, xx) in [(y, x), (y * 1e-200, x), (y, x * 1e-200), (y * 3.0, x * 3.0)] {
                let a = atan2_first_quadrant(yy, xx);
                let b = yy.atan2(xx);
                worst = worst.max((a - b).abs() / ulp(b));
            }
        }
        println!("worst {worst} ulp from libm");
        assert!(worst <= 1.5, "worst {worst} ulp from libm");
        assert_eq!(atan2_first_quadrant(0.0, 1.0), 0.0);
        assert_eq!(atan2_first_quadrant(1e-300, 1.0), 1e-300);
        assert_eq!(atan2_first_quadrant(1.0, 0.0), PIO2_HI);
    }
}
