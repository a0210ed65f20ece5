//! The events along a path besides the snap (paper Sects. 4.1 and 4.3): the pitchforks at
//! the red spots with both branches, the grey lines crossed (`m` / `p` changes) and the
//! `theta_S = pi` crossings.

use snaprs_elastica::{equilibria, Ends, Family, Shape};
use snaprs_paths::{follow_branch, Branch, End, Event, EventKind, FollowOptions, Path};
use snaprs_stability::{judge, ScanOptions};
use std::f64::consts::PI;

/// The stable state at `ends` with `m` inflection points and curvature sign `p` at `s = 0`.
fn stable(ends: Ends, m: u32, p: u8) -> Shape {
    equilibria(ends, 2)
        .into_iter()
        .filter(|s| s.inflections() == m && s.p() == Ok(p))
        .find(|s| judge(s, ScanOptions::default()).is_ok_and(|j| j.stable))
        .expect("a stable state")
}

/// The stable non-inflectional shape (a loop, m = 0) at `ends`.
fn stable_loop(ends: Ends) -> Shape {
    equilibria(ends, 2)
        .into_iter()
        .find(|s| {
            s.family == Family::NonInflectional
                && judge(s, ScanOptions::default()).is_ok_and(|j| j.stable)
        })
        .expect("the stable m = 0 shape")
}

fn moments(s: &Shape) -> (f64, f64) {
    s.end_moments().unwrap()
}

/// The stable loop (`m = 0`) followed at `d = 0.4` along `theta_A = -pi`, `theta_S` from
/// `ts0` to `ts1`.
fn loop_followed(ts0: f64, ts1: f64) -> Branch {
    let d = 0.4;
    let path = Path::from_as(&[(d, -PI, ts0), (d, -PI, ts1)]).unwrap();
    let start = stable_loop(path.at(0.0));
    follow_branch(&path, &start, FollowOptions::default()).unwrap()
}

/// The events of `kind` along `b`.
fn events_of(b: &Branch, kind: EventKind) -> Vec<&Event> {
    b.events.iter().filter(|e| e.kind == kind).collect()
}

#[test]
fn the_antisymmetric_path_bifurcates_at_the_red_spot_and_the_branches_rejoin() {
    // Fig. bifurcation1: d = 0.4, theta_S = 0, theta_A increasing from outside the type 1
    // snap curve: at c the m = 1 state (null end moments) splits into the two m = 2 shapes
    // of equal energy, which rejoin the m = 1 state at g, the mirror point
    let d = 0.4;
    let path = Path::from_as(&[(d, -2.5, 0.0), (d, 2.5, 0.0)]).unwrap();
    let start = stable(path.at(0.0), 1, 0);
    let mut taus = Vec::new();
    for branch in [0, 1] {
        let opts = FollowOptions {
            branch,
            ..FollowOptions::default()
        };
        let b = follow_branch(&path, &start, opts).unwrap();
        assert_eq!(b.end, End::Completed, "branch {branch}");
        let bif = events_of(&b, EventKind::Bifurcation);
        assert_eq!(bif.len(), 1, "{:?}", b.events);
        let e = bif[0];
        let (m0, ml) = moments(&e.before);
        assert!(m0.abs() < 1e-5 && ml.abs() < 1e-5, "c: {m0} {ml}");
        assert_eq!(e.branches.len(), 2);
        let (a, c) = (&e.branches[0], &e.branches[1]);
        assert_eq!((a.inflections(), c.inflections()), (2, 2));
        assert_ne!(a.p(), c.p());
        assert!((a.energy() - c.energy()).abs() < 1e-9 * a.energy());
        let (ma, mc) = (moments(a), moments(c));
        assert!(
            (ma.0 + mc.0).abs() < 1e-6 && (ma.0 - ma.1).abs() < 1e-6,
            "{ma:?} {mc:?}"
        );
        assert_eq!(e.after, e.branches[branch]);
        // the branch followed is the one chosen, up to g
        let mid = b
            .steps
            .iter()
            .find(|s| s.tau > 0.45 && s.tau < 0.55)
            .unwrap();
        assert_eq!(mid.shape.p(), e.after.p());
        assert!(mid.stable);
        // at g the m = 2 branch passes back into the m = 1 state
        let g = b
            .events
            .iter()
            .find(|x| x.tau > 0.5 && matches!(x.kind, EventKind::MChange | EventKind::PChange))
            .unwrap_or_else(|| panic!("no change at g: {:?}", b.events));
        assert_eq!((g.before.inflections(), g.after.inflections()), (2, 1));
        // the path is symmetric about theta_A = 0: so are c and g
        let (ac, ag) = (e.before.ends.theta_a(), g.before.ends.theta_a());
        assert!((ac + ag).abs() < 1e-6, "c {ac}, g {ag}");
        taus.push(e.tau);
    }
    assert_eq!(taus[0], taus[1]);
}

