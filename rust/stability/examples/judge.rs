//! Judges every equilibrium of `d theta_0 theta_l [m_max]` by the det A scan and by
//! Galerkin: `cargo run --release -p snaprs-stability --example judge -- 0.6 0 0`.
use snaprs_elastica::{equilibria, Ends};
use snaprs_stability::{stability, GalerkinOptions, ScanOptions};
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    if a.len() < 3 {
        eprintln!("usage: judge d theta_0 theta_l [m_max]");
        std::process::exit(2);
    }
    let ends = Ends::new(a[0], a[1], a[2]).unwrap();
    let m_max = a.get(3).map_or(2, |m| *m as u32);
    for sh in equilibria(ends, m_max) {
        let t = Instant::now();
        let st = stability(&sh, ScanOptions::default(), None);
        let dt = t.elapsed().as_secs_f64() * 1e6;
        let count = snaprs_stability::Profile::new(&sh, None)
            .ok()
            .and_then(|p| snaprs_stability::count_below(&p, 1.0));
        let fine = snaprs_stability::Profile::new(&sh, Some(8192))
            .ok()
            .and_then(|p| snaprs_stability::count_below(&p, 1.0));
        print!("count N(1)={count:?} (fine {fine:?}) ");
        let t = Instant::now();
        let g = snaprs_stability::galerkin(&sh, GalerkinOptions::default());
        let dg = t.elapsed().as_secs_f64() * 1e6;
        match (st, g) {
            (Ok(st), Ok(g)) => println!(
                "{:?} E={:.6} gl={:.3}: {:?} roots={:?} n_unstable={} ({} evals, {} steps, {dt:.0} us) | galerkin morse={} min={:.6} ({dg:.0} us)",
                sh.family,
                sh.energy(),
                sh.gamma_l(),
                st.verdict,
                st.zeta_roots,
                st.n_unstable,
                st.scan.evaluations,
                st.scan.steps,
                g.morse_index,
                g.min_eigenvalue()
            ),
            (a, b) => println!("{:?}: {:?} {:?}", sh.family, a.err(), b.err()),
        }
    }
}
