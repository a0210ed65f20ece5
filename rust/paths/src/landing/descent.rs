//! The energy descent of a landing (paper Sect. 4.1): from the pushed critical shape,
//! Newton on the reduced Hessian of the discrete strip's Lagrangian (the discrete `delta^2
//! V`, eqn `varia2`), shifted to be positive definite, with a line search and projection
//! back onto the end constraints (eqn `BCkinematic`): the energy (eqn `energydefinition`)
//! decreases at every step, down to a local minimum.

use super::discrete::{dot, max_abs};
use super::Discrete;

/// Iteration cap of one descent.
pub(super) const MAX_DESCENT: usize = 400;

/// A descent whose energy falls by less than `1e-10 (1 + E)` over `2 CRAWL` iterations
/// while its reduced gradient does not halve crawls along a flat valley (a loop sliding;
/// see `slide.rs`) and is stopped there as stalled: it would not converge within
/// [`MAX_DESCENT`], and a failing landing would pay for every one of its iterations.
const CRAWL: usize = 50;

/// The outcome of a descent.
#[derive(Debug, Clone)]
pub(super) struct Descent {
    pub(super) theta: Vec<f64>,
    pub(super) iterations: usize,
    /// the minimum was reached (else the descent stalled: no decrease of the energy, nor
    /// of the reduced gradient at the energy's resolution, before the tolerance)
    pub(super) converged: bool,
}

impl Discrete {
    /// Energy descent on the constraint manifold from the feasible `theta` to a local
    /// minimum: reduced gradient `|grad E + A^T lambda|_inf <= 1e-10` and reduced Hessian
    /// positive definite. Each iteration solves the KKT system of the Lagrangian Hessian
    /// shifted (where needed) to make the reduced Hessian positive definite, backtracks
    /// (Armijo) on the energy of the step projected back onto the constraints, so the
    /// energy decreases strictly; at a saddle (null gradient, negative curvature) it steps
    /// along the negative mode. `None` if it does not converge in `max_iter` iterations (or
    /// a KKT solve fails); a stall is returned as not [`Descent::converged`].
    pub(super) fn descend(&self, theta: &[f64], max_iter: usize) -> Option<Descent> {
        self.descend_forced(theta, max_iter, None)
    }

    /// The energy `E(theta) - f . theta` of the strip under the generalised force `f` on
    /// the interior rotations (none: the elastic energy, eqn `energydefinition`).
    pub(super) fn forced_energy(&self, theta: &[f64], force: Option<&[f64]>) -> f64 {
        let e = self.energy(theta);
        force.map_or(e, |f| e - dot(f, &theta[1..self.segments]))
    }

    /// [`Discrete::descend`] on the energy under the generalised force `force` on the
    /// interior rotations, `E(theta) - force . theta` (the force changes the gradient, not
    /// the Hessian): with a force along the unstable mode the strip is pushed past a fold
    /// of the discrete model that lies beyond the exact one (see `escape.rs`).
    pub(super) fn descend_forced(
        &self,
        theta: &[f64],
        max_iter: usize,
        force: Option<&[f64]>,
    ) -> Option<Descent> {
        const GTOL: f64 = 1e-10;
        let mut t = theta.to_vec();
        let mut e = self.forced_energy(&t, force);
        let mut small = 0;
        // (energy, reduced gradient) every CRAWL iterations: a crawl is cut short
        let mut marks: Vec<(f64, f64)> = Vec::new();
        for it in 0..max_iter {
            let g = self.forced_gradient(&t, force);
            let a = self.jacobian(&t);
            let (lam, r) = self.multipliers(&g, &a);
            let rn = max_abs(&r);
            if it % CRAWL == 0 {
                marks.push((e, rn));
                if let [.., (e0, r0), _, (e2, r2)] = marks[..] {
                    if it >= 2 * CRAWL && e0 - e2 < 1e-10 * (1.0 + e.abs()) && r2 > 0.5 * r0 {
                        return Some(Descent {
                            theta: t,
                            iterations: it,
                            converged: false,
                        });
                    }
                }
            }
            let kkt = self.kkt(&t, lam, a);
            let neg = kkt.count_below(0.0);
            if rn <= GTOL && neg == Some(0) {
                // one more Newton step if it still lowers the gradient, then done
                small += 1;
                if small > 1 {
                    return Some(Descent {
                        theta: t,
                        iterations: it,
                        converged: true,
                    });
                }
            }
            // the shift that makes the reduced Hessian positive definite: the first of
            // 1e-4 4^k with `W + shift` reduced-positive, doubled (the lowest shifted
            // eigenvalue then lies between shift/2 and 7 shift/8)
            let shift = if neg == Some(0) {
                0.0
            } else {
                let mut sg = 1e-4;
                while kkt.count_below(-sg) != Some(0) {
                    sg *= 4.0;
                    if sg > 1e6 {
                        return None;
                    }
                }
                2.0 * sg
            };
            let minus_r: Vec<f64> = r.iter().map(|x| -x).collect();
            let mut dx = kkt.solve(shift, &minus_r, [0.0; 2])?.x;
            if rn <= GTOL && neg != Some(0) {
                // a saddle: along the negative mode, to the lower side
                let (_, v) = kkt.lowest(1e-6, true)?;
                dx = v?.iter().map(|x| 0.1 * x).collect();
                let slope = dot(&r, &dx);
                if slope > 0.0 {
                    dx.iter_mut().for_each(|x| *x = -*x);
                }
            }
            // a trust region on the rotations: at most 0.5 rad a step
            let m = max_abs(&dx);
            if m > 0.5 {
                dx.iter_mut().for_each(|x| *x *= 0.5 / m);
            }
            let slope = dot(&r, &dx);
            match self.line_search(&t, &dx, (e, rn, slope), force) {
                Some((p, ep)) => {
                    t = p;
                    e = ep;
                }
                None => {
                    // no decrease at the resolution of the energy: converged if the
                    // gradient is at rounding level and the reduced Hessian positive
                    return Some(Descent {
                        theta: t,
                        iterations: it,
                        converged: rn <= 1e3 * GTOL && neg == Some(0),
                    });
                }
            }
        }
        None
    }

