//! The orthonormalisation of the three Numerov solutions of eqn `solveeq2` (see
//! [`integrate`](super::integrate)): `V -> V R^-1` by Gram-Schmidt through the Cholesky
//! factor of `G = V^T V`, and `dV -> (dV - V R^-1 dR) R^-1` for their `zeta`-derivatives.
//! All of it on the `3 x 3` triangles only (`G`, `dG` symmetric, `R^-1` upper): ~250
//! floating-point operations with the derivatives, ~100 without.

// 3 x 3 triangular kernels read best with explicit indices
#![allow(clippy::needless_range_loop)]

use super::numerov::Column;

/// A `3 x 3` matrix, rows first.
pub(super) type M3 = [[f64; 3]; 3];

/// `V -> V R^-1` and, with `DERIV`, `dV -> (dV - V R^-1 dR) R^-1` (see
/// [`integrate`](super::integrate)), the inner product weighting the Simpson sums by `h/3`
/// (so that they count like integrals). Returns `R^-1` (`None`: the columns were left as
/// they are, a degenerate Gram matrix, which cannot happen for independent solutions).
pub(super) fn orthonormalise<const DERIV: bool>(
    v: &mut [Column; 3],
    dv: &mut [Column; 3],
    h: f64,
) -> Option<M3> {
    let k2 = (h / 3.0) * (h / 3.0);
    let wdot = |x: &Column, y: &Column| -> f64 {
        x[0] * y[0] + x[1] * y[1] + x[2] * y[2] + x[3] * y[3] + k2 * (x[4] * y[4] + x[5] * y[5])
    };
    let mut gm = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in a..3 {
            gm[a][b] = wdot(&v[a], &v[b]);
        }
    }
    let r = cholesky(&gm)?;
    let ri = upper_inverse(&r);
    // new columns: V R^-1 (column j of the new basis = sum_{k <= j} V_k ri[k][j])
    let mut nv: [Column; 3] = [[0.0; 6]; 3];
    for j in 0..3 {
        for c in 0..6 {
            let mut s = v[0][c] * ri[0][j];
            for k in 1..=j {
                s += v[k][c] * ri[k][j];
            }
            nv[j][c] = s;
        }
    }
    if DERIV {
        // dG (symmetric), U = dR R^-1 the upper part of R^-T dG R^-1 with half its
        // diagonal, dV_new = dV R^-1 - V_new U
        let mut dg = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in a..3 {
                let x = wdot(&dv[a], &v[b]) + wdot(&v[a], &dv[b]);
                dg[a][b] = x;
                dg[b][a] = x;
            }
        }
        let u = d_r(&ri, &dg);
        let mut ndv: [Column; 3] = [[0.0; 6]; 3];
        for j in 0..3 {
            for c in 0..6 {
                let mut s = 0.0;
                for k in 0..=j {
                    s += dv[k][c] * ri[k][j] - nv[k][c] * u[k][j];
                }
                ndv[j][c] = s;
            }
        }
        *dv = ndv;
    }
    *v = nv;
    Some(ri)
}

/// Cholesky `G = R^T R` (`R` upper, positive diagonal) from the upper triangle of `G`,
/// `None` if `G` is not positive definite.
fn cholesky(gm: &M3) -> Option<M3> {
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
fn upper_inverse(r: &M3) -> M3 {
    let mut ri = [[0.0; 3]; 3];
    for i in (0..3).rev() {
        ri[i][i] = 1.0 / r[i][i];
        for j in i + 1..3 {
            let mut sum = 0.0;
            for k in i + 1..=j {
                sum += r[i][k] * ri[k][j];
            }
            ri[i][j] = -sum * ri[i][i];
        }
    }
    ri
}

/// `U = dR R^-1`: the upper part of `X = R^-T dG R^-1` with half its diagonal (`R^-1`
/// upper: `M = dG R^-1` has `M[c][b] = sum_{d <= b} dG[c][d] ri[d][b]`, and
/// `X[a][b] = sum_{c <= a} ri[c][a] M[c][b]`).
fn d_r(ri: &M3, dg: &M3) -> M3 {
    let mut m = [[0.0; 3]; 3];
    for c in 0..3 {
        for b in 0..3 {
            let mut s = 0.0;
            for d in 0..=b {
                s += dg[c][d] * ri[d][b];
            }
            m[c][b] = s;
        }
    }
    let mut u = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in a..3 {
            let mut s = 0.0;
            for c in 0..=a {
                s += ri[c][a] * m[c][b];
            }
            u[a][b] = if a == b { 0.5 * s } else { s };
        }
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The new columns are orthonormal in the weighted product, span the old ones
    /// (`V = V_new R`), and the derivative map is that of `V -> V R^-1` (a finite
    /// difference of it).
    #[test]
    fn orthonormal_columns_and_their_derivative() {
        let h = 0.01;
        let base: [Column; 3] = [
            [0.3, 1.2, -0.4, 0.7, 20.0, -3.0],
            [1.1, -0.2, 0.5, 0.1, 4.0, 9.0],
            [-0.6, 0.9, 1.3, -1.0, 7.0, 2.0],
        ];
        let dir: [Column; 3] = [
            [0.2, -0.1, 0.3, 0.0, 5.0, 1.0],
            [-0.4, 0.6, 0.1, 0.2, -2.0, 3.0],
            [0.1, 0.2, -0.3, 0.5, 1.0, -4.0],
        ];
        let (mut v, mut dv) = (base, dir);
        orthonormalise::<true>(&mut v, &mut dv, h).unwrap();
        let k2 = (h / 3.0) * (h / 3.0);
        let w = [1.0, 1.0, 1.0, 1.0, k2, k2];
        for a in 0..3 {
            for b in 0..3 {
                let g: f64 = (0..6).map(|c| w[c] * v[a][c] * v[b][c]).sum();
                let want = if a == b { 1.0 } else { 0.0 };
                assert!((g - want).abs() < 1e-12, "G[{a}][{b}] = {g}");
            }
        }
        // central difference of the map along dir
        let eps = 1e-6;
        let moved = |t: f64| {
            let mut x = base;
            for j in 0..3 {
                for c in 0..6 {
                    x[j][c] += t * dir[j][c];
                }
            }
            let mut dx = [[0.0; 6]; 3];
            orthonormalise::<false>(&mut x, &mut dx, h).unwrap();
            x
        };
        let (p, m) = (moved(eps), moved(-eps));
        for j in 0..3 {
            for c in 0..6 {
                let fd = (p[j][c] - m[j][c]) / (2.0 * eps);
                assert!(
                    (fd - dv[j][c]).abs() < 1e-6 * (1.0 + fd.abs()),
                    "{j} {c}: {fd} {}",
                    dv[j][c]
                );
            }
        }
    }
}
