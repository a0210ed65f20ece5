//! The seeds of the snap curves (paper Sect. 4.1, step 1 of the algorithm in the
//! [module docs](super)): rays from the origin followed from the buckled start
//! ([`follow_branch`]) to their snap, whose critical state ([`critical_of`]) is a point of
//! the curve; which rays seed which curve (type 1 inside `|theta_A| < pi`, type 2 beyond).

use super::types::{CurveOptions, CurvePoint, CurveType};
use crate::critical_edge::loop_at_clamp;
use crate::follow::{critical_of, follow_branch, End, FollowOptions};
use crate::path::Path;
use snaprs_elastica::Shape;
use std::f64::consts::PI;

/// A seed: the critical state where the ray from the origin to `target` snaps.
pub(super) fn seed_on_ray(
    d: f64,
    start: &Shape,
    target: [f64; 2],
    opts: &CurveOptions,
) -> Option<CurvePoint> {
    seed_on_ray_to(d, start, target, opts, FollowOptions::default().tol)
}

/// [`seed_on_ray`] with the snap bisected to `tol` in `tau` before its critical state is
/// solved (the seed is the critical state itself, exact whatever the bisection's width:
/// the type 2 seeds use [`SEED_TOL`]; type 1 keeps the default, so that its surface
/// dataset regenerates byte for byte).
pub(super) fn seed_on_ray_to(
    d: f64,
    start: &Shape,
    target: [f64; 2],
    opts: &CurveOptions,
    tol: f64,
) -> Option<CurvePoint> {
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, target[0], target[1])]).ok()?;
    let fo = FollowOptions {
        m_max: opts.m_max,
        scan: opts.scan,
        tol,
        contact: false,
        ..FollowOptions::default()
    };
    let b = follow_branch(&path, start, fo).ok()?;
    let End::Snap { tau: snap, .. } = b.end else {
        return None;
    };
    // the critical state of this snap (critical_of may converge elsewhere from an
    // earlier step)
    let (tau, shape) =
        critical_of(&path, &b).filter(|(tc, _)| (tc - snap).abs() < 1e-6 + 2.0 * tol)?;
    let e = path.at(tau);
    Some(CurvePoint {
        theta_a: e.theta_a(),
        theta_s: e.theta_s(),
        shape,
    })
}

/// Width in `tau` to which a type 2 seed ray's snap is bisected before its critical state
/// is solved ([`critical_of`], from the last stable step): the bisection of the seed rays
/// to the default `1e-10` was 80% of the time of `snap_curves` at `d = 0.85`.
pub(super) const SEED_TOL: f64 = 1e-5;

/// Whether a seed belongs to a curve of `kind`: type 1 lies in `|theta_A| < pi`, type 2 in
/// `|theta_A| > pi` (the rule of the module docs); states next to the separatrix
/// (`v > 10`, where `det J / |J|^2` vanishes because `J` blows up, not at a fold) are no
/// seeds, except a loop leaving a clamp ([`loop_at_clamp`], the type 2 snaps of large `d`,
/// solved in the end amplitude: [`edge_critical_point`](crate::edge_critical_point)).
pub(super) fn seed_fits(kind: CurveType, q: &CurvePoint) -> bool {
    (q.shape.v < 10.0 || loop_at_clamp(&q.shape))
        && match kind {
            CurveType::One => q.theta_a.abs() < PI,
            CurveType::Two => q.theta_a.abs() > PI,
        }
}

/// The ray targets for the seeds of (kind, side): type 1 of `p = 0` lies in `theta_S > 0`,
/// type 2 of `p = 0` in `theta_S < 0` (rays of the other sign of `theta_S` for `p = 1`);
/// `side` is the sign of `theta_A`. Several rays, the first that fits is used.
pub(super) fn ray_targets(kind: CurveType, p: u8, side: f64) -> Vec<[f64; 2]> {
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
pub(super) const TYPE2_RAYS: [f64; 8] = [-0.1, -0.04, -0.2, -0.6, -0.5, -0.7, -0.45, -0.3];
pub(super) const TYPE2_LOW: usize = 3;
