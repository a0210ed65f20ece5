//! Lists the bracketing cells, their leaves and the Newton result from each, for one
//! point: `cargo run --release -p snaprs-elastica --example cells -- d theta_0 theta_l`.
use snaprs_elastica::{bracket, newton, Ends};
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let ends = Ends::new(a[0], a[1], a[2]).unwrap();
    for c in bracket::cells(ends, 2, bracket::RESOLUTION) {
        let (b, v) = c.centre(ends);
        let r = newton(c.family, ends, b, v);
        println!(
            "{:?} seeds {:?} -> {:?}",
            c.family,
            c.corner_seeds(ends),
            r.map(|s| (s.beta, s.v, s.energy()))
        );
        for l in c.leaves(ends) {
            let (b, v) = l.centre(ends);
            let r = newton(l.family, ends, b, v);
            println!(
                "    leaf {:?} -> {:?}",
                l.corner_seeds(ends),
                r.map(|s| (s.beta, s.v, s.energy()))
            );
        }
    }
}
