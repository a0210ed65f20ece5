//! Loading paths followed (paper Sect. 4.1): the end conditions evolve with a time-like
//! parameter `tau` along a [`Path`], the strip follows its equilibrium branch while that
//! stays stable, and where it stops being stable (a fold of the response: snap-back) the
//! point is located by bisection, as the paper does; there it lands ([`landing`]: energy
//! descent from the critical shape, polished to the exact stable equilibrium) and is
//! followed on from the landing, at the same `tau`, to the end of the path.
//!
//! - `mod.rs` (this file): a whole path through its snaps ([`follow()`]);
//! - `branch.rs`: one branch followed to its end ([`follow_branch`], [`follow_branch_from`]),
//!   the step control and the handling of a loss of stability ([`critical_of`]);
//! - `step.rs`: one step ([`Step`], [`FollowOptions`]: the jump filter, the stability of
//!   each state) and the bisection that locates a loss of stability;
//! - `events.rs`: the grey lines crossed (`m` / `p` changes) and the
//!   `theta_S = (2j + 1) pi` crossings (eqn `shiftingrule`) along a branch ([`Event`]);
//! - `pitchfork.rs`: the pitchforks (red spots, Sect. 4.3) and the branch followed on
//!   through them.

mod branch;
mod events;
mod pitchfork;
mod step;

pub use branch::{critical_of, follow_branch, follow_branch_from, Branch, End};
pub use events::{Event, EventKind};
pub use step::{FollowError, FollowOptions, Step};

use crate::critical::regular_fold;
use crate::critical_edge::loop_at_clamp;
use crate::landing::{
    apart, key_scale, landing, snap_type, Landing, LandingError, LandingOptions, SnapType,
};
use crate::path::Path;
use snaprs_elastica::Shape;
use snaprs_elastica::{continued, energy_and_moments};
use snaprs_stability::judge;

/// A snap along the path.
#[derive(Debug, Clone, PartialEq)]
pub struct Snap {
    /// the last stable `tau` of the bisection, and the first beyond it
    pub tau: f64,
    pub upper: f64,
    /// the critical condition solved directly: `(tau*, critical shape)`, or None where
    /// that did not converge (the landing then starts from the last stable step)
    pub critical: Option<(f64, Shape)>,
    /// where the strip lands, or why no landing was found
    pub landing: Result<Landing, LandingError>,
    /// from the critical shape and the landing ([`snap_type`]), and where it lies: type 2
    /// wherever `|theta_A| >= pi` along the path
    pub snap_type: Option<SnapType>,
    /// the critical point is a regular fold of the path ([`regular_fold`]); false at a
    /// bifurcation (the unstable-symmetric one at `theta_A = 0`, a yellow spot when the
    /// path crosses the snap curve there)
    pub regular: bool,
    /// the critical point is a degenerate fold: a tight loop leaving a clamp
    /// ([`loop_at_clamp`]: type 2 at `d >~ 0.8`, the end moment zero, located by
    /// [`crate::critical_edge`]), landed by the slide of the loop along the strip
    /// ([`landing`]); not a bifurcation, though [`regular_fold`] does not hold there
    pub degenerate: bool,
}

/// A whole path followed: the branches followed (one more than the snaps landed) and the
/// snaps.
#[derive(Debug, Clone, PartialEq)]
pub struct FollowedPath {
    pub branches: Vec<Branch>,
    pub snaps: Vec<Snap>,
}

/// The snap type with the location of the critical point: the type 2 curves lie at
/// `|theta_A| >= pi` (with `theta_A` continued along the path from the buckled start, the
/// plane the snap curves are traced in, [`crate::curves`]), the type 1 curves inside.
/// Next to the red spots of type 2 (on `|theta_A| = pi`) the snaps become small and the
/// jump of the mean rotation ([`snap_type`]) cannot tell the types apart: there the
/// location decides.
fn located(kind: SnapType, crit: &Shape) -> SnapType {
    if crit.ends.theta_a().abs() >= std::f64::consts::PI {
        SnapType::Two
    } else {
        kind
    }
}

