//! All equilibria of given end conditions: every family with `m <= m_max`, Newton from
//! each cell of the sampled residual that brackets a root ([`crate::scan`]), deduplicated.
//!
//! [`seeded`] is the first, brute-force enumerator (Newton from every point of a seed
//! grid, ~1000 times slower); it stays as the independent reference the tests compare
//! the fast one with.

use crate::ends::Ends;
use crate::newton::newton;
use crate::scan::{self, Resolution};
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

/// Every equilibrium of `ends` with `m <= m_max`, sorted by family and energy. The
/// rotations are first shifted by `2 j pi` so that `theta_A` lies in `[-pi, pi]` (eqn
/// `shiftingrule`) and the solutions shifted back (eqn `transfperiod`), so
/// `theta_A = 1000` costs the same as `theta_A = 0`.
pub fn equilibria(ends: Ends, m_max: u32) -> Vec<Shape> {
    equilibria_with(ends, m_max, scan::RESOLUTION)
}

/// [`equilibria`] with the sampling resolution of the windows given.
pub fn equilibria_with(ends: Ends, m_max: u32, res: Resolution) -> Vec<Shape> {
    shifted(ends, |base| from_cells(base, m_max, res))
}

/// The brute-force enumerator: Newton from every point of a `SEEDS x SEEDS` grid in each
/// family's window (`v <= V_MAX`, so not next to `d = l`). Slow; a reference for tests.
pub fn seeded(ends: Ends, m_max: u32) -> Vec<Shape> {
    shifted(ends, |base| from_seeds(base, m_max))
}

fn shifted(ends: Ends, solve: impl Fn(Ends) -> Vec<Shape>) -> Vec<Shape> {
    let (base, shift) = ends.shifted();
    let found = solve(base);
    if shift == 0.0 {
        return found;
    }
    found
        .into_iter()
        .filter_map(|sh| Shape::at(sh.family, ends, sh.beta + shift, sh.v).ok())
        .collect()
}

fn from_cells(ends: Ends, m_max: u32, res: Resolution) -> Vec<Shape> {
    let mut found: Vec<Shape> = Vec::new();
    let add = |sh: Shape, found: &mut Vec<Shape>| {
        if let Some(sh) = canonical(sh) {
            if !found.iter().any(|o| same(o, &sh)) {
                found.push(sh);
            }
        }
    };
    for cell in scan::cells(ends, m_max, res) {
        for leaf in cell.leaves(ends) {
            // a root already found in this leaf is the one it brackets
            let known = found
                .iter()
                .any(|o| o.family == leaf.family && leaf.holds(ends, o.beta, o.v, 0.0));
            if known {
                continue;
            }
            let (b, v) = leaf.centre(ends);
            let hit = newton(leaf.family, ends, b, v).ok();
            let inside = hit.is_some_and(|sh| leaf.holds(ends, sh.beta, sh.v, 0.5));
            if let Some(sh) = hit {
                add(sh, &mut found);
            }
            if hit.is_some() && !inside {
                // the centre led to another root: the one the leaf brackets is sought
                // from its corners (no root at all from the centre of a small bracketing
                // leaf is a jump of the residual, not a root)
                for (b, v) in leaf.corner_seeds(ends) {
                    if let Ok(sh) = newton(leaf.family, ends, b, v) {
                        let inside = leaf.holds(ends, sh.beta, sh.v, 0.5);
                        add(sh, &mut found);
                        if inside {
                            break;
                        }
                    }
                }
            }
        }
    }
    sort(&mut found);
    found
}

fn sort(found: &mut [Shape]) {
    found.sort_by(|a, b| {
        a.family
            .cmp(&b.family)
            .then(a.energy().total_cmp(&b.energy()))
    });
}

fn from_seeds(ends: Ends, m_max: u32) -> Vec<Shape> {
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
    sort(&mut found);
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
                Shape::at(sh.family, sh.ends, sh.beta - 2.0 * PI * j, sh.v).ok()?
            }
        }
        Family::Inflectional { .. } => sh,
    };
    let finite = sh.energy().is_finite()
        && sh.residual().iter().all(|r| r.is_finite())
        && sh.gamma_l().is_finite();
    finite.then_some(sh)
}

/// The same equilibrium reached twice (same family, same `beta` and `v = atanh k` to
/// 1e-8; `v` relative, as it grows without bound next to the separatrix).
fn same(a: &Shape, b: &Shape) -> bool {
    a.family == b.family
        && (a.beta - b.beta).abs() < 1e-8
        && (a.v - b.v).abs() < 1e-8 * (1.0 + a.v.abs())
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
