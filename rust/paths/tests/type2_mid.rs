//! The type 2 snap curves at small and middle `d` (paper Sect. 4.1, 4.3; issue 13 Sect. 1):
//! where the critical state crosses a grey line (an end of null curvature) the curve is
//! traced through it ([`grey_critical_point`]), so each curve of the octant `p = 0`,
//! `theta_A > 0` is one arc from `theta_S = 0` to its red spot on `theta_A = pi`, along
//! which `theta_S` and `theta_A` decrease together (the section's parametrisation), and
//! the sections of the type 2 surface solve at every node. Regressions of `d = 0.3` (a
//! hook next to `theta_A = -pi`), `0.32` (the trace stopped at its seed), `0.33` (a stray
//! point), `0.46`, `0.54` (an unsolved node), `0.58`, `0.6` (no red spot).

use snaprs_paths::surface::{param, section, SurfaceOptions};
use snaprs_paths::{
    buckled_start, follow_branch, grey_critical_point, snap_curves, CurveOptions, CurvePoint,
    CurveType, End, FollowOptions, Path, SnapCurves,
};
use std::f64::consts::PI;

/// The type 2 curve of `p` on the side `side` alone (one arc of `snap_curves`).
fn type2(d: f64, p: u8, side: f64) -> SnapCurves {
    snap_curves(
        d,
        CurveOptions {
            threads: 1,
            type1: false,
            only_p: Some(p),
            only_side: Some(side),
            ..CurveOptions::default()
        },
    )
    .unwrap()
}

fn the_curve(c: &SnapCurves) -> &[CurvePoint] {
    let cs: Vec<_> = c
        .curves
        .iter()
        .filter(|k| k.kind == CurveType::Two)
        .collect();
    assert_eq!(cs.len(), 1, "d = {}", c.d);
    &cs[0].points
}

/// One arc from `theta_S = 0` to the red spot on `|theta_A| = pi`, `|theta_A|` and
/// `|theta_S|` monotonic along it (in opposite senses), no gap wider than `gap`, every
/// point an equilibrium.
fn check_one_arc(c: &SnapCurves, gap: f64) {
    let d = c.d;
    let pts = the_curve(c);
    let red: Vec<_> = c.red.iter().filter(|s| s.kind == CurveType::Two).collect();
    assert_eq!(red.len(), 1, "d = {d}: a red spot");
    let r = &red[0].point;
    assert!(
        (r.theta_a.abs() - PI).abs() < 1e-12,
        "d = {d}: {}",
        r.theta_a
    );
    // the symmetric state (mirror b with the shift): equal end moments
    let (m0, ml) = r.shape.end_moments().unwrap();
    assert!(
        (m0 - ml).abs() < 1e-4 * (1.0 + m0.abs()),
        "d = {d}: {m0} {ml}"
    );
    // ordered from theta_S = 0 to the red spot
    let mut pts = pts.to_vec();
    if pts[0].theta_s.abs() > pts[pts.len() - 1].theta_s.abs() {
        pts.reverse();
    }
    assert_eq!(pts[0].theta_s, 0.0, "d = {d}: starts on theta_S = 0");
    let last = pts[pts.len() - 1];
    assert!((last.theta_a - r.theta_a).abs() < 1e-12 && (last.theta_s - r.theta_s).abs() < 1e-12);
    for w in pts.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        assert!(
            b.theta_s.abs() >= a.theta_s.abs() - 1e-12
                && b.theta_a.abs() <= a.theta_a.abs() + 1e-12,
            "d = {d}: not monotonic at ({}, {}) -> ({}, {})",
            a.theta_a,
            a.theta_s,
            b.theta_a,
            b.theta_s
        );
        let step = (b.theta_a - a.theta_a).hypot(b.theta_s - a.theta_s);
        assert!(
            step < gap,
            "d = {d}: a gap of {step} at ({}, {})",
            a.theta_a,
            a.theta_s
        );
    }
    for q in &pts {
        let res = q.shape.residual();
        assert!(res[0].abs().max(res[1].abs()) < 1e-9, "d = {d}");
        assert!(q.theta_a.abs() >= PI - 1e-12 && q.theta_a.abs() < 2.0 * PI);
    }
}

