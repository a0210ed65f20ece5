use snaprs_elastica::{equilibria, seeded, Ends};
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let ends = Ends::from_as(a[0], a[1], a[2]).unwrap();
    println!("{ends:?}");
    for (name, set) in [("fast", equilibria(ends, 2)), ("seeded", seeded(ends, 2))] {
        for s in set {
            let (m0, ml) = s.end_moments().unwrap();
            println!(
                "{name} {:?} beta={:.17} v={:.17} E={:.12} M0={:.3e} Ml={:.3e} r={:?} gl={:.4}",
                s.family,
                s.beta,
                s.v,
                s.energy(),
                m0,
                ml,
                s.residual(),
                s.gamma_l()
            );
        }
    }
}
