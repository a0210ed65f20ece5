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
//! `index(T on G^perp) = index(T) - index(G^T T^-1 G)`: the inertia of the bordered
//! matrix `[T G; G^T 0]` ([`Kkt::count_below`], the same algebra the landing's discrete
//! strip uses). `index(T)` is the number of negative pivots of its `L D L^T`
//! factorisation (a Sturm sequence), and the 2 x 2 `G^T T^-1 G` comes from two
//! tridiagonal solves with the same factors. All of it costs `O(N)`, is diagonally
//! dominant where the strip is under tension (no exponential growth, unlike shooting), and
//! counts close pairs and tangencies exactly: it is what the scan relies on to know how
//! many roots each interval holds.
//!
//! On a graded grid ([`crate::grid`]) the same form by linear elements with the mass
//! lumped by the trapezoid rule: `T_ii = 1/h_{i-1} + 1/h_i - zeta m_i w_i`,
//! `T_{i,i+1} = -1/h_i`, `G_i = m_i (sin theta_i, cos theta_i)`, `m_i = (h_{i-1} + h_i)/2`
//! (on a uniform grid exactly the matrices above).
//!
//! The discretisation is second order: an eigenvalue `zeta_n` sits `O(h^2)` away from where
//! `N` counts it, which matters only for a root within that distance of an interval end
//! (the scan then subdivides).

use crate::kkt::Kkt;
use crate::profile::Profile;

/// `N(zeta)`: the number of eigenvalues in `(0, zeta)` (`zeta > 0`), or `None` where the
/// discrete form is singular (an eigenvalue exactly at `zeta`, or a singular constraint
/// matrix).
pub fn count_below(p: &Profile, zeta: f64) -> Option<usize> {
    let n = p.n;
    if n < 3 {
        return None;
    }
    if let Some(s) = &p.s {
        return count_graded(p, s, zeta);
    }
    let h = p.h;
    let inv_h = 1.0 / h;
    // T = (1/h) tridiag(-1, 2 - h^2 zeta w_i, -1) on the interior nodes 1..n-1, the
    // constraints g = (h sin theta_i, h cos theta_i) there
    let m = n - 1;
    let (mut diag, mut gs, mut gc) = (
        Vec::with_capacity(m),
        Vec::with_capacity(m),
        Vec::with_capacity(m),
    );
    for i in 1..n {
        diag.push((2.0 - h * h * zeta * p.w[i]) * inv_h);
        gs.push(h * p.sin_t[i]);
        gc.push(h * p.cos_t[i]);
    }
    let off = vec![-inv_h; m - 1];
    Kkt::new(diag, off, [gs, gc]).count_below(0.0)
}

/// The constrained form at `zeta` on the graded nodes `s`: `(diag, off, constraints)`.
pub(crate) fn graded_form(
    p: &Profile,
    s: &[f64],
    zeta: f64,
) -> (Vec<f64>, Vec<f64>, [Vec<f64>; 2]) {
    let n = p.n;
    let m = n - 1;
    let (mut diag, mut off, mut gs, mut gc) = (
        Vec::with_capacity(m),
        Vec::with_capacity(m - 1),
        Vec::with_capacity(m),
        Vec::with_capacity(m),
    );
    for i in 1..n {
        let (hl, hr) = (s[i] - s[i - 1], s[i + 1] - s[i]);
        let mi = 0.5 * (hl + hr);
        diag.push(1.0 / hl + 1.0 / hr - zeta * mi * p.w[i]);
        if i + 1 < n {
            off.push(-1.0 / hr);
        }
        gs.push(mi * p.sin_t[i]);
        gc.push(mi * p.cos_t[i]);
    }
    (diag, off, [gs, gc])
}

/// [`count_below`] on a graded grid.
fn count_graded(p: &Profile, s: &[f64], zeta: f64) -> Option<usize> {
    let (diag, off, g) = graded_form(p, s, zeta);
    Kkt::new(diag, off, g).count_below(0.0)
}
