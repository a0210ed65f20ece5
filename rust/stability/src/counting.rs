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

use crate::profile::Profile;

/// `N(zeta)`: the number of eigenvalues in `(0, zeta)` (`zeta > 0`), or `None` where the
/// discrete form is singular (an eigenvalue exactly at `zeta`, or a singular constraint
/// matrix).
///
/// The form is `h T = tridiag(-1, 2 - h^2 zeta w_i, -1)` with the constraints `G / h =
/// (sin theta_i, cos theta_i)` (positive multiples of `T` and `G`: the same inertia), in
/// one pass ([`constrained_index`]).
pub fn count_below(p: &Profile, zeta: f64) -> Option<usize> {
    let n = p.n;
    if n < 3 {
        return None;
    }
    if let Some(s) = &p.s {
        return count_graded(p, s, zeta);
    }
    let hhz = p.h * p.h * zeta;
    // the interior nodes 1..n-1
    let (w, st, ct) = (&p.w[1..n], &p.sin_t[1..n], &p.cos_t[1..n]);
    constrained_index(
        n - 1,
        |j| (-hhz).mul_add(w[j], 2.0),
        |_| -1.0,
        |j| (st[j], ct[j]),
    )
}

/// The index of the symmetric tridiagonal form `T` (diagonal `diag(j)`, `off(j)` between
/// `j` and `j + 1`, `j < m`) on the null space of the two constraint rows `g(j)`: by the
/// inertia of the bordered matrix `[T G; G^T 0]`, `neg(T) + pos(S) - 2` with `S = G^T
/// T^-1 G` ([`crate::kkt`]), in one pass without storing anything: the pivots `p_j` of
/// `T = L D L^T` count `neg(T)`, and `S = (L^-1 G)^T D^-1 (L^-1 G)` needs only the forward
/// substitution `y_j = g_j - l_{j-1} y_{j-1}`, `S += y_j y_j^T / p_j` (the same `S` as the
/// two solves of [`crate::Kkt::count_below`], another rounding). `None` at a zero or
/// non-finite pivot or a singular `S`.
pub(crate) fn constrained_index(
    m: usize,
    diag: impl Fn(usize) -> f64,
    off: impl Fn(usize) -> f64,
    g: impl Fn(usize) -> (f64, f64),
) -> Option<usize> {
    if m == 0 {
        return None;
    }
    let mut neg = 0usize;
    let (mut s00, mut s01, mut s11) = (0.0f64, 0.0f64, 0.0f64);
    let mut piv = diag(0);
    let (mut ys, mut yc) = g(0);
    for j in 0..m {
        if piv == 0.0 || !piv.is_finite() {
            return None;
        }
        neg += usize::from(piv < 0.0);
        let r = 1.0 / piv;
        let (rs, rc) = (r * ys, r * yc);
        s00 = rs.mul_add(ys, s00);
        s01 = rs.mul_add(yc, s01);
        s11 = rc.mul_add(yc, s11);
        if j + 1 == m {
            break;
        }
        let e = off(j);
        let l = e * r;
        piv = (-l).mul_add(e, diag(j + 1));
        let (gs, gc) = g(j + 1);
        ys = (-l).mul_add(ys, gs);
        yc = (-l).mul_add(yc, gc);
    }
    let det = s00.mul_add(s11, -s01 * s01);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    // inertia of the reduced form: neg(K) = neg(T) + pos(S), and K has the reduced
    // form's inertia plus two eigenvalues of each sign
    let pos_s = if det < 0.0 {
        1
    } else if s00 + s11 > 0.0 {
        2
    } else {
        0
    };
    (neg + pos_s).checked_sub(2)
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

/// [`count_below`] on a graded grid: the form of [`graded_form`], in one pass.
fn count_graded(p: &Profile, s: &[f64], zeta: f64) -> Option<usize> {
    let n = p.n;
    let node = |j: usize| {
        // interior node i = j + 1
        let i = j + 1;
        let (hl, hr) = (s[i] - s[i - 1], s[i + 1] - s[i]);
        (hl, hr, 0.5 * (hl + hr))
    };
    constrained_index(
        n - 1,
        |j| {
            let (hl, hr, mi) = node(j);
            1.0 / hl + 1.0 / hr - zeta * mi * p.w[j + 1]
        },
        |j| -1.0 / (s[j + 2] - s[j + 1]),
        |j| {
            let mi = node(j).2;
            (mi * p.sin_t[j + 1], mi * p.cos_t[j + 1])
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kkt::Kkt;
    use snaprs_elastica::{Ends, Family, Shape};

    /// The one-pass count is the bordered matrix's ([`Kkt::count_below`]) on the same form,
    /// on a uniform and a graded grid, across the eigenvalues.
    #[test]
    fn one_pass_count_is_the_bordered_matrix_inertia() {
        let ends = Ends::new(0.6, -0.4, 0.9).unwrap();
        let mut checked = 0;
        for (family, beta, v) in [
            (Family::Inflectional { m: 2, p: 1 }, 0.3, 0.4),
            (Family::Inflectional { m: 1, p: 0 }, -0.2, 2.0),
            (Family::NonInflectional, 1.1, 3.0),
        ] {
            let Ok(sh) = Shape::at(family, ends, beta, v) else {
                continue;
            };
            let p = Profile::new(&sh, None).unwrap();
            let nodes: Vec<f64> = (0..=200).map(|i| (i as f64 / 200.0).powf(1.3)).collect();
            let g = Profile::at_nodes(&sh, nodes).unwrap();
            for k in 1..400 {
                let zeta = 0.01 * k as f64 * (1.0 + 0.1 * k as f64);
                // the uniform form as Kkt holds it: T = tridiag(-1, 2 - h^2 zeta w, -1) / h
                let (h, n) = (p.h, p.n);
                let diag: Vec<f64> = (1..n).map(|i| (2.0 - h * h * zeta * p.w[i]) / h).collect();
                let off = vec![-1.0 / h; n - 2];
                let gs: Vec<f64> = (1..n).map(|i| h * p.sin_t[i]).collect();
                let gc: Vec<f64> = (1..n).map(|i| h * p.cos_t[i]).collect();
                let want = Kkt::new(diag, off, [gs, gc]).count_below(0.0);
                assert_eq!(count_below(&p, zeta), want, "{family:?} zeta={zeta}");
                let (d, o, gg) = graded_form(&g, g.s.as_ref().unwrap(), zeta);
                let want = Kkt::new(d, o, gg).count_below(0.0);
                assert_eq!(count_below(&g, zeta), want, "graded {family:?} zeta={zeta}");
                checked += usize::from(want.is_some_and(|c| c > 0));
            }
        }
        assert!(checked > 300, "{checked}");
    }
}
