//! A scan of the type 2 curves and sections over `d` (paper Sect. 4.1-4.3), one thread:
//! `cargo run --release -p snaprs-paths --example type2_scan -- D0 D1 STEP [TOL]`.
//! Per `d` and per curve (`p`, side): the arcs, the red and yellow spots, whether the
//! curve is one arc from `theta_S = 0` to the red spot with `|theta_S|` rising and
//! `|theta_A|` falling along it (the largest gap between points); then the section of the
//! surface at `TOL` (nodes, error) or why it failed (not with `NOSEC` set).
use snaprs_paths::surface::{section, SurfaceOptions};
use snaprs_paths::{snap_curves, CurveOptions, CurveType};
use std::f64::consts::PI;
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (d0, d1, step) = (a[0], a[1], a[2]);
    let tol = a.get(3).copied().unwrap_or(1e-4);
    let n = ((d1 - d0) / step).round() as usize;
    for i in 0..=n {
        let d = ((d0 + step * i as f64) * 1e9).round() / 1e9;
        let t = Instant::now();
        let mut line = format!("d = {d:.3}:");
        for (p, side) in [(0u8, 1.0), (0, -1.0), (1, 1.0), (1, -1.0)] {
            let opts = CurveOptions {
                threads: 1,
                type1: false,
                only_p: Some(p),
                only_side: Some(side),
                ..CurveOptions::default()
            };
            let c = match snap_curves(d, opts) {
                Ok(c) => c,
                Err(e) => {
                    line += &format!(" [p{p}{side:+}: {e}]");
                    continue;
                }
            };
            let cs: Vec<_> = c
                .curves
                .iter()
                .filter(|k| k.kind == CurveType::Two)
                .collect();
            let red = c.red.iter().filter(|s| s.kind == CurveType::Two).count();
            let yellow = c.yellow.iter().filter(|s| s.kind == CurveType::Two).count();
            let mut bad = String::new();
            if cs.len() != 1 {
                bad += &format!(" curves={}", cs.len());
            }
            if let Some(cu) = cs.first() {
                let mut pts = cu.points.clone();
                if pts[0].theta_s.abs() > pts[pts.len() - 1].theta_s.abs() {
                    pts.reverse();
                }
                if pts[0].theta_s != 0.0 {
                    bad += &format!(" start=({:.4},{:.4})", pts[0].theta_a, pts[0].theta_s);
                }
                let l = pts[pts.len() - 1];
                if (l.theta_a.abs() - PI).abs() > 1e-9 {
                    bad += &format!(" end=({:.4},{:.4})", l.theta_a, l.theta_s);
                }
                let mut gap = 0.0f64;
                let mut nonmono = 0;
                for w in pts.windows(2) {
                    gap = gap.max((w[1].theta_a - w[0].theta_a).hypot(w[1].theta_s - w[0].theta_s));
                    if w[1].theta_s.abs() < w[0].theta_s.abs() - 1e-12
                        || w[1].theta_a.abs() > w[0].theta_a.abs() + 1e-12
                    {
                        nonmono += 1;
                    }
                }
                if nonmono > 0 {
                    bad += &format!(" nonmono={nonmono}");
                }
                if gap > 0.08 {
                    bad += &format!(" gap={gap:.3}");
                }
                line += &format!(
                    " [p{p}{side:+}: {} pts red {red} yel {yellow}{}]",
                    pts.len(),
                    if bad.is_empty() { " ok".into() } else { bad }
                );
            } else {
                line += &format!(" [p{p}{side:+}: none]");
            }
        }
        if std::env::var("NOSEC").is_ok() {
            println!("{line} ({:.1} s)", t.elapsed().as_secs_f64());
            continue;
        }
        let so = SurfaceOptions {
            tol,
            landing: false,
            ..SurfaceOptions::default()
        };
        match section(d, CurveType::Two, &so) {
            Ok(s) => {
                line += &format!(
                    " section: X {:.6} nodes {} error {:.1e}",
                    s.x_max,
                    s.points.len(),
                    s.error
                )
            }
            Err(e) => line += &format!(" section: {e}"),
        }
        println!("{line} ({:.1} s)", t.elapsed().as_secs_f64());
    }
}
