//! Whole paths through their snaps: the landing followed on, and the hysteresis of a path
//! reversed (paper Sect. 4.1).

use snaprs_elastica::{Ends, Shape};
use snaprs_paths::{
    follow, snap_type, End, FollowOptions, FollowedPath, LandingOptions, Path, SnapType,
};
use snaprs_stability::{judge, ScanOptions};

mod common;

fn buckled(ends: Ends, p: u8) -> Shape {
    common::buckled(ends, p).expect("a stable buckled shape")
}

/// `start` followed along `path` through its snaps, with the default options.
fn followed(path: &Path, start: &Shape) -> FollowedPath {
    follow(
        path,
        start,
        FollowOptions::default(),
        LandingOptions::default(),
    )
    .unwrap()
}

#[test]
fn a_snap_lands_and_the_strip_is_followed_on_and_back_without_snapping() {
    // d = 0.5, theta_A = 0.1, theta_S from 0 to 1.5: the p = 0 shape snaps at the type 1
    // curve (theta_S* = 1.2903467) onto the p = 1 shape, which is followed to the end
    let (d, ta) = (0.5, 0.1);
    let path = Path::from_as(&[(d, ta, 0.0), (d, ta, 1.5)]).unwrap();
    let start = buckled(path.at(0.0), 0);
    let r = followed(&path, &start);
    assert_eq!(r.snaps.len(), 1);
    assert_eq!(r.branches.len(), 2);
    let snap = &r.snaps[0];
    let (tc, crit) = snap.critical.expect("the critical point");
    assert!((crit.ends.theta_s() - 1.2903467).abs() < 1e-6);
    let l = snap.landing.as_ref().expect("a landing");
    assert_eq!(snap.snap_type, Some(SnapType::One));
    assert!(snap.regular, "a fold");
    assert_eq!((l.shape.inflections(), l.shape.p()), (2, Ok(1)));
    assert!(l.energy_release > 1.0);
    assert!((l.shape.energy() + l.energy_release - crit.energy()).abs() < 1e-9);
    let on = &r.branches[1];
    assert_eq!(on.end, End::Completed);
    assert_eq!(on.steps[0].tau, tc);
    assert!(on.steps.iter().all(|s| s.stable && s.shape.p() == Ok(1)));
    // reversed from where it ended: the p = 1 shape stays stable back to theta_S = 0 (no
    // snap where the forward path snapped: hysteresis), and ends as the other buckled shape
    let back = Path::from_as(&[(d, ta, 1.5), (d, ta, 0.0)]).unwrap();
    let end_state = on.steps.last().unwrap().shape;
    let rb = followed(&back, &end_state);
    assert!(rb.snaps.is_empty(), "{:?}", rb.snaps.len());
    let last = rb.branches[0].steps.last().unwrap();
    assert_eq!(last.tau, 1.0);
    assert_eq!(last.shape.p(), Ok(1));
    assert_ne!(last.shape.p(), start.p());
}

#[test]
fn the_symmetric_snap_lands_on_the_other_buckled_shape_from_either_side() {
    // theta_A = 0: the symmetric bifurcation; both push directions land, on shapes of the
    // same energy (mirror images)
    let d = 0.5;
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 0.0, 1.6)]).unwrap();
    let start = buckled(path.at(0.0), 0);
    let mut energies = Vec::new();
    for direction in [1, -1] {
        let land = LandingOptions {
            direction,
            ..LandingOptions::default()
        };
        let r = follow(&path, &start, FollowOptions::default(), land).unwrap();
        assert_eq!(r.snaps.len(), 1);
        let s = &r.snaps[0];
        assert!(!s.regular, "the symmetric bifurcation");
        let (_, crit) = s.critical.unwrap();
        assert!((crit.ends.theta_s() - 1.4774570739).abs() < 1e-7);
        let l = s.landing.as_ref().unwrap();
        assert_eq!(snap_type(&crit, &l.shape).unwrap(), SnapType::One);
        energies.push(l.shape.energy());
        assert_eq!(r.branches.last().unwrap().end, End::Completed);
    }
    assert!((energies[0] - energies[1]).abs() < 1e-9 * energies[0]);
}

