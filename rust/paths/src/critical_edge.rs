//! The critical condition where the snapping state is a tight loop leaving a clamp (paper
//! Sect. 4.1, type 2 at `d >~ 0.8`, eqn `sistPOSnoflex`): next to the separatrix (`k ->
//! 1`, `v` of 10 to 60) the followed branch runs into the edge of its family's window,
//! the end `e` nearest its inflection (`|sin chi_e| -> k`, the end moment -> 0: a grey
//! line). There the Jacobian `J` in `(beta, v)` blows up (`d/d beta ~ 1/cos omega_e`)
//! while `det J` stays bounded (moving the loop along the strip and lengthening its tails
//! change the residual alike), so `det J / |J|_F^2` vanishes spuriously and the lowest
//! eigenvalue falls to zero quadratically: [`critical_point`](crate::critical_point)'s
//! Newton and the verdict's threshold both fail (the verdict turns "unstable" ~1e-4 rad
//! early).
//!
//! In the end amplitude `c = cos omega_e` (for `beta`, at fixed `v`) the branch is regular
//! up to and across the edge: the equilibrium with a given `c` is solved by Newton on
//! `(r_0, r_1)` in `(v, tau)` along the path, and the critical point is the largest `tau`
//! of `tau(c)` (the fold, where the stable branch meets the unstable one), sought from the
//! starting state's `c` towards the edge (halving `c`, then a golden section in `ln c`);
//! where `tau` still rises at the edge the fold lies past the grey line, in the family
//! sharing the edge state; where `tau(c)` settles to below `RISE` before the solves fail
//! (`k'` below `1e-20`) the last state is taken. Accepted only where `det J` indeed stays
//! bounded towards the edge (`degenerate`: not an ordinary grey-line crossing, where
//! `det J ~ 1/cos omega_e` and the branch goes on in the neighbouring family).

use crate::path::Path;
use snaprs_elastica::bracket::v_min;
use snaprs_elastica::{neighbours, Ends, Family, Shape};
use std::f64::consts::PI;

/// Below this `|cos omega_e|` of the starting state the edge is tried.
const NEAR_EDGE: f64 = 1e-2;

/// Smallest `v` where the edge is degenerate (the loop's tails exponentially straight).
const V_LOOP: f64 = 6.0;

