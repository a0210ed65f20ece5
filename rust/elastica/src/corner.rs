//! Newton at the corner of the inflectional window: the roots of eqn `sistPOSnoflex` next
//! to the kink of its lower edge `eta_min(beta) = max(|sin chi_0|, |sin chi_l|)` at
//! `beta = theta_A + j pi`, where both ends are close to an inflection (both end moments
//! close to zero: the loop hinged at both ends of the maps at `theta_A = +-pi`, paper
//! Sect. 4, where the grey lines of the two ends meet).
//!
//! In `(beta, v)` the residual grows like `sqrt(v - v_0(beta))` and `sqrt(v - v_l(beta))`
//! from the edges of both ends, which cross at the kink: no one coordinate above the edge
//! ([`crate::newton::newton`]'s `y = sqrt(v - v_min)`) removes both square roots, and a
//! root within `y^2` of the other end's edge has a basin of that size in `beta`. In the end
//! amplitudes `(omega_0, omega)` (`omega_l = (-1)^m omega + (-1)^p m pi`, eqn
//! `sistPOSnoflex`) the shape is smooth: `sin chi_0 sin omega = sin chi_l sin omega_0`
//! gives `beta` in closed form, `tan(beta/2) = (sin a_0 sin omega - sin a_l sin omega_0) /
//! (cos a_0 sin omega - cos a_l sin omega_0)` with `a = theta/2`, and `eta = sin chi /
//! sin omega`; Newton runs there (central differences), each iterate evaluated as
//! [`Shape::at`].

use crate::bracket::v_min;
use crate::ends::Ends;
use crate::newton::{
    accepted_residual, newton, NewtonError, MAX_HALVINGS, MAX_ITER, POLISH, RESIDUAL_TOL,
    SLOW_WINDOW,
};
use crate::shape::{Family, Shape};
use std::f64::consts::{FRAC_PI_2, PI};

/// `(beta, v)` of the inflectional shape with end amplitudes `omega_0 = w0` and base
/// amplitude `omega = wl` at the far end, `beta` on the branch nearest `near`; `None`
/// where no shape of the window has them.
fn parameters(ends: Ends, (w0, wl): (f64, f64), near: f64) -> Option<(f64, f64)> {
    let (s0, c0) = (0.5 * ends.theta_0).sin_cos();
    let (sl, cl) = (0.5 * ends.theta_l).sin_cos();
    let (sw0, swl) = (w0.sin(), wl.sin());
    let num = s0 * swl - sl * sw0;
    let den = c0 * swl - cl * sw0;
    if num == 0.0 && den == 0.0 {
        return None;
    }
    // beta / 2 is fixed mod pi; the sign of eta picks beta mod 4 pi, the window (narrower
    // than 2 pi) the representative: tried from the one nearest `near`
    let x = num.atan2(den);
    let lo = ends.theta_0.max(ends.theta_l) - PI;
    let hi = ends.theta_0.min(ends.theta_l) + PI;
    let j0 = ((near - 2.0 * x) / (2.0 * PI)).round();
    for dj in [0.0, 1.0, -1.0, 2.0, -2.0] {
        let beta = 2.0 * x + 2.0 * PI * (j0 + dj);
        if beta < lo || beta > hi {
            continue;
        }
        let (c0, cl) = (
            (0.5 * (ends.theta_0 - beta)).sin(),
            (0.5 * (ends.theta_l - beta)).sin(),
        );
        let eta = if sw0.abs() >= swl.abs() {
            c0 / sw0
        } else {
            cl / swl
        };
        if eta > 0.0 && eta < 1.0 {
            let v = eta.atanh().max(v_min(ends, beta));
            return Some((beta, v));
        }
    }
    None
}

/// The end amplitudes `(omega_0, omega)` of an inflectional shape `sh` of `family`.
fn amplitudes(sh: &Shape, m: u32, p: u8) -> (f64, f64) {
    let sign_m = if m.is_multiple_of(2) { 1.0 } else { -1.0 };
    let sign_p = if m == 0 || p == 0 { 1.0 } else { -1.0 };
    (sh.amp0, sign_m * (sh.ampl - sign_p * m as f64 * PI))
}

