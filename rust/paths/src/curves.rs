//! Snap curves at a fixed distance `d` (paper Sect. 4.1, Figs. `fig_incremdxp06`,
//! `fig_collectiond1`-`fig_collectiond2`; bifurcations Sect. 4.3): the curves in the
//! `theta_A - theta_S` plane where the state followed from the buckled start (`m = 2`,
//! `p = 0` or `1`, at `theta_A = theta_S = 0`) loses its stability, traced by continuing
//! the fold (`det J = 0` with the end conditions, [`crate::critical`]) in the second
//! parameter rather than by bisecting many rays.
//!
//! # Algorithm
//! 1. **Seeds**: rays from the origin are followed ([`follow`]) from the buckled start of
//!    each `p` to their snap, and the critical state of that snap is solved
//!    ([`critical_of`], kept only at the snap's `tau`; states next to the separatrix, where
//!    `det J / |J|^2` vanishes because `J` blows up, are no seeds). Type 1: one seed for
//!    each `p` and sign of `theta_A`. Type 2: a seed next to the axis (the arc through
//!    `theta_S = 0`) and, where that arc stops at a corner before `|theta_A| = pi`, a
//!    second from steeper rays (the arc through `|theta_A| = pi`), the two joined at their crossing.
//! 2. **Trace** (pseudo-arclength in the plane): secant predictor (step `h` from
//!    [`CurveOptions::spacing`], halved on failure or on a turn of more than ~18 degrees,
//!    regrown by 1.5 on success), corrector [`critical_point`] on a short straight path
//!    through the predicted point along the normal (the arclength condition: the correction
//!    is orthogonal to the tangent); a candidate must advance along the tangent. Where the
//!    Newton fails from the previous critical state, it restarts from that state moved with
//!    the window edge `v_min` (next to an end of null curvature the previous `(beta, v)`
//!    lies outside the window at the new ends), first in its own family, then in the
//!    neighbouring ones (`m +- 1`, `m +- 2`, either `p`: a grey line crossed). At every
//!    point one of the two equilibria next to it on the inner side (the seed's side) must
//!    be stable ([`judge`]): the traced state is the marginally stable one. A trace that
//!    creeps (20 steps below `1e-3` of the target) has met a corner and stops.
//! 3. **Ends** (the spots of Sect. 4.3):
//!    - type 1 at `theta_A = 0`: the cusp (the symmetric bifurcation, a yellow spot),
//!      solved on the line `theta_A = 0` from the symmetric guess `beta = 0` (the
//!      `beta`-held fallback of [`critical_point`]);
//!    - type 1 at `theta_S = 0`: the red spot, where the critical state tends to the state
//!      with null curvature at both ends ([`null_moment_state`], solved exactly: a full
//!      period of the inflectional elastica, chord `2E/K - 1 = d`); the fold Newton cannot
//!      reach it (the `(beta, v)` parametrisation is singular there), so the trace stops
//!      at `|theta_S| < 2e-3` and the exact state is taken where it lies next to the
//!      extrapolated crossing (`theta_S^(2/3)` linear in `theta_A`);
//!    - type 2 at `|theta_A| = pi`: the red spot (symmetric under the mirror `b` with the
//!      shift `theta_A -> theta_A - 2 pi`, eqns `mirrorconds`, `shifting`), solved on the
//!      line from the symmetric guess `beta = theta_A`;
//!    - type 2 at `theta_S = 0`: a yellow spot where the crossing is the stable
//!      null-moment state on the reversed resultant (`1 - 2E/K = d`, small `d`), else the
//!      crossing solved on the axis (no spot).
//! 4. **Resampling**: each curve is re-placed at [`CurveOptions::points`] points equally
//!    spaced in arclength (the cusp kept), each corrected independently (in parallel)
//!    from the nearest traced state.
//!
//! Independent arcs are traced in parallel on a pool of [`CurveOptions::threads`]; each
//! job's result depends on its inputs only, so the curves do not depend on the thread
//! count.
//!
//! # Curve types (the rule)
//! Classified by geometry, in the plane where `theta_A` is continued from the origin (not
//! shifted by eqn `shiftingrule`): a traced curve lying in `|theta_A| < pi` (it ends at
//! `theta_S = 0` and at its cusp on `theta_A = 0`) is **type 1** (orange); one lying in
//! `|theta_A| >= pi` (it ends on `|theta_A| = pi`) is **type 2** (brown). Shifted back into
//! `[-pi, pi]` (eqn `shiftingrule`) a type 2 curve lies next to `theta_A = +-pi`, as in the
//! paper's figures. The landing state of the snap is not used.
//!
//! # Mirrors
//! Each `p` is traced from its own seeds; the mirror symmetries (eqn `mirrorconds`) are
//! checked by the tests, not imposed: for a critical state with `m` inflections,
//! `theta_A -> -theta_A` maps `p` to `p` for even `m` and to `1 - p` for odd `m` (the
//! curvature at `s = 0` of the mirrored strip is the one at `s = l`), `theta_S -> -theta_S`
//! (both signs changed, mirror `c` composed with `b`) swaps `p` for even `m`, and the double
//! change swaps `p` always.

