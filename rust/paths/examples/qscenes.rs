//! Where the time of the shipped quasi-static scenes goes (issue 14: a quasi-static scene in
//! <= 50 ms): Sim. I at `d = 0.8` and Sim. II `theta_S = pi/4` lengthening (paper Sect. 5.2),
//! their lead-in from the buckled shape and the path, as `snaprs.run_scene` follows them:
//! `cargo run --release -p snaprs-paths --example qscenes [-- REPEATS]`.
use snaprs_paths::{buckled_at_start, follow, FollowOptions, LandingOptions, Path};
use std::f64::consts::PI;
use std::time::Instant;

/// CPU time of this thread so far (ns; `/proc/thread-self/schedstat`), where readable.
fn cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    let ta = 0.16 * PI;
    let scenes = [
        (
            "sim1_d0.8",
            Path::from_as(&[
                (0.8, ta, 0.0),
                (0.8, ta, PI / 2.0),
                (0.8, ta, -PI / 2.0),
                (0.8, ta, 0.0),
            ])
            .unwrap(),
        ),
        (
            "sim2_pi4_lengthening",
            Path::from_as(&[(0.336, ta, PI / 4.0), (0.973, ta, PI / 4.0)]).unwrap(),
        ),
        (
            "sim1_d0.4",
            Path::from_as(&[
                (0.4, ta, 0.0),
                (0.4, ta, PI / 2.0),
                (0.4, ta, -PI / 2.0),
                (0.4, ta, 0.0),
            ])
            .unwrap(),
        ),
    ];
    let (opts, land) = (
        FollowOptions {
            contact: false,
            ..FollowOptions::default()
        },
        LandingOptions::default(),
    );
    let only = std::env::args().nth(2);
    for (name, path) in &scenes {
        if only.as_deref().is_some_and(|o| !name.starts_with(o)) {
            continue;
        }
        let st = buckled_at_start(path, 0, opts, land).unwrap();

        let r = follow(path, &st.shape, opts, land).unwrap();
        let steps: usize = r.branches.iter().map(|b| b.steps.len()).sum();
        let t = Instant::now();
        for _ in 0..n {
            buckled_at_start(path, 0, opts, land).unwrap();
        }
        let lead = t.elapsed().as_secs_f64() * 1e3 / n as f64;

        let t = Instant::now();
        let c = cpu_ns();
        for _ in 0..n {
            follow(path, &st.shape, opts, land).unwrap();
        }
        let whole = t.elapsed().as_secs_f64() * 1e3 / n as f64;
        let cpu = cpu_ns()
            .zip(c)
            .map_or(f64::NAN, |(b, a)| (b - a) as f64 / 1e6 / n as f64);

        println!(
            "{name:<24} lead-in {lead:7.2} ms  follow {whole:7.2} ms (CPU {cpu:7.2} ms) ({steps} steps, {} snaps)",
            r.snaps.len()
        );
    }
}
