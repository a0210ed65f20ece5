//! Type 2 snap curves at large `d` (paper Sect. 4.1; issue 13 Sect. 1), where the snapping
//! states are tight loops leaving a clamp: the fold of such a loop is sought as the largest
//! load parameter along the corrector's path in the loop's end amplitude
//! (`edge_critical_point`), so the trace must cross the curve from its stable side, and the
//! fold must be found on either side of the starting amplitude. Heavy (release):
//! `cargo test --release -p snaprs-paths --test type2_large_d -- --ignored`.

use snaprs_elastica::{continued, Ends};
use snaprs_paths::{
    buckled_start, critical_point, follow_branch, snap_curves, CurveOptions, CurveType, End,
    FollowOptions, Path,
};
use snaprs_stability::{judge, ScanOptions};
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
    // ... where it ends at its red spot: the symmetric critical state on |theta_A| = pi
    // (mirror b with the shift: equal end moments), next to the half period with null end
    // curvatures (|theta_S| = 2 arcsin eta, 1 - 2E/K = d: 3.1415797 at d = 0.85)
    let reds: Vec<_> = c.red.iter().filter(|s| s.kind == CurveType::Two).collect();
    assert_eq!(reds.len(), 1);
    let red = reds[0].point;
    assert_eq!(red.theta_a, PI);
    assert_eq!((red.theta_a, red.theta_s), (last.theta_a, last.theta_s));
    let (m0, ml) = red.shape.end_moments().unwrap();
    assert!((m0 - ml).abs() < 1e-6 * m0.abs().max(1.0), "{m0} {ml}");
    assert!((red.theta_s + 3.141_579_7).abs() < 2e-6, "{}", red.theta_s);
    // inside the curve (a step 1e-3 or 1e-2 along the normal on the origin's side) the
    // state continued from the traced critical one is stable (the traced points, not the
    // stops nor the last point next to the axis, which the trace takes unjudged)
    for i in (1..pts.len() - 1).step_by(pts.len() / 6) {
        let (q, a, b) = (pts[i], pts[i - 1], pts[i + 1]);
        if q.theta_s.abs() < 1e-2 {
            continue;
        }
        let t = [b.theta_a - a.theta_a, b.theta_s - a.theta_s];
        let nt = t[0].hypot(t[1]);
        let mut n = [-t[1] / nt, t[0] / nt];
        if n[0] * q.theta_a + n[1] * q.theta_s > 0.0 {
            n = [-n[0], -n[1]];
        }
        let stable = [1e-3, 1e-2].into_iter().any(|eps| {
            let ends = Ends::from_as(d, q.theta_a + eps * n[0], q.theta_s + eps * n[1]).unwrap();
            continued(&q.shape, ends, 2)
                .is_some_and(|sh| judge(&sh, ScanOptions::default()).is_ok_and(|j| j.stable))
        });
        assert!(stable, "{q:?}");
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