use crate::critical::critical_point;
use crate::follow::{critical_of, follow_branch, End, FollowError, FollowOptions};
use crate::path::Path;
use crate::start::buckled_start;
use snaprs_elastica::bracket::v_min;
use snaprs_elastica::{neighbours, newton, Ends, Family, Shape};
use snaprs_parallel::rayon_prelude::*;
use snaprs_parallel::{resolve_threads, with_pool};
use snaprs_stability::{judge, ScanOptions};
use std::f64::consts::PI;
use std::fmt;

/// How the curves are traced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveOptions {
    /// target step of the trace in the `theta_A - theta_S` plane (radians)
    pub spacing: f64,
    /// points per curve after resampling (equally spaced in arclength); 0 keeps the traced
    /// points
    pub points: usize,
    /// largest number of inflection points considered
    pub m_max: u32,
    /// threads (0: all cores)
    pub threads: usize,
    /// the stability scan
    pub scan: ScanOptions,
    /// check the state just inside every traced point stable (one [`judge`] a point)
    pub check_stable: bool,
    /// trace the type 2 curves too (the type 1 curves are always traced)
    pub type2: bool,
}

impl Default for CurveOptions {
    fn default() -> Self {
        CurveOptions {
            spacing: 0.05,
            points: 0,
            m_max: 2,
            threads: 0,
            scan: ScanOptions::default(),
            check_stable: true,
            type2: true,
        }
    }
}

/// Snap-back type (paper Sect. 4.1): orange (type 1) or brown (type 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CurveType {
    One,
    Two,
}

/// One point of a snap curve: the end rotations and the critical (marginally stable)
/// state there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvePoint {
    pub theta_a: f64,
    pub theta_s: f64,
    pub shape: Shape,
}

impl CurvePoint {
    /// `theta_A` shifted into `[-pi, pi]` (eqn `shiftingrule`).
    pub fn theta_a_shifted(&self) -> f64 {
        self.theta_a - 2.0 * PI * (0.5 + self.theta_a / (2.0 * PI)).floor()
    }
}

/// A traced snap curve: its type, the `p` of the buckled start whose state snaps on it,
/// and its points in order.
#[derive(Debug, Clone, PartialEq)]
pub struct SnapCurve {
    pub kind: CurveType,
    pub p: u8,
    pub points: Vec<CurvePoint>,
}

/// Red (pitchfork, no snap) or yellow (unstable-symmetric bifurcation at snap) spot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spot {
    pub kind: CurveType,
    pub p: u8,
    pub point: CurvePoint,
}

/// Both snap curves of each `p` at one `d`, and their spots.
#[derive(Debug, Clone, PartialEq)]
pub struct SnapCurves {
    pub d: f64,
    pub curves: Vec<SnapCurve>,
    pub red: Vec<Spot>,
    pub yellow: Vec<Spot>,
}

/// Why the curves could not be traced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CurveError {
    /// `d` outside `(0, 1)`.
    Distance(f64),
    /// No buckled stable start of this `p`.
    Start(u8),
    /// Following a seed ray failed.
    Follow(FollowError),
    /// No seed ray gave a resolvable critical state for this curve.
    Seed { kind: CurveType, p: u8 },
}

