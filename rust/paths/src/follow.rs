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
use snaprs_elastica::{continued, energy_and_moments, Shape};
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
}

impl Default for FollowOptions {
    fn default() -> Self {
        FollowOptions {
            max_step: 1.0 / 64.0,
            min_step: 1e-12,
            tol: 1e-10,
            m_max: 2,
            scan: ScanOptions::default(),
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
    /// An unstable start could not be continued beyond `tau` (no snap: it was not stable).
    Lost { tau: f64 },
}

/// The states followed and how it ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Branch {
    pub steps: Vec<Step>,
    pub end: End,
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

/// A step that lands far from the straight extrapolation of the last two has jumped to
/// another branch: its deviation may be at most this fraction of the last change (plus a
/// floor for steps along which nothing changes).
const JUMP: f64 = 0.5;

/// Whether `next` (at `tn`) continues the branch through `prev` (at `tp`) and `cur` (at `tc`).
fn smooth(prev: Option<&Step>, cur: &Step, next: &Shape, tn: f64) -> bool {
    let (kc, kn) = (energy_and_moments(&cur.shape), energy_and_moments(next));
    if !kn.iter().all(|x| x.is_finite()) {
        return false;
    }
    let Some(prev) = prev else {
        return true;
    };
    let kp = energy_and_moments(&prev.shape);
    let r = (tn - cur.tau) / (cur.tau - prev.tau);
    (0..3).all(|i| {
        let last = kc[i] - kp[i];
        let predicted = kc[i] + r * last;
        (kn[i] - predicted).abs() <= JUMP * (r * last).abs() + 1e-9 * (1.0 + kc[i].abs())
    })
}

/// Follows `start` (an equilibrium at `path.at(0)`) along `path`.
pub fn follow(path: &Path, start: &Shape, opts: FollowOptions) -> Result<Branch, FollowError> {
    let first = continued(start, path.at(0.0), opts.m_max).ok_or(FollowError::Start)?;
    let step_at = |tau: f64, shape: Shape| -> Result<Step, FollowError> {
        let j = judge(&shape, opts.scan)?;
        Ok(Step {
            tau,
            shape,
            stable: j.stable,
            critical: j.critical,
        })
    };
    let mut steps = vec![step_at(0.0, first)?];
    let mut h = opts.max_step;
    loop {
        let cur = *steps.last().expect("at least the start");
        if cur.tau >= 1.0 {
            return Ok(Branch {
                steps,
                end: End::Completed,
            });
        }
        let tn = (cur.tau + h).min(1.0);
        let prev = steps.len().checked_sub(2).map(|k| &steps[k]);
        let next =
            continued(&cur.shape, path.at(tn), opts.m_max).filter(|sh| smooth(prev, &cur, sh, tn));
        if next.is_none() && cur.stable {
            // no state at tn on this branch (Newton failed, or landed on another branch):
            // if the critical condition has a root between cur.tau and tn, the branch ends
            // there at a fold; the bisection then brackets it from the stable side to `tol`
            // (instead of halving the step down to it)
            if let Some((tc, _)) = crate::critical::critical_point(path, &cur.shape, cur.tau) {
                if tc > cur.tau && tc <= tn {
                    let hi = (tc + 10.0 * opts.tol).min(tn);
                    let (lo, upper) = bisect(path, cur, hi, opts)?;
                    if upper <= tc + 10.0 * opts.tol && tc - lo.tau <= 10.0 * opts.tol {
                        if lo.tau > cur.tau {
                            steps.push(lo);
                        }
                        return Ok(Branch {
                            steps,
                            end: End::Snap { tau: lo.tau, upper },
                        });
                    }
                }
            }
        }
        match next {
            Some(sh) => {
                let step = step_at(tn, sh)?;
                if cur.stable && !step.stable {
                    // stability lost in (cur.tau, tn)
                    let (lo, upper) = bisect(path, cur, tn, opts)?;
                    steps.push(lo);
                    return Ok(Branch {
                        steps,
                        end: End::Snap { tau: lo.tau, upper },
                    });
                }
                steps.push(step);
                h = (1.5 * h).min(opts.max_step);
            }
            None => {
                h *= 0.5;
                if h < opts.min_step {
                    // the branch ends: a fold (where a stable branch meets an unstable one)
                    let end = if cur.stable {
                        End::Snap {
                            tau: cur.tau,
                            upper: (cur.tau + 2.0 * h).min(1.0),
                        }
                    } else {
                        End::Lost { tau: cur.tau }
                    };
                    return Ok(Branch { steps, end });
                }
            }
        }
    }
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
            Some(sh) if smooth(None, &lo, &sh, mid) => {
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
