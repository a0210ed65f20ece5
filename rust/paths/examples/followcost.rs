//! Where the time of one path with a snap goes (the benchmark path of `python -m
//! snaprs.bench paths`: d = 0.5, theta_A 0 -> 0.1, then theta_S 0 -> 1.3, p = 0):
//! `cargo run --release -p snaprs-paths --example followcost [-- DS]`.
use snaprs_elastica::{equilibria, Ends, Family};
use snaprs_paths::{
    critical_of, follow, follow_branch, landing, FollowOptions, LandingOptions, Path,
};
use std::time::Instant;

fn main() {
    let ds: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0 / 64.0);
    let d = 0.5;
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 0.1, 0.0), (d, 0.1, 1.3)]).unwrap();
    let start = equilibria(Ends::new(d, 0.0, 0.0).unwrap(), 2)
        .into_iter()
        .find(|s| s.family == Family::Inflectional { m: 2, p: 0 })
        .unwrap();
    let opts = FollowOptions {
        max_step: ds,
        ..FollowOptions::default()
    };
    let time = |label: &str, f: &mut dyn FnMut()| {
        let n = 20;
        let t = Instant::now();
        for _ in 0..n {
            f();
        }
        println!(
            "{label:<40} {:8.3} ms",
            t.elapsed().as_secs_f64() * 1e3 / n as f64
        );
    };
    let b = follow_branch(&path, &start, opts).unwrap();
    println!("{} steps, {:?}", b.steps.len(), b.end);
    time("follow_branch to the snap (bisection, direct)", &mut || {
        follow_branch(&path, &start, opts).unwrap();
    });
    let (_, crit) = critical_of(&path, &b).unwrap();
    time("landing", &mut || {
        landing(&crit, LandingOptions::default()).unwrap();
    });
    time("enumeration at one end condition", &mut || {
        equilibria(crit.ends, 2);
    });
    time("follow (the whole path, through the snap)", &mut || {
        follow(&path, &start, opts, LandingOptions::default()).unwrap();
    });
}
