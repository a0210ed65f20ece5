//! Matching a discrete minimum to an exact equilibrium (paper Sect. 4.1; the equilibria
//! of Sect. 2, their stability by Sect. 3.1): the stable equilibria of the critical ends
//! enumerated and judged, the one nearest the discrete minimum in `theta(s)` at the nodes,
//! and the acceptance of a candidate (its distance of the order of the discretisation
//! error, `O(h^2)`, and the same discrete minimum).

use super::descent::MAX_DESCENT;
use super::escape::Start;
use super::polish::newton_near;
use super::{Discrete, LandingError, LandingOptions};
use snaprs_elastica::{energy_and_moments, equilibria, Shape, ShapeError};
use snaprs_stability::{judge, ScanOptions};

/// `max_i |theta_i - shape.theta(s_i)|` over the nodes.
pub(super) fn distance(theta: &[f64], shape: &Shape, nodes: &[f64]) -> Result<f64, ShapeError> {
    let mut m = 0.0f64;
    for (t, s) in theta.iter().zip(nodes) {
        m = m.max((t - shape.theta(*s)?).abs());
    }
    Ok(m)
}

/// `shape` sampled at the nodes.
pub(super) fn sampled(shape: &Shape, nodes: &[f64]) -> Result<Vec<f64>, ShapeError> {
    nodes.iter().map(|s| shape.theta(*s)).collect()
}

/// `shape` sampled at the nodes, with the end rotations exactly those imposed.
pub(super) fn sampled_at_ends(shape: &Shape, nodes: &[f64]) -> Result<Vec<f64>, ShapeError> {
    let mut t = sampled(shape, nodes)?;
    let n = t.len() - 1;
    t[0] = shape.ends.theta_0;
    t[n] = shape.ends.theta_l;
    Ok(t)
}

/// The accepted distance between a discrete minimum and its analytic equilibrium: the
/// midpoint discretisation errs by `O(h^2)` times derivatives of the rotation, here bounded
/// by `(1 + max|theta'|)^3` (the curvature sets the scale of every derivative of an
/// elastica: `theta''' ~ theta'^3` along the curls).
pub(super) fn error_bound(h: f64, shape: &Shape, nodes: &[f64]) -> Result<f64, ShapeError> {
    let mut k = 0.0f64;
    for s in nodes {
        k = k.max(shape.curvature(*s)?.abs());
    }
    Ok(h * h * (1.0 + k).powi(3))
}

/// Equilibria of the critical ends told apart from the critical shape by energy and end
/// moments ([`energy_and_moments`]) by less than this (relative): the critical shape
/// itself, which the enumeration at a double root returns many times over, each copy
/// judged either way.
pub const SAME_AS_CRITICAL: f64 = 1e-6;

/// Whether the energies and end moments `k`, `k2` ([`energy_and_moments`]) of two
/// equilibria of the same ends differ by more than [`SAME_AS_CRITICAL`] times `scale`.
pub(crate) fn apart(k: [f64; 3], k2: [f64; 3], scale: f64) -> bool {
    k.iter()
        .zip(k2)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
        > SAME_AS_CRITICAL * scale
}

