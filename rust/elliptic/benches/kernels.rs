//! Kernel timings (ns per call, one thread): `cargo bench -p snaprs-elliptic --bench kernels`.
//! Prints figures only; the Python-level benchmark is `python -m snaprs.bench special`.
use std::hint::black_box;
use std::time::Instant;
fn main() {
    let n = 2_000_000;
    let xs: Vec<f64> = (0..n)
        .map(|i| ((i as f64) * 0.618_033_988_7).fract())
        .collect();
    let t = |name: &str, f: &dyn Fn(f64) -> f64| {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for &x in &xs {
            acc += f(black_box(x));
        }
        black_box(acc);
        println!(
            "{name:<20} {:6.1} ns",
            t0.elapsed().as_nanos() as f64 / n as f64
        );
    };
    {
        let phi: Vec<f64> = xs
            .iter()
            .map(|x| (x - 0.5) * std::f64::consts::TAU)
            .collect();
        let mut out = vec![0.0; n];
        for (name, k) in [
            ("F batch shared", vec![0.8]),
            ("F batch per-pt", xs.clone()),
        ] {
            let t0 = Instant::now();
            snaprs_elliptic::batch::ellipf_batch(&phi, &k, &mut out, 1).unwrap();
            println!(
                "{name:<20} {:6.1} ns",
                t0.elapsed().as_nanos() as f64 / n as f64
            );
        }
        let t0 = Instant::now();
        snaprs_elliptic::batch::ellipeinc_batch(&phi, &[0.8], &mut out, 1).unwrap();
        println!(
            "{:<20} {:6.1} ns",
            "E batch shared",
            t0.elapsed().as_nanos() as f64 / n as f64
        );
    }
    {
        let md = snaprs_elliptic::Modulus::new(0.8).unwrap();
        t("FPlan::new", &|x| {
            snaprs_elliptic::FPlan::new((x - 0.5) * 6.0, &md).unwrap().y
        });
        // count R_F duplication steps for typical F arguments
    }
    {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for c in xs.chunks_exact(4) {
            let mds =
                [0, 1, 2, 3].map(|i| Some(snaprs_elliptic::Modulus::new(black_box(c[i])).unwrap()));
            let r = snaprs_elliptic::complete_k_dd_lanes(mds);
            acc += r[0].0 + r[1].0 + r[2].0 + r[3].0;
        }
        black_box(acc);
        println!(
            "{:<20} {:6.1} ns",
            "K dd lanes4",
            t0.elapsed().as_nanos() as f64 / n as f64
        );
    }
    {
        let u: Vec<f64> = xs.iter().map(|x| (x - 0.5) * 20.0).collect();
        let (mut a, mut b, mut c, mut d) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        for (name, k) in [
            ("J batch shared", vec![0.8]),
            ("J batch per-pt", xs.clone()),
        ] {
            let t0 = Instant::now();
            snaprs_elliptic::batch::ellipj_batch(&u, &k, [&mut a, &mut b, &mut c, &mut d], 1)
                .unwrap();
            println!(
                "{name:<20} {:6.1} ns",
                t0.elapsed().as_nanos() as f64 / n as f64
            );
        }
        let t0 = Instant::now();
        snaprs_elliptic::batch::jacobi_epsilon_batch(&u, &[0.8], &mut a, 1).unwrap();
        println!(
            "{:<20} {:6.1} ns",
            "eps batch shared",
            t0.elapsed().as_nanos() as f64 / n as f64
        );
        t("atan2", &|x| x.atan2(0.7 - x));
    }
    t("sin_cos", &|x| {
        let (s, c) = (x * 1.5).sin_cos();
        s + c
    });
    t("round", &|x| (x * 7.3).round());
    t("reduce_pi", &|x| snaprs_elliptic::reduce_pi(x * 1.5).s);
    t("rf(c2,d2,1)", &|x| {
        snaprs_elliptic::rf(x, 0.3 + 0.5 * x, 1.0)
    });
    t("rf(0,kc2,1)", &|x| snaprs_elliptic::rf(0.0, x, 1.0));
    {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for c in xs.chunks_exact(4) {
            let x = [c[0], c[1], c[2], c[3]];
            let y = x.map(|v| 0.3 + 0.5 * v);
            let r = snaprs_elliptic::rf_lanes(black_box(x), y, [1.0; 4]);
            acc += r[0] + r[1] + r[2] + r[3];
        }
        black_box(acc);
        println!(
            "{:<20} {:6.1} ns",
            "rf lanes4",
            t0.elapsed().as_nanos() as f64 / n as f64
        );
        let t0 = Instant::now();
        for c in xs.chunks_exact(8) {
            let x: [f64; 8] = c.try_into().unwrap();
            let y = x.map(|v| 0.3 + 0.5 * v);
            let r = snaprs_elliptic::rf_lanes(black_box(x), y, [1.0; 8]);
            acc += r.iter().sum::<f64>();
        }
        black_box(acc);
        println!(
            "{:<20} {:6.1} ns",
            "rf lanes8",
            t0.elapsed().as_nanos() as f64 / n as f64
        );
        let t0 = Instant::now();
        for c in xs.chunks_exact(4) {
            let x = [c[0], c[1], c[2], c[3]];
            let y = x.map(|v| 0.3 + 0.5 * v);
            let r = snaprs_elliptic::rf_rd_lanes(black_box(x), [1.0; 4], y);
            acc += r.1[0] + r.1[1] + r.1[2] + r.1[3];
        }
        black_box(acc);
        println!(
            "{:<20} {:6.1} ns",
            "rf_rd lanes4",
            t0.elapsed().as_nanos() as f64 / n as f64
        );
    }
    t("rf_rd", &|x| {
        snaprs_elliptic::rf_rd(x, 1.0, 0.3 + 0.5 * x).1
    });
    t("ellipf small", &|x| {
        snaprs_elliptic::ellipf(x * 1.5, x).unwrap()
    });
    t("ellipf large", &|x| {
        snaprs_elliptic::ellipf(x * 10.0, x).unwrap()
    });
    t("ellipk", &|x| snaprs_elliptic::ellipk(x).unwrap());
    t("K dd", &|x| {
        snaprs_elliptic::Modulus::new(x).unwrap().complete_k_dd().0
    });
    t("K,E", &|x| {
        snaprs_elliptic::Modulus::new(x).unwrap().complete_ke().1
    });
    t("ellipj shared .9", &|x| {
        snaprs_elliptic::ellipj(x * 20.0, 0.9).unwrap().sn
    });
    t("ellipj small u", &|x| {
        snaprs_elliptic::ellipj(x * 0.7, x).unwrap().sn
    });
}
