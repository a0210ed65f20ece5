//! Plane geometry of the traced polylines in the `theta_A - theta_S` plane (paper
//! Sect. 4.1, Figs. `fig_collectiond1`-`fig_collectiond2`): unit vectors, the distance to a
//! polyline, where two segments cross.

use super::types::CurvePoint;

pub(super) fn unit(v: [f64; 2]) -> [f64; 2] {
    let n = v[0].hypot(v[1]);
    [v[0] / n, v[1] / n]
}

/// Distance from `(x, y)` to the polyline `pts`.
pub(super) fn to_polyline(pts: &[CurvePoint], x: f64, y: f64) -> f64 {
    pts.windows(2)
        .map(|w| {
            let (ax, ay) = (w[0].theta_a, w[0].theta_s);
            let (bx, by) = (w[1].theta_a - ax, w[1].theta_s - ay);
            let l2 = bx * bx + by * by;
            let f = if l2 > 0.0 {
                (((x - ax) * bx + (y - ay) * by) / l2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (ax + f * bx - x).hypot(ay + f * by - y)
        })
        .fold(f64::INFINITY, f64::min)
}

/// Where segment `a0 -> a1` crosses segment `b0 -> b1`: the fraction along `a`.
pub(super) fn segments_cross(
    a0: [f64; 2],
    a1: [f64; 2],
    b0: [f64; 2],
    b1: [f64; 2],
) -> Option<f64> {
    let r = [a1[0] - a0[0], a1[1] - a0[1]];
    let q = [b1[0] - b0[0], b1[1] - b0[1]];
    let den = r[0] * q[1] - r[1] * q[0];
    if den == 0.0 {
        return None;
    }
    let w = [b0[0] - a0[0], b0[1] - a0[1]];
    let t = (w[0] * q[1] - w[1] * q[0]) / den;
    let u = (w[0] * r[1] - w[1] * r[0]) / den;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u)).then_some(t)
}
