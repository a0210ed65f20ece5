//! The window of each family in `(beta, v = atanh k)` and the rows sampled over it: the
//! grid resolution, the largest `v` sampled ([`v_top`]) and the spacing of the rows
//! ([`v_offsets`]), and the lower edge of the inflectional window, where an end of the
//! elastica of eqn `rotasol` sits at its inflection (`|sin chi| = eta`, eqn
//! `sistPOSnoflex` ceases to have an inflectional solution below it).

use crate::ends::Ends;

/// Samples per direction of a window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Resolution {
    /// along `beta`
    pub beta: usize,
    /// along `v`
    pub v: usize,
}

/// The default: every root of the test suite's oracle and of the seed-grid enumerator
/// on the comparison sets is found (see `tests/enumerate.rs`).
pub const RESOLUTION: Resolution = Resolution { beta: 24, v: 24 };

/// Largest `v = atanh k` sampled at end distance `d`: high tension next to `d = l` has
/// `gamma l ~ c / (1 - d)` with `c` the shortening of the boundary layers (at most `8`
/// per layer) and `K ~ gamma l / (2 m)`.
pub fn v_top(d: f64) -> f64 {
    (60.0 + 10.0 / (1.0 - d)).min(1e15)
}

/// Offsets `v_j - v_min` of the samples of a column: linear (`~1.5 / n` apart) for small
/// `v`, where `v ~ k`, growing exponentially up to `v_top`: `top sinh(lambda t)/sinh(lambda)`.
pub fn v_offsets(top: f64, n: usize) -> Vec<f64> {
    const SLOPE: f64 = 1.5;
    // top lambda / sinh(lambda) = SLOPE, by bisection on lambda (decreasing in lambda)
    let (mut lo, mut hi) = (1e-6_f64, 60.0_f64);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if top * mid / mid.sinh() > SLOPE {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let lambda = 0.5 * (lo + hi);
    let last = (n - 1).max(1) as f64;
    (0..n)
        .map(|j| top * (lambda * j as f64 / last).sinh() / lambda.sinh())
        .collect()
}

/// Lower edge of the inflectional window in `v`: `atanh(max(|sin chi_0|, |sin chi_l|))`,
/// the smallest double whose `tanh` is not below it (so that `|sin chi / eta| <= 1` holds in
/// rounding, with the end that binds exactly at its inflection: the shapes with a null end
/// moment, on a grey line of the maps, lie on this edge and are reached by Newton).
pub fn v_min(ends: Ends, beta: f64) -> f64 {
    window_edge(ends, beta).0
}

/// [`v_min`] and its slope in `beta` (`chi = (theta - beta)/2` of the end that binds:
/// `d atanh|sin chi| / d beta = -sign(sin chi) / (2 cos chi)`).
pub fn window_edge(ends: Ends, beta: f64) -> (f64, f64) {
    // sin itself, as the shape and the samples evaluate it (sin_cos may differ by an ulp)
    let (chi0, chil) = (0.5 * (ends.theta_0 - beta), 0.5 * (ends.theta_l - beta));
    let (s0, sl) = (chi0.sin(), chil.sin());
    let (s, chi) = if s0.abs() >= sl.abs() {
        (s0, chi0)
    } else {
        (sl, chil)
    };
    let c = chi.cos();
    let a = s.abs();
    let mut v = a.atanh();
    // atanh and tanh are each within an ulp or two: a few steps at most
    for _ in 0..8 {
        if !(v.is_finite() && v.tanh() < a) {
            break;
        }
        v = v.next_up();
    }
    if v < 1e-4 {
        (1e-4, 0.0)
    } else {
        (v, -s.signum() / (2.0 * c))
    }
}
