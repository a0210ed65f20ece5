//! Compares the fast enumerator with the seed-grid one on random end conditions:
//! `cargo run --release -p snaprs-elastica --example compare -- [points] [seed] [d_max]`.
use snaprs_elastica::{bracket, equilibria_with, seeded, Ends, Resolution, Shape};
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let n = a.first().map_or(50, |x| *x as usize);
    let mut state = a.get(1).map_or(12345u64, |x| *x as u64);
    let d_max = a.get(2).copied().unwrap_or(0.95);
    let res = match (a.get(3), a.get(4)) {
        (Some(&b), Some(&v)) => Resolution {
            beta: b as usize,
            v: v as usize,
        },
        _ => bracket::RESOLUTION,
    };
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut t_fast, mut t_seed) = (0.0, 0.0);
    let (mut t_scan, mut t_split, mut n_cells, mut n_leaves) = (0.0, 0.0, 0, 0);
    let (mut missed, mut extra) = (0, 0);
    for _ in 0..n {
        let d = d_max * rnd();
        let t0 = (rnd() * 2.0 - 1.0) * std::f64::consts::PI;
        let tl = (rnd() * 2.0 - 1.0) * std::f64::consts::PI;
        let ends = Ends::new(d, t0, tl).unwrap();
        let t = Instant::now();
        let cells = bracket::cells(ends, 2, res);
        t_scan += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let leaves: usize = cells.iter().map(|c| c.leaves(ends).len()).sum();
        t_split += t.elapsed().as_secs_f64();
        n_cells += cells.len();
        n_leaves += leaves;
        let t = Instant::now();
        let fast = equilibria_with(ends, 2, res);
        t_fast += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let slow = seeded(ends, 2);
        t_seed += t.elapsed().as_secs_f64();
        let has = |set: &[Shape], s: &Shape| {
            set.iter().any(|o| {
                o.family == s.family && (o.energy() - s.energy()).abs() < 1e-8 * (1.0 + s.energy())
            })
        };
        for s in &slow {
            if !has(&fast, s) {
                missed += 1;
                println!(
                    "MISSED d={d} t0={t0} tl={tl}: {:?} beta={} v={} E={}",
                    s.family,
                    s.beta,
                    s.v,
                    s.energy()
                );
            }
        }
        for s in &fast {
            if !has(&slow, s) {
                extra += 1;
                println!(
                    "EXTRA  d={d} t0={t0} tl={tl}: {:?} beta={} v={} E={}",
                    s.family,
                    s.beta,
                    s.v,
                    s.energy()
                );
            }
        }
    }
    let t = Instant::now();
    let mut ncells = 0;
    for i in 0..n {
        let ends = Ends::new(0.9 * i as f64 / n as f64, 0.3, -0.5).unwrap();
        ncells += bracket::cells(ends, 2, res).len();
    }
    println!(
        "scan alone: {:.1} us/pt, {:.1} cells/pt",
        1e6 * t.elapsed().as_secs_f64() / n as f64,
        ncells as f64 / n as f64
    );
    println!(
        "same points: scan {:.1} us/pt, split {:.1} us/pt, {:.1} cells/pt, {:.1} leaves/pt",
        1e6 * t_scan / n as f64,
        1e6 * t_split / n as f64,
        n_cells as f64 / n as f64,
        n_leaves as f64 / n as f64
    );
    println!(
        "{n} points: fast {:.1} us/pt, seeded {:.1} ms/pt, missed {missed}, extra {extra}",
        1e6 * t_fast / n as f64,
        1e3 * t_seed / n as f64
    );
}
