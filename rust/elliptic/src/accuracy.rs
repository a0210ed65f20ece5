//! Error measure shared by the accuracy tests and the benchmark: distance to a reference
//! in units in the last place of the reference, divided by the condition number.

/// Spacing of doubles at `|x|` (`ulp(1) = 2^-52`); the smallest subnormal for `x = 0`.
pub fn ulp(x: f64) -> f64 {
    let a = x.abs();
    if !a.is_finite() {
        return f64::NAN;
    }
    if a < f64::MIN_POSITIVE {
        return f64::from_bits(1); // subnormal spacing
    }
    let next = f64::from_bits(a.to_bits() + 1);
    next - a
}

/// `|y - (ref_hi + ref_lo)| / ulp(ref_hi) / max(1, cond)`. The reference is a
/// double-double, so the difference is computed without losing its low part.
/// Infinite references must be matched exactly (else the error is infinite).
pub fn ulp_error(y: f64, ref_hi: f64, ref_lo: f64, cond: f64) -> f64 {
    if ref_hi.is_infinite() {
        return if y == ref_hi { 0.0 } else { f64::INFINITY };
    }
    if !y.is_finite() {
        return f64::INFINITY;
    }
    let diff = ((y - ref_hi) - ref_lo).abs();
    diff / ulp(ref_hi) / cond.max(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ulp_values() {
        assert_eq!(ulp(1.0), f64::EPSILON);
        assert_eq!(ulp(-1.5), f64::EPSILON);
        assert_eq!(ulp(0.0), f64::from_bits(1));
        assert_eq!(ulp_error(1.0 + f64::EPSILON, 1.0, 0.0, 1.0), 1.0);
        assert_eq!(ulp_error(1.0 + f64::EPSILON, 1.0, 0.0, 4.0), 0.25);
        assert_eq!(ulp_error(f64::INFINITY, f64::INFINITY, 0.0, 1.0), 0.0);
    }
}
