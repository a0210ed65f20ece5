//! An equilibrium sampled once on a uniform grid of `s`, for every `zeta` of the scan:
//! `sin theta`, `cos theta`, `sin(theta - beta)` and the weight
//! `w(s) = gamma^2 cos(theta(s) - beta)` of eqn `SLproblem`, with the data of the start
//! of the integration at `s = 0`.

use snaprs_elastica::{Shape, ShapeError};
use std::fmt;

/// Why the stability of an equilibrium could not be judged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StabilityError {
    /// The rotation field could not be evaluated.
    Shape(ShapeError),
    /// The load is beyond what the uniform grid resolves (`gamma l > GAMMA_L_MAX`: the
    /// boundary layers of high tension are thinner than `l / 4096`).
    Unresolved { gamma_l: f64 },
}

impl fmt::Display for StabilityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StabilityError::Shape(e) => write!(f, "{e}"),
            StabilityError::Unresolved { gamma_l } => write!(
                f,
                "gamma l = {gamma_l} is beyond the resolved range (at most {GAMMA_L_MAX})"
            ),
        }
    }
}

impl std::error::Error for StabilityError {}

impl From<ShapeError> for StabilityError {
    fn from(e: ShapeError) -> Self {
        StabilityError::Shape(e)
    }
}

/// Largest load `gamma l` judged: the grid has at most [`MAX_STEPS`] steps and the
/// integration wants `h gamma <= 1 / STEPS_PER_GAMMA`: `gamma l <= MAX_STEPS / STEPS_PER_GAMMA`.
pub const GAMMA_L_MAX: f64 = (MAX_STEPS / STEPS_PER_GAMMA) as f64;
/// Steps per unit of `gamma l` (Numerov's error is `~(h gamma)^4 / 240` per unit length).
pub const STEPS_PER_GAMMA: usize = 24;
/// Fewest steps.
pub const MIN_STEPS: usize = 128;
/// Most steps.
pub const MAX_STEPS: usize = 24_576;

/// The sampled equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// number of steps `N` (even), `h = 1/N`
    pub n: usize,
    pub h: f64,
    /// `gamma^2 = R / B` (units `1/l^2`)
    pub gamma2: f64,
    /// at the nodes `s_i = i h`, `i = 0..=N`
    pub w: Vec<f64>,
    pub sin_t: Vec<f64>,
    pub cos_t: Vec<f64>,
    /// `sin(theta - beta)`, for the odd variations
    pub sin_tb: Vec<f64>,
    /// `cos(theta - beta)`
    pub cos_tb: Vec<f64>,
    /// curvature `theta'(0)`
    pub kappa0: f64,
}

impl Profile {
    /// Samples `shape` on `steps` steps (rounded up to even), or on a number chosen from
    /// its load (`STEPS_PER_GAMMA` per unit of `gamma l`, at least `MIN_STEPS`) if `None`.
    pub fn new(shape: &Shape, steps: Option<usize>) -> Result<Profile, StabilityError> {
        let gl = shape.gamma_l();
        let n = match steps {
            Some(n) => n.max(4),
            None => {
                if gl.is_nan() || gl > GAMMA_L_MAX {
                    return Err(StabilityError::Unresolved { gamma_l: gl });
                }
                ((gl * STEPS_PER_GAMMA as f64).ceil() as usize).clamp(MIN_STEPS, MAX_STEPS)
            }
        };
        let n = n + n % 2;
        let h = 1.0 / n as f64;
        let beta = shape.beta;
        let mut p = Profile {
            n,
            h,
            gamma2: gl * gl,
            w: Vec::with_capacity(n + 1),
            sin_t: Vec::with_capacity(n + 1),
            cos_t: Vec::with_capacity(n + 1),
            sin_tb: Vec::with_capacity(n + 1),
            cos_tb: Vec::with_capacity(n + 1),
            kappa0: shape.curvature(0.0)?,
        };
        let (sb0, cb0) = beta.sin_cos();
        let nodes: Vec<f64> = (0..=n)
            .map(|i| if i == n { 1.0 } else { i as f64 * h })
            .collect();
        // psi = theta - beta from sn, cn, dn (no atan2, no sin/cos of theta), all nodes in
        // one call: K(k) once, the Jacobi functions four nodes at a time
        for (sb, cb) in shape.psi_sin_cos_many(&nodes) {
            let st = sb0.mul_add(cb, cb0 * sb);
            let ct = cb0.mul_add(cb, -sb0 * sb);
            p.w.push(p.gamma2 * cb);
            p.sin_t.push(st);
            p.cos_t.push(ct);
            p.sin_tb.push(sb);
            p.cos_tb.push(cb);
        }
        Ok(p)
    }

    /// `int_0^l f` of node values by the composite Simpson rule (error `O(h^4)`).
    pub fn simpson(&self, f: impl Fn(usize) -> f64) -> f64 {
        let mut sum = f(0) + f(self.n);
        for i in 1..self.n {
            sum += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i);
        }
        sum * self.h / 3.0
    }
}
