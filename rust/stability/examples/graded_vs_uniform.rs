//! The verdict on the graded grid against the uniform grid's (Numerov, `det A`) for every
//! equilibrium with `gl_min < gamma l <= 1024` at `d` on an `n x n` grid of `(theta_A,
//! theta_S)`: `cargo run --release -p snaprs-stability --example graded_vs_uniform -- 0.99 8 100`.
//! With `gamma l > 1024`, the graded grid against one twice as fine.
use snaprs_elastica::{equilibria, Ends};
use snaprs_stability::graded::stability_graded;
use snaprs_stability::grid::{graded_nodes, graded_nodes_with};
use snaprs_stability::{stability, Profile, ScanOptions};
use std::f64::consts::PI;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let d = a.first().copied().unwrap_or(0.99);
    let n = a.get(1).map_or(8, |x| *x as usize);
    let glmin = a.get(2).copied().unwrap_or(100.0);
    let (mut same, mut differ, mut total) = (0, 0, 0);
    for i in 0..n {
        for j in 0..n {
            let ta = -PI + 2.0 * PI * (i as f64 + 0.5) / n as f64;
            let ts = -PI + 2.0 * PI * (j as f64 + 0.5) / n as f64;
            let ends = Ends::from_as(d, ta, ts).unwrap();
            for sh in equilibria(ends, 2) {
                let gl = sh.gamma_l();
                if gl <= glmin {
                    continue;
                }
                total += 1;
                let reference = if gl <= 1024.0 {
                    stability(&sh, ScanOptions::default(), None)
                } else {
                    Profile::at_nodes(&sh, graded_nodes_with(&sh, 24.0).unwrap())
                        .and_then(|p| stability_graded(&sh, p, None))
                };
                let graded = Profile::at_nodes(&sh, graded_nodes(&sh).unwrap())
                    .and_then(|p| stability_graded(&sh, p, None));
                match (reference, graded) {
                    (Ok(r), Ok(g)) => {
                        let agree = r.is_stable() == g.is_stable() && r.n_unstable == g.n_unstable;
                        if agree {
                            same += 1
                        } else {
                            differ += 1
                        }
                        if !agree || a.get(3).is_some() {
                            println!(
                                "{} ta={ta:.3} ts={ts:.3} {:?} gl={gl:.1}: ref {:?} {:?} n={} cs={:?} | graded {:?} {:?} n={} cs={:?} var={:?} steps {}",
                                if agree { "ok" } else { "DIFFER" },
                                sh.family, r.verdict, r.zeta_roots, r.n_unstable, r.critical_stable,
                                g.verdict, g.zeta_roots, g.n_unstable, g.critical_stable, g.variations, g.scan.steps
                            );
                        }
                    }
                    (r, g) => println!(
                        "ERR ta={ta:.3} ts={ts:.3} gl={gl:.1} {:?} {:?}",
                        r.err(),
                        g.err()
                    ),
                }
            }
        }
    }
    println!("d={d}: {total} equilibria, {same} agree, {differ} differ");
}
