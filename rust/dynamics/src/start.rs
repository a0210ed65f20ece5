//! The start of a run: the exact analytical equilibrium (an elastica of
//! `snaprs-elastica`, paper eqns `rotasol`, `X1X2`) sampled at the nodes, then one static
//! Newton solve of the discrete rod from it (two or three iterations) so that the run
//! starts at rest in the discrete equilibrium nearest the exact one, with no spurious
//! vibration from the `O(h^2)` mismatch (which the stiff axial penalty would turn into
//! large axial forces). No load stepping from the straight strip is needed.

use crate::model::{Pattern, Rod, Solver};
use crate::DynamicsError;
use nalgebra::{DMatrix, DVector};
use snaprs_elastica::Shape;

/// The nodal DOFs `(x_i, y_i, theta_i)` of the exact equilibrium at `s_i = i / N`, the
/// clamped nodes exactly at the clamps' poses.
pub fn sample(shape: &Shape, elements: usize) -> Result<Vec<f64>, DynamicsError> {
    let mut q = Vec::with_capacity(3 * (elements + 1));
    for i in 0..=elements {
        let s = i as f64 / elements as f64;
        let (x, y) = shape
            .xy(s)
            .map_err(|e| DynamicsError::Start(format!("the start's shape at s = {s}: {e}")))?;
        let th = shape
            .theta(s)
            .map_err(|e| DynamicsError::Start(format!("the start's rotation at s = {s}: {e}")))?;
        q.extend([x, y, th]);
    }
    let e = shape.ends;
    q[..3].copy_from_slice(&[0.0, 0.0, e.theta_0]);
    let n = 3 * elements;
    q[n..n + 3].copy_from_slice(&[e.d, 0.0, e.theta_l]);
    Ok(q)
}

/// Static Newton on the free DOFs from `q` (clamped DOFs held): the discrete equilibrium
/// (with the weight, if any). The sampled exact shape has chords shorter than `h` by
/// `h^2 kappa^2 / 24`, which the axial penalty turns into large spurious axial forces and
/// an indefinite tangent: those first iterations solve with a dense LU (`nalgebra`), the
/// rest with the banded Cholesky. Fails if the converged state's tangent is not positive
/// definite (an unstable start) or Newton does not converge. Returns the iterations used.
pub fn polish(rod: &Rod, q: &mut [f64]) -> Result<usize, DynamicsError> {
    let pat = Pattern::new(rod.elements);
    let mut solver = Solver::new(&pat);
    let statics = Rod { beta: None, ..*rod };
    let zero = vec![0.0; q.len()];
    let nf = rod.free();
    for it in 1..=40 {
        let mut vals = vec![0.0; pat.nnz()];
        let ev = statics.eval(q, &zero, Some((&pat, &mut vals, 1.0, 0.0)));
        let mut r: Vec<f64> = (3..3 * rod.elements).map(|g| -ev.force[g]).collect();
        if let Some([gx, gy]) = rod.weight {
            for (k, ri) in r.iter_mut().enumerate() {
                *ri += rod.h() * [gx, gy, 0.0][k % 3];
            }
        }
        let definite = solver.factor(&vals).is_ok();
        if definite {
            solver.solve(&mut r);
        } else {
            let mut m = DMatrix::<f64>::zeros(nf, nf);
            for c in 0..nf {
                let node = c / 3;
                for row in 3 * node.saturating_sub(1)..(3 * (node + 2)).min(nf) {
                    m[(row, c)] = vals[pat.at(row, c)];
                }
            }
            let sol = m
                .lu()
                .solve(&DVector::from_column_slice(&r))
                .ok_or_else(|| {
                    DynamicsError::Start("singular tangent in the static solve at t = 0".into())
                })?;
            r.copy_from_slice(sol.as_slice());
        }
        let mut step = 0.0f64;
        for (k, dq) in r.iter().enumerate() {
            q[3 + k] += dq;
            step = step.max(dq.abs());
        }
        if !step.is_finite() {
            break;
        }
        if step < 1e-12 {
            if !definite {
                return Err(DynamicsError::Start(
                    "the start is not a stable equilibrium of the discrete rod \
                     (its tangent stiffness is not positive definite)"
                        .into(),
                ));
            }
            return Ok(it);
        }
    }
    Err(DynamicsError::Start(
        "the static solve at t = 0 did not converge".into(),
    ))
}
