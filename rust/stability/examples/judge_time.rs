//! CPU time of `judge` over the equilibria of the `d` plane (`n x n`):
//! `cargo run --release -p snaprs-stability --example judge_time -- 0.99 8`.
use snaprs_elastica::{equilibria, Ends};
use snaprs_stability::{judge, ScanOptions};
use std::f64::consts::PI;
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (d, n) = (a[0], a[1] as usize);
    let mut shapes = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let ta = -PI + 2.0 * PI * (i as f64 + 0.5) / n as f64;
            let ts = -PI + 2.0 * PI * (j as f64 + 0.5) / n as f64;
            shapes.extend(equilibria(Ends::from_as(d, ta, ts).unwrap(), 2));
        }
    }
    let t = Instant::now();
    let stable = shapes
        .iter()
        .filter(|s| judge(s, ScanOptions::default()).is_ok_and(|j| j.stable))
        .count();
    println!(
        "{} equilibria, {stable} stable, {:.1} ms each",
        shapes.len(),
        t.elapsed().as_secs_f64() * 1e3 / shapes.len() as f64
    );
}
