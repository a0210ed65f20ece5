//! One branch followed along a loading path (paper Sect. 4.1): natural-parameter
//! continuation in `tau` ([`continued`]: Newton from the last state, in its family or the
//! neighbouring ones where `m` changes), with step control, the stability of every step
//! judged. Where a stable branch stops being stable, or ends (a fold: the response curve's
//! vertical tangent, where the stable and an unstable branch meet), the strip snaps. A loss
//! of stability between two steps is located by bisection in `tau` to
//! [`FollowOptions::tol`], on "continued and still stable" (the paper's bisection). Where a
//! step from a stable state fails, the critical condition (eqn `sistPOSnoflex` singular,
//! [`critical_point`]) is solved from it; a root inside the step is a fold, bracketed by the
//! same bisection. Where the branch runs into the separatrix `xi = 1` (the
//! non-inflectional family and the inflectional one with `m = 0` meet there, Sect. 2), it
//! is continued across by Newton in the other family ([`across_separatrix`]). Otherwise
//! the step is halved (down to [`FollowOptions::min_step`]), which
//! also rides over steps rejected as jumps to another branch. Past a critical point where
//! stable branches go on (Sect. 4.3) the branch is followed on along one of them.

use super::events::{contact_events, family_events, shift_events, Event};
use super::pitchfork::{branch_point, pitchfork, stable_beyond};
use super::step::{
    across_separatrix, bisect, near_root, separatrix_sides, smooth, step_at, to_edge, FollowError,
    FollowOptions, Step,
};
use crate::critical::{critical_point, regular_fold};
use crate::path::Path;
use snaprs_elastica::{continued, Shape};
use snaprs_stability::{judge, StabilityError};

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
    /// A state beyond `tau` (the last step kept) could not be judged: its load `gamma_l`
    /// is beyond the resolved range ([`StabilityError::Unresolved`]). The steps and events
    /// up to `tau` are kept.
    Unresolved { tau: f64, gamma_l: f64 },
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

/// Follows `start` (an equilibrium at `path.at(0)`) along `path`.
pub fn follow_branch(
    path: &Path,
    start: &Shape,
    opts: FollowOptions,
) -> Result<Branch, FollowError> {
    follow_branch_from(path, start, 0.0, opts)
}

/// Follows `start` (an equilibrium at `path.at(tau0)`) along `path` from `tau0` to 1.
pub fn follow_branch_from(
    path: &Path,
    start: &Shape,
    tau0: f64,
    opts: FollowOptions,
) -> Result<Branch, FollowError> {
    let tau0 = tau0.clamp(0.0, 1.0);
    let first = continued(start, path.at(tau0), opts.m_max).ok_or(FollowError::Start)?;
    let mut f = Follower {
        path,
        opts,
        steps: vec![step_at(tau0, first, opts)?],
        events: Vec::new(),
        h: opts.max_step,
        piece: 0,
        recoveries: 0,
        solved: None,
    };
    loop {
        let cur = *f.steps.last().expect("at least the start");
        if cur.tau >= 1.0 {
            return Ok(f.finish(End::Completed, None));
        }
        // a state that cannot be judged ends the branch there, its steps kept
        let loss = match f.advance(&cur) {
            Ok(Advance::Stepped) => continue,
            Ok(Advance::Ended(end)) => return Ok(f.finish(end, None)),
            Ok(Advance::Lost(loss)) => loss,
            Err(e) => return f.unresolved(e),
        };
        match f.past_loss(loss) {
            Ok(Some((end, critical))) => return Ok(f.finish(end, critical)),
            Ok(None) => {}
            Err(e) => return f.unresolved(e),
        }
    }
}

/// The state of [`follow_branch_from`]: the steps and events so far, and the step control.
struct Follower<'a> {
    path: &'a Path,
    opts: FollowOptions,
    steps: Vec<Step>,
    events: Vec<Event>,
    /// the next step in `tau`
    h: f64,
    /// index of the first step of the current smooth piece (a bifurcation is a kink: the
    /// jump filter does not extrapolate across it)
    piece: usize,
    /// times the branch was taken up again ([`MAX_RECOVERIES`])
    recoveries: usize,
    /// the critical point last solved from a step ([`Follower::fold_in_step`]): the step
    /// and what [`critical_point`] gave from it
    solved: Option<(Step, Option<(f64, Shape)>)>,
}

