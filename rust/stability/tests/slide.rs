//! The energy reduced along a loop's slide between straight tails (`snaprs_stability::slide`,
//! issue 15): the lone equilibrium at `theta_A = theta_S = pi`, `d = 0.9` (a loop centred
//! between clamps at the tails' rotation, `gamma l = 40`, its root `zeta = 1 - 3.5e-9` a
//! discretisation error) judged stable by it, its stiffness against the sine-Gordon
//! asymptotics of a loop and its images in the clamps; and wherever the scan resolves the
//! loop's root clear of 1 (moderate loads), the slide's sign agrees with the scan.

use snaprs_elastica::{equilibria, Ends};
use snaprs_stability::{loop_slide, stability, ScanOptions, Verdict};
use std::f64::consts::PI;

#[test]
fn the_loop_at_d09_is_stable_by_its_slide() {
    let ends = Ends::from_as(0.9, PI, PI).unwrap();
    let eqs = equilibria(ends, 2);
    assert_eq!(eqs.len(), 1, "{eqs:?}");
    let sh = &eqs[0];
    let r = sh.residual();
    assert!(r[0].abs().max(r[1].abs()) <= 1e-13, "{r:?}");
    let g = sh.gamma_l();
    assert!((g - 40.0).abs() < 1e-9, "gamma l = 4/(1 - d): {g}");
    let st = stability(sh, ScanOptions::default(), None).unwrap();
    assert_eq!(st.verdict, Verdict::Critical);
    assert_eq!(st.critical_stable, Some(true), "{st:?}");
    assert_eq!(st.decided_by(), "loop slide");
    assert!(st.is_stable());
    let ls = st.loop_slide.unwrap();
    assert!((ls.centre - 0.5).abs() < 1e-12, "{ls:?}");
    // a loop (a sine-Gordon kink) at x from a clamp at the tail's rotation interacts with
    // its image, a kink of the same sense at 2x: V = 16 gamma e^(-2 gamma x) per clamp,
    // so K = 64 gamma^3 (e^(-2 gamma x_1) + e^(-2 gamma x_2)) up to O(e^(-2 gamma x))
    let (x1, x2) = (ls.centre, 1.0 - ls.centre);
    let asym = 64.0 * g.powi(3) * ((-2.0 * g * x1).exp() + (-2.0 * g * x2).exp());
    assert!(
        (ls.stiffness / asym - 1.0).abs() < 1e-6,
        "{} vs {asym}",
        ls.stiffness
    );
    assert!(ls.stiffness > 0.0 && ls.tails.iter().all(|&t| t > 0.0));
}

#[test]
fn the_slide_agrees_with_the_scan_where_the_scan_resolves_it() {
    // moderate loads (gamma l ~ 12 .. 25): loops between tails >= 6/gamma long whose root
    // lies clear of 1; both families, clamps turned towards and away from the loop
    let mut checked = [0usize; 2];
    for &d in &[0.6, 0.7, 0.75, 0.8] {
        for &(ta, ts) in &[
            (PI, PI),
            (PI - 0.05, PI),
            (PI, PI - 0.05),
            (PI, PI - 0.3),
            (PI - 0.3, PI),
            (PI, PI + 0.2),
            (0.5, PI - 0.1),
        ] {
            let ends = Ends::from_as(d, ta, ts).unwrap();
            for sh in equilibria(ends, 2) {
                let Some(ls) = loop_slide(&sh) else { continue };
                let st = stability(&sh, ScanOptions::default(), None).unwrap();
                if st.verdict == Verdict::Critical {
                    continue;
                }
                // the loop's own root: the one nearest 1
                let Some(z) = st
                    .zeta_roots
                    .iter()
                    .copied()
                    .min_by(|a, b| (a - 1.0).abs().total_cmp(&(b - 1.0).abs()))
                    .or(Some(f64::INFINITY))
                else {
                    continue;
                };
                // an unstable state by another mode (a root far below 1) is not the slide's
                if st.n_unstable > 1 || (st.n_unstable == 1 && z < 0.9) {
                    continue;
                }
                assert_eq!(
                    ls.is_stable(),
                    st.is_stable(),
                    "d={d} A={ta} S={ts} {:?} gl={}: {ls:?} vs {:?} {:?}",
                    sh.family,
                    sh.gamma_l(),
                    st.verdict,
                    st.zeta_roots
                );
                checked[usize::from(ls.is_stable())] += 1;
            }
        }
    }
    eprintln!("unstable, stable: {checked:?}");
    assert!(checked[0] >= 1 && checked[1] >= 1, "{checked:?}");
}