/// Where the descent falls back at the critical ends (the discrete strip's fold lies a
/// little beyond the exact one, so the discrete strip still has a minimum next to the
/// critical shape there): the descent run at the ends a small step further along the path
/// (`BEYOND` in `tau`), from the critical shape, and its landing continued back to the
/// critical ends, where it must be stable and below the critical energy.
fn landing_beyond(path: &Path, crit: &Shape, tc: f64, land: LandingOptions) -> Option<Landing> {
    BEYOND.into_iter().find_map(|eps| {
        let t = tc + eps;
        if t > 1.0 {
            return None;
        }
        // the critical shape's rotation field, clamped at those ends (the descent starts
        // from it projected onto their constraints)
        let mut pushed = *crit;
        pushed.ends = path.at(t);
        let l = landing(&pushed, land).ok()?;
        let back = continued(&l.shape, path.at(tc), land.m_max)?;
        let stable = judge(&back, land.scan).is_ok_and(|j| j.stable);
        let release = crit.energy() - back.energy();
        let kc = energy_and_moments(crit);
        let distinct = apart(energy_and_moments(&back), kc, key_scale(kc));
        (stable && distinct && release > 0.0).then_some(Landing {
            shape: back,
            energy_release: release,
            beyond: eps,
            ..l
        })
    })
}

/// The steps past the critical point (in `tau`) at which [`landing_beyond`] tries.
const BEYOND: [f64; 3] = [1e-4, 1e-3, 1e-2];

/// Most snaps followed through on one path.
pub const MAX_SNAPS: usize = 32;

/// Follows `start` along `path` from `tau = 0` through every snap (at most [`MAX_SNAPS`]):
/// after a snap the landing is followed on from the snap's `tau`. Stops at the path's end,
/// where an unstable start is lost, or where a snap has no landing.
pub fn follow(
    path: &Path,
    start: &Shape,
    opts: FollowOptions,
    land: LandingOptions,
) -> Result<FollowedPath, FollowError> {
    let mut branches = Vec::new();
    let mut snaps: Vec<Snap> = Vec::new();
    let (mut from, mut tau0) = (*start, 0.0);
    loop {
        let b = follow_branch_from(path, &from, tau0, opts)?;
        let End::Snap { tau, upper } = b.end else {
            branches.push(b);
            return Ok(FollowedPath { branches, snaps });
        };
        let critical = critical_of(path, &b);
        let last = b.steps.last().expect("a branch has its start").shape;
        let crit = critical.map_or(last, |c| c.1);
        let t_crit = critical.map_or(tau, |c| c.0);
        let degenerate = critical.is_some_and(|(_, c)| loop_at_clamp(&c));
        let landed = landing(&crit, land).or_else(|e| match e {
            LandingError::NoEscape { .. }
            | LandingError::NoMatch { .. }
            | LandingError::Descent => landing_beyond(path, &crit, t_crit, land).ok_or(e),
            _ => Err(e),
        });
        let kind = landed
            .as_ref()
            .ok()
            .and_then(|l| snap_type(&crit, &l.shape).ok())
            .map(|k| located(k, &crit));
        let next = landed.as_ref().ok().map(|l| l.shape);
        let regular = critical.is_some_and(|(tc, c)| regular_fold(path, &c, tc));
        let t_snap = critical.map_or(tau, |c| c.0).max(tau0);
        branches.push(b);
        snaps.push(Snap {
            tau,
            upper,
            critical,
            landing: landed,
            snap_type: kind,
            regular,
            degenerate,
        });
        match next {
            // on from the landing, unless the path has ended or it would not advance
            Some(shape) if t_snap < 1.0 && snaps.len() < MAX_SNAPS && t_snap > tau0 => {
                from = shape;
                tau0 = t_snap;
            }
            _ => return Ok(FollowedPath { branches, snaps }),
        }
    }
}
