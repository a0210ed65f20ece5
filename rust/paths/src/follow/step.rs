//! One step of the continuation along a loading path (paper Sect. 4.1): the options, the
//! accepted state ([`Step`], its stability judged, [`judge`]), the jump filter that keeps a
//! step on the followed branch ([`smooth`]), and the bisection in `tau` on "continued and
//! still stable" that locates a loss of stability to [`FollowOptions::tol`] (the paper's
//! bisection, [`bisect`]), started next to a root of the critical condition
//! ([`near_root`]); where the critical point is a loop leaving a clamp, the branch is
//! continued up to it instead ([`to_edge`]); the step across the separatrix `xi = 1`
//! between the two families without inflection points ([`across_separatrix`]; paper
//! Sect. 2, the footnote to eqn `rotasol`).

use crate::critical_edge::loop_at_clamp;
use crate::path::Path;
use snaprs_elastica::{continued, energy_and_moments, newton, Ends, Family, Shape};
use snaprs_stability::{judge, ScanOptions, StabilityError};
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
    /// followed in [`Event::branches`](super::Event::branches) (clamped to the last)
    pub branch: usize,
    /// locate where a state first touches itself (the `SelfContact` event, Sect. 3.4);
    /// off where only the branch is wanted (a seed ray, a scene without `self_contact`):
    /// it adds events and their cost, never changes the steps or the snap
    pub contact: bool,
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
            contact: true,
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

/// The generalised end loads `dE/d(d, theta_0, theta_l) = (-R_x, -M_0, M_l)` of a state
/// (the multipliers of eqn `eptSP`: [`Shape::reactions`], and the end moments of its
/// [`energy_and_moments`] `k`).
fn end_loads(s: &Shape, k: &[f64; 3]) -> Option<[f64; 3]> {
    let g = [-s.reactions().0, -k[1], k[2]];
    g.iter().all(|x| x.is_finite()).then_some(g)
}

/// Whether a step from `cur` to `next` keeps the energy balance of one branch: along a
/// branch the energy changes by the work of the end loads,
/// `dE = M_l dtheta_l - M_0 dtheta_0 - R_x dd`, here the trapezoid rule over the step, to
/// within its own error scale (the difference of the two rectangle rules) and a floor of
/// rounding. A step that jumps to another branch changes the energy by the gap between
/// the branches, which no straight extrapolation and no continuation back (see
/// [`smooth`]) need notice: e.g. next to the type 1 cusp at `d = 0.93`, `theta_A = 1e-4`,
/// a step over the fold landed on the `m = 0` state the snap lands on (energy 6.30 -> 0.70
/// B/l), and continued back from it in the neighbouring family Newton found the last
/// state again.
/// `kc`, `kn` are the [`energy_and_moments`] of `cur` and `next`, which [`smooth`] has.
fn conserves_energy(cur: &Shape, next: &Shape, kc: &[f64; 3], kn: &[f64; 3]) -> bool {
    let (Some(g0), Some(g1)) = (end_loads(cur, kc), end_loads(next, kn)) else {
        return false;
    };
    let (a, b) = (cur.ends, next.ends);
    let dx = [b.d - a.d, b.theta_0 - a.theta_0, b.theta_l - a.theta_l];
    let (mut work, mut spread) = (0.0, 0.0);
    for i in 0..3 {
        work += 0.5 * (g0[i] + g1[i]) * dx[i];
        spread += (g1[i] - g0[i]) * dx[i];
    }
    let (e0, e1) = (kc[0], kn[0]);
    (e1 - e0 - work).abs() <= spread.abs() + ENERGY_FLOOR * (1.0 + e0.abs().max(e1.abs()))
}

/// The rounding floor of [`conserves_energy`], relative to the energy.
const ENERGY_FLOOR: f64 = 1e-9;