impl fmt::Display for CurveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CurveError::Distance(d) => write!(f, "d = {d} outside (0, 1)"),
            CurveError::Start(p) => write!(f, "no stable buckled start with p = {p}"),
            CurveError::Follow(e) => write!(f, "{e}"),
            CurveError::Seed { kind, p } => {
                write!(f, "no seed found for the {kind:?} curve of p = {p}")
            }
        }
    }
}

impl std::error::Error for CurveError {}

impl From<FollowError> for CurveError {
    fn from(e: FollowError) -> Self {
        CurveError::Follow(e)
    }
}

/// How one direction of a trace ended.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Stop {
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

/// The critical state on the straight path `a -> b` (in `(theta_A, theta_S)`) next to
/// `near`, starting the Newton at `tau0`.
fn solve_on(d: f64, a: [f64; 2], b: [f64; 2], near: &Shape, tau0: f64) -> Option<CurvePoint> {
    let path = Path::from_as(&[(d, a[0], a[1]), (d, b[0], b[1])]).ok()?;
    let (tau, shape) = critical_point(&path, near, tau0)?;
    let e = path.at(tau);
    Some(CurvePoint {
        theta_a: e.theta_a(),
        theta_s: e.theta_s(),
        shape,
    })
}

/// The critical state on the normal through `x` (half-width `w`), from `near`; where that
/// fails, from `near` moved into each neighbouring family (`m +- 1`, `m +- 2`, either `p`;
/// the offset of `v` from the window edge `v_min` kept, as in [`continued`]): the critical
/// state crosses a grey line there (an end of null curvature, on the window edge).
fn correct(
    d: f64,
    x: [f64; 2],
    n: [f64; 2],
    w: f64,
    near: &Shape,
    m_max: u32,
) -> Option<CurvePoint> {
    correct_if(d, x, n, w, near, m_max, |_| true)
}

/// [`correct`], the candidates restricted to those `ok` accepts.
fn correct_if(
    d: f64,
    x: [f64; 2],
    n: [f64; 2],
    w: f64,
    near: &Shape,
    m_max: u32,
    ok: impl Fn(&CurvePoint) -> bool,
) -> Option<CurvePoint> {
    let a = [x[0] - w * n[0], x[1] - w * n[1]];
    let b = [x[0] + w * n[0], x[1] + w * n[1]];
    let first = solve_on(d, a, b, near, 0.5);
    if let Some(q) = first.filter(&ok) {
        return Some(q);
    }
    let ends = Ends::from_as(d, x[0], x[1]).ok()?;
    if !matches!(near.family, Family::Inflectional { .. }) {
        return None;
    }
    let y = (near.v - v_min(near.ends, near.beta)).max(0.0);
    // its own family first: the start moved with the window edge (next to an end of
    // null curvature the previous (beta, v) may lie outside the window at the new ends)
    let mut fams = vec![near.family];
    fams.extend(neighbours(near.family, m_max));
    let from = |f: Family| {
        let guess = Shape::at(f, ends, near.beta, v_min(ends, near.beta) + y).ok()?;
        solve_on(d, a, b, &guess, 0.5).filter(&ok)
    };
    if let Some(q) = from(near.family) {
        return Some(q);
    }
    fams.into_iter().skip(1).filter_map(from).min_by(|p, q| {
        let dp = (p.theta_a - x[0]).hypot(p.theta_s - x[1]);
        let dq = (q.theta_a - x[0]).hypot(q.theta_s - x[1]);
        dp.total_cmp(&dq)
    })
}

