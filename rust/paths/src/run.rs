//! A whole loading path, through its snaps (paper Sect. 4.1): the strip is followed
//! ([`follow_from`]) while stable; at a snap it lands ([`landing`]: energy descent from the
//! critical shape, polished to the exact stable equilibrium) and is followed on from the
//! landing, at the same `tau`, to the end of the path.

use crate::critical::critical_of;
use crate::follow::{follow_from, regular_fold, Branch, End, FollowError, FollowOptions};
use crate::landing::{landing, snap_type, Landing, LandingError, LandingOptions, SnapType};
use crate::path::Path;
use snaprs_elastica::Shape;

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
    /// from the critical shape and the landing
    pub snap_type: Option<SnapType>,
    /// the critical point is a regular fold of the path ([`regular_fold`]); false at a
    /// bifurcation (the unstable-symmetric one at `theta_A = 0`, a yellow spot when the
    /// path crosses the snap curve there)
    pub regular: bool,
}

/// The branches followed (one more than the snaps landed) and the snaps.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    pub branches: Vec<Branch>,
    pub snaps: Vec<Snap>,
}

/// Most snaps followed through on one path.
pub const MAX_SNAPS: usize = 32;

/// Follows `start` along `path` from `tau = 0` through every snap (at most [`MAX_SNAPS`]):
/// after a snap the landing is followed on from the snap's `tau`. Stops at the path's end,
/// where an unstable start is lost, or where a snap has no landing.
pub fn run(
    path: &Path,
    start: &Shape,
    opts: FollowOptions,
    land: LandingOptions,
) -> Result<Run, FollowError> {
    let mut branches = Vec::new();
    let mut snaps: Vec<Snap> = Vec::new();
    let (mut from, mut tau0) = (*start, 0.0);
    loop {
        let b = follow_from(path, &from, tau0, opts)?;
        let End::Snap { tau, upper } = b.end else {
            branches.push(b);
            return Ok(Run { branches, snaps });
        };
        let critical = critical_of(path, &b);
        let last = b.steps.last().expect("a branch has its start").shape;
        let crit = critical.map_or(last, |c| c.1);
        let landed = landing(&crit, land);
        let kind = landed
            .as_ref()
            .ok()
            .and_then(|l| snap_type(&crit, &l.shape).ok());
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
        });
        match next {
            // on from the landing, unless the path has ended or it would not advance
            Some(shape) if t_snap < 1.0 && snaps.len() < MAX_SNAPS && t_snap > tau0 => {
                from = shape;
                tau0 = t_snap;
            }
            _ => return Ok(Run { branches, snaps }),
        }
    }
}
