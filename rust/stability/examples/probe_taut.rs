//! Probe: the equilibria under high load at `d` on an `n x n` grid of `(theta_A, theta_S)`,
//! with their verdicts: `cargo run --release -p snaprs-stability --example probe_taut -- 0.99 12`.
use snaprs_elastica::{equilibria, Ends};
use snaprs_stability::{stability, ScanOptions};
use std::f64::consts::PI;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let d = a.first().copied().unwrap_or(0.99);
    let n = a.get(1).map_or(12, |x| *x as usize);
    let glmin = a.get(2).copied().unwrap_or(100.0);
    for i in 0..n {
        for j in 0..n {
            let ta = -PI + 2.0 * PI * (i as f64 + 0.5) / n as f64;
            let ts = -PI + 2.0 * PI * (j as f64 + 0.5) / n as f64;
            let ends = Ends::from_as(d, ta, ts).unwrap();
            for sh in equilibria(ends, 2) {
                let gl = sh.gamma_l();
                if gl < glmin {
                    continue;
                }
                let st = stability(&sh, ScanOptions::default(), None);
                match st {
                    Ok(st) => println!(
                        "ta={ta:.3} ts={ts:.3} {:?} v={:.2} gl={gl:.1}: {:?} roots={:?} var={:?} cs={:?} steps={}",
                        sh.family, sh.v, st.verdict, st.zeta_roots, st.variations, st.critical_stable, st.scan.steps
                    ),
                    Err(e) => println!("ta={ta:.3} ts={ts:.3} {:?} v={:.2} gl={gl:.1}: ERR {e}", sh.family, sh.v),
                }
            }
        }
    }
}
