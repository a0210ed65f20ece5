//! The algebra of a symmetric tridiagonal quadratic form restricted by two linear
//! constraints: the second variation of the energy on the perturbations that keep the ends
//! (eqn `varia2` with the constraints of eqns `isoperim`, Sect. 3.1), discretised.
//!
//! [`Kkt`] is the bordered (KKT) matrix `K = [T A^T; A 0]`, `T` symmetric tridiagonal, `A`
//! the two constraint rows. Every solve with it is one tridiagonal `L D L^T` of `T + shift`
//! (`Ldl`, no pivoting) and a `2 x 2` Schur complement `S = A (T + shift)^-1 A^T` from
//! two solves with the same factors: `O(N)`, no dense algebra. Its inertia gives that of the
//! reduced form `Z^T T Z` on the null space `Z` of `A` (Gould; Maddocks 1985; Haynsworth's
//! inertia additivity): `neg(K) = neg(T) + pos(S)` and `K` has the reduced form's inertia
//! plus two eigenvalues of each sign, so the number of reduced eigenvalues below `mu` is
//! `neg(T - mu) + pos(S) - 2`, the negative pivots counting `neg(T - mu)` (Sylvester).
//!
//! Two callers, one algebra: the counting function of the stability scan
//! ([`crate::count_below`], the roots of `det A` in `(0, zeta)`, eqn `SLproblem`) and the
//! discrete strip of a snap's landing (`snaprs_paths::landing`: the Newton steps of the
//! energy descent, the lowest eigenvalue of the reduced Hessian by bisection on the count,
//! its eigenvector by inverse iteration).

use std::f64::consts::PI;

/// `LDL^T` of a symmetric tridiagonal matrix, without pivoting (a zero pivot fails).
struct Ldl {
    piv: Vec<f64>,
    l: Vec<f64>,
    /// negative pivots: the negative eigenvalues (Sylvester)
    neg: usize,
}

impl Ldl {
    /// Factors `tridiag(off, diag, off) + shift I`: the pivots `p_0 = d_0 + shift`,
    /// `l_{j-1} = e_{j-1} / p_{j-1}`, `p_j = d_j + shift - l_{j-1} e_{j-1}`, checked and
    /// counted as they come (one pass); `None` at a zero or non-finite pivot.
    fn new(diag: &[f64], off: &[f64], shift: f64) -> Option<Ldl> {
        let n = diag.len();
        let mut piv = Vec::with_capacity(n);
        let mut l = Vec::with_capacity(n.saturating_sub(1));
        let mut neg = 0;
        let mut p = diag[0] + shift;
        for j in 1..=n {
            if p == 0.0 || !p.is_finite() {
                return None;
            }
            neg += usize::from(p < 0.0);
            piv.push(p);
            if j == n {
                break;
            }
            let lj = off[j - 1] / p;
            l.push(lj);
            p = diag[j] + shift - lj * off[j - 1];
        }
        Some(Ldl { piv, l, neg })
    }

    /// `x = L^-T D^-1 L^-1 b`: the forward substitution and the division by the pivots in
    /// one pass, then the back substitution.
    fn solve(&self, b: &[f64]) -> Vec<f64> {
        let n = b.len();
        let mut x = Vec::with_capacity(n);
        let mut y = b[0];
        x.push(y / self.piv[0]);
        for ((bj, lj), pj) in b[1..].iter().zip(&self.l).zip(&self.piv[1..]) {
            y = bj - lj * y;
            x.push(y / pj);
        }
        for j in (0..n - 1).rev() {
            x[j] -= self.l[j] * x[j + 1];
        }
        x
    }

