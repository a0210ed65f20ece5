//! The landing of a snap (paper Sect. 4.1 and 4.6): at the critical equilibrium of a
//! snap-back the strip leaves its branch and moves, dynamically, to another stable
//! equilibrium of the same end conditions; the elastic energy released is the difference
//! of the two energies (eqn `energydefinition`, Sect. 4.6).
//!
//! The landing is not guessed. It is the end of an energy descent:
//!
//! 1. the strip is discretised ([`Discrete`]): `N` segments of length `h = l/N`, the node
//!    rotations `theta_0 .. theta_N` with the two end values fixed (eqn `BCkinematics`),
//!    the energy `sum (theta_{i+1} - theta_i)^2 / (2h)` (eqn `energydefinition`), the end
//!    position `h sum cos phi_i = d`, `h sum sin phi_i = 0` with `phi_i` the midpoint
//!    rotation of segment `i` (eqns `BCkinematic`, `BCkinematicdef`, chord frame of
//!    [`Shape::xy`]);
//! 2. the critical shape is sampled at the nodes (and projected onto the discrete
//!    constraints), pushed along the discrete unstable eigenfunction of the reduced Hessian
//!    (the discrete counterpart of the null mode of `delta^2 V`, eqn `varia2`) by a finite
//!    amplitude, on the side where the energy falls;
//! 3. a descent on the constraint manifold (`Discrete::descend`: Newton on the reduced
//!    Hessian, shifted to be positive definite, with a line search and projection back
//!    onto the constraints; the energy decreases at every step) runs to a local minimum;
//! 4. the minimum is polished analytically: Newton ([`newton()`]) from the parameters the
//!    discrete minimum gives (its multipliers are the reaction `R = B gamma^2` at
//!    inclination `beta`, eqn `eptSP`; the curvature signs give `m`, `p`; the first
//!    integral, eqn `psiconstnoflex`, the modulus) or, where that fails, among the stable
//!    equilibria enumerated at the critical ends ([`equilibria`], [`judge`]) the one
//!    nearest to it in `theta(s)` at the nodes ([`LandingOptions::enumerate`] puts the
//!    enumeration first). Either is accepted only if its own discrete minimum (the descent
//!    from it sampled at the nodes) is the one reached and their distance is of the order
//!    of the discretisation error (`O(h^2)`); otherwise [`LandingError::NoMatch`].
//!
//! The Hessian of the discrete Lagrangian is tridiagonal and the constraints are two: every
//! linear solve is a tridiagonal `LDL^T` plus a `2 x 2` Schur complement (`O(N)`), and the
//! inertia of the reduced Hessian follows from the pivots' signs and that of the Schur
//! complement (no dense algebra).
//!
//! [`snap_type`] classifies a snap by the jump of the mean rotation `int theta ds`
//! (Sect. 4.1: type 2, the brown curves, lands on the `2 pi`-shifted solution map).

use snaprs_elastica::{energy_and_moments, equilibria, newton, Ends, Family, Shape, ShapeError};
use snaprs_stability::{judge, ScanOptions, StabilityError};
use std::f64::consts::PI;
use std::fmt;

/// How a landing is computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LandingOptions {
    /// segments `N` of the discrete strip (at least 16)
    pub segments: usize,
    /// The side of the push where both sides descend equally (a symmetric bifurcation,
    /// `theta_A = 0`, whose two landings are mirror images, eqn `mirrorconds` Conf. b):
    /// `+1` pushes towards a larger mean rotation `int theta ds`, `-1` towards a smaller one.
    /// At a fold only one side descends, and it is taken whatever this says. Default `+1`.
    pub direction: i8,
    /// largest `m` of the equilibria the landing is looked for among
    pub m_max: u32,
    /// the stability scan that judges the candidates
    pub scan: ScanOptions,
    /// How the discrete minimum is polished. `false` (the default): Newton from the
    /// parameters of the discrete minimum ([`newton()`]: reaction from the multipliers,
    /// family from the curvature signs, modulus from the first integral), falling back to
    /// the enumeration where that finds no stable equilibrium apart from the critical one
    /// or fails the checks. `true`: the stable equilibrium nearest to the minimum among
    /// those enumerated at the critical ends ([`equilibria`], judged by [`judge`]),
    /// falling back to Newton. The acceptance checks are the same (see [`landing`]), so
    /// both return the same landing or an error (the survey test compares them); the
    /// enumeration is most of the cost (5-25 ms a landing against 2-3 ms).
    pub enumerate: bool,
}

