//! The independent cross-check: the second variation (eqn `varia2`, after integration by
//! parts `delta^2 V = B int (phi'^2 - w phi^2)`, `w = gamma^2 cos(theta - beta)`) on the
//! sine basis `sin(j pi s)`, `j = 1..n` (which meets `phi(0) = phi(l) = 0`), with the
//! isoperimetric constraints (eqns `isoperim`) projected out.
//!
//! In the basis scaled by the stiffness `K = diag((j pi)^2 / 2)` the problem is
//! `Z^T (I - K^(-1/2) M K^(-1/2)) Z`, with `M_ij = int w sin(i pi s) sin(j pi s)` and `Z`
//! an orthonormal basis of the vectors orthogonal to the two constraints. Its eigenvalues
//! are `lambda = 1 - 1/zeta` for the eigenvalues `zeta` of eqn `SLproblem`: the number of
//! negative ones is the number of unstable modes (the Morse index), and `lambda_min > 0`
//! means stable. Independent of the scan: its own quadrature (Gauss-Legendre panels), its
//! own discretisation, no ODE. The sine series of an eigenfunction converges like `j^-3`
//! (its second derivative does not vanish at the ends), so eigenvalues carry an error
//! `~n^-3`: enough to cross-check verdicts away from critical points.
//!
//! Under high load (`gamma l >` [`MAPPED_ABOVE`]) the layers of width `~1/gamma` at the
//! ends and at the loops ([`crate::grid`]) are thinner than the sines resolve: there the
//! basis is `sin(j pi t(s))` in a stretched coordinate `t(s)`, `t' = rho / int rho` with
//! `rho(s) = 1 + sum_c A / (1 + (gamma (s - s_c) / b)^2)` (a Lorentzian on each layer
//! centre `s_c`, in closed form `t(s)` by `atan`), which gives each layer a fixed share of
//! the modes for any load. The stiffness `int phi'^2` is then no longer diagonal: its
//! Cholesky factor `L` replaces `K^(1/2)` above, and the quadrature panels are uniform in
//! `t`.

use crate::grid::centres;
use crate::profile::StabilityError;
use nalgebra::{DMatrix, DVector};
use snaprs_elastica::Shape;
use std::f64::consts::PI;

/// Basis size and quadrature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GalerkinOptions {
    /// sine modes (at least; raised to `4 gamma l`, at most `MAX_MODES`, so that boundary
    /// layers of width `1/gamma` are resolved)
    pub modes: usize,
    /// Gauss-Legendre panels (`None`: from the load, at least 32)
    pub panels: Option<usize>,
}

impl Default for GalerkinOptions {
    fn default() -> Self {
        GalerkinOptions {
            modes: 48,
            panels: None,
        }
    }
}

/// The result of the cross-check.
#[derive(Debug, Clone, PartialEq)]
pub struct Galerkin {
    /// eigenvalues `lambda = 1 - 1/zeta` of the constrained second variation, increasing
    pub eigenvalues: Vec<f64>,
    /// number of negative eigenvalues (unstable modes)
    pub morse_index: usize,
}

impl Galerkin {
    /// The smallest eigenvalue (`> 0`: stable).
    pub fn min_eigenvalue(&self) -> f64 {
        self.eigenvalues.first().copied().unwrap_or(f64::NAN)
    }
}

/// Largest basis the load raises [`GalerkinOptions::modes`] to.
pub const MAX_MODES: usize = 320;

/// Points of the Gauss-Legendre rule.
const GAUSS_POINTS: usize = 8;

