//! The energy reduced along a loop sliding between straight tails (paper Sect. 3.1, the
//! critical case after eqn `solveeq2`; Sect. 4.3, the strip next to taut): what decides an
//! equilibrium whose one root of `det A` at `zeta = 1` is that slide.
//!
//! Under tension the elastica is a loop (its curvature peak at `u_c = 2 j K`, the amplitude
//! `am(u) = j pi`, `theta - beta = 2 j pi`) joined to the clamps by straight tails
//! (`theta - beta = pi` up to `exp(-gamma dist)`). Moving the loop along the strip costs
//! `~exp(-gamma dist)`: its `zeta` is 1 to all digits a discretisation of eqn `SLproblem`
//! can show, and the paper's higher variations leave out the constraints' second-order
//! correction. Instead the energy is reduced onto the family of states with the loop's
//! centre held at `s_c + delta` (a pin `theta(s_c + delta) = beta + 2 j pi`, everything else
//! relaxed): each side of the pin is an elastica arc of its own, with the first integral
//! `c = theta'^2/2 - gamma^2 (1 + cos(theta - beta))` (equal on both sides at the
//! equilibrium) and the length `L_i(c)` from its clamp to the pin, at the clamp's fixed
//! rotation and the common `gamma`, `beta`. The derivative of the arc's energy in its
//! length at fixed end rotations is `-c` (Hamilton-Jacobi), so along the family
//! `dV/d delta = c_2 - c_1` and
//!
//! `V(delta) - V(0) = K delta^2 / 2 + ..`, `K = -(1 / L_1'(c) + 1 / L_2'(c))`,
//!
//! to leading order in `exp(-gamma L_i)`: the change of `gamma` and `beta` that keeps the
//! chord is second order there (`docs/architecture.md`, "loop slide"). In the elliptic
//! parameters of eqn `rotasol` (`u = F(omega, k)`, `Delta(phi) = (cos^2 phi + k'^2
//! sin^2 phi)^(1/2)`, `D_3(a, b) = int_a^b dphi / Delta^3`), an arc from the clamp's
//! amplitude `a` to the pin's `b = j pi`, `sigma` the sign of `b - a`:
//! - non-inflectional (`c > 0`, `L = sigma xi (u_b - u_a) / gamma`, `a = chi` fixed):
//!   `1 / L' = -4 gamma^3 / (xi^3 |D_3(a, b)|)`, always negative: both clamps repel the
//!   loop (the image of a loop in a clamp at the straight tail's rotation is a loop of
//!   the same sense), the centred loop is a minimum, `K ~ 64 gamma^3 (e^(-2 gamma L_1) +
//!   e^(-2 gamma L_2))`;
//! - inflectional (`c = -2 gamma^2 eta'^2 < 0`, `L = sigma (u_b - u_a) / gamma`, `sin a =
//!   sin chi / eta`): `1 / L' = 4 gamma^3 eta^2 sigma / B`, `B = D_3(a, b) - (u_b - u_a) +
//!   tan a / Delta(a)`: an arc through an inflection (in its tail) attracts the loop
//!   (`1 / L' ~ +2 gamma^3 k'^2`, first order in `exp(-gamma L)`), one without repels it.
//!
//! `D_3` next to a peak (`phi = pi/2 + n pi`, width `k'`) is integrated in `z`,
//! `sin(phi - pi/2 - n pi) = k' sinh z`, where the integrand is `~1/cosh^2 z`, and every
//! term carries the factor `k'^2` that `D_3` loses, so no step forms `1/k'^2`.

use crate::galerkin::gauss;
use snaprs_elastica::tails::at_tail;
use snaprs_elastica::{Family, Shape};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// Least `gamma L_i` of each tail (clamp to the loop's centre) for the slide to decide:
/// shorter, the loop is not between straight parts (the clamp's boundary layer overlaps
/// it) and the neglected coupling through `gamma`, `beta` is not small.
pub const MIN_TAIL_GAMMA: f64 = 6.0;

/// The reduced energy along the slide of the one loop of a shape ([`loop_slide`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopSlide {
    /// `K = d^2 V / d delta^2` at the equilibrium (`B/l^3`, the loop's centre moved by
    /// `delta l`): positive means stable, negative unstable; may underflow to 0 next to
    /// the separatrix, where [`LoopSlide::ln_stiffness`] keeps it
    pub stiffness: f64,
    /// `ln |K|`
    pub ln_stiffness: f64,
    /// the position of the loop's centre, `s_c` (units of `l`)
    pub centre: f64,
    /// the contributions `-1 / L_i'(c)` of the two tails (from `s = 0`, from `s = l`) to
    /// `K`, scaled by `exp(-ln_scale)`: positive where the clamp repels the loop
    pub tails: [f64; 2],
    /// `ln` of the common factor of [`LoopSlide::tails`] (`ln(4 gamma^3 k'^2)`)
    pub ln_scale: f64,
}

