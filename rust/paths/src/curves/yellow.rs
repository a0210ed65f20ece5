//! Where the yellow spots of type 2 on `theta_S = 0` stop existing (paper Sect. 4.3, the
//! footnote to "Yellow spots": `d <= 0.369 l`; `docs/yellow_spots.md`).
//!
//! The type 2 curve meets `theta_S = 0` at the null-moment state on the reversed resultant
//! ([`null_moment_state`], `upper`) as long as that state is critical by its sliding mode
//! alone: `det A` has its root at `zeta = 1` (the mode `theta'`, for every `d`) and no other
//! in `[0, 1]`. The next eigenvalue of eqn `SLproblem` sits just above 1 for small `d` and
//! falls through 1 at the threshold; beyond it the state is unstable by its second variation
//! and the symmetric branch folds before reaching it (a transversal crossing, `delta^3 V`
//! non-null). At the threshold `b phi^(3) + c phi^(4)` is a second mode: the two constraints
//! in `C_3, C_4` of the sliding stiffness are singular
//! ([`SlidingQuartic::constraint_det`](snaprs_stability::SlidingQuartic)), negative below,
//! positive above. Its root in `d` is found by Brent's method on two grids, extrapolated.

use super::spots::null_moment_state;
use snaprs_elastica::{brent, Shape};
use snaprs_stability::sliding_quartic;

/// Steps of the coarser of the two grids of [`yellow_threshold`] (Numerov, error `~h^4`).
pub const THRESHOLD_STEPS: usize = 1024;

/// The bracket in `d` searched (units of `l`).
pub const THRESHOLD_BRACKET: (f64, f64) = (0.30, 0.45);

/// The threshold, with its accuracy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct YellowThreshold {
    /// `d` (units of `l`) below which the type 2 yellow spots on `theta_S = 0` exist:
    /// Richardson's value from the two grids
    pub d: f64,
    /// estimated error of `d`: the change between the grids over 15 (Numerov's `h^4`), three
    /// times, plus the accuracy of the null-moment state
    pub error: f64,
    /// the roots on the two grids, [`THRESHOLD_STEPS`] and twice that
    pub d_coarse: f64,
    pub d_fine: f64,
}

/// The criterion at one null-moment state: negative while it is critical by its sliding
/// mode alone (a yellow spot), positive once a second eigenvalue is below 1; `None` where
/// the state is no full period or not resolved.
pub fn yellow_criterion(shape: &Shape, steps: Option<usize>) -> Option<f64> {
    sliding_quartic(shape, steps)
        .ok()
        .flatten()
        .map(|s| s.constraint_det)
}

/// The null-moment state of type 2 (`upper`) at `d`, `theta_A > 0`, in whichever `p` holds
/// it.
fn upper_state(d: f64) -> Option<Shape> {
    [0u8, 1]
        .into_iter()
        .find_map(|p| null_moment_state(d, true, 1.0, p))
        .map(|q| q.shape)
}

/// Whether the null-moment state of type 2 at `d` is a yellow spot ([`yellow_criterion`]
/// negative on [`THRESHOLD_STEPS`]).
pub fn yellow_exists(shape: &Shape) -> bool {
    yellow_criterion(shape, Some(THRESHOLD_STEPS)).is_some_and(|c| c < 0.0)
}

/// The root of [`yellow_criterion`] in `d` on `steps`, to rounding.
fn root_on(steps: usize) -> Option<f64> {
    let g = |d: f64| {
        upper_state(d)
            .and_then(|sh| yellow_criterion(&sh, Some(steps)))
            .unwrap_or(f64::NAN)
    };
    let (a, b) = THRESHOLD_BRACKET;
    let (fa, fb) = (g(a), g(b));
    // no sign change (or a NaN end)
    if (fa * fb).partial_cmp(&0.0) != Some(std::cmp::Ordering::Less) && fa * fb != 0.0 {
        return None;
    }
    let r = brent(g, a, b, fa, fb);
    r.is_finite().then_some(r)
}

/// The threshold `d` (Sect. 4.3 footnote) where the yellow spots of type 2 on
/// `theta_S = 0` stop existing, with its accuracy; `None` if the criterion has no sign
/// change in [`THRESHOLD_BRACKET`].
pub fn yellow_threshold() -> Option<YellowThreshold> {
    let d_coarse = root_on(THRESHOLD_STEPS)?;
    let d_fine = root_on(2 * THRESHOLD_STEPS)?;
    let change = (d_fine - d_coarse) / 15.0;
    Some(YellowThreshold {
        d: d_fine + change,
        // the null-moment state's end conditions are solved to 1e-7 (its residual)
        error: 3.0 * change.abs() + 1e-7,
        d_coarse,
        d_fine,
    })
}
