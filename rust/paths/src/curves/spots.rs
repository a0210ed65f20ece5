//! The ends of a traced snap curve: the red and yellow spots of Sect. 4.3 (eqns
//! `mirrorconds`, `shifting`). Where a trace stops ([`Stop`]): on `theta_S = 0` (type 1:
//! the red spot, the exact state with null curvature at both ends, [`null_moment_state`];
//! type 2: a yellow spot where that state is stable, else the crossing), at the cusp on
//! `theta_A = 0` (type 1: the symmetric bifurcation, a yellow spot), or on
//! `|theta_A| = pi` (type 2: a red spot), each solved on its line.

use super::correct::solve_on;
use super::types::{CurveOptions, CurvePoint, CurveType};
use super::yellow::yellow_exists;
use snaprs_elastica::bracket::v_min;
use snaprs_elastica::{Ends, Family, Shape};
use std::f64::consts::PI;

/// How one direction of a trace ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Stop {
    /// crossed `theta_S = 0` (the point solved on it)
    ThetaSZero(CurvePoint),
    /// reached the cusp on `theta_A = 0`
    Cusp(CurvePoint),
    /// reached `|theta_A| = pi`
    ThetaAPi(CurvePoint),
    /// the critical state could not be resolved further
    Lost,
}

/// The state with null curvature at both ends and one interior inflection at
/// `theta_S = 0` (Sect. 4.3: the red spots of type 1, `upper = false`, and the yellow spots
/// of type 2, `upper = true`): a full period of the inflectional elastica (eqn `rotasol`,
/// `theta = beta + 2 arcsin(eta sn u)` from `u = K` to `5K`), so `theta_0 = theta_l =
/// beta + 2 arcsin eta` and the chord `|2E/K - 1| = d` lies along the resultant, `beta = 0`
/// (`2E/K - 1 = d`) or `beta = pi` (`1 - 2E/K = d`, `upper`). Solved for `theta_A` by
/// bisection on the first end condition (the second vanishes by symmetry), with
/// `eta = sin((theta_A - beta)/2)` on the window edge (`v = v_min`), in the family `m = 1`
/// and the `p` given. `sign` is the sign of `theta_A` (for `upper`, `beta = sign pi`,
/// the mirror `theta_A -> -theta_A`).
pub fn null_moment_state(d: f64, upper: bool, sign: f64, p: u8) -> Option<CurvePoint> {
    let beta = if upper { PI.copysign(sign) } else { 0.0 };
    let fam = Family::Inflectional { m: 1, p };
    let at = |half: f64| -> Option<Shape> {
        // half = arcsin(eta) in (0, pi/2)
        let ta = beta + sign * 2.0 * half;
        let ends = Ends::from_as(d, ta, 0.0).ok()?;
        Shape::at(fam, ends, beta, v_min(ends, beta)).ok()
    };
    let r = |half: f64| at(half).map(|sh| sh.residual()[0]);
    // 2E/K - 1 runs from 1 (eta = 0) to -1 (eta = 1), through 0 at arcsin(0.9089)
    let split = 0.908_9f64.asin();
    let (mut lo, mut hi) = if upper {
        (split, 0.5 * PI - 1e-7)
    } else {
        (1e-2, split)
    };
    let (mut flo, fhi) = (r(lo)?, r(hi)?);
    if flo * fhi > 0.0 {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let fm = r(mid)?;
        if (fm > 0.0) == (flo > 0.0) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    let sh = at(0.5 * (lo + hi))?;
    let res = sh.residual();
    (res[0].abs().max(res[1].abs()) < 1e-7).then_some(CurvePoint {
        theta_a: sh.ends.theta_a(),
        theta_s: 0.0,
        shape: sh,
    })
}

/// The spot on `theta_S = 0` that the trace approaches through `a`, `b` (`|theta_S(b)| <
/// NEAR_AXIS`). There the critical state tends to one with null curvature at both ends
/// (where its family's `(beta, v)` parametrisation is singular, so the fold Newton cannot
/// reach it), which is solved exactly ([`null_moment_state`]) and taken if it lies next to
/// the extrapolated crossing:
/// - type 1 (a red spot) touches the axis tangentially, `|theta_A - a| ~ theta_S^(2/3)`
///   (observed: the distance to the exact state falls by `10^(2/3)` a decade of
///   `theta_S`), so `theta_S^(2/3)` is extrapolated linearly to its zero;
/// - type 2: the state on the reversed resultant (`beta = +-pi`), a yellow spot if it is
///   critical by its sliding mode alone ([`yellow_exists`]: `d` below the threshold
///   [`yellow_threshold`](super::yellow_threshold), 0.36994); else the crossing is
///   transversal and solved on the axis.
pub(super) fn near_axis(d: f64, kind: CurveType, a: &CurvePoint, b: &CurvePoint) -> Stop {
    let sign = 1f64.copysign(b.theta_a);
    let exact = |upper: bool| {
        [0u8, 1]
            .into_iter()
            .find_map(|p| null_moment_state(d, upper, sign, p))
    };
    let (ua, ub) = (
        a.theta_s.abs().powf(2.0 / 3.0),
        b.theta_s.abs().powf(2.0 / 3.0),
    );
    let extrap = if a.theta_s * b.theta_s > 0.0 && ua != ub {
        b.theta_a - ub * (b.theta_a - a.theta_a) / (ub - ua)
    } else {
        b.theta_a
    };
    match kind {
        CurveType::One => {
            if let Some(q) = exact(false).filter(|q| (q.theta_a - extrap).abs() < 1e-2) {
                return Stop::ThetaSZero(q);
            }
            Stop::ThetaSZero(CurvePoint {
                theta_a: extrap,
                theta_s: 0.0,
                shape: b.shape,
            })
        }
        CurveType::Two => {
            if let Some(q) = yellow_near(d, b.theta_a) {
                return Stop::ThetaSZero(q);
            }
            // transversal: solved on the axis
            let w = 0.05;
            solve_on(d, [b.theta_a - w, 0.0], [b.theta_a + w, 0.0], &b.shape, 0.5).map_or(
                Stop::ThetaSZero(CurvePoint {
                    theta_a: b.theta_a,
                    theta_s: 0.0,
                    shape: b.shape,
                }),
                |mut q| {
                    q.theta_s = 0.0;
                    Stop::ThetaSZero(q)
                },
            )
        }
    }
}

/// The yellow spot of type 2 on `theta_S = 0` within [`YELLOW_WINDOW`] of `theta_a`, if
/// the null-moment state on the reversed resultant is one ([`yellow_exists`]).
fn yellow_near(d: f64, theta_a: f64) -> Option<CurvePoint> {
    let sign = 1f64.copysign(theta_a);
    [0u8, 1]
        .into_iter()
        .find_map(|p| null_moment_state(d, true, sign, p))
        .filter(|q| (q.theta_a - theta_a).abs() < YELLOW_WINDOW && yellow_exists(&q.shape))
}

/// Largest distance in `theta_A` between a type 2 trace's crossing of `theta_S = 0`
/// (extrapolated) and the yellow spot it ends at (radians).
pub const YELLOW_WINDOW: f64 = 2e-2;

/// The line crossed between `a` and `b` that ends the trace, solved on the line.
pub(super) fn crossing(
    d: f64,
    kind: CurveType,
    a: &CurvePoint,
    b: &CurvePoint,
    opts: &CurveOptions,
) -> Option<Stop> {
    let on_line = |axis: usize, value: f64| -> Option<CurvePoint> {
        // a path along the line, over the span of the step (and a margin)
        let other = 1 - axis;
        let (xa, xb) = ([a.theta_a, a.theta_s][other], [b.theta_a, b.theta_s][other]);
        let (lo, hi) = (xa.min(xb), xa.max(xb));
        let m = (hi - lo).max(1e-3);
        let mk = |o: f64| {
            let mut p = [0.0; 2];
            p[axis] = value;
            p[other] = o;
            p
        };
        let va = [a.theta_a, a.theta_s][axis];
        let vb = [b.theta_a, b.theta_s][axis];
        let f = (value - va) / (vb - va);
        let guess = xa + f * (xb - xa);
        let (p0, p1) = (mk(lo - m), mk(hi + m));
        let tau0 = ((guess - (lo - m)) / (hi - lo + 2.0 * m)).clamp(0.0, 1.0);
        let near = if f < 0.5 { &a.shape } else { &b.shape };
        solve_on(d, p0, p1, near, tau0)
            .or_else(|| solve_on(d, p0, p1, if f < 0.5 { &b.shape } else { &a.shape }, tau0))
            .map(|mut q| {
                if axis == 0 {
                    q.theta_a = value;
                } else {
                    q.theta_s = value;
                }
                q
            })
    };
    match kind {
        CurveType::One => {
            if a.theta_s * b.theta_s <= 0.0 && a.theta_s != 0.0 {
                return on_line(1, 0.0).map(Stop::ThetaSZero).or(Some(Stop::Lost));
            }
            if a.theta_a * b.theta_a <= 0.0 && a.theta_a != 0.0 {
                // the cusp: solved on the line from the symmetric guess
                return Some(match stop_at(d, kind, a, [0.0, 0.0], opts) {
                    Stop::Cusp(q) => Stop::Cusp(q),
                    _ => on_line(0, 0.0).map_or(Stop::Lost, Stop::Cusp),
                });
            }
            None
        }
        CurveType::Two => {
            if a.theta_s * b.theta_s <= 0.0 && a.theta_s != 0.0 {
                // the yellow spot where the crossing is the null-moment state, else the
                // crossing solved on the axis
                let f = a.theta_s / (a.theta_s - b.theta_s);
                let ta = a.theta_a + f * (b.theta_a - a.theta_a);
                if let Some(q) = yellow_near(d, ta) {
                    return Some(Stop::ThetaSZero(q));
                }
                return Some(
                    on_line(1, 0.0)
                        .map(Stop::ThetaSZero)
                        .unwrap_or_else(|| near_axis(d, kind, a, b)),
                );
            }
            for v in [PI, -PI] {
                if (a.theta_a - v) * (b.theta_a - v) <= 0.0 && a.theta_a != v {
                    // (the red spot ends the traced fold: a symmetric state of the branch
                    // of `a`, else the one solved next to `a` on the line, [`stop_at`])
                    return Some(
                        on_line(0, v)
                            .filter(|q| red_spot_of(q, a))
                            .map_or_else(|| stop_at(d, kind, a, [0.0, 0.0], opts), Stop::ThetaAPi),
                    );
                }
            }
            None
        }
    }
}

/// Why a trace could not go on from `cur` (the fold Newton is singular there, or the
/// state just inside stopped being stable):
/// - next to `theta_A = 0` (type 1) or `|theta_A| = pi` (type 2) the symmetric
///   bifurcation, solved on that line from the symmetric guess `beta = theta_A` (the
///   `beta`-held fallback of [`critical_point`](crate::critical_point)): a cusp (type 1) or a red spot (type 2);
/// - next to `theta_S = 0`: the critical state has (nearly) null curvature at both ends,
///   where the `(beta, v)` parametrisation of its family is singular; the crossing is
///   extrapolated along the last tangent where that is transversal (error `~ theta_S^2`),
///   else (a cusp, tangent along `theta_A`) `cur` is projected on the line (error
///   `~ |theta_S|^(2/3)`);
/// - otherwise the state is lost.
pub(super) fn stop_at(
    d: f64,
    kind: CurveType,
    cur: &CurvePoint,
    t: [f64; 2],
    opts: &CurveOptions,
) -> Stop {
    let _ = opts;
    // the window on the line: next to a cusp, theta_S differs from the cusp's by
    // ~ |theta_A|^(2/3); a wider window may hold another root of the symmetric branch
    let symmetric = |ta: f64, ts: f64| -> Option<CurvePoint> {
        let ends = Ends::from_as(d, ta, ts).ok()?;
        // v as it is, or kept at its offset from the window edge
        let y = (cur.shape.v - v_min(cur.shape.ends, cur.shape.beta)).max(0.0);
        [cur.shape.v, v_min(ends, ta) + y]
            .into_iter()
            .filter_map(|v| Shape::at(cur.shape.family, ends, ta, v).ok())
            .find_map(|guess| {
                [0.02, 0.05].into_iter().find_map(|w| {
                    solve_on(d, [ta, ts - w], [ta, ts + w], &guess, 0.5)
                        .filter(|q| (q.theta_s - ts).abs() < w)
                })
            })
    };
    match kind {
        CurveType::One if cur.theta_a.abs() < 0.05 => {
            if let Some(q) = symmetric(0.0, cur.theta_s) {
                return Stop::Cusp(q);
            }
        }
        CurveType::Two if (cur.theta_a.abs() - PI).abs() < 0.05 => {
            if let Some(q) =
                symmetric(PI.copysign(cur.theta_a), cur.theta_s).filter(|q| red_spot_of(q, cur))
            {
                return Stop::ThetaAPi(q);
            }
        }
        _ => {}
    }
    if cur.theta_s.abs() < 1e-2 {
        let f = if t[1].abs() > 0.1 {
            -cur.theta_s / t[1]
        } else {
            0.0
        };
        if kind == CurveType::Two {
            if let Some(q) = yellow_near(d, cur.theta_a + f * t[0]) {
                return Stop::ThetaSZero(q);
            }
        }
        return Stop::ThetaSZero(CurvePoint {
            theta_a: cur.theta_a + f * t[0],
            theta_s: 0.0,
            shape: cur.shape,
        });
    }
    Stop::Lost
}

/// Whether `q`, solved on `|theta_A| = pi`, is the red spot of the fold traced up to `a`:
/// symmetric (mirror `b` with the shift: `M_0 = M_l`) and on the same branch (`v` within
/// [`RED_DV`] of `a`'s). At `d = 0.64` the solve on the line from the last step's states
/// converged to another symmetric state, a tight loop (`m = 0`, `v = 17.9`, `|theta_S|`
/// 3.126 against the red spot's 3.0988 with `v = 4.58`).
fn red_spot_of(q: &CurvePoint, a: &CurvePoint) -> bool {
    (q.shape.v - a.shape.v).abs() < RED_DV
        && q.shape
            .end_moments()
            .is_ok_and(|(m0, ml)| (m0 - ml).abs() <= 1e-3 * (1.0 + m0.abs().max(ml.abs())))
}

/// Largest change of `v` from the last traced state to the red spot.
pub const RED_DV: f64 = 1.0;

/// Both end moments below [`NULL_MOMENT`] (in `B/l`).
pub fn null_moments(sh: &Shape) -> bool {
    sh.end_moments()
        .is_ok_and(|(a, b)| a.abs() < NULL_MOMENT && b.abs() < NULL_MOMENT)
}

/// End moments below this are null (the type 2 crossings of `theta_S = 0`).
pub const NULL_MOMENT: f64 = 0.05;

/// Largest difference in `theta_S` between the cusp solved on `theta_A = 0` and the
/// symmetric snap of the ray along it before the ray's is taken (radians).
pub const CUSP_AGREE: f64 = 1e-7;

/// The type 1 cusp checked against the symmetric snap itself: the ray along `theta_A = 0`
/// followed from the buckled `start` to where it loses stability (`seed_on_ray`, its
/// critical state solved). The solve on the line from the symmetric guess may converge to
/// a later root of the symmetric branch (for `d >~ 0.93` a second critical state lies
/// within `~4e-3` above the first, where the branch is already unstable); the cusp is the
/// first, where the branch followed from the origin loses stability, so where the two
/// differ by more than [`CUSP_AGREE`] the ray's is kept.
pub(super) fn checked_cusp(d: f64, start: &Shape, stop: &mut Stop, opts: &CurveOptions) {
    let Stop::Cusp(q) = *stop else {
        return;
    };
    let target = [0.0, 3.0_f64.copysign(q.theta_s)];
    if let Some(r) = super::seed::seed_on_ray(d, start, target, opts) {
        if (r.theta_s - q.theta_s).abs() > CUSP_AGREE && r.theta_a.abs() < 1e-12 {
            *stop = Stop::Cusp(CurvePoint { theta_a: 0.0, ..r });
        }
    }
}
