//! Follows a stable state along a straight path in `(d, theta_A, theta_S)` and prints its
//! steps (with `ALL=1`), its events and how it ended:
//! `cargo run --release -p snaprs-paths --example events -- D TA0 TS0 TA1 TS1 M P [BRANCH]`
//! (the start: the stable state at the path's start with `m` inflection points and
//! curvature sign `p` at `s = 0`; `M = 9`: the non-inflectional one).
use snaprs_elastica::{equilibria, Ends, Family};
use snaprs_paths::{critical_of, follow_branch, FollowOptions, Path};
use snaprs_stability::judge;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (d, ta0, ts0, ta1, ts1, m, p, branch) = match a[..] {
        [d, ta0, ts0, ta1, ts1, m, p] => (d, ta0, ts0, ta1, ts1, m as u32, p as u8, 0),
        [d, ta0, ts0, ta1, ts1, m, p, b] => (d, ta0, ts0, ta1, ts1, m as u32, p as u8, b as usize),
        _ => (0.4, -2.5, 0.0, 2.5, 0.0, 1, 0, 0),
    };
    let path = Path::from_as(&[(d, ta0, ts0), (d, ta1, ts1)]).unwrap();
    let start = equilibria(Ends::from_as(d, ta0, ts0).unwrap(), 2)
        .into_iter()
        .find(|s| {
            let family = if m == 9 {
                s.family == Family::NonInflectional
            } else {
                s.inflections() == m && s.p() == Ok(p)
            };
            family && judge(s, Default::default()).is_ok_and(|j| j.stable)
        })
        .expect("a stable start of that m and p");
    let opts = FollowOptions {
        branch,
        ..FollowOptions::default()
    };
    let b = follow_branch(&path, &start, opts).unwrap();
    if std::env::var("ALL").is_ok() {
        for s in &b.steps {
            let (m0, ml) = s.shape.end_moments().unwrap();
            let e = s.shape.ends;
            println!(
                "tau {:.9} A {:.8} S {:.8} m {} p {:?} M0 {m0:+.6} Ml {ml:+.6} E {:.6} stable {}",
                s.tau,
                e.theta_a(),
                e.theta_s(),
                s.shape.inflections(),
                s.shape.p(),
                s.shape.energy(),
                s.stable
            );
        }
    }
    for e in &b.events {
        let (m0, ml) = e.after.end_moments().unwrap();
        println!(
            "{:?} at tau {:.12} (theta_A {:.8}, theta_S {:.8}): {:?} -> {:?} (M0 {m0:+.4}, Ml {ml:+.4}), {} branches",
            e.kind,
            e.tau,
            e.before.ends.theta_a(),
            e.before.ends.theta_s(),
            e.before.family,
            e.after.family,
            e.branches.len()
        );
    }
    println!("{:?}", b.end);
    if let Some((tc, c)) = critical_of(&path, &b) {
        println!(
            "critical at tau {tc:.12}: theta_A {:.10}, theta_S {:.10}, m {}",
            c.ends.theta_a(),
            c.ends.theta_s(),
            c.inflections()
        );
    }
}