    /// The backtracking line search of [`Discrete::descend`] from `t` (energy `e`, reduced
    /// gradient `|r|_inf = rn`, slope `r . dx`) along `dx`, each trial projected back onto
    /// the constraints: the first of the steps `1, 1/2, ..` (at most 40) whose energy
    /// passes Armijo's test, or is flat at the energy's resolution with a smaller reduced
    /// gradient; `None` if none does.
    fn line_search(
        &self,
        t: &[f64],
        dx: &[f64],
        (e, rn, slope): (f64, f64, f64),
        force: Option<&[f64]>,
    ) -> Option<(Vec<f64>, f64)> {
        let mut step = 1.0;
        for _ in 0..40 {
            let mut trial = t.to_vec();
            for j in 1..self.segments {
                trial[j] += step * dx[j - 1];
            }
            if let Some(p) = self.project(&trial) {
                let ep = self.forced_energy(&p, force);
                let armijo = ep <= e + 1e-4 * step * slope.min(0.0) && ep < e;
                // at the resolution of the energy: no increase beyond rounding, and a
                // smaller reduced gradient
                let flat = ep <= e + 8.0 * f64::EPSILON * e.abs()
                    && rn < 1e-4
                    && max_abs(&self.reduced_gradient_forced(&p, force)) < 0.9 * rn;
                if armijo || flat {
                    return Some((p, ep));
                }
            }
            step *= 0.5;
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::super::matching::{distance, sampled_at_ends};
    use super::*;
    use snaprs_elastica::{equilibria, Ends, Family};
    use snaprs_stability::{judge, ScanOptions};

    #[test]
    fn the_discrete_minimum_next_to_a_stable_equilibrium() {
        // the stable p = 0 buckled strip at d = 0.5, theta_A = 0.1, theta_S = 0.5
        let ends = Ends::from_as(0.5, 0.1, 0.5).unwrap();
        let sh = equilibria(ends, 2)
            .into_iter()
            .filter(|s| s.family == Family::Inflectional { m: 2, p: 0 })
            .find(|s| judge(s, ScanOptions::default()).is_ok_and(|j| j.stable))
            .unwrap();
        let mut errs = Vec::new();
        for n in [64, 128] {
            let disc = Discrete::new(n, ends);
            let nodes = disc.nodes();
            let x = disc
                .project(&sampled_at_ends(&sh, &nodes).unwrap())
                .unwrap();
            let g = disc.constraints(&x);
            assert!(g[0].abs().max(g[1].abs()) <= 1e-14);
            let d = disc.descend(&x, MAX_DESCENT).unwrap();
            assert!(d.converged && d.iterations < 10, "{}", d.iterations);
            let r = disc.reduced_gradient(&d.theta);
            assert!(max_abs(&r) <= 1e-10);
            // a minimum: the lowest reduced eigenvalue is positive
            let (mu, v) = disc.unstable_mode(&d.theta).unwrap();
            assert!(mu > 0.0, "{mu}");
            assert_eq!((v[0], v[n]), (0.0, 0.0));
            // the multipliers are the reactions (eqn eptSP)
            let (lam, _) = disc.multipliers(&disc.gradient(&d.theta), &disc.jacobian(&d.theta));
            let (rx, ry) = sh.reactions();
            let h2 = 1.0 / (n * n) as f64;
            assert!((lam[0] - rx).abs() + (lam[1] - ry).abs() < 100.0 * h2 * rx.hypot(ry));
            // energy and rotations O(h^2) from the analytic ones
            let de = (disc.energy(&d.theta) - sh.energy()).abs();
            assert!(de < 50.0 * h2 * sh.energy(), "{de}");
            errs.push(distance(&d.theta, &sh, &nodes).unwrap());
        }
        let ratio = errs[0] / errs[1];
        assert!((3.5..4.5).contains(&ratio), "{errs:?}");
    }
}
