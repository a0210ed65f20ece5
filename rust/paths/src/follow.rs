//! Following an equilibrium along a loading path (paper Sect. 4.1): natural-parameter
//! continuation in `tau` ([`continued`]: Newton from the last state, in its family or the
//! neighbouring ones where `m` changes), with step control, the stability of every step
//! judged ([`judge`]). Where a stable branch stops being stable, or ends (a fold: the
//! response curve's vertical tangent, where the stable and an unstable branch meet), the
//! strip snaps. A loss of stability between two steps is located by bisection in `tau` to
//! [`FollowOptions::tol`], on "continued and still stable" (the paper's bisection). Where a
//! step from a stable state fails, the critical condition is solved from it
//! ([`crate::critical::critical_point`]); a root inside the step is a fold, bracketed by the
//! same bisection. Otherwise the step is halved (down to [`FollowOptions::min_step`]), which
//! also rides over steps rejected as jumps to another branch.

use crate::path::Path;
use snaprs_elastica::bracket::v_min;
use snaprs_elastica::{continued, energy_and_moments, equilibria, newton, Family, Shape};
use snaprs_stability::{judge, ScanOptions, StabilityError};
use std::f64::consts::PI;
use std::fmt;

/// How a path is followed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FollowOptions {
    /// largest step in `tau`
    pub max_step: f64,
    /// smallest step in `tau` before the branch is declared ended
    pub min_step: f64,
    /// width in `tau` to which a loss of stability is located
    pub tol: f64,
    /// largest number of inflection points the state may pass into
    pub m_max: u32,
    /// the stability scan
    pub scan: ScanOptions,
    /// at a pitchfork (more than one stable branch beyond it), the index of the branch
    /// followed in [`Event::branches`] (clamped to the last)
    pub branch: usize,
}

impl Default for FollowOptions {
    fn default() -> Self {
        FollowOptions {
            max_step: 1.0 / 64.0,
            min_step: 1e-12,
            tol: 1e-10,
            m_max: 2,
            scan: ScanOptions::default(),
            branch: 0,
        }
    }
}

/// One accepted state along the path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    pub tau: f64,
    pub shape: Shape,
    pub stable: bool,
    /// the verdict rests on the critical case (a root of `det A` at `zeta = 1`)
    pub critical: bool,
}

/// How the following ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum End {
    /// The end of the path was reached.
    Completed,
    /// The stable branch stopped being stable (or ended at a fold) between `tau` (the last
    /// step, stable) and `upper`, `upper - tau <= tol`: the strip snaps there.
    Snap { tau: f64, upper: f64 },
    /// The branch could not be continued beyond `tau`, and no snap is claimed: an unstable
    /// start, or a stable branch whose continuation kept failing where only it goes on
    /// (more than 64 times).
    Lost { tau: f64 },
}

/// What happens to the followed state at an [`Event`] (paper Sect. 4.1, the lines of the
/// domain maps, and Sect. 4.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// an inflection point crosses an end, `p` kept (dashed grey line)
    MChange,
    /// an inflection point crosses an end and `p` flips (continuous grey line)
    PChange,
    /// `theta_S` crosses an odd multiple of `pi` (dash-dotted grey line): the state varies
    /// smoothly, its representation in the domain map shifts (eqn `shiftingrule`)
    Shift,
    /// the followed state stops being stable, or its branch ends, and stable branches go
    /// on from it (a pitchfork, red spot): [`Event::branches`] lists them
    Bifurcation,
}

/// An event along the path, at `tau` (within [`FollowOptions::tol`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    pub kind: EventKind,
    pub tau: f64,
    /// the state just before (for a bifurcation: the critical state at `tau`)
    pub before: Shape,
    /// the state just after (for a bifurcation: the branch followed on)
    pub after: Shape,
    /// at a bifurcation, the stable branches beyond it (at [`Event::beyond`]), ordered by
    /// `M_0` then `p`; empty for the other kinds
    pub branches: Vec<Shape>,
    /// at a bifurcation, the `tau` at which the branches were found
    pub beyond: f64,
}

