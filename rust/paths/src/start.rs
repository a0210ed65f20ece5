//! The start of the paper's loading paths (Sect. 4.1): a buckled strip at
//! `theta_A = theta_S = 0`, and, where a path starts elsewhere, the lead-in that brings it
//! there (a straight leg in `(theta_0, theta_l)` at the path's first `d`, which must not
//! snap).

use crate::follow::{follow, End, FollowError, FollowOptions, FollowedPath};
use crate::landing::LandingOptions;
use crate::path::Path;
use snaprs_elastica::{equilibria, Ends, Family, Shape};
use snaprs_stability::{judge, ScanOptions};
use std::fmt;

/// The buckled stable start (`m = 2`, curvature sign `p` at `s = 0`) at
/// `theta_A = theta_S = 0` (paper Sect. 4.1), judged stable with `scan`; None where there
/// is none (`d` outside `(0, 1)`).
pub fn buckled_start(d: f64, p: u8, scan: ScanOptions) -> Option<Shape> {
    let ends = Ends::from_as(d, 0.0, 0.0).ok()?;
    equilibria(ends, 2)
        .into_iter()
        .filter(|s| s.family == Family::Inflectional { m: 2, p })
        .find(|s| judge(s, scan).is_ok_and(|j| j.stable))
}

/// End rotations within this of zero count as the buckled start's own (no lead-in).
pub const AT_ORIGIN: f64 = 1e-12;

/// The lead-in of `path`: the straight leg from `theta_0 = theta_l = 0` to the path's first
/// end conditions, at its first `d`; None where the path starts there (within
/// [`AT_ORIGIN`]).
pub fn lead_in_path(path: &Path) -> Option<Path> {
    let e = path.at(0.0);
    if e.theta_0.abs() <= AT_ORIGIN && e.theta_l.abs() <= AT_ORIGIN {
        return None;
    }
    // the path's first ends are a checked vertex, so the leg's are valid too
    Some(Path::new(&[(e.d, 0.0, 0.0), (e.d, e.theta_0, e.theta_l)]).expect("valid ends"))
}

/// A path's buckled start: the state at the path's first end conditions, and the lead-in
/// that brought it there (None where the path starts at the origin).
#[derive(Debug, Clone, PartialEq)]
pub struct BuckledStart {
    pub shape: Shape,
    /// the lead-in followed (a [`follow()`] along [`lead_in_path`], without snaps) and its leg
    pub lead_in: Option<(Path, FollowedPath)>,
}

/// Why a path could not start from the buckled shape.
#[derive(Debug, Clone, PartialEq)]
pub enum StartError {
    /// No stable buckled shape of this `p` at `d`.
    NoBuckled { d: f64, p: u8 },
    /// The lead-in snaps, or is lost, on the way: at `at` (the first snap, else the last
    /// event, else the last state), bringing the buckled shape to `to`.
    Snaps { at: Ends, to: Ends },
    /// The lead-in could not be followed.
    Follow(FollowError),
}

impl fmt::Display for StartError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StartError::NoBuckled { d, p } => {
                write!(f, "no stable buckled shape with p = {p} at d = {d}")
            }
            StartError::Snaps { at, to } => write!(
                f,
                "the buckled shape brought from theta_0 = theta_l = 0 to the path's start ({}, {}) \
                 snaps on the way, at theta_A = {}, theta_S = {}",
                to.theta_0,
                to.theta_l,
                at.theta_a(),
                at.theta_s()
            ),
            StartError::Follow(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for StartError {}

/// The buckled shape of curvature sign `p` (judged with `opts.scan`) at the path's first
/// `d`, brought to the path's start along [`lead_in_path`] where that is not the origin;
/// the lead-in is followed like the path ([`follow()`] with `opts`, `land`) and must complete
/// without a snap.
pub fn buckled_at_start(
    path: &Path,
    p: u8,
    opts: FollowOptions,
    land: LandingOptions,
) -> Result<BuckledStart, StartError> {
    let to = path.at(0.0);
    let shape = buckled_start(to.d, p, opts.scan).ok_or(StartError::NoBuckled { d: to.d, p })?;
    let Some(leg) = lead_in_path(path) else {
        return Ok(BuckledStart {
            shape,
            lead_in: None,
        });
    };
    let r = follow(&leg, &shape, opts, land).map_err(StartError::Follow)?;
    let last = r.branches.last().expect("a followed path has a branch");
    if !r.snaps.is_empty() || last.end != End::Completed {
        let tau = match (r.snaps.first(), last.events.last()) {
            (Some(s), _) => s.tau,
            (None, Some(e)) => e.tau,
            (None, None) => last.steps.last().expect("a branch has its start").tau,
        };
        return Err(StartError::Snaps {
            at: leg.at(tau),
            to,
        });
    }
    let shape = last.steps.last().expect("a branch has its start").shape;
    Ok(BuckledStart {
        shape,
        lead_in: Some((leg, r)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts() -> (FollowOptions, LandingOptions) {
        (FollowOptions::default(), LandingOptions::default())
    }

    #[test]
    fn a_path_at_the_origin_has_no_lead_in() {
        let path = Path::from_as(&[(0.5, 0.0, 0.0), (0.5, 0.1, 0.0)]).unwrap();
        assert!(lead_in_path(&path).is_none());
        let (o, l) = opts();
        let s = buckled_at_start(&path, 0, o, l).unwrap();
        assert!(s.lead_in.is_none());
        assert_eq!(Some(s.shape), buckled_start(0.5, 0, o.scan));
        assert_eq!(s.shape.family, Family::Inflectional { m: 2, p: 0 });
    }

    #[test]
    fn the_buckled_shape_is_brought_to_the_path_start() {
        let path = Path::from_as(&[(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]).unwrap();
        let leg = lead_in_path(&path).unwrap();
        assert_eq!(leg.at(1.0), path.at(0.0));
        assert_eq!((leg.at(0.0).theta_0, leg.at(0.0).theta_l), (0.0, 0.0));
        let (o, l) = opts();
        let s = buckled_at_start(&path, 0, o, l).unwrap();
        let (lp, r) = s.lead_in.unwrap();
        assert_eq!(lp, leg);
        assert!(r.snaps.is_empty() && r.branches.len() == 1);
        let last = r.branches[0].steps.last().unwrap();
        assert_eq!((last.tau, last.shape), (1.0, s.shape));
        assert!((s.shape.ends.theta_a() - 0.1).abs() < 1e-15);
    }

    #[test]
    fn a_lead_in_that_snaps_is_refused() {
        // brought to theta_A = 0.1, theta_S = 1.5 along the straight leg the p = 0 shape
        // snaps first, at theta_S ~ 1.31
        let path = Path::from_as(&[(0.5, 0.1, 1.5), (0.5, 0.1, 2.0)]).unwrap();
        let (o, l) = opts();
        let Err(StartError::Snaps { at, to }) = buckled_at_start(&path, 0, o, l) else {
            panic!("the lead-in snaps");
        };
        assert_eq!(to, path.at(0.0));
        assert!((at.theta_s() - 1.31).abs() < 1e-2, "{}", at.theta_s());
        assert!((15.0 * at.theta_a() - at.theta_s()).abs() < 1e-12);
        assert!(matches!(
            buckled_at_start(&path, 2, o, l),
            Err(StartError::NoBuckled { p: 2, .. })
        ));
    }
}
