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
