//! The cold point alone (issue 15): all equilibria with `m <= 2` at the random end
//! conditions of `snaprs-stability`'s `pointcost` (the same generator and seed), CPU time
//! of this thread, best of `repeat`:
//! `cargo run --release -p snaprs-elastica --example coldpoint -- [points] [repeat] [dump]`.
//! With a third argument `1` every equilibrium is printed (point, family, `beta`, `v`), to
//! compare two builds' enumerations point by point; a fourth, `f`, samples the windows `f`
//! times finer than the default resolution.
use snaprs_elastica::ends::uniform_sample;
use snaprs_elastica::{bracket, equilibria_with, Ends, Family, Resolution};

/// CPU time of the calling thread, seconds (Linux: `/proc/thread-self/schedstat`).
fn cpu() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(f64::NAN, |ns| ns * 1e-9)
}

fn main() {
    let a: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let n = a.first().copied().unwrap_or(200);
    let repeat = a.get(1).copied().unwrap_or(3);
    let dump = a.get(2).copied().unwrap_or(0) == 1;
    let f = a.get(3).copied().unwrap_or(1);
    let res = Resolution {
        beta: bracket::RESOLUTION.beta * f,
        v: bracket::RESOLUTION.v * f,
    };
    let equilibria = |e: Ends, m_max: u32| equilibria_with(e, m_max, res);
    let pts: Vec<Ends> = uniform_sample(n, 4242);
    let mut best = f64::INFINITY;
    let mut count = 0;
    for _ in 0..repeat.max(1) {
        let t = cpu();
        count = pts.iter().map(|&e| equilibria(e, 2).len()).sum::<usize>();
        best = best.min(cpu() - t);
    }
    println!(
        "cold point (m <= 2): {:.1} us CPU mean over {n} points (best of {repeat}), {:.3} equilibria a point",
        1e6 * best / n as f64,
        count as f64 / n as f64
    );
    if dump {
        for (i, &e) in pts.iter().enumerate() {
            for sh in equilibria(e, 2) {
                let (m, p) = match sh.family {
                    Family::NonInflectional => (-1, 0),
                    Family::Inflectional { m, p } => (m as i64, p),
                };
                println!("{i} {m} {p} {:e} {:e}", sh.beta, sh.v);
            }
        }
    }
}
