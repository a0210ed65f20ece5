//! The states with null curvature at both ends at `theta_S = 0` (Sect. 4.3): where the
//! one on the reversed resultant (`beta = pi`, the type 2 yellow spot) stops being stable,
//! found by bisection in `d` (the paper: `d = 0.369`).
//! `cargo run --release -p snaprs-paths --example nullmoment`
use snaprs_paths::curves::null_moment_state;
use snaprs_stability::{judge, ScanOptions};

fn stable(d: f64, upper: bool) -> Option<bool> {
    let q = null_moment_state(d, upper, 1.0, 1)?;
    judge(&q.shape, ScanOptions::default())
        .ok()
        .map(|j| j.stable)
}

fn main() {
    for d in [0.02, 0.05, 0.2, 0.4, 0.6, 0.95, 0.98] {
        for upper in [false, true] {
            if let Some(q) = null_moment_state(d, upper, 1.0, 1) {
                let j = judge(&q.shape, ScanOptions::default()).ok();
                println!(
                    "d = {d} beta = {}: theta_A = {:.9} ({:.4} pi), stable {:?}",
                    if upper { "pi" } else { "0" },
                    q.theta_a,
                    q.theta_a / std::f64::consts::PI,
                    j.map(|j| j.stable)
                );
            }
        }
    }
    let (mut lo, mut hi) = (0.2, 0.5);
    assert_eq!(stable(lo, true), Some(true));
    assert_eq!(stable(hi, true), Some(false));
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if stable(mid, true) == Some(true) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    println!(
        "the beta = pi null-moment state is stable up to d = {:.6}",
        0.5 * (lo + hi)
    );
}
