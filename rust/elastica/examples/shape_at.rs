//! One `Shape::at` (what Newton, the cell splits and `follow` build at every iterate), for
//! profilers: the equilibria of random end conditions, their parameters perturbed, built
//! again and again: `cargo run --release -p snaprs-elastica --example shape_at -- [points] [rounds]`.
use snaprs_elastica::{equilibria, Ends, Shape};
use std::time::Instant;

fn main() {
    let a: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (n, rounds) = (
        a.first().copied().unwrap_or(100),
        a.get(1).copied().unwrap_or(20),
    );
    let mut state = 4242u64;
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut params = Vec::new();
    for _ in 0..n {
        let d = rnd();
        let ta = (rnd() * 2.0 - 1.0) * std::f64::consts::PI;
        let ts = (rnd() * 2.0 - 1.0) * std::f64::consts::PI;
        let ends = Ends::new(d, ta - ts, ta + ts).unwrap();
        for sh in equilibria(ends, 2) {
            for j in 0..50 {
                let e = 1e-4 * j as f64;
                params.push((sh.family, ends, sh.beta + e, sh.v * (1.0 + e)));
            }
        }
    }
    let t = Instant::now();
    let mut ok = 0usize;
    for _ in 0..rounds {
        ok += params
            .iter()
            .filter(|&&(f, e, b, v)| Shape::at(f, e, b, v).is_ok())
            .count();
    }
    let calls = (params.len() * rounds) as f64;
    println!(
        "Shape::at: {:.1} ns a call (wall), {ok} of {calls} valid",
        1e9 * t.elapsed().as_secs_f64() / calls
    );
}
