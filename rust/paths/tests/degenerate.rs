//! The landings of degenerate snaps (paper Sect. 4.1, issue 13): where the snapping state
//! is a tight loop leaving a clamp (type 2 at `d >~ 0.8`: the end moment there goes to
//! zero, the lowest eigenvalue to zero quadratically), the loop slides along the strip to
//! the landing (`landing/slide.rs`). Each landing is a stable exact equilibrium of the
//! critical ends, below the critical energy, and one of the enumerated stable equilibria
//! there.

use snaprs_elastica::{energy_and_moments, equilibria, Shape};
use snaprs_paths::critical_edge::loop_at_clamp;
use snaprs_paths::{
    follow_branch, landing, FollowOptions, Landing, LandingOptions, Path, SnapType,
};
use snaprs_stability::{judge, ScanOptions};
use std::f64::consts::PI;

mod common;

/// The issue's path at `d`: from the buckled `p = 0` state, `theta_S` 0 -> -0.5 at
/// `theta_A = 0`, then `theta_A` up to `2 pi`.
fn issue_path(d: f64) -> Path {
    Path::from_as(&[(d, 0.0, 0.0), (d, 0.0, -0.5), (d, 2.0 * PI, -0.5)]).unwrap()
}

/// The landing `l` of the critical `crit` is a stable exact equilibrium of its ends, of
/// lower energy, type 2, and one of the stable equilibria enumerated there (energy, end
/// moments, `beta` and `v` to 1e-8; `theta(s)` to 1e-8 at 101 points).
fn check(crit: &Shape, l: &Landing) {
    let s = &l.shape;
    assert_eq!(s.ends, crit.ends);
    let r = s.residual();
    assert!(r[0].abs().max(r[1].abs()) < 1e-10, "{r:?}");
    assert!(judge(s, ScanOptions::default()).unwrap().stable);
    assert!(l.energy_release > 1.0, "{}", l.energy_release);
    assert!((crit.energy() - s.energy() - l.energy_release).abs() < 1e-9);
    assert_eq!(
        snaprs_paths::snap_type(crit, s).unwrap(),
        SnapType::Two,
        "the strip turns over"
    );
    assert!(l.slide > 0, "landed by the slide");
    let k = energy_and_moments(s);
    let same = equilibria(crit.ends, 2)
        .into_iter()
        .filter(|e| judge(e, ScanOptions::default()).is_ok_and(|j| j.stable))
        .find(|e| {
            let ke = energy_and_moments(e);
            (0..3).all(|i| (ke[i] - k[i]).abs() < 1e-8)
        })
        .expect("the landing among the enumerated stable equilibria");
    assert_eq!(same.family, s.family);
    assert!((same.v - s.v).abs() < 1e-8 && (same.beta - s.beta).abs() < 1e-8);
    for i in 0..=100 {
        let x = i as f64 / 100.0;
        assert!((same.theta(x).unwrap() - s.theta(x).unwrap()).abs() < 1e-8);
    }
}

#[test]
fn the_degenerate_snap_at_d_0_85_lands() {
    let path = issue_path(0.85);
    let r = common::follow_buckled(&path, 0);
    let snap = r.snaps.last().expect("a snap");
    let (_, crit) = snap.critical.expect("the critical point");
    assert!(loop_at_clamp(&crit) && snap.degenerate && crit.v > 10.0);
    let l = snap.landing.as_ref().expect("a landing");
    assert_eq!(snap.snap_type, Some(SnapType::Two));
    check(&crit, l);
    // on the m = 1 state of low energy (the loop annihilated with the clamp's
    // boundary layer); the strip is followed on from it to the path's end
    assert_eq!(l.shape.inflections(), 1);
    assert!(l.shape.energy() < 5.0);
    assert_eq!(r.branches.len(), r.snaps.len() + 1);
}

#[test]
fn a_degenerate_snap_at_d_0_92_lands() {
    let path = issue_path(0.92);
    let start = common::buckled(path.at(0.0), 0).unwrap();
    let b = follow_branch(&path, &start, FollowOptions::default()).unwrap();
    let (_, crit) = b.critical.expect("the critical point");
    assert!(loop_at_clamp(&crit), "v = {}", crit.v);
    let l = landing(&crit, LandingOptions::default()).unwrap();
    check(&crit, &l);
}