/// Whether a state of the branch just inside `pt` (a step `eps` along `inner`) is stable:
/// next to a fold the stable and the unstable state lie `~ sqrt(eps)` apart along the null
/// vector of `J`, so both are sought (Newton from the critical state moved either way along
/// it) and one of them must be stable.
fn stable_inside(d: f64, pt: &CurvePoint, inner: [f64; 2], opts: &CurveOptions) -> bool {
    let eps = 1e-6;
    let Ok(ends) = Ends::from_as(d, pt.theta_a + eps * inner[0], pt.theta_s + eps * inner[1])
    else {
        return false;
    };
    let j = pt.shape.jacobian_v();
    // null vector of J: the row of larger norm, rotated
    let (r0, r1) = (j[0][0].hypot(j[0][1]), j[1][0].hypot(j[1][1]));
    let row = if r0 >= r1 { j[0] } else { j[1] };
    let nv = unit([-row[1], row[0]]);
    // next to a grey line the state inside may lie in a neighbouring family, or the
    // start outside the window: v also kept at its offset from the window edge
    let mut fams = vec![pt.shape.family];
    let m = pt.shape.inflections();
    fams.extend(
        neighbours(pt.shape.family, opts.m_max)
            .into_iter()
            .filter(|f| matches!(f, Family::Inflectional { m: m2, .. } if m2.abs_diff(m) == 1)),
    );
    let y = (pt.shape.v - v_min(pt.shape.ends, pt.shape.beta)).max(0.0);
    fams.into_iter().any(|fam| {
        [1.0, -1.0].into_iter().any(|sg| {
            let delta = sg * 3e-3;
            let b = pt.shape.beta + delta * nv[0];
            [
                pt.shape.v + delta * nv[1],
                v_min(ends, b) + y + delta * nv[1],
            ]
            .into_iter()
            .any(|v| {
                newton(fam, ends, b, v)
                    .ok()
                    .filter(|sh| (sh.beta - pt.shape.beta).hypot(sh.v - pt.shape.v) < 0.05)
                    .is_some_and(|sh| judge(&sh, opts.scan).is_ok_and(|j| j.stable))
            })
        })
    })
}

