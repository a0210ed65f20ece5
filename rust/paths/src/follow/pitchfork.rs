//! The pitchforks met along a followed branch (paper Sect. 4.3, Figs. `bifurcation1`,
//! `bifurcation2`: the red spots): where the followed state stops being stable, or where
//! it crosses a grey line hinged at both ends, and more than one stable branch goes on
//! from it. The stable states just beyond a critical point are enumerated
//! ([`stable_beyond`]), and the chosen branch is led away from the pitchfork along
//! `sqrt(tau - tau*)` ([`leave`]), where Newton would otherwise fall onto the others.

use super::events::{grey_point, Event, EventKind};
use super::step::{step_at, FollowError, FollowOptions, Step};
use crate::path::Path;
use snaprs_elastica::{energy_and_moments, equilibria, newton, Shape};
use snaprs_stability::judge;

/// How far beyond a critical point (in `tau`) branches through it are looked for.
const BEYOND: [f64; 2] = [1e-6, 1e-5];

/// The stable states at `tc + delta` that go on from the critical state `crit` (at `tc`),
/// for the first `delta` of [`BEYOND`] that has any: every equilibrium there is
/// enumerated (Newton from nearby seeds misses the branches of a pitchfork, which leave
/// the critical state along the window's edge), and a state goes on from `crit` if its
/// energy and end moments lie within `50 sqrt(delta)` (relative) of the critical ones: a
/// branch through the critical point moves by `O(sqrt(delta))` at most, a snap's landing
/// by a finite amount. Ordered by `M_0`, then `p`.
pub(super) fn stable_beyond(
    path: &Path,
    crit: &Shape,
    tc: f64,
    opts: FollowOptions,
) -> Result<(f64, Vec<Shape>), FollowError> {
    let kc = energy_and_moments(crit);
    let scale = 1.0 + kc.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for delta in BEYOND {
        let t = tc + delta;
        if t > 1.0 {
            break;
        }
        let mut found: Vec<Shape> = Vec::new();
        for sh in equilibria(path.at(t), opts.m_max) {
            let k = energy_and_moments(&sh);
            let near = (0..3).all(|i| (k[i] - kc[i]).abs() <= 50.0 * delta.sqrt() * scale);
            if near && judge(&sh, opts.scan)?.stable {
                found.push(sh);
            }
        }
        if !found.is_empty() {
            found.sort_by(|a, b| {
                let (ka, kb) = (energy_and_moments(a), energy_and_moments(b));
                ka[1]
                    .total_cmp(&kb[1])
                    .then(a.p().unwrap_or(0).cmp(&b.p().unwrap_or(0)))
            });
            return Ok((t, found));
        }
    }
    Ok((tc, Vec::new()))
}

/// A pitchfork's branch `state` (at `t1`) led away from the critical state `crit` (at
/// `tc`): `t - tc` grows fourfold a step, up to [`LEAVE_TO`], Newton in its family from
/// the branch's parameters extrapolated as `sqrt(t - tc)` (a pitchfork's branches leave
/// it so), which keeps Newton off the other branches; stops where Newton fails.
fn leave(path: &Path, crit: &Shape, tc: f64, t1: f64, state: &Shape) -> Vec<(f64, Shape)> {
    let mut out = Vec::new();
    let (mut t, mut last) = (t1, *state);
    loop {
        let tn = tc + 4.0 * (t - tc);
        if tn - tc > LEAVE_TO || tn > 1.0 {
            return out;
        }
        let r = ((tn - tc) / (t - tc)).sqrt();
        let beta = crit.beta + r * (last.beta - crit.beta);
        let v = crit.v + r * (last.v - crit.v);
        match newton(last.family, path.at(tn), beta, v) {
            Ok(sh) => {
                out.push((tn, sh));
                (t, last) = (tn, sh);
            }
            Err(_) => return out,
        }
    }
}

/// How far (in `tau`) [`leave`] leads a pitchfork's branch.
const LEAVE_TO: f64 = 1e-3;

/// Where the step from `cur` to `next` changed family (a grey line crossed): if more than
/// one stable state goes on from the state on the line, a pitchfork ([`EventKind::
/// Both end moments below this (relative to `1 + |E|`): a state hinged at both ends.
const NULL_MOMENTS: f64 = 1e-6;

/// Bifurcation`]) and the chosen branch's first steps (led away from the line); None where
/// the line is not found or only one branch goes on (a plain `m` / `p` change).
pub(super) fn branch_point(
    path: &Path,
    cur: &Step,
    next: &Step,
    opts: FollowOptions,
) -> Result<Option<(Event, Vec<Step>)>, FollowError> {
    let mid = 0.5 * (cur.tau + next.tau);
    let Some((t, line)) = [cur.shape.family, next.shape.family]
        .into_iter()
        .find_map(|f| grey_point(path, f, cur.shape.beta, mid))
        .filter(|(t, _)| *t >= cur.tau && *t <= next.tau)
    else {
        return Ok(None);
    };
    // a single grey line crossed (one end moment null) is a plain change of family; a
    // pitchfork needs both null (a red spot: the m = 1 state hinged at both ends)
    let (m0, ml) = line.end_moments().unwrap_or((f64::NAN, f64::NAN));
    let scale = 1.0 + line.energy().abs();
    if !(m0.abs() <= NULL_MOMENTS * scale && ml.abs() <= NULL_MOMENTS * scale) {
        return Ok(None);
    }
    let (beyond, branches) = stable_beyond(path, &line, t, opts)?;
    if branches.len() < 2 {
        return Ok(None);
    }
    pitchfork(path, line, t, beyond, branches, opts).map(Some)
}

/// The pitchfork at `tc` from the critical state `crit`, with the stable `branches` found
/// at `beyond`: its event, and the first steps of the branch chosen by
/// [`FollowOptions::branch`] (next to the pitchfork the other branches are within
/// Newton's reach: the chosen one is led away first, [`leave`]).
pub(super) fn pitchfork(
    path: &Path,
    crit: Shape,
    tc: f64,
    beyond: f64,
    branches: Vec<Shape>,
    opts: FollowOptions,
) -> Result<(Event, Vec<Step>), FollowError> {
    let chosen = branches[opts.branch.min(branches.len() - 1)];
    let mut after = vec![step_at(beyond, chosen, opts)?];
    for (tau, sh) in leave(path, &crit, tc, beyond, &chosen) {
        let step = step_at(tau, sh, opts)?;
        if !step.stable {
            break;
        }
        after.push(step);
    }
    let ev = Event {
        kind: EventKind::Bifurcation,
        tau: tc,
        before: crit,
        after: chosen,
        branches,
        beyond,
    };
    Ok((ev, after))
}
