//! The critical condition where the critical state crosses a grey line (paper Sect. 4.1,
//! eqn `sistPOSnoflex`; the grey lines of Sect. 4, an end of null curvature,
//! `omega_e = (-1)^p pi/2`): along the type 2 snap curves the critical state runs into the
//! edge of its family's window at an end `e` (its end moment falls to zero) and goes on in
//! the neighbouring family (`m +- 1`, the other `p`) that shares the state on the edge
//! (e.g. `d = 0.46`: `m = 1, p = 1` -> `m = 2, p = 0` at `theta_S ~ -1.4`; next to the red
//! spot at `d = 0.56 - 0.6`; along the arc next to `theta_S = 0` at `d = 0.31 - 0.36`).
//!
//! In `(beta, v)` the two families are the two halves of a fold of the parametrisation
//! (at fixed `(beta, v)`, `omega_e` and `pi - omega_e`): the `beta` column of the Jacobian
//! `J` grows like `1/cos omega_e`, so the scaled determinant `det J / |J|_F^2` of
//! [`critical_point`](crate::critical_point) vanishes like `cos omega_e` on the edge (a
//! spurious root next to the true fold) and its Newton fails or creeps there. In the
//! signed end amplitude `c` (`cos omega_e` in the family of the starting state, `-cos
//! omega_e` in the neighbouring one; `beta` is even in `c`, `|sin chi_e| = k sqrt(1 - c^2)`)
//! the shape is a smooth function of `(c, v)` across the edge, and so are the residual and
//! `J_(c, v) = J_(beta, v) [[dbeta/dc, 0], [dbeta/dv, 1]]` (the chain rule, with `J` in
//! `(beta, v)` analytic): the fold is a regular root of `(r_0, r_1, det J_(c, v) /
//! |J_(c, v)|_F^2)` in `(c, v, tau)`, solved by Newton (central differences, damped).
//!
//! A degenerate edge (the tight loop leaving a clamp, where `det J_(beta, v)` stays
//! bounded and the fold sits on the edge) is [`crate::critical_edge`]'s; this solver is a
//! fallback where the ordinary Newton fails next to an edge.

use crate::critical::solve3;
use crate::critical_edge::{at_amplitude_ends, binding_end};
use crate::path::Path;
use snaprs_elastica::{neighbours, Ends, Family, Shape};

/// Below this `|cos omega_e|` of the starting state the grey-line solve is tried.
const NEAR_GREY: f64 = 0.35;

/// Tolerance on `|(r_0, r_1, D)|_inf` (as [`crate::critical::CRITICAL_TOL`]).
const GREY_TOL: f64 = 1e-12;

/// Farthest in `tau` from the starting state a solution is accepted.
const MAX_REACH: f64 = 0.2;

/// The two families on either side of the edge of end `e` and the end's branch of `chi`.
#[derive(Clone, Copy)]
struct Sides {
    pos: Family,
    neg: Option<Family>,
    end: (usize, f64),
}

impl Sides {
    /// The sides of the edge next to `sh` (its family `pos`, `cos omega_e > 0`), or `None`
    /// where `sh` is no inflectional state next to an edge.
    fn of(sh: &Shape) -> Option<(Sides, f64)> {
        if !matches!(sh.family, Family::Inflectional { .. }) {
            return None;
        }
        let (e, chi_e, cw) = binding_end(sh);
        if cw.is_nan() || cw >= NEAR_GREY {
            return None;
        }
        let end = (e, chi_e);
        Some((
            Sides {
                pos: sh.family,
                neg: across(sh, end),
                end,
            },
            cw,
        ))
    }

    /// The shape at signed amplitude `c` (`c >= 0`: `pos`; `c < 0`: `neg` at `|c|`) and `v`.
    fn shape(&self, ends: Ends, c: f64, v: f64) -> Option<Shape> {
        if !(-1.0..=1.0).contains(&c) {
            return None;
        }
        let fam = if c >= 0.0 { self.pos } else { self.neg? };
        at_amplitude_ends(ends, fam, self.end, c.abs(), v)
    }

    /// The Jacobian of the residual of `sh` (at signed amplitude `c`) in `(c, v)`: the
    /// chain rule on `J_(beta, v)`, `sin chi_e = sigma k sqrt(1 - c^2)`, `beta = theta_e -
    /// 2 chi_e`.
    fn jacobian(&self, sh: &Shape, c: f64) -> [[f64; 2]; 2] {
        let jb = sh.jacobian_v();
        let theta = if self.end.0 == 0 {
            sh.ends.theta_0
        } else {
            sh.ends.theta_l
        };
        let chi = 0.5 * (theta - sh.beta);
        let (k, kc) = (sh.k, sh.modulus.kc());
        let sw = ((1.0 - c) * (1.0 + c)).sqrt();
        let (sin_chi, cos_chi) = chi.sin_cos();
        let sigma = sin_chi.signum();
        let db_dc = 2.0 * sigma * k * c / (sw * cos_chi);
        let db_dv = -2.0 * sigma * kc * kc * sw / cos_chi;
        [
            [jb[0][0] * db_dc, jb[0][0] * db_dv + jb[0][1]],
            [jb[1][0] * db_dc, jb[1][0] * db_dv + jb[1][1]],
        ]
    }
}

