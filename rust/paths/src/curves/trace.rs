//! The trace of a snap curve (paper Sect. 4.1, steps 1-2 of the algorithm in the
//! [module docs](super)): from a seed both ways by pseudo-arclength continuation of the
//! fold in the `theta_A - theta_S` plane (secant predictor, corrector on the normal,
//! [`correct`]), each way until a stop ([`Stop`], the spots of Sect. 4.3).

use super::correct::{correct, solve_on, stable_inside};
use super::polyline::unit;
use super::seed::{ray_targets, seed_fits, seed_on_ray, seed_on_ray_to, SEED_TOL};
use super::spots::{checked_cusp, crossing, near_axis, stop_at, Stop};
use super::types::{CurveError, CurveOptions, CurvePoint, CurveType};
use snaprs_elastica::bracket::v_min;
use snaprs_elastica::{neighbours, Ends, Shape};
use std::f64::consts::PI;

/// Traces from `seed` in the direction `t0` (unit) until a stop. `inner` is the unit vector
/// towards the stable side at the seed. Returns the points after the seed and the stop.
fn trace_dir(
    d: f64,
    kind: CurveType,
    seed: CurvePoint,
    t0: [f64; 2],
    inner: [f64; 2],
    opts: &CurveOptions,
) -> (Vec<CurvePoint>, Stop) {
    let h_max = opts.spacing;
    let h_min = 1e-7;
    let mut h = h_max;
    let mut pts: Vec<CurvePoint> = Vec::new();
    let mut cur = seed;
    let mut t = t0;
    // orientation of the inner side relative to the tangent: inner = sgn * (-t_y, t_x)
    let sgn = if -t0[1] * inner[0] + t0[0] * inner[1] >= 0.0 {
        1.0
    } else {
        -1.0
    };
    // total length guard: no curve in the plane of interest is longer than this
    let mut length = 0.0;
    let max_length = 40.0;
    let mut creep = 0usize;
    let mut scale = seed.theta_s.abs();
    loop {
        if length > max_length {
            return (pts, Stop::Lost);
        }
        let x = [cur.theta_a + h * t[0], cur.theta_s + h * t[1]];
        // the normal pointing out of the stable side: the corrector's path crosses the
        // curve from the stable side, so the fold is the largest load parameter along it
        // (what the fold of a loop leaving a clamp is sought as, `edge_critical_point`)
        // (type 1 keeps its normal: its dataset regenerates byte for byte)
        let n = match kind {
            CurveType::One => [-t[1], t[0]],
            CurveType::Two => [sgn * t[1], -sgn * t[0]],
        };
        let next = correct(d, x, n, h, &cur.shape, opts.m_max, |q| {
            // the step should advance along the tangent, not jump to another branch
            let dx = [q.theta_a - cur.theta_a, q.theta_s - cur.theta_s];
            let along = dx[0] * t[0] + dx[1] * t[1];
            let dist = dx[0].hypot(dx[1]);
            along > 0.5 * h && dist < 2.0 * h
        });
        let Some(q) = next else {
            h *= 0.5;
            if h < h_min {
                return (pts, stop_at(d, kind, &cur, t, opts));
            }
            continue;
        };
        // next to theta_S = 0: the spot there
        // (relative to the curve's extent in theta_S: flat curves at small d)
        scale = scale.max(q.theta_s.abs());
        if q.theta_s.abs() < NEAR_AXIS * scale.min(1.0) && q.theta_s.abs() < cur.theta_s.abs() {
            let stop = near_axis(d, kind, &cur, &q);
            pts.push(q);
            return (pts, stop);
        }
        // the line crossings that end a trace
        if let Some(stop) = crossing(d, kind, &cur, &q, opts) {
            return (pts, stop);
        }
        let nt = unit([q.theta_a - cur.theta_a, q.theta_s - cur.theta_s]);
        // too sharp a turn: refine
        if !pts.is_empty() && nt[0] * t[0] + nt[1] * t[1] < 0.95 && h > h_min * 8.0 {
            h *= 0.5;
            continue;
        }
        if opts.check_stable {
            let inner = [-sgn * nt[1], sgn * nt[0]];
            if !stable_inside(d, &q, inner, opts) {
                // a fold of another branch (next to a cusp the unstable fold meets the
                // stable one): refine, and end where even a tiny step lands there
                h *= 0.5;
                if h < h_min {
                    return (pts, stop_at(d, kind, &cur, t, opts));
                }
                continue;
            }
        }
        length += h;
        // creeping: many steps far below the target (stuck where the fold meets a grey
        // line or another fold: a corner)
        creep = if h < 1e-3 * h_max { creep + 1 } else { 0 };
        if creep > 20 {
            pts.push(q);
            return (pts, stop_at(d, kind, &q, nt, opts));
        }
        t = nt;
        cur = q;
        pts.push(q);
        h = (1.5 * h).min(h_max);
    }
}

