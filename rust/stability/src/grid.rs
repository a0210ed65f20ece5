//! The graded grid of `s` for an equilibrium under high load (`gamma l >` [`GRADED_ABOVE`],
//! the strip next to taut, `d -> l`; paper Sects. 3.1 and 4.3): fine in the boundary layers,
//! geometrically coarser between them.
//!
//! Under tension the elastica is straight (`theta - beta = pi` up to `exp(-gamma dist)`)
//! except in layers of width `~1/gamma`: at the two ends, and at its loops, centred where
//! the curvature peaks, `u = 2 j K` in the elliptic argument `u(s) = u_0 + s (u_l - u_0)`
//! (`|cn|` and `dn` peak there, eqn `rotasol`). The modes of eqn `SLproblem` decay away
//! from the layers like `exp(-sqrt(zeta) gamma dist)` onto a smooth plateau (the
//! constraints' forcing), so the step may grow in proportion to the distance `x` from the
//! nearest layer centre (in units of `u`, i.e. of `1/gamma`):
//! `h(s) = min(H_MAX, (1 + GRADING x) / (c |u_l - u_0|))`, `c` = [`GRADED_STEPS_PER_GAMMA`].
//! A layer then costs `(c / GRADING) ln(1 + GRADING x)` steps on each side instead of
//! `c x`: about 360 at `gamma l = 1e7`. The counting function
//! ([`crate::count_below`]) discretises the form by linear elements on it (second order
//! on any grid, the error a sum of element-local terms `~ h_e^2`), so that halving every
//! element ([`halved`]) divides the error by four: what the verdict's Richardson
//! extrapolation rests on ([`crate::graded`]).

use crate::profile::{StabilityError, STEPS_PER_GAMMA};
use snaprs_elastica::Shape;

/// Growth of the step with the distance from the nearest layer centre (in units of
/// `1/gamma`): `h gamma sqrt(zeta)` stays below `~1/GRADED_STEPS_PER_GAMMA + GRADING` wherever
/// a mode decaying like `exp(-sqrt(zeta) x)` is not negligible, for every `zeta`.
pub const GRADING: f64 = 0.5;
/// Largest step (units of `l`), where the strip is straight and the modes are on their
/// plateau.
pub const H_MAX: f64 = 1.0 / 128.0;
/// Most nodes of a graded grid (before [`halved`]): a load whose layers need more is not
/// resolved (many loops under high load, beyond the `m` the enumerator is asked for).
pub const MAX_GRADED_NODES: usize = 65_536;

/// `K` of the shape's modulus: the half period of `|cn|` and `dn` in `u` (`v + ln 2`
/// next to the separatrix, where `k'` underflows).
fn half_period(shape: &Shape) -> f64 {
    let kk = shape.modulus.complete_ke().0;
    if kk.is_finite() {
        kk
    } else {
        shape.v + std::f64::consts::LN_2
    }
}

/// The layer centres in `s` (possibly just outside `[0, 1]`: a loop whose centre lies
/// beyond an end still bends the strip next to it), with the two ends, increasing.
pub(crate) fn centres(shape: &Shape) -> Option<Vec<f64>> {
    let len = shape.span();
    let (u0, ul) = (shape.u0, shape.ul);
    let two_k = 2.0 * half_period(shape);
    if !(len.is_finite() && len != 0.0 && two_k.is_finite() && two_k > 0.0) {
        return None;
    }
    let (lo, hi) = (u0.min(ul), u0.max(ul));
    let (j0, j1) = ((lo / two_k).floor(), (hi / two_k).ceil());
    if j1 - j0 > MAX_GRADED_NODES as f64 {
        return None;
    }
    let mut cs = vec![0.0, 1.0];
    let mut j = j0;
    while j <= j1 {
        cs.push((j * two_k - u0) / len);
        j += 1.0;
    }
    cs.sort_by(f64::total_cmp);
    Some(cs)
}

/// The graded nodes `0 = s_0 < .. < s_N = 1` of `shape` (`Unresolved` where they would be
/// more than [`MAX_GRADED_NODES`]).
pub fn graded_nodes(shape: &Shape) -> Result<Vec<f64>, StabilityError> {
    graded_nodes_with(shape, GRADED_STEPS_PER_GAMMA)
}

/// Steps per unit of `u` in the layers of the graded grid: half the uniform grid's
/// [`STEPS_PER_GAMMA`] (the counting form's eigenvalues are extrapolated from this grid
/// halved twice, [`crate::graded`]).
pub const GRADED_STEPS_PER_GAMMA: f64 = STEPS_PER_GAMMA as f64 / 2.0;

/// [`graded_nodes`] with `per_gamma` steps per unit of `u` in the layers (instead of
/// `STEPS_PER_GAMMA`): a finer grid for checks.
pub fn graded_nodes_with(shape: &Shape, per_gamma: f64) -> Result<Vec<f64>, StabilityError> {
    let gl = shape.gamma_l();
    let unresolved = StabilityError::Unresolved { gamma_l: gl };
    let cs = centres(shape).ok_or(unresolved)?;
    let scale = shape.span().abs();
    // the finest step: STEPS_PER_GAMMA per unit of u (gamma = xi |u_l - u_0| <= |u_l - u_0|
    // for the non-inflectional family: as fine in units of 1/gamma)
    let h0 = 1.0 / (per_gamma * scale);
    let step = |s: f64, next: &mut usize| -> f64 {
        // the nearest centre: cs is sorted, the walk only moves forward
        while *next + 1 < cs.len() && cs[*next + 1] <= s {
            *next += 1;
        }
        let left = (s - cs[*next]).abs();
        let right = cs.get(*next + 1).map_or(f64::INFINITY, |c| (c - s).abs());
        let x = left.min(right) * scale;
        (h0 * GRADING.mul_add(x, 1.0)).min(H_MAX)
    };
    let mut nodes = vec![0.0];
    let mut next = 0;
    let mut s = 0.0;
    loop {
        let h = step(s, &mut next);
        if s + h >= 1.0 {
            // the last step: a remainder below half a step joins the one before
            if 1.0 - s < 0.5 * h && nodes.len() > 1 {
                nodes.pop();
            }
            nodes.push(1.0);
            break;
        }
        s += h;
        nodes.push(s);
        if nodes.len() > MAX_GRADED_NODES {
            return Err(unresolved);
        }
    }
    Ok(nodes)
}

/// Every element of `nodes` halved (its midpoint inserted).
pub fn halved(nodes: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(2 * nodes.len());
    for w in nodes.windows(2) {
        out.push(w[0]);
        out.push(0.5 * (w[0] + w[1]));
    }
    out.extend(nodes.last());
    out
}

/// Loads above which an equilibrium is judged on the graded grid. The uniform grid's
/// shooting ([`crate::detscan`]) carries `exp(gamma l)` growth: beyond `gamma l ~ 40` it no
/// longer represents a mode that decays away from a loop between straight parts (its
/// `zeta` is exponentially close to 1, `det A` exponentially steep there), and the count
/// on the uniform grid puts that root `~ (h gamma)^2 / 12` below 1 (an unstable mode
/// that is not there). Below, both grids give the same verdicts (checked on the
/// `d = 0.6 .. 0.99` maps' equilibria, `examples/graded_vs_uniform.rs`).
pub const GRADED_ABOVE: f64 = 64.0;

/// Whether an equilibrium under the load `gamma_l` is judged on the graded grid.
pub fn is_graded_load(gamma_l: f64) -> bool {
    gamma_l > GRADED_ABOVE
}
