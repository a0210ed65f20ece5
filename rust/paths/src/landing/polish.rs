//! The analytic polish of a discrete minimum by Newton (paper Sect. 2 and 3): the
//! multipliers of the discrete strip give the reaction (`beta`, `gamma`, eqn `eptSP`), the
//! signs of the discrete curvature the family (`m`, `p`), the first integral (eqn
//! `psiconstnoflex`) the modulus, and [`newton()`] the exact equilibrium from there.

use super::discrete::max_abs;
use super::matching::{apart, distance, key_scale};
use super::{Discrete, LandingError, LandingOptions};
use snaprs_elastica::{energy_and_moments, newton, Family, Shape};
use snaprs_stability::judge;
use std::f64::consts::PI;

/// What Newton from the discrete minimum found.
pub(super) enum Near {
    /// a stable equilibrium apart from the critical shape, with its distance
    Found(Box<Shape>, f64),
    /// the critical shape itself (by [`SAME_AS_CRITICAL`](super::SAME_AS_CRITICAL)): the
    /// descent fell back
    Critical,
    /// nothing usable
    Nothing,
}

/// The stable equilibrium Newton finds from the parameters of the discrete minimum
/// ([`from_discrete`]), if it is not the critical shape, with its distance from `theta`:
/// `(shape, distance, true)`.
pub(super) fn newton_near(
    disc: &Discrete,
    theta: &[f64],
    critical: &Shape,
    nodes: &[f64],
    opts: LandingOptions,
) -> Result<Option<(Shape, f64, bool)>, LandingError> {
    Ok(match newton_found(disc, theta, critical, nodes, opts)? {
        Near::Found(s, d) => Some((*s, d, true)),
        Near::Critical | Near::Nothing => None,
    })
}

pub(super) fn newton_found(
    disc: &Discrete,
    theta: &[f64],
    critical: &Shape,
    nodes: &[f64],
    opts: LandingOptions,
) -> Result<Near, LandingError> {
    let Some(s) = from_discrete(disc, theta, opts.m_max) else {
        return Ok(Near::Nothing);
    };
    let (k, k0) = (energy_and_moments(&s), energy_and_moments(critical));
    if !apart(k, k0, key_scale(k0)) {
        return Ok(Near::Critical);
    }
    if !judge(&s, opts.scan)?.stable {
        return Ok(Near::Nothing);
    }
    let dist = distance(theta, &s, nodes)?;
    Ok(Near::Found(Box::new(s), dist))
}

/// Newton ([`newton()`]) from the parameters of the discrete minimum `theta`: the
/// multipliers give the reaction (`beta`, `gamma`, eqn `eptSP`), the signs of the discrete
/// curvature the family (`m`, `p`), and the first integral `theta'^2 / 2 = gamma^2 (cos psi
/// - cos psi_1)` (eqn `psiconstnoflex`) the modulus. For when the enumeration misses.
fn from_discrete(disc: &Discrete, theta: &[f64], m_max: u32) -> Option<Shape> {
    let h = disc.h();
    let g = disc.gradient(theta);
    let a = disc.jacobian(theta);
    let (lam, _) = disc.multipliers(&g, &a);
    let g2 = lam[0].hypot(lam[1]);
    if g2.is_nan() || g2 <= 0.0 {
        return None;
    }
    let beta0 = lam[1].atan2(lam[0]);
    let kappa: Vec<f64> = theta.windows(2).map(|w| (w[1] - w[0]) / h).collect();
    // sign changes of the curvature, small values ignored
    let floor = 1e-6 * max_abs(&kappa);
    let signs: Vec<bool> = kappa
        .iter()
        .filter(|k| k.abs() > floor)
        .map(|k| *k > 0.0)
        .collect();
    let m = signs.windows(2).filter(|w| w[0] != w[1]).count() as u32;
    let p = u8::from(!signs.first().copied().unwrap_or(true));
    if m > m_max {
        return None;
    }
    // the first integral at the first segment's midpoint
    let phi = 0.5 * (theta[0] + theta[1]);
    let ends = disc.ends;
    let window_centre = 0.5 * (ends.theta_0 + ends.theta_l);
    let beta = beta0 + 2.0 * PI * ((window_centre - beta0) / (2.0 * PI)).round();
    let psi = phi - beta;
    let eta2 = (0.5 * psi).sin().powi(2) + kappa[0] * kappa[0] / (4.0 * g2);
    let family = if m == 0 && eta2 >= 1.0 {
        Family::NonInflectional
    } else {
        Family::Inflectional { m, p }
    };
    let k = match family {
        Family::NonInflectional => 1.0 / eta2.sqrt(),
        Family::Inflectional { .. } => eta2.sqrt(),
    };
    let v = k.clamp(1e-6, 1.0 - 1e-12).atanh();
    newton(family, ends, beta, v).ok()
}