fn unit(v: [f64; 2]) -> [f64; 2] {
    let n = v[0].hypot(v[1]);
    [v[0] / n, v[1] / n]
}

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
        let n = [-t[1], t[0]];
        let next = correct_if(d, x, n, h, &cur.shape, opts.m_max, |q| {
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

/// Where the trace comes this close to `theta_S = 0` (relative to the largest `|theta_S|`
/// on it, if below 1) it ends there ([`near_axis`]).
const NEAR_AXIS: f64 = 2e-3;

/// The spot on `theta_S = 0` that the trace approaches through `a`, `b` (`|theta_S(b)| <
/// NEAR_AXIS`). There the critical state tends to one with null curvature at both ends
/// (where its family's `(beta, v)` parametrisation is singular, so the fold Newton cannot
/// reach it), which is solved exactly ([`null_moment_state`]) and taken if it lies next to
/// the extrapolated crossing:
/// - type 1 (a red spot) touches the axis tangentially, `|theta_A - a| ~ theta_S^(2/3)`
///   (observed: the distance to the exact state falls by `10^(2/3)` a decade of
///   `theta_S`), so `theta_S^(2/3)` is extrapolated linearly to its zero;
/// - type 2: the state on the reversed resultant (`beta = +-pi`), a yellow spot if it is
///   stable (only for small `d`); else the crossing is transversal and solved on the axis.
fn near_axis(d: f64, kind: CurveType, a: &CurvePoint, b: &CurvePoint) -> Stop {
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
            if let Some(q) = exact(true).filter(|q| {
                (q.theta_a - b.theta_a).abs() < 2e-2
                    && judge(&q.shape, ScanOptions::default()).is_ok_and(|j| j.stable)
            }) {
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

/// The line crossed between `a` and `b` that ends the trace, solved on the line.
fn crossing(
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
                return Some(
                    on_line(1, 0.0)
                        .map(Stop::ThetaSZero)
                        .unwrap_or_else(|| near_axis(d, kind, a, b)),
                );
            }
            for v in [PI, -PI] {
                if (a.theta_a - v) * (b.theta_a - v) <= 0.0 && a.theta_a != v {
                    return on_line(0, v).map(Stop::ThetaAPi).or(Some(Stop::Lost));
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
///   `beta`-held fallback of [`critical_point`]): a cusp (type 1) or a red spot (type 2);
/// - next to `theta_S = 0`: the critical state has (nearly) null curvature at both ends,
///   where the `(beta, v)` parametrisation of its family is singular; the crossing is
///   extrapolated along the last tangent where that is transversal (error `~ theta_S^2`),
///   else (a cusp, tangent along `theta_A`) `cur` is projected on the line (error
///   `~ |theta_S|^(2/3)`);
/// - otherwise the state is lost.
fn stop_at(d: f64, kind: CurveType, cur: &CurvePoint, t: [f64; 2], opts: &CurveOptions) -> Stop {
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
            if let Some(q) = symmetric(PI.copysign(cur.theta_a), cur.theta_s) {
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
        return Stop::ThetaSZero(CurvePoint {
            theta_a: cur.theta_a + f * t[0],
            theta_s: 0.0,
            shape: cur.shape,
        });
    }
    Stop::Lost
}

/// A seed: the critical state where the ray from the origin to `target` snaps.
fn seed_on_ray(d: f64, start: &Shape, target: [f64; 2], opts: &CurveOptions) -> Option<CurvePoint> {
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, target[0], target[1])]).ok()?;
    let fo = FollowOptions {
        m_max: opts.m_max,
        scan: opts.scan,
        ..FollowOptions::default()
    };
    let b = follow_branch(&path, start, fo).ok()?;
    let End::Snap { tau: snap, .. } = b.end else {
        return None;
    };
    // the critical state of this snap (critical_of may converge elsewhere from an
    // earlier step)
    let (tau, shape) = critical_of(&path, &b).filter(|(tc, _)| (tc - snap).abs() < 1e-6)?;
    let e = path.at(tau);
    Some(CurvePoint {
        theta_a: e.theta_a(),
        theta_s: e.theta_s(),
        shape,
    })
}

/// Whether a seed belongs to a curve of `kind`: type 1 lies in `|theta_A| < pi`, type 2 in
/// `|theta_A| > pi` (the rule of the module docs); states next to the separatrix
/// (`v > 10`, where `det J / |J|^2` vanishes because `J` blows up, not at a fold) are no
/// seeds.
fn seed_fits(kind: CurveType, q: &CurvePoint) -> bool {
    q.shape.v < 10.0
        && match kind {
            CurveType::One => q.theta_a.abs() < PI,
            CurveType::Two => q.theta_a.abs() > PI,
        }
}

/// One traced arc: from a seed both ways, in order, with its two stops.
#[derive(Debug, Clone)]
struct Arc {
    kind: CurveType,
    p: u8,
    /// the sign of theta_A of its seed ray
    side: f64,
    /// index of the seed in `points`
    seed: usize,
    points: Vec<CurvePoint>,
    stops: [Stop; 2],
}

/// The ray targets for the seeds of (kind, side): type 1 of `p = 0` lies in `theta_S > 0`,
/// type 2 of `p = 0` in `theta_S < 0` (rays of the other sign of `theta_S` for `p = 1`);
/// `side` is the sign of `theta_A`. Several rays, the first that fits is used.
fn ray_targets(kind: CurveType, p: u8, side: f64) -> Vec<[f64; 2]> {
    let s = if p == 0 { 1.0 } else { -1.0 };
    match kind {
        CurveType::One => [(1.0, 1.5), (0.5, 2.0), (2.0, 0.5)]
            .iter()
            .map(|&(a, b)| [side * a, s * b])
            .collect(),
        // below the axis, at the angles of TYPE2_RAYS (radius 7)
        CurveType::Two => TYPE2_RAYS
            .iter()
            .map(|&phi| [side * 7.0 * phi.cos(), s * 7.0 * phi.sin()])
            .collect(),
    }
}

/// Directions of the rays seeding type 2 (angle below the `theta_A` axis): the first
/// [`TYPE2_LOW`] next to the axis (the arc through `theta_S = 0`), the others steeper
/// (the arc through `|theta_A| = pi`). The type 2 curve may have a corner, where the fold
/// it follows meets a grey line (the state snapping beyond it is another one, found by
/// the steeper rays, e.g. `d = 0.5`).
const TYPE2_RAYS: [f64; 8] = [-0.1, -0.04, -0.2, -0.6, -0.5, -0.7, -0.45, -0.3];
const TYPE2_LOW: usize = 3;

/// The arc through the seed of the first fitting ray among `rays` (indices into
/// [`ray_targets`]).
fn trace_arc(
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
            let q = seed_on_ray(d, start, tg, opts);
            q.filter(|q| seed_fits(kind, q))
        })
        .ok_or(CurveError::Seed { kind, p })?;
    // inner side: towards the origin; first tangent: normal to the ray
    let inner = unit([-seed.theta_a, -seed.theta_s]);
    let mut t = [-inner[1], inner[0]];
    // the tangent at the seed, from a tiny step (the curve need not be normal to the ray)
    let eps = 1e-3;
    if let Some(q) = correct(
        d,
        [seed.theta_a + eps * t[0], seed.theta_s + eps * t[1]],
        [-t[1], t[0]],
        20.0 * eps,
        &seed.shape,
        opts.m_max,
    ) {
        let dt = [q.theta_a - seed.theta_a, q.theta_s - seed.theta_s];
        if dt[0] * t[0] + dt[1] * t[1] > 0.0 {
            t = unit(dt);
        }
    }
    let (fw, s1) = trace_dir(d, kind, seed, t, inner, opts);
    let (bw, s0) = trace_dir(d, kind, seed, [-t[0], -t[1]], inner, opts);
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
            correct(d, x, [-t[1], t[0]], w, near, m_max)
                .filter(|q| (q.theta_a - x[0]).hypot(q.theta_s - x[1]) <= w)
                .unwrap_or(if f < 0.5 { *a } else { *b })
        })
        .collect()
}

