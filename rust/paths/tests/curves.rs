//! Snap curves at fixed `d` (paper Sect. 4.1, 4.3): every point is a critical state, the
//! known snaps lie on the type 1 curve, the spots, the mirrors, the thread independence,
//! and (ignored, heavy) the paper's limits `d -> 0`, `d -> 1`.

use snaprs_paths::{
    buckled_start, critical_point, follow_branch, snap_curves, CurveOptions, CurvePoint, CurveType,
    End, FollowOptions, Path, SnapCurves,
};
use snaprs_stability::{judge, stability, ScanOptions, Verdict};
use std::f64::consts::PI;

/// Type 1 only, coarse: fast enough for debug builds.
fn type1(d: f64, threads: usize) -> SnapCurves {
    snap_curves(
        d,
        CurveOptions {
            spacing: 0.1,
            threads,
            type2: false,
            ..CurveOptions::default()
        },
    )
    .unwrap()
}

fn curve(c: &SnapCurves, kind: CurveType, p: u8) -> Vec<CurvePoint> {
    c.curves
        .iter()
        .filter(|k| k.kind == kind && k.p == p)
        .flat_map(|k| k.points.iter().copied())
        .collect()
}

/// The critical state re-solved on a short path through `(ta, ts)` along `n`, from `near`.
fn resolve(d: f64, ta: f64, ts: f64, n: [f64; 2], near: &CurvePoint) -> Option<(f64, f64)> {
    resolve_w(d, ta, ts, n, near, 0.02)
}

fn resolve_w(
    d: f64,
    ta: f64,
    ts: f64,
    n: [f64; 2],
    near: &CurvePoint,
    w: f64,
) -> Option<(f64, f64)> {
    let path = Path::from_as(&[
        (d, ta - w * n[0], ts - w * n[1]),
        (d, ta + w * n[0], ts + w * n[1]),
    ])
    .unwrap();
    let (tau, _) = critical_point(&path, &near.shape, 0.5)?;
    let e = path.at(tau);
    Some((e.theta_a(), e.theta_s()))
}

/// `K(k)`, `E(k)` by the arithmetic-geometric mean (DLMF 19.8.1, 19.8.6).
fn k_e(k: f64) -> (f64, f64) {
    let (mut a, mut g) = (1.0f64, (1.0 - k * k).sqrt());
    let mut c2sum = 0.5 * k * k;
    let mut pow = 0.5;
    for _ in 0..40 {
        let c = 0.5 * (a - g);
        let an = 0.5 * (a + g);
        g = (a * g).sqrt();
        a = an;
        pow *= 2.0;
        c2sum += pow * c * c;
    }
    let kk = PI / (2.0 * a);
    (kk, kk * (1.0 - c2sum))
}

