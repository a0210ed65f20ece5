//! The energy reduced onto the constraint manifold at a critical equilibrium whose critical
//! mode slides the strip along its own elastica (paper Sect. 3.1, after eqn `solveeq2`;
//! Sect. 4.3, the red spots of type 1 and the yellow spots of type 2 on `theta_S = 0`,
//! with the footnote on `d <= 0.369 l`; `docs/yellow_spots.md`).
//!
//! A state with null curvature at both ends and `theta_0 = theta_l` is a full period of the
//! inflectional elastica. Its mode `phi = theta'` solves eqn `SLproblem` at `zeta = 1` with
//! `C_3 = C_4 = 0` (so `det A(1) = 0` for every `d`), and the shifted field
//! `theta_eps(s) = theta(s + eps)` is an exact equilibrium: the same chord (a full period),
//! the same energy, but both end rotations moved by `delta = theta''(0) eps^2 / 2 + ..`.
//! Bringing the ends back costs `Q delta^2 / 2` (the first-order work vanishes exactly: the
//! end moments of `theta_eps` are equal and both ends move by the same `delta`), where
//! `Q = min int r'^2 - w r^2` over `r(0) = r(l) = 1` and the linearised constraints
//! (eqns `isoperim`) is the stiffness of the symmetric branch against a rotation of both
//! ends. So on the constraint manifold, at fixed ends,
//!
//! `E(eps) - E(0) = c_4 eps^4 + O(eps^5)`, `c_4 = theta''(0)^2 Q / 8`,
//!
//! which holds the second-order correction of the constraints that the paper's
//! `delta^4 V = gamma^2 int phi^4 cos(theta - beta)` leaves out. `Q` comes from one
//! shooting: `r = phi^(1) + C_3 phi^(3) + C_4 phi^(4)` (`phi^(2)` is the mode itself),
//! `Q = r'(l) - r'(0)`.
//! Where a second eigenvalue reaches 1 the two constraints on `C_3, C_4` are singular
//! ([`SlidingQuartic::constraint_det`]) and `Q` has a pole: beyond, the state is unstable
//! by its second variation (`docs/yellow_spots.md`: the threshold `d = 0.36994 l`).

use crate::profile::{Profile, StabilityError};
use snaprs_elastica::Shape;

/// End curvature below this (relative to the largest `|theta'|`) is null: the state is a
/// full period and its critical mode is the sliding one.
pub const NULL_END_CURVATURE: f64 = 1e-6;

/// The reduced energy along the sliding mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlidingQuartic {
    /// `Q`: the stiffness against a rotation of both ends at once on the symmetric branch
    /// (`B/l` per rad^2)
    pub stiffness: f64,
    /// `c_4` of `E(eps) - E(0) = c_4 eps^4` for `theta = theta* + eps phi + O(eps^2)`,
    /// `max |phi| = 1` (`B/l`): positive means stable (a supercritical pitchfork),
    /// negative unstable (subcritical)
    pub quartic: f64,
    /// the determinant of the two constraints in `C_3, C_4`, relative to the norms of its
    /// columns (in `[-1, 1]`): null where a second eigenvalue of eqn `SLproblem` reaches
    /// `zeta = 1` (`b phi^(3) + c phi^(4)` then is a second mode), where `Q` has a pole
    pub constraint_det: f64,
    /// `|r(l) - 1|`, which the symmetry makes null: the accuracy of the shooting
    pub residual: f64,
}

/// Least `|sin(theta_0 - beta)|` of a full period: closer to the resultant's line the ends
/// lie on the straight tails of a loop next to the separatrix (null curvature to within
/// `exp(-gamma l / 2)` without being a period's ends), whose sliding costs nothing to all
/// orders these expansions see; those are decided by the loop's slide ([`crate::slide`]).
pub const MIN_END_TURN: f64 = 1e-2;

/// Whether `shape` has null curvature at both ends and equal end rotations, its ends off
/// the resultant's line ([`MIN_END_TURN`]): a full period of the inflectional elastica,
/// critical by its sliding mode.
pub fn is_full_period(shape: &Shape) -> bool {
    let (Ok(k0), Ok(kl)) = (shape.curvature(0.0), shape.curvature(1.0)) else {
        return false;
    };
    let top = max_curvature(shape);
    top > 0.0
        && k0.abs() <= NULL_END_CURVATURE * top
        && kl.abs() <= NULL_END_CURVATURE * top
        && (shape.ends.theta_0 - shape.ends.theta_l).abs() <= 1e-7
        && (shape.ends.theta_0 - shape.beta).sin().abs() >= MIN_END_TURN
}

/// `max |theta'|` on 256 steps.
fn max_curvature(shape: &Shape) -> f64 {
    (0..=256)
        .filter_map(|i| shape.curvature(i as f64 / 256.0).ok())
        .fold(0.0f64, |m, k| m.max(k.abs()))
}

