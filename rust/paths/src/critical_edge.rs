//! The critical condition where the snapping state is a tight loop leaving a clamp (paper
//! Sect. 4.1, type 2 at `d >~ 0.8`): next to the separatrix (`k -> 1`) the branch ends on
//! the edge of its family's window, the end `e` nearest its inflection (`|sin chi_e| = k`,
//! null end moment: a grey line). There the Jacobian `J` of eqn `sistPOSnoflex` in
//! `(beta, v)` blows up (`d/d beta ~ 1/cos omega_e`) while `det J` stays bounded (moving
//! the loop along the strip and lengthening its tails change the residual alike), so in a
//! parametrisation regular at the edge (the end amplitude `omega_e` for `beta`) the
//! Jacobian is singular exactly on the edge: the critical state is the state on the edge
//! that meets the end conditions. It is solved as such, by Newton on `(r_0, r_1)` in
//! `(v, tau)` with `beta` on the edge (`cos chi_e = k'`, `sin chi_e = +-k`), and accepted
//! where `det J` in `(beta, v)` indeed stays bounded towards the edge (a degenerate edge,
//! not an ordinary grey-line crossing, where `det J ~ 1/cos omega_e` and the branch goes
//! on in the neighbouring family).

use crate::path::Path;
use snaprs_elastica::bracket::v_min;
use snaprs_elastica::{Family, Shape};
use std::f64::consts::PI;

/// Below this `|cos omega_e|` of the starting state the edge is tried.
const NEAR_EDGE: f64 = 1e-2;

/// Smallest `v` where the edge is degenerate (the loop's tails exponentially straight).
const V_LOOP: f64 = 6.0;

/// The end of `sh` nearest its inflection: `(0 or 1, chi_e, |cos omega_e|)`.
fn binding_end(sh: &Shape) -> (usize, f64, f64) {
    let chi = [
        0.5 * (sh.ends.theta_0 - sh.beta),
        0.5 * (sh.ends.theta_l - sh.beta),
    ];
    let kc = sh.modulus.kc();
    let cosw = |c: f64| {
        let ca = c.cos().abs();
        ((ca - kc).max(0.0) * (ca + kc)).sqrt() / sh.k
    };
    let (c0, cl) = (cosw(chi[0]), cosw(chi[1]));
    if c0 <= cl {
        (0, chi[0], c0)
    } else {
        (1, chi[1], cl)
    }
}

/// Whether `det J` in `(beta, v)` stays bounded towards the edge of end `e` (degenerate:
/// the critical point is on the edge) rather than growing like `1/cos omega_e` (an ordinary
/// grey-line crossing): compared at two states at `v` inside the window, with
/// `cos omega_e` of `1e-4` and `4e-4`.
fn degenerate(edge: &Shape, e: usize) -> bool {
    let (_, chi_e, _) = binding_end(edge);
    let (k, kc) = (edge.k, edge.modulus.kc());
    let det_at = |cw: f64| -> Option<f64> {
        // |cos chi| = sqrt(k'^2 + k^2 cos^2 omega), chi moved inwards from the edge
        let ca = kc.hypot(k * cw);
        let (s, c) = chi_e.sin_cos();
        let chi0 = (s.signum() * (1.0 - ca * ca).sqrt()).atan2(c.signum() * ca);
        let chi = chi0 + 2.0 * PI * ((chi_e - chi0) / (2.0 * PI)).round();
        let theta = if e == 0 {
            edge.ends.theta_0
        } else {
            edge.ends.theta_l
        };
        let sh = Shape::at(edge.family, edge.ends, theta - 2.0 * chi, edge.v).ok()?;
        let j = sh.jacobian_v();
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        det.is_finite().then_some(det.abs())
    };
    match (det_at(1e-4), det_at(4e-4)) {
        // generic: the ratio is 4; bounded: 1
        (Some(a), Some(b)) => b > 0.0 && a / b < 2.0,
        _ => false,
    }
}

