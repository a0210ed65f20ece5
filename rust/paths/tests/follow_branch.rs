//! Following the buckled strip along loading paths: the states are equilibria and stable
//! up to the snap, the snap is a fold (the stable state ceases to exist just beyond it) or
//! the symmetric bifurcation, located to 1e-10 in `tau`.

use snaprs_elastica::{equilibria, Ends, Family, Shape};
use snaprs_paths::{critical_of, critical_point, follow_branch, End, FollowOptions, Path};
use snaprs_stability::{judge, ScanOptions};
use std::f64::consts::PI;

mod common;

/// The stable buckled strip with curvature sign `p` at `s = 0` at `ends`.
fn buckled(ends: Ends, p: u8) -> Shape {
    common::buckled(ends, p).expect("a stable buckled shape")
}

/// The stable states at `ends` of the followed family, by energy.
fn stable_energies(ends: Ends, family: Family) -> Vec<f64> {
    equilibria(ends, 2)
        .into_iter()
        .filter(|s| s.family == family)
        .filter(|s| judge(s, ScanOptions::default()).is_ok_and(|j| j.stable))
        .map(|s| s.energy())
        .collect()
}

#[test]
fn a_path_without_snap_stays_on_stable_equilibria() {
    // d = 0.4, theta_A = 0.16 pi, theta_S from 0 to pi/2: the p = 1 shape does not snap
    let (d, ta) = (0.4, 0.16 * PI);
    let path = Path::from_as(&[(d, ta, 0.0), (d, ta, 0.5 * PI)]).unwrap();
    let start = buckled(path.at(0.0), 1);
    let b = follow_branch(&path, &start, FollowOptions::default()).unwrap();
    assert_eq!(b.end, End::Completed);
    assert_eq!(b.steps.last().unwrap().tau, 1.0);
    for w in b.steps.windows(2) {
        assert!(w[1].tau > w[0].tau && w[1].tau - w[0].tau <= 1.0 / 64.0 + 1e-15);
    }
    for s in b.steps.iter().step_by(9) {
        assert!(s.stable, "tau {}", s.tau);
        let r = s.shape.residual();
        assert!(r[0].abs().max(r[1].abs()) < 1e-10);
        assert_eq!(s.shape.ends, path.at(s.tau));
        // the followed state is one of the stable states there
        let e = s.shape.energy();
        let found = stable_energies(path.at(s.tau), s.shape.family);
        assert!(
            found.iter().any(|x| (x - e).abs() < 1e-9 * (1.0 + e)),
            "tau {}: {e} not in {found:?}",
            s.tau
        );
    }
}

#[test]
fn the_snap_at_a_fold_is_located_to_1e_10() {
    // d = 0.5, theta_A = 0.1: the p = 0 shape meets its unstable partner at a fold near
    // theta_S = 1.2903467 (the near-fold pair of the stability tests lies just below it)
    let (d, ta) = (0.5, 0.1);
    let path = Path::from_as(&[(d, ta, 0.0), (d, ta, 1.5)]).unwrap();
    let start = buckled(path.at(0.0), 0);
    let b = follow_branch(&path, &start, FollowOptions::default()).unwrap();
    let End::Snap { tau, upper } = b.end else {
        panic!("no snap: {:?}", b.end);
    };
    assert!(upper > tau && upper - tau <= 1e-10, "{tau} {upper}");
    let last = b.steps.last().unwrap();
    assert_eq!(last.tau, tau);
    assert!(last.stable);
    let ts = path.at(tau).theta_s();
    assert!(
        (ts - 1.290_346_705).abs() < 1e-8,
        "theta_S at the snap {ts}"
    );
    // just before: the followed state is stable; just after: no stable state of its
    // family has its energy (it has met its partner and vanished)
    let e = last.shape.energy();
    let before = stable_energies(path.at(tau - 1e-6), last.shape.family);
    assert!(
        before.iter().any(|x| (x - e).abs() < 1e-3),
        "{before:?} vs {e}"
    );
    let after = stable_energies(path.at(tau + 1e-6), last.shape.family);
    assert!(
        after.iter().all(|x| (x - e).abs() > 1e-3),
        "{after:?} vs {e}"
    );
    // the critical condition solved directly puts it at the same tau
    let (tc, crit) = critical_point(&path, &last.shape, tau).expect("the fold solved");
    assert!((tc - tau).abs() < 1e-8, "direct {tc} vs bisection {tau}");
    let r = crit.residual();
    assert!(r[0].abs().max(r[1].abs()) < 1e-12);
}

