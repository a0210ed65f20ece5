//! All equilibria of given end conditions: every family with `m <= m_max`, Newton from
//! each cell of the sampled residual that brackets a root ([`crate::bracket`]), deduplicated.
//!
//! [`seeded`] is the first, brute-force enumerator (Newton from every point of a seed
//! grid, ~1000 times slower); it stays as the independent reference the tests compare
//! the fast one with.

use crate::bracket::{self, Frame, Resolution};
use crate::corner::newton_corner;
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

/// Every equilibrium of `ends` with `m <= m_max`, sorted by family and energy. The
/// rotations are first shifted by `2 j pi` so that `theta_A` lies in `[-pi, pi]` (eqn
/// `shiftingrule`) and the solutions shifted back (eqn `transfperiod`), so
/// `theta_A = 1000` costs the same as `theta_A = 0`.
///
/// Degenerate end conditions, where the elliptic parametrisation does not hold:
/// - `d = l`: only the straight strip ([`Shape::straight`]), if `theta_0 = theta_l = 2 j pi`;
///   otherwise no equilibrium;
/// - the force-free circular arc ([`Shape::force_free`]), where its chord is `(d, 0)`
///   (for example `d = 0`, `theta_S = pi`: the closed circle);
/// - `d = 0`, `theta_0 = theta_l`: the closed figure-eight (and its `m/2`-fold covers)
///   can be clamped at any of its points, a continuum of equilibria of equal energy; one
///   representative per `(m, p)`, clamped at the point of largest curvature
///   (`beta = theta_0`), is returned with [`Shape::continuum`] set.
pub fn equilibria(ends: Ends, m_max: u32) -> Vec<Shape> {
    equilibria_with(ends, m_max, bracket::RESOLUTION)
}

/// [`equilibria`] with the sampling resolution of the windows given.
///
/// For `d < l` the energy has a minimiser, which is stable and so has `m <= 2` (paper,
/// Sect. 4): an empty answer with `m_max >= 2` is a miss, and the search is repeated on
/// grids [`RETRY_FACTORS`] times finer.
pub fn equilibria_with(ends: Ends, m_max: u32, res: Resolution) -> Vec<Shape> {
    equilibria_framed(ends, &Frame::new(ends.d, ends.theta_s(), m_max, res))
}

/// [`equilibria_with`] on the samples of `frame`, built for this `d` and (up to rounding)
/// this `theta_S`, with its `m_max` and resolution: the end conditions of a map's column at
/// fixed `theta_S` share one ([`Frame`]: the samples of `A_m(l)`, `B_m(l)` do not depend on
/// `theta_A`).
pub fn equilibria_framed(ends: Ends, frame: &Frame) -> Vec<Shape> {
    let (m_max, res) = (frame.m_max, frame.res);
    shifted(ends, |base| {
        special(base, m_max, |b| {
            let mut found = Found::default();
            from_cells(b, frame.cells(b), &mut found);
            for f in RETRY_FACTORS {
                if !found.shapes.is_empty() || m_max < 2 {
                    break;
                }
                let finer = Resolution {
                    beta: res.beta * f,
                    v: res.v * f,
                };
                from_cells(b, bracket::cells(b, m_max, finer), &mut found);
            }
            found
        })
    })
}

/// Refinements tried when a search with `m_max >= 2` finds nothing at `d < l`.
pub const RETRY_FACTORS: [usize; 2] = [2, 4];

/// The brute-force enumerator: Newton from every point of a `SEEDS x SEEDS` grid in each
/// family's window (`v <= V_MAX`, so not next to `d = l`). Slow; a reference for tests.
pub fn seeded(ends: Ends, m_max: u32) -> Vec<Shape> {
    shifted(ends, |base| {
        special(base, m_max, |b| {
            let mut found = Found::default();
            from_seeds(b, m_max, &mut found);
            found
        })
    })
}

/// Rotations within this of `2 j pi` count as `2 j pi` at `d = l`; chords within this of
/// `(d, 0)` make the force-free arc an equilibrium.
pub const DEGENERATE_TOL: f64 = 1e-12;

