//! An end of a non-inflectional elastica at its straight tail's rotation to within the
//! rounding of its amplitude (paper eqn `rotasol`, `theta = beta + 2 am(u)`; Sect. 4.3, the
//! strip next to taut).
//!
//! At the tail `am = pi/2 + n pi`, `u = (2 n + 1) K`, and the curvature there is
//! `2 len k'`. Under high tension `k' ~ 4 exp(-gamma L)` for a tail of length `L`, below
//! the rounding of the amplitude `chi = (theta_end - beta)/2` itself (`~1e-16`) from
//! `gamma L ~ 37` on: `theta_A = theta_S = pi` at `d >= 0.95` (`theta_0 = 0`, `theta_l =
//! 2 fl(pi)`, `beta = fl(pi)`) puts each clamp `6e-17` off the tail, far more than `k'`,
//! and `F(chi)` then is not `(2 n + 1) K` but off by `asinh(6e-17 / k')` (2 of the 40 at
//! `d = 0.95`): the centred loop between straight tails cannot be represented, and the
//! states of those exact doubles (inflectional, the turning point within `1e-16` of the
//! clamp) cannot either. An amplitude within [`TAIL_ULPS`] ulps of an odd multiple of
//! `pi/2` is therefore taken at it: the shape is the equilibrium of end rotations within
//! that rounding of the given ones (the clamps exactly at the tails), whose `F`, `E`, `D`
//! are complete integrals. Away from the separatrix (`k'` well above `1e-16`) the change
//! is below rounding.

use crate::ends::Ends;
use crate::roots::brent;
use crate::separatrix::V_SEPARATRIX;
use crate::shape::{Family, Shape};
use snaprs_elliptic::reduce_pi;
use std::f64::consts::PI;

/// Ulps of the amplitude within which an end counts as at its tail.
pub const TAIL_ULPS: f64 = 4.0;

/// `Some(2 n + 1)` (signed, `am = (2 n + 1) pi/2`) where `amp` is within [`TAIL_ULPS`] ulps
/// of an odd multiple of `pi/2`.
pub fn at_tail(amp: f64) -> Option<f64> {
    if !amp.is_finite() {
        return None;
    }
    let red = reduce_pi(amp);
    let tol = TAIL_ULPS * f64::EPSILON * amp.abs().max(1.0);
    (red.c <= tol).then_some(2.0 * red.n + red.sign)
}

/// The non-inflectional loop centred between straight tails with both clamps at the
/// tails ([`at_tail`]): where `theta_l - theta_0` is `+-2 pi` to rounding, `beta = theta_0
/// +- pi`, `u` from `-+K` to `+-K`, and `A_m(l) = d cos beta` solved for `v` alone (`B_m(l)
/// = 0` by the symmetry). `None` where the ends are not so, or the root lies next to the
/// separatrix (`v >= V_SEPARATRIX`, `d > 0.993`), whose forms take the tails infinitely
/// far. The ordinary enumeration finds this state too where `k'` is well above the
/// amplitudes' rounding (`d < 0.93` at `theta_A = theta_S = pi`); from there on only this.
pub fn loop_between_tails(ends: Ends) -> Option<Shape> {
    if !(ends.d > 0.0 && ends.d < 1.0) {
        return None;
    }
    let j = ((ends.theta_l - ends.theta_0) / (2.0 * PI)).round();
    if j.abs() != 1.0 {
        return None;
    }
    let beta = ends.theta_0 + j * PI;
    let (chi0, chil) = (0.5 * (ends.theta_0 - beta), 0.5 * (ends.theta_l - beta));
    if at_tail(chi0).is_none() || at_tail(chil).is_none() {
        return None;
    }
    let r0 = |v: f64| {
        Shape::at(Family::NonInflectional, ends, beta, v)
            .ok()
            .map_or(f64::NAN, |s| s.residual()[0])
    };
    // the chord A_m(l) = 2 (K - E)/(k^2 K) - 1 grows from 0 (k -> 0) to 1 (k -> 1)
    let (lo, hi) = (1e-3, V_SEPARATRIX * (1.0 - 1e-12));
    let (flo, fhi) = (r0(lo), r0(hi));
    if !(flo.is_finite() && fhi.is_finite()) || flo.signum() == fhi.signum() {
        return None;
    }
    let mut v = brent(r0, lo, hi, flo, fhi);
    // polished by secants (Brent's bracket spans the flat far end, v -> V_SEPARATRIX)
    let mut best = (r0(v).abs(), v);
    for _ in 0..4 {
        let h = 1e-7 * v.max(1.0);
        let slope = (r0(v + h) - r0(v - h)) / (2.0 * h);
        if !(slope.is_finite() && slope != 0.0) {
            break;
        }
        v -= r0(v) / slope;
        let r = r0(v).abs();
        if r < best.0 {
            best = (r, v);
        }
    }
    let v = best.1;
    let sh = Shape::at(Family::NonInflectional, ends, beta, v).ok()?;
    let r = sh.residual();
    (r[0].abs().max(r[1].abs()) <= crate::newton::RESIDUAL_TOL).then_some(sh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn odd_multiples_of_half_pi_to_rounding() {
        assert_eq!(at_tail(FRAC_PI_2), Some(1.0));
        assert_eq!(at_tail(-FRAC_PI_2), Some(-1.0));
        assert_eq!(at_tail(-0.5 * PI), Some(-1.0));
        assert_eq!(at_tail(0.5 * (2.0 * PI - PI)), Some(1.0));
        assert_eq!(at_tail(3.0 * FRAC_PI_2), Some(3.0));
        assert_eq!(at_tail(-5.0 * FRAC_PI_2), Some(-5.0));
        assert_eq!(at_tail(FRAC_PI_2 + 1e-14), None);
        assert_eq!(at_tail(0.0), None);
        assert_eq!(at_tail(PI), None);
    }
}
