//! The frame of each traced point (`beta = atan2(B, A)`) and the `2 j pi` shifts that bring
//! `theta_A` into `[-pi, pi]` (eqn `shifting`): a line is split where it crosses
//! `theta_A = +-pi`, with the crossing point found by Newton on `f = 0`.

use super::field::{eval, Branch, Param};
use std::f64::consts::{FRAC_PI_2, PI};

/// What the reference frame gives at a point: `beta = atan2(B, A)` (in `(-pi, pi]`) and
/// `(theta_A - beta, theta_S)`.
pub(super) fn frame(br: Branch, d: f64, p: Param) -> Option<(f64, f64, f64)> {
    let (s, _) = eval(br, d, p)?;
    let (a, b) = br.chord(&s)?;
    let (ta_rel, ts) = br.rotations(&s);
    Some((b.atan2(a), ta_rel, ts))
}

/// A point to be rebuilt: the branch, its parameters, and the frame's `beta` with the
/// `2 j pi` shift that brings `theta_A` into `[-pi, pi]` already applied.
#[derive(Debug, Clone, Copy)]
pub(super) struct BuildSpec {
    pub(super) br: Branch,
    pub(super) p: Param,
    pub(super) beta: f64,
}

/// Newton on `f = 0`, `theta_A = target` between two consecutive points `a`, `b` of a
/// path, whose `theta_A` lie on either side of `target` (`beta` continued from `beta_a`).
pub(super) fn crossing(
    br: Branch,
    d: f64,
    (a, ta_a, beta_a): (Param, f64, f64),
    (b, ta_b): (Param, f64),
    target: f64,
) -> Option<(Param, f64)> {
    let g = |p: Param| -> Option<[f64; 2]> {
        if p.v.is_nan() || p.v <= 0.0 || p.omega.abs() > FRAC_PI_2 {
            return None;
        }
        let (s, f) = eval(br, d, p)?;
        let (ca, cb) = br.chord(&s)?;
        let raw = cb.atan2(ca);
        let beta = raw + 2.0 * PI * ((beta_a - raw) / (2.0 * PI)).round();
        Some([f, beta + br.rotations(&s).0 - target])
    };
    let t = ((target - ta_a) / (ta_b - ta_a)).clamp(0.0, 1.0);
    let mut p = Param {
        v: a.v + t * (b.v - a.v),
        omega: a.omega + t * (b.omega - a.omega),
    };
    let (hv, hw) = (
        1e-7 * (b.v - a.v).abs().max(1e-6 * (1.0 + a.v)),
        1e-7 * (b.omega - a.omega).abs().max(1e-6),
    );
    for _ in 0..30 {
        let r = g(p)?;
        if r[0].abs() <= 1e-15 && r[1].abs() <= 1e-14 {
            break;
        }
        let rv = g(Param { v: p.v + hv, ..p })?;
        let rw = g(Param {
            omega: (p.omega + hw).min(FRAC_PI_2),
            ..p
        })?;
        let hw_eff = (p.omega + hw).min(FRAC_PI_2) - p.omega;
        if hw_eff == 0.0 {
            return None;
        }
        let j = [
            [(rv[0] - r[0]) / hv, (rw[0] - r[0]) / hw_eff],
            [(rv[1] - r[1]) / hv, (rw[1] - r[1]) / hw_eff],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let dv = -(j[1][1] * r[0] - j[0][1] * r[1]) / det;
        let dw = -(-j[1][0] * r[0] + j[0][0] * r[1]) / det;
        let next = Param {
            v: p.v + dv,
            omega: (p.omega + dw).clamp(-FRAC_PI_2, FRAC_PI_2),
        };
        if (dv.abs() <= 1e-15 * p.v && dw.abs() <= 1e-15) || next == p {
            p = next;
            break;
        }
        p = next;
    }
    // the point must be a root and lie between a and b
    let r = g(p)?;
    let lo_v = a.v.min(b.v) - 1e-9 * (1.0 + a.v);
    let hi_v = a.v.max(b.v) + 1e-9 * (1.0 + a.v);
    let inside = p.v >= lo_v && p.v <= hi_v;
    if !(r[0].abs() <= 1e-13 && r[1].abs() <= 1e-12 && inside) {
        return None;
    }
    let (raw, _, _) = frame(br, d, p)?;
    Some((p, raw + 2.0 * PI * ((beta_a - raw) / (2.0 * PI)).round()))
}

/// A point within this of `theta_A = +-pi` is on the seam.
pub(super) const SEAM_TOL: f64 = 1e-12;

/// The pieces of one path with `theta_A` in `[-pi, pi]`: each a list of specs.
pub(super) fn pieces(br: Branch, d: f64, pts: &[Param]) -> Vec<Vec<BuildSpec>> {
    let mut out: Vec<Vec<BuildSpec>> = Vec::new();
    let mut cur: Vec<BuildSpec> = Vec::new();
    // (param, raw theta_A, continued beta, its 2 j pi shift) of the previous point
    let mut prev: Option<(Param, f64, f64, f64)> = None;
    for &p in pts {
        let Some((raw, ta_rel, _)) = frame(br, d, p) else {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            prev = None;
            continue;
        };
        let beta = match prev {
            Some((_, _, bp, _)) => raw + 2.0 * PI * ((bp - raw) / (2.0 * PI)).round(),
            None => raw,
        };
        let ta = beta + ta_rel;
        // the shift of the previous point holds while theta_A stays within rounding of
        // its interval (a point on theta_A = +-pi does not start a piece of its own)
        let jc = match prev {
            Some((_, _, _, jp)) if (ta - jp).abs() <= PI + SEAM_TOL => jp,
            _ => 2.0 * PI * (ta / (2.0 * PI)).round(),
        };
        if let Some((pp, ta_p, beta_p, jp)) = prev {
            if jp != jc {
                // theta_A crosses an odd multiple of pi between the two points
                let target = 0.5 * (jp + jc);
                if (ta_p - target).abs() <= SEAM_TOL {
                    // the previous point is on the seam: it starts the next piece too
                    // (and ends the current one, unless it is all of it)
                    if cur.len() > 1 {
                        out.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                    cur.push(BuildSpec {
                        br,
                        p: pp,
                        beta: beta_p - jc,
                    });
                } else if let Some((q, bq)) = crossing(br, d, (pp, ta_p, beta_p), (p, ta), target) {
                    cur.push(BuildSpec {
                        br,
                        p: q,
                        beta: bq - jp,
                    });
                    out.push(std::mem::take(&mut cur));
                    cur.push(BuildSpec {
                        br,
                        p: q,
                        beta: bq - jc,
                    });
                } else {
                    out.push(std::mem::take(&mut cur));
                }
            }
        }
        cur.push(BuildSpec {
            br,
            p,
            beta: beta - jc,
        });
        prev = Some((p, ta, beta, jc));
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}