/// What one step from the last state gave (returned once a step: not boxed).
#[allow(clippy::large_enum_variant)]
enum Advance {
    /// a step accepted, or the step shortened: go on
    Stepped,
    /// the branch ends without a snap
    Ended(End),
    /// the stable branch stops between the last stable step and the first `tau` beyond
    Lost(Loss),
}

/// Where a stable branch stops: the last stable step, the first `tau` beyond it, and the
/// critical point solved directly (None where that did not converge).
type Loss = (Step, f64, Option<(f64, Shape)>);

/// How a branch ended, with the critical point at a snap.
type Ended = (End, Option<(f64, Shape)>);

impl Follower<'_> {
    /// The branch ended by `e`: [`End::Unresolved`] after the last step kept (any other
    /// error is returned).
    fn unresolved(self, e: FollowError) -> Result<Branch, FollowError> {
        let FollowError::Stability(StabilityError::Unresolved { gamma_l }) = e else {
            return Err(e);
        };
        let tau = self.steps.last().expect("at least the start").tau;
        Ok(self.finish(End::Unresolved { tau, gamma_l }, None))
    }

    /// The branch as it ended: the `m` / `p` changes and the `theta_S` shifts along its
    /// steps added to its events, all by `tau`.
    fn finish(self, end: End, critical: Option<(f64, Shape)>) -> Branch {
        let Follower {
            path,
            opts,
            steps,
            mut events,
            ..
        } = self;
        events.extend(family_events(path, &steps, &events, opts));
        events.extend(shift_events(path, &steps, opts));
        if opts.contact {
            events.extend(contact_events(path, &steps, opts));
        }
        events.sort_by(|a, b| a.tau.total_cmp(&b.tau));
        Branch {
            steps,
            end,
            events,
            critical,
        }
    }

    /// One step from `cur` (the last step), of length `h`.
    fn advance(&mut self, cur: &Step) -> Result<Advance, FollowError> {
        let (path, opts) = (self.path, self.opts);
        let tn = (cur.tau + self.h).min(1.0);
        let steps = &self.steps;
        let prev = (steps.len() >= self.piece + 2).then(|| &steps[steps.len() - 2]);
        let next = continued(&cur.shape, path.at(tn), opts.m_max)
            .filter(|sh| smooth(prev, cur, sh, tn, opts.m_max))
            .map(|sh| (tn, sh))
            .or_else(|| self.across(cur, prev, tn));
        // where the stable branch stops: the last stable step and the first tau beyond it,
        // and the critical point solved directly
        if next.is_none() && cur.stable {
            if let Some(loss) = self.fold_in_step(cur, tn)? {
                return Ok(Advance::Lost(loss));
            }
        }
        match next {
            Some((t, sh)) => {
                // a crossing of the separatrix may take a shorter step
                if t < tn {
                    self.h = t - cur.tau;
                }
                self.take(cur, sh, t)
            }
            None => Ok(self.shorten(cur)),
        }
    }

    /// Where [`continued`] found no state at `tn`: the branch across the separatrix
    /// ([`across_separatrix`]), at `tn` or, where a grey line lies just beyond the
    /// separatrix in the step, at half or a quarter of the step; kept on the branch by
    /// [`smooth`] like any step. Only where the branch runs towards the separatrix (`v`, the
    /// distance from it on either side, grew over the last step) and the jump filter has a
    /// step to extrapolate from: elsewhere the other family's state may be another branch
    /// (at the start of the symmetric loop of `tests/events.rs`, `theta_A = -pi`, it is).
    fn across(&self, cur: &Step, prev: Option<&Step>, tn: f64) -> Option<(f64, Shape)> {
        let towards = prev.is_some_and(|p| cur.shape.v > p.shape.v);
        if !towards {
            return None;
        }
        let mut t = tn;
        for _ in 0..ACROSS_TRIES {
            let sh = across_separatrix(&cur.shape, self.path.at(t))
                .filter(|sh| smooth(prev, cur, sh, t, self.opts.m_max));
            if let Some(sh) = sh {
                return Some((t, sh));
            }
            t = cur.tau + 0.5 * (t - cur.tau);
        }
        None
    }

    /// No state at `tn` on this branch (Newton failed, or landed on another branch): if the
    /// critical condition has a root between `cur.tau` and `tn`, the branch ends there at a
    /// fold; the bisection then brackets it from the stable side to `tol` (instead of
    /// halving the step down to it).
    fn fold_in_step(&mut self, cur: &Step, tn: f64) -> Result<Option<Loss>, FollowError> {
        let (path, opts) = (self.path, self.opts);
        // solved once from each step: a step halved from the same state meets the same
        // critical point (the solve is the costliest part of a failed step)
        let known = self
            .solved
            .filter(|(at, _)| at.tau == cur.tau && at.shape == cur.shape);
        let c = match known {
            Some((_, c)) => c,
            None => {
                let c = critical_point(path, &cur.shape, cur.tau);
                self.solved = Some((*cur, c));
                c
            }
        };
        if let Some((tc, crit)) = c {
            if tc > cur.tau && tc <= tn {
                let hi = (tc + 10.0 * opts.tol).min(tn);
                let (lo, upper) = bisect(path, near_root(path, cur, tc, opts)?, hi, opts)?;
                if upper <= tc + 10.0 * opts.tol && tc - lo.tau <= 10.0 * opts.tol {
                    return Ok(Some((lo, upper, Some((tc, crit)))));
                }
            }
        }
        Ok(None)
    }

    /// The state `sh` found at `tn` from `cur`: the loss of stability located where it is
    /// unstable, else accepted (through a pitchfork where a grey line hinged at both ends
    /// was crossed).
    fn take(&mut self, cur: &Step, sh: Shape, tn: f64) -> Result<Advance, FollowError> {
        let (path, opts) = (self.path, self.opts);
        let step = step_at(tn, sh, opts)?;
        if cur.stable && !step.stable {
            // stability lost in (cur.tau, tn): the critical condition solved from the
            // stable side, and the bisection started next to its root where it lies in
            // the step
            let c = critical_point(path, &cur.shape, cur.tau)
                .filter(|(tc, _)| *tc > cur.tau && *tc <= tn);
            let from = match c {
                Some((tc, _)) => near_root(path, cur, tc, opts)?,
                None => *cur,
            };
            let (lo, upper) = bisect(path, from, tn, opts)?;
            let c = c.or_else(|| critical_point(path, &lo.shape, lo.tau));
            return Ok(Advance::Lost((lo, upper, c)));
        }
        if cur.stable
            && step.stable
            && step.shape.family != cur.shape.family
            && !separatrix_sides(cur.shape.family, step.shape.family)
        {
            // a grey line crossed: where both end moments vanish at once (a red spot
            // crossed from outside the snap curve) the state splits into two stable
            // branches (not at the separatrix: no inflection point crosses an end there)
            if let Some((ev, after)) = branch_point(path, cur, &step, opts)? {
                self.events.push(ev);
                self.steps.extend(after);
                self.piece = self.steps.len() - 1;
                self.h = AFTER_KINK.min(opts.max_step);
                return Ok(Advance::Stepped);
            }
        }
        self.steps.push(step);
        self.h = (1.5 * self.h).min(opts.max_step);
        Ok(Advance::Stepped)
    }

    /// No state at the next `tau`: the step halved, and where it falls below
    /// [`FollowOptions::min_step`] the branch ends (lost if unstable, else at a fold).
    fn shorten(&mut self, cur: &Step) -> Advance {
        let (path, opts) = (self.path, self.opts);
        self.h *= 0.5;
        if self.h >= opts.min_step {
            return Advance::Stepped;
        }
        if !cur.stable {
            return Advance::Ended(End::Lost { tau: cur.tau });
        }
        // the branch ends: a fold (where a stable branch meets an unstable one)
        let upper = (cur.tau + 2.0 * self.h).min(1.0);
        let c = critical_point(path, &cur.shape, cur.tau);
        Advance::Lost((*cur, upper, c))
    }

    /// Where the stable branch stops: the end of the branch (a snap, or lost after too many
    /// recoveries, with the critical point), or None where it goes on (the followed branch
    /// taken up again, or a pitchfork's chosen branch).
    fn past_loss(&mut self, loss: Loss) -> Result<Option<Ended>, FollowError> {
        let (path, opts) = (self.path, self.opts);
        let (mut lo, mut upper, critical) = loss;
        // a loop leaving a clamp: the loss where the condition puts it, not where the
        // verdict's threshold does
        if let Some(edge) = critical.and_then(|(tc, sh)| to_edge(path, &lo, (tc, &sh), opts)) {
            upper = (critical.map_or(edge.tau, |c| c.0) + opts.tol).min(1.0);
            lo = edge;
        }
        if lo.tau > self.steps.last().expect("at least the start").tau {
            self.steps.push(lo);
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
            return Ok(Some((End::Snap { tau: lo.tau, upper }, critical)));
        }
        let chosen = branches[opts.branch.min(branches.len() - 1)];
        if branches.len() == 1 {
            // one branch goes on: the followed one (Newton failed next to a singular point
            // of its parameters, or the critical condition has a root off the branch), or
            // where its family ends the one it passes into (a red spot crossed from inside
            // the snap curve, or the separatrix between the families): no bifurcation (a
            // change of family is an m / p change event)
            self.recoveries += 1;
            if self.recoveries > MAX_RECOVERIES {
                let tau = self.steps.last().expect("at least the start").tau;
                return Ok(Some((End::Lost { tau }, None)));
            }
            self.steps.push(step_at(beyond, chosen, opts)?);
            self.piece = self.steps.len() - 1;
            self.h = AFTER_KINK.min(opts.max_step);
            return Ok(None);
        }
        let (ev, after) = pitchfork(path, crit, tc, beyond, branches, opts)?;
        self.events.push(ev);
        self.steps.extend(after);
        self.piece = self.steps.len() - 1;
        // a fresh piece, from a point where the response has a kink: the jump filter's
        // slope is estimated over the first steps, which therefore start short
        self.h = AFTER_KINK.min(opts.max_step);
        Ok(None)
    }
}