/// The end of `sh` nearest its inflection: `(0 or 1, chi_e, |cos omega_e|)`.
pub(crate) fn binding_end(sh: &Shape) -> (usize, f64, f64) {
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

/// The state of `family` at `v` and `path.at(tau)` whose end `e` has `cos omega_e = c`
/// ([`at_amplitude_ends`]).
pub(crate) fn at_amplitude(
    path: &Path,
    family: Family,
    end: (usize, f64),
    c: f64,
    [v, tau]: [f64; 2],
) -> Option<Shape> {
    at_amplitude_ends(path.at(tau), family, end, c, v)
}

/// The state of `family` at `v` and `ends` whose end `e` has `cos omega_e = c`
/// (`c = 0`: on the window edge, `|cos chi_e| = k'`; else `|cos chi_e| = sqrt(k'^2 + k^2
/// c^2)`), `chi_e` taken on the branch of `chi_ref` (same signs of `sin`, `cos`, nearest
/// period).
pub(crate) fn at_amplitude_ends(
    ends: Ends,
    family: Family,
    (e, chi_ref): (usize, f64),
    c: f64,
    v: f64,
) -> Option<Shape> {
    if !(v > 0.0 && v.is_finite()) {
        return None;
    }
    let (k, kc) = (v.tanh(), 1.0 / v.cosh());
    let ca = kc.hypot(k * c);
    if ca >= 1.0 {
        return None;
    }
    let (s, co) = chi_ref.sin_cos();
    let chi0 = (s.signum() * ((1.0 - ca) * (1.0 + ca)).sqrt()).atan2(co.signum() * ca);
    let chi = chi0 + 2.0 * PI * ((chi_ref - chi0) / (2.0 * PI)).round();
    let theta = if e == 0 { ends.theta_0 } else { ends.theta_l };
    let beta = theta - 2.0 * chi;
    // on the edge: v as the window check evaluates it (to an ulp of the rounded beta)
    let v = if c == 0.0 { v_min(ends, beta) } else { v };
    let sh = Shape::at(family, ends, beta, v).ok()?;
    (binding_end(&sh).0 == e).then_some(sh)
}

/// The equilibrium of `family` through the path with `cos omega_e = c` (end `e`): Newton
/// on `(r_0, r_1)` in `(v, tau)` from `x`; `(v, tau)` and the shape.
fn solve_at(
    path: &Path,
    family: Family,
    end: (usize, f64),
    c: f64,
    mut x: [f64; 2],
) -> Option<([f64; 2], Shape)> {
    let eval = |x: [f64; 2]| -> Option<([f64; 2], Shape)> {
        let sh = at_amplitude(path, family, end, c, x)?;
        let r = sh.residual();
        (r[0].is_finite() && r[1].is_finite()).then_some((r, sh))
    };
    let norm = |r: [f64; 2]| r[0].abs().max(r[1].abs());
    let (mut r, mut sh) = eval(x)?;
    for _ in 0..60 {
        let rn = norm(r);
        if rn <= EDGE_TOL {
            break;
        }
        let hs = [1e-6 * x[0], 1e-8];
        let mut jac = [[0.0; 2]; 2];
        for col in 0..2 {
            let (mut xp, mut xm) = (x, x);
            xp[col] += hs[col];
            xm[col] -= hs[col];
            let (rp, _) = eval(xp)?;
            let (rm, _) = eval(xm)?;
            for i in 0..2 {
                jac[i][col] = (rp[i] - rm[i]) / (2.0 * hs[col]);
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
    (norm(r) <= 1e3 * EDGE_TOL).then_some((x, sh))
}

/// The critical point next to `near` (at `tau`) where it is a tight loop next to the edge
/// of its window and the edge is degenerate (see the module docs). The branch is
/// parametrised by its end amplitude (regular up to the edge): `tau(c)`, `c = cos
/// omega_e`, from the equilibria of [`solve_at`]; the critical point is its largest
/// `tau` (the fold, where the stable branch through `near`, `c` falling, meets the
/// unstable one), found from `c` of `near` down to the edge `c = 0` (where the fold sits
/// if `tau` still grows there). None where `near` is not such a state or a solve fails.
pub fn edge_critical_point(path: &Path, near: &Shape, tau: f64) -> Option<(f64, Shape)> {
    if !matches!(near.family, Family::Inflectional { .. }) || near.v < V_LOOP {
        return None;
    }
    let (e, chi_ref, cw) = binding_end(near);
    if cw > NEAR_EDGE || !degenerate(near, e) {
        return None;
    }
    let (fam, end) = (near.family, (e, chi_ref));
    let kc = near.modulus.kc();
    // c halved from near's down to the edge's scale (k' of the loop), until tau falls
    let mut x = [near.v, tau];
    let found = largest_tau(path, fam, end, cw, 0.5, 1e-3 * kc, &mut x)?;
    let best = match found {
        Some(best) => best,
        None => {
            // still rising at the edge: the stable branch passes the grey line into the
            // neighbouring family (the one with the same state on the edge), where c grows
            // again from 0 up to the fold
            let (xe, edge) = solve_at(path, fam, end, 0.0, x)?;
            let re = edge.residual();
            let mut out = None;
            for f in neighbours(fam, fam_m(fam) + 1) {
                let Some(other) = at_amplitude(path, f, end, 0.0, xe) else {
                    continue;
                };
                let ro = other.residual();
                if (ro[0] - re[0]).abs().max((ro[1] - re[1]).abs()) > 1e-9 {
                    continue;
                }
                let mut y = xe;
                if let Some(Some(b)) = largest_tau(path, f, end, 1e-3 * kc, 2.0, 1e-2, &mut y) {
                    out = Some(b);
                    break;
                }
            }
            out?
        }
    };
    ((best.0 - tau).abs() < MAX_REACH).then_some(best)
}

/// `m` of an inflectional family.
fn fam_m(f: Family) -> u32 {
    match f {
        Family::Inflectional { m, .. } => m,
        Family::NonInflectional => 0,
    }
}

/// The largest `tau` of the branch of `family` parametrised by `c = cos omega_e`, from
/// `c0` on in steps of the factor `q` (`< 1`: towards the edge, down to `c_end`; `> 1`:
/// away from it, up to `c_end`) until `tau` falls, then a golden section in `ln c`:
/// `Some(Some((tau*, shape)))`; `Some(None)` where `tau` still grows at `c_end`; None
/// where a solve fails. `x` is the Newton start `(v, tau)`, left at the last solution.
fn largest_tau(
    path: &Path,
    family: Family,
    end: (usize, f64),
    c0: f64,
    q: f64,
    c_end: f64,
    x: &mut [f64; 2],
) -> Option<Option<(f64, Shape)>> {
    let mut pts: Vec<(f64, [f64; 2], Shape)> = Vec::new();
    let mut c = c0;
    // where tau has settled to below RISE (next to the edge tau(c) approaches its limit
    // like c^2): the last state, if the solve fails or the edge is reached
    let settled = |pts: &[(f64, [f64; 2], Shape)]| -> Option<(f64, Shape)> {
        let n = pts.len();
        (n >= 3 && (pts[n - 1].1[1] - pts[n - 2].1[1]).abs() <= RISE)
            .then(|| (pts[n - 1].1[1], pts[n - 1].2))
    };
    let (mut q, mut c_end) = (q, c_end);
    loop {
        let Some((xs, sh)) = solve_at(path, family, end, c, *x) else {
            return settled(&pts).map(Some);
        };
        *x = xs;
        pts.push((c, xs, sh));
        let n = pts.len();
        if n == 2 && q < 1.0 && pts[1].1[1] < pts[0].1[1] {
            // tau falls from the first step towards the edge: c0 lies between the fold
            // and the edge (a start from a critical state of a neighbouring end
            // condition), so the fold is sought away from the edge
            pts.swap(0, 1);
            *x = pts[1].1;
            (q, c_end) = (1.0 / q, UP_TO);
            c = c0 * q;
            continue;
        }
        if n >= 3 && pts[n - 1].1[1] < pts[n - 2].1[1] {
            break;
        }
        if (q < 1.0 && c < c_end) || (q > 1.0 && c > c_end) {
            return Some(settled(&pts));
        }
        c *= q;
    }
    // the largest tau is bracketed by the last three c: golden section in ln c
    let n = pts.len();
    let (mut a, mut b) = (pts[n - 1].0.ln(), pts[n - 3].0.ln());
    let mut guess = pts[n - 2].1;
    let mut best = (pts[n - 2].1[1], pts[n - 2].2);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let tau_at = |lnc: f64, guess: &mut [f64; 2]| -> Option<(f64, Shape)> {
        let (xs, sh) = solve_at(path, family, end, lnc.exp(), *guess)?;
        *guess = xs;
        Some((xs[1], sh))
    };
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let mut f1 = tau_at(x1, &mut guess)?;
    let mut f2 = tau_at(x2, &mut guess)?;
    for _ in 0..60 {
        if (b - a).abs() < 1e-6 {
            break;
        }
        if f1.0 > f2.0 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = tau_at(x1, &mut guess)?;
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = tau_at(x2, &mut guess)?;
        }
    }
    for f in [f1, f2] {
        if f.0 > best.0 {
            best = f;
        }
    }
    Some(Some(best))
}

/// Whether `sh` is a tight loop with an end next to its inflection: where the critical
/// point of [`edge_critical_point`] lies.
pub fn loop_at_clamp(sh: &Shape) -> bool {
    matches!(sh.family, Family::Inflectional { .. })
        && sh.v >= V_LOOP
        && binding_end(sh).2 <= AT_CLAMP
}

/// `|cos omega_e|` of the end of `sh` nearest its inflection: the factor that makes the
/// `beta` column of `J` regular at the window edge.
pub(crate) fn edge_cos(sh: &Shape) -> f64 {
    binding_end(sh).2
}

/// The end (`0`: `s = 0`, `1`: `s = l`) a loop leaving a clamp ([`loop_at_clamp`]) leaves:
/// the one nearest its inflection (end moment next to zero).
pub(crate) fn leaving_end(sh: &Shape) -> usize {
    binding_end(sh).0
}

/// `|cos omega_e|` below which a critical state is a loop leaving the clamp.
const AT_CLAMP: f64 = 1e-4;

/// Change of `tau` between two halvings of `c` below which `tau(c)` has settled (the
/// fold located to it: the changes fall geometrically; far below the `1e-8` asked of a
/// snap's location).
const RISE: f64 = 1e-10;

/// Largest end amplitude `cos omega_e` up to which [`largest_tau`] seeks a fold lying
/// away from the edge.
const UP_TO: f64 = 0.5;

/// Tolerance on `|(r_0, r_1)|_inf` at the edge state.
const EDGE_TOL: f64 = 1e-12;

/// Farthest in `tau` from the starting state an edge solution is accepted.
const MAX_REACH: f64 = 0.1;
