//! The Galerkin cross-check against the scan's verdict for the equilibria with
//! `gl_min < gamma l <= gl_max` at `d` on an `n x n` grid of `(theta_A, theta_S)`:
//! `cargo run --release -p snaprs-stability --example galerkin_vs_scan -- 0.9 8 25 200`.
use snaprs_elastica::{equilibria, Ends};
use snaprs_stability::{galerkin, stability, GalerkinOptions, ScanOptions};
use std::f64::consts::PI;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let a: Vec<f64> = args.iter().filter_map(|s| s.parse().ok()).collect();
    let verbose = args.len() > 4;
    let (d, n, lo, hi) = (a[0], a[1] as usize, a[2], a[3]);
    let (mut agree, mut total) = (0, 0);
    for i in 0..n {
        for j in 0..n {
            let ta = -PI + 2.0 * PI * (i as f64 + 0.5) / n as f64;
            let ts = -PI + 2.0 * PI * (j as f64 + 0.5) / n as f64;
            for sh in equilibria(Ends::from_as(d, ta, ts).unwrap(), 4) {
                let gl = sh.gamma_l();
                if gl <= lo || gl > hi {
                    continue;
                }
                let st = stability(&sh, ScanOptions::default(), None).unwrap();
                let g = galerkin(&sh, GalerkinOptions::default()).unwrap();
                total += 1;
                let ok = st.n_unstable == g.morse_index
                    || st.zeta_roots.iter().any(|z| (z - 1.0).abs() < 1e-3);
                agree += usize::from(ok);
                if !ok || verbose {
                    println!(
                        "{} gl={gl:.1} {:?}: scan n={} roots={:?} | galerkin morse={} low={:?}",
                        if ok { "ok" } else { "DIFFER" },
                        sh.family,
                        st.n_unstable,
                        st.zeta_roots,
                        g.morse_index,
                        &g.eigenvalues[..3]
                    );
                }
            }
        }
    }
    println!("d={d}: {agree} of {total} agree");
}
