use snaprs_elastica::{Ends, Family, Shape};
use snaprs_stability::{
    count_below,
    detscan::{det_a, det_value},
    Profile,
};
fn main() {
    let which: String = std::env::args().nth(1).unwrap_or("a".into());
    let ends = Ends::new(0.6, -0.4, 0.9).unwrap();
    let sh = Shape::at(Family::Inflectional { m: 2, p: 1 }, ends, 0.3, 2.0).unwrap();
    let p = Profile::new(&sh, Some(1000)).unwrap();
    let mut acc = 0.0;
    let cpu = || {
        std::fs::read_to_string("/proc/thread-self/schedstat")
            .ok()
            .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
            .unwrap()
            * 1e-9
    };
    let t0 = cpu();
    for k in 0..1000 {
        let z = 0.3 + 1e-4 * k as f64;
        match which.as_str() {
            "a" => acc += det_a(&p, z).0,
            "v" => acc += det_value(&p, z),
            "c" => acc += count_below(&p, z).unwrap_or(0) as f64,
            _ => {
                let q = Profile::new(&sh, Some(1000)).unwrap();
                acc += q.w[3];
            }
        }
    }
    eprintln!("{which}: {:.2} ns a node", (cpu() - t0) / 1e6 * 1e9);
    println!("{acc}");
}
