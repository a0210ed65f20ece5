//! Type 2 snap curves at large `d` (paper Sect. 4.1; issue 13 Sect. 1), where the snapping
//! states are tight loops leaving a clamp: the fold of such a loop is sought as the largest
//! load parameter along the corrector's path in the loop's end amplitude
//! (`edge_critical_point`), so the trace must cross the curve from its stable side, and the
//! fold must be found on either side of the starting amplitude. Heavy (release):
//! `cargo test --release -p snaprs-paths --test type2_large_d -- --ignored`.

use snaprs_paths::{
    buckled_start, critical_point, follow_branch, snap_curves, CurveOptions, CurveType, End,
    FollowOptions, Path,
};
use snaprs_stability::ScanOptions;
use std::f64::consts::PI;

#[test]
#[ignore]
fn type_2_at_d_0_85_is_traced_from_the_axis_to_theta_a_pi_through_exact_folds() {
    let d = 0.85;
    let c = snap_curves(
        d,
        CurveOptions {
            type1: false,
            only_p: Some(0),
            only_side: Some(1.0),
            threads: 1,
            ..CurveOptions::default()
        },
    )
    .unwrap();
    let two: Vec<_> = c
        .curves
        .iter()
        .filter(|k| k.kind == CurveType::Two)
        .collect();
    assert_eq!(two.len(), 1);
    let pts = &two[0].points;
    // from theta_S = 0 next to theta_A = 2 pi (before the fixes: from the seed at
    // theta_S = -0.57 only, the corrector failing at once towards the axis) ...
    let first = pts.first().unwrap();
    assert_eq!(first.theta_s, 0.0);
    assert!((first.theta_a - 2.0 * PI).abs() < 2e-3, "{}", first.theta_a);
    // ... to within 1e-3 of (pi, -pi) (before: lost at theta_A = 4.25, where the golden
    // section of the edge fold converged to its start)
    let last = pts.last().unwrap();
    assert!(
        (last.theta_a - PI).hypot(last.theta_s + PI) < 1e-3,
        "{last:?}"
    );
    // every state an equilibrium; the arc has no gap
    for w in pts.windows(2) {
        let r = w[1].shape.residual();
        assert!(r[0].abs().max(r[1].abs()) < 1e-9, "{r:?}");
        let gap = (w[1].theta_a - w[0].theta_a).hypot(w[1].theta_s - w[0].theta_s);
        assert!(gap < 0.1, "gap {gap} at {:?}", w[0]);
    }
    // the traced state is the fold: the ray through a point, followed from the buckled
    // start, snaps there, and the critical state solved afresh from its last stable step
    // lies within 1e-8 of the traced point
    let start = buckled_start(d, 0, ScanOptions::default()).unwrap();
    for q in [pts[pts.len() / 3], pts[2 * pts.len() / 3]] {
        let path =
            Path::from_as(&[(d, 0.0, 0.0), (d, 1.05 * q.theta_a, 1.05 * q.theta_s)]).unwrap();
        let b = follow_branch(&path, &start, FollowOptions::default()).unwrap();
        let End::Snap { .. } = b.end else {
            panic!("{:?}", b.end);
        };
        let s = b.steps.last().unwrap();
        let (tc, sh) = critical_point(&path, &s.shape, s.tau).unwrap();
        let e = path.at(tc);
        // the traced point is a vertex: its own ray through the origin
        let off =
            (e.theta_a() * q.theta_s - e.theta_s() * q.theta_a).abs() / q.theta_a.hypot(q.theta_s);
        assert!(off < 1e-12, "{off}");
        let dist = (e.theta_a() - q.theta_a).hypot(e.theta_s() - q.theta_s);
        assert!(dist < 1e-8, "fresh fold {dist} from the traced point {q:?}");
        let r = sh.residual();
        assert!(r[0].abs().max(r[1].abs()) < 1e-9);
    }
}