/// Where a type 2 trace heading for `theta_S = 0` is lost within [`AXIS_BAND`] of it
/// (`d ~ 0.31-0.37`: there the critical state runs along a grey line, an end moment next to
/// zero, crossing it back and forth, `m = 1, p` <-> `m = 2, 1 - p`, and the corrector
/// creeps): the rest of the curve is taken from rays, the snaps of rays from the origin at
/// the fractions [`AXIS_RAYS`] of the angle of the last point (each an exact critical
/// state, [`seed_on_ray`]; those nearer the axis than the one before are kept), and the
/// end on the axis from the last two ([`near_axis`]: the yellow spot, or the crossing
/// solved on the axis).
fn to_axis(
    d: f64,
    kind: CurveType,
    start: &Shape,
    seed: &CurvePoint,
    pts: &mut Vec<CurvePoint>,
    stop: &mut Stop,
    opts: &CurveOptions,
) {
    let mut last = *pts.last().unwrap_or(seed);
    if kind != CurveType::Two
        || !matches!(stop, Stop::Lost)
        || last.theta_s.abs() > AXIS_BAND
        || last.theta_s.abs() >= seed.theta_s.abs()
    {
        return;
    }
    let angle = last.theta_s.atan2(last.theta_a.abs());
    let mut prev = pts.len().checked_sub(2).map_or(*seed, |i| pts[i]);
    for f in AXIS_RAYS {
        let phi = f * angle;
        let target = [7.0 * phi.cos() * last.theta_a.signum(), 7.0 * phi.sin()];
        if let Some(q) = seed_on_ray_to(d, start, target, opts, SEED_TOL).filter(|q| {
            seed_fits(kind, q)
                && q.theta_s.abs() < last.theta_s.abs()
                && q.theta_s * last.theta_s > 0.0
                && (q.theta_a - last.theta_a).abs() < 0.5
        }) {
            pts.push(q);
            (prev, last) = (last, q);
        }
    }
    if last.theta_s.abs() < 0.1 * AXIS_BAND {
        *stop = near_axis(d, kind, &prev, &last);
    }
}

/// Where a type 2 trace is lost within [`PI_BAND`] of `|theta_A| = pi` (`d >~ 0.8`: there
/// both end moments of the critical state fall towards zero, it leaves its family `m = 1`
/// across a grey line and the fold Newton is lost in the last `1e-4` rad): the red spot,
/// the symmetric critical state on the line (`beta = theta_A`, equal end moments: mirror
/// `b` with the shift, eqns `mirrorconds`, `shifting`), solved on the line from the
/// symmetric guess in the last point's family and in its neighbours (`m +- 1`, `m +- 2`,
/// either `p`; found in `m = 2`), `v` as it is or kept at its offset from the window edge;
/// of those found, the nearest to the last point.
fn red_on_pi(d: f64, kind: CurveType, pts: &[CurvePoint], stop: &mut Stop) {
    let Some(cur) = pts.last() else {
        return;
    };
    if kind != CurveType::Two
        || !matches!(stop, Stop::Lost)
        || (cur.theta_a.abs() - PI).abs() > PI_BAND
    {
        return;
    }
    let (ta, ts) = (PI.copysign(cur.theta_a), cur.theta_s);
    let Ok(ends) = Ends::from_as(d, ta, ts) else {
        return;
    };
    let y = (cur.shape.v - v_min(cur.shape.ends, cur.shape.beta)).max(0.0);
    let mut fams = vec![cur.shape.family];
    fams.extend(neighbours(cur.shape.family, 2));
    let symmetric = |q: &CurvePoint| {
        q.shape
            .end_moments()
            .is_ok_and(|(m0, ml)| (m0 - ml).abs() <= 1e-6 * m0.abs().max(ml.abs()).max(1.0))
    };
    // the nearest to the last point of those found
    let found = fams
        .into_iter()
        .flat_map(|fam| {
            [cur.shape.v, v_min(ends, ta) + y]
                .into_iter()
                .filter_map(move |v| Shape::at(fam, ends, ta, v).ok())
        })
        .filter_map(|guess| {
            [1e-3, 1e-2].into_iter().find_map(|w| {
                solve_on(d, [ta, ts - w], [ta, ts + w], &guess, 0.5)
                    .filter(|q| (q.theta_s - ts).abs() < w && symmetric(q))
            })
        })
        .min_by(|p, q| (p.theta_s - ts).abs().total_cmp(&(q.theta_s - ts).abs()));
    if let Some(mut q) = found {
        q.theta_a = ta;
        *stop = Stop::ThetaAPi(q);
    }
}