/// The scale of [`apart`] for a state of energy and end moments `k`: `1 + max |k_i|`.
pub(crate) fn key_scale(k: [f64; 3]) -> f64 {
    1.0 + k.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// One enumerated equilibrium of the critical ends, sampled and judged when first needed.
pub(super) struct Candidate {
    shape: Shape,
    nodes: Option<Vec<f64>>,
    stable: Option<bool>,
}

/// The equilibria of the critical ends other than the critical shape itself (told apart
/// by [`SAME_AS_CRITICAL`]), deduplicated the same way.
fn enumerated(critical: &Shape, m_max: u32) -> Vec<Candidate> {
    let key0 = energy_and_moments(critical);
    let scale = key_scale(key0);
    let mut cands: Vec<Candidate> = Vec::new();
    for s in equilibria(critical.ends, m_max) {
        let k = energy_and_moments(&s);
        if k.iter().all(|x| x.is_finite())
            && apart(k, key0, scale)
            && cands
                .iter()
                .all(|c| apart(k, energy_and_moments(&c.shape), scale))
        {
            cands.push(Candidate {
                shape: s,
                nodes: None,
                stable: None,
            });
        }
    }
    cands
}

/// The stable enumerated equilibrium nearest to `theta` (enumerating on first use):
/// `(shape, distance, false)`.
pub(super) fn by_enumeration(
    cands: &mut Option<Vec<Candidate>>,
    critical: &Shape,
    theta: &[f64],
    nodes: &[f64],
    opts: LandingOptions,
) -> Result<Option<(Shape, f64, bool)>, LandingError> {
    let cands = cands.get_or_insert_with(|| enumerated(critical, opts.m_max));
    Ok(nearest_stable(cands, theta, nodes, opts.scan)?
        .map(|(i, dist)| (cands[i].shape, dist, false)))
}

/// The stable candidate nearest to `theta` (in `max |delta theta|` at the nodes):
/// `(index, distance)`.
fn nearest_stable(
    cands: &mut [Candidate],
    theta: &[f64],
    nodes: &[f64],
    scan: ScanOptions,
) -> Result<Option<(usize, f64)>, LandingError> {
    let mut dists = Vec::with_capacity(cands.len());
    for (i, c) in cands.iter_mut().enumerate() {
        if c.nodes.is_none() {
            c.nodes = Some(sampled(&c.shape, nodes)?);
        }
        dists.push((i, max_diff(theta, c.nodes.as_deref().expect("sampled"))));
    }
    dists.sort_by(|x, y| x.1.total_cmp(&y.1));
    for (i, d) in dists {
        let c = &mut cands[i];
        if c.stable.is_none() {
            c.stable = Some(judge(&c.shape, scan)?.stable);
        }
        if c.stable == Some(true) {
            return Ok(Some((i, d)));
        }
    }
    Ok(None)
}

pub(super) fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// Energies of two discrete minima within `NEUTRAL (1 + E)` of each other (and within the
/// discretisation bound in `theta`) lie in one neutral valley: a tight loop whose position
/// along the strip is pinned only by exponentially small forces (its tails straight to
/// `exp(-gamma s)`), so that descents from nearby starts stop at different points of it.
const NEUTRAL: f64 = 1e-10;

/// Whether the analytic equilibrium `s` is the continuum counterpart of the discrete
/// minimum `theta`: their distance `dist` within [`error_bound`], and the descent from `s`
/// sampled at the nodes ends on `theta` itself (the same discrete minimum, to 1e-6, where
/// `theta` is a converged one; or, in a neutral valley, within the bound of it at the same
/// energy to [`NEUTRAL`]).
pub(super) fn accept(
    disc: &Discrete,
    theta: &[f64],
    s: &Shape,
    dist: f64,
    nodes: &[f64],
) -> Result<bool, LandingError> {
    let bound = error_bound(disc.h(), s, nodes)?;
    if dist > bound {
        return Ok(false);
    }
    let Some(start) = disc.project(&sampled_at_ends(s, nodes)?) else {
        return Ok(false);
    };
    let Some(d) = disc.descend(&start, MAX_DESCENT) else {
        return Ok(false);
    };
    let apart = max_diff(theta, &d.theta);
    let e = disc.energy(theta);
    let neutral = apart <= bound && (disc.energy(&d.theta) - e).abs() <= NEUTRAL * (1.0 + e.abs());
    // (`theta` is a converged minimum: a descent that ends on it, stalled at the
    // energy's resolution in the flat direction of a loop, is as good)
    Ok(apart <= 1e-6 || (d.converged && neutral))
}

/// The exact equilibrium the discrete minimum `theta` stands for: `near` (the nearest
/// stable equilibrium the escape found) if [`accept`]ed, else the other method's (the
/// enumeration after Newton, Newton after the enumeration): `(shape, distance,
/// from_newton)`, or [`LandingError::NoMatch`] with the nearest distance and its bound.
pub(super) fn analytic(
    critical: &Shape,
    start: &Start,
    theta: &[f64],
    near: Option<(Shape, f64, bool)>,
    cands: &mut Option<Vec<Candidate>>,
    opts: LandingOptions,
) -> Result<(Shape, f64, bool), LandingError> {
    let (disc, nodes) = (&start.disc, &start.nodes[..]);
    let h = disc.h();
    let mut found = None;
    let mut nearest = f64::INFINITY;
    let mut bound = 0.0;
    if let Some((s, dist, newton)) = near {
        nearest = dist;
        bound = error_bound(h, &s, nodes)?;
        if accept(disc, theta, &s, dist, nodes)? {
            found = Some((s, dist, newton));
        }
    }
    if found.is_none() {
        // the other method
        let other = if near.is_some_and(|n| n.2) {
            by_enumeration(cands, critical, theta, nodes, opts)?
        } else {
            newton_near(disc, theta, critical, nodes, opts)?
        };
        if let Some((s, dist, newton)) = other {
            if dist < nearest {
                nearest = dist;
                bound = error_bound(h, &s, nodes)?;
            }
            if accept(disc, theta, &s, dist, nodes)? {
                found = Some((s, dist, newton));
            }
        }
    }
    found.ok_or(LandingError::NoMatch {
        distance: nearest,
        bound,
    })
}
