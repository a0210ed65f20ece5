//! The verdict under high load (the strip next to taut, `d -> l`) on the graded grid:
//! every equilibrium judged up to `gamma l ~ 1e7`, against a finer graded grid, against the
//! uniform grid below the switch, and against the Galerkin cross-check on its stretched
//! basis up to `gamma l = 200`.

use snaprs_elastica::bracket::RESOLUTION;
use snaprs_elastica::{equilibria, Ends, Shape};
use snaprs_stability::graded::stability_graded;
use snaprs_stability::grid::{
    graded_nodes, graded_nodes_with, GRADED_ABOVE, GRADED_STEPS_PER_GAMMA,
};
use snaprs_stability::{
    galerkin, judge, stability, stable_equilibria, GalerkinOptions, Profile, ScanOptions,
    Stability, VerdictBy,
};
use std::f64::consts::PI;

/// Debug builds (the CI's `cargo test`) do a fraction of the work.
const DEBUG: bool = cfg!(debug_assertions);

fn on_nodes(sh: &Shape, nodes: Vec<f64>) -> Stability {
    let p = Profile::at_nodes(sh, nodes).unwrap();
    stability_graded(sh, p, None).unwrap()
}

/// The equilibria (`m <= m_max`) at `d` on an `n x n` grid of `(theta_A, theta_S)`.
fn plane(d: f64, n: usize, m_max: u32) -> Vec<Shape> {
    let mut out = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let ta = -PI + 2.0 * PI * (i as f64 + 0.5) / n as f64;
            let ts = -PI + 2.0 * PI * (j as f64 + 0.5) / n as f64;
            out.extend(equilibria(Ends::from_as(d, ta, ts).unwrap(), m_max));
        }
    }
    out
}

#[test]
fn every_equilibrium_next_to_taut_is_judged() {
    // d = 0.999999: loads up to gamma l ~ 1e7; the Sim. II path's end conditions and two more
    let mut loads = Vec::new();
    let cases = [(0.16 * PI, PI / 8.0), (1.0, -2.0), (-2.5, 0.3)];
    for &(ta, ts) in &cases[..if DEBUG { 1 } else { 3 }] {
        let ends = Ends::from_as(0.999_999, ta, ts).unwrap();
        let all = equilibria(ends, 2);
        loads.extend(all.iter().map(|s| s.gamma_l()));
        for by in [VerdictBy::Judge, VerdictBy::Stability] {
            let st = stable_equilibria(ends, 2, RESOLUTION, ScanOptions::default(), by);
            assert!(st.error.is_none(), "{ends:?} {by:?}: {:?}", st.error);
            assert!(!st.states.is_empty(), "{ends:?} {by:?}: none stable");
        }
        for sh in &all {
            // deterministic, and the fast judgement is the full verdict
            let a = stability(sh, ScanOptions::default(), None).unwrap();
            assert_eq!(a, stability(sh, ScanOptions::default(), None).unwrap());
            let j = judge(sh, ScanOptions::default()).unwrap();
            assert_eq!(j.stable, a.is_stable(), "{:?} {:?}", sh.ends, sh.family);
            assert!(a.scan.steps < 100_000, "{} steps", a.scan.steps);
        }
    }
    let top = loads.iter().copied().fold(0.0, f64::max);
    assert!(top > 1e6, "largest load {top}");
}

#[test]
fn the_graded_verdict_holds_on_a_finer_grid() {
    // twice the steps per unit of gamma l in the layers: the same verdicts and unstable
    // counts (the equilibria of the d = 0.99 map, and some next to taut)
    let mut shapes: Vec<Shape> = plane(0.99, if DEBUG { 2 } else { 4 }, 2);
    shapes.extend(plane(0.9999, 2, 2));
    let mut compared = 0;
    for sh in shapes.iter().filter(|s| s.gamma_l() > GRADED_ABOVE) {
        let a = on_nodes(sh, graded_nodes(sh).unwrap());
        let b = on_nodes(
            sh,
            graded_nodes_with(sh, 2.0 * GRADED_STEPS_PER_GAMMA).unwrap(),
        );
        assert_eq!(
            (a.is_stable(), a.n_unstable, a.verdict),
            (b.is_stable(), b.n_unstable, b.verdict),
            "{:?} {:?} gl={}: {:?} vs {:?}",
            sh.ends,
            sh.family,
            sh.gamma_l(),
            a.zeta_roots,
            b.zeta_roots
        );
        compared += 1;
    }
    assert!(compared >= 10, "{compared}");
}