#[test]
fn the_symmetric_loop_breaks_symmetry_at_the_red_spot_of_type_2() {
    // Fig. bifurcation2: d = 0.4, theta_A = -pi, theta_S decreasing: the symmetric state
    // (M_0 = M_l) loses stability at a pitchfork into two mirror images (Conf. b: the
    // moments swap)
    let b = loop_followed(3.0, 1.0);
    assert_eq!(b.end, End::Completed);
    let bif = events_of(&b, EventKind::Bifurcation);
    assert_eq!(bif.len(), 1, "{:?}", b.events);
    let e = bif[0];
    let (m0, ml) = moments(&e.before);
    assert!(
        (m0 - ml).abs() < 1e-6 * m0.abs() && m0.abs() > 1.0,
        "{m0} {ml}"
    );
    assert_eq!(e.branches.len(), 2);
    let (a, c) = (moments(&e.branches[0]), moments(&e.branches[1]));
    assert!(
        (a.0 - c.1).abs() < 1e-6 && (a.1 - c.0).abs() < 1e-6,
        "{a:?} {c:?}"
    );
    assert!((a.0 - a.1).abs() > 1e-3);
    let es = (e.branches[0].energy(), e.branches[1].energy());
    assert!((es.0 - es.1).abs() < 1e-9 * es.0);
    // every step after it is stable and on the chosen side
    for s in b.steps.iter().filter(|s| s.tau > e.beyond) {
        assert!(s.stable, "tau {}", s.tau);
        let (m0, ml) = moments(&s.shape);
        assert!(m0 < ml, "tau {}: {m0} {ml}", s.tau);
    }
}

#[test]
fn grey_lines_crossed_are_located_where_an_end_moment_vanishes() {
    // the same path: the m = 2 branch passes into m = 1 as the curvature at s = l vanishes
    let b = loop_followed(3.0, 1.0);
    let changes: Vec<_> = b
        .events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::MChange | EventKind::PChange))
        .collect();
    assert!(!changes.is_empty());
    for e in changes {
        assert!(e.beyond - e.tau <= 1e-10, "{} {}", e.tau, e.beyond);
        assert_ne!(e.before.inflections(), e.after.inflections());
        // the states either side are 1e-10 in tau from the line, where an end moment
        // changes sign (it grows like the square root of the distance from the line where
        // both ends cross at once)
        for s in [&e.before, &e.after] {
            let (m0, ml) = moments(s);
            assert!(m0.abs().min(ml.abs()) < 1e-3, "tau {}: {m0} {ml}", e.tau);
        }
        if e.before.inflections().abs_diff(e.after.inflections()) == 1 {
            let (b0, bl) = moments(&e.before);
            let (a0, al) = moments(&e.after);
            let crossed = [(b0, a0), (bl, al)].into_iter().any(|(x, y)| {
                (x * y <= 0.0 || x.abs().max(y.abs()) < 1e-12) && x.abs().max(y.abs()) < 1e-6
            });
            assert!(crossed, "tau {}: {b0} {bl} -> {a0} {al}", e.tau);
        }
        // p kept or flipped between the steps either side of the line (where one end
        // crosses: where both do, m +- 2, the curvatures at the ends start from zero and
        // their signs settle further on)
        if e.before.inflections().abs_diff(e.after.inflections()) != 1 {
            continue;
        }
        let below = b.steps.iter().rev().find(|s| s.tau < e.tau).unwrap();
        let above = b.steps.iter().find(|s| s.tau > e.tau).unwrap();
        let same_p = below.shape.p() == above.shape.p();
        assert_eq!(e.kind == EventKind::MChange, same_p, "tau {}", e.tau);
    }
}

#[test]
fn theta_s_crossing_pi_is_an_event_at_the_exact_tau() {
    // d = 0.4, theta_A = -pi, theta_S from 3 to 3.3: the stable m = 0 loop goes smoothly
    // through theta_S = pi
    let b = loop_followed(3.0, 3.3);
    assert_eq!(b.end, End::Completed);
    let shifts = events_of(&b, EventKind::Shift);
    assert_eq!(shifts.len(), 1, "{:?}", b.events);
    let want = (PI - 3.0) / 0.3;
    assert!((shifts[0].tau - want).abs() < 1e-14);
    assert!((shifts[0].before.ends.theta_s() - PI).abs() < 1e-14);
    let r = shifts[0].before.residual();
    assert!(r[0].abs().max(r[1].abs()) < 1e-10);
}
