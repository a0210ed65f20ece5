//! Prints every equilibrium found for `d theta_0 theta_l [m_max]` given on the command
//! line: `cargo run --release -p snaprs-elastica --example solve -- 0.6 0.3 -0.5`
//! (`SNAPRS_SEEDED=1`: with the brute-force seed-grid enumerator).
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    if a.len() < 3 {
        eprintln!("usage: solve d theta_0 theta_l [m_max]");
        std::process::exit(2);
    }
    let ends = match snaprs_elastica::Ends::new(a[0], a[1], a[2]) {
        Ok(e) => e,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let m_max = a.get(3).map_or(2, |m| *m as u32);
    let seeded = std::env::var("SNAPRS_SEEDED").is_ok_and(|v| v == "1");
    let found = if seeded {
        snaprs_elastica::seeded(ends, m_max)
    } else {
        snaprs_elastica::equilibria(ends, m_max)
    };
    for sh in found {
        println!(
            "{:?} beta={:.12} k={:.15} gamma_l={:.6} energy={:.9} residual={:?}",
            sh.family,
            sh.beta,
            sh.k,
            sh.gamma_l(),
            sh.energy(),
            sh.residual()
        );
    }
}
