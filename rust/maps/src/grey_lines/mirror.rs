//! A rebuilt point with its mirror images by Conf. b and c of eqn `mirrorconds` (the
//! hinge at the other end, the other side `sigma`), each its own [`Shape`], and its
//! stability ([`judge`], judged once: the mirrors leave the second variation unchanged).

use super::rebuild::rebuild;
use super::seam::BuildSpec;
use super::REBUILD_TOL;
use snaprs_elastica::{Ends, Family, Shape};
use snaprs_stability::verdict::judge;
use snaprs_stability::ScanOptions;

/// The mirror image by Conf. b of eqn `mirrorconds` (`s -> l - s` and the reflection in
/// the normal to the chord through its centre): `theta_0 -> -theta_l`,
/// `theta_l -> -theta_0`, `beta -> -beta`, the family `(m, (p + m) mod 2)` (the curvature at
/// `s = 0` is the original's at `s = l`). A hinge at `s = 0` becomes one at `s = l`, exact in
/// floating point as the original's (`sin` is odd, negation exact).
pub(super) fn mirror_b(sh: &Shape) -> Option<Shape> {
    let Family::Inflectional { m, p } = sh.family else {
        return None;
    };
    let pb = if m == 0 {
        0
    } else {
        ((u32::from(p) + m) % 2) as u8
    };
    let ends = Ends::new(sh.ends.d, -sh.ends.theta_l, -sh.ends.theta_0).ok()?;
    Shape::at(Family::Inflectional { m, p: pb }, ends, -sh.beta, sh.v).ok()
}

/// The mirror image by Conf. c of eqn `mirrorconds` (the reflection in the chord):
/// `theta -> -theta`, `beta -> -beta`, the family `(m, 1 - p)` (`(0, 0)` for `m = 0`),
/// `omega -> -omega` at both ends: the hinge side `sigma` flips, exact as the original's.
pub(super) fn mirror_c(sh: &Shape) -> Option<Shape> {
    let Family::Inflectional { m, p } = sh.family else {
        return None;
    };
    let pc = if m == 0 { 0 } else { 1 - p };
    let ends = Ends::new(sh.ends.d, -sh.ends.theta_0, -sh.ends.theta_l).ok()?;
    Shape::at(Family::Inflectional { m, p: pc }, ends, -sh.beta, sh.v).ok()
}

/// A rebuilt point: the shape hinged at `s = 0` on the side `sigma = -1`, its images by
/// Conf. c (hinged at `s = 0`, `sigma = +1`), b and b c (hinged at `s = l`), and its
/// stability (that of the images too: the mirrors leave the second variation unchanged).
#[derive(Debug, Clone)]
pub(super) struct Built {
    pub(super) shape: Shape,
    pub(super) c: Shape,
    pub(super) b: Shape,
    pub(super) bc: Shape,
    pub(super) stable: bool,
}

pub(super) fn residual_norm(sh: &Shape) -> f64 {
    let r = sh.residual();
    if r[0].is_finite() && r[1].is_finite() {
        r[0].abs().max(r[1].abs())
    } else {
        f64::INFINITY
    }
}

pub(super) fn build(d: f64, spec: &BuildSpec) -> Option<Built> {
    let ok =
        |sh: Shape| (residual_norm(&sh) <= REBUILD_TOL && sh.energy().is_finite()).then_some(sh);
    let shape = ok(rebuild(spec.br, d, spec.p, spec.beta)?)?;
    let c = ok(mirror_c(&shape)?)?;
    let b = ok(mirror_b(&shape)?)?;
    let bc = ok(mirror_b(&c)?)?;
    let stable = judge(&shape, ScanOptions::default()).is_ok_and(|j| j.stable);
    Some(Built {
        shape,
        c,
        b,
        bc,
        stable,
    })
}