/// How close to `|theta_A| = pi` a lost type 2 trace is ended by [`red_on_pi`] (radians).
const PI_BAND: f64 = 1e-3;

/// The band next to `theta_S = 0` where [`to_axis`] takes the curve from rays (radians).
const AXIS_BAND: f64 = 0.6;
/// The fractions of the last point's angle of the rays of [`to_axis`].
const AXIS_RAYS: [f64; 6] = [0.6, 0.35, 0.2, 0.1, 0.04, 0.015];

/// Where the trace comes this close to `theta_S = 0` (relative to the largest `|theta_S|`
/// on it, if below 1) it ends there ([`near_axis`]).
const NEAR_AXIS: f64 = 2e-3;

/// One traced arc: from a seed both ways, in order, with its two stops.
#[derive(Debug, Clone)]
pub(super) struct Arc {
    pub(super) kind: CurveType,
    pub(super) p: u8,
    /// the sign of theta_A of its seed ray
    pub(super) side: f64,
    /// index of the seed in `points`
    pub(super) seed: usize,
    pub(super) points: Vec<CurvePoint>,
    pub(super) stops: [Stop; 2],
}

/// The arc through the seed of the first fitting ray among `rays` (indices into
/// [`ray_targets`]).
pub(super) fn trace_arc(
    d: f64,
    kind: CurveType,
    p: u8,
    side: f64,
    rays: std::ops::Range<usize>,
    start: &Shape,
    opts: &CurveOptions,
) -> Result<Arc, CurveError> {
    let targets = ray_targets(kind, p, side);
    let seed = targets[rays.start.min(targets.len())..rays.end.min(targets.len())]
        .iter()
        .find_map(|&tg| {
            let q = match kind {
                CurveType::One => seed_on_ray(d, start, tg, opts),
                CurveType::Two => seed_on_ray_to(d, start, tg, opts, SEED_TOL),
            };
            q.filter(|q| seed_fits(kind, q))
        })
        .ok_or(CurveError::Seed { kind, p })?;
    // inner side: towards the origin; first tangent: normal to the ray
    let inner = unit([-seed.theta_a, -seed.theta_s]);
    let mut t = [-inner[1], inner[0]];
    // the tangent at the seed, from a tiny step (the curve need not be normal to the ray;
    // the corrector's normal points outwards, as in the trace)
    let eps = 1e-3;
    if let Some(q) = correct(
        d,
        [seed.theta_a + eps * t[0], seed.theta_s + eps * t[1]],
        [-t[1], t[0]],
        20.0 * eps,
        &seed.shape,
        opts.m_max,
        |_| true,
    ) {
        let dt = [q.theta_a - seed.theta_a, q.theta_s - seed.theta_s];
        if dt[0] * t[0] + dt[1] * t[1] > 0.0 {
            t = unit(dt);
        }
    }
    let (mut fw, mut s1) = trace_dir(d, kind, seed, t, inner, opts);
    let (mut bw, mut s0) = trace_dir(d, kind, seed, [-t[0], -t[1]], inner, opts);
    red_on_pi(d, kind, &fw, &mut s1);
    red_on_pi(d, kind, &bw, &mut s0);
    to_axis(d, kind, start, &seed, &mut fw, &mut s1, opts);
    to_axis(d, kind, start, &seed, &mut bw, &mut s0, opts);
    if kind == CurveType::One {
        checked_cusp(d, start, &mut s0, opts);
        checked_cusp(d, start, &mut s1, opts);
    }
    let mut points: Vec<CurvePoint> = Vec::with_capacity(fw.len() + bw.len() + 3);
    let point_of = |s: &Stop| match s {
        Stop::ThetaSZero(q) | Stop::Cusp(q) | Stop::ThetaAPi(q) => Some(*q),
        Stop::Lost => None,
    };
    points.extend(point_of(&s0));
    points.extend(bw.into_iter().rev());
    let seed_index = points.len();
    points.push(seed);
    points.extend(fw);
    points.extend(point_of(&s1));
    Ok(Arc {
        kind,
        p,
        side,
        seed: seed_index,
        points,
        stops: [s0, s1],
    })
}