/// The state of `family` on the window edge of end `e` at `v` and `path.at(tau)`, `chi_e`
/// taken on the branch of `chi_ref` (same signs of `sin`, `cos`, nearest period).
fn on_edge(path: &Path, family: Family, e: usize, chi_ref: f64, v: f64, tau: f64) -> Option<Shape> {
    if !(v > 0.0 && v.is_finite()) {
        return None;
    }
    let ends = path.at(tau);
    let (k, kc) = (v.tanh(), 1.0 / v.cosh());
    let (s, c) = chi_ref.sin_cos();
    let chi0 = (s.signum() * k).atan2(c.signum() * kc);
    let chi = chi0 + 2.0 * PI * ((chi_ref - chi0) / (2.0 * PI)).round();
    let theta = if e == 0 { ends.theta_0 } else { ends.theta_l };
    let beta = theta - 2.0 * chi;
    // v as the window check evaluates the edge (to an ulp of the rounded beta)
    let ve = v_min(ends, beta);
    let sh = Shape::at(family, ends, beta, ve).ok()?;
    (binding_end(&sh).0 == e).then_some(sh)
}

/// The critical point on the window edge next to `near` (at `tau`): a tight loop leaving
/// a clamp (see the module docs), solved by Newton on `(r_0, r_1)` in `(v, tau)` with the
/// state on the edge; None where `near` is not next to such an edge, the edge there is an
/// ordinary grey-line crossing, or Newton does not converge.
pub fn edge_critical_point(path: &Path, near: &Shape, tau: f64) -> Option<(f64, Shape)> {
    if !matches!(near.family, Family::Inflectional { .. }) || near.v < V_LOOP {
        return None;
    }
    let (e, chi_ref, cw) = binding_end(near);
    if cw > NEAR_EDGE || !degenerate(near, e) {
        return None;
    }
    let eval = |x: [f64; 2]| -> Option<([f64; 2], Shape)> {
        let sh = on_edge(path, near.family, e, chi_ref, x[0], x[1])?;
        let r = sh.residual();
        (r[0].is_finite() && r[1].is_finite()).then_some((r, sh))
    };
    let norm = |r: [f64; 2]| r[0].abs().max(r[1].abs());
    let mut x = [near.v, tau];
    let (mut r, mut sh) = eval(x)?;
    for _ in 0..60 {
        let rn = norm(r);
        if rn <= EDGE_TOL {
            break;
        }
        let hs = [1e-6 * x[0], 1e-8];
        let mut jac = [[0.0; 2]; 2];
        for c in 0..2 {
            let (mut xp, mut xm) = (x, x);
            xp[c] += hs[c];
            xm[c] -= hs[c];
            let (rp, _) = eval(xp)?;
            let (rm, _) = eval(xm)?;
            for i in 0..2 {
                jac[i][c] = (rp[i] - rm[i]) / (2.0 * hs[c]);
            }
        }
        let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
        if !(det.is_finite() && det != 0.0) {
            return None;
        }
        let dx = [
            -(r[0] * jac[1][1] - jac[0][1] * r[1]) / det,
            -(jac[0][0] * r[1] - r[0] * jac[1][0]) / det,
        ];
        let mut t = 1.0;
        let mut next = None;
        for _ in 0..30 {
            let xn = [x[0] + t * dx[0], x[1] + t * dx[1]];
            if let Some((rn2, shn)) = eval(xn) {
                if norm(rn2) < rn {
                    next = Some((xn, rn2, shn));
                    break;
                }
            }
            t *= 0.5;
        }
        // at the floor of rounding (the edge's beta to an ulp) no step decreases it
        let Some((xn, rn2, shn)) = next else {
            break;
        };
        x = xn;
        r = rn2;
        sh = shn;
        if !(0.0..=1.0).contains(&x[1]) {
            return None;
        }
    }
    (norm(r) <= 1e3 * EDGE_TOL && (x[1] - tau).abs() < MAX_REACH).then_some((x[1], sh))
}

/// Whether `sh` is a tight loop with an end next to its inflection: where the critical
/// point of [`edge_critical_point`] lies.
pub fn loop_at_clamp(sh: &Shape) -> bool {
    matches!(sh.family, Family::Inflectional { .. })
        && sh.v >= V_LOOP
        && binding_end(sh).2 <= AT_CLAMP
}

/// `|cos omega_e|` below which a critical state is a loop leaving the clamp.
const AT_CLAMP: f64 = 1e-4;

/// Tolerance on `|(r_0, r_1)|_inf` at the edge state.
const EDGE_TOL: f64 = 1e-12;

/// Farthest in `tau` from the starting state an edge solution is accepted.
const MAX_REACH: f64 = 0.1;
