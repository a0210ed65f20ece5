//! The slide down a flat valley of the discrete strip (paper Sect. 4.1; the degenerate
//! snaps of type 2, a tight loop leaving a clamp, issue 13): where the unstable direction
//! of the critical state is the translation of a loop along the strip, the energy falls
//! by exponentially little per unit of travel (the loop's tails are straight to
//! `exp(-gamma s)`) while the valley is curved in `theta` (a translated loop is not the
//! loop plus a multiple of the mode): every straight step of the free descent
//! (`descent.rs`) leaves the valley floor by more than it gains and the line search
//! shortens it to a crawl.
//!
//! The slide follows the valley floor instead: a natural-parameter continuation of the
//! constrained minimum `min E(theta)` on the end constraints (eqn `BCkinematic`) and one
//! more, linear, `d . (theta - theta_k) = a |d|^2` (the displacement `a` along the
//! direction `d` imposed: first the unstable mode, then the secant of the last two
//! points), each point relaxed by Newton on the Lagrangian (the bordered KKT system of
//! `discrete.rs` with the third constraint eliminated by two solves). A point is taken
//! only where its energy is below the last one's: the energy falls strictly along the
//! slide, a descent path down the valley (the unstable manifold of the fold, to the
//! resolution of the steps), with the step doubled after a success and halved after a
//! failure. The free descent takes over where the strip has left the valley (the reduced
//! Hessian without the third constraint positive definite and the descent from there
//! converging within [`HANDOVER`] iterations).

use super::descent::MAX_DESCENT;
use super::discrete::{dot, max_abs};
use super::Discrete;

/// First displacement along the valley (`max |delta theta|`, radians).
pub const FIRST_SLIDE: f64 = 0.05;
/// Largest displacement of one slide step.
const MAX_SLIDE: f64 = 1.6;
/// Below this displacement the slide stops (the valley's floor turns up).
const MIN_SLIDE: f64 = 1e-4;
/// Energy rises below `FLAT (1 + E)` are flat (the rounding of the energy and the lattice's
/// periodic pinning of a loop, against the release of a snap).
const FLAT: f64 = 1e-10;
/// Most slide steps.
const MAX_STEPS: usize = 400;
/// Newton iterations of one relaxation.
const RELAX_ITER: usize = 30;
/// Iterations the free descent is given to take over from a slide point.
pub(super) const HANDOVER: usize = 40;

/// The end of a slide: the free descent's minimum.
#[derive(Debug, Clone)]
pub(super) struct Slid {
    pub(super) theta: Vec<f64>,
    /// Newton iterations of the relaxations and descents
    pub(super) iterations: usize,
    /// slide steps taken
    pub(super) steps: usize,
}

/// The end multipliers, the reduced gradient on the three constraints and the end
/// constraints' gradients.
type Along = ([f64; 2], Vec<f64>, [Vec<f64>; 2]);

/// `x` solving the `3 x 3` system `m x = b` (Cramer), `None` where singular.
fn solve3(m: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det3 = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let det = det3(m);
    if !(det.is_finite() && det.abs() > 1e-300) {
        return None;
    }
    let mut x = [0.0; 3];
    for (k, xk) in x.iter_mut().enumerate() {
        let mut mk = m;
        for i in 0..3 {
            mk[i][k] = b[i];
        }
        *xk = det3(mk) / det;
    }
    Some(x)
}

