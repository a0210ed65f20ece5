//! The landing of the snap of a buckled strip along a straight path in `theta_S`:
//! `cargo run --release -p snaprs-paths --example landing -- D TA TS1 P [N] [DIR]` (the path
//! `theta_S: 0 -> TS1` at `theta_A = TA`), or `... -- D TA0 TS0 TA1 TS1 P N DIR` (the path
//! `(0, 0) -> (TA0, TS0) -> (TA1, TS1)` in `(theta_A, theta_S)`).
use snaprs_elastica::{equilibria, Family};
use snaprs_paths::{
    critical_of, follow_branch, landing, snap_type, FollowOptions, LandingOptions, Path,
};
use snaprs_stability::{judge, ScanOptions};
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (path, p, n, dir) = match a[..] {
        [d, ta0, ts0, ta1, ts1, p, n, dir] => (
            Path::from_as(&[(d, 0.0, 0.0), (d, ta0, ts0), (d, ta1, ts1)]).unwrap(),
            p as u8,
            n as usize,
            dir as i8,
        ),
        [d, ta, ts1, p, ..] => (
            Path::from_as(&[(d, ta, 0.0), (d, ta, ts1)]).unwrap(),
            p as u8,
            a.get(4).map_or(128, |x| *x as usize),
            a.get(5).map_or(1, |x| *x as i8),
        ),
        _ => (
            Path::from_as(&[(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]).unwrap(),
            0,
            128,
            1,
        ),
    };
    let d = path.at(0.0).d;
    let start = equilibria(path.at(0.0), 2)
        .into_iter()
        .filter(|s| s.family == Family::Inflectional { m: 2, p })
        .find(|s| judge(s, ScanOptions::default()).is_ok_and(|j| j.stable))
        .expect("a stable buckled shape");
    let b = follow_branch(&path, &start, FollowOptions::default()).unwrap();
    println!("end {:?}", b.end);
    let Some((tc, crit)) = critical_of(&path, &b) else {
        println!("no critical point");
        return;
    };
    let xy = crit.xy(1.0).unwrap();
    println!(
        "critical tau {tc} theta_A {} theta_S {} {:?} p {:?} E {} xy(1) {xy:?} (d {d})",
        crit.ends.theta_a(),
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
        enumerate: std::env::var("ENUMERATE").is_ok(),
        ..LandingOptions::default()
    };
    let reps: usize = std::env::var("BENCH")
        .ok()
        .and_then(|x| x.parse().ok())
        .unwrap_or(1);
    let t = Instant::now();
    let mut l = landing(&crit, opts);
    for _ in 1..reps {
        l = landing(&crit, opts);
    }
    let dt = t.elapsed().as_secs_f64() * 1e3 / reps as f64;
    match l {
        Ok(l) => {
            println!(
                "landing {:?} p {:?} mean-rotation jump {:.4} E {} release {} (discrete {}), travel {:.4}, err {:.3e}, it {}, push {}, side {} tie {} newton {} type {:?}; {dt:.2} ms",
                l.shape.family,
                l.shape.p(),
                snaprs_paths::mean_rotation(&l.shape).unwrap() - snaprs_paths::mean_rotation(&crit).unwrap(),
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
