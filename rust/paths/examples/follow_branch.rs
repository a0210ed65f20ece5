//! Follows the two buckled shapes along a path in `(d, theta_A, theta_S)` and prints where
//! each snaps: `cargo run --release -p snaprs-paths --example follow_branch -- D TA0 TS0 TA1 TS1`.
use snaprs_elastica::{equilibria, Ends, Family};
use snaprs_paths::{critical_point, follow_branch, End, FollowOptions, Path};
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (d, ta0, ts0, ta1, ts1) = match a[..] {
        [d, ta0, ts0, ta1, ts1] => (d, ta0, ts0, ta1, ts1),
        _ => (0.5, 0.1, 0.0, 0.1, 1.5),
    };
    let path = Path::from_as(&[(d, ta0, ts0), (d, ta1, ts1)]).unwrap();
    let start_ends = Ends::from_as(d, ta0, ts0).unwrap();
    for sh in equilibria(start_ends, 2) {
        if !matches!(sh.family, Family::Inflectional { m: 2, .. }) {
            continue;
        }
        let t = Instant::now();
        let b = follow_branch(&path, &sh, FollowOptions::default());
        let dt = t.elapsed().as_secs_f64() * 1e3;
        match b {
            Ok(b) => {
                let last = b.steps.last().unwrap();
                let e = path.at(last.tau);
                println!(
                    "{:?} p={:?}: {} steps, {:?}, theta_S there {:.12}, {dt:.2} ms",
                    sh.family,
                    sh.p(),
                    b.steps.len(),
                    b.end,
                    e.theta_s()
                );
                if let End::Snap { tau, .. } = b.end {
                    let t = Instant::now();
                    let c = critical_point(&path, &last.shape, tau);
                    let dt = t.elapsed().as_secs_f64() * 1e3;
                    match c {
                        Some((tc, _)) => println!(
                            "  direct: tau* = {tc:.13} (bisection {tau:.13}, diff {:.1e}), {dt:.2} ms",
                            tc - tau
                        ),
                        None => println!("  direct: no convergence ({dt:.2} ms)"),
                    }
                }
            }
            Err(e) => println!("{:?}: {e} ({dt:.2} ms)", sh.family),
        }
    }
}
