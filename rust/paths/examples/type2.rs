//! The type 2 snap curves at one `d`, timed, with their red spots and per-point states:
//! `cargo run --release -p snaprs-paths --example type2 -- D [P SIDE]`
//! (`TYPE2_DUMP=1`: every traced point on stderr: theta_A, theta_S, family, v, end moments).
use snaprs_paths::{snap_curves, CurveOptions, CurveType};
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let d = a.first().copied().unwrap_or(0.85);
    let opts = CurveOptions {
        threads: 1,
        type1: false,
        only_p: a.get(1).map(|&p| p as u8),
        only_side: a.get(2).copied(),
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
    let n2 = c.curves.iter().filter(|k| k.kind == CurveType::Two).count();
    let nred = c.red.iter().filter(|k| k.kind == CurveType::Two).count();
    println!("d = {d}: {n2} type 2 curves, {nred} red spots in {dt:.3} s on 1 thread");
    for cu in &c.curves {
        let (f, l) = (cu.points.first().unwrap(), cu.points.last().unwrap());
        println!(
            "  {:?} p={} {} points: ({:.6}, {:.6}) .. ({:.6}, {:.6})",
            cu.kind,
            cu.p,
            cu.points.len(),
            f.theta_a,
            f.theta_s,
            l.theta_a,
            l.theta_s
        );
        if std::env::var("TYPE2_DUMP").is_ok() {
            for q in &cu.points {
                let m = q.shape.end_moments().unwrap_or((f64::NAN, f64::NAN));
                let r = q.shape.residual();
                eprintln!(
                    "{:.9} {:.9} {:?} beta={:.6} v={:.4} M0={:.2e} Ml={:.2e} r={:.1e}",
                    q.theta_a,
                    q.theta_s,
                    q.shape.family,
                    q.shape.beta,
                    q.shape.v,
                    m.0,
                    m.1,
                    r[0].abs().max(r[1].abs())
                );
            }
        }
    }
    for s in c.red.iter().filter(|k| k.kind == CurveType::Two) {
        println!(
            "  red p={}: ({:.9}, {:.9}) {:?} v={:.3}",
            s.p, s.point.theta_a, s.point.theta_s, s.point.shape.family, s.point.shape.v
        );
    }
}
