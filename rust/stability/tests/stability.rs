//! The det A scan against the closed-form buckled strip, against the independent Galerkin
//! cross-check on random equilibria, and on hard cases.

use snaprs_elastica::{equilibria, Ends, Family, Shape};
use snaprs_stability::{
    galerkin, judge as judge_fast, stability, GalerkinOptions, ScanOptions, Stability, Verdict,
};
use std::f64::consts::PI;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// The loads up to which the two methods are compared (and required to agree): beyond it
/// the Galerkin basis (at most 320 sine modes) no longer resolves the boundary layers.
const RESOLVED_GAMMA_L: f64 = 25.0;

fn judge(sh: &Shape) -> Stability {
    stability(sh, ScanOptions::default(), Some(GalerkinOptions::default())).unwrap()
}

#[test]
fn buckled_clamped_strip_is_stable_for_every_distance() {
    for i in 1..20 {
        let d = i as f64 / 20.0;
        let eqs = equilibria(Ends::new(d, 0.0, 0.0).unwrap(), 2);
        let buckled: Vec<&Shape> = eqs
            .iter()
            .filter(|s| {
                matches!(s.family, Family::Inflectional { m: 2, .. }) && s.beta.abs() < 1e-9
            })
            .collect();
        assert_eq!(buckled.len(), 2, "d={d}");
        for sh in buckled {
            let st = judge(sh);
            assert_eq!(
                st.verdict,
                Verdict::Stable,
                "d={d} {:?}: {:?}",
                sh.family,
                st.zeta_roots
            );
            assert_eq!(st.galerkin.as_ref().unwrap().morse_index, 0);
        }
        if d == 0.3 || d == 0.6 {
            let stable: Vec<Family> = eqs
                .iter()
                .filter(|s| judge(s).is_stable())
                .map(|s| s.family)
                .collect();
            assert_eq!(
                stable,
                [
                    Family::Inflectional { m: 2, p: 0 },
                    Family::Inflectional { m: 2, p: 1 }
                ],
                "d={d}"
            );
        }
    }
}

/// Random equilibria with `m <= 4`.
fn random_equilibria(seed: u64, points: usize, m_max: u32) -> Vec<Shape> {
    let mut rng = Rng(seed);
    let mut out = Vec::new();
    for _ in 0..points {
        let ends = Ends::from_as(
            rng.range(0.02, 0.95),
            rng.range(-PI, PI),
            rng.range(-PI, PI),
        )
        .unwrap();
        out.extend(equilibria(ends, m_max));
    }
    out
}

/// [`judge_fast`] against [`stability`] on the equilibria of `points` random end conditions;
/// returns (judged, stable).
fn fast_against_full(seed: u64, points: usize) -> (usize, usize) {
    let mut n = 0;
    let mut stable = 0;
    for sh in random_equilibria(seed, points, 3) {
        let (Ok(full), Ok(fast)) = (
            stability(&sh, ScanOptions::default(), None),
            judge_fast(&sh, ScanOptions::default()),
        ) else {
            continue;
        };
        n += 1;
        stable += usize::from(full.is_stable());
        let critical = full.verdict == Verdict::Critical;
        assert_eq!(
            (fast.stable, fast.critical),
            (full.is_stable(), critical),
            "{:?} {:?}: roots {:?}, ambiguous {}, one_tol {}",
            sh.ends,
            sh.family,
            full.zeta_roots,
            full.ambiguous,
            full.one_tol
        );
    }
    (n, stable)
}

#[test]
fn the_fast_judgement_is_the_full_verdict() {
    // the counts that settle clear-cut cases against the full scan, on random equilibria
    // (near-critical ones included: they fall through to det A or the scan)
    // debug builds (the CI's `cargo test`) a third of the points
    let points = if cfg!(debug_assertions) { 50 } else { 150 };
    let (n, stable) = fast_against_full(0x5eed, points);
    assert!(
        n >= 2 * points && stable >= points / 5,
        "{n} judged, {stable} stable"
    );
}

/// The same on 20 times as many points: `cargo test --release -p snaprs-stability --test
/// stability -- --ignored`.
#[test]
#[ignore]
fn the_fast_judgement_is_the_full_verdict_on_many_points() {
    let (n, _) = fast_against_full(0xfa57, 3000);
    assert!(n >= 8000, "{n} judged");
}