/// Most times a branch may be taken up again after its continuation failed where only it
/// goes on (see [`follow_branch_from`]); beyond, it is reported [`End::Lost`].
const MAX_RECOVERIES: usize = 64;

/// Steps tried by [`Follower::across`]: the step, its half and its quarter.
const ACROSS_TRIES: usize = 3;

/// The first step after a bifurcation.
const AFTER_KINK: f64 = 1e-4;

/// [`critical_point`] of a branch that ended in a snap (the one [`follow_branch`] solved,
/// or else), from its last step or, where Newton does not converge from there (next to a
/// cusp, or under high tension, the extended system is ill-conditioned), from earlier ones.
pub fn critical_of(path: &Path, branch: &Branch) -> Option<(f64, Shape)> {
    let End::Snap { .. } = branch.end else {
        return None;
    };
    if branch.critical.is_some() {
        return branch.critical;
    }
    let n = branch.steps.len();
    [0usize, 1, 2, 5, 10, 20]
        .into_iter()
        .filter(|&k| k < n)
        .find_map(|k| {
            let s = &branch.steps[n - 1 - k];
            critical_point(path, &s.shape, s.tau)
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::start::buckled_start;

    /// A state that cannot be judged ends the branch with its reason, the steps kept; any
    /// other error is still an error.
    #[test]
    fn an_unjudged_state_ends_the_branch_and_keeps_its_steps() {
        let path = Path::from_as(&[(0.5, 0.0, 0.0), (0.6, 0.0, 0.0)]).unwrap();
        let opts = FollowOptions::default();
        let start = buckled_start(0.5, 0, opts.scan).unwrap();
        let follower = |n: usize| Follower {
            path: &path,
            opts,
            steps: (0..n)
                .map(|k| step_at(0.1 * k as f64, start, opts).unwrap())
                .collect(),
            events: Vec::new(),
            h: opts.max_step,
            piece: 0,
            recoveries: 0,
            solved: None,
        };
        let e = FollowError::Stability(StabilityError::Unresolved { gamma_l: 3e9 });
        let b = follower(3).unresolved(e).unwrap();
        assert_eq!(b.steps.len(), 3);
        assert_eq!(
            b.end,
            End::Unresolved {
                tau: 0.2,
                gamma_l: 3e9
            }
        );
        assert!(matches!(
            follower(1).unresolved(FollowError::Start),
            Err(FollowError::Start)
        ));
    }
}
