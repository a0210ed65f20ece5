//! Lists the points of a map of `theta_A`, `theta_S` on `[A0, A1] x [S0, S1]` (default
//! `[0, pi]^2`) at end distance `d` where every point enumerated afresh is flagged `MISSED`
//! or `UNRESOLVED`: `cargo run --release -p snaprs-maps --example missed -- D N [A0 A1 S0 S1]`.

use snaprs_elastica::Ends;
use snaprs_maps::{flags, point, PointOptions};
use std::f64::consts::PI;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let d = a.first().copied().unwrap_or(0.9);
    let n = a.get(1).map_or(48, |&x| x as usize);
    let (a0, a1, s0, s1) = match a.get(2..6) {
        Some(e) => (e[0], e[1], e[2], e[3]),
        None => (0.0, PI, 0.0, PI),
    };
    let opts = PointOptions::default();
    let at = |x0: f64, x1: f64, i: usize| x0 + (x1 - x0) * i as f64 / (n - 1).max(1) as f64;
    let (mut missed, mut unresolved) = (0, 0);
    for j in 0..n {
        let ts = at(s0, s1, j);
        let frame = point::frame(d, ts, &opts);
        for i in 0..n {
            let ta = at(a0, a1, i);
            let Ok(ends) = Ends::from_as(d, ta, ts) else {
                continue;
            };
            let p = point::cold_framed(ends, &frame, &opts);
            if p.flags & flags::MISSED != 0 {
                missed += 1;
                println!(
                    "MISSED d={d} theta_A={ta:.17} theta_S={ts:.17} flags={}",
                    p.flags
                );
            } else if p.flags & flags::UNRESOLVED != 0 {
                unresolved += 1;
            }
        }
    }
    println!("d={d} n={n}: {missed} missed, {unresolved} unresolved");
}
