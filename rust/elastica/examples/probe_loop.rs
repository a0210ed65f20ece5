use snaprs_elastica::{newton::newton, Ends, Family, Shape};
use std::f64::consts::PI;
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let d = a[0];
    let ends = Ends::from_as(d, PI, PI).unwrap();
    println!("{ends:?}");
    let g = 4.0 / (1.0 - d);
    let v0 = (2.0f64 / (4.0 * (-g / 2.0).exp())).ln();
    for dv in [-1.0, -0.3, 0.0, 0.3, 1.0] {
        let v = v0 + dv;
        match Shape::at(Family::NonInflectional, ends, PI, v) {
            Ok(sh) => println!("v={v} res={:?} gl={} u0={} ul={} amp={} {}", sh.residual(), sh.gamma_l(), sh.u0, sh.ul, sh.amp0, sh.ampl),
            Err(e) => println!("v={v} err {e}"),
        }
        println!("  newton {:?}", newton(Family::NonInflectional, ends, PI, v).map(|s| (s.v, s.beta, s.residual())));
    }
}
