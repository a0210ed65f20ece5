//! Where the time of one point goes (issue 15, `docs/benchmarks.md`): the cold point (all
//! equilibria with `m <= 2` at random end conditions), the stability verdict of each
//! equilibrium (`stability`, no cross-check, and the map's `judge`), and the parts of a
//! verdict (sampling the profile, one count), in CPU time of this thread (best of
//! `repeat`): `cargo run --release -p snaprs-stability --example pointcost -- [points] [repeat]`.
use snaprs_elastica::ends::uniform_sample;
use snaprs_elastica::{equilibria, Ends, Shape};
use snaprs_stability::{count_below, judge, stability, Profile, ScanOptions};
use std::time::Instant;

/// CPU time of the calling thread, seconds (Linux: `/proc/thread-self/schedstat`).
fn cpu() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(f64::NAN, |ns| ns * 1e-9)
}

/// Best of `repeat` runs of `f`, seconds: of this thread's CPU time for runs long enough
/// for its tick-granular clock (`long`), else of the wall time (preemption only adds).
fn best(repeat: usize, long: bool, mut f: impl FnMut()) -> f64 {
    let mut b = f64::INFINITY;
    for _ in 0..repeat {
        let (t, w) = (cpu(), Instant::now());
        f();
        let dt = if long {
            cpu() - t
        } else {
            w.elapsed().as_secs_f64()
        };
        b = b.min(dt);
    }
    b
}

fn main() {
    let a: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let n = a.first().copied().unwrap_or(200);
    let repeat = a.get(1).copied().unwrap_or(3);
    let pts: Vec<Ends> = uniform_sample(n, 4242);
    let mut eqs: Vec<Shape> = Vec::new();
    let cold = best(repeat, true, || {
        eqs = pts.iter().flat_map(|&e| equilibria(e, 2)).collect();
    });
    println!(
        "cold point (m <= 2): {:.1} us mean over {n} points, {:.2} equilibria a point",
        1e6 * cold / n as f64,
        eqs.len() as f64 / n as f64
    );
    // one Shape::at (what Newton, the cell splits and follow build at every iterate):
    // each equilibrium's parameters, perturbed
    let params: Vec<_> = eqs
        .iter()
        .flat_map(|sh| {
            (0..50).map(move |j| {
                (
                    sh.family,
                    sh.ends,
                    sh.beta + 1e-4 * j as f64,
                    sh.v * (1.0 + 1e-4 * j as f64),
                )
            })
        })
        .collect();
    let mut ok = 0usize;
    let at = best(repeat, true, || {
        ok = params
            .iter()
            .filter(|&&(f, e, b, v)| Shape::at(f, e, b, v).is_ok())
            .count();
    });
    println!(
        "Shape::at: {:.1} ns a call ({} calls, {ok} valid)",
        1e9 * at / params.len() as f64,
        params.len()
    );
    let mut each: Vec<(f64, bool)> = Vec::new();
    let mut judged = Vec::new();
    for sh in &eqs {
        let mut stable = false;
        let t = best(repeat, false, || {
            stable = stability(sh, ScanOptions::default(), None)
                .is_ok_and(|s| s.verdict == snaprs_stability::Verdict::Stable);
        });
        each.push((t * 1e6, stable));
        judged.push(
            best(repeat, false, || {
                let _ = judge(sh, ScanOptions::default());
            }) * 1e6,
        );
    }
    let med = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        if v.is_empty() {
            f64::NAN
        } else {
            v[v.len() / 2]
        }
    };
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let all: Vec<f64> = each.iter().map(|x| x.0).collect();
    let st: Vec<f64> = each.iter().filter(|x| x.1).map(|x| x.0).collect();
    println!(
        "stability (no cross-check): median {:.1} us, mean {:.1} us, stable median {:.1} us ({} stable of {})",
        med(all.clone()),
        mean(&all),
        med(st.clone()),
        st.len(),
        all.len()
    );
    println!(
        "judge: median {:.1} us, mean {:.1} us",
        med(judged.clone()),
        mean(&judged)
    );
    let prof: Vec<f64> = eqs
        .iter()
        .filter(|s| s.gamma_l() <= 1024.0)
        .map(|sh| {
            best(repeat, false, || {
                let _ = Profile::new(sh, None);
            }) * 1e6
        })
        .collect();
    let cnt: Vec<f64> = eqs
        .iter()
        .filter_map(|sh| Profile::new(sh, None).ok())
        .map(|p| {
            best(repeat, false, || {
                let _ = count_below(&p, 1.0);
            }) * 1e6
        })
        .collect();
    println!(
        "Profile::new: median {:.1} us, mean {:.1} us; one count N(1): median {:.1} us, mean {:.1} us",
        med(prof.clone()),
        mean(&prof),
        med(cnt.clone()),
        mean(&cnt)
    );
}