/// The states followed, the events met and how it ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Branch {
    pub steps: Vec<Step>,
    pub end: End,
    /// by `tau`
    pub events: Vec<Event>,
    /// at a snap, the critical condition solved directly: `(tau*, critical shape)` (None
    /// where it did not converge)
    pub critical: Option<(f64, Shape)>,
}

/// Why a path could not be followed at all.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FollowError {
    /// The start is not an equilibrium at the path's first end conditions (Newton from it
    /// did not converge there).
    Start,
    /// The stability of a state could not be judged (a load beyond the resolved range).
    Stability(StabilityError),
}

impl fmt::Display for FollowError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FollowError::Start => write!(
                f,
                "the start is not an equilibrium at the path's first end conditions"
            ),
            FollowError::Stability(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for FollowError {}

impl From<StabilityError> for FollowError {
    fn from(e: StabilityError) -> Self {
        FollowError::Stability(e)
    }
}

/// A step that lands far from the straight extrapolation of the last two may have jumped
/// to another branch: its deviation may be at most this fraction of the largest change of
/// the last step (plus a floor for steps along which nothing changes) ...
const JUMP: f64 = 0.5;

/// ... or else it must lead back: continued back to the last step's `tau` it must give the
/// last state again (to this relative tolerance). A jump to another branch does not (it
/// leads back to that branch), while a quantity growing from a stationary value (the
/// energy at `theta_A = 0`, a moment at its extremum), which a straight extrapolation
/// cannot follow, does.
const BACK: f64 = 1e-8;

/// Whether `next` (at `tn`) continues the branch through `prev` and `cur`.
fn smooth(prev: Option<&Step>, cur: &Step, next: &Shape, tn: f64, m_max: u32) -> bool {
    let (kc, kn) = (energy_and_moments(&cur.shape), energy_and_moments(next));
    if !kn.iter().all(|x| x.is_finite()) {
        return false;
    }
    let Some(prev) = prev else {
        return true;
    };
    let kp = energy_and_moments(&prev.shape);
    let r = (tn - cur.tau) / (cur.tau - prev.tau);
    // the scale of the change: the largest of the three (one may be stationary)
    let change = (0..3).fold(0.0f64, |m, i| m.max((r * (kc[i] - kp[i])).abs()));
    let straight = (0..3).all(|i| {
        let predicted = kc[i] + r * (kc[i] - kp[i]);
        (kn[i] - predicted).abs() <= JUMP * change + 1e-9 * (1.0 + kc[i].abs())
    });
    straight
        || continued(next, cur.shape.ends, m_max).is_some_and(|back| {
            let kb = energy_and_moments(&back);
            let scale = 1.0 + kc.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            back.family == cur.shape.family && (0..3).all(|i| (kb[i] - kc[i]).abs() <= BACK * scale)
        })
}

/// Follows `start` (an equilibrium at `path.at(0)`) along `path`.
pub fn follow(path: &Path, start: &Shape, opts: FollowOptions) -> Result<Branch, FollowError> {
    follow_from(path, start, 0.0, opts)
}

/// Follows `start` (an equilibrium at `path.at(tau0)`) along `path` from `tau0` to 1.
pub fn follow_from(
    path: &Path,
    start: &Shape,
    tau0: f64,
    opts: FollowOptions,
) -> Result<Branch, FollowError> {
    let tau0 = tau0.clamp(0.0, 1.0);
    let first = continued(start, path.at(tau0), opts.m_max).ok_or(FollowError::Start)?;
    let mut steps = vec![step_at(tau0, first, opts)?];
    let mut events: Vec<Event> = Vec::new();
    let mut h = opts.max_step;
    // index of the first step of the current smooth piece (a bifurcation is a kink: the
    // jump filter does not extrapolate across it)
    let mut piece = 0usize;
    let mut recoveries = 0usize;
    let finish = |steps: Vec<Step>, mut events: Vec<Event>, end: End, critical| {
        events.extend(family_events(path, &steps, &events, opts));
        events.extend(shift_events(path, &steps, opts));
        events.sort_by(|a, b| a.tau.total_cmp(&b.tau));
        Branch {
            steps,
            end,
            events,
            critical,
        }
    };
    loop {
        let cur = *steps.last().expect("at least the start");
        if cur.tau >= 1.0 {
            return Ok(finish(steps, events, End::Completed, None));
        }
        let tn = (cur.tau + h).min(1.0);
        let prev = (steps.len() >= piece + 2).then(|| &steps[steps.len() - 2]);
        let next = continued(&cur.shape, path.at(tn), opts.m_max)
            .filter(|sh| smooth(prev, &cur, sh, tn, opts.m_max));
        // where the stable branch stops: the last stable step and the first tau beyond it,
        // and the critical point solved directly
        let mut loss: Option<Loss> = None;
        if next.is_none() && cur.stable {
            // no state at tn on this branch (Newton failed, or landed on another branch):
            // if the critical condition has a root between cur.tau and tn, the branch ends
            // there at a fold; the bisection then brackets it from the stable side to `tol`
            // (instead of halving the step down to it)
            if let Some((tc, crit)) = crate::critical::critical_point(path, &cur.shape, cur.tau) {
                if tc > cur.tau && tc <= tn {
                    let hi = (tc + 10.0 * opts.tol).min(tn);
                    let (lo, upper) = bisect(path, near_root(path, &cur, tc, opts)?, hi, opts)?;
                    if upper <= tc + 10.0 * opts.tol && tc - lo.tau <= 10.0 * opts.tol {
                        loss = Some((lo, upper, Some((tc, crit))));
                    }
                }
            }
        }
        if loss.is_none() {
            match next {
                Some(sh) => {
                    let step = step_at(tn, sh, opts)?;
                    if cur.stable && !step.stable {
                        // stability lost in (cur.tau, tn): the critical condition solved
                        // from the stable side, and the bisection started next to its root
                        // where it lies in the step
                        let c = crate::critical::critical_point(path, &cur.shape, cur.tau)
                            .filter(|(tc, _)| *tc > cur.tau && *tc <= tn);
                        let from = match c {
                            Some((tc, _)) => near_root(path, &cur, tc, opts)?,
                            None => cur,
                        };
                        let (lo, upper) = bisect(path, from, tn, opts)?;
                        let c =
                            c.or_else(|| crate::critical::critical_point(path, &lo.shape, lo.tau));
                        loss = Some((lo, upper, c));
                    } else {
                        if cur.stable && step.stable && step.shape.family != cur.shape.family {
                            // a grey line crossed: where both end moments vanish at once
                            // (a red spot crossed from outside the snap curve) the state
                            // splits into two stable branches
                            if let Some((ev, after)) = branch_point(path, &cur, &step, opts)? {
                                events.push(ev);
                                steps.extend(after);
                                piece = steps.len() - 1;
                                h = AFTER_KINK.min(opts.max_step);
                                continue;
                            }
                        }
                        steps.push(step);
                        h = (1.5 * h).min(opts.max_step);
                        continue;
                    }
                }
                None => {
                    h *= 0.5;
                    if h >= opts.min_step {
                        continue;
                    }
                    if !cur.stable {
                        return Ok(finish(steps, events, End::Lost { tau: cur.tau }, None));
                    }
                    // the branch ends: a fold (where a stable branch meets an unstable one)
                    let upper = (cur.tau + 2.0 * h).min(1.0);
                    let c = crate::critical::critical_point(path, &cur.shape, cur.tau);
                    loss = Some((cur, upper, c));
                }
            }
        }
        let (lo, upper, critical) = loss.expect("set above");
        if lo.tau > steps.last().expect("at least the start").tau {
            steps.push(lo);
        }
        // a pitchfork, or the branch's end where another stable branch takes over: stable
        // states next to the critical one just beyond it; otherwise the strip snaps
        let (tc, crit) = critical.unwrap_or((lo.tau, lo.shape));
        // a regular fold (and the critical state marginally stable: not a singular point
        // of the parameters, as next to the separatrix) has no branch through it
        // (enumerating beyond it is the costliest part of a snap: skipped there)
        let fold = critical.is_some()
            && regular_fold(path, &crit, tc)
            && judge(&crit, opts.scan).is_ok_and(|j| j.critical);
        let (beyond, branches) = if fold {
            (tc, Vec::new())
        } else {
            stable_beyond(path, &crit, tc.max(lo.tau), opts)?
        };
        if branches.is_empty() {
            return Ok(finish(
                steps,
                events,
                End::Snap { tau: lo.tau, upper },
                critical,
            ));
        }
        let chosen = branches[opts.branch.min(branches.len() - 1)];
        if branches.len() == 1 {
            // one branch goes on: the followed one (Newton failed next to a singular point
            // of its parameters, or the critical condition has a root off the branch), or
            // where its family ends the one it passes into (a red spot crossed from inside
            // the snap curve, or the separatrix between the families): no bifurcation (a
            // change of family is an m / p change event)
            recoveries += 1;
            if recoveries > MAX_RECOVERIES {
                let tau = steps.last().expect("at least the start").tau;
                return Ok(finish(steps, events, End::Lost { tau }, None));
            }
            steps.push(step_at(beyond, chosen, opts)?);
            piece = steps.len() - 1;
            h = AFTER_KINK.min(opts.max_step);
            continue;
        }
        let (ev, after) = pitchfork(path, crit, tc, beyond, branches, opts)?;
        events.push(ev);
        steps.extend(after);
        piece = steps.len() - 1;
        // a fresh piece, from a point where the response has a kink: the jump filter's
        // slope is estimated over the first steps, which therefore start short
        h = AFTER_KINK.min(opts.max_step);
    }
}

/// Where a stable branch stops: the last stable step, the first `tau` beyond it, and the
/// critical point solved directly (None where that did not converge).
type Loss = (Step, f64, Option<(f64, Shape)>);

/// The stable state judged at `tau`.
fn step_at(tau: f64, shape: Shape, opts: FollowOptions) -> Result<Step, FollowError> {
    let j = judge(&shape, opts.scan)?;
    Ok(Step {
        tau,
        shape,
        stable: j.stable,
        critical: j.critical,
    })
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
/// Bifurcation`]) and the chosen branch's first steps (led away from the line); None where
/// the line is not found or only one branch goes on (a plain `m` / `p` change).
fn branch_point(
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
fn pitchfork(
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

/// The state at `tc - NEAR_ROOT` continued from `cur` (at `cur.tau < tc`) if it is
/// stable: where the bisection towards a root `tc` of the critical condition starts (it
/// still brackets the loss itself, to `tol`); `cur` otherwise.
fn near_root(path: &Path, cur: &Step, tc: f64, opts: FollowOptions) -> Result<Step, FollowError> {
    let t = tc - NEAR_ROOT;
    if t <= cur.tau {
        return Ok(*cur);
    }
    match continued(&cur.shape, path.at(t), opts.m_max)
        .filter(|sh| smooth(None, cur, sh, t, opts.m_max))
    {
        Some(sh) => {
            let step = step_at(t, sh, opts)?;
            Ok(if step.stable { step } else { *cur })
        }
        None => Ok(*cur),
    }
}

/// How far before the critical point's root the bisection starts.
const NEAR_ROOT: f64 = 1e-6;

/// Whether the critical point `crit` (at `tc`) is a regular fold of the path: the
/// Jacobian `J` of the end conditions in `(beta, v)` is singular there but the path's
/// direction `dr/dtau` is not in its range (the extended matrix `[J | dr/dtau]` has full
/// rank), so no other branch passes through it. At a bifurcation (the symmetric one at
/// `theta_A = 0`, the red spots) `dr/dtau` lies in the range of `J`.
pub fn regular_fold(path: &Path, crit: &Shape, tc: f64) -> bool {
    let h = 1e-7;
    let r = |t: f64| {
        Shape::at(crit.family, path.at(t.clamp(0.0, 1.0)), crit.beta, crit.v)
            .ok()
            .map(|s| s.residual())
    };
    let (Some(rp), Some(rm)) = (r(tc + h), r(tc - h)) else {
        return false;
    };
    let rt = [(rp[0] - rm[0]) / (2.0 * h), (rp[1] - rm[1]) / (2.0 * h)];
    let j = crit.jacobian_v();
    // the larger column of J spans its range
    let (c0, c1) = ([j[0][0], j[1][0]], [j[0][1], j[1][1]]);
    let col = if c0[0].hypot(c0[1]) >= c1[0].hypot(c1[1]) {
        c0
    } else {
        c1
    };
    let (nc, nt) = (col[0].hypot(col[1]), rt[0].hypot(rt[1]));
    if !(nc > 0.0 && nt > 0.0 && nc.is_finite() && nt.is_finite()) {
        return false;
    }
    // the sine of the angle between dr/dtau and the range of J
    ((col[0] * rt[1] - col[1] * rt[0]) / (nc * nt)).abs() > REGULAR_FOLD
}

/// Sine of the angle between `dr/dtau` and the range of `J` above which a critical point
/// is a regular fold.
const REGULAR_FOLD: f64 = 1e-3;

/// Both end moments below this (relative to `1 + |E|`): a state hinged at both ends.
const NULL_MOMENTS: f64 = 1e-6;

/// Most times a branch may be taken up again after its continuation failed where only it
/// goes on (see [`follow_from`]); beyond, it is reported [`End::Lost`].
const MAX_RECOVERIES: usize = 64;

/// The first step after a bifurcation.
const AFTER_KINK: f64 = 1e-4;

/// How far beyond a critical point (in `tau`) branches through it are looked for.
const BEYOND: [f64; 2] = [1e-6, 1e-5];

/// The stable states at `tc + delta` that go on from the critical state `crit` (at `tc`),
/// for the first `delta` of [`BEYOND`] that has any: every equilibrium there is
/// enumerated (Newton from nearby seeds misses the branches of a pitchfork, which leave
/// the critical state along the window's edge), and a state goes on from `crit` if its
/// energy and end moments lie within `50 sqrt(delta)` (relative) of the critical ones: a
/// branch through the critical point moves by `O(sqrt(delta))` at most, a snap's landing
/// by a finite amount. Ordered by `M_0`, then `p`.
fn stable_beyond(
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

/// The `m` and `p` changes between consecutive steps (grey lines crossed), each located
/// by bisection on "continued from the step before keeps its family" to `tol`; not
/// across a bifurcation (there the change is the bifurcation's).
fn family_events(path: &Path, steps: &[Step], known: &[Event], opts: FollowOptions) -> Vec<Event> {
    let mut out = Vec::new();
    for w in steps.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        if a.shape.family == b.shape.family
            || known
                .iter()
                .any(|e| e.tau >= a.tau - opts.tol && e.beyond <= b.tau + opts.tol)
        {
            continue;
        }
        let (mut lo, mut hi, mut hi_shape) = (a.tau, b.tau, b.shape);
        let mut lo_shape = a.shape;
        while hi - lo > opts.tol {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            match continued(&lo_shape, path.at(mid), opts.m_max) {
                Some(sh) if sh.family == a.shape.family => {
                    lo = mid;
                    lo_shape = sh;
                }
                Some(sh) => {
                    hi = mid;
                    hi_shape = sh;
                }
                None => break,
            }
        }
        // the line itself: the state of either family on its window's edge (an end's
        // curvature null), solved for directly; the bisection's bracket where that fails
        let line = [a.shape.family, hi_shape.family]
            .into_iter()
            .find_map(|f| grey_point(path, f, lo_shape.beta, 0.5 * (lo + hi)))
            .filter(|(t, _)| *t >= a.tau - opts.tol && *t <= b.tau + opts.tol);
        if let Some((t, sh)) = line {
            // the states either side, `tol` from the line (on it the curvature at an end
            // vanishes, and with it the sign that defines `p` there)
            // (continued from the steps before and after: on the followed branch)
            (lo, hi) = (t, t);
            let near = |from: &Step, tau: f64| {
                continued(&from.shape, path.at(tau.clamp(0.0, 1.0)), opts.m_max)
            };
            lo_shape = near(a, t - opts.tol)
                .filter(|s| s.family == a.shape.family)
                .unwrap_or(sh);
            // (right at the line Newton may fail: nearer the step then, or the step itself)
            hi_shape = [t + opts.tol, t + 1e-3 * (b.tau - t)]
                .into_iter()
                .find_map(|tau| near(b, tau).filter(|s| s.family == b.shape.family))
                .unwrap_or(b.shape);
        }
        let same_p = a.shape.p().ok() == hi_shape.p().ok();
        if same_p && a.shape.inflections() == hi_shape.inflections() {
            // the family's form changed, not the shape's (the separatrix between the
            // non-inflectional family and the inflectional one without inflection point)
            continue;
        }
        let kind = if same_p {
            EventKind::MChange
        } else {
            EventKind::PChange
        };
        out.push(Event {
            kind,
            tau: 0.5 * (lo + hi),
            before: lo_shape,
            after: hi_shape,
            branches: Vec::new(),
            beyond: hi,
        });
    }
    out
}

/// The state of `family` on a grey line crossed by the path (the curvature null at an end:
/// `v` on the window's lower edge, [`v_min`]): Newton on the end conditions in
/// `(beta, tau)` from `(beta, tau)`, the Jacobian by central differences.
fn grey_point(path: &Path, family: Family, beta: f64, tau: f64) -> Option<(f64, Shape)> {
    if !matches!(family, Family::Inflectional { .. }) {
        return None;
    }
    let at = |x: [f64; 2]| -> Option<Shape> {
        let ends = path.at(x[1]);
        Shape::at(family, ends, x[0], v_min(ends, x[0])).ok()
    };
    let res = |x: [f64; 2]| -> Option<[f64; 2]> {
        let r = at(x)?.residual();
        r.iter().all(|v| v.is_finite()).then_some(r)
    };
    two_unknowns(&at, &res, beta, tau).or_else(|| beta_held(&at, &res, beta, tau))
}

/// [`grey_point`] in `(beta, tau)`.
fn two_unknowns(
    at: &dyn Fn([f64; 2]) -> Option<Shape>,
    res: &dyn Fn([f64; 2]) -> Option<[f64; 2]>,
    beta: f64,
    tau: f64,
) -> Option<(f64, Shape)> {
    let mut x = [beta, tau];
    let mut r = res(x)?;
    for _ in 0..30 {
        let norm = r[0].abs().max(r[1].abs());
        if norm <= GREY_TOL {
            return at(x).map(|sh| (x[1], sh));
        }
        let hs = [1e-7 * (1.0 + x[0].abs()), 1e-8];
        let mut j = [[0.0; 2]; 2];
        for c in 0..2 {
            let (mut xp, mut xm) = (x, x);
            xp[c] += hs[c];
            xm[c] -= hs[c];
            let (rp, rm) = (res(xp)?, res(xm)?);
            for i in 0..2 {
                j[i][c] = (rp[i] - rm[i]) / (2.0 * hs[c]);
            }
        }
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let dx = [
            -(r[0] * j[1][1] - j[0][1] * r[1]) / det,
            -(j[0][0] * r[1] - r[0] * j[1][0]) / det,
        ];
        let mut t = 1.0;
        let mut next = None;
        for _ in 0..20 {
            let xn = [x[0] + t * dx[0], x[1] + t * dx[1]];
            if (0.0..=1.0).contains(&xn[1]) {
                if let Some(rn) = res(xn) {
                    if rn[0].abs().max(rn[1].abs()) < norm {
                        next = Some((xn, rn));
                        break;
                    }
                }
            }
            t *= 0.5;
        }
        (x, r) = next?;
    }
    None
}

/// [`grey_point`] where both ends reach their edge at once (a symmetric shape crossing
/// both grey lines, `m +- 2`: the edge has a kink in `beta` there): `beta` held, the
/// secant method on `r_0` in `tau`, `r_1` checked (it vanishes by symmetry).
fn beta_held(
    at: &dyn Fn([f64; 2]) -> Option<Shape>,
    res: &dyn Fn([f64; 2]) -> Option<[f64; 2]>,
    beta: f64,
    tau: f64,
) -> Option<(f64, Shape)> {
    let (mut t0, mut t1) = (tau, tau + 1e-7);
    let (mut f0, mut f1) = (res([beta, t0])?[0], res([beta, t1])?[0]);
    for _ in 0..40 {
        if f1.abs() <= GREY_TOL {
            let r = res([beta, t1])?;
            return (r[1].abs() <= 1e2 * GREY_TOL && (0.0..=1.0).contains(&t1))
                .then(|| at([beta, t1]).map(|sh| (t1, sh)))
                .flatten();
        }
        if f1 == f0 {
            return None;
        }
        let t2 = t1 - f1 * (t1 - t0) / (f1 - f0);
        if !(0.0..=1.0).contains(&t2) {
            return None;
        }
        (t0, f0) = (t1, f1);
        t1 = t2;
        f1 = res([beta, t1])?[0];
    }
    None
}

/// Residual to which [`grey_point`] solves.
const GREY_TOL: f64 = 1e-12;

/// Where `theta_S` crosses an odd multiple of `pi` between the first and the last step
/// (exactly: `theta_S` is linear in `tau` along each piece of the path), with the state
/// continued there from the step before.
fn shift_events(path: &Path, steps: &[Step], opts: FollowOptions) -> Vec<Event> {
    let (Some(first), Some(last)) = (steps.first(), steps.last()) else {
        return Vec::new();
    };
    let vs = path.vertices();
    let n = vs.len() - 1;
    let mut out = Vec::new();
    for k in 0..n {
        let (t0, t1) = (k as f64 / n as f64, (k + 1) as f64 / n as f64);
        let (s0, s1) = (vs[k].theta_s(), vs[k + 1].theta_s());
        let (lo, hi) = (s0.min(s1), s0.max(s1));
        let mut j = ((lo / PI - 1.0) / 2.0).ceil();
        while (2.0 * j + 1.0) * PI <= hi {
            let target = (2.0 * j + 1.0) * PI;
            j += 1.0;
            if s1 == s0 || target <= lo {
                continue;
            }
            let tau = t0 + (t1 - t0) * (target - s0) / (s1 - s0);
            if tau < first.tau || tau > last.tau {
                continue;
            }
            let before = steps
                .iter()
                .rev()
                .find(|s| s.tau <= tau)
                .expect("tau >= the first step");
            if let Some(sh) = continued(&before.shape, path.at(tau), opts.m_max) {
                out.push(Event {
                    kind: EventKind::Shift,
                    tau,
                    before: sh,
                    after: sh,
                    branches: Vec::new(),
                    beyond: tau,
                });
            }
        }
    }
    out
}

/// Bisection on "continued from the last stable state and still stable" between `lo`
/// (stable) and `hi`: the last stable step and the first `tau` beyond, `tol` apart.
fn bisect(
    path: &Path,
    mut lo: Step,
    mut hi: f64,
    opts: FollowOptions,
) -> Result<(Step, f64), FollowError> {
    while hi - lo.tau > opts.tol {
        let mid = 0.5 * (lo.tau + hi);
        if mid <= lo.tau || mid >= hi {
            break;
        }
        let ok = match continued(&lo.shape, path.at(mid), opts.m_max) {
            Some(sh) if smooth(None, &lo, &sh, mid, opts.m_max) => {
                let j = judge(&sh, opts.scan)?;
                j.stable.then_some(Step {
                    tau: mid,
                    shape: sh,
                    stable: true,
                    critical: j.critical,
                })
            }
            _ => None,
        };
        match ok {
            Some(step) => lo = step,
            None => hi = mid,
        }
    }
    Ok((lo, hi))
}
