//! The critical condition solved directly: at a snap the end-condition system (eqn
//! `sistPOSnoflex`) is singular in the shape's parameters, `det J(beta, v; tau) = 0` with
//! `J` the Jacobian of the residual in `(beta, v)` (a fold of the response, or the
//! symmetric bifurcation at `theta_A = 0`: both are where `det A(1)` vanishes, a null
//! perturbation keeping the ends). Newton on `(r_0, r_1, det J)` in `(beta, v, tau)` from
//! a state next to it, the `tau`-column and the derivatives of `det J` by central
//! differences. The independent check of the bisection of [`crate::follow_branch`]; and whether a
//! critical point is a regular fold of the path or a bifurcation (Sect. 4.3,
//! [`regular_fold`]).

use crate::critical_edge::{edge_cos, edge_critical_point, loop_at_clamp};
use crate::path::Path;
use snaprs_elastica::Shape;

/// `(r_0, r_1, det J)` of the shape of `family` at `(beta, v)` through `path.at(tau)`, with
/// `det J` scaled by the squared Frobenius norm of `J` (dimensionless, and smooth through
/// a symmetric bifurcation, where a whole column of `J` vanishes).
fn critical_residual(path: &Path, base: &Shape, x: [f64; 3]) -> Option<([f64; 3], Shape)> {
    let sh = Shape::at(base.family, path.at(x[2]), x[0], x[1]).ok()?;
    let r = sh.residual();
    let j = sh.jacobian_v();
    let frob2 = j[0][0] * j[0][0] + j[0][1] * j[0][1] + j[1][0] * j[1][0] + j[1][1] * j[1][1];
    let det = (j[0][0] * j[1][1] - j[0][1] * j[1][0]) / frob2;
    let f = [r[0], r[1], det];
    f.iter().all(|v| v.is_finite()).then_some((f, sh))
}

/// Tolerance on `|(r_0, r_1)|_inf` and on the scaled `det J` at the critical point.
pub const CRITICAL_TOL: f64 = 1e-12;

/// The critical point next to `near` (an equilibrium at `path.at(tau)`): `(tau*, shape)`,
/// or `None` if Newton does not converge (or leaves `[0, 1]`).
///
/// A fold is a regular root of `(r_0, r_1, det J)`. A symmetric bifurcation (`theta_A = 0`,
/// the symmetric shape with `beta = theta_A`) is not: there the extended system is itself
/// singular, and the symmetric branch is solved with `beta` held, `(r_0, det J)` in
/// `(v, tau)` (`r_1` vanishes by symmetry, and is checked).
///
/// Where `near` is a tight loop next to the edge of its window and the edge is degenerate
/// (the loop leaving a clamp), the critical point is the state on the edge
/// ([`edge_critical_point`]), tried first: there `det J / |J|_F^2` vanishes spuriously.
pub fn critical_point(path: &Path, near: &Shape, tau: f64) -> Option<(f64, Shape)> {
    if let Some(c) = edge_critical_point(path, near, tau) {
        return Some(c);
    }
    solve(path, near, [near.beta, near.v, tau], false)
        .or_else(|| solve(path, near, [near.beta, near.v, tau], true))
        .filter(|(_, sh)| {
            let r = sh.residual();
            r[0].abs().max(r[1].abs()) <= 1e3 * CRITICAL_TOL
        })
}

/// Newton on the critical condition from `x = (beta, v, tau)`; with `hold_beta`, on
/// `(r_0, det J)` in `(v, tau)`.
fn solve(path: &Path, near: &Shape, x0: [f64; 3], hold_beta: bool) -> Option<(f64, Shape)> {
    let mut x = x0;
    // the equations and unknowns solved: all three, or (r_0, det J) in (v, tau)
    let (eqs, unknowns): (&[usize], &[usize]) = if hold_beta {
        (&[0, 2], &[1, 2])
    } else {
        (&[0, 1, 2], &[0, 1, 2])
    };
    let (mut f, mut sh) = critical_residual(path, near, x)?;
    for _ in 0..60 {
        let norm = eqs.iter().fold(0.0f64, |m, &i| m.max(f[i].abs()));
        if norm <= CRITICAL_TOL {
            return Some((x[2], sh));
        }
        // central differences, one column per unknown
        let hs = [1e-7 * (1.0 + x[0].abs()), 1e-7 * (1.0 + x[1].abs()), 1e-8];
        let mut jac = [[0.0; 3]; 3];
        for (ci, &c) in unknowns.iter().enumerate() {
            let (mut xp, mut xm) = (x, x);
            xp[c] += hs[c];
            xm[c] -= hs[c];
            let (fp, _) = critical_residual(path, near, xp)?;
            let (fm, _) = critical_residual(path, near, xm)?;
            for (ri, &r) in eqs.iter().enumerate() {
                jac[ri][ci] = (fp[r] - fm[r]) / (2.0 * hs[c]);
            }
        }
        let mut rhs = [0.0; 3];
        for (ri, &r) in eqs.iter().enumerate() {
            rhs[ri] = -f[r];
        }
        let step = if hold_beta {
            solve2(
                [[jac[0][0], jac[0][1]], [jac[1][0], jac[1][1]]],
                [rhs[0], rhs[1]],
            )
            .map(|d| [d[0], d[1], 0.0])
        } else {
            solve3(jac, rhs)
        }?;
        let mut dx = [0.0; 3];
        for (ci, &c) in unknowns.iter().enumerate() {
            dx[c] = step[ci];
        }
        // damped: halve until the residual decreases
        let mut t = 1.0;
        let mut next = None;
        for _ in 0..30 {
            let xn = [x[0] + t * dx[0], x[1] + t * dx[1], x[2] + t * dx[2]];
            if let Some((fn_, shn)) = critical_residual(path, near, xn) {
                let nn = eqs.iter().fold(0.0f64, |m, &i| m.max(fn_[i].abs()));
                if nn < norm {
                    next = Some((xn, fn_, shn));
                    break;
                }
            }
            t *= 0.5;
        }
        let (xn, fn_, shn) = next?;
        let tiny = (0..3).all(|c| (xn[c] - x[c]).abs() <= 1e-15 * (1.0 + x[c].abs()));
        x = xn;
        f = fn_;
        sh = shn;
        if !(0.0..=1.0).contains(&x[2]) {
            return None;
        }
        if tiny {
            let norm = eqs.iter().fold(0.0f64, |m, &i| m.max(f[i].abs()));
            return (norm <= 1e3 * CRITICAL_TOL).then_some((x[2], sh));
        }
    }
    None
}

