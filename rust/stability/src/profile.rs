//! An equilibrium sampled once on a uniform grid of `s`, for every `zeta` of the scan:
//! `sin theta`, `cos theta`, `sin(theta - beta)` and the weight
//! `w(s) = gamma^2 cos(theta(s) - beta)` of eqn `SLproblem`, with the data of the start
//! of the integration at `s = 0`.

use crate::grid::{graded_nodes, is_graded_load};
use snaprs_elastica::{Shape, ShapeError};
use std::fmt;

/// Why the stability of an equilibrium could not be judged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StabilityError {
    /// The rotation field could not be evaluated.
    Shape(ShapeError),
    /// The load is beyond what the grids resolve: boundary layers the graded grid
    /// ([`crate::grid`]) would need more than `MAX_GRADED_NODES` nodes for, or a
    /// critical full period beyond the uniform grid (`gamma l > GAMMA_L_MAX`).
    Unresolved { gamma_l: f64 },
}

impl fmt::Display for StabilityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StabilityError::Shape(e) => write!(f, "{e}"),
            StabilityError::Unresolved { gamma_l } => write!(
                f,
                "gamma l = {gamma_l} is beyond the resolved range (boundary layers finer than \
                 the graded grid holds)"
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

/// Largest load `gamma l` judged on the uniform grid: it has at most [`MAX_STEPS`] steps
/// and the integration wants `h gamma <= 1 / STEPS_PER_GAMMA`:
/// `gamma l <= MAX_STEPS / STEPS_PER_GAMMA`. Beyond, the graded grid ([`crate::grid`]).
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
    /// number of steps `N` (even on the uniform grid, `h = 1/N`)
    pub n: usize,
    /// the step of the uniform grid; on a graded one its finest step
    pub h: f64,
    /// the nodes `s_0 = 0 < .. < s_N = 1` of a graded grid ([`crate::grid`]); `None` on
    /// the uniform grid `s_i = i h` (the only one `detscan`'s Numerov integration takes)
    pub s: Option<Vec<f64>>,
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
    /// its load (`STEPS_PER_GAMMA` per unit of `gamma l`, at least `MIN_STEPS`) if `None`;
    /// beyond [`GAMMA_L_MAX`] (with `None`) on the graded grid ([`crate::grid`]).
    pub fn new(shape: &Shape, steps: Option<usize>) -> Result<Profile, StabilityError> {
        let gl = shape.gamma_l();
        let n = match steps {
            Some(n) => n.max(4),
            None => {
                if gl.is_nan() {
                    return Err(StabilityError::Unresolved { gamma_l: gl });
                }
                if is_graded_load(gl) {
                    return Profile::at_nodes(shape, graded_nodes(shape)?);
                }
                ((gl * STEPS_PER_GAMMA as f64).ceil() as usize).clamp(MIN_STEPS, MAX_STEPS)
            }
        };
        let n = n + n % 2;
        Profile::sampled(shape, n, None)
    }

    /// Samples `shape` at the nodes `s` (increasing from 0 to 1: a graded grid).
    pub fn at_nodes(shape: &Shape, s: Vec<f64>) -> Result<Profile, StabilityError> {
        let n = s.len().saturating_sub(1);
        if n < 2 || s[0] != 0.0 || s[n] != 1.0 || s.windows(2).any(|w| w[1] <= w[0]) {
            return Err(StabilityError::Unresolved {
                gamma_l: shape.gamma_l(),
            });
        }
        Profile::sampled(shape, n, Some(s))
    }

    /// Samples `shape` on `n` uniform steps, or at the nodes `nodes`.
    fn sampled(
        shape: &Shape,
        n: usize,
        nodes: Option<Vec<f64>>,
    ) -> Result<Profile, StabilityError> {
        let h = match &nodes {
            None => 1.0 / n as f64,
            // the graded grid's step in the layers (what the count's discretisation error
            // scales with)
            Some(_) => 1.0 / (crate::grid::GRADED_STEPS_PER_GAMMA * shape.gamma_l()),
        };
        let gl = shape.gamma_l();
        let beta = shape.beta;
        let mut p = Profile {
            n,
            h,
            s: None,
            gamma2: gl * gl,
            w: Vec::with_capacity(n + 1),
            sin_t: Vec::with_capacity(n + 1),
            cos_t: Vec::with_capacity(n + 1),
            sin_tb: Vec::with_capacity(n + 1),
            cos_tb: Vec::with_capacity(n + 1),
            kappa0: shape.curvature(0.0)?,
        };
        let (sb0, cb0) = beta.sin_cos();
        // psi = theta - beta from sn, cn, dn (no atan2, no sin/cos of theta): on the
        // uniform grid by the addition theorem from every eighth node
        // (`Shape::psi_sin_cos_uniform`), at graded nodes all in one call (K(k) once, the
        // Jacobi functions four nodes at a time)
        let psi = match &nodes {
            None => shape.psi_sin_cos_uniform(n),
            Some(s) => shape.psi_sin_cos_many(s),
        };
        for (sb, cb) in psi {
            let st = sb0.mul_add(cb, cb0 * sb);
            let ct = cb0.mul_add(cb, -sb0 * sb);
            p.w.push(p.gamma2 * cb);
            p.sin_t.push(st);
            p.cos_t.push(ct);
            p.sin_tb.push(sb);
            p.cos_tb.push(cb);
        }
        p.s = nodes;
        Ok(p)
    }

    /// Whether the grid is graded (`detscan` does not integrate on it).
    pub fn is_graded(&self) -> bool {
        self.s.is_some()
    }

    /// The trapezoid weights of the nodes (`int_0^l f = sum_i m_i f_i`, error `O(h^2)`
    /// per element): `(s_{i+1} - s_{i-1}) / 2`, halved at the ends.
    pub fn trapezoid_weights(&self) -> Vec<f64> {
        let node = |i: usize| match &self.s {
            Some(s) => s[i],
            None => i as f64 * self.h,
        };
        (0..=self.n)
            .map(|i| {
                let lo = if i == 0 { node(0) } else { node(i - 1) };
                let hi = if i == self.n {
                    node(self.n)
                } else {
                    node(i + 1)
                };
                0.5 * (hi - lo)
            })
            .collect()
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
