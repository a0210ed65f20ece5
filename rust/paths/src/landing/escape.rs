//! The escape from the critical state (paper Sect. 4.1): the discrete critical shape
//! pushed along the discrete unstable mode of `delta^2 V` (eqn `varia2`), on the side where
//! the energy falls, by an amplitude doubled until the descent from it no longer falls back
//! next to the critical shape; where none escapes, the forced escape (a generalised force
//! along the mode, raised until the strip passes the discrete fold, then removed).

use super::descent::MAX_DESCENT;
use super::matching::{by_enumeration, max_diff, sampled, sampled_at_ends, Candidate};
use super::polish::{newton_found, Near};
use super::{Discrete, LandingError, LandingOptions};
use snaprs_elastica::Shape;

/// First push amplitude (`max |delta theta|`, radians), doubled while the descent falls
/// back to the critical state, up to [`MAX_PUSH`].
pub const FIRST_PUSH: f64 = 0.05;
/// Largest push amplitude.
pub const MAX_PUSH: f64 = 1.6;

/// The energy changes of the two sides of the push differ by less than this fraction of
/// their sum (the odd part of the energy along the mode is negligible): a tie, a
/// symmetric bifurcation, where the two sides are mirror images and differ only by the
/// imperfection of the critical shape's symmetry; broken by [`LandingOptions::direction`].
/// At a fold the odd (cubic) part dominates and picks the side.
pub const TIE: f64 = 0.01;

/// The discrete strip at the critical ends and the critical shape on it: what the pushes
/// start from.
pub(super) struct Start {
    pub(super) disc: Discrete,
    pub(super) nodes: Vec<f64>,
    /// the critical shape sampled at the nodes
    pub(super) crit_nodes: Vec<f64>,
    /// the same with the end rotations imposed, projected onto the constraints
    pub(super) x0: Vec<f64>,
    /// its discrete energy
    pub(super) e0: f64,
    /// the lowest eigenvalue of the reduced Hessian there, and its mode
    pub(super) mu: f64,
    pub(super) v: Vec<f64>,
}

impl Start {
    /// The critical shape on the discrete strip of `segments` segments: sampled,
    /// projected onto the constraints, with its discrete energy and lowest reduced mode.
    pub(super) fn new(critical: &Shape, segments: usize) -> Result<Start, LandingError> {
        let ends = critical.ends;
        let disc = Discrete::new(segments, ends);
        let nodes = disc.nodes();
        let crit_nodes = sampled(critical, &nodes)?;
        let x0 = disc
            .project(&sampled_at_ends(critical, &nodes)?)
            .ok_or(LandingError::Constraints)?;
        let e0 = disc.energy(&x0);
        let (mu, v) = disc.unstable_mode(&x0).ok_or(LandingError::Constraints)?;
        Ok(Start {
            disc,
            nodes,
            crit_nodes,
            x0,
            e0,
            mu,
            v,
        })
    }
}

/// The discrete minimum a push escaped to.
pub(super) struct Escape {
    pub(super) theta: Vec<f64>,
    pub(super) side: i8,
    pub(super) tie: bool,
    /// the stable equilibrium nearest to it found so far: `(shape, distance, from_newton)`
    pub(super) near: Option<(Shape, f64, bool)>,
    /// the push amplitude that escaped (for a forced escape: how far the force moved the
    /// strip, `max |delta theta|`)
    pub(super) push: f64,
    /// the generalised force of a forced escape (`0` where a push escaped)
    pub(super) force: f64,
    /// Newton iterations of the descents (all pushes)
    pub(super) iterations: usize,
    /// the steps of the slide that escaped (`0` where a push or a force did)
    pub(super) slide: usize,
}