impl Discrete {
    /// The nearest point (Gauss-Newton on the minimal-norm correction) of `theta` meeting
    /// the end constraints and `d . (theta - base) = c` (`d` on the interior rotations).
    fn project_along(&self, theta: &[f64], d: &[f64], base: &[f64], c: f64) -> Option<Vec<f64>> {
        let n = self.segments;
        let mut t = theta.to_vec();
        for _ in 0..50 {
            let (g, a) = self.constraints_and_jacobian(&t);
            let g3 = (1..n).map(|j| d[j - 1] * (t[j] - base[j])).sum::<f64>() - c;
            if !(g[0].is_finite() && g[1].is_finite() && g3.is_finite()) {
                return None;
            }
            if g[0].abs().max(g[1].abs()).max(g3.abs()) <= 1e-14 {
                return Some(t);
            }
            let rows = [&a[0][..], &a[1][..], d];
            let mut m = [[0.0; 3]; 3];
            for i in 0..3 {
                for k in 0..3 {
                    m[i][k] = dot(rows[i], rows[k]);
                }
            }
            let mu = solve3(m, [g[0], g[1], g3])?;
            for j in 1..n {
                t[j] -= mu[0] * a[0][j - 1] + mu[1] * a[1][j - 1] + mu[2] * d[j - 1];
            }
        }
        let g = self.constraints(&t);
        (g[0].abs().max(g[1].abs()) <= 1e-12).then_some(t)
    }

    /// The reduced gradient of the energy on the end constraints and the linear one along
    /// `d`, with the end multipliers `lambda`.
    fn reduced_along(&self, theta: &[f64], d: &[f64]) -> Option<Along> {
        let g = self.gradient(theta);
        let a = self.jacobian(theta);
        let rows = [&a[0][..], &a[1][..], d];
        let mut m = [[0.0; 3]; 3];
        for i in 0..3 {
            for k in 0..3 {
                m[i][k] = dot(rows[i], rows[k]);
            }
        }
        let b = [-dot(rows[0], &g), -dot(rows[1], &g), -dot(rows[2], &g)];
        let lam = solve3(m, b)?;
        let r = (0..g.len())
            .map(|j| g[j] + lam[0] * a[0][j] + lam[1] * a[1][j] + lam[2] * d[j])
            .collect();
        Some(([lam[0], lam[1]], r, a))
    }

    /// The minimum of the energy on the end constraints and `d . (theta - base) = c`
    /// (the constraint met by `theta`), by Newton on the Lagrangian from `theta`: each
    /// step from the KKT system of the end constraints with the third one eliminated
    /// (`dx = y - nu z`, `y`, `z` its solutions for the reduced gradient and for `d`),
    /// shifted where the Hessian reduced onto all three constraints is not positive
    /// definite (its inertia: that on the end constraints, less one where `d . z > 0`,
    /// Haynsworth), with an Armijo line search projected back onto the three.
    /// `(theta, energy, iterations)`, or `None` where a solve fails.
    fn relax_along(
        &self,
        theta: Vec<f64>,
        d: &[f64],
        base: &[f64],
        c: f64,
    ) -> Option<(Vec<f64>, f64, usize)> {
        // (the free descent polishes the end of the slide to 1e-10)
        const GTOL: f64 = 1e-9;
        let mut t = theta;
        let mut e = self.energy(&t);
        for it in 0..RELAX_ITER {
            let (lam, r, a) = self.reduced_along(&t, d)?;
            let rn = max_abs(&r);
            if rn <= GTOL {
                return Some((t, e, it));
            }
            let kkt = self.kkt(&t, lam, a);
            let minus_r: Vec<f64> = r.iter().map(|x| -x).collect();
            let mut shift = 0.0;
            let dx = loop {
                let y = kkt.solve(shift, &minus_r, [0.0; 2])?;
                let z = kkt.solve(shift, d, [0.0; 2])?;
                let dz = dot(d, &z.x);
                let neg = (y.neg_reduced + usize::from(dz > 0.0)).checked_sub(1);
                if neg == Some(0) && dz != 0.0 {
                    let nu = dot(d, &y.x) / dz;
                    break y
                        .x
                        .iter()
                        .zip(&z.x)
                        .map(|(yi, zi)| yi - nu * zi)
                        .collect::<Vec<f64>>();
                }
                shift = if shift == 0.0 { 2e-4 } else { 4.0 * shift };
                if shift > 1e7 {
                    return None;
                }
            };
            let mut dx = dx;
            let m = max_abs(&dx);
            if m > 0.5 {
                dx.iter_mut().for_each(|x| *x *= 0.5 / m);
            }
            let slope = dot(&r, &dx);
            let mut step = 1.0;
            let mut next = None;
            for _ in 0..12 {
                let mut trial = t.clone();
                for j in 1..self.segments {
                    trial[j] += step * dx[j - 1];
                }
                if let Some(p) = self.project_along(&trial, d, base, c) {
                    let ep = self.energy(&p);
                    if ep <= e + 1e-4 * step * slope.min(0.0) && ep < e {
                        next = Some((p, ep));
                        break;
                    }
                }
                step *= 0.5;
            }
            // no decrease at the resolution of the energy: the constrained minimum
            let Some((p, ep)) = next else {
                return Some((t, e, it));
            };
            t = p;
            e = ep;
        }
        Some((t, e, RELAX_ITER))
    }

