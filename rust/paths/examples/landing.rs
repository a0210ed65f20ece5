//! The landing of the snap of a buckled strip along a straight path in `theta_S`:
//! `cargo run --release -p snaprs-paths --example landing -- D TA TS1 P [N] [DIR]`.
use snaprs_elastica::{equilibria, Family};
use snaprs_paths::{critical_of, follow, landing, snap_type, FollowOptions, LandingOptions, Path};
use snaprs_stability::{judge, ScanOptions};
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (d, ta, ts1, p) = match a[..] {
        [d, ta, ts1, p, ..] => (d, ta, ts1, p as u8),
        _ => (0.5, 0.1, 1.5, 0),
    };
    let n = a.get(4).map_or(128, |x| *x as usize);
    let dir = a.get(5).map_or(1, |x| *x as i8);
    let path = Path::from_as(&[(d, ta, 0.0), (d, ta, ts1)]).unwrap();
    let start = equilibria(path.at(0.0), 2)
        .into_iter()
        .filter(|s| s.family == Family::Inflectional { m: 2, p })
        .find(|s| judge(s, ScanOptions::default()).is_ok_and(|j| j.stable))
        .expect("a stable buckled shape");
    let b = follow(&path, &start, FollowOptions::default()).unwrap();
    println!("end {:?}", b.end);
    let Some((tc, crit)) = critical_of(&path, &b) else {
        println!("no critical point");
        return;
    };
    let xy = crit.xy(1.0).unwrap();
    println!(
        "critical tau {tc} theta_S {} {:?} p {:?} E {} xy(1) {xy:?} (d {d})",
        crit.ends.theta_s(),
        crit.family,
        crit.p(),
        crit.energy()
    );
    if std::env::var("TIMING").is_ok() {
        timing(&crit);
    }
    let opts = LandingOptions {
        segments: n,
        direction: dir,
        enumerate: std::env::var("NEWTON_ONLY").is_err(),
        ..LandingOptions::default()
    };
    let t = Instant::now();
    let l = landing(&crit, opts);
    let dt = t.elapsed().as_secs_f64() * 1e3;
    match l {
        Ok(l) => {
            println!(
                "landing {:?} p {:?} E {} release {} (discrete {}), travel {:.4}, err {:.3e}, it {}, push {}, side {} tie {} newton {} type {:?}; {dt:.2} ms",
                l.shape.family,
                l.shape.p(),
                l.shape.energy(),
                l.energy_release,
                l.discrete_release,
                l.descent_distance,
                l.discretisation_error,
                l.iterations,
                l.push,
                l.side,
                l.tie,
                l.from_newton,
                snap_type(&crit, &l.shape)
            );
        }
        Err(e) => println!("error: {e} ({dt:.2} ms)"),
    }
}

#[allow(dead_code)]
fn timing(crit: &snaprs_elastica::Shape) {
    let t = Instant::now();
    let eq = equilibria(crit.ends, 2);
    let t1 = t.elapsed().as_secs_f64() * 1e3;
    let t = Instant::now();
    let st: Vec<bool> = eq
        .iter()
        .map(|s| judge(s, ScanOptions::default()).is_ok_and(|j| j.stable))
        .collect();
    let t2 = t.elapsed().as_secs_f64() * 1e3;
    for (s, st) in eq.iter().zip(&st) {
        println!(
            "  {:?} E {:.10} beta {:.6} v {:.6} stable {st}",
            s.family,
            s.energy(),
            s.beta,
            s.v
        );
    }
    println!(
        "beta {:e}; {} equilibria in {t1:.2} ms, judged in {t2:.2} ms: {st:?}",
        crit.beta,
        eq.len()
    );
}
