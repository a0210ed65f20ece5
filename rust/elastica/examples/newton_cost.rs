//! Times Newton from every leaf of random points and prints the slowest cases.
use snaprs_elastica::{bracket, newton, Ends};
use std::time::Instant;
fn main() {
    let mut state = 99u64;
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut all = Vec::new();
    for _ in 0..60 {
        let d = 0.95 * rnd();
        let t0 = (rnd() * 2.0 - 1.0) * std::f64::consts::PI;
        let tl = (rnd() * 2.0 - 1.0) * std::f64::consts::PI;
        let ends = Ends::new(d, t0, tl).unwrap();
        for c in bracket::cells(ends, 2, bracket::RESOLUTION) {
            for leaf in c.leaves(ends) {
                let (b, v) = leaf.centre(ends);
                let t = Instant::now();
                let r = newton(leaf.family, ends, b, v);
                let dt = t.elapsed().as_secs_f64() * 1e6;
                all.push((
                    dt,
                    format!(
                        "{ends:?} {:?} seed=({b},{v}) -> {:?}",
                        leaf.family,
                        r.map(|s| (s.beta, s.v))
                    ),
                ));
            }
        }
    }
    let total: f64 = all.iter().map(|a| a.0).sum();
    all.sort_by(|a, b| b.0.total_cmp(&a.0));
    println!(
        "{} newtons, total {:.0} us, median {:.1} us",
        all.len(),
        total,
        all[all.len() / 2].0
    );
    for a in all.iter().take(8) {
        println!("{:.0} us {}", a.0, a.1);
    }
}
