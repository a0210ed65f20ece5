//! The smooth parametrisation of a section of a snap surface (paper Sect. 4.2; the ends
//! of Sect. 4.3), in which each section is interpolated ([`super::chebyshev`]). At fixed
//! `d` a section is a function `value(x)` on `0 <= x <= X(d)`, `X` at the red spot:
//!
//! - **type 1**: `x = |theta_A|`, `value = |theta_S|`, `X = theta_A^{sb1,bif}(d)`. At the
//!   cusp (`x = 0`, the symmetric bifurcation, a yellow spot) `theta_A ~ t^3`,
//!   `theta_S - theta_S^cusp ~ t^2` in a smooth parameter `t` of the critical states (the
//!   curve is symmetric under `theta_A -> -theta_A`); at the red spot (`theta_S = 0`, where
//!   the curves of `p = 0` and `p = 1` join, mirror images under `theta_S -> -theta_S`)
//!   `X - theta_A ~ t^2`, `theta_S ~ t^3`. So `g = theta_S^(2/3)` is smooth (analytic) in
//!   `z = (x / X)^(1/3)`, and linear at `z = 1`.
//! - **type 2**: `x = |theta_S|`, `value = theta_A` (continued, in `[pi, 2 pi)`),
//!   `X = |theta_S|` at the red spot on `theta_A = pi`, which the curve touches tangentially
//!   (`theta_A - pi ~ (X - |theta_S|)^(3/2)`, as type 1 at its red spot); at `x = 0` the
//!   curve ends at a yellow spot for `d` below 0.36994, a cusp where the curves of `p = 0`
//!   and its mirror meet (`theta_A^yellow - theta_A ~ |theta_S|^(2/3)`, observed at `d =
//!   0.3`: as type 1 at its cusp, `|theta_S| ~ t^3`, `theta_A ~ t^2`), and crosses
//!   `theta_S = 0` transversally above. So, as for type 1, `z = (x / X)^(1/3)` and
//!   `g = (theta_A - pi)^(2/3)`: analytic in both cases (in `z = x / X` the cusp left a
//!   `z^(2/3)` singularity, and the Chebyshev coefficients fell only like `k^-2`: `4e-6` in
//!   `g` at 128 nodes at `d = 0.2`, against `1e-14` in `z^(1/3)`).
//!
//! The point of `p = 0` on the side `theta_A > 0` (type 1: `theta_S > 0`; type 2:
//! `theta_S < 0`) is the one traced; the other octants follow by the mirror symmetries
//! (eqn `mirrorconds`), checked by the tests.

use crate::curves::CurveType;
use std::f64::consts::PI;

/// `z` of the argument `x` on a section whose red spot lies at `x_max`.
pub fn z_of(kind: CurveType, x: f64, x_max: f64) -> f64 {
    let _ = kind;
    (x / x_max).clamp(0.0, 1.0).cbrt()
}

/// The argument `x` at `z`.
pub fn x_of(kind: CurveType, z: f64, x_max: f64) -> f64 {
    let _ = kind;
    x_max * z * z * z
}

/// The interpolated quantity `g` of a value.
pub fn g_of(kind: CurveType, value: f64) -> f64 {
    let base = match kind {
        CurveType::One => value,
        CurveType::Two => value - PI,
    };
    base.max(0.0).powf(2.0 / 3.0)
}

/// The value of `g` (`g < 0`, an overshoot of the interpolant next to the red spot, is 0).
pub fn value_of(kind: CurveType, g: f64) -> f64 {
    let base = g.max(0.0).powf(1.5);
    match kind {
        CurveType::One => base,
        CurveType::Two => PI + base,
    }
}

/// `d value / d g` at `g`: an error `e` in `g` is `e * dvalue_dg` in the value (to first
/// order; plus `e^(3/2)` where `g` is within `e` of 0).
pub fn value_error(g: f64, g_error: f64) -> f64 {
    1.5 * g.max(0.0).sqrt() * g_error + g_error.powf(1.5)
}

/// `(theta_A, theta_S)` of the traced point (`p = 0`, `theta_A > 0`) at `x` with `value`.
pub fn plane_point(kind: CurveType, x: f64, value: f64) -> [f64; 2] {
    match kind {
        CurveType::One => [x, value],
        CurveType::Two => [value, -x],
    }
}

/// `(x, value)` of a point of the plane (the inverse of [`plane_point`]).
pub fn from_plane(kind: CurveType, theta_a: f64, theta_s: f64) -> (f64, f64) {
    match kind {
        CurveType::One => (theta_a, theta_s),
        CurveType::Two => (-theta_s, theta_a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips() {
        for kind in [CurveType::One, CurveType::Two] {
            let z = z_of(kind, x_of(kind, 0.3, 1.7), 1.7);
            assert!((z - 0.3).abs() < 1e-14);
            let v = match kind {
                CurveType::One => 0.8,
                CurveType::Two => 4.0,
            };
            assert!((value_of(kind, g_of(kind, v)) - v).abs() < 1e-14);
            let p = plane_point(kind, 0.4, v);
            assert_eq!(from_plane(kind, p[0], p[1]), (0.4, v));
        }
    }
}