#[test]
fn the_symmetric_strip_loses_stability_at_its_bifurcation() {
    // theta_A = 0: the branch goes on smoothly but unstable past the symmetric bifurcation
    // theta_S* = 1.4774570739 (d = 0.5, found by the stability tests): detected by the
    // stability judged at every step, not by a failure of Newton
    let d = 0.5;
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 0.0, 1.6)]).unwrap();
    let start = buckled(path.at(0.0), 0);
    let b = follow_branch(&path, &start, FollowOptions::default()).unwrap();
    let End::Snap { tau, upper } = b.end else {
        panic!("no snap: {:?}", b.end);
    };
    assert!(upper - tau <= 1e-10);
    let ts = path.at(tau).theta_s();
    assert!(
        (ts - 1.477_457_073_9).abs() < 1e-7,
        "theta_S at the loss {ts}"
    );
    let (tc, _) = critical_point(&path, &b.steps.last().unwrap().shape, tau)
        .expect("the symmetric bifurcation solved");
    assert!((tc - tau).abs() < 1e-8, "direct {tc} vs bisection {tau}");
    // the branch exists beyond it, unstable
    let beyond =
        snaprs_elastica::continued(&b.steps.last().unwrap().shape, path.at(upper + 1e-3), 2)
            .expect("the symmetric branch continues");
    assert!(!judge(&beyond, ScanOptions::default()).unwrap().stable);
}

use common::Rng;

/// Bisection and the direct solve of the critical condition on random straight paths
/// `theta_S: 0 -> 2` at fixed `d`, `theta_A`, from both buckled shapes; returns (snaps,
/// agreeing).
fn bisection_against_direct(seed: u64, paths: usize) -> (usize, usize) {
    let mut rng = Rng(seed);
    let (mut snaps, mut agree) = (0, 0);
    for _ in 0..paths {
        let d = rng.uniform(0.2, 0.8);
        let ta = rng.uniform(-1.0, 1.0);
        let path = Path::from_as(&[(d, ta, 0.0), (d, ta, 2.0)]).unwrap();
        for p in [0, 1] {
            let start = buckled(path.at(0.0), p);
            let b = follow_branch(&path, &start, FollowOptions::default()).unwrap();
            if let End::Snap { tau, .. } = b.end {
                snaps += 1;
                if let Some((tc, _)) = critical_of(&path, &b) {
                    assert!(
                        (tc - tau).abs() < 1e-8,
                        "d={d} theta_A={ta} p={p}: direct {tc} vs bisection {tau}"
                    );
                    agree += 1;
                } else {
                    eprintln!("d={d} theta_A={ta} p={p}: direct solve failed at {tau}");
                }
            }
        }
    }
    (snaps, agree)
}

/// [`bisection_against_direct`]: at least `min_snaps` snaps, and the two agree on all.
fn assert_bisection_agrees(seed: u64, paths: usize, min_snaps: usize) {
    let (snaps, agree) = bisection_against_direct(seed, paths);
    assert!(snaps >= min_snaps, "only {snaps} snaps");
    assert_eq!(
        agree,
        snaps,
        "the direct solve failed on {} of {snaps}",
        snaps - agree
    );
}

#[test]
fn bisection_and_the_direct_solve_agree_on_random_paths() {
    assert_bisection_agrees(0x5a9, 8, 6);
}

/// Many more: `cargo test --release -p snaprs-paths -- --ignored`.
#[test]
#[ignore]
fn bisection_and_the_direct_solve_agree_on_many_random_paths() {
    assert_bisection_agrees(0xb15ec7, 200, 150);
}