/// Node values of `y'' + w y = f` at `zeta = 1` for `y(0) = y0`, `y'(0) = yp0` and
/// `f = 0` (`forcing = 0`), `sin theta` (1) or `cos theta` (2): a fifth-order Taylor start
/// and Numerov's recursion (error `O(h^4)`), as `detscan` does, without its
/// orthonormalisation (the full periods here are under moderate load, `gamma l < 20`).
fn shoot(p: &Profile, y0: f64, yp0: f64, forcing: usize) -> Vec<f64> {
    let (n, h) = (p.n, p.h);
    let (k0, g2) = (p.kappa0, p.gamma2);
    let (s0, c0) = (p.sin_tb[0], p.cos_tb[0]);
    let dkappa = -g2 * s0;
    let (w0, w1, w2) = (p.w[0], -g2 * s0 * k0, -g2 * (c0 * k0 * k0 + s0 * dkappa));
    let (st, ct) = (p.sin_t[0], p.cos_t[0]);
    let (f0, f1, f2) = match forcing {
        0 => (0.0, 0.0, 0.0),
        1 => (st, ct * k0, -st * k0 * k0 + ct * dkappa),
        _ => (ct, -st * k0, -ct * k0 * k0 - st * dkappa),
    };
    let y2 = -w0 * y0 + f0;
    let y3 = -w1 * y0 - w0 * yp0 + f1;
    let y4 = -w2 * y0 - 2.0 * w1 * yp0 - w0 * y2 + f2;
    let y1 = y0 + h * (yp0 + h * (y2 / 2.0 + h * (y3 / 6.0 + h * y4 / 24.0)));
    let f = |i: usize| match forcing {
        0 => 0.0,
        1 => p.sin_t[i],
        _ => p.cos_t[i],
    };
    let q = h * h / 12.0;
    let mut y = Vec::with_capacity(n + 1);
    y.push(y0);
    y.push(y1);
    for i in 1..n {
        let rhs = q * (f(i + 1) + 10.0 * f(i) + f(i - 1));
        let yn = (2.0 * (1.0 - 5.0 * q * p.w[i]) * y[i] - (1.0 + q * p.w[i - 1]) * y[i - 1] + rhs)
            / (1.0 + q * p.w[i + 1]);
        y.push(yn);
    }
    y
}

/// `y'(l)` from the last five nodes (one-sided, error `O(h^4)`).
fn end_slope(y: &[f64], h: f64) -> f64 {
    let n = y.len() - 1;
    (25.0 * y[n] - 48.0 * y[n - 1] + 36.0 * y[n - 2] - 16.0 * y[n - 3] + 3.0 * y[n - 4])
        / (12.0 * h)
}

/// The reduced quartic along the sliding mode of a full period ([`is_full_period`]), on
/// `steps` steps (or the load's default); `None` for any other state.
pub fn sliding_quartic(
    shape: &Shape,
    steps: Option<usize>,
) -> Result<Option<SlidingQuartic>, StabilityError> {
    if !is_full_period(shape) {
        return Ok(None);
    }
    let p = Profile::new(shape, steps)?;
    let cols = [
        shoot(&p, 1.0, 0.0, 0),
        shoot(&p, 0.0, 0.0, 1),
        shoot(&p, 0.0, 0.0, 2),
    ];
    let n = p.n;
    let int_sin = |y: &[f64]| p.simpson(|i| y[i] * p.sin_t[i]);
    let int_cos = |y: &[f64]| p.simpson(|i| y[i] * p.cos_t[i]);
    // the two constraints in C_3, C_4 (r(l) = 1 holds by the symmetry theta(l - s) =
    // theta(s) of a full period: phi^(1) is even about l/2, phi^(3), phi^(4) vanish at l)
    let m = [
        [int_sin(&cols[1]), int_sin(&cols[2])],
        [int_cos(&cols[1]), int_cos(&cols[2])],
    ];
    let b = [-int_sin(&cols[0]), -int_cos(&cols[0])];
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let norms = m[0][0].hypot(m[1][0]) * m[0][1].hypot(m[1][1]);
    if det == 0.0 || !det.is_finite() || norms == 0.0 {
        return Ok(None);
    }
    let c3 = (b[0] * m[1][1] - m[0][1] * b[1]) / det;
    let c4 = (m[0][0] * b[1] - m[1][0] * b[0]) / det;
    let r: Vec<f64> = (0..=n)
        .map(|i| cols[0][i] + c3 * cols[1][i] + c4 * cols[2][i])
        .collect();
    // Q = [r r']_0^l - int r (r'' + w r) = r'(l) - r'(0), r'(0) = 0
    let stiffness = end_slope(&r, p.h);
    // theta''(0) = -gamma^2 sin(theta_0 - beta); phi = theta' / max |theta'|
    let dd0 = -p.gamma2 * p.sin_tb[0];
    let top = max_curvature(shape);
    let quartic = dd0 * dd0 * stiffness / 8.0 / top.powi(4);
    let residual = (r[n] - 1.0).abs();
    Ok(Some(SlidingQuartic {
        stiffness,
        quartic,
        constraint_det: det / norms,
        residual,
    }))
}
