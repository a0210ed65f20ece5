//! Prints the counting function of the equilibria at given ends:
//! `cargo run --release -p snaprs-stability --example counts -- D THETA0 THETAL`.
use snaprs_elastica::{equilibria, Ends};
use snaprs_stability::{count_below, stability, Profile, ScanOptions};

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let ends = Ends::new(a[0], a[1], a[2]).unwrap();
    for sh in equilibria(ends, 2) {
        let p = Profile::new(&sh, None).unwrap();
        let c: Vec<_> = [0.5, 0.9, 0.999, 1.001, 1.1]
            .iter()
            .map(|&z| count_below(&p, z))
            .collect();
        let st = stability(&sh, ScanOptions::default(), None).unwrap();
        println!(
            "{:?} gl={:.1} n={} counts {:?} roots {:?} evals {}",
            sh.family,
            sh.gamma_l(),
            p.n,
            c,
            st.zeta_roots,
            st.scan.evaluations
        );
    }
}