#[test]
fn graded_and_uniform_grids_agree_below_the_switch() {
    // 20 < gamma l <= 64, where both resolve the layers: the graded grid's verdict (the
    // counting form alone) against the uniform grid's (Numerov, det A)
    let mut compared = 0;
    for d in [0.6, 0.8] {
        for sh in plane(d, if DEBUG { 3 } else { 6 }, 2) {
            let gl = sh.gamma_l();
            if gl <= 20.0 || gl > GRADED_ABOVE {
                continue;
            }
            let uniform = stability(&sh, ScanOptions::default(), None).unwrap();
            let graded = on_nodes(&sh, graded_nodes(&sh).unwrap());
            // the same roots (the extrapolated count against det A)
            for z in &uniform.zeta_roots {
                assert!(
                    graded.zeta_roots.iter().any(|g| (g - z).abs() < 1e-7),
                    "{:?} {:?} gl={gl}: {:?} vs {:?}",
                    sh.ends,
                    sh.family,
                    uniform.zeta_roots,
                    graded.zeta_roots
                );
            }
            // the same verdicts, except for a root within 1e-7 of 1: the uniform grid
            // counts it at 1 within ~1e-9, the graded one within ~1e-8
            let marginal = |st: &Stability| {
                st.zeta_roots
                    .iter()
                    .any(|z| (z - 1.0).abs() < 1e-7 && (z - 1.0).abs() > 1e-9)
            };
            if marginal(&uniform) || marginal(&graded) {
                continue;
            }
            assert_eq!(
                (uniform.is_stable(), uniform.n_unstable),
                (graded.is_stable(), graded.n_unstable),
                "{:?} {:?} gl={gl}: {:?} vs {:?}",
                sh.ends,
                sh.family,
                uniform.zeta_roots,
                graded.zeta_roots
            );
            compared += 1;
        }
    }
    assert!(compared >= 5, "{compared}");
}

#[test]
fn a_loop_between_straight_parts_slides_at_zeta_one() {
    // a loop under tension between straight parts slides at a cost ~exp(-gamma dist): its
    // root is 1 to all digits; the extrapolated count finds it within 1e-9, the stretched
    // Galerkin basis puts its eigenvalue lambda = 1 - 1/zeta within 1e-8 of 0
    let want = if DEBUG { 1 } else { 3 };
    let mut seen = 0;
    for sh in plane(0.95, 4, 2) {
        if sh.gamma_l() <= GRADED_ABOVE || seen >= want {
            continue;
        }
        let st = stability(&sh, ScanOptions::default(), None).unwrap();
        let Some(z) = st
            .zeta_roots
            .iter()
            .min_by(|a, b| (*a - 1.0).abs().total_cmp(&(*b - 1.0).abs()))
        else {
            continue;
        };
        if (z - 1.0).abs() > 1e-3 {
            continue;
        }
        assert!(
            (z - 1.0).abs() < 1e-9,
            "{:?}: {:?}",
            sh.family,
            st.zeta_roots
        );
        let g = galerkin(&sh, GalerkinOptions::default()).unwrap();
        assert!(g.min_eigenvalue().abs() < 1e-8, "{:?}", &g.eigenvalues[..3]);
        seen += 1;
    }
    assert_eq!(seen, want);
}

#[test]
fn scan_and_galerkin_agree_up_to_gamma_l_200() {
    // 25 < gamma l <= 200 (m <= 4): each root zeta_k of the scan is the k-th eigenvalue
    // lambda_k = 1 - 1/zeta_k of the stretched Galerkin basis, and the roots below
    // 1 - 1e-6 are the eigenvalues below -1e-6 (a root within that of 1 is a mode that
    // slides at a cost ~exp(-gamma dist))
    let (mut compared, mut unstable, mut top) = (0, 0, 0.0f64);
    let n = if DEBUG { 3 } else { 5 };
    for d in [0.3, 0.6, 0.9] {
        for sh in plane(d, n, 4) {
            let gl = sh.gamma_l();
            if gl <= 25.0 || gl > 200.0 {
                continue;
            }
            let st = stability(&sh, ScanOptions::default(), None).unwrap();
            let g = galerkin(&sh, GalerkinOptions::default()).unwrap();
            let below = g.eigenvalues.iter().filter(|&&l| l < -1e-6).count();
            let roots_below = st.zeta_roots.iter().filter(|&&z| z < 1.0 - 1e-6).count();
            assert_eq!(
                roots_below,
                below,
                "{:?} {:?} gl={gl}: roots {:?}, eigenvalues {:?}",
                sh.ends,
                sh.family,
                st.zeta_roots,
                &g.eigenvalues[..4]
            );
            for (k, z) in st.zeta_roots.iter().enumerate() {
                let lam = 1.0 - 1.0 / z;
                assert!(
                    (lam - g.eigenvalues[k]).abs() < 1e-4,
                    "{:?} {:?} gl={gl}: root {k} {z} (lambda {lam}) vs {:?}",
                    sh.ends,
                    sh.family,
                    &g.eigenvalues[..4]
                );
            }
            compared += 1;
            unstable += usize::from(st.n_unstable > 0);
            top = top.max(gl);
        }
    }
    assert!(
        compared >= 30 && unstable >= 5 && top > 150.0,
        "{compared} {unstable} {top}"
    );
}
