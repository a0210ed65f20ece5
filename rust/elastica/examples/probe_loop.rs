use snaprs_elastica::{equilibria, Ends};
use std::f64::consts::PI;
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    for &(ta, ts) in &[(PI, PI), (-PI, PI), (PI, -PI), (-PI, -PI)] {
        let ends = Ends::from_as(a[0], ta, ts).unwrap();
        let eqs = equilibria(ends, 2);
        println!("{ends:?}: {}", eqs.len());
        for s in eqs {
            println!("  {:?} beta={} v={} gl={} res={:?} E={}", s.family, s.beta, s.v, s.gamma_l(), s.residual(), s.energy());
        }
    }
}
