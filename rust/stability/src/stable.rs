//! The stable equilibria at one end condition (Cazzolli & Dal Corso 2019, Sect. 3.1 and 4):
//! every equilibrium of [`snaprs_elastica`] (the roots of eqn `sistPOSnoflex`), each judged
//! by the criterion of eqn `solveeq2`, the stable ones kept. The one implementation behind
//! the binding's `stable_equilibria` and the points of the maps (`snaprs_maps::point`).

use crate::detscan::ScanOptions;
use crate::profile::StabilityError;
use crate::verdict::{judge, stability, Judgement, Verdict};
use snaprs_elastica::{equilibria_framed, equilibria_with, Ends, Frame, Resolution, Shape};

/// Which function gives the verdict. Both decide the same criterion
/// ([`crate::Stability::is_stable`]); they can differ only where an eigenvalue sits next
/// to `zeta = 1` within the accuracy of the discretisation, so each caller keeps the one
/// its results were made with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VerdictBy {
    /// [`stability`]: the full `det A` scan, roots isolated and refined (what
    /// `Equilibrium.stability()` reports; `snaprs.stable_equilibria`)
    Stability,
    /// [`judge`]: the counting function where it is clear-cut, the full scan only where it
    /// is not; the same verdict at a fraction of the cost (the maps)
    Judge,
}

/// One stable equilibrium.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StableState {
    pub shape: Shape,
    /// its stability rests on the critical case (a root of `det A` at `zeta = 1`, decided
    /// by the higher-order variations)
    pub critical: bool,
}

/// The stable ones among some equilibria.
#[derive(Debug, Clone, PartialEq)]
pub struct StableStates {
    /// in the order the equilibria were given
    pub states: Vec<StableState>,
    /// the first equilibrium that could not be judged (a load beyond the resolved range):
    /// it is not among `states`; the ones after it are still judged
    pub error: Option<StabilityError>,
}

/// The verdict on `shape` by `by`, as whether it is stable and whether that rests on the
/// critical case.
pub fn judged(
    shape: &Shape,
    scan: ScanOptions,
    by: VerdictBy,
) -> Result<Judgement, StabilityError> {
    match by {
        VerdictBy::Judge => judge(shape, scan),
        VerdictBy::Stability => stability(shape, scan, None).map(|st| Judgement {
            stable: st.is_stable(),
            critical: st.verdict == Verdict::Critical,
        }),
    }
}

/// The stable ones of `shapes`, each judged by `by` with the scan options `scan`.
pub fn stable_among(
    shapes: impl IntoIterator<Item = Shape>,
    scan: ScanOptions,
    by: VerdictBy,
) -> StableStates {
    let mut out = StableStates {
        states: Vec::new(),
        error: None,
    };
    for shape in shapes {
        match judged(&shape, scan, by) {
            Ok(j) if j.stable => out.states.push(StableState {
                shape,
                critical: j.critical,
            }),
            Ok(_) => {}
            Err(e) => {
                out.error.get_or_insert(e);
            }
        }
    }
    out
}

/// Every stable equilibrium at `ends` with at most `m_max` inflection points: the
/// equilibria of [`equilibria_with`] (`res` the sampling of each family's window), in its
/// order, each judged by `by`.
pub fn stable_equilibria(
    ends: Ends,
    m_max: u32,
    res: Resolution,
    scan: ScanOptions,
    by: VerdictBy,
) -> StableStates {
    stable_among(equilibria_with(ends, m_max, res), scan, by)
}

/// [`stable_equilibria`] on the enumerator's samples `frame` (built for this `d` and, up
/// to rounding, this `theta_S`, with its `m_max` and resolution: shared along a map's
/// column).
pub fn stable_equilibria_framed(
    ends: Ends,
    frame: &Frame,
    scan: ScanOptions,
    by: VerdictBy,
) -> StableStates {
    stable_among(equilibria_framed(ends, frame), scan, by)
}

#[cfg(test)]
mod tests {
    use super::*;
    use snaprs_elastica::bracket::RESOLUTION;

    /// Away from the stability boundaries both verdicts keep the same states, each stable
    /// by the full verdict, and drop the unstable ones (every state with `m > 2` among
    /// them); none is left unjudged.
    #[test]
    fn both_verdicts_keep_the_same_states() {
        let (mut kept, mut total) = (0, 0);
        for (d, t0, tl) in [(0.6, 0.0, 0.0), (0.3, 0.4, 1.9), (0.9, -1.0, 2.5)] {
            let ends = Ends::new(d, t0, tl).unwrap();
            let all = equilibria_with(ends, 4, RESOLUTION);
            let by_stability = stable_equilibria(
                ends,
                4,
                RESOLUTION,
                ScanOptions::default(),
                VerdictBy::Stability,
            );
            let by_judge = stable_equilibria(
                ends,
                4,
                RESOLUTION,
                ScanOptions::default(),
                VerdictBy::Judge,
            );
            assert_eq!(by_stability, by_judge, "d={d} theta_0={t0} theta_l={tl}");
            assert!(by_judge.error.is_none());
            assert!(!by_judge.states.is_empty(), "d={d}: none stable");
            kept += by_judge.states.len();
            total += all.len();
            for s in &by_judge.states {
                let st = stability(&s.shape, ScanOptions::default(), None).unwrap();
                assert!(st.is_stable());
            }
        }
        assert!(kept < total, "{kept} of {total} kept");
    }
}