/// The `theta_A` of the state with null curvature at both ends and one interior inflection
/// at `theta_S = 0` (a full period of the inflectional elastica, `theta = beta + 2 arcsin(
/// eta sn)` from `u = K` to `5K`): chord `|2E/K - 1| = d`. `upper`: the root with
/// `2E/K - 1 < 0` (resultant reversed, `beta = pi`: the type 2 crossing), else `beta = 0`.
fn null_moment_theta_a(d: f64, upper: bool) -> f64 {
    let f = |eta: f64| {
        let (kk, ee) = k_e(eta);
        let c = 2.0 * ee / kk - 1.0;
        if upper {
            -c - d
        } else {
            c - d
        }
    };
    // 2E/K - 1 decreases from 1 (eta = 0) to -1 (eta = 1), zero at eta = 0.9089
    let (mut lo, mut hi) = if upper {
        (0.908_9, 1.0 - 1e-15)
    } else {
        (1e-9, 0.908_91)
    };
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (f(lo) > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let eta = 0.5 * (lo + hi);
    let base = if upper { PI } else { 0.0 };
    base + 2.0 * eta.asin()
}

#[test]
fn the_known_snaps_lie_on_the_type_1_curve() {
    let d = 0.5;
    let c = type1(d, 2);
    // the cusp: the symmetric bifurcation, a yellow spot
    let cusp = c
        .yellow
        .iter()
        .find(|y| y.kind == CurveType::One && y.p == 0)
        .expect("the cusp of p = 0");
    assert_eq!(cusp.point.theta_a, 0.0);
    assert!(
        (cusp.point.theta_s - 1.477_457_073_9).abs() < 1e-8,
        "{}",
        cusp.point.theta_s
    );
    // theta_A = 0.1: re-solved on the vertical through it from the nearest traced state
    let pts = curve(&c, CurveType::One, 0);
    let near = pts
        .iter()
        .filter(|q| q.theta_s > 0.5)
        .min_by(|a, b| (a.theta_a - 0.1).abs().total_cmp(&(b.theta_a - 0.1).abs()))
        .unwrap();
    assert!((near.theta_a - 0.1).abs() < 0.1);
    let (ta, ts) = resolve_w(d, 0.1, near.theta_s, [0.0, 1.0], near, 0.2).unwrap();
    assert!((ta - 0.1).abs() < 1e-12);
    assert!((ts - 1.290_346_705).abs() < 1e-8, "{ts}");
    // and the traced polyline passes next to it
    let mut best = f64::INFINITY;
    for w in pts.windows(2) {
        if (w[0].theta_a - 0.1) * (w[1].theta_a - 0.1) <= 0.0 {
            let f = (0.1 - w[0].theta_a) / (w[1].theta_a - w[0].theta_a);
            best = best.min((w[0].theta_s + f * (w[1].theta_s - w[0].theta_s) - ts).abs());
        }
    }
    assert!(best < 2e-2, "{best}");
}

#[test]
fn every_point_is_critical_and_stable_on_the_inner_side() {
    let d = 0.4;
    let c = type1(d, 2);
    let start = buckled_start(d, 0, ScanOptions::default()).unwrap();
    let pts = curve(&c, CurveType::One, 0);
    assert!(pts.len() > 20);
    for (i, w) in pts.windows(3).enumerate() {
        let q = &w[1];
        // next to the red spots (theta_S -> 0) the family's parametrisation is singular
        if q.theta_s < 1e-3 {
            continue;
        }
        let t = [w[2].theta_a - w[0].theta_a, w[2].theta_s - w[0].theta_s];
        let nt = t[0].hypot(t[1]);
        let n = [-t[1] / nt, t[0] / nt];
        let (ta, ts) = resolve(d, q.theta_a, q.theta_s, n, q)
            .unwrap_or_else(|| panic!("point {i} ({}, {}) not re-solved", q.theta_a, q.theta_s));
        assert!(
            (ta - q.theta_a).hypot(ts - q.theta_s) < 1e-8,
            "point {i}: ({}, {}) vs ({ta}, {ts})",
            q.theta_a,
            q.theta_s
        );
        let r = q.shape.residual();
        assert!(r[0].abs().max(r[1].abs()) < 1e-9);
    }
    // the ray from the origin through a few points: stable up to the point, lost there
    for q in pts.iter().step_by(pts.len() / 4).skip(1) {
        let path =
            Path::from_as(&[(d, 0.0, 0.0), (d, 1.05 * q.theta_a, 1.05 * q.theta_s)]).unwrap();
        let b = follow_branch(&path, &start, FollowOptions::default()).unwrap();
        let End::Snap { tau, .. } = b.end else {
            panic!(
                "no snap through ({}, {}): {:?}",
                q.theta_a, q.theta_s, b.end
            );
        };
        assert!(b.steps.iter().all(|s| s.stable));
        let e = path.at(tau);
        assert!(
            (e.theta_a() - q.theta_a).hypot(e.theta_s() - q.theta_s) < 1e-6,
            "snap ({}, {}) vs curve ({}, {})",
            e.theta_a(),
            e.theta_s(),
            q.theta_a,
            q.theta_s
        );
    }
}

#[test]
fn red_spots_of_type_1_are_the_null_moment_states() {
    for d in [0.3, 0.6] {
        let c = type1(d, 2);
        let want = null_moment_theta_a(d, false);
        let reds: Vec<_> = c.red.iter().filter(|s| s.kind == CurveType::One).collect();
        assert_eq!(reds.len(), 4, "d = {d}");
        for s in reds {
            assert_eq!(s.point.theta_s, 0.0);
            assert!(
                (s.point.theta_a.abs() - want).abs() < 1e-9,
                "d = {d}: {} vs {want}",
                s.point.theta_a
            );
            // the state there: one interior inflection, null end moments, an equilibrium,
            // stable (Sect. 4.3: the configurations c and g of Fig. bifurcation1)
            assert_eq!(s.point.shape.inflections(), 1);
            let (m0, ml) = s.point.shape.end_moments().unwrap();
            assert!(m0.abs() < 1e-6 && ml.abs() < 1e-6, "d = {d}: {m0} {ml}");
            let r = s.point.shape.residual();
            assert!(r[0].abs().max(r[1].abs()) < 1e-7);
            let j = judge(&s.point.shape, ScanOptions::default()).unwrap();
            assert!(j.stable, "{j:?}");
        }
        // the traced curve runs into it: its last points before the axis
        let pts = curve(&c, CurveType::One, 0);
        let last = pts
            .iter()
            .filter(|q| q.theta_s > 0.0 && q.theta_a > 0.0)
            .min_by(|a, b| a.theta_s.total_cmp(&b.theta_s))
            .unwrap();
        assert!(last.theta_s < 2e-3, "{}", last.theta_s);
        assert!(
            (last.theta_a - want).abs() < 0.1,
            "{} vs {want}",
            last.theta_a
        );
    }
}

#[test]
fn the_type_1_curves_have_the_mirror_symmetries() {
    let d = 0.5;
    let c = type1(d, 2);
    let (p0, p1) = (curve(&c, CurveType::One, 0), curve(&c, CurveType::One, 1));
    // m = 2: theta_A -> -theta_A keeps p, theta_S -> -theta_S (and both) swap it; each
    // mirrored point is re-solved from the nearest point of the other (separately traced)
    // curve, along the mirrored normal
    let nearest = |pts: &[CurvePoint], ta: f64, ts: f64| -> CurvePoint {
        *pts.iter()
            .min_by(|a, b| {
                (a.theta_a - ta)
                    .hypot(a.theta_s - ts)
                    .total_cmp(&(b.theta_a - ta).hypot(b.theta_s - ts))
            })
            .unwrap()
    };
    for w in p0.windows(3) {
        let q = &w[1];
        assert!(q.theta_s >= 0.0 && q.theta_a.abs() < PI);
        // (next to the cusp the fold is ill-conditioned: its own test above)
        if q.theta_s < 1e-3 || q.theta_a.abs() < 1e-3 {
            continue;
        }
        let t = [w[2].theta_a - w[0].theta_a, w[2].theta_s - w[0].theta_s];
        let nt = t[0].hypot(t[1]);
        let n = [-t[1] / nt, t[0] / nt];
        for (sa, ss, other) in [(-1.0, 1.0, &p0), (-1.0, -1.0, &p1), (1.0, -1.0, &p1)] {
            let (ta, ts) = (sa * q.theta_a, ss * q.theta_s);
            let near = nearest(other, ta, ts);
            assert!((near.theta_a - ta).hypot(near.theta_s - ts) < 0.2);
            let (ra, rs) = resolve(d, ta, ts, [sa * n[0], ss * n[1]], &near)
                .unwrap_or_else(|| panic!("mirror of ({}, {}) not solved", q.theta_a, q.theta_s));
            assert!(
                (ra - ta).hypot(rs - ts) < 1e-8,
                "mirror ({sa}, {ss}) of ({}, {}): ({ra}, {rs})",
                q.theta_a,
                q.theta_s
            );
        }
    }
    // the red spots, reached separately on each side, are mirror images
    let mut reds: Vec<f64> = c.red.iter().map(|s| s.point.theta_a.abs()).collect();
    reds.sort_by(f64::total_cmp);
    assert!(reds[3] - reds[0] < 1e-12, "{reds:?}");
}

#[test]
fn the_result_does_not_depend_on_the_thread_count() {
    assert_eq!(type1(0.6, 1), type1(0.6, 2));
}

/// Both types, coarse.
fn both(d: f64) -> SnapCurves {
    snap_curves(
        d,
        CurveOptions {
            spacing: 0.1,
            threads: 2,
            ..CurveOptions::default()
        },
    )
    .unwrap()
}

#[test]
fn the_type_2_curve_at_d_0_2_runs_from_its_red_to_its_yellow_spot() {
    let d = 0.2;
    let c = both(d);
    for p in [0u8, 1] {
        let arcs: Vec<_> = c
            .curves
            .iter()
            .filter(|k| k.kind == CurveType::Two && k.p == p)
            .collect();
        assert_eq!(arcs.len(), 2, "p = {p}");
        for arc in arcs {
            let pts = &arc.points;
            // in the continued plane: pi <= |theta_A| <= its theta_S = 0 crossing; p = 0
            // below the axis, p = 1 above (the mirror theta_S -> -theta_S swaps p, m = 2)
            for q in pts {
                assert!(q.theta_a.abs() >= PI - 1e-9 && q.theta_a.abs() < 2.0 * PI);
                assert!(if p == 0 {
                    q.theta_s <= 0.0
                } else {
                    q.theta_s >= 0.0
                });
            }
            // every interior point critical
            for w in pts.windows(3) {
                let q = &w[1];
                if q.theta_s.abs() < 1e-3 {
                    continue;
                }
                let t = [w[2].theta_a - w[0].theta_a, w[2].theta_s - w[0].theta_s];
                let nt = t[0].hypot(t[1]);
                let (ta, ts) = resolve(d, q.theta_a, q.theta_s, [-t[1] / nt, t[0] / nt], q)
                    .unwrap_or_else(|| panic!("({}, {}) not re-solved", q.theta_a, q.theta_s));
                assert!((ta - q.theta_a).hypot(ts - q.theta_s) < 1e-8);
            }
        }
    }
    // red spots on |theta_A| = pi: the symmetric state (mirror b with the shift), equal end
    // moments (to the accuracy of the fold Newton at a pitchfork, where it is singular)
    let reds: Vec<_> = c.red.iter().filter(|s| s.kind == CurveType::Two).collect();
    assert_eq!(reds.len(), 4);
    for s in &reds {
        assert_eq!(s.point.theta_a.abs(), PI);
        let (m0, ml) = s.point.shape.end_moments().unwrap();
        assert!((m0 - ml).abs() < 1e-4 * m0.abs().max(1.0), "{m0} {ml}");
        assert!((s.point.theta_s.abs() - reds[0].point.theta_s.abs()).abs() < 1e-6);
    }
    // yellow spots on theta_S = 0: the null-moment state on the reversed resultant
    let want = null_moment_theta_a(d, true);
    let ys: Vec<_> = c
        .yellow
        .iter()
        .filter(|s| s.kind == CurveType::Two)
        .collect();
    assert_eq!(ys.len(), 4);
    for s in ys {
        assert!(
            (s.point.theta_a.abs() - want).abs() < 1e-9,
            "{} vs {want}",
            s.point.theta_a
        );
        let (m0, ml) = s.point.shape.end_moments().unwrap();
        assert!(m0.abs() < 1e-6 && ml.abs() < 1e-6);
        // critical by its sliding mode alone (no root of det A in (0, 1)), and an
        // unstable-symmetric point (Sect. 4.3): the energy reduced onto the constraint
        // manifold falls as eps^4 (docs/yellow_spots.md; the paper's delta^4 V > 0, which
        // leaves out the constraints' second-order correction, called it stable)
        let st = stability(&s.point.shape, ScanOptions::default(), None).unwrap();
        assert_eq!(
            (st.verdict, st.n_unstable),
            (Verdict::Critical, 0),
            "{st:?}"
        );
        assert!(st.reduced_quartic.is_some_and(|c4| c4 < 0.0), "{st:?}");
        assert_eq!(st.critical_stable, Some(false));
    }
    // the seed rays snap on it: follow the ray through a middle point
    let arc = c
        .curves
        .iter()
        .find(|k| k.kind == CurveType::Two && k.p == 0 && k.points[0].theta_a > 0.0)
        .unwrap();
    let q = arc.points[arc.points.len() / 2];
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 1.05 * q.theta_a, 1.05 * q.theta_s)]).unwrap();
    let b = follow_branch(
        &path,
        &buckled_start(d, 0, ScanOptions::default()).unwrap(),
        FollowOptions::default(),
    )
    .unwrap();
    let End::Snap { tau, .. } = b.end else {
        panic!("{:?}", b.end);
    };
    let e = path.at(tau);
    assert!((e.theta_a() - q.theta_a).hypot(e.theta_s() - q.theta_s) < 1e-6);
}

