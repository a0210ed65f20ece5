//! The discrete strip of a landing (paper Sect. 2, eqns `BCkinematics`, `BCkinematic`,
//! `BCkinematicdef`, `energydefinition`; the second variation of Sect. 3.1, eqn `varia2`):
//! `N` segments of length `h = l/N`, the node rotations `theta_0 .. theta_N` with the two
//! end values fixed, the energy `sum (theta_{i+1} - theta_i)^2 / (2h)`, the end position
//! `h sum cos phi_i = d`, `h sum sin phi_i = 0` with `phi_i` the midpoint rotation of
//! segment `i` (chord frame of [`Shape::xy`](snaprs_elastica::Shape::xy)).
//!
//! Its energy, constraints and their derivatives, the least-squares multipliers (the
//! reaction, eqn `eptSP`), the projection onto the constraints, and the KKT system of the
//! Lagrangian ([`Kkt`], whose algebra lives in `snaprs_stability::kkt`) with the lowest
//! mode of the reduced Hessian. The energy descent on it is in `descent.rs`.

use snaprs_elastica::Ends;
use snaprs_stability::Kkt;

pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

pub(super) fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// The discrete strip at given ends: `N` segments, the interior node rotations free.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Discrete {
    pub segments: usize,
    pub ends: Ends,
}

impl Discrete {
    /// The discrete strip with `segments` segments at `ends`.
    pub fn new(segments: usize, ends: Ends) -> Discrete {
        Discrete { segments, ends }
    }

    pub(super) fn h(&self) -> f64 {
        1.0 / self.segments as f64
    }

    /// Nodes `s_i = i h`, `i = 0..=N`.
    pub fn nodes(&self) -> Vec<f64> {
        (0..=self.segments).map(|i| i as f64 * self.h()).collect()
    }

    /// Elastic energy `sum (theta_{i+1} - theta_i)^2 / (2h)` of the node rotations
    /// (eqn `energydefinition` by the midpoint rule on the curvature).
    pub fn energy(&self, theta: &[f64]) -> f64 {
        let h = self.h();
        theta.windows(2).map(|w| (w[1] - w[0]).powi(2)).sum::<f64>() / (2.0 * h)
    }

    /// End-position residual `(h sum cos phi_i - d, h sum sin phi_i)` (eqn `BCkinematic`
    /// in the chord frame, `phi_i` the midpoint rotation of segment `i`).
    pub fn constraints(&self, theta: &[f64]) -> [f64; 2] {
        let sc = Self::midpoint_sin_cos(theta);
        self.constraints_of(&sc)
    }

    /// `(sin phi_i, cos phi_i)` of the midpoint rotations of the segments.
    fn midpoint_sin_cos(theta: &[f64]) -> Vec<(f64, f64)> {
        theta
            .windows(2)
            .map(|w| (0.5 * (w[0] + w[1])).sin_cos())
            .collect()
    }

    /// [`Discrete::constraints`] from the midpoint `(sin, cos)`.
    fn constraints_of(&self, sc: &[(f64, f64)]) -> [f64; 2] {
        let h = self.h();
        let (mut c, mut s) = (0.0, 0.0);
        for (sp, cp) in sc {
            c += cp;
            s += sp;
        }
        [h * c - self.ends.d, h * s]
    }

    /// The constraint residual and its gradients (one evaluation of the midpoint
    /// rotations' sines and cosines for both).
    pub(super) fn constraints_and_jacobian(&self, theta: &[f64]) -> ([f64; 2], [Vec<f64>; 2]) {
        let sc = Self::midpoint_sin_cos(theta);
        (self.constraints_of(&sc), self.jacobian_of(&sc))
    }

    /// The two constraint gradients with respect to the interior rotations.
    pub(super) fn jacobian(&self, theta: &[f64]) -> [Vec<f64>; 2] {
        self.jacobian_of(&Self::midpoint_sin_cos(theta))
    }

    /// [`Discrete::jacobian`] from the midpoint `(sin, cos)`.
    fn jacobian_of(&self, sc: &[(f64, f64)]) -> [Vec<f64>; 2] {
        let h = self.h();
        let n = self.segments;
        let mut a0 = Vec::with_capacity(n - 1);
        let mut a1 = Vec::with_capacity(n - 1);
        for j in 1..n {
            a0.push(-0.5 * h * (sc[j - 1].0 + sc[j].0));
            a1.push(0.5 * h * (sc[j - 1].1 + sc[j].1));
        }
        [a0, a1]
    }

    /// Energy gradient with respect to the interior rotations.
    pub(super) fn gradient(&self, theta: &[f64]) -> Vec<f64> {
        let h = self.h();
        (1..self.segments)
            .map(|j| (2.0 * theta[j] - theta[j - 1] - theta[j + 1]) / h)
            .collect()
    }

