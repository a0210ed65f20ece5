//! The discrete rod: `N` Reissner elements ([`crate::element`]) of length `h = l / N`,
//! nodes `0..=N` with DOFs `(x_i, y_i, theta_i)` (global index `3 i + c`), the six DOFs of
//! nodes `0` and `N` held by the clamps, the others free. Lumped mass `rho h` per free node
//! (translation) and `j h` (rotation, `j = rho I / A`); the half-element masses at the
//! clamped nodes move with the clamps. The free DOFs couple only with the neighbouring
//! nodes, so the Newton matrix is banded (half-bandwidth 5); it is kept in a fixed CSC
//! pattern and factorised by the sparse Cholesky of `nalgebra-sparse` (symmetric: the
//! tangent of a hyperelastic rod, the Kelvin-Voigt damping and the lumped mass are).

use crate::contact::Contact;
use crate::element::{self, Section, Strains, V6};
use nalgebra::DMatrix;
use nalgebra_sparse::factorization::CscCholesky;
use nalgebra_sparse::pattern::SparsityPattern;
use nalgebra_sparse::CscMatrix;

/// The rod's properties in core units (`l = B = rho = 1`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rod {
    pub elements: usize,
    pub section: Section,
    /// rotary inertia per length `j = rho I / A` (l^2)
    pub rotary: f64,
    /// weight per length `(g_x, g_y)` (B/l^3), only when gravity is named
    pub weight: Option<[f64; 2]>,
    /// Kelvin-Voigt (stiffness-proportional Rayleigh) coefficient `beta` (T), if any
    pub beta: Option<f64>,
    /// the self-contact penalty, only when self-contact is named
    pub contact: Option<Contact>,
}

/// Element quantities summed over the rod at one state.
pub struct Eval {
    /// elastic energy (B/l)
    pub energy: f64,
    /// internal plus stiffness-proportional damping force, all `3 (N + 1)` DOFs
    pub force: Vec<f64>,
    /// the dissipation power of the Kelvin-Voigt term, `beta sum h (EA eps'^2 + ...)`
    pub power: f64,
    /// the energy of the contact penalty (B/l), 0 without self-contact
    pub contact: f64,
    /// the least distance between non-neighbouring segments (l), NaN without self-contact
    pub least: f64,
}

impl Rod {
    pub fn h(&self) -> f64 {
        1.0 / self.elements as f64
    }
    pub fn dofs(&self) -> usize {
        3 * (self.elements + 1)
    }
    pub fn free(&self) -> usize {
        3 * (self.elements - 1)
    }
    /// Lumped mass of global DOF `g` (0 for the clamped DOFs).
    pub fn mass(&self, g: usize) -> f64 {
        let node = g / 3;
        if node == 0 || node == self.elements {
            0.0
        } else if g % 3 == 2 {
            self.rotary * self.h()
        } else {
            self.h()
        }
    }
    /// Whether global DOF `g` is held by a clamp.
    pub fn clamped(&self, g: usize) -> bool {
        g < 3 || g >= 3 * self.elements
    }

    fn element_dofs(q: &[f64], e: usize) -> V6 {
        V6::from_column_slice(&q[3 * e..3 * e + 6])
    }

    /// Energy, force and damping power at `(q, v)`; with `matrix`, also adds
    /// `ck (K_T + K_kv,geo) + cv K_kv` over the free DOFs into its values (the caller adds
    /// the mass diagonal). `K_kv = beta K_mat`; its geometric part (symmetric) is kept, the
    /// unsymmetric rest of the damping's derivative in `q` is left out of the matrix.
    pub fn eval(
        &self,
        q: &[f64],
        v: &[f64],
        mut matrix: Option<(&Pattern, &mut [f64], f64, f64)>,
    ) -> Eval {
        let h = self.h();
        let sec = &self.section;
        let mut out = Eval {
            energy: 0.0,
            force: vec![0.0; self.dofs()],
            power: 0.0,
            contact: 0.0,
            least: f64::NAN,
        };
        for e in 0..self.elements {
            let u = Self::element_dofs(q, e);
            let st = Strains::new(&u, h);
            out.energy += element::energy(&st, sec, h);
            let mut f = element::force(&st, sec, h);
            let (mut ne, mut ng) = (sec.ea * st.eps, sec.ga * st.gam);
            let mut kv = None;
            if let Some(beta) = self.beta {
                let ud = Self::element_dofs(v, e);
                let (re, rg, rk) = element::rates(&st, &ud);
                let (de, dg, dk) = (beta * sec.ea * re, beta * sec.ga * rg, beta * sec.b * rk);
                f += (st.de * de + st.dg * dg + st.dk * dk) * h;
                out.power += h * (de * re + dg * rg + dk * rk);
                ne += de;
                ng += dg;
                kv = Some(beta);
            }
            for a in 0..6 {
                out.force[3 * e + a] += f[a];
            }
            if let Some((pat, vals, ck, cv)) = matrix.as_mut() {
                let mat = element::material(&st, sec, h);
                let mut k = (mat + element::geometric(&st, ne, ng, h)) * *ck;
                if let Some(beta) = kv {
                    k += mat * (*cv * beta);
                }
                for a in 0..6 {
                    let Some(ra) = pat.free_index(3 * e + a) else {
                        continue;
                    };
                    for b in 0..6 {
                        let Some(cb) = pat.free_index(3 * e + b) else {
                            continue;
                        };
                        vals[pat.at(ra, cb)] += k[(a, b)];
                    }
                }
            }
        }
        if let Some(c) = self.contact {
            let m = matrix
                .as_mut()
                .map(|(pat, vals, ck, _)| (*pat, &mut **vals, *ck));
            (out.contact, out.least) = c.eval(q, self.elements, &mut out.force, m);
        }
        out
    }
}