/// Whether the critical point `crit` (at `tc`) is a regular fold of the path: the
/// Jacobian `J` of the end conditions in `(beta, v)` is singular there but the path's
/// direction `dr/dtau` is not in its range (the extended matrix `[J | dr/dtau]` has full
/// rank), so no other branch passes through it. At a bifurcation (the symmetric one at
/// `theta_A = 0`, the red spots) `dr/dtau` lies in the range of `J`.
pub fn regular_fold(path: &Path, crit: &Shape, tc: f64) -> bool {
    let h = 1e-7;
    let r = |t: f64| {
        Shape::at(crit.family, path.at(t.clamp(0.0, 1.0)), crit.beta, crit.v)
            .ok()
            .map(|s| s.residual())
    };
    let (Some(rp), Some(rm)) = (r(tc + h), r(tc - h)) else {
        return false;
    };
    let rt = [(rp[0] - rm[0]) / (2.0 * h), (rp[1] - rm[1]) / (2.0 * h)];
    let mut j = crit.jacobian_v();
    if loop_at_clamp(crit) {
        // a loop leaving a clamp: J in the end amplitude for beta (regular at the edge)
        let c = edge_cos(crit);
        j[0][0] *= c;
        j[1][0] *= c;
    }
    // the larger column of J spans its range
    let (c0, c1) = ([j[0][0], j[1][0]], [j[0][1], j[1][1]]);
    let col = if c0[0].hypot(c0[1]) >= c1[0].hypot(c1[1]) {
        c0
    } else {
        c1
    };
    let (nc, nt) = (col[0].hypot(col[1]), rt[0].hypot(rt[1]));
    if !(nc > 0.0 && nt > 0.0 && nc.is_finite() && nt.is_finite()) {
        return false;
    }
    // the sine of the angle between dr/dtau and the range of J
    ((col[0] * rt[1] - col[1] * rt[0]) / (nc * nt)).abs() > REGULAR_FOLD
}

/// Sine of the angle between `dr/dtau` and the range of `J` above which a critical point
/// is a regular fold.
const REGULAR_FOLD: f64 = 1e-3;

/// `a x = b` for a 2 x 2 system (Cramer).
fn solve2(a: [[f64; 2]; 2], b: [f64; 2]) -> Option<[f64; 2]> {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    let x = [
        (b[0] * a[1][1] - a[0][1] * b[1]) / det,
        (a[0][0] * b[1] - b[0] * a[1][0]) / det,
    ];
    (det != 0.0 && x.iter().all(|v| v.is_finite())).then_some(x)
}

/// `a x = b` by Gaussian elimination with partial pivoting.
pub(crate) fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> Option<[f64; 3]> {
    for c in 0..3 {
        let p = (c..3).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c] == 0.0 || !a[p][c].is_finite() {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        let pivot = a[c];
        for r in c + 1..3 {
            let f = a[r][c] / pivot[c];
            for (ark, pk) in a[r].iter_mut().zip(pivot).skip(c) {
                *ark -= f * pk;
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; 3];
    for c in (0..3).rev() {
        let s: f64 = (c + 1..3).map(|k| a[c][k] * x[k]).sum();
        x[c] = (b[c] - s) / a[c][c];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gaussian_elimination() {
        // 2y + z = 5, x + y = 3, 3x + z = 6: (1.4, 1.6, 1.8), the first pivot needs a swap
        let a = [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]];
        let x = solve3(a, [5.0, 3.0, 6.0]).unwrap();
        for (xi, want) in x.iter().zip([1.4, 1.6, 1.8]) {
            assert!((xi - want).abs() < 1e-14, "{x:?}");
        }
        assert!(solve3(
            [[1.0, 2.0, 0.0], [2.0, 4.0, 0.0], [0.0, 0.0, 1.0]],
            [1.0; 3]
        )
        .is_none());
    }
}
