//! Where a continued point's time goes: `cargo run --release -p snaprs-maps --example warmcost`.
use snaprs_elastica::{newton, Ends};
use snaprs_maps::{point, PointOptions};
use snaprs_stability::{judge, Profile, ScanOptions};
use std::time::Instant;

fn main() {
    let opts = PointOptions::default();
    let (mut tc, mut tn, mut tp, mut tj, mut n) = (0.0, 0.0, 0.0, 0.0, 0);
    let (mut te, mut tall, mut neq, mut slow) = (0.0, 0.0, 0, 0);
    let (mut tcells, mut tleaves, mut ncells, mut leaves) = (0.0, 0.0, 0, 0);
    let mut tframed = 0.0;
    for k in 0..200 {
        let a = 0.01 + 3.1 * (k as f64 * 0.618_034).fract();
        let b = 0.01 + 3.1 * (k as f64 * 0.754_877).fract();
        let e0 = Ends::from_as(0.6, a, b).unwrap();
        let e1 = Ends::from_as(0.6, a + 0.03, b + 0.02).unwrap();
        let t = Instant::now();
        let p = point::cold(e0, &opts);
        tc += t.elapsed().as_secs_f64();
        let fr = snaprs_elastica::Frame::new(0.6, b, 2, opts.resolution);
        let t = Instant::now();
        let cs = fr.cells(e0);
        tcells += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let _ = snaprs_elastica::equilibria_framed(e0, &fr);
        tframed += t.elapsed().as_secs_f64();
        ncells += cs.len();
        let t = Instant::now();
        let mut nleaves = 0;
        for c in &cs {
            nleaves += c.leaves(e0).len();
        }
        tleaves += t.elapsed().as_secs_f64();
        leaves += nleaves;
        let t = Instant::now();
        let all = snaprs_elastica::equilibria_with(e0, 2, opts.resolution);
        te += t.elapsed().as_secs_f64();
        neq += all.len();
        for sh in &all {
            let t = Instant::now();
            let j = judge(sh, ScanOptions::default());
            let dt = t.elapsed().as_secs_f64();
            tall += dt;
            if dt > 200e-6 {
                slow += 1;
                if slow < 6 {
                    println!(
                        "slow judge {:.0} us: {:?} {:?} gl={:.1} {:?}",
                        dt * 1e6,
                        sh.ends,
                        sh.family,
                        sh.gamma_l(),
                        j.map(|j| j.stable)
                    );
                }
            }
        }
        for s in &p.states {
            let t = Instant::now();
            let sh = newton(s.shape.family, e1, s.shape.beta, s.shape.v);
            tn += t.elapsed().as_secs_f64();
            if let Ok(sh) = sh {
                let t = Instant::now();
                let _ = Profile::new(&sh, None);
                tp += t.elapsed().as_secs_f64();
                let t = Instant::now();
                let _ = judge(&sh, ScanOptions::default());
                tj += t.elapsed().as_secs_f64();
                n += 1;
            }
        }
    }
    println!(
        "bracket::cells {:.1} us/point ({:.1} cells), leaves {:.1} us/point ({:.1} leaves)",
        tcells / 200.0 * 1e6,
        ncells as f64 / 200.0,
        tleaves / 200.0 * 1e6,
        leaves as f64 / 200.0
    );
    println!("framed enumeration {:.1} us/point", tframed / 200.0 * 1e6);
    println!(
        "enumerate {:.1} us/point, {neq} equilibria judged in {:.1} us each, {slow} slow",
        te / 200.0 * 1e6,
        tall / neq as f64 * 1e6
    );
    println!(
        "cold {:.1} us/point; per state: newton {:.1} us, profile {:.1} us, judge {:.1} us ({n} states)",
        tc / 200.0 * 1e6,
        tn / n as f64 * 1e6,
        tp / n as f64 * 1e6,
        tj / n as f64 * 1e6
    );
}