/// [`resample`] on each side of an exact cusp (a point on `theta_A = 0`, kept), the
/// points shared in proportion to the lengths.
fn resample_keeping_cusp(d: f64, pts: &[CurvePoint], n: usize, m_max: u32) -> Vec<CurvePoint> {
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

/// The snap curves of both types for both buckled starts at distance `d` (paper Sect. 4.1
/// and 4.3; see the module docs for the algorithm and the type rule).
///
/// Curves: type 1 of each `p` (one curve, from its red spot at `theta_S = 0`, `theta_A < 0`,
/// through the cusp on `theta_A = 0` to its red spot at `theta_A > 0`), type 2 of each `p`
/// (two curves, at `theta_A > pi` and `theta_A < -pi` in the continued plane, each from its
/// red spot on `|theta_A| = pi`).
pub fn snap_curves(d: f64, opts: CurveOptions) -> Result<SnapCurves, CurveError> {
    if !(d > 0.0 && d < 1.0) {
        return Err(CurveError::Distance(d));
    }
    let starts = [
        buckled_start(d, 0, opts.scan).ok_or(CurveError::Start(0))?,
        buckled_start(d, 1, opts.scan).ok_or(CurveError::Start(1))?,
    ];
    // phase 1: type 1 (each p and side of theta_A) and the type 2 arcs through
    // theta_S = 0; phase 2: the type 2 arcs through |theta_A| = pi where the first arc did
    // not get there (a corner)
    type Job = (CurveType, u8, f64, std::ops::Range<usize>);
    let mut jobs: Vec<Job> = Vec::new();
    for kind in [CurveType::One, CurveType::Two] {
        if kind == CurveType::Two && !opts.type2 {
            continue;
        }
        for p in [0u8, 1] {
            for side in [1.0, -1.0] {
                jobs.push(match kind {
                    CurveType::One => (kind, p, side, 0..3),
                    CurveType::Two => (kind, p, side, 0..TYPE2_LOW),
                });
            }
        }
    }
    let run = |jobs: &[Job]| -> Vec<Result<Arc, CurveError>> {
        jobs.par_iter()
            .map(|(kind, p, side, rays)| {
                trace_arc(
                    d,
                    *kind,
                    *p,
                    *side,
                    rays.clone(),
                    &starts[*p as usize],
                    &opts,
                )
            })
            .collect()
    };
    let threads = resolve_threads(Some(opts.threads));
    with_pool(threads, || {
        let mut arcs = run(&jobs);
        let second: Vec<Job> = jobs
            .iter()
            .zip(&arcs)
            .filter(|((kind, ..), arc)| {
                // (where no ray next to the axis gave a seed, none is sought further)
                *kind == CurveType::Two
                    && arc
                        .as_ref()
                        .is_ok_and(|a| !a.stops.iter().any(|s| matches!(s, Stop::ThetaAPi(_))))
            })
            .map(|((kind, p, side, _), _)| (*kind, *p, *side, TYPE2_LOW..TYPE2_RAYS.len()))
            .collect();
        arcs.extend(run(&second));
        // a type 2 arc without a seed (none of its rays snaps at a resolvable fold, e.g.
        // next to d = 1) is left out; a type 1 curve is required
        let arcs = arcs
            .into_iter()
            .filter(|a| {
                !matches!(
                    a,
                    Err(CurveError::Seed {
                        kind: CurveType::Two,
                        ..
                    })
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        assemble(d, arcs, &opts)
    })
}

/// Both end moments below [`NULL_MOMENT`] (in `B/l`).
pub fn null_moments(sh: &Shape) -> bool {
    sh.end_moments()
        .is_ok_and(|(a, b)| a.abs() < NULL_MOMENT && b.abs() < NULL_MOMENT)
}

/// End moments below this are null (the type 2 crossings of `theta_S = 0`).
pub const NULL_MOMENT: f64 = 0.05;

/// Distance from `(x, y)` to the polyline `pts`.
fn to_polyline(pts: &[CurvePoint], x: f64, y: f64) -> f64 {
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
fn segments_cross(a0: [f64; 2], a1: [f64; 2], b0: [f64; 2], b1: [f64; 2]) -> Option<f64> {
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

/// The type 2 curve from its arc through `theta_S = 0` (`a`) and its arc through
/// `|theta_A| = pi` (`b`): one arc if `b`'s seed lies on `a` (the same fold); else two
/// folds meeting at a corner, each cut where it crosses the other (beyond the corner a
/// fold is no longer where the followed state snaps), keeping the part through its own
/// seed (a snap found by following its ray), and joined there.
fn join_at_corner(a: &Arc, b: &Arc) -> Vec<CurvePoint> {
    let sb = &b.points[b.seed];
    if to_polyline(&a.points, sb.theta_a, sb.theta_s) < 2e-3 {
        return a.points.clone();
    }
    let xy = |q: &CurvePoint| [q.theta_a, q.theta_s];
    // the crossing nearest to the seeds
    let mut best: Option<(usize, usize, f64)> = None;
    for ka in 0..a.points.len().saturating_sub(1) {
        for kb in 0..b.points.len().saturating_sub(1) {
            if let Some(t) = segments_cross(
                xy(&a.points[ka]),
                xy(&a.points[ka + 1]),
                xy(&b.points[kb]),
                xy(&b.points[kb + 1]),
            ) {
                let cost = ka.abs_diff(a.seed) + kb.abs_diff(b.seed);
                if best.is_none_or(|(ba, bb, _)| cost < ba.abs_diff(a.seed) + bb.abs_diff(b.seed)) {
                    best = Some((ka, kb, t));
                }
            }
        }
    }
    // a's part through its seed up to the corner, then b's from the corner through its
    // seed: oriented so that the corner joins them
    let (mut pa, mut pb): (Vec<CurvePoint>, Vec<CurvePoint>) = match best {
        Some((ka, kb, t)) => {
            let (p0, p1) = (&a.points[ka], &a.points[ka + 1]);
            let corner = CurvePoint {
                theta_a: p0.theta_a + t * (p1.theta_a - p0.theta_a),
                theta_s: p0.theta_s + t * (p1.theta_s - p0.theta_s),
                shape: if t < 0.5 { p0.shape } else { p1.shape },
            };
            let mut pa: Vec<CurvePoint> = if ka >= a.seed {
                a.points[..=ka].to_vec()
            } else {
                a.points[ka + 1..].iter().rev().copied().collect()
            };
            pa.push(corner);
            let pb: Vec<CurvePoint> = if kb >= b.seed {
                b.points[..=kb].iter().rev().copied().collect()
            } else {
                b.points[kb + 1..].to_vec()
            };
            (pa, pb)
        }
        None => (a.points.clone(), b.points.clone()),
    };
    // orient: a's end next to b's start
    let dist =
        |p: &CurvePoint, q: &CurvePoint| (p.theta_a - q.theta_a).hypot(p.theta_s - q.theta_s);
    if best.is_none() {
        let (a0, a1) = (pa[0], pa[pa.len() - 1]);
        let (b0, b1) = (pb[0], pb[pb.len() - 1]);
        let options = [
            (dist(&a1, &b0), false, false),
            (dist(&a1, &b1), false, true),
            (dist(&a0, &b0), true, false),
            (dist(&a0, &b1), true, true),
        ];
        let (_, ra, rb) = options
            .into_iter()
            .min_by(|x, y| x.0.total_cmp(&y.0))
            .expect("four options");
        if ra {
            pa.reverse();
        }
        if rb {
            pb.reverse();
        }
    }
    pa.extend(pb);
    pa
}

fn assemble(d: f64, arcs: Vec<Arc>, opts: &CurveOptions) -> Result<SnapCurves, CurveError> {
    let mut red = Vec::new();
    let mut yellow = Vec::new();
    let mut raw: Vec<(CurveType, u8, Vec<CurvePoint>)> = Vec::new();
    for arc in &arcs {
        for s in &arc.stops {
            match (arc.kind, s) {
                (CurveType::One, Stop::ThetaSZero(q)) | (CurveType::Two, Stop::ThetaAPi(q)) => red
                    .push(Spot {
                        kind: arc.kind,
                        p: arc.p,
                        point: *q,
                    }),
                // a bifurcation only where the state there has null curvature at both ends
                // (Sect. 4.3, footnote: m = 1, only for d <= 0.369)
                (CurveType::Two, Stop::ThetaSZero(q)) if null_moments(&q.shape) => {
                    yellow.push(Spot {
                        kind: arc.kind,
                        p: arc.p,
                        point: *q,
                    })
                }
                (_, Stop::Cusp(q)) => {
                    // the two halves of type 1 share their cusp: recorded once
                    let dup = yellow.iter().any(|y: &Spot| {
                        y.kind == arc.kind
                            && y.p == arc.p
                            && (y.point.theta_a - q.theta_a).abs() < 1e-6
                            && (y.point.theta_s - q.theta_s).abs() < 1e-6
                    });
                    if !dup {
                        yellow.push(Spot {
                            kind: arc.kind,
                            p: arc.p,
                            point: *q,
                        })
                    }
                }
                _ => {}
            }
        }
    }
    // type 1: the two halves of each p joined at the cusp, ordered by theta_A
    for p in [0u8, 1] {
        let halves: Vec<&Arc> = arcs
            .iter()
            .filter(|a| a.kind == CurveType::One && a.p == p)
            .collect();
        let mut pts: Vec<CurvePoint> = Vec::new();
        for h in halves {
            let mut v = h.points.clone();
            v.sort_by(|a, b| a.theta_a.total_cmp(&b.theta_a));
            pts.extend(v);
        }
        pts.sort_by(|a, b| a.theta_a.total_cmp(&b.theta_a));
        pts.dedup_by(|a, b| {
            (a.theta_a - b.theta_a).abs() < 1e-9 && (a.theta_s - b.theta_s).abs() < 1e-9
        });
        raw.push((CurveType::One, p, pts));
    }
    for p in [0u8, 1] {
        for side in [1.0, -1.0] {
            let two: Vec<&Arc> = arcs
                .iter()
                .filter(|a| a.kind == CurveType::Two && a.p == p && a.side == side)
                .collect();
            let pts = match two[..] {
                [a] => a.points.clone(),
                [a, b] => join_at_corner(a, b),
                _ => continue,
            };
            raw.push((CurveType::Two, p, pts));
        }
    }
    let curves = raw
        .into_iter()
        .map(|(kind, p, pts)| SnapCurve {
            kind,
            p,
            points: if opts.points > 0 {
                resample_keeping_cusp(d, &pts, opts.points, opts.m_max)
            } else {
                pts
            },
        })
        .collect();
    Ok(SnapCurves {
        d,
        curves,
        red,
        yellow,
    })
}