impl Default for LandingOptions {
    fn default() -> Self {
        LandingOptions {
            segments: 128,
            direction: 1,
            m_max: 2,
            scan: ScanOptions::default(),
            enumerate: false,
        }
    }
}

/// The stable equilibrium a snap lands on.
#[derive(Debug, Clone, PartialEq)]
pub struct Landing {
    /// the landing equilibrium, at the critical shape's ends
    pub shape: Shape,
    /// critical energy minus landing energy (`B/l`, Sect. 4.6), `>= 0`
    pub energy_release: f64,
    /// the same from the discrete model (critical shape sampled and projected, minus the
    /// descended minimum): `O(h^2)` from [`Landing::energy_release`]
    pub discrete_release: f64,
    /// `max_i |theta_landing(s_i) - theta_critical(s_i)|` over the nodes: how far the strip
    /// travels
    pub descent_distance: f64,
    /// `max_i |theta_discrete_i - theta_landing(s_i)|`: the discretisation error
    pub discretisation_error: f64,
    /// Newton iterations of the descent (all pushes)
    pub iterations: usize,
    /// the push amplitude that escaped the critical state (`max |delta theta|`, radians)
    pub push: f64,
    /// the side pushed to: the sign of the push's mean rotation
    pub side: i8,
    /// both sides descended equally (a symmetric bifurcation), `side` is the option's
    pub tie: bool,
    /// the discrete minimum `theta_0 .. theta_N`
    pub discrete: Vec<f64>,
    /// the analytic landing came from Newton on parameters estimated from the discrete
    /// minimum (else from the enumeration)
    pub from_newton: bool,
    /// how far along the loading path past the critical point the descent ran (`tau`):
    /// 0, or where it fell back at the critical ends (the discrete strip's fold lies
    /// beyond the exact one), the small step past it at which the descent escaped, the
    /// landing then continued back to the critical ends ([`crate::run`])
    pub beyond: f64,
}

/// Why no landing was found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LandingError {
    /// `segments < 16`, or `direction` not `+-1`.
    Options,
    /// The critical shape could not be sampled.
    Shape(ShapeError),
    /// The discrete end constraints could not be met (at `d = l`, or a Newton failure).
    Constraints,
    /// The descent did not reach a minimum within its iteration cap.
    Descent,
    /// Every push up to the largest amplitude fell back next to the critical state: no
    /// snap from there in the discrete model. `lowest` is the lowest eigenvalue of the
    /// discrete `delta^2 V` (eqn `varia2`, per unit `int phi^2 ds`, units `B/l`) at the
    /// sampled critical shape: `O(h^2)` at a true critical point, clearly positive where
    /// the "critical" shape is in fact stable.
    NoEscape { lowest: f64 },
    /// No stable equilibrium of the critical ends matches the descended minimum: the
    /// nearest (in `max |delta theta|` at the nodes) is `distance` away, against the
    /// accepted `bound` (or its discrete minimum is another one).
    NoMatch { distance: f64, bound: f64 },
    /// The stability of a candidate could not be judged.
    Stability(StabilityError),
}

