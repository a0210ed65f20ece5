//! A counting function for the roots of `det A`: the number `N(zeta)` of eigenvalues
//! `zeta_n` of eqn `SLproblem` in `(0, zeta)`, for `zeta > 0`, from the inertia of the
//! discretised constrained form, without integrating any initial-value problem.
//!
//! For `zeta > 0` the form `Q_zeta(phi) = int phi'^2 - zeta int w phi^2` is negative on an
//! eigenfunction `phi_n` exactly when `0 < zeta_n < zeta` (eqn `condfour`), so `N(zeta)` is
//! the Morse index of `Q_zeta` on the perturbations with `phi(0) = phi(l) = 0` and the two
//! constraints (eqns `isoperim`). With second differences on the profile's nodes `Q_zeta`
//! is the symmetric tridiagonal `T = tridiag(-1, 2 - h^2 zeta w_i, -1) / h` and the
//! constraints the columns `G = h (sin theta_i, cos theta_i)`; by the inertia theorem of
//! constrained quadratic forms (Maddocks 1985, or Haynsworth's inertia additivity),
//! `index(T on G^perp) = index(T) - index(G^T T^-1 G)`. `index(T)` is the number of
//! negative pivots of its `L D L^T` factorisation (a Sturm sequence), and the 2 x 2
//! `G^T T^-1 G` comes from two tridiagonal solves with the same factors. All of it costs
//! `O(N)`, is diagonally dominant where the strip is under tension (no exponential growth,
//! unlike shooting), and counts close pairs and tangencies exactly: it is what the scan
//! relies on to know how many roots each interval holds.
//!
//! The discretisation is second order: an eigenvalue `zeta_n` sits `O(h^2)` away from where
//! `N` counts it, which matters only for a root within that distance of an interval end
//! (the scan then subdivides).

use crate::profile::Profile;

/// `N(zeta)`: the number of eigenvalues in `(0, zeta)` (`zeta > 0`), or `None` where the
/// discrete form is singular (an eigenvalue exactly at `zeta`, or a singular constraint
/// matrix).
pub fn count_below(p: &Profile, zeta: f64) -> Option<usize> {
    let n = p.n;
    if n < 3 {
        return None;
    }
    let h = p.h;
    let inv_h = 1.0 / h;
    // T = (1/h) tridiag(-1, 2 - h^2 zeta w_i, -1) on the interior nodes 1..n-1
    let m = n - 1;
    let off = -inv_h;
    let mut d = vec![0.0; m];
    let mut negative: usize = 0;
    for k in 0..m {
        let i = k + 1;
        let diag = (2.0 - h * h * zeta * p.w[i]) * inv_h;
        let dk = if k == 0 {
            diag
        } else {
            diag - off * off / d[k - 1]
        };
        if dk == 0.0 || !dk.is_finite() {
            return None;
        }
        if dk < 0.0 {
            negative += 1;
        }
        d[k] = dk;
    }
    // solve T v = g for g = h sin theta, h cos theta (interior nodes)
    let solve = |g: &dyn Fn(usize) -> f64| -> Vec<f64> {
        let mut y = vec![0.0; m];
        for k in 0..m {
            let rhs = g(k + 1);
            y[k] = if k == 0 {
                rhs
            } else {
                rhs - off / d[k - 1] * y[k - 1]
            };
        }
        // back substitution with L^T (unit diagonal, sub-diagonal off/d_k) and D
        let mut v = vec![0.0; m];
        for k in (0..m).rev() {
            let next = if k + 1 < m { off * v[k + 1] } else { 0.0 };
            v[k] = (y[k] - next) / d[k];
        }
        v
    };
    let gs = |i: usize| h * p.sin_t[i];
    let gc = |i: usize| h * p.cos_t[i];
    let vs = solve(&gs);
    let vc = solve(&gc);
    let mut gam = [[0.0; 2]; 2];
    for k in 0..m {
        let i = k + 1;
        gam[0][0] += gs(i) * vs[k];
        gam[0][1] += gs(i) * vc[k];
        gam[1][0] += gc(i) * vs[k];
        gam[1][1] += gc(i) * vc[k];
    }
    // inertia of the symmetric 2 x 2 (symmetrised against rounding)
    let (a, b, c) = (gam[0][0], 0.5 * (gam[0][1] + gam[1][0]), gam[1][1]);
    let det = a * c - b * b;
    let tr = a + c;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let gamma_negative = if det < 0.0 {
        1
    } else if tr < 0.0 {
        2
    } else {
        0
    };
    negative.checked_sub(gamma_negative)
}
