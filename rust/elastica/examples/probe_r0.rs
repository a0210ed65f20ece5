use snaprs_elastica::{Ends, Family, Shape};
use std::f64::consts::PI;
fn main() {
    let ends = Ends::from_as(0.95, PI, PI).unwrap();
    let v0: f64 = 39.30685281936133;
    for i in -6..=6 {
        let v = v0 + i as f64 * 2e-11;
        let s = Shape::at(Family::NonInflectional, ends, PI, v).unwrap();
        println!("{v} {:e} gl={} u0={} ul={} e0={} el={}", s.residual()[0], s.gamma_l(), s.u0, s.ul, s.e0, s.el);
    }
}
