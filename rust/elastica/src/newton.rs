//! Damped Newton on the end-condition system of one family, with the analytic Jacobian.

use crate::bracket;
use crate::ends::Ends;
use crate::shape::{Family, Shape};

/// Tolerance on the residual `|r|_inf` of eqn `sistPOSnoflex` (units of `l`).
pub const RESIDUAL_TOL: f64 = 1e-13;
/// Newton steps taken past [`RESIDUAL_TOL`] while they keep halving the residual.
pub const POLISH: usize = 3;
/// Iteration cap.
pub const MAX_ITER: usize = 60;
/// Step halvings tried before a Newton step is declared a failure (`t >= 2^-12`).
pub const MAX_HALVINGS: usize = 12;
/// Slow progress: after this many iterations, a residual that has not halved over the
/// last `SLOW_WINDOW` iterations stops the iteration (a seed drawn towards a pole of the
/// residual, not a root: Newton from a bracketing cell converges in under ten).
pub const SLOW_WINDOW: usize = 8;

/// Floor of the accepted residual, in multiples of [`residual_floor`]: an iteration that
/// stalls (no decrease found, a step below rounding, the iteration cap) keeps its shape
/// when the residual is within this of what the shape's own `(beta, v)` can give.
pub const FLOOR_FACTOR: f64 = 16.0;
/// Largest residual accepted on a stall, whatever the floor (units of `l`): above it the
/// state is reported ([`NewtonError::Stalled`]), not kept.
pub const STALL_CAP: f64 = 1e-10;

/// What the residual of eqn `sistPOSnoflex` can reach at `sh` in double precision: its
/// largest change when `beta` or `v` moves by one ulp (the shape is stored by `(beta, v)`:
/// no double pair lies closer to the root than that), plus the rounding of
/// `A_m(l) - d cos beta`, `B_m(l) - d sin beta`. `~1e-16` for ordinary shapes; where an
/// end is next to its inflection (`cos omega -> 0`, a null end moment) the end amplitude
/// moves like `1/cos omega` per ulp of `beta` and the floor grows with it, to `~1e-11` at
/// the loop hinged at both ends of the maps at `theta_A = +-pi` ([`crate::corner`]).
pub fn residual_floor(sh: &Shape) -> f64 {
    let r = sh.residual();
    let rounding = f64::EPSILON * (1.0 + sh.a_l.abs() + sh.b_l.abs() + sh.ends.d);
    let mut floor = rounding;
    let moved = [
        (sh.beta.next_up(), sh.v),
        (sh.beta.next_down(), sh.v),
        (sh.beta, sh.v.next_up()),
        (sh.beta, sh.v.next_down()),
    ];
    for (b, v) in moved {
        // a neighbour outside the window does not bound the floor
        if let Some(nb) = shape_at(sh.family, sh.ends, b, v) {
            let q = nb.residual();
            let diff = (q[0] - r[0]).abs().max((q[1] - r[1]).abs());
            if diff.is_finite() {
                floor = floor.max(diff + rounding);
            }
        }
    }
    floor
}

/// The residual accepted where Newton stalls at `sh`: [`RESIDUAL_TOL`], or
/// [`FLOOR_FACTOR`] times the [`residual_floor`] where that is larger, at most
/// [`STALL_CAP`].
pub fn accepted_residual(sh: &Shape) -> f64 {
    RESIDUAL_TOL
        .max(FLOOR_FACTOR * residual_floor(sh))
        .min(STALL_CAP)
}

/// Why Newton stopped without an equilibrium.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NewtonError {
    /// The seed is not a valid shape of the family.
    BadSeed,
    /// Singular Jacobian (an end with zero curvature, or a fold).
    Singular,
    /// No decrease of the residual could be found inside the family's window.
    Stalled,
    /// The iteration cap was reached.
    MaxIter,
}

/// The shape of `family` at `(beta, v)`, `k = tanh v`, `k' = 1/cosh v` ([`Shape::at`]).
pub fn shape_at(family: Family, ends: Ends, beta: f64, v: f64) -> Option<Shape> {
    Shape::at(family, ends, beta, v).ok()
}