#[test]
fn scan_agrees_with_galerkin_on_random_equilibria() {
    // away from critical points (a root of det A within 0.02 of zeta = 1, i.e. a Galerkin
    // eigenvalue within 0.02 of 0, is where their discretisation errors could disagree)
    let mut compared = 0;
    for sh in random_equilibria(0xabc1, 120, 3) {
        if sh.gamma_l() > RESOLVED_GAMMA_L {
            continue;
        }
        let st = judge(&sh);
        let g = st.galerkin.as_ref().unwrap();
        let near = st.zeta_roots.iter().any(|z| (z - 1.0).abs() < 0.02)
            || g.eigenvalues.iter().any(|l| l.abs() < 0.02);
        if near {
            continue;
        }
        compared += 1;
        assert_eq!(
            st.n_unstable,
            g.morse_index,
            "{:?} {:?}: roots {:?}, eigenvalues {:?}",
            sh.ends,
            sh.family,
            st.zeta_roots,
            &g.eigenvalues[..4]
        );
        // the smallest root zeta_1 and the smallest eigenvalue 1 - 1/zeta_1
        if let Some(z) = st.zeta_roots.first() {
            let lam = 1.0 - 1.0 / z;
            assert!(
                (lam - g.min_eigenvalue()).abs() < 1e-3 * (1.0 + lam.abs()),
                "{lam} vs {}",
                g.min_eigenvalue()
            );
        }
    }
    assert!(compared >= 150, "only {compared} compared");
}

#[test]
fn equilibria_with_three_or_more_inflections_are_unstable() {
    // paper, Sect. 4 (numerically); a counter-example would be reported, not hidden
    let mut checked = 0;
    for sh in random_equilibria(0xabc2, 400, 3) {
        if sh.inflections() >= 3 && sh.gamma_l() <= RESOLVED_GAMMA_L {
            let st = judge(&sh);
            assert!(
                !st.is_stable(),
                "{:?} {:?} is stable: {:?}",
                sh.ends,
                sh.family,
                st
            );
            checked += 1;
        }
    }
    assert!(checked >= 10, "{checked}");
}

#[test]
fn one_to_three_stable_states() {
    // at points whose equilibria all have gamma l <= RESOLVED_GAMMA_L
    let mut rng = Rng(0xabc3);
    let mut judged = 0;
    for _ in 0..200 {
        let ends = Ends::from_as(
            rng.range(0.05, 0.95),
            rng.range(-PI, PI),
            rng.range(-PI, PI),
        )
        .unwrap();
        let eqs = equilibria(ends, 2);
        if eqs.iter().any(|s| s.gamma_l() > RESOLVED_GAMMA_L) {
            continue;
        }
        judged += 1;
        let n = eqs
            .iter()
            .filter(|s| {
                stability(s, ScanOptions::default(), None)
                    .unwrap()
                    .is_stable()
            })
            .count();
        assert!((1..=3).contains(&n), "{ends:?}: {n} stable states");
    }
    assert!(judged >= 10, "{judged}");
}

#[test]
fn hard_cases_give_finite_deterministic_verdicts() {
    // many-turn loops, near-separatrix curls, tiny d, theta_A = pi
    let cases = [
        (0.3, -10.0 * PI, 10.0 * PI),
        (0.95, 1.0, -2.5),
        (
            0.944_727_281_072_594_1,
            -4.449_616_363_035_633,
            -0.195_490_737_681_797,
        ),
        (1e-3, 0.2, 0.5),
        (0.6, PI, PI),
    ];
    for (d, t0, tl) in cases {
        let ends = Ends::new(d, t0, tl).unwrap();
        for sh in equilibria(ends, 2) {
            match stability(&sh, ScanOptions::default(), None) {
                Ok(a) => {
                    let b = stability(&sh, ScanOptions::default(), None).unwrap();
                    assert_eq!(a, b);
                    assert!(a.zeta_roots.iter().all(|z| z.is_finite()));
                    assert!(a.scan.at_one.0.is_finite());
                }
                // beyond the resolved load: an error, never a wrong verdict
                Err(e) => assert!(sh.gamma_l() > snaprs_stability::profile::GAMMA_L_MAX, "{e}"),
            }
        }
    }
}

#[test]
fn galerkin_converges_to_the_scan_roots() {
    // m = 3 at d = 0.3, theta = 0: one root zeta_1 ~ 0.789; lambda = 1 - 1/zeta_1
    let eqs = equilibria(Ends::new(0.3, 0.0, 0.0).unwrap(), 3);
    let sh = eqs
        .iter()
        .find(|s| s.family == Family::Inflectional { m: 3, p: 0 })
        .unwrap();
    let st = stability(sh, ScanOptions::default(), None).unwrap();
    assert_eq!(st.zeta_roots.len(), 1);
    let lam = 1.0 - 1.0 / st.zeta_roots[0];
    let mut last = f64::INFINITY;
    // (the basis is raised to at least 4 gamma l ~ 44 modes)
    for modes in [48, 72, 108] {
        let g = galerkin(
            sh,
            GalerkinOptions {
                modes,
                panels: Some(216),
            },
        )
        .unwrap();
        let err = (g.min_eigenvalue() - lam).abs();
        assert!(err < last, "{modes}: {err} not below {last}");
        last = err;
    }
    assert!(last < 1e-4, "{last}");
    // and the scan itself converges in the step count (error ~ h^4)
    let fine = stability(
        sh,
        ScanOptions {
            samples: 16,
            steps: Some(4096),
        },
        None,
    )
    .unwrap();
    assert!((fine.zeta_roots[0] - st.zeta_roots[0]).abs() < 1e-6);
}