/// `(r_0, r_1, det J_(c, v) / |J_(c, v)|_F^2)` at `x = (c, v, tau)`.
fn grey_residual(path: &Path, s: Sides, x: [f64; 3]) -> Option<([f64; 3], Shape)> {
    let [c, v, tau] = x;
    if !(0.0..=1.0).contains(&tau) {
        return None;
    }
    let sh = s.shape(path.at(tau), c, v)?;
    let r = sh.residual();
    let j = s.jacobian(&sh, c);
    let frob2 = j[0][0] * j[0][0] + j[0][1] * j[0][1] + j[1][0] * j[1][0] + j[1][1] * j[1][1];
    let det = (j[0][0] * j[1][1] - j[0][1] * j[1][0]) / frob2;
    let f = [r[0], r[1], det];
    f.iter().all(|v| v.is_finite()).then_some((f, sh))
}

/// The neighbouring family sharing `near`'s state on the edge of end `e` (at `near`'s `v`
/// and ends), if any.
fn across(near: &Shape, end: (usize, f64)) -> Option<Family> {
    let m = match near.family {
        Family::Inflectional { m, .. } => m,
        Family::NonInflectional => return None,
    };
    let edge = at_amplitude_ends(near.ends, near.family, end, 0.0, near.v)?;
    let re = edge.residual();
    neighbours(near.family, m + 1).into_iter().find(|&f| {
        f != near.family
            && at_amplitude_ends(near.ends, f, end, 0.0, near.v).is_some_and(|o| {
                let ro = o.residual();
                (ro[0] - re[0]).abs().max((ro[1] - re[1]).abs()) <= 1e-9 * (1.0 + re[0].abs())
            })
    })
}

/// The equilibria at `ends` next to the critical state `crit` (an end next to its window
/// edge), on either side of the fold: Newton on `(r_0, r_1)` in the signed end amplitude
/// and `v` (regular across the edge), from `crit` moved by `+-3e-3` along the null vector
/// of `J_(c, v)`; those within `0.05` of it.
pub(crate) fn grey_states_near(crit: &Shape, ends: Ends) -> Vec<Shape> {
    let Some((s, c0)) = Sides::of(crit) else {
        return Vec::new();
    };
    let j = s.jacobian(crit, c0);
    let (r0, r1) = (j[0][0].hypot(j[0][1]), j[1][0].hypot(j[1][1]));
    let row = if r0 >= r1 { j[0] } else { j[1] };
    let nn = row[0].hypot(row[1]);
    if !(nn > 0.0 && nn.is_finite()) {
        return Vec::new();
    }
    let nv = [-row[1] / nn, row[0] / nn];
    let mut out = Vec::new();
    for sg in [1.0, -1.0] {
        let mut x = [c0 + sg * 3e-3 * nv[0], crit.v + sg * 3e-3 * nv[1]];
        let mut found = None;
        for _ in 0..40 {
            let Some(sh) = s.shape(ends, x[0], x[1]) else {
                break;
            };
            let r = sh.residual();
            if r[0].abs().max(r[1].abs()) <= 1e-12 {
                found = Some(sh);
                break;
            }
            let jj = s.jacobian(&sh, x[0]);
            let det = jj[0][0] * jj[1][1] - jj[0][1] * jj[1][0];
            if !(det.is_finite() && det != 0.0) {
                break;
            }
            let dx = [
                -(r[0] * jj[1][1] - jj[0][1] * r[1]) / det,
                -(jj[0][0] * r[1] - r[0] * jj[1][0]) / det,
            ];
            x = [x[0] + dx[0], x[1] + dx[1]];
        }
        if let Some(sh) = found.filter(|_| (x[0] - c0).hypot(x[1] - crit.v) < 0.05) {
            out.push(sh);
        }
    }
    out
}

/// The critical point next to `near` (an equilibrium at `path.at(tau)` with an end next to
/// its window edge, `|cos omega_e| < 0.35`), solved in the signed end amplitude across the
/// edge (see the module docs): `(tau*, shape)` in whichever family holds it, or `None`
/// (not next to an edge, Newton fails, or lands farther than `0.2` in `tau`).
pub fn grey_critical_point(path: &Path, near: &Shape, tau: f64) -> Option<(f64, Shape)> {
    let (s, cw) = Sides::of(near)?;
    let mut x = [cw, near.v, tau];
    let (mut f, mut sh) = grey_residual(path, s, x)?;
    let norm = |f: &[f64; 3]| f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for _ in 0..60 {
        let n0 = norm(&f);
        if n0 <= GREY_TOL {
            break;
        }
        let hs = [1e-7, 1e-7 * (1.0 + x[1].abs()), 1e-8];
        let mut jac = [[0.0; 3]; 3];
        for col in 0..3 {
            let (mut xp, mut xm) = (x, x);
            xp[col] += hs[col];
            xm[col] -= hs[col];
            let (fp, _) = grey_residual(path, s, xp)?;
            let (fm, _) = grey_residual(path, s, xm)?;
            for (row, jr) in jac.iter_mut().enumerate() {
                jr[col] = (fp[row] - fm[row]) / (2.0 * hs[col]);
            }
        }
        let dx = solve3(jac, [-f[0], -f[1], -f[2]])?;
        let mut t = 1.0;
        let mut next = None;
        for _ in 0..30 {
            let xn = [x[0] + t * dx[0], x[1] + t * dx[1], x[2] + t * dx[2]];
            if let Some((fnew, shn)) = grey_residual(path, s, xn) {
                if norm(&fnew) < n0 {
                    next = Some((xn, fnew, shn));
                    break;
                }
            }
            t *= 0.5;
        }
        let (xn, fnew, shn) = next?;
        let tiny = (0..3).all(|c| (xn[c] - x[c]).abs() <= 1e-15 * (1.0 + x[c].abs()));
        x = xn;
        f = fnew;
        sh = shn;
        if tiny {
            break;
        }
    }
    (norm(&f) <= 1e3 * GREY_TOL && (x[2] - tau).abs() <= MAX_REACH).then_some((x[2], sh))
}