impl fmt::Display for LandingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LandingError::Options => {
                write!(
                    f,
                    "landing options: segments must be >= 16, direction +1 or -1"
                )
            }
            LandingError::Shape(e) => write!(f, "the critical shape: {e}"),
            LandingError::Constraints => {
                write!(f, "the discrete end constraints could not be met")
            }
            LandingError::Descent => write!(f, "the energy descent did not converge"),
            LandingError::NoEscape { lowest } => write!(
                f,
                "every push fell back next to the critical state (no snap found; lowest \
                 eigenvalue of the discrete second variation there {lowest:.3e} B/l)"
            ),
            LandingError::NoMatch { distance, bound } => write!(
                f,
                "no stable equilibrium matches the descended state: the nearest is {distance:.3e} \
                 away (accepted: {bound:.3e}, and the same discrete minimum)"
            ),
            LandingError::Stability(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for LandingError {}

impl From<StabilityError> for LandingError {
    fn from(e: StabilityError) -> Self {
        LandingError::Stability(e)
    }
}

impl From<ShapeError> for LandingError {
    fn from(e: ShapeError) -> Self {
        LandingError::Shape(e)
    }
}

/// `LDL^T` of a symmetric tridiagonal matrix, without pivoting (a zero pivot fails).
struct Ldl {
    piv: Vec<f64>,
    l: Vec<f64>,
    /// negative pivots: the negative eigenvalues (Sylvester)
    neg: usize,
}

impl Ldl {
    fn new(diag: &[f64], off: &[f64], shift: f64) -> Option<Ldl> {
        let n = diag.len();
        let mut piv = Vec::with_capacity(n);
        let mut l = Vec::with_capacity(n.saturating_sub(1));
        piv.push(diag[0] + shift);
        for j in 1..n {
            let lj = off[j - 1] / piv[j - 1];
            l.push(lj);
            piv.push(diag[j] + shift - lj * off[j - 1]);
        }
        if piv.iter().any(|p| *p == 0.0 || !p.is_finite()) {
            return None;
        }
        let neg = piv.iter().filter(|p| **p < 0.0).count();
        Some(Ldl { piv, l, neg })
    }

    fn solve(&self, b: &[f64]) -> Vec<f64> {
        let n = b.len();
        let mut x = b.to_vec();
        for j in 1..n {
            x[j] -= self.l[j - 1] * x[j - 1];
        }
        for (xj, p) in x.iter_mut().zip(&self.piv) {
            *xj /= p;
        }
        for j in (0..n - 1).rev() {
            x[j] -= self.l[j] * x[j + 1];
        }
        x
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// The discrete strip at given ends: `N` segments, the interior node rotations free.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Discrete {
    pub segments: usize,
    pub ends: Ends,
}

/// The KKT system `[W A^T; A 0]` at one state, `W` the tridiagonal Hessian of the
/// Lagrangian in the interior rotations, `A` the two constraint gradients.
struct Kkt {
    diag: Vec<f64>,
    off: Vec<f64>,
    a: [Vec<f64>; 2],
}

/// A solve of the KKT system with `W + shift I`: the primal part, the multipliers, and the
/// number of negative eigenvalues of the reduced matrix `Z^T (W + shift) Z`.
struct KktSolve {
    x: Vec<f64>,
    neg_reduced: usize,
}

impl Kkt {
    /// Solves `(W + shift) x + A^T mu = r`, `A x = c`.
    fn solve(&self, shift: f64, r: &[f64], c: [f64; 2]) -> Option<KktSolve> {
        let ldl = Ldl::new(&self.diag, &self.off, shift)?;
        let u = ldl.solve(r);
        let w = [ldl.solve(&self.a[0]), ldl.solve(&self.a[1])];
        let s = [
            [dot(&self.a[0], &w[0]), dot(&self.a[0], &w[1])],
            [dot(&self.a[1], &w[0]), dot(&self.a[1], &w[1])],
        ];
        let s01 = 0.5 * (s[0][1] + s[1][0]);
        let det = s[0][0] * s[1][1] - s01 * s01;
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        // inertia of the reduced matrix: neg(K) = neg(W) + pos(S), and K has the
        // reduced matrix's inertia plus two of each sign (Gould)
        let pos_s = if det < 0.0 {
            1
        } else if s[0][0] + s[1][1] > 0.0 {
            2
        } else {
            0
        };
        let neg_reduced = (ldl.neg + pos_s).checked_sub(2)?;
        let rhs = [dot(&self.a[0], &u) - c[0], dot(&self.a[1], &u) - c[1]];
        let mu = [
            (rhs[0] * s[1][1] - s01 * rhs[1]) / det,
            (s[0][0] * rhs[1] - s01 * rhs[0]) / det,
        ];
        let x: Vec<f64> = (0..u.len())
            .map(|j| u[j] - mu[0] * w[0][j] - mu[1] * w[1][j])
            .collect();
        x.iter()
            .all(|v| v.is_finite())
            .then_some(KktSolve { x, neg_reduced })
    }

    /// Reduced eigenvalues of `W` below `mu`.
    fn count_below(&self, mu: f64) -> Option<usize> {
        let z = vec![0.0; self.diag.len()];
        self.solve(-mu, &z, [0.0; 2]).map(|s| s.neg_reduced)
    }

    /// The lowest eigenvalue of the reduced Hessian `Z^T W Z` (orthonormal `Z`), by
    /// bisection on the inertia, and, if `vector`, its eigenvector by inverse iteration
    /// (in the null space of `A`, normalised to `max |v| = 1`).
    fn lowest(&self, rel: f64, vector: bool) -> Option<(f64, Option<Vec<f64>>)> {
        let n = self.diag.len();
        // Gershgorin bounds W's spectrum, and by interlacing the reduced one
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for j in 0..n {
            let r = if j > 0 { self.off[j - 1].abs() } else { 0.0 }
                + if j + 1 < n { self.off[j].abs() } else { 0.0 };
            lo = lo.min(self.diag[j] - r);
            hi = hi.max(self.diag[j] + r);
        }
        let scale = lo.abs().max(hi.abs());
        lo -= 1e-12 * scale;
        hi += 1e-12 * scale;
        // the bisection keeps count(lo) = 0 < count(hi); a zero pivot (mu exactly an
        // eigenvalue of W) is stepped over
        let count = |mu: f64| {
            self.count_below(mu)
                .or_else(|| self.count_below(mu + 1e-13 * scale))
        };
        for _ in 0..200 {
            if hi - lo <= rel * (lo.abs().max(hi.abs())) + 1e-15 * scale {
                break;
            }
            let mid = 0.5 * (lo + hi);
            if count(mid)? == 0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let lambda = 0.5 * (lo + hi);
        if !vector {
            return Some((lambda, None));
        }
        // inverse iteration from just below the eigenvalue
        let shift = lo - 1e-9 * scale.max(1e-300);
        let mut v: Vec<f64> = (0..n)
            .map(|j| ((j + 1) as f64 * PI / (n + 1) as f64).sin())
            .collect();
        for _ in 0..6 {
            let s = self.solve(-shift, &v, [0.0; 2])?;
            let m = max_abs(&s.x);
            if m == 0.0 {
                return None;
            }
            v = s.x.iter().map(|x| x / m).collect();
        }
        Some((lambda, Some(v)))
    }
}

/// The outcome of a descent.
#[derive(Debug, Clone)]
struct Descent {
    theta: Vec<f64>,
    iterations: usize,
    /// the minimum was reached (else the descent stalled: no decrease of the energy, nor
    /// of the reduced gradient at the energy's resolution, before the tolerance)
    converged: bool,
}

impl Discrete {
    /// The discrete strip with `segments` segments at `ends`.
    pub fn new(segments: usize, ends: Ends) -> Discrete {
        Discrete { segments, ends }
    }

    fn h(&self) -> f64 {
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
        let h = self.h();
        let (mut c, mut s) = (0.0, 0.0);
        for w in theta.windows(2) {
            let (sp, cp) = (0.5 * (w[0] + w[1])).sin_cos();
            c += cp;
            s += sp;
        }
        [h * c - self.ends.d, h * s]
    }

    /// The two constraint gradients with respect to the interior rotations.
    fn jacobian(&self, theta: &[f64]) -> [Vec<f64>; 2] {
        let h = self.h();
        let n = self.segments;
        let sc: Vec<(f64, f64)> = theta
            .windows(2)
            .map(|w| (0.5 * (w[0] + w[1])).sin_cos())
            .collect();
        let mut a0 = Vec::with_capacity(n - 1);
        let mut a1 = Vec::with_capacity(n - 1);
        for j in 1..n {
            a0.push(-0.5 * h * (sc[j - 1].0 + sc[j].0));
            a1.push(0.5 * h * (sc[j - 1].1 + sc[j].1));
        }
        [a0, a1]
    }

    /// Energy gradient with respect to the interior rotations.
    fn gradient(&self, theta: &[f64]) -> Vec<f64> {
        let h = self.h();
        (1..self.segments)
            .map(|j| (2.0 * theta[j] - theta[j - 1] - theta[j + 1]) / h)
            .collect()
    }

    /// The least-squares multipliers `lambda = (R_x, R_y)` (eqn `eptSP`:
    /// `V = E + R_x (int cos - d) + R_y int sin`) and the reduced gradient
    /// `grad E + A^T lambda` (the gradient projected onto the tangent space).
    fn multipliers(&self, g: &[f64], a: &[Vec<f64>; 2]) -> ([f64; 2], Vec<f64>) {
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
    fn reduced_gradient(&self, theta: &[f64]) -> Vec<f64> {
        let g = self.gradient(theta);
        let a = self.jacobian(theta);
        self.multipliers(&g, &a).1
    }

    /// The KKT matrices at `theta` with multipliers `lam`.
    fn kkt(&self, theta: &[f64], lam: [f64; 2], a: [Vec<f64>; 2]) -> Kkt {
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
        Kkt { diag, off, a }
    }

    /// The nearest point of the constraint manifold (Gauss-Newton on the minimal-norm
    /// correction), or `None`.
    pub fn project(&self, theta: &[f64]) -> Option<Vec<f64>> {
        let mut t = theta.to_vec();
        for _ in 0..50 {
            let g = self.constraints(&t);
            if !(g[0].is_finite() && g[1].is_finite()) {
                return None;
            }
            if g[0].abs().max(g[1].abs()) <= 1e-14 {
                return Some(t);
            }
            let a = self.jacobian(&t);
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

    /// Energy descent on the constraint manifold from the feasible `theta` to a local
    /// minimum: reduced gradient `|grad E + A^T lambda|_inf <= 1e-10` and reduced Hessian
    /// positive definite. Each iteration solves the KKT system of the Lagrangian Hessian
    /// shifted (where needed) to make the reduced Hessian positive definite, backtracks
    /// (Armijo) on the energy of the step projected back onto the constraints, so the
    /// energy decreases strictly; at a saddle (null gradient, negative curvature) it steps
    /// along the negative mode. `None` if it does not converge in `max_iter` iterations (or
    /// a KKT solve fails); a stall is returned as not [`Descent::converged`].
    fn descend(&self, theta: &[f64], max_iter: usize) -> Option<Descent> {
        const GTOL: f64 = 1e-10;
        let mut t = theta.to_vec();
        let mut e = self.energy(&t);
        let mut small = 0;
        for it in 0..max_iter {
            let g = self.gradient(&t);
            let a = self.jacobian(&t);
            let (lam, r) = self.multipliers(&g, &a);
            let rn = max_abs(&r);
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
            let mut step = 1.0;
            let mut accepted = None;
            for _ in 0..40 {
                let mut trial = t.clone();
                for j in 1..self.segments {
                    trial[j] += step * dx[j - 1];
                }
                if let Some(p) = self.project(&trial) {
                    let ep = self.energy(&p);
                    let armijo = ep <= e + 1e-4 * step * slope.min(0.0) && ep < e;
                    // at the resolution of the energy: no increase beyond rounding, and a
                    // smaller reduced gradient
                    let flat = ep <= e + 8.0 * f64::EPSILON * e.abs()
                        && rn < 1e-4
                        && max_abs(&self.reduced_gradient(&p)) < 0.9 * rn;
                    if armijo || flat {
                        accepted = Some((p, ep));
                        break;
                    }
                }
                step *= 0.5;
            }
            match accepted {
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
}

/// `int_0^l theta ds` of `shape` (composite Simpson on 256 intervals; analytic samples).
pub fn mean_rotation(shape: &Shape) -> Result<f64, ShapeError> {
    let n = 256;
    let h = 1.0 / n as f64;
    let mut sum = 0.0;
    for i in 0..=n {
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        sum += w * shape.theta(i as f64 * h)?;
    }
    Ok(sum * h / 3.0)
}

/// The two snap-back types of Sect. 4.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SnapType {
    /// Type 1 (orange curves): the strip lands on the same solution map; the paper observes
    /// `m = 2` before and after, with `p` flipped.
    One,
    /// Type 2 (brown curves): the strip turns over, the landing belongs to the
    /// `2 pi`-shifted solution map (eqns `transfperiod`, `shiftingrule`).
    Two,
}

/// The snap type from the jump of the mean rotation `J = int (theta_landing -
/// theta_critical) ds`: the `2 pi`-shifted map (type 2) turns the interior over while the
/// ends stay, the type 1 snap-through only flips the strip across its chord. `|J| > pi/2`
/// is type 2, otherwise type 1: on 94 snaps of random paths (`tests/landing.rs`) type 1
/// snaps have `|J| <= 0.85` and the others `|J| >= 1.88` (3.3 to 4.0, and two small snaps
/// just past `|theta_A| = pi` at `d ~ 0.1` with 1.9 and 2.0), so the threshold sits in a
/// wide gap. Deliberately not "m = 2 and p flipped", which is the paper's observation about
/// type 1 (Sect. 4.1) and what this classification lets one test.
pub fn snap_type(critical: &Shape, landing: &Shape) -> Result<SnapType, ShapeError> {
    let jump = mean_rotation(landing)? - mean_rotation(critical)?;
    Ok(if jump.abs() > 0.5 * PI {
        SnapType::Two
    } else {
        SnapType::One
    })
}

/// `max_i |theta_i - shape.theta(s_i)|` over the nodes.
fn distance(theta: &[f64], shape: &Shape, nodes: &[f64]) -> Result<f64, ShapeError> {
    let mut m = 0.0f64;
    for (t, s) in theta.iter().zip(nodes) {
        m = m.max((t - shape.theta(*s)?).abs());
    }
    Ok(m)
}

/// `shape` sampled at the nodes.
fn sampled(shape: &Shape, nodes: &[f64]) -> Result<Vec<f64>, ShapeError> {
    nodes.iter().map(|s| shape.theta(*s)).collect()
}

/// `shape` sampled at the nodes, with the end rotations exactly those imposed.
fn sampled_at_ends(shape: &Shape, nodes: &[f64]) -> Result<Vec<f64>, ShapeError> {
    let mut t = sampled(shape, nodes)?;
    let n = t.len() - 1;
    t[0] = shape.ends.theta_0;
    t[n] = shape.ends.theta_l;
    Ok(t)
}

/// The accepted distance between a discrete minimum and its analytic equilibrium: the
/// midpoint discretisation errs by `O(h^2)` times derivatives of the rotation, here bounded
/// by `(1 + max|theta'|)^3` (the curvature sets the scale of every derivative of an
/// elastica: `theta''' ~ theta'^3` along the curls).
fn error_bound(h: f64, shape: &Shape, nodes: &[f64]) -> Result<f64, ShapeError> {
    let mut k = 0.0f64;
    for s in nodes {
        k = k.max(shape.curvature(*s)?.abs());
    }
    Ok(h * h * (1.0 + k).powi(3))
}

/// Iteration cap of one descent.
const MAX_DESCENT: usize = 400;
/// First push amplitude (`max |delta theta|`, radians), doubled while the descent falls
/// back to the critical state, up to [`MAX_PUSH`].
pub const FIRST_PUSH: f64 = 0.05;
/// Largest push amplitude.
pub const MAX_PUSH: f64 = 1.6;

/// Equilibria of the critical ends told apart from the critical shape by energy and end
/// moments ([`energy_and_moments`]) by less than this (relative): the critical shape
/// itself, which the enumeration at a double root returns many times over, each copy
/// judged either way.
pub const SAME_AS_CRITICAL: f64 = 1e-6;

/// Whether the energies and end moments `k`, `k2` ([`energy_and_moments`]) of two
/// equilibria of the same ends differ by more than [`SAME_AS_CRITICAL`] times `scale`.
pub(crate) fn apart(k: [f64; 3], k2: [f64; 3], scale: f64) -> bool {
    k.iter()
        .zip(k2)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
        > SAME_AS_CRITICAL * scale
}

/// The scale of [`apart`] for a state of energy and end moments `k`: `1 + max |k_i|`.
pub(crate) fn key_scale(k: [f64; 3]) -> f64 {
    1.0 + k.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// One enumerated equilibrium of the critical ends, sampled and judged when first needed.
struct Candidate {
    shape: Shape,
    nodes: Option<Vec<f64>>,
    stable: Option<bool>,
}

/// The equilibria of the critical ends other than the critical shape itself (told apart
/// by [`SAME_AS_CRITICAL`]), deduplicated the same way.
fn enumerated(critical: &Shape, m_max: u32) -> Vec<Candidate> {
    let key0 = energy_and_moments(critical);
    let scale = key_scale(key0);
    let mut cands: Vec<Candidate> = Vec::new();
    for s in equilibria(critical.ends, m_max) {
        let k = energy_and_moments(&s);
        if k.iter().all(|x| x.is_finite())
            && apart(k, key0, scale)
            && cands
                .iter()
                .all(|c| apart(k, energy_and_moments(&c.shape), scale))
        {
            cands.push(Candidate {
                shape: s,
                nodes: None,
                stable: None,
            });
        }
    }
    cands
}

/// The stable enumerated equilibrium nearest to `theta` (enumerating on first use):
/// `(shape, distance, false)`.
fn by_enumeration(
    cands: &mut Option<Vec<Candidate>>,
    critical: &Shape,
    theta: &[f64],
    nodes: &[f64],
    opts: LandingOptions,
) -> Result<Option<(Shape, f64, bool)>, LandingError> {
    let cands = cands.get_or_insert_with(|| enumerated(critical, opts.m_max));
    Ok(nearest_stable(cands, theta, nodes, opts.scan)?
        .map(|(i, dist)| (cands[i].shape, dist, false)))
}

/// The stable candidate nearest to `theta` (in `max |delta theta|` at the nodes):
/// `(index, distance)`.
fn nearest_stable(
    cands: &mut [Candidate],
    theta: &[f64],
    nodes: &[f64],
    scan: ScanOptions,
) -> Result<Option<(usize, f64)>, LandingError> {
    let mut dists = Vec::with_capacity(cands.len());
    for (i, c) in cands.iter_mut().enumerate() {
        if c.nodes.is_none() {
            c.nodes = Some(sampled(&c.shape, nodes)?);
        }
        dists.push((i, max_diff(theta, c.nodes.as_deref().expect("sampled"))));
    }
    dists.sort_by(|x, y| x.1.total_cmp(&y.1));
    for (i, d) in dists {
        let c = &mut cands[i];
        if c.stable.is_none() {
            c.stable = Some(judge(&c.shape, scan)?.stable);
        }
        if c.stable == Some(true) {
            return Ok(Some((i, d)));
        }
    }
    Ok(None)
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// The landing of the snap at `critical` (a marginally stable equilibrium, e.g. from
/// [`crate::critical_of`]): the stable equilibrium of `critical.ends` the energy descent
/// from it reaches, polished analytically, and the energy released (Sect. 4.6). See the
/// module documentation for the method and [`LandingOptions`] for the side pushed to.
///
/// The push along the discrete unstable mode `v` starts at [`FIRST_PUSH`] and doubles
/// while the minimum reached is nearer the critical shape than every stable equilibrium
/// of the critical ends (the discrete fold lies `O(h^2)` from the analytic one, so the
/// discrete strip may still have a minimum next to the critical shape). The side is the
/// one of lower energy after the push, unless the two energy changes are equal within
/// [`TIE`] (a symmetric bifurcation): then `opts.direction`.
pub fn landing(critical: &Shape, opts: LandingOptions) -> Result<Landing, LandingError> {
    if opts.segments < 16 || !(opts.direction == 1 || opts.direction == -1) {
        return Err(LandingError::Options);
    }
    let ends = critical.ends;
    let disc = Discrete::new(opts.segments, ends);
    let nodes = disc.nodes();
    let h = disc.h();
    let crit_nodes = sampled(critical, &nodes)?;
    let x0 = disc
        .project(&sampled_at_ends(critical, &nodes)?)
        .ok_or(LandingError::Constraints)?;
    let e0 = disc.energy(&x0);
    let (mu, v) = disc.unstable_mode(&x0).ok_or(LandingError::Constraints)?;

    // the other equilibria of the critical ends, enumerated when first needed
    let mut cands: Option<Vec<Candidate>> = None;

    let push = |a: f64| -> Option<(Vec<f64>, f64)> {
        let t: Vec<f64> = x0.iter().zip(&v).map(|(x, vi)| x + a * vi).collect();
        let p = disc.project(&t)?;
        let e = disc.energy(&p);
        Some((p, e))
    };
    let mut iterations = 0;
    let mut a = FIRST_PUSH;
    let (theta, side, tie, near) = loop {
        if a > MAX_PUSH {
            return Err(LandingError::NoEscape { lowest: mu / h });
        }
        let (plus, minus) = (push(a), push(-a));
        let (ep, em) = (
            plus.as_ref().map_or(f64::INFINITY, |p| p.1),
            minus.as_ref().map_or(f64::INFINITY, |p| p.1),
        );
        // the odd part of the energy along the mode against the whole change
        let tie = (ep - em).abs() <= TIE * ((ep - e0).abs() + (em - e0).abs());
        let side: i8 = if tie {
            opts.direction
        } else if ep < em {
            1
        } else {
            -1
        };
        let start = if side == 1 { plus } else { minus };
        let Some((start, _)) = start else {
            a *= 2.0;
            continue;
        };
        let d = disc
            .descend(&start, MAX_DESCENT)
            .ok_or(LandingError::Descent)?;
        iterations += d.iterations;
        let back = max_diff(&d.theta, &crit_nodes);
        let near = if opts.enumerate {
            by_enumeration(&mut cands, critical, &d.theta, &nodes, opts)?
        } else {
            match newton_found(&disc, &d.theta, critical, &nodes, opts)? {
                Near::Found(s, dist) => Some((*s, dist, true)),
                // the minimum reached is the critical shape's (pushed further below),
                // unless the descent went further than the push: then the enumeration
                // decides
                Near::Critical if back <= a => None,
                Near::Critical | Near::Nothing => {
                    by_enumeration(&mut cands, critical, &d.theta, &nodes, opts)?
                }
            }
        };
        if near.is_some_and(|(_, dist, _)| dist < back) {
            if !d.converged {
                return Err(LandingError::Descent);
            }
            break (d.theta, side, tie, near);
        }
        if near.is_none() && back > MAX_PUSH && d.converged {
            // far from the critical shape and no stable equilibrium enumerated: the
            // estimate from the discrete minimum decides below
            break (d.theta, side, tie, None);
        }
        a *= 2.0;
    };
    let e_disc = disc.energy(&theta);

    // the analytic equilibrium: the nearest stable one, or from Newton
    let mut found = None;
    let mut nearest = f64::INFINITY;
    let mut bound = 0.0;
    if let Some((s, dist, newton)) = near {
        nearest = dist;
        bound = error_bound(h, &s, &nodes)?;
        if accept(&disc, &theta, &s, dist, &nodes)? {
            found = Some((s, dist, newton));
        }
    }
    if found.is_none() {
        // the other method
        let other = if near.is_some_and(|n| n.2) {
            by_enumeration(&mut cands, critical, &theta, &nodes, opts)?
        } else {
            newton_near(&disc, &theta, critical, &nodes, opts)?
        };
        if let Some((s, dist, newton)) = other {
            if dist < nearest {
                nearest = dist;
                bound = error_bound(h, &s, &nodes)?;
            }
            if accept(&disc, &theta, &s, dist, &nodes)? {
                found = Some((s, dist, newton));
            }
        }
    }
    let Some((shape, dist, from_newton)) = found else {
        return Err(LandingError::NoMatch {
            distance: nearest,
            bound,
        });
    };
    let travel = distance(&crit_nodes, &shape, &nodes)?;
    Ok(Landing {
        energy_release: critical.energy() - shape.energy(),
        discrete_release: e0 - e_disc,
        descent_distance: travel,
        discretisation_error: dist,
        iterations,
        push: a,
        side,
        tie,
        discrete: theta,
        from_newton,
        shape,
        beyond: 0.0,
    })
}

/// The energy changes of the two sides of the push differ by less than this fraction of
/// their sum (the odd part of the energy along the mode is negligible): a tie, a
/// symmetric bifurcation, where the two sides are mirror images and differ only by the
/// imperfection of the critical shape's symmetry; broken by [`LandingOptions::direction`].
/// At a fold the odd (cubic) part dominates and picks the side.
pub const TIE: f64 = 0.01;

/// Whether the analytic equilibrium `s` is the continuum counterpart of the discrete
/// minimum `theta`: their distance `dist` within [`error_bound`], and the descent from `s`
/// sampled at the nodes ends on `theta` itself (the same discrete minimum, to 1e-6).
fn accept(
    disc: &Discrete,
    theta: &[f64],
    s: &Shape,
    dist: f64,
    nodes: &[f64],
) -> Result<bool, LandingError> {
    if dist > error_bound(disc.h(), s, nodes)? {
        return Ok(false);
    }
    let Some(start) = disc.project(&sampled_at_ends(s, nodes)?) else {
        return Ok(false);
    };
    let Some(d) = disc.descend(&start, MAX_DESCENT) else {
        return Ok(false);
    };
    Ok(d.converged && max_diff(theta, &d.theta) <= 1e-6)
}

/// What Newton from the discrete minimum found.
enum Near {
    /// a stable equilibrium apart from the critical shape, with its distance
    Found(Box<Shape>, f64),
    /// the critical shape itself (by [`SAME_AS_CRITICAL`]): the descent fell back
    Critical,
    /// nothing usable
    Nothing,
}

/// The stable equilibrium Newton finds from the parameters of the discrete minimum
/// ([`from_discrete`]), if it is not the critical shape, with its distance from `theta`:
/// `(shape, distance, true)`.
fn newton_near(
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

fn newton_found(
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

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn tridiagonal_ldl_solves_and_counts() {
        // [[2, -1, 0], [-1, -1, 1], [0, 1, 3]]: one negative eigenvalue
        let (d, o) = ([2.0, -1.0, 3.0], [-1.0, 1.0]);
        let f = Ldl::new(&d, &o, 0.0).unwrap();
        assert_eq!(f.neg, 1);
        let x = f.solve(&[1.0, 2.0, 3.0]);
        let ax = [
            d[0] * x[0] + o[0] * x[1],
            o[0] * x[0] + d[1] * x[1] + o[1] * x[2],
            o[1] * x[1] + d[2] * x[2],
        ];
        for (a, b) in ax.iter().zip([1.0, 2.0, 3.0]) {
            assert!((a - b).abs() < 1e-14, "{ax:?}");
        }
    }
}