#[test]
fn a_type_2_snap_lands_where_the_descent_falls_back_at_the_critical_ends() {
    // d = 0.6, the ray from the origin towards theta_A = 6 cos(-2.62), theta_S = 6 sin(-2.62)
    // (p = 0): after a type 1 snap the strip snaps again, at a tight loop (m = 1) whose
    // discrete fold lies beyond the exact one; the descent escapes by a generalised force
    // along the mode at the critical ends (the landing's forced escape), or a step further
    // along the path with its landing continued back to the critical ends
    let (d, ang) = (0.6f64, -2.62f64);
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 6.0 * ang.cos(), 6.0 * ang.sin())]).unwrap();
    let start = buckled(path.at(0.0), 0);
    let r = followed(&path, &start);
    let last = r.snaps.last().unwrap();
    let (tc, crit) = last.critical.unwrap();
    let l = last.landing.as_ref().expect("a landing");
    assert_eq!(crit.inflections(), 1);
    assert!(l.beyond > 0.0 || l.force > 0.0);
    assert_eq!(l.shape.ends, path.at(tc));
    assert_eq!(last.snap_type, Some(SnapType::Two));
    assert!(judge(&l.shape, ScanOptions::default()).unwrap().stable);
    let r0 = l.shape.residual();
    assert!(r0[0].abs().max(r0[1].abs()) < 1e-10);
    assert!(l.energy_release > 1.0);
    assert!((crit.energy() - l.shape.energy() - l.energy_release).abs() < 1e-9);
}

#[test]
fn a_loop_leaving_a_clamp_snaps_on_the_window_edge() {
    // d = 0.85, from the buckled p = 0 state: theta_S 0 -> -0.5 at theta_A = 0, then
    // theta_A up: the type 2 snap is a tight loop leaving the clamp at s = 0 (end moment
    // -> 0, v ~ 16), located by the condition (the largest tau of the branch
    // parametrised by its end amplitude), not by the verdict's threshold (which turned
    // "unstable" ~7e-5 rad earlier)
    let d = 0.85;
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 0.0, -0.5), (d, 6.5, -0.5)]).unwrap();
    let start = buckled(path.at(0.0), 0);
    let b = snaprs_paths::follow_branch(&path, &start, FollowOptions::default()).unwrap();
    let End::Snap { tau, upper } = b.end else {
        panic!("a snap: {:?}", b.end)
    };
    let (tc, crit) = b.critical.expect("the critical point");
    assert!(crit.v > 10.0, "a tight loop: v = {}", crit.v);
    let (m0, ml) = crit.end_moments().unwrap();
    assert!(
        m0.abs() < 1e-4 && ml.abs() > 10.0,
        "null end moment: {m0} {ml}"
    );
    let r = crit.residual();
    assert!(r[0].abs().max(r[1].abs()) < 1e-9, "{r:?}");
    // the bisection's last step is the branch continued up to the critical point
    assert!(
        tc - tau <= 1e-9 && tau < tc && upper >= tc,
        "{tau} {upper} {tc}"
    );
    let last = b.steps.last().unwrap();
    assert_eq!(last.tau, tau);
    assert_eq!(last.shape.family, crit.family);
    // a fold: the branch goes on up to tc and not beyond
    let at = |from: &Shape, t: f64| snaprs_elastica::continued(from, path.at(t), 2);
    let near = at(&last.shape, tc - 1e-12).expect("the branch up to the fold");
    assert!((near.v - crit.v).abs() < 1e-2, "{} {}", near.v, crit.v);
    assert!(at(&near, tc + 1e-9).is_none_or(|s| (s.v - crit.v).abs() > 0.1));
    let e = path.at(tc);
    assert!((e.theta_s() + 0.5).abs() < 1e-12);
    assert!((e.theta_a() - 5.76133476).abs() < 1e-7, "{}", e.theta_a());
}