    /// [`Ldl::solve`] for two right-hand sides at once (two independent recurrences in one
    /// loop, the same operations on each).
    fn solve2(&self, b: [&[f64]; 2]) -> [Vec<f64>; 2] {
        let n = b[0].len();
        assert_eq!(b[1].len(), n);
        let mut x = [Vec::with_capacity(n), Vec::with_capacity(n)];
        let mut y = [b[0][0], b[1][0]];
        x[0].push(y[0] / self.piv[0]);
        x[1].push(y[1] / self.piv[0]);
        for (((b0, b1), lj), pj) in b[0][1..]
            .iter()
            .zip(&b[1][1..])
            .zip(&self.l)
            .zip(&self.piv[1..])
        {
            y = [b0 - lj * y[0], b1 - lj * y[1]];
            x[0].push(y[0] / pj);
            x[1].push(y[1] / pj);
        }
        let [x0, x1] = &mut x;
        for j in (0..n - 1).rev() {
            x0[j] -= self.l[j] * x0[j + 1];
            x1[j] -= self.l[j] * x1[j + 1];
        }
        x
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `S = A W^-1 A^T` from `w_k = W^-1 a_k`: the four products `a_i . w_k` in one pass, each
/// summed in order from `-0.0` as [`dot`] (and `Iterator::sum`) does.
fn schur(a: &[Vec<f64>; 2], w: &[Vec<f64>; 2]) -> [[f64; 2]; 2] {
    let mut s = [[-0.0; 2]; 2];
    for (((a0, a1), w0), w1) in a[0].iter().zip(&a[1]).zip(&w[0]).zip(&w[1]) {
        s[0][0] += a0 * w0;
        s[0][1] += a0 * w1;
        s[1][0] += a1 * w0;
        s[1][1] += a1 * w1;
    }
    s
}

fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// The KKT system `[W A^T; A 0]`: `W` symmetric tridiagonal (`diag`, `off`: the Hessian of
/// the Lagrangian, or the discretised second variation), `A` the two constraint rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Kkt {
    /// the diagonal of `W`, `n` entries
    pub diag: Vec<f64>,
    /// the off-diagonal of `W`, `n - 1` entries
    pub off: Vec<f64>,
    /// the two constraint rows, `n` entries each
    pub a: [Vec<f64>; 2],
}

/// A solve of the KKT system with `W + shift I`: the primal part, and the number of
/// negative eigenvalues of the reduced matrix `Z^T (W + shift) Z`.
#[derive(Debug, Clone, PartialEq)]
pub struct KktSolve {
    pub x: Vec<f64>,
    pub neg_reduced: usize,
}

/// `W + shift` factored, with the Schur complement's pieces and the reduced inertia.
struct Factored {
    ldl: Ldl,
    /// `(W + shift)^-1 a_k`
    w: [Vec<f64>; 2],
    /// `S = A (W + shift)^-1 A^T`, its symmetrised off-diagonal and its determinant
    s: [[f64; 2]; 2],
    s01: f64,
    det: f64,
    neg_reduced: usize,
}

impl Kkt {
    /// The KKT system of `W = tridiag(off, diag, off)` and the constraint rows `a`.
    pub fn new(diag: Vec<f64>, off: Vec<f64>, a: [Vec<f64>; 2]) -> Kkt {
        Kkt { diag, off, a }
    }

    /// Factors `W + shift`, forms the Schur complement and counts the reduced inertia;
    /// `None` where `W + shift` or the Schur complement is singular (or not finite).
    fn factor(&self, shift: f64) -> Option<Factored> {
        let ldl = Ldl::new(&self.diag, &self.off, shift)?;
        let w = ldl.solve2([&self.a[0], &self.a[1]]);
        let s = schur(&self.a, &w);
        let s01 = 0.5 * (s[0][1] + s[1][0]);
        let det = s[0][0] * s[1][1] - s01 * s01;
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        // inertia of the reduced matrix: neg(K) = neg(W) + pos(S), and K has the
        // reduced matrix's inertia plus two of each sign (Gould)
        let pos_s = if det < 0.0 {
            1
        } else if s[0][0] + s[1][1] > 0.0 {
            2
        } else {
            0
        };
        let neg_reduced = (ldl.neg + pos_s).checked_sub(2)?;
        Some(Factored {
            ldl,
            w,
            s,
            s01,
            det,
            neg_reduced,
        })
    }

