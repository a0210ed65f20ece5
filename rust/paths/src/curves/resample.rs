//! The resampling of a traced snap curve (paper Sect. 4.1, step 4 of the algorithm in
//! the [module docs](super)): points equally spaced in arclength along the traced
//! polyline, each corrected on its normal (in parallel), the cusp kept.

use super::correct::correct;
use super::polyline::unit;
use super::types::CurvePoint;
use snaprs_parallel::rayon_prelude::*;

/// Re-places the points of a curve at `n` points equally spaced in arclength, each
/// corrected on the normal to the traced polyline (the ends are kept).
fn resample(d: f64, pts: &[CurvePoint], n: usize, m_max: u32) -> Vec<CurvePoint> {
    if n < 2 || pts.len() < 2 {
        return pts.to_vec();
    }
    let mut cum = vec![0.0];
    for w in pts.windows(2) {
        let l = (w[1].theta_a - w[0].theta_a).hypot(w[1].theta_s - w[0].theta_s);
        cum.push(cum.last().unwrap() + l);
    }
    let total = *cum.last().unwrap();
    (0..n)
        .into_par_iter()
        .map(|i| {
            if i == 0 {
                return pts[0];
            }
            if i == n - 1 {
                return pts[pts.len() - 1];
            }
            let s = total * i as f64 / (n - 1) as f64;
            let k = cum.partition_point(|&c| c <= s).clamp(1, pts.len() - 1) - 1;
            let (a, b) = (&pts[k], &pts[k + 1]);
            let seg = cum[k + 1] - cum[k];
            let f = if seg > 0.0 { (s - cum[k]) / seg } else { 0.0 };
            let x = [
                a.theta_a + f * (b.theta_a - a.theta_a),
                a.theta_s + f * (b.theta_s - a.theta_s),
            ];
            let t = unit([b.theta_a - a.theta_a, b.theta_s - a.theta_s]);
            let near = if f < 0.5 { &a.shape } else { &b.shape };
            let w = (2.0 * seg).max(1e-6);
            correct(d, x, [-t[1], t[0]], w, near, m_max, |_| true)
                .filter(|q| (q.theta_a - x[0]).hypot(q.theta_s - x[1]) <= w)
                .unwrap_or(if f < 0.5 { *a } else { *b })
        })
        .collect()
}

/// [`resample`] on each side of an exact cusp (a point on `theta_A = 0`, kept), the
/// points shared in proportion to the lengths.
pub(super) fn resample_keeping_cusp(
    d: f64,
    pts: &[CurvePoint],
    n: usize,
    m_max: u32,
) -> Vec<CurvePoint> {
    let Some(k) = pts
        .iter()
        .position(|q| q.theta_a == 0.0)
        .filter(|&k| k > 0 && k + 1 < pts.len() && n >= 5)
    else {
        return resample(d, pts, n, m_max);
    };
    let len = |v: &[CurvePoint]| -> f64 {
        v.windows(2)
            .map(|w| (w[1].theta_a - w[0].theta_a).hypot(w[1].theta_s - w[0].theta_s))
            .sum()
    };
    let (l0, l1) = (len(&pts[..=k]), len(&pts[k..]));
    let n0 = ((n as f64 * l0 / (l0 + l1)).round() as usize).clamp(2, n - 2);
    let mut out = resample(d, &pts[..=k], n0, m_max);
    out.pop();
    out.extend(resample(d, &pts[k..], n - n0 + 1, m_max));
    out
}