/// The pushes of [`landing`](super::landing) (see there) and the descents from them, up
/// to the first discrete minimum that is not the critical shape's.
pub(super) fn escape(
    critical: &Shape,
    start: &Start,
    cands: &mut Option<Vec<Candidate>>,
    opts: LandingOptions,
) -> Result<Escape, LandingError> {
    let (disc, nodes, e0) = (start.disc, &start.nodes[..], start.e0);
    let (x0, v, mu, h) = (&start.x0, &start.v, start.mu, disc.h());
    let crit_nodes = &start.crit_nodes[..];
    let push = |a: f64| -> Option<(Vec<f64>, f64)> {
        let t: Vec<f64> = x0.iter().zip(v).map(|(x, vi)| x + a * vi).collect();
        let p = disc.project(&t)?;
        let e = disc.energy(&p);
        Some((p, e))
    };
    let mut iterations = 0;
    if crate::critical_edge::loop_at_clamp(critical) {
        // a loop leaving a clamp: its unstable direction is the loop's slide along the
        // strip, a flat valley no push nor force crosses (see `slide.rs`)
        // (the energy along it is flat to rounding: the side the loop moves to is away
        // from the clamp it leaves, the other one tried second)
        let first = away_from_clamp(critical, start)?;
        if let Some(esc) = slid(critical, start, cands, opts, (first, false))? {
            return Ok(esc);
        }
    }
    let mut a = FIRST_PUSH;
    let mut first_side = None;
    // a descent that did not converge: the next push is tried, and the forced escape,
    // before the landing fails (with [`LandingError::Descent`])
    let mut stalled = false;
    loop {
        if a > MAX_PUSH {
            let first = first_side.unwrap_or((opts.direction, false));
            return forced(critical, start, cands, opts, first, iterations)?.ok_or(if stalled {
                LandingError::Descent
            } else {
                LandingError::NoEscape { lowest: mu / h }
            });
        }
        let (plus, minus) = (push(a), push(-a));
        let (ep, em) = (
            plus.as_ref().map_or(f64::INFINITY, |p| p.1),
            minus.as_ref().map_or(f64::INFINITY, |p| p.1),
        );
        // the odd part of the energy along the mode against the whole change
        let tie = (ep - em).abs() <= TIE * ((ep - e0).abs() + (em - e0).abs());
        let side: i8 = if tie {
            opts.direction
        } else if ep < em {
            1
        } else {
            -1
        };
        first_side.get_or_insert((side, tie));
        let start = if side == 1 { plus } else { minus };
        let Some((start, _)) = start else {
            a *= 2.0;
            continue;
        };
        let Some(d) = disc.descend(&start, MAX_DESCENT) else {
            stalled = true;
            a *= 2.0;
            continue;
        };
        iterations += d.iterations;
        let back = max_diff(&d.theta, crit_nodes);
        let near = nearest(critical, &disc, &d.theta, (back, a), nodes, cands, opts)?;
        if near.is_some_and(|(_, dist, _)| dist < back) {
            if !d.converged {
                stalled = true;
                a *= 2.0;
                continue;
            }
            return Ok(Escape {
                theta: d.theta,
                side,
                tie,
                near,
                push: a,
                force: 0.0,
                iterations,
                slide: 0,
            });
        }
        if near.is_none() && back > MAX_PUSH && d.converged {
            // far from the critical shape and no stable equilibrium enumerated: the
            // estimate from the discrete minimum decides below
            return Ok(Escape {
                theta: d.theta,
                side,
                tie,
                near: None,
                push: a,
                force: 0.0,
                iterations,
                slide: 0,
            });
        }
        a *= 2.0;
    }
}

/// The stable equilibrium nearest the discrete minimum `theta` a push of amplitude `a`
/// descended to, `back` from the critical shape: by the enumeration, or by Newton first
/// ([`LandingOptions::enumerate`]); `None` where Newton finds the critical shape itself and
/// the descent went no further than the push (it fell back).
fn nearest(
    critical: &Shape,
    disc: &Discrete,
    theta: &[f64],
    (back, a): (f64, f64),
    nodes: &[f64],
    cands: &mut Option<Vec<Candidate>>,
    opts: LandingOptions,
) -> Result<Option<(Shape, f64, bool)>, LandingError> {
    Ok(if opts.enumerate {
        by_enumeration(cands, critical, theta, nodes, opts)?
    } else {
        match newton_found(disc, theta, critical, nodes, opts)? {
            Near::Found(s, dist) => Some((*s, dist, true)),
            // the minimum reached is the critical shape's (pushed further below),
            // unless the descent went further than the push: then the enumeration
            // decides
            Near::Critical if back <= a => None,
            Near::Critical | Near::Nothing => by_enumeration(cands, critical, theta, nodes, opts)?,
        }
    })
}

/// The side of the unstable mode `v` that moves the loop of a loop leaving a clamp away
/// from that clamp: a translation of the loop by `delta` along the strip changes the
/// rotations by `-theta'(s) delta`, so the side is the sign of `-/+ v . theta'` (leaving
/// the clamp at `s = 0` / `s = l`).
fn away_from_clamp(critical: &Shape, start: &Start) -> Result<i8, LandingError> {
    let mut along = 0.0;
    for (vi, s) in start.v.iter().zip(&start.nodes) {
        along += vi * critical.curvature(*s)?;
    }
    let away = if crate::critical_edge::leaving_end(critical) == 0 {
        -along
    } else {
        along
    };
    Ok(if away >= 0.0 { 1 } else { -1 })
}