/// Both types with 500 points each.
fn full(d: f64) -> SnapCurves {
    snap_curves(
        d,
        CurveOptions {
            points: 500,
            threads: 2,
            ..CurveOptions::default()
        },
    )
    .unwrap()
}

#[test]
#[ignore]
fn limits_d_to_zero() {
    for d in [0.02, 0.05] {
        let c = full(d);
        for p in [0, 1] {
            let one = curve(&c, CurveType::One, p);
            let smax = one.iter().map(|q| q.theta_s.abs()).fold(0.0, f64::max);
            let amax = one.iter().map(|q| q.theta_a.abs()).fold(0.0, f64::max);
            eprintln!("d = {d} p = {p}: type 1 max|theta_S| {smax}, max|theta_A| {amax}");
            // flattens onto theta_S = 0, |theta_A| <~ 0.726 pi
            assert!(smax < 1.0 && (amax / PI - 0.726).abs() < 0.03);
            let two = curve(&c, CurveType::Two, p);
            let amax = two.iter().map(|q| q.theta_a.abs()).fold(0.0, f64::max);
            let amin = two
                .iter()
                .map(|q| q.theta_a.abs())
                .fold(f64::INFINITY, f64::min);
            eprintln!("  type 2 |theta_A| in [{}, {}] pi", amin / PI, amax / PI);
            assert!(amin >= PI - 1e-9 && (amax / PI - 1.726).abs() < 0.03);
        }
    }
}

