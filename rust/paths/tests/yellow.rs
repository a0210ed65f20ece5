//! The yellow spots of type 2 on `theta_S = 0` (paper Sect. 4.3 and its footnote): the
//! null-moment states' energy reduced onto the constraint manifold (eqn `varia2` with the
//! constraints of eqns `isoperim` kept to second order, `snaprs_stability::reduced`), and
//! the threshold in `d` where the type 2 state stops being critical by its sliding mode
//! alone (`curves::yellow_threshold`, `docs/yellow_spots.md`).

use snaprs_elastica::{equilibria, Ends, Shape};
use snaprs_paths::buckled_start;
use snaprs_paths::curves::{null_moment_state, yellow_criterion, yellow_exists, yellow_threshold};
use snaprs_stability::{is_full_period, sliding_quartic, stability, ScanOptions, Verdict};

fn state(d: f64, upper: bool, sign: f64) -> Shape {
    [0u8, 1]
        .into_iter()
        .find_map(|p| null_moment_state(d, upper, sign, p))
        .expect("null-moment state")
        .shape
}

#[test]
fn the_buckled_start_is_stable_and_no_full_period() {
    // the clamped m = 2 shape at theta = 0: curvature at the ends, no sliding mode
    let sh = buckled_start(0.5, 0, ScanOptions::default()).unwrap();
    assert!(!is_full_period(&sh));
    assert_eq!(sliding_quartic(&sh, None).unwrap(), None);
    let st = stability(&sh, ScanOptions::default(), None).unwrap();
    assert_eq!(st.verdict, Verdict::Stable);
    assert_eq!(st.reduced_quartic, None);
}

#[test]
fn red_spots_are_supercritical_yellow_spots_subcritical() {
    // type 1 red spots (beta = 0, Fig. bifurcation1's c and g): a stable pitchfork; type 2
    // (beta = pi): critical by the sliding mode alone below the threshold, with a negative
    // reduced quartic (unstable-symmetric), and unstable by a second mode above it
    for d in [0.1, 0.3, 0.36] {
        for sign in [1.0, -1.0] {
            let lower = state(d, false, sign);
            // (its root at 1 may come out just above 1: stable outright)
            let st = stability(&lower, ScanOptions::default(), None).unwrap();
            assert!(st.is_stable(), "d = {d}: {st:?}");
            assert!(st.reduced_quartic.is_none_or(|c4| c4 > 0.0), "{st:?}");
            assert!(sliding_quartic(&lower, None).unwrap().unwrap().quartic > 0.0);
            let upper = state(d, true, sign);
            let st = stability(&upper, ScanOptions::default(), None).unwrap();
            assert_eq!(
                (st.verdict, st.n_unstable),
                (Verdict::Critical, 0),
                "d = {d}"
            );
            assert!(
                st.reduced_quartic.unwrap() < 0.0 && !st.is_stable(),
                "{st:?}"
            );
            assert!(yellow_exists(&upper));
            // the paper's rule: delta^3 V null (here to the integration's accuracy),
            // delta^4 V positive
            let v = st.variations.unwrap();
            assert!(v[0].abs() < 1e-4 * v[1] && v[1] > 0.0, "{v:?}");
        }
    }
    for d in [0.38, 0.45] {
        let upper = state(d, true, 1.0);
        let st = stability(&upper, ScanOptions::default(), None).unwrap();
        assert_eq!(
            (st.verdict, st.n_unstable),
            (Verdict::Unstable, 1),
            "d = {d}"
        );
        assert!(!yellow_exists(&upper));
    }
}

#[test]
fn the_reduced_quartic_matches_the_energies_of_exact_equilibria() {
    // at theta_A* - delta the slid states theta(s + eps), delta = -theta''(0) eps^2 / 2,
    // are exact equilibria with the energy E* of the null-moment state; the symmetric
    // state there has E* + Q delta^2 / 2 (Q < 0: below E*)
    let d = 0.3;
    let sh = state(d, true, 1.0);
    let sq = sliding_quartic(&sh, None).unwrap().unwrap();
    let e_star = sh.energy();
    let ta = sh.ends.theta_a();
    for delta in [1e-3, 2e-3] {
        let ends = Ends::from_as(d, ta - delta, 0.0).unwrap();
        let eqs = equilibria(ends, 3);
        // the symmetric one: end moments opposite, nearest to E*
        let sym = eqs
            .iter()
            .filter(|e| {
                let (m0, ml) = e.end_moments().unwrap();
                (m0 + ml).abs() < 1e-6 * m0.abs().max(1.0) && m0.abs() < 1.0
            })
            .map(|e| e.energy())
            .min_by(|a, b| (a - e_star).abs().total_cmp(&(b - e_star).abs()))
            .expect("the symmetric state");
        let want = 0.5 * sq.stiffness * delta * delta;
        let got = sym - e_star;
        // O(delta^3) apart
        assert!((got - want).abs() < 0.1 * want.abs(), "{got} vs {want}");
        // a slid state: the same energy as the null-moment state
        assert!(
            eqs.iter()
                .any(|e| (e.energy() - e_star).abs() < 1e-8 * e_star),
            "no slid state at delta = {delta}"
        );
    }
}

#[test]
fn the_threshold_is_where_the_verdict_changes() {
    let t = yellow_threshold().unwrap();
    assert!(t.error < 1e-6, "{t:?}");
    // the root on the two grids: Numerov's h^4
    assert!((t.d_fine - t.d_coarse).abs() < 1e-7, "{t:?}");
    for (d, critical) in [(t.d - 1e-4, true), (t.d + 1e-4, false)] {
        let sh = state(d, true, 1.0);
        assert_eq!(yellow_exists(&sh), critical, "d = {d}");
        // the criterion is the same on a finer grid
        let c = yellow_criterion(&sh, Some(4096)).unwrap();
        assert_eq!(c < 0.0, critical, "d = {d}");
    }
    // the det A scan agrees a little farther out (within ~1e-4 of the threshold the second
    // root is within 3e-5 of the sliding one at 1, beyond what its root isolation resolves)
    for (d, want) in [
        (t.d - 3e-4, (Verdict::Critical, 0)),
        (t.d + 3e-4, (Verdict::Unstable, 1)),
    ] {
        let st = stability(&state(d, true, 1.0), ScanOptions::default(), None).unwrap();
        assert_eq!((st.verdict, st.n_unstable), want, "d = {d}: {st:?}");
    }
}
