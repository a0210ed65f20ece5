//! All equilibria of given end conditions: every family with `m <= m_max`, Newton from a
//! grid of seeds over the family's window, deduplicated.
//!
//! This is the first, brute-force version: it is meant to be *complete* on its grid
//! (correctness first); the fast enumerator replaces the grid later and must agree with
//! it.

use crate::ends::Ends;
use crate::newton::newton;
use crate::shape::{Family, Shape};
use std::f64::consts::PI;

/// Seeds per direction of a family's window.
pub const SEEDS: usize = 24;

/// The families with at most `m_max` inflection points (for `m = 0` the inflectional
/// curve has no `p`).
pub fn families(m_max: u32) -> Vec<Family> {
    let mut out = vec![Family::NonInflectional, Family::Inflectional { m: 0, p: 0 }];
    for m in 1..=m_max {
        out.push(Family::Inflectional { m, p: 0 });
        out.push(Family::Inflectional { m, p: 1 });
    }
    out
}

/// Every equilibrium of `ends` with `m <= m_max` found from the seed grid, sorted by
/// family and energy. The rotations are first shifted by `2 j pi` so that `theta_A` lies
/// in `[-pi, pi]` (eqn `shiftingrule`) and the solutions shifted back (eqn `transfperiod`),
/// so `theta_A = 1000` costs the same as `theta_A = 0`.
pub fn equilibria(ends: Ends, m_max: u32) -> Vec<Shape> {
    let (base, shift) = ends.shifted();
    let found = equilibria_unshifted(base, m_max);
    if shift == 0.0 {
        return found;
    }
    found
        .into_iter()
        .filter_map(|sh| Shape::with_modulus(sh.family, ends, sh.beta + shift, sh.modulus).ok())
        .collect()
}

fn equilibria_unshifted(ends: Ends, m_max: u32) -> Vec<Shape> {
    let mut found: Vec<Shape> = Vec::new();
    for family in families(m_max) {
        for (beta, v) in seeds(family, ends) {
            if let Ok(sh) = newton(family, ends, beta, v) {
                let Some(sh) = canonical(sh) else { continue };
                if !found.iter().any(|o| same(o, &sh)) {
                    found.push(sh);
                }
            }
        }
    }
    found.sort_by(|a, b| {
        a.family
            .cmp(&b.family)
            .then(a.energy().total_cmp(&b.energy()))
    });
    found
}

/// The representative of an equilibrium: for the non-inflectional family `beta` is
/// `2 pi`-periodic (the same rotation field), so it is brought into the period centred on
/// `theta_A`; shapes whose energy or fields are not finite are dropped.
fn canonical(sh: Shape) -> Option<Shape> {
    let sh = match sh.family {
        Family::NonInflectional => {
            let mid = sh.ends.theta_a();
            // into [mid - pi, mid + pi)
            let j = ((sh.beta - mid) / (2.0 * PI) + 0.5).floor();
            if j == 0.0 {
                sh
            } else {
                Shape::with_modulus(sh.family, sh.ends, sh.beta - 2.0 * PI * j, sh.modulus).ok()?
            }
        }
        Family::Inflectional { .. } => sh,
    };
    let finite = sh.energy().is_finite()
        && sh.residual().iter().all(|r| r.is_finite())
        && sh.gamma_l().is_finite();
    finite.then_some(sh)
}

/// The same equilibrium reached twice (same family, same parameters to 1e-8).
fn same(a: &Shape, b: &Shape) -> bool {
    a.family == b.family && (a.beta - b.beta).abs() < 1e-8 && (a.k - b.k).abs() < 1e-8
}

/// Largest `v = atanh k` seeded: `k' = 1/cosh v ~ 1e-26`, tension `gamma l ~ 60`.
const V_MAX: f64 = 60.0;

/// Seeds of `v = atanh k` from `k_min`: half spread over `k` in `(k_min, 0.99)`, half over
/// `v` up to [`V_MAX`] (next to the separatrix, where tight curls under high tension live).
fn modulus_seeds(k_min: f64) -> Vec<f64> {
    let half = SEEDS / 2;
    let k_top = 0.99_f64.max(k_min);
    let mut v: Vec<f64> = (0..half)
        .map(|j| (k_min + (k_top - k_min) * (j as f64 + 0.5) / half as f64).atanh())
        .collect();
    let v0 = k_top.atanh();
    let rest = SEEDS - half;
    v.extend((0..rest).map(|j| v0 + (V_MAX - v0) * ((j + 1) as f64 / rest as f64).powi(2)));
    v
}

/// Seeds `(beta, v)`, `k = tanh v`, covering the window of `family`.
fn seeds(family: Family, ends: Ends) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(SEEDS * SEEDS);
    let grid = |i: usize| (i as f64 + 0.5) / SEEDS as f64;
    match family {
        Family::NonInflectional => {
            // beta is 2 pi-periodic for this family: one period
            let mid = 0.5 * (ends.theta_0 + ends.theta_l);
            for i in 0..SEEDS {
                let beta = mid - PI + 2.0 * PI * grid(i);
                for v in modulus_seeds(0.0) {
                    out.push((beta, v));
                }
            }
        }
        Family::Inflectional { .. } => {
            let lo = ends.theta_0.max(ends.theta_l) - PI;
            let hi = ends.theta_0.min(ends.theta_l) + PI;
            if hi <= lo {
                return out;
            }
            for i in 0..SEEDS {
                let beta = lo + (hi - lo) * grid(i);
                let eta_min = (0.5 * (ends.theta_0 - beta))
                    .sin()
                    .abs()
                    .max((0.5 * (ends.theta_l - beta)).sin().abs());
                for v in modulus_seeds(eta_min) {
                    out.push((beta, v));
                }
            }
        }
    }
    out
}