/// Gauss-Legendre nodes and weights on `[-1, 1]` (Newton on `P_n`).
pub(crate) fn gauss(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let kf = k as f64;
                    let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// Loads above which the basis is stretched onto the boundary layers.
pub const MAPPED_ABOVE: f64 = 25.0;
/// Modes of the stretched basis (at least).
pub const MAPPED_MODES: usize = 160;
/// Half-width of a layer's Lorentzian in units of `1/gamma`, and the share of `t` each
/// layer gets over its width.
const LAYER_WIDTH: f64 = 3.0;
const LAYER_SHARE: f64 = 0.2;

/// The constrained second variation of `shape` and its spectrum.
pub fn galerkin(shape: &Shape, opts: GalerkinOptions) -> Result<Galerkin, StabilityError> {
    let gl = shape.gamma_l();
    if gl > MAPPED_ABOVE {
        if let Some(cs) = centres(shape) {
            return mapped(shape, opts, &cs);
        }
    }
    let n = opts
        .modes
        .max(4)
        .max(((4.0 * gl).ceil() as usize).min(MAX_MODES));
    let panels = opts
        .panels
        .unwrap_or_else(|| ((4.0 * gl).ceil() as usize).max(32).max(n));
    let beta = shape.beta;
    let g2 = gl * gl;
    let rule = gauss(GAUSS_POINTS);
    let hp = 1.0 / panels as f64;
    // quadrature nodes: s, weight, w(s), sin theta, cos theta
    let mut nodes = Vec::with_capacity(panels * GAUSS_POINTS);
    for k in 0..panels {
        for &(x, wt) in &rule {
            let s = hp * (k as f64 + 0.5 * (x + 1.0));
            let th = shape.theta(s)?;
            let (st, ct) = th.sin_cos();
            nodes.push((s, 0.5 * hp * wt, g2 * (th - beta).cos(), st, ct));
        }
    }
    // sin(j pi s) at every node by the recurrence of Chebyshev (stable for these n)
    let mut m = DMatrix::<f64>::zeros(n, n);
    let mut c = DMatrix::<f64>::zeros(n, n + 2);
    let mut basis = vec![0.0; n];
    for &(s, wt, w, st, ct) in &nodes {
        let (s1, c1) = (PI * s).sin_cos();
        let (mut prev, mut cur) = (0.0, s1);
        for b in basis.iter_mut() {
            *b = cur;
            let next = 2.0 * c1 * cur - prev;
            prev = cur;
            cur = next;
        }
        for i in 0..n {
            let bi = wt * basis[i];
            c[(i, 0)] += bi * st;
            c[(i, 1)] += bi * ct;
            let bw = bi * w;
            for j in 0..=i {
                m[(i, j)] += bw * basis[j];
            }
        }
    }
    // scale by K^(-1/2): k_j = (j pi)^2 / 2
    let sc: Vec<f64> = (1..=n).map(|j| 2.0f64.sqrt() / (j as f64 * PI)).collect();
    let mut bt = DMatrix::<f64>::identity(n, n);
    for i in 0..n {
        for j in 0..=i {
            let v = sc[i] * m[(i, j)] * sc[j];
            bt[(i, j)] -= v;
            if i != j {
                bt[(j, i)] -= v;
            }
        }
        c[(i, 0)] *= sc[i];
        c[(i, 1)] *= sc[i];
        c[(i, i + 2)] = 1.0;
    }
    // an orthonormal basis whose first two vectors span the constraints
    let q = c.qr().q();
    let z = q.columns(2, n - 2).into_owned();
    let reduced = z.transpose() * &bt * &z;
    let sym = (&reduced + reduced.transpose()) * 0.5;
    let eig: DVector<f64> = sym.symmetric_eigenvalues();
    let mut eigenvalues: Vec<f64> = eig.iter().copied().collect();
    eigenvalues.sort_by(f64::total_cmp);
    let morse_index = eigenvalues.iter().filter(|&&l| l < 0.0).count();
    Ok(Galerkin {
        eigenvalues,
        morse_index,
    })
}

/// The stretched coordinate of [`galerkin`] under high load: `T(s) = int_0^s rho`, `rho`.
struct Stretch {
    centres: Vec<f64>,
    /// `A`, `b / |u_l - u_0|` (the Lorentzians' height and half-width in `s`)
    height: f64,
    width: f64,
    total: f64,
}

impl Stretch {
    fn new(shape: &Shape, centres: &[f64]) -> Stretch {
        let len = shape.span().abs();
        let width = LAYER_WIDTH / len;
        let height = LAYER_SHARE / (width * PI);
        let mut st = Stretch {
            centres: centres.to_vec(),
            height,
            width,
            total: 1.0,
        };
        st.total = st.raw(1.0);
        st
    }

    /// `T(s)` (not normalised).
    fn raw(&self, s: f64) -> f64 {
        let (a, b) = (self.height, self.width);
        s + self
            .centres
            .iter()
            .map(|c| a * b * (((s - c) / b).atan() - ((0.0 - c) / b).atan()))
            .sum::<f64>()
    }

    /// `t(s)` and `t'(s)`.
    fn at(&self, s: f64) -> (f64, f64) {
        let (a, b) = (self.height, self.width);
        let rho = 1.0
            + self
                .centres
                .iter()
                .map(|c| a / (1.0 + ((s - c) / b).powi(2)))
                .sum::<f64>();
        (self.raw(s) / self.total, rho / self.total)
    }

    /// `s(t)` by bisection (`t` increasing in `s`).
    fn inverse(&self, t: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..64 {
            let mid = 0.5 * (lo + hi);
            if self.raw(mid) / self.total < t {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

/// [`galerkin`] on the basis `sin(j pi t(s))` stretched onto the layers at `centres`.
fn mapped(
    shape: &Shape,
    opts: GalerkinOptions,
    centres: &[f64],
) -> Result<Galerkin, StabilityError> {
    let n = opts.modes.clamp(MAPPED_MODES, MAX_MODES);
    let panels = opts.panels.unwrap_or(2 * n).max(n);
    let st = Stretch::new(shape, centres);
    let (beta, g2) = (shape.beta, shape.gamma_l().powi(2));
    let rule = gauss(GAUSS_POINTS);
    let bounds: Vec<f64> = (0..=panels)
        .map(|k| match k {
            0 => 0.0,
            k if k == panels => 1.0,
            k => st.inverse(k as f64 / panels as f64),
        })
        .collect();
    let mut k = DMatrix::<f64>::zeros(n, n);
    let mut m = DMatrix::<f64>::zeros(n, n);
    let mut c = DMatrix::<f64>::zeros(n, n + 2);
    let (mut basis, mut slope) = (vec![0.0; n], vec![0.0; n]);
    for w2 in bounds.windows(2) {
        let (a, b) = (w2[0], w2[1]);
        for &(x, wt) in &rule {
            let s = a + 0.5 * (b - a) * (x + 1.0);
            let wt = 0.5 * (b - a) * wt;
            let th = shape.theta(s)?;
            let (sth, cth) = th.sin_cos();
            let w = g2 * (th - beta).cos();
            let (t, tp) = st.at(s);
            // sin(j pi t), cos(j pi t) by the Chebyshev recurrences
            let (s1, c1) = (PI * t).sin_cos();
            let (mut sp, mut sc) = (0.0, s1);
            let (mut cp, mut cc) = (1.0, c1);
            for j in 0..n {
                basis[j] = sc;
                slope[j] = (j + 1) as f64 * PI * cc * tp;
                let (sn, cn) = (2.0 * c1 * sc - sp, 2.0 * c1 * cc - cp);
                sp = sc;
                sc = sn;
                cp = cc;
                cc = cn;
            }
            for i in 0..n {
                let bi = wt * basis[i];
                c[(i, 0)] += bi * sth;
                c[(i, 1)] += bi * cth;
                let (bw, di) = (bi * w, wt * slope[i]);
                for j in 0..=i {
                    m[(i, j)] += bw * basis[j];
                    k[(i, j)] += di * slope[j];
                }
            }
        }
    }
    for i in 0..n {
        for j in 0..i {
            m[(j, i)] = m[(i, j)];
            k[(j, i)] = k[(i, j)];
        }
    }
    let unresolved = StabilityError::Unresolved {
        gamma_l: shape.gamma_l(),
    };
    let l = k.cholesky().ok_or(unresolved)?.l();
    // B = I - L^-1 M L^-T, the constraints L^-1 c
    let lm = l.solve_lower_triangular(&m).ok_or(unresolved)?;
    let lml = l
        .solve_lower_triangular(&lm.transpose())
        .ok_or(unresolved)?;
    let mut bt = DMatrix::<f64>::identity(n, n) - lml;
    bt = (&bt + bt.transpose()) * 0.5;
    let cc = l
        .solve_lower_triangular(&c.columns(0, 2).into_owned())
        .ok_or(unresolved)?;
    let mut full = DMatrix::<f64>::zeros(n, n + 2);
    full.columns_mut(0, 2).copy_from(&cc);
    for i in 0..n {
        full[(i, i + 2)] = 1.0;
    }
    Ok(spectrum(full, &bt, n))
}

/// The spectrum of `bt` on the orthogonal complement of the first two columns of
/// `constraints` (`[c_1 c_2 I]`, `n x (n + 2)`).
fn spectrum(constraints: DMatrix<f64>, bt: &DMatrix<f64>, n: usize) -> Galerkin {
    let q = constraints.qr().q();
    let z = q.columns(2, n - 2).into_owned();
    let reduced = z.transpose() * bt * &z;
    let sym = (&reduced + reduced.transpose()) * 0.5;
    let eig: DVector<f64> = sym.symmetric_eigenvalues();
    let mut eigenvalues: Vec<f64> = eig.iter().copied().collect();
    eigenvalues.sort_by(f64::total_cmp);
    let morse_index = eigenvalues.iter().filter(|&&l| l < 0.0).count();
    Galerkin {
        eigenvalues,
        morse_index,
    }
}
