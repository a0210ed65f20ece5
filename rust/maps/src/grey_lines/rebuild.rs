//! A traced point rebuilt as an equilibrium ([`Shape::at`]) with the hinge exact in
//! floating point: `sin((theta_0 - beta)/2) / eta == sigma`, so that the end amplitude is
//! `omega_0 = asin(sigma) = sigma pi/2` (eqn `changev`) and the moment at the hinge is zero
//! to rounding (module docs of `grey_lines`, Method).

use super::field::{eta_of, free_end, Branch, Param};
use snaprs_elastica::separatrix::V_SEPARATRIX;
use snaprs_elastica::{Ends, Shape};
use std::f64::consts::FRAC_PI_2;

/// `x` moved by `n` ulps (towards `+inf` for `n > 0`).
pub(super) fn ulps(x: f64, n: i64) -> f64 {
    let mut y = x;
    for _ in 0..n.unsigned_abs() {
        y = if n > 0 { y.next_up() } else { y.next_down() };
    }
    y
}

/// Offsets `0, 1, -1, 2, -2, ...` up to `+-n`.
pub(super) fn around(n: i64) -> impl Iterator<Item = i64> {
    (0..=2 * n).map(|i| if i % 2 == 1 { i / 2 + 1 } else { -(i / 2) })
}

/// A `v'` next to `v` (within `1e-13` relative) whose modulus `eta(v') = tanh v'` divides
/// `s` to exactly 1 in rounding.
pub(super) fn v_with_eta(s: f64, v: f64) -> Option<f64> {
    if !(s > 0.0 && s < 1.0) || v >= V_SEPARATRIX {
        return None;
    }
    let mut w = s.atanh();
    let mut up = None;
    for _ in 0..64 {
        let t = w.tanh();
        if s / t == 1.0 {
            return ((w - v).abs() <= 1e-13 * (1.0 + v)).then_some(w);
        }
        // tanh stepped over s: no v gives it
        if up.is_some_and(|u| u != (t < s)) {
            return None;
        }
        up = Some(t < s);
        w = if t < s { w.next_up() } else { w.next_down() };
    }
    None
}

/// The rebuilt equilibrium of `br` at the reference point `p` rotated by `beta`:
/// `Shape::at(family, ends, beta, v)` with the hinge at `s = 0` exact in floating point
/// (`sin((theta_0 - beta)/2) / eta == sigma`, so that the shape's `omega_0` is `asin(sigma)`),
/// and, where `omega = +-pi/2`, the hinge that the other end also is. `theta_0`, `beta` and
/// `v` move by a few ulps for it (`v` by at most `1e-13` relative).
///
/// The end amplitude `(theta_0 - beta)/2` can only move by the quantum of the difference
/// (half the ulp of the larger of `theta_0`, `beta`), and `sin` of it hits `+-eta`
/// exactly only for some `eta`: where `eta` is next to 1 (`sin` flat) a few steps of
/// `theta_0` find it, elsewhere `v` moves to the `eta` of the rounded sine. With both ends
/// hinged, `beta` and `theta_0 - beta` are put on a common lattice so that
/// `theta_l - beta = +-(theta_0 - beta)` holds exactly.
pub(super) fn rebuild(br: Branch, d: f64, p: Param, beta: f64) -> Option<Shape> {
    let family = br.family();
    let far_hinge = p.omega.abs() == FRAC_PI_2;
    let tau = p.omega.signum();
    let eta = eta_of(p.v);
    let x0 = br.sigma * eta.asin();
    // the modulus for an end amplitude sine s: v itself, or (second pass) the v' next to
    // it with s / eta(v') == sigma
    let modulus = |s: f64, adjust_v: bool| -> Option<f64> {
        if s / eta == br.sigma {
            Some(p.v)
        } else if adjust_v {
            v_with_eta(s.abs(), p.v).filter(|&v| s / eta_of(v) == br.sigma)
        } else {
            None
        }
    };
    let finish = |b: f64, t0: f64, tl: f64, v: f64| -> Option<Shape> {
        let ends = Ends::new(d, t0, tl).ok()?;
        let sh = Shape::at(family, ends, b, v).ok()?;
        (sh.amp0 == br.sigma * FRAC_PI_2).then_some(sh)
    };
    for adjust_v in [false, true] {
        if far_hinge {
            // a lattice of spacing q holding beta, theta_0 and theta_l (|theta| < |beta| + 4)
            let scale = beta.abs() + 4.0;
            let q = scale.next_up() - scale;
            let b = (beta / q).round() * q;
            let dd0 = (2.0 * x0 / q).round();
            for n in around(64) {
                let dd = (dd0 + n as f64) * q;
                let (t0, tl) = (b + dd, if tau == br.sigma { b + dd } else { b - dd });
                let s = (0.5 * (t0 - b)).sin();
                let Some(v) = modulus(s, adjust_v) else {
                    continue;
                };
                if (0.5 * (tl - b)).sin() / eta_of(v) != tau {
                    continue;
                }
                if let Some(sh) = finish(b, t0, tl, v) {
                    return Some(sh);
                }
            }
            continue;
        }
        for db in around(8) {
            let b = ulps(beta, db);
            let target = b + 2.0 * x0;
            // theta_0 stepped by the quantum of theta_0 - beta
            let q = target.abs().max(b.abs()).max(f64::MIN_POSITIVE);
            let quantum = q.next_up() - q;
            for n in around(48) {
                let t0 = (n as f64).mul_add(quantum, target);
                let Some(v) = modulus((0.5 * (t0 - b)).sin(), adjust_v) else {
                    continue;
                };
                // the free end as close as rounding allows, inside the window
                let eta_v = eta_of(v);
                let mut tl = b + 2.0 * free_end(eta_v, p.omega);
                for _ in 0..8 {
                    if ((0.5 * (tl - b)).sin() / eta_v).abs() <= 1.0 {
                        break;
                    }
                    tl = if tl > b { tl.next_down() } else { tl.next_up() };
                }
                if let Some(sh) = finish(b, t0, tl, v) {
                    return Some(sh);
                }
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_hinge_search_many() {
        let mut x: u64 = 0x1234_5678;
        let mut rnd = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut fails = 0;
        for i in 0..20000 {
            let v = 1e-3 * (30e3f64).powf(rnd());
            let beta = -7.0 + 14.0 * rnd();
            let omega = if i % 10 == 0 {
                FRAC_PI_2
            } else {
                -1.5 + 3.0 * rnd()
            };
            let br = Branch::new((i % 3) as u32, if i % 2 == 0 { -1.0 } else { 1.0 });
            if rebuild(br, 0.5, Param { v, omega }, beta).is_none() {
                fails += 1;
                eprintln!("fail v={v} beta={beta} omega={omega} {br:?}");
            }
        }
        assert_eq!(fails, 0);
    }

    #[test]
    fn exact_hinge_search() {
        // for moduli across the range the rebuilt end amplitude is exactly +-pi/2
        for v in [1e-3, 0.05, 0.4, 1.0, 3.0, 8.0, 17.0, 25.0] {
            for beta in [-3.0, -0.7, 0.0, 0.2, 2.9] {
                let br = Branch::new(1, -1.0);
                let p = Param { v, omega: 0.3 };
                let sh = rebuild(br, 0.5, p, beta).expect("an exact hinge");
                assert_eq!(sh.amp0, -FRAC_PI_2);
                assert!(sh.curvature(0.0).unwrap().abs() < 1e-13 * (1.0 + sh.gamma_l()));
            }
        }
    }
}