impl LoopSlide {
    /// Whether the slide says stable (`K > 0`).
    pub fn is_stable(&self) -> bool {
        self.tails[0] + self.tails[1] > 0.0
    }
}

/// Gauss-Legendre nodes per panel of the `D_3` quadrature.
const POINTS: usize = 16;

/// `k'^2 int_a^b dphi / Delta^3` for any `a`, `b` (signed), `kc2 = k'^2` (0 on the
/// separatrix: the limit).
pub fn scaled_d3(a: f64, b: f64, kc2: f64) -> f64 {
    if a > b {
        return -scaled_d3(b, a, kc2);
    }
    let rule = gauss(POINTS);
    // windows of width pi/2 centred on the peaks pi/2 + n pi and the troughs n pi
    let mut total = 0.0;
    let mut lo = a;
    while lo < b {
        // the window [pi/4 + n pi/2, pi/4 + (n + 1) pi/2] around (n + 1) pi/2: a peak of
        // 1/Delta^3 for even n, a trough for odd n
        let n = ((lo - FRAC_PI_4) / FRAC_PI_2).floor();
        let hi = (n + 1.0).mul_add(FRAC_PI_2, FRAC_PI_4).min(b);
        let centre = (n + 1.0) * FRAC_PI_2;
        let peak = n.rem_euclid(2.0) == 0.0;
        total += window(lo, hi, kc2, centre, peak, &rule);
        if hi <= lo {
            break;
        }
        lo = hi;
    }
    total
}

/// One window of [`scaled_d3`]: `[a, b]` within `centre -+ pi/4`.
fn window(a: f64, b: f64, kc2: f64, centre: f64, peak: bool, rule: &[(f64, f64)]) -> f64 {
    if b <= a {
        return 0.0;
    }
    let (t1, t2) = (a - centre, b - centre);
    if !peak {
        // a trough: Delta >= 1/sqrt(2), the integrand is smooth
        let f = |t: f64| {
            let (s, c) = (centre + t).sin_cos();
            let d2 = kc2.mul_add(s * s, c * c);
            kc2 / (d2 * d2.sqrt())
        };
        return panels(t1, t2, 1, rule, f);
    }
    // next to a peak: with sin t = k' sinh z, dt / (sin^2 t + k'^2 cos^2 t)^(3/2) =
    // dz cosh z / (k'^2 cos t (1 + k^2 sinh^2 z)^(3/2))
    let k2 = 1.0 - kc2;
    if kc2 == 0.0 {
        // the limit: int dz / cosh^2 z over z = +-inf at t of either sign
        let side = |t: f64| t.signum();
        return side(t2) - side(t1);
    }
    let kc = kc2.sqrt();
    let z_of = |t: f64| (t.sin() / kc).asinh();
    let (mut z1, mut z2) = (z_of(t1), z_of(t2));
    // the integrand decays like 4 exp(-2 |z|): 40 units past the nearest point to 0 leave
    // exp(-80) of it
    let near = if z1 > 0.0 {
        z1
    } else if z2 < 0.0 {
        -z2
    } else {
        0.0
    };
    let reach = near + 40.0;
    z1 = z1.max(-reach);
    z2 = z2.min(reach);
    let f = |z: f64| {
        let sh = z.sinh();
        let ct = (1.0 - kc2 * sh * sh).max(0.0).sqrt();
        let q = k2.mul_add(sh * sh, 1.0);
        z.cosh() / (ct * q * q.sqrt())
    };
    let n = ((z2 - z1) / 0.5).ceil().max(1.0) as usize;
    panels(z1, z2, n, rule, f)
}

/// `int_a^b f` by `n` equal Gauss-Legendre panels.
fn panels(a: f64, b: f64, n: usize, rule: &[(f64, f64)], f: impl Fn(f64) -> f64) -> f64 {
    let h = (b - a) / n as f64;
    let mut sum = 0.0;
    for i in 0..n {
        let mid = a + (i as f64 + 0.5) * h;
        for &(x, w) in rule {
            sum += w * f(mid + 0.5 * h * x);
        }
    }
    0.5 * h * sum
}

/// `K(k)` of the shape, `v + ln 2` next to the separatrix.
fn half_period(shape: &Shape) -> f64 {
    let kk = shape.modulus.complete_ke().0;
    if kk.is_finite() {
        kk
    } else {
        shape.v + std::f64::consts::LN_2
    }
}

/// `ln k'^2` (exact also where `k'^2` underflows: `k' = 1/cosh v`).
fn ln_kc2(shape: &Shape) -> f64 {
    let kc2 = shape.modulus.kc2;
    if kc2 > 0.0 {
        kc2.ln()
    } else {
        4.0f64.ln() - 2.0 * shape.v
    }
}