/// The degenerate cases of [`equilibria`] around a regular enumeration `solve`.
fn special(ends: Ends, m_max: u32, solve: impl Fn(Ends) -> Found) -> Vec<Shape> {
    if ends.d == 1.0 {
        let straight = ends.theta_0.abs() <= DEGENERATE_TOL && ends.theta_l.abs() <= DEGENERATE_TOL;
        return if straight {
            vec![Shape::straight(ends)]
        } else {
            Vec::new()
        };
    }
    let mut found = solve(ends);
    // a loop between straight tails with the clamps at them (crate::tails), in place of
    // the copies Newton left at its residual floor
    if let Some(sh) = crate::tails::loop_between_tails(ends) {
        found.replace(sh);
    }
    if let Some(arc) = Shape::force_free(ends, DEGENERATE_TOL) {
        // next to xi = 0 the family degenerates (beta is free, the residual is O(xi^2)
        // for every beta): the near-roots Newton settles on there, with a vanishing load
        // and the arc's energy, are the arc, which replaces them
        let e = arc.energy();
        found.shapes.retain(|(s, _)| {
            !(s.family == Family::NonInflectional
                && s.gamma_l() < 1e-3
                && (s.energy() - e).abs() <= 1e-8 * (1.0 + e))
        });
        found.replace(arc);
    }
    if ends.d == 0.0 && ends.theta_0 == ends.theta_l {
        let closed =
            |f: Family| matches!(f, Family::Inflectional { m, .. } if m >= 2 && m % 2 == 0);
        found.shapes.retain(|(s, _)| !closed(s.family));
        for family in families(m_max).into_iter().filter(|&f| closed(f)) {
            if let Some(mut sh) = figure_eight(family, ends) {
                sh.continuum = true;
                found.add(sh);
            }
        }
    }
    let mut out: Vec<Shape> = found.shapes.into_iter().map(|(s, _)| s).collect();
    sort(&mut out);
    out
}