/// The slide down the valley of the unstable mode (`slide.rs`), from the side `first`
/// first, then the other: the first minimum below the critical energy that is nearer a
/// stable equilibrium than the critical shape.
fn slid(
    critical: &Shape,
    start: &Start,
    cands: &mut Option<Vec<Candidate>>,
    opts: LandingOptions,
    (first, tie): (i8, bool),
) -> Result<Option<Escape>, LandingError> {
    let (disc, nodes) = (start.disc, &start.nodes[..]);
    let mut iterations = 0;
    for side in [first, -first] {
        let dir: Vec<f64> = start.v.iter().map(|x| f64::from(side) * x).collect();
        let Some(s) = disc.slide(&start.x0, &dir) else {
            continue;
        };
        iterations += s.iterations;
        if disc.energy(&s.theta) >= start.e0 {
            continue;
        }
        let back = max_diff(&s.theta, &start.crit_nodes);
        let near = nearest(critical, &disc, &s.theta, (back, 0.0), nodes, cands, opts)?;
        if near.as_ref().is_some_and(|(_, dist, _)| *dist < back) {
            return Ok(Some(Escape {
                push: back,
                theta: s.theta,
                side,
                tie,
                near,
                force: 0.0,
                iterations,
                slide: s.steps,
            }));
        }
    }
    Ok(None)
}

/// First generalised force of a forced escape (per unit length, along the unstable mode
/// normalised to `max |v| = 1`; units `B/l^2`), multiplied by [`FORCE_STEP`] up to
/// [`MAX_FORCE`].
pub const FIRST_FORCE: f64 = 1e-3;
/// The factor between the forces tried.
pub const FORCE_STEP: f64 = 4.0;
/// Largest generalised force of a forced escape.
pub const MAX_FORCE: f64 = 0.1;

/// The forced escape, where every push fell back: the discrete strip at the critical ends
/// has a minimum next to the critical shape (its fold lies beyond the exact one, by
/// `O(h^2)` in the end conditions and so `O(h)` in the shape; or the critical shape is
/// slightly short of the exact critical point), which no push along the mode leaves. A
/// generalised force `f h v_i` along the unstable mode (an imperfection conjugate to the
/// mode: the discrete counterpart of a load past the fold) is raised from
/// [`FIRST_FORCE`] by [`FORCE_STEP`] until the forced minimum is past the discrete fold;
/// the force is then removed and the descent runs on to the unforced minimum, which must
/// be below the critical energy and nearer a stable equilibrium than the critical shape
/// (the side of the first push first, then the other). The smallest force that escapes
/// is taken: the path is then nearest the exact unstable manifold of the fold.
fn forced(
    critical: &Shape,
    start: &Start,
    cands: &mut Option<Vec<Candidate>>,
    opts: LandingOptions,
    (first_side, tie): (i8, bool),
    mut iterations: usize,
) -> Result<Option<Escape>, LandingError> {
    let (disc, nodes, e0) = (start.disc, &start.nodes[..], start.e0);
    let (x0, v, h) = (&start.x0, &start.v, disc.h());
    let n = disc.segments;
    for side in [first_side, -first_side] {
        let mut f = FIRST_FORCE;
        while f <= MAX_FORCE {
            let force: Vec<f64> = v[1..n]
                .iter()
                .map(|vi| f64::from(side) * f * h * vi)
                .collect();
            let pushed = disc.descend_forced(x0, MAX_DESCENT, Some(&force));
            f *= FORCE_STEP;
            let Some(pushed) = pushed else {
                continue;
            };
            iterations += pushed.iterations;
            let Some(d) = disc.descend(&pushed.theta, MAX_DESCENT) else {
                continue;
            };
            iterations += d.iterations;
            let moved = max_diff(&pushed.theta, x0);
            let back = max_diff(&d.theta, &start.crit_nodes);
            if !d.converged || disc.energy(&d.theta) >= e0 {
                continue;
            }
            let near = nearest(critical, &disc, &d.theta, (back, moved), nodes, cands, opts)?;
            if near.as_ref().is_some_and(|(_, dist, _)| *dist < back) {
                return Ok(Some(Escape {
                    theta: d.theta,
                    side,
                    tie,
                    near,
                    push: moved,
                    force: f / FORCE_STEP,
                    iterations,
                    slide: 0,
                }));
            }
        }
    }
    Ok(None)
}