    /// The least-squares multipliers `lambda = (R_x, R_y)` (eqn `eptSP`:
    /// `V = E + R_x (int cos - d) + R_y int sin`) and the reduced gradient
    /// `grad E + A^T lambda` (the gradient projected onto the tangent space).
    pub(super) fn multipliers(&self, g: &[f64], a: &[Vec<f64>; 2]) -> ([f64; 2], Vec<f64>) {
        let m = [
            [dot(&a[0], &a[0]), dot(&a[0], &a[1])],
            [dot(&a[1], &a[0]), dot(&a[1], &a[1])],
        ];
        let b = [-dot(&a[0], g), -dot(&a[1], g)];
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let lam = [
            (b[0] * m[1][1] - m[0][1] * b[1]) / det,
            (m[0][0] * b[1] - b[0] * m[1][0]) / det,
        ];
        let r = (0..g.len())
            .map(|j| g[j] + lam[0] * a[0][j] + lam[1] * a[1][j])
            .collect();
        (lam, r)
    }

    /// The reduced gradient at `theta`.
    #[cfg(test)]
    pub(super) fn reduced_gradient(&self, theta: &[f64]) -> Vec<f64> {
        self.reduced_gradient_forced(theta, None)
    }

    /// The gradient of `E - force . theta` with respect to the interior rotations.
    pub(super) fn forced_gradient(&self, theta: &[f64], force: Option<&[f64]>) -> Vec<f64> {
        let mut g = self.gradient(theta);
        if let Some(f) = force {
            g.iter_mut().zip(f).for_each(|(x, fi)| *x -= fi);
        }
        g
    }

    /// The reduced gradient at `theta` of `E - force . theta` (see `descent.rs`).
    pub(super) fn reduced_gradient_forced(&self, theta: &[f64], force: Option<&[f64]>) -> Vec<f64> {
        let g = self.forced_gradient(theta, force);
        let a = self.jacobian(theta);
        self.multipliers(&g, &a).1
    }

    /// The KKT matrices at `theta` with multipliers `lam`.
    pub(super) fn kkt(&self, theta: &[f64], lam: [f64; 2], a: [Vec<f64>; 2]) -> Kkt {
        let h = self.h();
        let n = self.segments;
        // segment i adds c_i [[1, 1], [1, 1]] on nodes (i, i+1): the second derivatives
        // of lam . (h cos phi_i, h sin phi_i)
        let c: Vec<f64> = theta
            .windows(2)
            .map(|w| {
                let (sp, cp) = (0.5 * (w[0] + w[1])).sin_cos();
                -0.25 * h * (lam[0] * cp + lam[1] * sp)
            })
            .collect();
        let diag = (1..n).map(|j| 2.0 / h + c[j - 1] + c[j]).collect();
        let off = (1..n - 1).map(|j| -1.0 / h + c[j]).collect();
        Kkt::new(diag, off, a)
    }

    /// The nearest point of the constraint manifold (Gauss-Newton on the minimal-norm
    /// correction), or `None`.
    pub fn project(&self, theta: &[f64]) -> Option<Vec<f64>> {
        let mut t = theta.to_vec();
        for _ in 0..50 {
            let (g, a) = self.constraints_and_jacobian(&t);
            if !(g[0].is_finite() && g[1].is_finite()) {
                return None;
            }
            if g[0].abs().max(g[1].abs()) <= 1e-14 {
                return Some(t);
            }
            let m = [
                [dot(&a[0], &a[0]), dot(&a[0], &a[1])],
                [dot(&a[1], &a[0]), dot(&a[1], &a[1])],
            ];
            let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            if det.abs() <= 1e-300 {
                return None;
            }
            let mu = [
                (g[0] * m[1][1] - m[0][1] * g[1]) / det,
                (m[0][0] * g[1] - g[0] * m[1][0]) / det,
            ];
            for j in 1..self.segments {
                t[j] -= mu[0] * a[0][j - 1] + mu[1] * a[1][j - 1];
            }
        }
        let g = self.constraints(&t);
        (g[0].abs().max(g[1].abs()) <= 1e-12).then_some(t)
    }

    /// The lowest eigenvalue of the reduced Hessian of the Lagrangian at the feasible
    /// `theta` (the discrete `delta^2 V` on perturbations keeping the ends, eqn `varia2`)
    /// and its eigenvector at the nodes (zero at the ends, `max |v| = 1`, oriented so that
    /// `sum v_i >= 0`).
    pub fn unstable_mode(&self, theta: &[f64]) -> Option<(f64, Vec<f64>)> {
        let g = self.gradient(theta);
        let a = self.jacobian(theta);
        let (lam, _) = self.multipliers(&g, &a);
        let kkt = self.kkt(theta, lam, a);
        let (mu, v) = kkt.lowest(1e-7, true)?;
        let mut v = v?;
        if v.iter().sum::<f64>() < 0.0 {
            v.iter_mut().for_each(|x| *x = -*x);
        }
        let mut full = vec![0.0; self.segments + 1];
        full[1..self.segments].copy_from_slice(&v);
        Some((mu, full))
    }
}