/// The banded CSC pattern of the free DOFs and the map from `(row, col)` to its value slot.
pub struct Pattern {
    elements: usize,
    offsets: Vec<usize>,
    first_row: Vec<usize>,
    pub pattern: SparsityPattern,
}

impl Pattern {
    pub fn new(elements: usize) -> Pattern {
        let nf = 3 * (elements - 1);
        let mut offsets = Vec::with_capacity(nf + 1);
        let mut rows = Vec::new();
        let mut first_row = Vec::with_capacity(nf);
        offsets.push(0);
        for j in 0..nf {
            let node = j / 3 + 1;
            let lo = node.saturating_sub(1).max(1);
            let hi = (node + 1).min(elements - 1);
            first_row.push(3 * (lo - 1));
            rows.extend(3 * (lo - 1)..3 * hi);
            offsets.push(rows.len());
        }
        let pattern = SparsityPattern::try_from_offsets_and_indices(nf, nf, offsets.clone(), rows)
            .expect("a banded pattern is valid");
        Pattern {
            elements,
            offsets,
            first_row,
            pattern,
        }
    }
    pub fn nnz(&self) -> usize {
        self.pattern.nnz()
    }
    /// The free index of global DOF `g`, `None` for a clamped DOF.
    pub fn free_index(&self, g: usize) -> Option<usize> {
        (g >= 3 && g < 3 * self.elements).then(|| g - 3)
    }
    /// The value slot of `(row, col)` (both free indices, neighbours).
    pub fn at(&self, row: usize, col: usize) -> usize {
        self.offsets[col] + row - self.first_row[col]
    }
}

/// The sparse Cholesky factorisation of the Newton matrix, its symbolic part computed once.
pub struct Solver {
    chol: Option<CscCholesky<f64>>,
    pattern: SparsityPattern,
}

/// The Newton matrix is not positive definite (a step too long past an instability, or an
/// unstable start).
#[derive(Debug, Clone, Copy)]
pub struct NotPositiveDefinite;

impl Solver {
    pub fn new(p: &Pattern) -> Solver {
        Solver {
            chol: None,
            pattern: p.pattern.clone(),
        }
    }
    /// Factorise the matrix with these values (in the pattern's order).
    pub fn factor(&mut self, values: &[f64]) -> Result<(), NotPositiveDefinite> {
        if let Some(c) = self.chol.as_mut() {
            return c.refactor(values).map_err(|_| NotPositiveDefinite);
        }
        let m = CscMatrix::try_from_pattern_and_values(self.pattern.clone(), values.to_vec())
            .expect("values match the pattern");
        self.chol = Some(CscCholesky::factor(&m).map_err(|_| NotPositiveDefinite)?);
        Ok(())
    }
    /// Solve in place with the last factorisation.
    pub fn solve(&self, rhs: &mut [f64]) {
        let c = self.chol.as_ref().expect("factor before solve");
        let mut b = DMatrix::from_column_slice(rhs.len(), 1, rhs);
        c.solve_mut(&mut b);
        rhs.copy_from_slice(b.as_slice());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The assembled matrix is the derivative of the assembled force (free DOFs).
    #[test]
    fn assembled_tangent_is_the_force_derivative() {
        let n = 6;
        let rod = Rod {
            elements: n,
            section: Section {
                ea: 40.0,
                ga: 25.0,
                b: 1.0,
            },
            rotary: 0.01,
            weight: None,
            beta: None,
            contact: None,
        };
        let pat = Pattern::new(n);
        let q: Vec<f64> = (0..rod.dofs())
            .map(|g| match g % 3 {
                0 => (g / 3) as f64 / n as f64 + 0.01 * (g as f64).sin(),
                1 => 0.02 * (g as f64).cos(),
                _ => 0.3 * (g as f64 * 0.7).sin(),
            })
            .collect();
        let v = vec![0.0; rod.dofs()];
        let mut vals = vec![0.0; pat.nnz()];
        rod.eval(&q, &v, Some((&pat, &mut vals, 1.0, 0.0)));
        let e = 1e-6;
        for g in 3..3 * n {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[g] += e;
            qm[g] -= e;
            let (fp, fm) = (rod.eval(&qp, &v, None).force, rod.eval(&qm, &v, None).force);
            let col = pat.free_index(g).unwrap();
            for r in 3..3 * n {
                let row = pat.free_index(r).unwrap();
                let fd = (fp[r] - fm[r]) / (2.0 * e);
                let near = (r / 3).abs_diff(g / 3) <= 1;
                let k = if near { vals[pat.at(row, col)] } else { 0.0 };
                assert!(
                    (fd - k).abs() < 1e-5 * (1.0 + k.abs()),
                    "({r}, {g}): {fd} vs {k}"
                );
            }
        }
    }
}
