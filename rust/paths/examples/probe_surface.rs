use snaprs_paths::surface::{chebyshev::evaluate, param, section, SurfaceOptions};
use snaprs_paths::CurveType;
use std::time::Instant;
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let d = a[0];
    let kind = if a[1] == 1.0 { CurveType::One } else { CurveType::Two };
    let tol = a[2];
    let opts = SurfaceOptions { tol, landing: a.get(3).is_some_and(|&x| x != 0.0), ..SurfaceOptions::default() };
    let t = Instant::now();
    let s = section(d, kind, &opts);
    let dt = t.elapsed().as_secs_f64();
    let s = match s { Ok(s) => s, Err(e) => { println!("d={d} err {e} {dt:.3}s"); return; } };
    println!("d={d} n={} X={:.10} err={:.2e} gerr={:.2e} {dt:.3}s landed={}", s.points.len() - 1, s.x_max, s.error, s.g_error,
      s.points.iter().filter(|p| p.landing.is_some()).count());
    let c: Vec<String> = s.coefficients.iter().map(|c| format!("{:.1e}", c)).collect();
    println!(" coef {}", c.join(" "));
    // held back: a finer section
    let fine = section(d, kind, &SurfaceOptions { nodes_min: 2 * (s.points.len() - 1), nodes_max: 2 * (s.points.len() - 1), landing: false, ..opts }).unwrap();
    let mut worst: f64 = 0.0;
    for p in fine.points.iter().skip(1).step_by(2) {
        let (_, v) = param::from_plane(kind, p.theta_a, p.theta_s);
        let g = evaluate(&s.coefficients, p.z);
        let e = (param::value_of(kind, g) - v).abs();
        worst = worst.max(e);
    }
    println!(" held-back max err {worst:.2e} (estimate {:.2e})", s.error);
}