    /// The slide from the feasible `x0` along the valley whose first direction is `dir`
    /// (at the nodes, zero at the ends; the side of the unstable mode), down to where the
    /// free descent takes over (see the module docs): the free descent's minimum, or
    /// `None` where the slide does not lower the energy at all or the descent never
    /// converges.
    pub(super) fn slide(&self, x0: &[f64], dir: &[f64]) -> Option<Slid> {
        let n = self.segments;
        let unit = |v: Vec<f64>| -> Option<Vec<f64>> {
            let m = max_abs(&v);
            (m > 0.0 && m.is_finite()).then(|| v.iter().map(|x| x / m).collect())
        };
        let mut d = unit(dir[1..n].to_vec())?;
        let mut t = x0.to_vec();
        let mut e = self.energy(&t);
        let (mut e_start, flat) = (e, FLAT * (1.0 + e.abs()));
        let mut best = e;
        let mut a = FIRST_SLIDE;
        let (mut iterations, mut steps) = (0, 0);
        for _ in 0..MAX_STEPS {
            if a < MIN_SLIDE {
                break;
            }
            let c = a * dot(&d, &d);
            let mut trial = t.clone();
            for j in 1..n {
                trial[j] += a * d[j - 1];
            }
            let relaxed = self
                .project_along(&trial, &d, &t, c)
                .and_then(|p| self.relax_along(p, &d, &t, c));
            let Some((x, ex, it)) = relaxed else {
                a *= 0.5;
                continue;
            };
            iterations += it;
            if ex.is_nan() || ex >= best + flat {
                a *= 0.5;
                continue;
            }
            // on along the secant of the last two points
            let secant: Vec<f64> = (1..n).map(|j| x[j] - t[j]).collect();
            t = x;
            e = ex;
            if steps == 0 {
                // the reference: the first relaxed point (the sampled critical shape is
                // not a discrete equilibrium; its relaxation is no slide)
                (e_start, best) = (e, e);
            }
            best = best.min(e);
            steps += 1;
            a = (2.0 * a).min(MAX_SLIDE);
            if let Some(s) = unit(secant) {
                d = s;
            }
            // the free descent takes over where the strip is in a basin, below the start
            if e < e_start - flat && self.free_positive(&t) {
                if let Some(dsc) = self.descend(&t, HANDOVER) {
                    iterations += dsc.iterations;
                    if dsc.converged {
                        return Some(Slid {
                            theta: dsc.theta,
                            iterations,
                            steps,
                        });
                    }
                }
            }
        }
        if steps == 0 || best >= e_start - flat {
            return None;
        }
        let dsc = self.descend(&t, MAX_DESCENT)?;
        iterations += dsc.iterations;
        dsc.converged.then_some(Slid {
            theta: dsc.theta,
            iterations,
            steps,
        })
    }

    /// Whether the reduced Hessian on the end constraints is positive definite at `theta`.
    fn free_positive(&self, theta: &[f64]) -> bool {
        let g = self.gradient(theta);
        let a = self.jacobian(theta);
        let (lam, _) = self.multipliers(&g, &a);
        self.kkt(theta, lam, a).count_below(0.0) == Some(0)
    }
}
