//! Snap curves at a fixed distance `d` (paper Sect. 4.1, Figs. `fig_incremdxp06`,
//! `fig_collectiond1`-`fig_collectiond2`; bifurcations Sect. 4.3): the curves in the
//! `theta_A - theta_S` plane where the state followed from the buckled start (`m = 2`,
//! `p = 0` or `1`, at `theta_A = theta_S = 0`) loses its stability, traced by continuing
//! the fold (`det J = 0` with the end conditions, [`crate::critical`]) in the second
//! parameter rather than by bisecting many rays.
//!
//! # Algorithm
//! 1. **Seeds**: rays from the origin are followed ([`follow_branch`](crate::follow_branch)) from the buckled start of
//!    each `p` to their snap, and the critical state of that snap is solved
//!    ([`critical_of`](crate::critical_of), kept only at the snap's `tau`; states next to the separatrix, where
//!    `det J / |J|^2` vanishes because `J` blows up, are no seeds, except the tight loops
//!    leaving a clamp of type 2 at large `d`, solved in their end amplitude,
//!    [`edge_critical_point`](crate::edge_critical_point)). Type 1: one seed for
//!    each `p` and sign of `theta_A`. Type 2: a seed next to the axis (the arc through
//!    `theta_S = 0`) and, where that arc stops at a corner before `|theta_A| = pi`, a
//!    second from steeper rays (the arc through `|theta_A| = pi`), the two joined at their crossing.
//! 2. **Trace** (pseudo-arclength in the plane): secant predictor (step `h` from
//!    [`CurveOptions::spacing`], halved on failure or on a turn of more than ~18 degrees,
//!    regrown by 1.5 on success), corrector [`critical_point`](crate::critical_point) on a short straight path
//!    through the predicted point along the normal (the arclength condition: the correction
//!    is orthogonal to the tangent), crossing the curve from its stable side (the fold of a
//!    tight loop leaving a clamp, type 2 at large `d`, is the largest load parameter along
//!    that path, [`edge_critical_point`](crate::edge_critical_point)); a candidate must
//!    advance along the tangent. Where the
//!    Newton fails from the previous critical state, it restarts from that state moved with
//!    the window edge `v_min` (next to an end of null curvature the previous `(beta, v)`
//!    lies outside the window at the new ends), first in its own family, then in the
//!    neighbouring ones (`m +- 1`, `m +- 2`, either `p`: a grey line crossed). At every
//!    point one of the two equilibria next to it on the inner side (the seed's side) must
//!    be stable ([`judge`](snaprs_stability::judge)): the traced state is the marginally stable one. A trace that
//!    creeps (20 steps below `1e-3` of the target) has met a corner and stops.
//! 3. **Ends** (the spots of Sect. 4.3):
//!    - type 1 at `theta_A = 0`: the cusp (the symmetric bifurcation, a yellow spot),
//!      solved on the line `theta_A = 0` from the symmetric guess `beta = 0` (the
//!      `beta`-held fallback of [`critical_point`](crate::critical_point));
//!    - type 1 at `theta_S = 0`: the red spot, where the critical state tends to the state
//!      with null curvature at both ends ([`null_moment_state`], solved exactly: a full
//!      period of the inflectional elastica, chord `2E/K - 1 = d`); the fold Newton cannot
//!      reach it (the `(beta, v)` parametrisation is singular there), so the trace stops
//!      at `|theta_S| < 2e-3` and the exact state is taken where it lies next to the
//!      extrapolated crossing (`theta_S^(2/3)` linear in `theta_A`);
//!    - type 2 at `|theta_A| = pi`: the red spot (symmetric under the mirror `b` with the
//!      shift `theta_A -> theta_A - 2 pi`, eqns `mirrorconds`, `shifting`), solved on the
//!      line from the symmetric guess `beta = theta_A`; for `d >~ 0.8` both end moments of
//!      the critical state fall towards zero in the last `1e-4` rad, the trace is lost
//!      there and the red spot is the symmetric critical state of a neighbouring family
//!      (`m = 2`), nearest to the last point (`trace.rs`, `red_on_pi`); it tends to the half
//!      period with null end curvatures, `|theta_S| = 2 arcsin eta`, `1 - 2E/K = d`
//!      (`2e-5` from it at `d = 0.8`, `7e-7` at `0.85`);
//!    - type 2 at `theta_S = 0`: a yellow spot where the crossing is the null-moment
//!      state on the reversed resultant (`1 - 2E/K = d`), critical by its sliding mode
//!      alone (`d` below [`yellow_threshold`], 0.36994), else the crossing solved on the
//!      axis (no spot).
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
//!
//! # Files
//! - `mod.rs` (this file): [`snap_curves`], the jobs run in parallel;
//! - `types.rs`: the options and the results ([`SnapCurves`], [`CurvePoint`], ...);
//! - `seed.rs`: the seed rays (step 1); `trace.rs`: the trace from a seed (step 2);
//! - `correct.rs`: the corrector on the normal and the stability check;
//! - `spots.rs`: the stops of a trace, the spots (step 3, [`null_moment_state`]);
//! - `yellow.rs`: where the type 2 yellow spots on `theta_S = 0` stop existing
//!   ([`yellow_threshold`], `docs/yellow_spots.md`);
//! - `resample.rs` (step 4), `polyline.rs` (plane geometry), `assemble.rs` (arcs joined
//!   into curves, spots collected).

mod assemble;
mod correct;
mod polyline;
mod resample;
mod seed;
mod spots;
mod trace;
mod types;
mod yellow;

pub(crate) use correct::stable_inside;
pub use spots::{null_moment_state, null_moments, NULL_MOMENT};
pub use types::{CurveError, CurveOptions, CurvePoint, CurveType, SnapCurve, SnapCurves, Spot};
pub use yellow::{
    yellow_criterion, yellow_exists, yellow_threshold, YellowThreshold, THRESHOLD_BRACKET,
    THRESHOLD_STEPS,
};

use crate::start::buckled_start;
use assemble::assemble;
use seed::{TYPE2_LOW, TYPE2_RAYS};
use snaprs_parallel::rayon_prelude::*;
use snaprs_parallel::{resolve_threads, with_pool};
use spots::Stop;
use trace::{trace_arc, Arc};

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
        if (kind == CurveType::Two && !opts.type2) || (kind == CurveType::One && !opts.type1) {
            continue;
        }
        for p in [0u8, 1] {
            if opts.only_p.is_some_and(|q| q != p) {
                continue;
            }
            for side in [1.0, -1.0] {
                if opts.only_side.is_some_and(|s| s != side) {
                    continue;
                }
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
