//! The sections of the snap surfaces (paper Sect. 4.2): at fixed `d`, the nodes are
//! critical points of the traced octant, the red spot is the null-moment state, the
//! interpolant reproduces held-back nodes within its estimate, and the interpolation in `d`
//! reproduces a held-back section.

use snaprs_paths::curves::null_moment_state;
use snaprs_paths::surface::{chebyshev, param, section, sections, Interpolant, SurfaceOptions};
use snaprs_paths::CurveType;

fn opts(tol: f64) -> SurfaceOptions {
    SurfaceOptions {
        tol,
        landing: false,
        ..SurfaceOptions::default()
    }
}

#[test]
fn a_type1_section_ends_at_the_null_moment_state_and_interpolates_within_its_estimate() {
    let d = 0.55;
    let s = section(d, CurveType::One, &opts(1e-8)).unwrap();
    let red = null_moment_state(d, false, 1.0, 0)
        .or_else(|| null_moment_state(d, false, 1.0, 1))
        .unwrap();
    assert!((s.x_max - red.theta_a).abs() < 1e-12);
    assert!(s.error < 1e-8, "{}", s.error);
    // |theta_S| decreases from the cusp to the red spot
    for w in s.points.windows(2) {
        assert!(w[1].theta_s >= w[0].theta_s && w[1].theta_a <= w[0].theta_a);
        assert!(w[0].residual < 1e-8);
    }
    // held back: the nodes of 3/4 as many (other z but the ends), solved on their own
    let n = 3 * (s.points.len() - 1) / 4;
    let fine = section(
        d,
        CurveType::One,
        &SurfaceOptions {
            nodes_min: n,
            nodes_max: n,
            ..opts(1e-8)
        },
    )
    .unwrap();
    for p in &fine.points {
        let v = param::value_of(CurveType::One, chebyshev::evaluate(&s.coefficients, p.z));
        assert!((v - p.theta_s).abs() <= s.error, "z = {}", p.z);
    }
}

#[test]
fn the_interpolation_in_d_reproduces_a_held_back_section() {
    let ds: Vec<f64> = (0..7).map(|i| 0.40 + 0.02 * i as f64).collect();
    let secs: Vec<_> = sections(&ds, CurveType::One, &opts(1e-9), 2)
        .into_iter()
        .map(|s| s.unwrap())
        .collect();
    let it = Interpolant::new(
        CurveType::One,
        ds.clone(),
        secs.iter().map(|s| s.x_max).collect(),
        secs.iter().map(|s| s.coefficients.clone()).collect(),
        secs.iter().map(|s| s.g_error).collect(),
        vec![0.0; ds.len() - 1],
    )
    .unwrap();
    let held = section(0.47, CurveType::One, &opts(1e-9)).unwrap();
    let worst = held
        .points
        .iter()
        .map(|p| {
            let (v, _) = it.value(0.47, p.theta_a);
            if v.is_nan() {
                p.theta_s
            } else {
                (v - p.theta_s).abs()
            }
        })
        .fold(0.0f64, f64::max);
    assert!(worst < 1e-7, "{worst}");
    // and the results do not depend on the thread count
    let one = sections(&ds[..2], CurveType::One, &opts(1e-6), 1);
    let two = sections(&ds[..2], CurveType::One, &opts(1e-6), 2);
    assert_eq!(one, two);
}