#[test]
#[ignore]
fn limits_d_to_one() {
    // type 1 shrinks to the origin; its red spots (the null-moment states) close in on it
    let mut last = f64::INFINITY;
    for d in [0.9, 0.95, 0.98] {
        let c = full(d);
        let one = curve(&c, CurveType::One, 0);
        let rmax = one
            .iter()
            .map(|q| q.theta_a.hypot(q.theta_s))
            .fold(0.0, f64::max);
        eprintln!(
            "d = {d}: type 1 within radius {rmax}; {} type 2 curves",
            c.curves.iter().filter(|k| k.kind == CurveType::Two).count()
        );
        assert!(rmax < last && rmax < 0.7, "d = {d}: {rmax}");
        last = rmax;
        let want = null_moment_theta_a(d, false);
        assert!(c
            .red
            .iter()
            .filter(|s| s.kind == CurveType::One)
            .all(|s| (s.point.theta_a.abs() - want).abs() < 1e-8));
    }
    // (type 2 is not traced there: no seed ray gives a resolvable fold next to d = 1)
}

#[test]
#[ignore]
fn yellow_spots_on_type_2_only_for_small_d() {
    // the type 2 crossing of theta_S = 0 is the null-moment state (a yellow spot) for
    // small d, and a crossing with non-null moments for larger d (the paper: the change
    // at d = 0.369; here d = 0.36994, where a second eigenvalue of the null-moment state
    // reaches zeta = 1, curves::yellow_threshold)
    for (d, yellow) in [
        (0.1, true),
        (0.2, true),
        (0.3, true),
        (0.4, false),
        (0.45, false),
    ] {
        let c = full(d);
        let y2: Vec<_> = c
            .yellow
            .iter()
            .filter(|s| s.kind == CurveType::Two)
            .collect();
        eprintln!("d = {d}: {} type 2 yellow spots", y2.len());
        assert_eq!(!y2.is_empty(), yellow, "d = {d}");
        if yellow {
            let want = null_moment_theta_a(d, true);
            for s in y2 {
                assert!((s.point.theta_a.abs() - want).abs() < 1e-9);
            }
        } else {
            // it still crosses the axis
            let two = curve(&c, CurveType::Two, 0);
            assert!(two.iter().any(|q| q.theta_s == 0.0), "d = {d}");
        }
    }
}
