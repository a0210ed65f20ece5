//! Runs the enumerator on a fixed set of random points (for profilers):
//! `cargo run --release -p snaprs-elastica --example profile -- [points]`.
use snaprs_elastica::{equilibria, Ends};
use std::time::Instant;
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(300);
    let mut state = 4242u64;
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let pts: Vec<Ends> = (0..n)
        .map(|_| {
            let d = rnd();
            let t0 = (rnd() * 2.0 - 1.0) * std::f64::consts::PI;
            let tl = (rnd() * 2.0 - 1.0) * std::f64::consts::PI;
            Ends::new(d, t0, tl).unwrap()
        })
        .collect();
    let t = Instant::now();
    let mut count = 0;
    for &e in &pts {
        count += equilibria(e, 2).len();
    }
    let dt = t.elapsed().as_secs_f64();
    println!(
        "{n} points: {:.1} us/pt, {:.2} equilibria/pt",
        1e6 * dt / n as f64,
        count as f64 / n as f64
    );
}