/// Newton on eqn `sistPOSnoflex` for the inflectional `family` in the end amplitudes,
/// from the seed `(beta, v)`, each amplitude kept within `[-pi/2, pi/2]` (an iterate
/// pushed past `+-pi/2` is a root of the neighbouring family, `m +- 1`, which is sought
/// there). Accepts a residual of [`RESIDUAL_TOL`], or [`accepted_residual`] where it
/// stalls, as [`crate::newton::newton`].
pub fn newton_corner(family: Family, ends: Ends, beta: f64, v: f64) -> Result<Shape, NewtonError> {
    let Family::Inflectional { m, p } = family else {
        return Err(NewtonError::BadSeed);
    };
    let eval = |w: (f64, f64), near: f64| -> Option<(Shape, f64)> {
        let (b, v) = parameters(ends, w, near)?;
        let sh = Shape::at(family, ends, b, v).ok()?;
        let r = sh.residual();
        let n = r[0].abs().max(r[1].abs());
        n.is_finite().then_some((sh, n))
    };
    let mut sh = Shape::at(family, ends, beta, v).map_err(|_| NewtonError::BadSeed)?;
    let mut w = amplitudes(&sh, m, p);
    let r = sh.residual();
    let mut rn = r[0].abs().max(r[1].abs());
    if !rn.is_finite() {
        return Err(NewtonError::BadSeed);
    }
    let clamp = |x: f64| x.clamp(-FRAC_PI_2, FRAC_PI_2);
    let (mut polish, mut last) = (0, f64::INFINITY);
    let mut history = [f64::INFINITY; SLOW_WINDOW];
    for it in 0..MAX_ITER {
        // slow progress (not halved over SLOW_WINDOW steps) far from a root: no root here
        let slot = it % SLOW_WINDOW;
        if rn > 0.5 * history[slot] && rn > 1e-6 {
            return Err(NewtonError::Stalled);
        }
        history[slot] = rn;
        if rn <= RESIDUAL_TOL {
            if polish == POLISH || rn == 0.0 || rn > 0.5 * last {
                return Ok(sh);
            }
            polish += 1;
        }
        last = rn;
        // central differences in the amplitudes (one-sided at +-pi/2)
        let mut jac = [[0.0; 2]; 2];
        for (col, h) in [(0usize, 1e-7), (1, 1e-7)] {
            let mut wp = w;
            let mut wm = w;
            if col == 0 {
                wp.0 = clamp(w.0 + h);
                wm.0 = clamp(w.0 - h);
            } else {
                wp.1 = clamp(w.1 + h);
                wm.1 = clamp(w.1 - h);
            }
            let step = if col == 0 { wp.0 - wm.0 } else { wp.1 - wm.1 };
            let (Some((a, _)), Some((b, _))) = (eval(wp, sh.beta), eval(wm, sh.beta)) else {
                return Err(NewtonError::Singular);
            };
            let (ra, rb) = (a.residual(), b.residual());
            jac[0][col] = (ra[0] - rb[0]) / step;
            jac[1][col] = (ra[1] - rb[1]) / step;
        }
        let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
        if det == 0.0 || !det.is_finite() {
            return Err(NewtonError::Singular);
        }
        let r = sh.residual();
        let d0 = -(jac[1][1] * r[0] - jac[0][1] * r[1]) / det;
        let d1 = -(-jac[1][0] * r[0] + jac[0][0] * r[1]) / det;
        let mut t = 1.0;
        let mut next = None;
        for _ in 0..MAX_HALVINGS {
            let wn = (clamp(w.0 + t * d0), clamp(w.1 + t * d1));
            if let Some((cand, cn)) = eval(wn, sh.beta) {
                if cn < rn || cn <= RESIDUAL_TOL {
                    next = Some((cand, cn, wn));
                    break;
                }
            }
            t *= 0.5;
        }
        let Some((cand, cn, wn)) = next else {
            // the amplitudes give v through atanh(eta), which rounds v by ~1e-16 / k'^2:
            // the last digits are Newton's in (beta, v) itself, from this close seed
            if let Ok(p) = newton(family, ends, sh.beta, sh.v) {
                let r = p.residual();
                if r[0].abs().max(r[1].abs()) < rn {
                    return Ok(p);
                }
            }
            return if polish > 0 || rn <= accepted_residual(&sh) {
                Ok(sh)
            } else {
                Err(NewtonError::Stalled)
            };
        };
        sh = cand;
        rn = cn;
        w = wn;
    }
    if rn <= accepted_residual(&sh) {
        Ok(sh)
    } else {
        Err(NewtonError::MaxIter)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The parameters from the amplitudes of a shape give the shape back.
    #[test]
    fn amplitudes_give_the_parameters_back() {
        for (d, ta, ts, m, p, beta, v) in [
            (0.6, 0.3, 1.1, 1, 0, 0.5, 1.2),
            (0.6, PI, 3.0, 0, 0, PI - 0.01, 4.4),
            (0.9, -2.0, 0.4, 2, 1, -2.3, 0.9),
        ] {
            let ends = Ends::from_as(d, ta, ts).unwrap();
            let family = Family::Inflectional { m, p };
            let sh = Shape::at(family, ends, beta, v).unwrap();
            let (b, vv) = parameters(ends, amplitudes(&sh, m, p), beta).unwrap();
            assert!((b - beta).abs() < 1e-12, "{b} {beta}");
            assert!((vv - v).abs() < 1e-10 * v, "{vv} {v}");
        }
    }
}