/// The figure-eight of `family` (even `m >= 2`) clamped at its point of largest curvature
/// (`beta = theta_0`, `omega_0 = 0`) at `d = 0`, `theta_0 = theta_l`: `m/2` whole periods,
/// `A_m(l) = 2 E(eta)/K(eta) - 1 = 0`, solved for `v` by bisection (`B_m(l) = 0` holds).
fn figure_eight(family: Family, ends: Ends) -> Option<Shape> {
    let r0 = |v: f64| {
        Shape::at(family, ends, ends.theta_0, v)
            .ok()
            .map(|s| s.residual()[0])
    };
    // 2E/K - 1 decreases from 1 (eta = 0) to -1 (eta = 1); the root is eta ~ 0.9089
    let (mut lo, mut hi) = (0.5, 5.0);
    let (flo, fhi) = (r0(lo)?, r0(hi)?);
    if flo.signum() == fhi.signum() {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid == lo || mid == hi {
            break;
        }
        let fm = r0(mid)?;
        if fm.signum() == flo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Shape::at(family, ends, ends.theta_0, 0.5 * (lo + hi)).ok()
}

fn shifted(ends: Ends, solve: impl Fn(Ends) -> Vec<Shape>) -> Vec<Shape> {
    let (base, shift) = ends.shifted();
    let found = solve(base);
    if shift == 0.0 {
        return found;
    }
    found
        .into_iter()
        .filter_map(|sh| sh.rotated(ends, shift))
        .collect()
}

/// Distinct equilibria, each with its physical signature `(M_0, M_l, R_x, R_y, energy)`.
/// Two solutions with the same signature are one equilibrium (with `theta(0)`, `M_0` and
/// the reactions given, the equilibrium equation has one solution), whatever their
/// parameters: this merges the copies Newton reaches with different `beta` where the
/// parametrisation is ill-conditioned, and the shapes on the edge between families `m`
/// and `m + 1` (an end with zero curvature), kept under the smaller family.
#[derive(Default)]
struct Found {
    shapes: Vec<(Shape, [f64; 5])>,
}

impl Found {
    fn add(&mut self, sh: Shape) {
        let Some(sh) = canonical(sh) else { return };
        let Ok((m0, ml)) = sh.end_moments() else {
            return;
        };
        let (rx, ry) = sh.reactions();
        let sig = [m0, ml, rx, ry, sh.energy()];
        if !sig.iter().all(|x| x.is_finite()) {
            return;
        }
        match self
            .shapes
            .iter()
            .position(|(_, o)| same_signature(o, &sig))
        {
            Some(i) => {
                if sh.family < self.shapes[i].0.family {
                    self.shapes[i] = (sh, sig);
                }
            }
            None => match self.shapes.iter().position(|(o, os)| {
                close_signature(os, &sig, DOUBLE_ROOT) && one_double_root(o, &sh)
            }) {
                // a double root: one copy stands for it, the one with the resultant
                // nearest the chord's bisector `theta_A` (at a symmetric bifurcation,
                // `theta_A = 0`, the symmetric state `beta = 0`)
                Some(i) => {
                    let ta = sh.ends.theta_a();
                    if (sh.beta - ta).abs() < (self.shapes[i].0.beta - ta).abs() {
                        self.shapes[i] = (sh, sig);
                    }
                }
                None => self.shapes.push((sh, sig)),
            },
        }
    }

    /// Adds `sh` in place of every solution with its signature.
    fn replace(&mut self, sh: Shape) {
        let mut one = Found::default();
        one.add(sh);
        let Some((sh, sig)) = one.shapes.pop() else {
            return;
        };
        self.shapes.retain(|(_, o)| !same_signature(o, &sig));
        self.shapes.push((sh, sig));
    }

    /// Whether a root of `family` is known inside `leaf`.
    fn holds(&self, ends: Ends, leaf: &bracket::Cell) -> bool {
        self.shapes
            .iter()
            .any(|(o, _)| o.family == leaf.family && leaf.holds(ends, o.beta, o.v, 0.0))
    }
}

/// Equal signatures to `1e-9` relative, each quantity against the size of its kind: the end
/// moments against the larger moment, the reactions against the larger component (so the
/// `R_y ~ 1e-9` of a symmetric shape under `R_x ~ 100`, ill-determined where the Jacobian
/// is nearly singular at a bifurcation, does not keep copies apart), the energy against
/// itself.
fn same_signature(a: &[f64; 5], b: &[f64; 5]) -> bool {
    close_signature(a, b, 1e-9)
}

/// Signatures of one family closer than this (relative, as [`same_signature`]) may be one
/// double root ([`one_double_root`]): Newton's copies of a triple root spread along its
/// valley by `~cbrt(residual)` (`beta` over `6e-6` at the cusp of the snap curve at
/// `d = 0.5`, the end moments over `~3e-5` of themselves).
pub const DOUBLE_ROOT: f64 = 1e-4;

/// `|r|_inf` of eqn `sistPOSnoflex` at `sh`.
fn residual_norm(sh: &Shape) -> f64 {
    let r = sh.residual();
    r[0].abs().max(r[1].abs())
}

/// Whether two solutions of one family are copies of one double root (a fold of the
/// end-condition system: the critical states of the snap curves, `det J = 0`). Newton
/// converges only linearly there and stops anywhere along the fold's null direction
/// within `~sqrt(residual)`, so the copies differ by far more than [`same_signature`]'s
/// `1e-9`; what they share is the valley between them: along the segment joining them the
/// residual stays at their own level, where between two distinct roots that close (a pair
/// next to a fold, `h` apart) it rises like `h^2`. At a pitchfork (a triple root: the cusp
/// of a snap curve on `theta_A = 0`) the valley is curved (`v - v_c ~ beta^2`) and the
/// segment leaves it, so each point of the segment is first brought back onto the valley
/// ([`onto_valley`]): what stays is the residual along it, `~h^3` between the copies of a
/// triple root and `~h^2` between two distinct roots.
fn one_double_root(a: &Shape, b: &Shape) -> bool {
    if a.family != b.family {
        return false;
    }
    let bound = 4.0 * residual_norm(a).max(residual_norm(b)) + crate::newton::RESIDUAL_TOL;
    [0.25, 0.5, 0.75].iter().all(|&t| {
        let beta = a.beta + t * (b.beta - a.beta);
        let v = a.v + t * (b.v - a.v);
        Shape::at(a.family, a.ends, beta, v).is_ok_and(|m| onto_valley(m, bound))
    })
}

/// Whether `sh`, a point between two solutions, is within `bound` of the residual's
/// valley: its residual, or that after up to three Gauss-Newton steps along the
/// Jacobian's larger singular direction only (the valley of a double root is the
/// smaller's: those steps leave the position along it alone).
fn onto_valley(mut sh: Shape, bound: f64) -> bool {
    for _ in 0..3 {
        if residual_norm(&sh) <= bound {
            return true;
        }
        let r = sh.residual();
        let j = sh.jacobian_v();
        // the larger eigenpair of J^T J: (lambda, w), sigma = sqrt(lambda), u = J w / sigma
        let (p, q, c) = (
            j[0][0] * j[0][0] + j[1][0] * j[1][0],
            j[0][0] * j[0][1] + j[1][0] * j[1][1],
            j[0][1] * j[0][1] + j[1][1] * j[1][1],
        );
        let lambda = 0.5 * (p + c) + (0.25 * (p - c) * (p - c) + q * q).sqrt();
        let (w0, w1) = if (lambda - p).abs() >= (lambda - c).abs() {
            (q, lambda - p)
        } else {
            (lambda - c, q)
        };
        let wn = w0.hypot(w1);
        if !(lambda > 0.0 && wn > 0.0 && lambda.is_finite()) {
            return false;
        }
        let (w0, w1) = (w0 / wn, w1 / wn);
        // J w = sigma u: the step -(u . r)/sigma w = -((J w) . r)/lambda w
        let jw = [j[0][0] * w0 + j[0][1] * w1, j[1][0] * w0 + j[1][1] * w1];
        let step = -(jw[0] * r[0] + jw[1] * r[1]) / lambda;
        match Shape::at(sh.family, sh.ends, sh.beta + step * w0, sh.v + step * w1) {
            Ok(next) => sh = next,
            Err(_) => return false,
        }
    }
    residual_norm(&sh) <= bound
}

/// [`same_signature`] to `tol` relative.
fn close_signature(a: &[f64; 5], b: &[f64; 5], tol: f64) -> bool {
    let scale = |i: usize, j: usize| {
        1.0 + [a[i], a[j], b[i], b[j]]
            .iter()
            .fold(0.0f64, |m, x| m.max(x.abs()))
    };
    let (moments, reactions) = (scale(0, 1), scale(2, 3));
    let scales = [
        moments,
        moments,
        reactions,
        reactions,
        1.0 + a[4].abs().max(b[4].abs()),
    ];
    (0..5).all(|k| (a[k] - b[k]).abs() <= tol * scales[k])
}

/// How far outside a bracketing leaf (in multiples of its size) the root of its corners'
/// bilinear interpolant may lie for Newton to run from it ([`bracket::Cell::predicted`]).
/// A leaf is a sixteenth of a grid cell, over which the residual is close to bilinear;
/// the leaves without such a root (about two thirds of them at random end conditions)
/// sent Newton to roots outside them, found again from their corners.
pub const LEAF_SLACK: f64 = 0.5;

fn from_cells(ends: Ends, cells: Vec<bracket::Cell>, found: &mut Found) {
    for cell in cells {
        let mut explained = false;
        for leaf in cell.leaves(ends) {
            // a root already found in this leaf is the one it brackets
            if found.holds(ends, &leaf) {
                explained = true;
                continue;
            }
            // Newton from the root of the corners' bilinear interpolant; a leaf whose
            // interpolant has none within half its size brackets by its signs alone (the
            // zero lines of the two components cross its edges but not each other there)
            let Some((b, v)) = leaf.predicted(ends, LEAF_SLACK) else {
                continue;
            };
            let hit = newton(leaf.family, ends, b, v).ok();
            let inside = hit.is_some_and(|sh| leaf.holds(ends, sh.beta, sh.v, 0.5));
            explained |= inside;
            if let Some(sh) = hit {
                found.add(sh);
            }
            if hit.is_some() && !inside {
                // the prediction led to another root: the one the leaf brackets is sought
                // from its corners (no root at all from inside a small bracketing
                // leaf is a jump of the residual, not a root)
                for (b, v) in leaf.corner_seeds(ends) {
                    if let Ok(sh) = newton(leaf.family, ends, b, v) {
                        let inside = leaf.holds(ends, sh.beta, sh.v, 0.5);
                        found.add(sh);
                        if inside {
                            explained = true;
                            break;
                        }
                    }
                }
            }
        }
        // a bracketing cell, or one on the window's lower edge (roots on the edge itself,
        // where m changes, sit on the cell's boundary and need not bracket), whose leaves
        // gave nothing: Newton from its centre
        if !explained && (cell.brackets() || cell.on_edge()) && !found.holds(ends, &cell) {
            let (b, v) = cell.centre(ends);
            let hit = newton(cell.family, ends, b, v).ok();
            let inside = hit.is_some_and(|sh| cell.holds(ends, sh.beta, sh.v, 0.5));
            if let Some(sh) = hit {
                found.add(sh);
            }
            // next to the kink of the window's lower edge both ends are close to an
            // inflection: Newton in the end amplitudes, where the shape is smooth
            if !inside && cell.on_edge() && at_kink(ends, &cell) {
                for (b, v) in std::iter::once((b, v)).chain(cell.corner_seeds(ends)) {
                    if let Ok(sh) = newton_corner(cell.family, ends, b, v) {
                        let inside = cell.holds(ends, sh.beta, sh.v, 0.5);
                        found.add(sh);
                        if inside {
                            break;
                        }
                    }
                }
            }
        }
    }
}

/// Whether an inflectional cell touches a kink of the window's lower edge, `beta =
/// theta_A + j pi` (where both ends bind, [`crate::corner`]), or is within its own width
/// of one.
fn at_kink(ends: Ends, cell: &bracket::Cell) -> bool {
    let (mut b0, mut b1) = (f64::INFINITY, f64::NEG_INFINITY);
    for (b, _) in cell.corners {
        b0 = b0.min(b);
        b1 = b1.max(b);
    }
    let w = b1 - b0;
    let ta = ends.theta_a();
    (-2..=2).any(|j| {
        let kink = ta + j as f64 * PI;
        kink >= b0 - w && kink <= b1 + w
    })
}

fn sort(found: &mut [Shape]) {
    found.sort_by(|a, b| {
        a.family
            .cmp(&b.family)
            .then(a.energy().total_cmp(&b.energy()))
    });
}

fn from_seeds(ends: Ends, m_max: u32, found: &mut Found) {
    for family in families(m_max) {
        for (beta, v) in seeds(family, ends) {
            if let Ok(sh) = newton(family, ends, beta, v) {
                found.add(sh);
            }
        }
    }
}

/// The representative of an equilibrium: for the non-inflectional family `beta` is
/// `2 pi`-periodic (the same rotation field), so it is brought into the period centred on
/// `theta_A`; shapes whose energy or fields are not finite are dropped.
fn canonical(sh: Shape) -> Option<Shape> {
    let sh = match sh.family {
        Family::NonInflectional if sh.v > 0.0 => {
            let mid = sh.ends.theta_a();
            // into [mid - pi, mid + pi)
            let j = ((sh.beta - mid) / (2.0 * PI) + 0.5).floor();
            if j == 0.0 {
                sh
            } else {
                Shape::at(sh.family, sh.ends, sh.beta - 2.0 * PI * j, sh.v).ok()?
            }
        }
        _ => sh,
    };
    let finite = sh.energy().is_finite()
        && sh.residual().iter().all(|r| r.is_finite())
        && sh.gamma_l().is_finite();
    finite.then_some(sh)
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
