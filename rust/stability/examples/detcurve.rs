//! Prints det A(zeta) (orthonormalised) on a zeta grid for one equilibrium:
//! `detcurve d theta_0 theta_l index zeta0 zeta1 [steps]`.
use snaprs_elastica::{equilibria, Ends};
use snaprs_stability::{det_a, Profile};
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let ends = Ends::new(a[0], a[1], a[2]).unwrap();
    let eqs = equilibria(ends, 3);
    let sh = &eqs[a[3] as usize];
    let p = Profile::new(sh, a.get(6).map(|x| *x as usize)).unwrap();
    println!("{:?} gl={} steps={}", sh.family, sh.gamma_l(), p.n);
    for k in 0..=20 {
        let z = a[4] + (a[5] - a[4]) * k as f64 / 20.0;
        let (d, dd) = det_a(&p, z);
        println!("{z:.10} {d:+.6e} {dd:+.6e}");
    }
}
