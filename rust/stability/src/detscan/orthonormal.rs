//! The orthonormalisation of the three Numerov solutions of eqn `solveeq2` (see
//! [`integrate`](super::integrate)): `V -> V R^-1` by Gram-Schmidt through the Cholesky
//! factor of `G = V^T V`, and `dV -> (dV - V R^-1 dR) R^-1` for their `zeta`-derivatives.

// 3 x 3 triangular kernels read best with explicit indices
#![allow(clippy::needless_range_loop)]

use super::numerov::Column;

/// `V -> V R^-1` and `dV -> (dV - V R^-1 dR) R^-1` (see [`integrate`](super::integrate)),
/// the inner product weighting the Simpson sums by `h/3` (so that they count like
/// integrals).
pub(super) fn orthonormalise(
    v: &mut [Column; 3],
    dv: &mut [Column; 3],
    h: f64,
    paths: Option<&mut [Vec<f64>; 3]>,
) {
    let (gm, dg) = gram(v, dv, h);
    let Some(r) = cholesky(&gm) else {
        return; // degenerate (cannot happen for independent solutions)
    };
    let ri = upper_inverse(&r);
    let u = d_r(&ri, &dg);
    let (nv, ndv) = new_columns(v, dv, &ri, &u);
    *v = nv;
    *dv = ndv;
    if let Some(ps) = paths {
        let len = ps[0].len();
        for i in 0..len {
            let old = [ps[0][i], ps[1][i], ps[2][i]];
            for j in 0..3 {
                ps[j][i] = (0..=j).map(|k| old[k] * ri[k][j]).sum();
            }
        }
    }
}

/// The Gram matrix `G = V^T V` and its derivative.
fn gram(v: &[Column; 3], dv: &[Column; 3], h: f64) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
    let wts = [1.0, 1.0, 1.0, 1.0, h / 3.0, h / 3.0];
    let dot =
        |x: &Column, y: &Column| -> f64 { (0..6).map(|k| wts[k] * wts[k] * x[k] * y[k]).sum() };
    // Gram matrix and its derivative
    let mut gm = [[0.0; 3]; 3];
    let mut dg = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            gm[a][b] = dot(&v[a], &v[b]);
            dg[a][b] = dot(&dv[a], &v[b]) + dot(&v[a], &dv[b]);
        }
    }
    (gm, dg)
}

/// Cholesky `G = R^T R` (`R` upper, positive diagonal), `None` if `G` is not positive
/// definite.
fn cholesky(gm: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let mut r = [[0.0; 3]; 3];
    for j in 0..3 {
        for i in 0..=j {
            let mut sum = gm[i][j];
            for k in 0..i {
                sum -= r[k][i] * r[k][j];
            }
            if i == j {
                if sum.is_nan() || sum <= 0.0 {
                    return None;
                }
                r[i][i] = sum.sqrt();
            } else {
                r[i][j] = sum / r[i][i];
            }
        }
    }
    Some(r)
}

/// `R^-1` (upper).
fn upper_inverse(r: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut ri = [[0.0; 3]; 3];
    for i in (0..3).rev() {
        ri[i][i] = 1.0 / r[i][i];
        for j in i + 1..3 {
            let mut sum = 0.0;
            for k in i + 1..=j {
                sum += r[i][k] * ri[k][j];
            }
            ri[i][j] = -sum / r[i][i];
        }
    }
    ri
}

/// `U = dR R^-1`: the upper part of `X = R^-T dG R^-1` with half its diagonal.
fn d_r(ri: &[[f64; 3]; 3], dg: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut x = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            let mut sum = 0.0;
            for c in 0..3 {
                for d in 0..3 {
                    sum += ri[c][a] * dg[c][d] * ri[d][b];
                }
            }
            x[a][b] = sum;
        }
    }
    let mut u = [[0.0; 3]; 3];
    for a in 0..3 {
        u[a][a] = 0.5 * x[a][a];
        for b in a + 1..3 {
            u[a][b] = x[a][b];
        }
    }
    u
}

/// The new columns `V R^-1` and their derivatives `dV R^-1 - V_new U`.
fn new_columns(
    v: &[Column; 3],
    dv: &[Column; 3],
    ri: &[[f64; 3]; 3],
    u: &[[f64; 3]; 3],
) -> ([Column; 3], [Column; 3]) {
    // new columns: V R^-1 (column j of the new basis = sum_k V_k ri[k][j])
    let mut nv: [Column; 3] = [[0.0; 6]; 3];
    for j in 0..3 {
        for k in 0..=j {
            for c in 0..6 {
                nv[j][c] += v[k][c] * ri[k][j];
            }
        }
    }
    // dV_new = (dV - V_new dR) R^-1 = dV R^-1 - V_new U
    let mut ndv: [Column; 3] = [[0.0; 6]; 3];
    for j in 0..3 {
        for c in 0..6 {
            let mut sum = 0.0;
            for k in 0..=j {
                sum += dv[k][c] * ri[k][j];
            }
            for k in 0..=j {
                sum -= nv[k][c] * u[k][j];
            }
            ndv[j][c] = sum;
        }
    }
    (nv, ndv)
}
