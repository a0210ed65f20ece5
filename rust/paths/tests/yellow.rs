//! The yellow spots of type 2 on `theta_S = 0` (paper Sect. 4.3 and its footnote): the
//! null-moment states' reduced quartic (eqn `varia2` with the constraints of eqns
//! `isoperim` kept to second order), and the threshold in `d` where the type 2 state stops
//! being critical by its sliding mode alone.

use snaprs_paths::curves::{null_moment_state, yellow_criterion, yellow_exists, yellow_threshold};
use snaprs_stability::{sliding_quartic, stability, ScanOptions, Verdict};

fn state(d: f64, upper: bool, sign: f64) -> snaprs_elastica::Shape {
    [0u8, 1]
        .into_iter()
        .find_map(|p| null_moment_state(d, upper, sign, p))
        .expect("null-moment state")
        .shape
}

#[test]
fn print_values() {
    let t = yellow_threshold();
    println!("{t:?}");
    for d in [0.1, 0.3, 0.36, 0.38, 0.45] {
        let sh = state(d, true, 1.0);
        let sq = sliding_quartic(&sh, None).unwrap().unwrap();
        let st = stability(&sh, ScanOptions::default(), None).unwrap();
        println!(
            "d {d} {sq:?} {:?} {:?} {:?}",
            st.verdict, st.n_unstable, st.zeta_roots
        );
        for sign in [1.0, -1.0] {
            for p in [0u8, 1] {
                if let Some(q) = null_moment_state(d, true, sign, p) {
                    println!(
                        "   sign {sign} p {p} crit {:?}",
                        yellow_criterion(&q.shape, None)
                    );
                }
            }
        }
    }
    let _ = (yellow_exists, Verdict::Stable);
}