/// Solves `residual = 0` for `family` from the seed `(beta, v)` with `k = tanh v`;
/// backtracks so that every iterate stays a valid shape and the residual decreases.
///
/// The unknown `v = atanh k` is `~k` for small moduli and `~ln(2/k')` next to the
/// separatrix (`k -> 1`: high tension, tight curls), where the derivatives in `k` grow
/// like `1/k'^2` while those in `v` (`dk/dv = k'^2`) stay of order one.
///
/// For the inflectional family the iteration runs in `y = sqrt(v - v_min(beta))`, the
/// height above the window's lower edge ([`crate::bracket::window_edge`], where one end has
/// zero curvature): the residual grows like `sqrt(v - v_min)` from that edge, and is
/// smooth in `y`, so the roots next to it (the shapes where `m` changes) converge
/// quadratically instead of stalling against it.
pub fn newton(family: Family, ends: Ends, beta: f64, v: f64) -> Result<Shape, NewtonError> {
    let inflectional = matches!(family, Family::Inflectional { .. });
    let to_v = |beta: f64, y: f64| {
        if inflectional {
            bracket::v_min(ends, beta) + y * y
        } else {
            y
        }
    };
    let mut sh = shape_at(family, ends, beta, v).ok_or(NewtonError::BadSeed)?;
    let mut y = if inflectional {
        (v - bracket::v_min(ends, beta)).max(0.0).sqrt()
    } else {
        v
    };
    // NaN-safe: a non-finite residual never counts as small (f64::max would drop a NaN)
    let norm = |r: [f64; 2]| {
        if r[0].is_finite() && r[1].is_finite() {
            r[0].abs().max(r[1].abs())
        } else {
            f64::INFINITY
        }
    };
    let mut rn = norm(sh.residual());
    if !rn.is_finite() {
        return Err(NewtonError::BadSeed);
    }
    let mut history = [f64::INFINITY; SLOW_WINDOW];
    // once below the tolerance, up to POLISH more steps while each at least halves the
    // residual: its natural scale can be far below 1 (next to d = l it is ~1 - d)
    let mut polish = 0;
    let mut last = f64::INFINITY;
    for it in 0..MAX_ITER {
        if rn <= RESIDUAL_TOL {
            if polish == POLISH || rn == 0.0 || rn > 0.5 * last {
                return Ok(sh);
            }
            polish += 1;
        }
        last = rn;
        let slot = it % SLOW_WINDOW;
        if it >= 2 * SLOW_WINDOW && rn > 0.5 * history[slot] && rn > accepted_residual(&sh) {
            return Err(NewtonError::Stalled);
        }
        history[slot] = rn;
        let r = sh.residual();
        let j = sh.jacobian_v();
        let (j00, j01, j10, j11) = if inflectional {
            // v = v_min(beta) + y^2
            let (_, slope) = bracket::window_edge(ends, sh.beta);
            let two_y = 2.0 * y;
            (
                j[0][0] + slope * j[0][1],
                two_y * j[0][1],
                j[1][0] + slope * j[1][1],
                two_y * j[1][1],
            )
        } else {
            (j[0][0], j[0][1], j[1][0], j[1][1])
        };
        let det = j00 * j11 - j01 * j10;
        if det == 0.0 || !det.is_finite() {
            return Err(NewtonError::Singular);
        }
        let db = -(j11 * r[0] - j01 * r[1]) / det;
        let dy = -(-j10 * r[0] + j00 * r[1]) / det;
        let mut t = 1.0;
        let mut next = None;
        for _ in 0..MAX_HALVINGS {
            // y < 0 is the mirror image of y > 0 (same v)
            let yn = if inflectional {
                (y + t * dy).abs()
            } else {
                y + t * dy
            };
            let bn = sh.beta + t * db;
            if let Some(cand) = shape_at(family, ends, bn, to_v(bn, yn)) {
                let cn = norm(cand.residual());
                if cn < rn || cn <= RESIDUAL_TOL {
                    next = Some((cand, cn, yn));
                    break;
                }
            }
            t *= 0.5;
        }
        match next {
            Some((cand, cn, yn)) => {
                let tiny_step = (t * db).abs() <= 1e-15 * (1.0 + sh.beta.abs())
                    && (t * dy).abs() <= 1e-15 * (1.0 + y.abs());
                sh = cand;
                rn = cn;
                y = yn;
                if tiny_step && rn <= accepted_residual(&sh) {
                    return Ok(sh);
                }
            }
            None => {
                return if rn <= accepted_residual(&sh) || polish > 0 {
                    Ok(sh)
                } else {
                    Err(NewtonError::Stalled)
                };
            }
        }
    }
    if rn <= accepted_residual(&sh) {
        Ok(sh)
    } else {
        Err(NewtonError::MaxIter)
    }
}
