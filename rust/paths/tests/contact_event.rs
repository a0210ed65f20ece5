//! The first self-contact along a followed path (paper Sect. 3.4, Fig. `fig_selfcomp`): at
//! `theta_A = 0`, `d = 0.2`, `theta_S` increasing from the buckled start, the strip touches
//! itself before it snaps; the event sits where `Shape::self_contact` switches, to `tol`.

use snaprs_paths::{buckled_start, follow_branch, EventKind, FollowOptions, Path};
use snaprs_stability::ScanOptions;

#[test]
fn the_self_contact_event_lies_where_the_contact_switches() {
    let d = 0.2;
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 0.0, 1.0)]).unwrap();
    let start = buckled_start(d, 0, ScanOptions::default()).expect("the buckled start");
    assert!(!start.self_contact(0.0).unwrap().touching);
    let opts = FollowOptions::default();
    let b = follow_branch(&path, &start, opts).unwrap();
    let evs: Vec<_> = b
        .events
        .iter()
        .filter(|e| e.kind == EventKind::SelfContact)
        .collect();
    assert_eq!(evs.len(), 1, "{:?}", b.events);
    let e = evs[0];
    let (before, after) = (
        e.before.self_contact(0.0).unwrap(),
        e.after.self_contact(0.0).unwrap(),
    );
    assert!(!before.touching && after.touching);
    assert!(after.distance < 1e-10 && before.distance < 1e-8);
    // bracketed to tol in tau: before at tau - tol/2 or later, after at beyond
    let t_before = e.before.ends.theta_s();
    let t_after = e.after.ends.theta_s();
    assert!(t_after > t_before && t_after - t_before <= 2.0 * opts.tol);
    assert!((e.beyond - e.tau).abs() <= opts.tol);
    // the contact pair: near the middle of each half, symmetric about s = 1/2
    assert!((after.s1 + after.s2 - 1.0).abs() < 1e-6, "{after:?}");
    // no contact event where the strip stays clear of itself (d = 0.3)
    let path = Path::from_as(&[(0.3, 0.0, 0.0), (0.3, 0.0, 1.5)]).unwrap();
    let start = buckled_start(0.3, 0, ScanOptions::default()).unwrap();
    let b = follow_branch(&path, &start, opts).unwrap();
    assert!(b.events.iter().all(|e| e.kind != EventKind::SelfContact));
}
