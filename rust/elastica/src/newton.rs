//! Damped Newton on the end-condition system of one family, with the analytic Jacobian.

use crate::ends::Ends;
use crate::shape::{Family, Shape};

/// Tolerance on the residual `|r|_inf` of eqn `sistPOSnoflex` (units of `l`).
pub const RESIDUAL_TOL: f64 = 1e-13;
/// Iteration cap.
pub const MAX_ITER: usize = 60;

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

/// Solves `residual(beta, k) = 0` for `family` from the seed `(beta, k)`; backtracks so
/// that every iterate stays a valid shape and the residual norm decreases.
pub fn newton(family: Family, ends: Ends, beta: f64, k: f64) -> Result<Shape, NewtonError> {
    let mut sh = Shape::new(family, ends, beta, k).map_err(|_| NewtonError::BadSeed)?;
    let norm = |r: [f64; 2]| r[0].abs().max(r[1].abs());
    let mut rn = norm(sh.residual());
    for _ in 0..MAX_ITER {
        if rn <= RESIDUAL_TOL {
            return Ok(sh);
        }
        let r = sh.residual();
        let j = sh.jacobian();
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det == 0.0 || !det.is_finite() {
            return Err(NewtonError::Singular);
        }
        let db = -(j[1][1] * r[0] - j[0][1] * r[1]) / det;
        let dk = -(-j[1][0] * r[0] + j[0][0] * r[1]) / det;
        let mut t = 1.0;
        let mut next = None;
        for _ in 0..40 {
            if let Ok(cand) = Shape::new(family, ends, sh.beta + t * db, sh.k + t * dk) {
                let cn = norm(cand.residual());
                if cn < rn || (cn <= RESIDUAL_TOL) {
                    next = Some((cand, cn));
                    break;
                }
            }
            t *= 0.5;
        }
        match next {
            Some((cand, cn)) => {
                let converged_step =
                    (t * db).abs() <= 1e-15 * (1.0 + sh.beta.abs()) && (t * dk).abs() <= 1e-15;
                sh = cand;
                rn = cn;
                if converged_step && rn <= 1e3 * RESIDUAL_TOL {
                    return Ok(sh);
                }
            }
            None => {
                return if rn <= 1e3 * RESIDUAL_TOL {
                    Ok(sh)
                } else {
                    Err(NewtonError::Stalled)
                };
            }
        }
    }
    if rn <= 1e3 * RESIDUAL_TOL {
        Ok(sh)
    } else {
        Err(NewtonError::MaxIter)
    }
}
