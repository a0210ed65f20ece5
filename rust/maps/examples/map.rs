//! Times a map of `|theta_A| - |theta_S|` on `[0, pi]^2` and compares it with the map that
//! enumerates every point: `cargo run --release -p snaprs-maps --example map -- N COARSE
//! THREADS [D] [compare]` (tile size in cells: `TILE`, default 4).

use snaprs_maps::{grid, MapGrid, MapSpec, Plane, PointOptions};
use std::f64::consts::PI;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |k: usize, dflt: &str| args.get(k).cloned().unwrap_or_else(|| dflt.into());
    let n: usize = arg(1, "64").parse().unwrap_or(64);
    let coarse: usize = arg(2, "8").parse().unwrap_or(8);
    let threads: usize = arg(3, "1").parse().unwrap_or(1);
    let d: f64 = arg(4, "0.6").parse().unwrap_or(0.6);
    let tile: usize = std::env::var("TILE")
        .ok()
        .and_then(|t| t.parse().ok())
        .unwrap_or(4);
    let axis: Vec<f64> = (0..n).map(|i| PI * i as f64 / (n - 1) as f64).collect();
    let spec = |coarse| MapSpec {
        grid: MapGrid {
            d,
            plane: Plane::ThetaAThetaS,
            a: axis.clone(),
            b: axis.clone(),
        },
        opts: PointOptions::default(),
        coarse,
    };
    let t = Instant::now();
    let map = grid::run_map(&spec(coarse), tile, threads);
    let dt = t.elapsed().as_secs_f64();
    let mut hist = [0usize; 6];
    let mut warm = 0;
    let cold = map.len();
    for p in &map {
        hist[p.states.len().min(5)] += 1;
        warm += usize::from(p.flags & snaprs_maps::flags::WARM != 0);
    }
    println!(
        "n={n} coarse={coarse} threads={threads}: {dt:.3} s ({:.1} us/point), counts {hist:?}, enumerated {}",
        dt / (n * n) as f64 * 1e6,
        cold - warm
    );
    if args.iter().any(|a| a == "compare") {
        let t = Instant::now();
        let exact = grid::run_map(&spec(1), 4, threads);
        let de = t.elapsed().as_secs_f64();
        let diff = map
            .iter()
            .zip(&exact)
            .filter(|(a, b)| a.signature() != b.signature())
            .count();
        println!("every point enumerated: {de:.3} s; {diff} points differ");
    }
}