/// Whether `next` (at `tn`) continues the branch through `prev` and `cur`.
pub(super) fn smooth(prev: Option<&Step>, cur: &Step, next: &Shape, tn: f64, m_max: u32) -> bool {
    let (kc, kn) = (energy_and_moments(&cur.shape), energy_and_moments(next));
    if !kn.iter().all(|x| x.is_finite()) {
        return false;
    }
    if !conserves_energy(&cur.shape, next, &kc, &kn) {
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

/// Whether two families are the two sides of the separatrix `xi = 1`: the
/// non-inflectional family (`xi < 1`) and the inflectional one without inflection points
/// (`m = 0`, the paper's `xi = 1/eta > 1`: Sect. 2, the footnote to eqn `rotasol`).
pub(super) fn separatrix_sides(a: Family, b: Family) -> bool {
    matches!(
        (a, b),
        (Family::NonInflectional, Family::Inflectional { m: 0, .. })
            | (Family::Inflectional { m: 0, .. }, Family::NonInflectional)
    )
}

/// The state `from` continued to `ends` across the separatrix (the strip's shape varies
/// smoothly through `xi = 1`, from one side of [`separatrix_sides`] to the other): Newton
/// in the other family, seeded at the same `(beta, v)` (the same `k'`, the mirror image
/// through `k = 1`). [`continued`] never gets there: its Newton runs in `v = atanh k`,
/// which goes to infinity at the separatrix from either side, so a family's own Newton
/// fails next to it (the branch then crept towards it in halving steps, re-solving the
/// critical condition at each, until the recovery enumerated the states beyond: what made
/// a path through it cost ~50 ms). None for the other families, and for states with
/// `k < NEAR_SEPARATRIX` (the other side is not within a step).
pub(super) fn across_separatrix(from: &Shape, ends: Ends) -> Option<Shape> {
    let other = match from.family {
        Family::NonInflectional => Family::Inflectional { m: 0, p: 0 },
        Family::Inflectional { m: 0, .. } => Family::NonInflectional,
        Family::Inflectional { .. } => return None,
    };
    if from.k < NEAR_SEPARATRIX {
        return None;
    }
    newton(other, ends, from.beta, from.v).ok()
}

/// Smallest modulus (`xi` or `eta`) from which [`across_separatrix`] tries the other side.
const NEAR_SEPARATRIX: f64 = 0.9;

/// The stable state judged at `tau`.
pub(super) fn step_at(tau: f64, shape: Shape, opts: FollowOptions) -> Result<Step, FollowError> {
    let j = judge(&shape, opts.scan)?;
    Ok(Step {
        tau,
        shape,
        stable: j.stable,
        critical: j.critical,
    })
}

/// The state at `tc - NEAR_ROOT` continued from `cur` (at `cur.tau < tc`) if it is
/// stable: where the bisection towards a root `tc` of the critical condition starts (it
/// still brackets the loss itself, to `tol`); `cur` otherwise.
pub(super) fn near_root(
    path: &Path,
    cur: &Step,
    tc: f64,
    opts: FollowOptions,
) -> Result<Step, FollowError> {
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

/// Where the critical point `(tc, crit)` is a tight loop leaving a clamp (on its window's
/// edge, [`loop_at_clamp`]): the followed branch goes on up to it while the lowest
/// eigenvalue falls to zero quadratically, with no sign change, so the verdict of
/// [`judge`] turns "unstable" ahead of it (below its threshold) and the bisection stops
/// early. The snap is located by the condition instead: the branch continued from `lo`
/// (the bisection's last stable step) to `tc - tol` in steps halving towards `tc`, each
/// kept on the branch ([`smooth`]); its last state is marginally stable (`critical`).
/// Where Newton does not get there, the critical state itself at `tc`. None where `crit`
/// is not such a loop.
pub(super) fn to_edge(
    path: &Path,
    lo: &Step,
    (tc, crit): (f64, &Shape),
    opts: FollowOptions,
) -> Option<Step> {
    if !loop_at_clamp(crit) || tc <= lo.tau {
        return None;
    }
    let target = tc - opts.tol;
    if target <= lo.tau {
        return None;
    }
    // where Newton cannot follow the loop up to it (its tails lengthen fast: `v` falls
    // by several units within `1e-5` in `tau`), the critical state itself, marginally
    // stable, is the last step
    let at_crit = Step {
        tau: tc,
        shape: *crit,
        stable: true,
        critical: true,
    };
    let mut cur = *lo;
    for _ in 0..60 {
        let t = if target - cur.tau <= opts.tol {
            target
        } else {
            cur.tau + 0.5 * (target - cur.tau)
        };
        let Some(sh) = continued(&cur.shape, path.at(t), opts.m_max)
            .filter(|sh| smooth(None, &cur, sh, t, opts.m_max) && sh.family == crit.family)
        else {
            return Some(at_crit);
        };
        cur = Step {
            tau: t,
            shape: sh,
            stable: true,
            critical: true,
        };
        if t == target {
            return Some(cur);
        }
    }
    Some(at_crit)
}

/// How far before the critical point's root the bisection starts.
const NEAR_ROOT: f64 = 1e-6;

/// Bisection on "continued from the last stable state and still stable" between `lo`
/// (stable) and `hi`: the last stable step and the first `tau` beyond, `tol` apart.
pub(super) fn bisect(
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
