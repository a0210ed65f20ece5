//! The reduced energy along the slide of a loop between straight tails
//! (`snaprs_stability::slide`) at `theta_A`, `theta_S`, `d` for every equilibrium with one:
//! `cargo run --release -p snaprs-stability --example slide -- D THETA_A THETA_S`.

use snaprs_elastica::{equilibria, Ends};
use snaprs_stability::{loop_slide, stability, ScanOptions};

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (d, ta, ts) = (a[0], a[1], a[2]);
    let ends = Ends::from_as(d, ta, ts).expect("ends");
    for sh in equilibria(ends, 2) {
        let slide = loop_slide(&sh);
        let st = stability(&sh, ScanOptions::default(), None);
        println!(
            "{:?} gamma_l={} beta={} v={} k'^2={:e}\n  slide={slide:?}\n  verdict={:?}",
            sh.family,
            sh.gamma_l(),
            sh.beta,
            sh.v,
            sh.modulus.kc2,
            st.as_ref()
                .map(|s| (s.verdict, s.zeta_roots.clone(), s.critical_stable))
        );
        if let Some(sl) = slide {
            let g = sh.gamma_l();
            let lead = 64.0
                * g.powi(3)
                * ((-2.0 * g * sl.centre).exp() + (-2.0 * g * (1.0 - sl.centre)).exp());
            println!("  64 gamma^3 (e^-2gL1 + e^-2gL2) = {lead:e}");
        }
    }
}
