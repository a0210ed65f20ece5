//! Both snap curves (type 1 and 2, both p) at one `d`, timed:
//! `cargo run --release -p snaprs-paths --example curves -- D POINTS THREADS [CHECK]`
//! (`CHECK = 0`: no stability check at the traced points).
use snaprs_paths::{snap_curves, CurveOptions};
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let d = a.first().copied().unwrap_or(0.5);
    let points = a.get(1).copied().unwrap_or(500.0) as usize;
    let threads = a.get(2).copied().unwrap_or(2.0) as usize;
    let check_stable = a.get(3).is_none_or(|&c| c != 0.0);
    let opts = CurveOptions {
        points,
        threads,
        check_stable,
        ..CurveOptions::default()
    };
    let t = Instant::now();
    let c = snap_curves(d, opts);
    let dt = t.elapsed().as_secs_f64();
    let c = match c {
        Ok(c) => c,
        Err(e) => {
            println!("d = {d}: {e} ({dt:.3} s)");
            return;
        }
    };
    println!(
        "d = {d}: {} curves in {dt:.3} s on {threads} threads",
        c.curves.len()
    );
    for cu in &c.curves {
        let (f, l) = (cu.points.first().unwrap(), cu.points.last().unwrap());
        let smax = cu
            .points
            .iter()
            .map(|q| q.theta_s.abs())
            .fold(0.0, f64::max);
        let amax = cu
            .points
            .iter()
            .map(|q| q.theta_a.abs())
            .fold(0.0, f64::max);
        println!(
            "  {:?} p={} {} points: ({:.6}, {:.6}) .. ({:.6}, {:.6}), max|theta_A| {:.6} ({:.4} pi), max|theta_S| {:.6}",
            cu.kind, cu.p, cu.points.len(), f.theta_a, f.theta_s, l.theta_a, l.theta_s, amax, amax / std::f64::consts::PI, smax
        );
    }
    if let Ok(which) = std::env::var("CURVES_DUMP") {
        for cu in &c.curves {
            if format!("{:?}{}", cu.kind, cu.p) == which {
                for q in &cu.points {
                    eprintln!(
                        "{:.9} {:.9} {:?} v={:.4}",
                        q.theta_a, q.theta_s, q.shape.family, q.shape.v
                    );
                }
            }
        }
    }
    for (name, spots) in [("red", &c.red), ("yellow", &c.yellow)] {
        for s in spots.iter() {
            let m = s.point.shape.end_moments().unwrap_or((f64::NAN, f64::NAN));
            println!(
                "  {name} {:?} p={}: ({:.9}, {:.9}) {:?} M0={:.2e} Ml={:.2e}",
                s.kind, s.p, s.point.theta_a, s.point.theta_s, s.point.shape.family, m.0, m.1
            );
        }
    }
}
