//! A whole loading path, through its snaps (paper Sect. 4.1): the strip is followed
//! ([`follow_from`]) while stable; at a snap it lands ([`landing`]: energy descent from the
//! critical shape, polished to the exact stable equilibrium) and is followed on from the
//! landing, at the same `tau`, to the end of the path.

use crate::critical::critical_of;
use crate::follow::{follow_from, regular_fold, Branch, End, FollowError, FollowOptions};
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
}

/// The branches followed (one more than the snaps landed) and the snaps.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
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
        let t_crit = critical.map_or(tau, |c| c.0);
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