    /// Solves `(W + shift) x + A^T mu = r`, `A x = c`.
    pub fn solve(&self, shift: f64, r: &[f64], c: [f64; 2]) -> Option<KktSolve> {
        let Factored {
            ldl,
            w,
            s,
            s01,
            det,
            neg_reduced,
        } = self.factor(shift)?;
        let u = ldl.solve(r);
        let rhs = [dot(&self.a[0], &u) - c[0], dot(&self.a[1], &u) - c[1]];
        let mu = [
            (rhs[0] * s[1][1] - s01 * rhs[1]) / det,
            (s[0][0] * rhs[1] - s01 * rhs[0]) / det,
        ];
        let x: Vec<f64> = (0..u.len())
            .map(|j| u[j] - mu[0] * w[0][j] - mu[1] * w[1][j])
            .collect();
        x.iter()
            .all(|v| v.is_finite())
            .then_some(KktSolve { x, neg_reduced })
    }

    /// Reduced eigenvalues of `W` below `mu` (`None` where `W - mu` or the Schur
    /// complement is singular).
    pub fn count_below(&self, mu: f64) -> Option<usize> {
        // the solve with r = 0, c = 0 of [`Kkt::solve`] fails only where this does: a
        // finite determinant of S has finite `(W - mu)^-1 a_k`, and x = 0 - 0 w
        self.factor(-mu).map(|f| f.neg_reduced)
    }

    /// The lowest eigenvalue of the reduced Hessian `Z^T W Z` (orthonormal `Z`), by
    /// bisection on the inertia, and, if `vector`, its eigenvector by inverse iteration
    /// (in the null space of `A`, normalised to `max |v| = 1`).
    pub fn lowest(&self, rel: f64, vector: bool) -> Option<(f64, Option<Vec<f64>>)> {
        let n = self.diag.len();
        let (mut lo, mut hi, scale) = self.gershgorin();
        // the bisection keeps count(lo) = 0 < count(hi); a zero pivot (mu exactly an
        // eigenvalue of W) is stepped over
        let count = |mu: f64| {
            self.count_below(mu)
                .or_else(|| self.count_below(mu + 1e-13 * scale))
        };
        for _ in 0..200 {
            if hi - lo <= rel * (lo.abs().max(hi.abs())) + 1e-15 * scale {
                break;
            }
            let mid = 0.5 * (lo + hi);
            if count(mid)? == 0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let lambda = 0.5 * (lo + hi);
        if !vector {
            return Some((lambda, None));
        }
        // inverse iteration from just below the eigenvalue
        let shift = lo - 1e-9 * scale.max(1e-300);
        let mut v: Vec<f64> = (0..n)
            .map(|j| ((j + 1) as f64 * PI / (n + 1) as f64).sin())
            .collect();
        for _ in 0..6 {
            let s = self.solve(-shift, &v, [0.0; 2])?;
            let m = max_abs(&s.x);
            if m == 0.0 {
                return None;
            }
            v = s.x.iter().map(|x| x / m).collect();
        }
        Some((lambda, Some(v)))
    }

    /// Gershgorin bounds of `W`'s spectrum (and by interlacing of the reduced one),
    /// widened by `1e-12` of their scale: `(lo, hi, scale)`.
    fn gershgorin(&self) -> (f64, f64, f64) {
        let n = self.diag.len();
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for j in 0..n {
            let r = if j > 0 { self.off[j - 1].abs() } else { 0.0 }
                + if j + 1 < n { self.off[j].abs() } else { 0.0 };
            lo = lo.min(self.diag[j] - r);
            hi = hi.max(self.diag[j] + r);
        }
        let scale = lo.abs().max(hi.abs());
        lo -= 1e-12 * scale;
        hi += 1e-12 * scale;
        (lo, hi, scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tridiagonal_ldl_solves_and_counts() {
        // [[2, -1, 0], [-1, -1, 1], [0, 1, 3]]: one negative eigenvalue
        let (d, o) = ([2.0, -1.0, 3.0], [-1.0, 1.0]);
        let f = Ldl::new(&d, &o, 0.0).unwrap();
        assert_eq!(f.neg, 1);
        let x = f.solve(&[1.0, 2.0, 3.0]);
        let ax = [
            d[0] * x[0] + o[0] * x[1],
            o[0] * x[0] + d[1] * x[1] + o[1] * x[2],
            o[1] * x[1] + d[2] * x[2],
        ];
        for (a, b) in ax.iter().zip([1.0, 2.0, 3.0]) {
            assert!((a - b).abs() < 1e-14, "{ax:?}");
        }
    }
}