#[test]
fn the_curves_at_d_0_32_and_0_33_run_from_the_yellow_spot_to_the_red_one() {
    // d = 0.32: the trace stopped at its seed next to theta_S = -0.48 (the critical state
    // there runs along a grey line, M_0 ~ 0); d = 0.33: the joined curve carried a stray
    // point at (5.17, -0.52), the seed of an arc that could not leave it
    for d in [0.32, 0.33] {
        let c = type2(d, 0, 1.0);
        check_one_arc(&c, 0.08);
        // below the yellow-spot threshold (0.36994): the curve ends at one on theta_S = 0
        let y: Vec<_> = c
            .yellow
            .iter()
            .filter(|s| s.kind == CurveType::Two)
            .collect();
        assert_eq!(y.len(), 1, "d = {d}");
        assert_eq!(y[0].point.theta_s, 0.0);
    }
}

#[test]
fn the_curve_at_d_0_3_next_to_minus_pi_has_no_hook() {
    // the p = 0 curve on the side theta_A < 0 (Fig. domains_collection, d = 0.3)
    check_one_arc(&type2(0.3, 0, -1.0), 0.08);
}

#[test]
fn the_curves_at_d_0_58_and_0_6_reach_their_red_spots() {
    // the trace crept where the critical state's end moment at s = 0 vanished (a grey
    // line) next to theta_A = pi, and the red spot was missing
    for d in [0.58, 0.6] {
        check_one_arc(&type2(d, 0, 1.0), 0.08);
    }
}

#[test]
fn the_sections_at_d_0_46_and_0_54_solve_every_node() {
    // the node on the line of constant theta_S next to the grey-line crossing (z = 0.5,
    // 0.69) was not solved
    for d in [0.46, 0.54] {
        let s = section(
            d,
            CurveType::Two,
            &SurfaceOptions {
                tol: 1e-4,
                landing: false,
                ..SurfaceOptions::default()
            },
        )
        .unwrap_or_else(|e| panic!("d = {d}: {e}"));
        assert!(s.error < 1e-4, "d = {d}: {}", s.error);
        for q in &s.points {
            assert!(q.residual < 1e-9, "d = {d}");
            // on its line of constant theta_S
            assert!((q.theta_s + param::x_of(CurveType::Two, q.z, s.x_max)).abs() < 1e-12);
        }
    }
}

#[test]
fn the_fold_across_a_grey_line_is_where_the_followed_branch_snaps() {
    // d = 0.46: the ray through (4.24, -1.40) crosses the grey line (m = 1, p = 1 ->
    // m = 2, p = 0) and snaps 2e-5 in theta_A later; the solve across the edge from the
    // state the branch had before the crossing finds that snap
    let d = 0.46;
    let start = buckled_start(d, 0, Default::default()).unwrap();
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 1.3 * 4.24, 1.3 * -1.40)]).unwrap();
    let b = follow_branch(&path, &start, FollowOptions::default()).unwrap();
    let End::Snap { tau: snap, .. } = b.end else {
        panic!("no snap");
    };
    // the last state of the branch before the grey line (its family m = 1)
    let before = b
        .steps
        .iter()
        .rev()
        .find(|s| s.shape.inflections() == 1 && snap - s.tau < 0.02)
        .expect("a state before the crossing");
    let (tc, crit) = grey_critical_point(&path, &before.shape, before.tau).expect("the fold");
    assert!((tc - snap).abs() < 1e-8, "{tc} {snap}");
    assert_eq!(crit.inflections(), 2);
    let r = crit.residual();
    assert!(r[0].abs().max(r[1].abs()) < 1e-9);
}
