//! The corrector of the trace of a snap curve (paper Sect. 4.1: the critical condition,
//! eqn `sistPOSnoflex` with a singular Jacobian, [`critical_point`], solved on a short
//! straight path in the `theta_A - theta_S` plane): from the previous critical state, or
//! from it moved into a neighbouring family where the curve crosses a grey line; and the
//! check that the traced state is the marginally stable one ([`stable_inside`], [`judge`]).

use super::polyline::unit;
use super::types::{CurveOptions, CurvePoint};
use crate::critical::critical_point;
use crate::critical_edge::loop_at_clamp;
use crate::critical_grey::{grey_critical_point, grey_states_near};
use crate::path::Path;
use snaprs_elastica::bracket::v_min;
use snaprs_elastica::{continued, neighbours, newton, Ends, Family, Shape};
use snaprs_stability::judge;

/// Whether the grey-line fallbacks ([`grey_critical_point`], [`grey_states_near`]) apply
/// to a state of the trace: on the type 2 curves (`|theta_A| >= pi`, the type rule of the
/// module docs). Type 1 is traced as before (its curves pass the edge of one end next to
/// the red spot, where the fallback would move its dataset's nodes by rounding).
fn type2_grey(sh: &Shape) -> bool {
    sh.ends.theta_a().abs() >= std::f64::consts::PI
}

/// The critical state on the straight path `a -> b` (in `(theta_A, theta_S)`) next to
/// `near`, starting the Newton at `tau0`; where that fails, on the reversed path `b -> a`
/// (the fold of a loop leaving a clamp is sought as the largest load parameter along the
/// path, [`edge_critical_point`](crate::edge_critical_point), so the path must cross the
/// curve from its stable side).
pub(super) fn solve_on(
    d: f64,
    a: [f64; 2],
    b: [f64; 2],
    near: &Shape,
    tau0: f64,
) -> Option<CurvePoint> {
    solve_along(d, a, b, near, tau0).or_else(|| solve_along(d, b, a, near, 1.0 - tau0))
}

/// [`solve_on`] in the one direction.
fn solve_along(d: f64, a: [f64; 2], b: [f64; 2], near: &Shape, tau0: f64) -> Option<CurvePoint> {
    let path = Path::from_as(&[(d, a[0], a[1]), (d, b[0], b[1])]).ok()?;
    // (type 2 next to a grey line, where that Newton fails: the solve across the window
    // edge, [`type2_grey`])
    let (tau, shape) = critical_point(&path, near, tau0).or_else(|| {
        type2_grey(near)
            .then(|| grey_critical_point(&path, near, tau0))
            .flatten()
    })?;
    let e = path.at(tau);
    Some(CurvePoint {
        theta_a: e.theta_a(),
        theta_s: e.theta_s(),
        shape,
    })
}

/// The critical state on the normal through `x` (half-width `w`), from `near`, among the
/// candidates `ok` accepts; where that fails, from `near` moved into each neighbouring
/// family (`m +- 1`, `m +- 2`, either `p`; the offset of `v` from the window edge `v_min`
/// kept, as in [`continued`](snaprs_elastica::continued)): the critical state crosses a
/// grey line there (an end of null curvature, on the window edge).
pub(super) fn correct(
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
pub(crate) fn stable_inside(d: f64, pt: &CurvePoint, inner: [f64; 2], opts: &CurveOptions) -> bool {
    if loop_at_clamp(&pt.shape) {
        return stable_inside_loop(d, pt, inner, opts);
    }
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
    let stable = |sh: &Shape| judge(sh, opts.scan).is_ok_and(|j| j.stable);
    // (next to a grey line: the states on either side of the fold solved across the edge)
    let grey = || type2_grey(&pt.shape) && grey_states_near(&pt.shape, ends).iter().any(stable);
    let ordinary = fams.into_iter().any(|fam| {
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
                    .is_some_and(|sh| stable(&sh))
            })
        })
    });
    ordinary || grey()
}

/// [`stable_inside`] for a loop leaving a clamp ([`loop_at_clamp`]): the lowest eigenvalue
/// falls to zero quadratically towards the critical point, so [`judge`] (its threshold)
/// calls the states within `~1e-4` of it critical; the state of the branch continued from
/// the critical one a step `1e-3` inside (or `1e-2`) must be stable.
fn stable_inside_loop(d: f64, pt: &CurvePoint, inner: [f64; 2], opts: &CurveOptions) -> bool {
    LOOP_INSIDE.into_iter().any(|eps| {
        Ends::from_as(d, pt.theta_a + eps * inner[0], pt.theta_s + eps * inner[1])
            .ok()
            .and_then(|ends| continued(&pt.shape, ends, opts.m_max))
            .is_some_and(|sh| judge(&sh, opts.scan).is_ok_and(|j| j.stable))
    })
}

/// The steps inside a loop's critical point at which [`stable_inside_loop`] judges.
const LOOP_INSIDE: [f64; 2] = [1e-3, 1e-2];