/// The reduced energy along the slide of the loop of `shape`, if it has exactly one loop
/// centre inside the strip with both tails at least [`MIN_TAIL_GAMMA`] long (in `1/gamma`);
/// `None` otherwise, or where the inflectional tails' contributions are not resolved
/// (next to the separatrix, where `k'` underflows).
pub fn loop_slide(shape: &Shape) -> Option<LoopSlide> {
    let (a0, al) = (shape.amp0, shape.ampl);
    let (lo, hi) = (a0.min(al), a0.max(al));
    let (j0, j1) = ((lo / PI).floor() + 1.0, (hi / PI).ceil() - 1.0);
    if j0 != j1 {
        return None;
    }
    let b = j0 * PI;
    if !(b > lo && b < hi) {
        return None;
    }
    let len = shape.span();
    let gamma = shape.gamma_l();
    let big_k = half_period(shape);
    if !(len.is_finite() && len != 0.0 && gamma.is_finite() && big_k.is_finite()) {
        return None;
    }
    let uc = 2.0 * j0 * big_k;
    let centre = (uc - shape.u0) / len;
    if !(gamma * centre >= MIN_TAIL_GAMMA && gamma * (1.0 - centre) >= MIN_TAIL_GAMMA) {
        return None;
    }
    let kc2 = shape.modulus.kc2;
    let k = shape.k;
    // each tail's -1/L'(c), scaled by 1/(4 gamma^3 k'^2)
    let tail = |a: f64, ua: f64| -> Option<f64> {
        // a clamp at its tail to rounding is at it (snaprs_elastica::tails)
        let a = match (shape.family, at_tail(a)) {
            (Family::NonInflectional, Some(j)) => j * FRAC_PI_2,
            _ => a,
        };
        let d3 = scaled_d3(a, b, kc2);
        match shape.family {
            Family::NonInflectional => Some(1.0 / (k * k * k * d3.abs())),
            Family::Inflectional { .. } => {
                if kc2 == 0.0 {
                    return None;
                }
                let sigma = (b - a).signum();
                let (s, c) = a.sin_cos();
                let delta = kc2.mul_add(s * s, c * c).sqrt();
                let scaled_b = d3 - kc2 * (uc - ua) + kc2 * (s / c) / delta;
                (scaled_b != 0.0 && scaled_b.is_finite()).then(|| -k * k * sigma / scaled_b)
            }
        }
    };
    let tails = [tail(a0, shape.u0)?, tail(al, shape.ul)?];
    let ln_scale = (4.0 * gamma * gamma * gamma).ln() + ln_kc2(shape);
    let sum = tails[0] + tails[1];
    let ln_stiffness = ln_scale + sum.abs().ln();
    Some(LoopSlide {
        stiffness: sum.signum() * ln_stiffness.exp(),
        ln_stiffness,
        centre,
        tails,
        ln_scale,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `k'^2 D_3` against its closed form `E(phi) - k^2 sin cos / Delta` (Byrd 315.02) at
    /// moderate `k'`, and its limits next to the separatrix.
    #[test]
    fn d3_matches_its_closed_form() {
        use snaprs_elliptic::{e_with, Modulus};
        for &kc2 in &[0.5, 0.1, 1e-3, 1e-8] {
            let md = Modulus::from_parts((1.0f64 - kc2).sqrt(), kc2.sqrt()).unwrap();
            let closed = |phi: f64| {
                let (s, c) = phi.sin_cos();
                let delta = kc2.mul_add(s * s, c * c).sqrt();
                e_with(phi, &md, || md.complete_ke().1).unwrap() - md.k * md.k * s * c / delta
            };
            for &(a, b) in &[
                (0.0, 1.0),
                (-0.3, 2.9),
                (1.0, 4.5),
                (-7.0, -0.2),
                (0.2, 1.5),
            ] {
                let want = closed(b) - closed(a);
                let got = scaled_d3(a, b, kc2);
                assert!(
                    (got - want).abs() < 1e-12 * want.abs() + 1e-14,
                    "k'^2={kc2} [{a}, {b}]: {got} vs {want}"
                );
            }
        }
        // across one peak: 2 (from trough to trough), 1 from the peak
        assert!((scaled_d3(0.0, PI, 1e-300) - 2.0).abs() < 1e-12);
        assert!((scaled_d3(-FRAC_PI_2, 0.0, 1e-40) - 1.0).abs() < 1e-12);
        assert_eq!(scaled_d3(-FRAC_PI_2 - 0.1, 0.3, 0.0), 2.0);
        // clear of the peak: k'^2 / (2 t^2) to leading order, no cancellation
        let t: f64 = 0.05;
        let got = scaled_d3(-FRAC_PI_2 + t, 0.0, 1e-30);
        let lead = 1e-30 * (1.0 / (2.0 * t.sin().powi(2)));
        assert!((got / lead - 1.0).abs() < 0.01, "{got} vs {lead}");
    }
}
