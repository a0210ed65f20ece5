//! Where the time of a verdict goes, equilibrium by equilibrium (issue 15,
//! `docs/benchmarks.md`): for the equilibria of `pointcost`'s random points, the CPU time of
//! `stability` (no cross-check, best of `repeat`), its `det A` evaluations, steps, roots and
//! verdict, summarised by class: `cargo run --release -p snaprs-stability --example
//! verdictcost -- [points] [repeat] [list]`.
use snaprs_elastica::ends::uniform_sample;
use snaprs_elastica::{equilibria, Ends, Shape};
use snaprs_stability::{stability, ScanOptions, Verdict};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let a: Vec<usize> = args.iter().skip(1).filter_map(|s| s.parse().ok()).collect();
    let n = a.first().copied().unwrap_or(200);
    let repeat = a.get(1).copied().unwrap_or(3);
    let list = args.iter().any(|s| s == "list");
    let pts: Vec<Ends> = uniform_sample(n, 4242);
    let eqs: Vec<Shape> = pts.iter().flat_map(|&e| equilibria(e, 2)).collect();
    // (time us, verdict, roots, evaluations, steps, gamma l)
    let mut rows = Vec::new();
    for sh in &eqs {
        let mut t = f64::INFINITY;
        let mut st = None;
        for _ in 0..repeat {
            let w = Instant::now();
            let s = stability(sh, ScanOptions::default(), None);
            t = t.min(w.elapsed().as_secs_f64() * 1e6);
            st = Some(s);
        }
        let Some(Ok(s)) = st else { continue };
        rows.push((
            t,
            s.verdict,
            s.zeta_roots.len(),
            s.scan.evaluations,
            s.scan.steps,
            sh.gamma_l(),
        ));
    }
    if list {
        for r in &rows {
            println!(
                "{:9.1} us {:?} roots {} evals {} steps {} gl {:.2}",
                r.0, r.1, r.2, r.3, r.4, r.5
            );
        }
    }
    let med = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        if v.is_empty() {
            f64::NAN
        } else {
            v[v.len() / 2]
        }
    };
    let all: Vec<f64> = rows.iter().map(|r| r.0).collect();
    println!(
        "all: {} equilibria, median {:.1} us, mean {:.1} us",
        rows.len(),
        med(all.clone()),
        all.iter().sum::<f64>() / all.len() as f64
    );
    for v in [Verdict::Stable, Verdict::Unstable, Verdict::Critical] {
        for nr in 0..4 {
            let sel: Vec<&(f64, Verdict, usize, usize, usize, f64)> = rows
                .iter()
                .filter(|r| r.1 == v && r.2.min(3) == nr)
                .collect();
            if sel.is_empty() {
                continue;
            }
            let ts: Vec<f64> = sel.iter().map(|r| r.0).collect();
            let ev: Vec<f64> = sel.iter().map(|r| r.3 as f64).collect();
            let stp: Vec<f64> = sel.iter().map(|r| r.4 as f64).collect();
            println!(
                "{v:?} roots {nr}{}: {} equilibria, median {:.1} us, mean {:.1} us, median evaluations {}, median steps {}",
                if nr == 3 { "+" } else { "" },
                sel.len(),
                med(ts.clone()),
                ts.iter().sum::<f64>() / ts.len() as f64,
                med(ev),
                med(stp)
            );
        }
    }
}
