//! `det A(zeta)` of eqn `solveeq2` and its roots in `[0, 1]`.
//!
//! The three problems `phi^(2)`, `phi^(3)`, `phi^(4)` (`phi'' + zeta w phi = f` with
//! `f = 0, sin theta, cos theta`; `phi^(1)` drops out as `C_1 = 0`) are integrated together
//! by Numerov's method on the profile's uniform grid (global error `O(h^4)`, started by a
//! fifth-order Taylor step), the six integrals of `A` by Simpson's rule on the same nodes,
//! and the `zeta`-derivative of everything by differentiating the recursion itself, so that
//! `d det A / d zeta` is exact for the computed `det A`.
//!
//! The scan samples `det A` and its derivative on `[0, 1]`; between two samples a sign
//! change is a root, refined by safeguarded Newton; without one, the cubic Hermite
//! interpolant of the two samples reveals an interior extremum that may dip through zero
//! (a close pair of roots) or touch it (a double root), which a sign-change scan alone
//! misses: the determinant is evaluated there, and the pair bracketed or the tangency
//! located by a golden-section search of `|det A|`.

use crate::counting::count_below;
use crate::profile::{Profile, StabilityError};
use snaprs_elastica::Shape;

/// The columns of `A(zeta)`, their `zeta`-derivatives, and (on request) the three
/// solutions at the nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct Integration {
    pub a: [[f64; 3]; 3],
    pub da: [[f64; 3]; 3],
    /// `phi^(2)`, `phi^(3)`, `phi^(4)` at the nodes, if kept
    pub paths: Option<[Vec<f64>; 3]>,
}

fn det3(m: &[[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

impl Integration {
    /// `det A` and `d det A / d zeta` (Jacobi's formula, column by column).
    pub fn det(&self) -> (f64, f64) {
        let mut dd = 0.0;
        for c in 0..3 {
            let mut m = self.a;
            for (row, drow) in m.iter_mut().zip(&self.da) {
                row[c] = drow[c];
            }
            dd += det3(&m);
        }
        (det3(&self.a), dd)
    }
}

/// Steps between two orthonormalisations of the three solutions.
pub const ORTHO_EVERY: usize = 8;

/// One solution of the augmented linear problem: `phi_{i-1}`, `phi_i`, the forcing
/// coefficients `(c_3, c_4)` of `c_3 sin theta + c_4 cos theta`, and the running Simpson
/// sums of `phi cos theta`, `phi sin theta` (weights 1, 4, 2, ..., without `h/3`).
type Column = [f64; 6];

/// Integrates the three problems of eqn `solveeq2` at `zeta`.
///
/// Under tension (`w < 0`) the solutions grow like `exp(gamma s)` and align with the
/// dominant one, so that `det A` of the raw columns would cancel to noise beyond
/// `gamma l ~ 20`. Every [`ORTHO_EVERY`] steps the three columns (each the whole state of
/// a linear problem: the recursion is linear in them) are replaced by an orthonormal basis
/// of their span, `V -> V R^-1` (Gram-Schmidt, `R` with positive diagonal), and their
/// `zeta`-derivatives by the derivative of that map, `dV -> (dV - V R^-1 dR) R^-1` with
/// `dR R^-1` the upper part of `R^-T dG R^-1`, `G = V^T V`. The returned `A` is then
/// `A(zeta) R_total^-1` with `det R_total > 0`: the same roots and signs as `det A`, and
/// its exact derivative. The steps where it happens do not depend on `zeta`.
pub fn integrate(p: &Profile, zeta: f64, keep: bool) -> Integration {
    let n = p.n;
    let h = p.h;
    let q = h * h / 12.0;
    // Taylor start: y(h) to O(h^5) from y(0), y'(0) and derivatives of w and f at 0,
    // with psi = theta - beta, psi' = kappa, kappa' = -gamma^2 sin psi (the equilibrium)
    let (k0, g2) = (p.kappa0, p.gamma2);
    let (s0, c0) = (p.sin_tb[0], p.cos_tb[0]);
    let dkappa = -g2 * s0;
    let w0 = p.w[0];
    let w1 = -g2 * s0 * k0;
    let w2 = -g2 * (c0 * k0 * k0 + s0 * dkappa);
    let (st, ct) = (p.sin_t[0], p.cos_t[0]);
    // (f, f', f'') at 0 for f = 0, sin theta, cos theta
    let fd = [
        (0.0, 0.0, 0.0),
        (st, ct * k0, -st * k0 * k0 + ct * dkappa),
        (ct, -st * k0, -ct * k0 * k0 - st * dkappa),
    ];
    let start = [(0.0, 1.0), (0.0, 0.0), (0.0, 0.0)];
    let forcing0 = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)];
    let weight = |i: usize| {
        if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        }
    };
    let mut v: [Column; 3] = [[0.0; 6]; 3];
    let mut dv: [Column; 3] = [[0.0; 6]; 3];
    let mut paths: Option<[Vec<f64>; 3]> =
        keep.then(|| std::array::from_fn(|_| Vec::with_capacity(n + 1)));
    let (g0, g1, g2d) = (-zeta * w0, -zeta * w1, -zeta * w2);
    for j in 0..3 {
        let (y0, yp0) = start[j];
        let (f0, f1, f2) = fd[j];
        let y2 = g0 * y0 + f0;
        let y3 = g1 * y0 + g0 * yp0 + f1;
        let y4 = g2d * y0 + 2.0 * g1 * yp0 + g0 * y2 + f2;
        let y1 = y0 + h * (yp0 + h * (y2 / 2.0 + h * (y3 / 6.0 + h * y4 / 24.0)));
        // d/dzeta (y0, y0' fixed)
        let dy2 = -w0 * y0;
        let dy3 = -w1 * y0 - w0 * yp0;
        let dy4 = -w2 * y0 - 2.0 * w1 * yp0 - w0 * y2 + g0 * dy2;
        let z1 = h * h * (dy2 / 2.0 + h * (dy3 / 6.0 + h * dy4 / 24.0));
        let (wt0, wt1) = (weight(0), weight(1));
        v[j] = [
            y0,
            y1,
            forcing0[j].0,
            forcing0[j].1,
            wt0 * y0 * p.cos_t[0] + wt1 * y1 * p.cos_t[1],
            wt0 * y0 * p.sin_t[0] + wt1 * y1 * p.sin_t[1],
        ];
        dv[j] = [
            0.0,
            z1,
            0.0,
            0.0,
            wt1 * z1 * p.cos_t[1],
            wt1 * z1 * p.sin_t[1],
        ];
        if let Some(ps) = paths.as_mut() {
            ps[j].push(y0);
            ps[j].push(y1);
        }
    }
    for i in 1..n {
        let (wm, wi, wp) = (p.w[i - 1], p.w[i], p.w[i + 1]);
        let am = 1.0 + zeta * q * wm;
        let bi = 1.0 - 5.0 * zeta * q * wi;
        let ap = 1.0 + zeta * q * wp;
        let wt = weight(i + 1);
        let (cp, sp) = (p.cos_t[i + 1], p.sin_t[i + 1]);
        let fs = p.sin_t[i + 1] + 10.0 * p.sin_t[i] + p.sin_t[i - 1];
        let fc = p.cos_t[i + 1] + 10.0 * p.cos_t[i] + p.cos_t[i - 1];
        for j in 0..3 {
            let (c, dc) = (&mut v[j], &mut dv[j]);
            let rhs = q * (c[2] * fs + c[3] * fc);
            let yn = (2.0 * bi * c[1] - am * c[0] + rhs) / ap;
            let drhs = q * (dc[2] * fs + dc[3] * fc);
            let zn = (2.0 * bi * dc[1] - am * dc[0] + drhs
                - q * (10.0 * wi * c[1] + wm * c[0] + wp * yn))
                / ap;
            c[0] = c[1];
            c[1] = yn;
            dc[0] = dc[1];
            dc[1] = zn;
            c[4] += wt * yn * cp;
            c[5] += wt * yn * sp;
            dc[4] += wt * zn * cp;
            dc[5] += wt * zn * sp;
            if let Some(ps) = paths.as_mut() {
                ps[j].push(yn);
            }
        }
        if (i + 1) % ORTHO_EVERY == 0 && i + 1 < n {
            orthonormalise(&mut v, &mut dv, h, paths.as_mut());
        }
    }
    let k = h / 3.0;
    let mut a = [[0.0; 3]; 3];
    let mut da = [[0.0; 3]; 3];
    for j in 0..3 {
        a[0][j] = v[j][1];
        a[1][j] = k * v[j][4];
        a[2][j] = k * v[j][5];
        da[0][j] = dv[j][1];
        da[1][j] = k * dv[j][4];
        da[2][j] = k * dv[j][5];
    }
    Integration { a, da, paths }
}

/// `V -> V R^-1` and `dV -> (dV - V R^-1 dR) R^-1` (see [`integrate`]), the inner product
/// weighting the Simpson sums by `h/3` (so that they count like integrals).
// 3 x 3 triangular kernels read best with explicit indices
#[allow(clippy::needless_range_loop)]
fn orthonormalise(
    v: &mut [Column; 3],
    dv: &mut [Column; 3],
    h: f64,
    paths: Option<&mut [Vec<f64>; 3]>,
) {
    let wts = [1.0, 1.0, 1.0, 1.0, h / 3.0, h / 3.0];
    let dot =
        |x: &Column, y: &Column| -> f64 { (0..6).map(|k| wts[k] * wts[k] * x[k] * y[k]).sum() };
    // Gram matrix and its derivative
    let mut gm = [[0.0; 3]; 3];
    let mut dg = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            gm[a][b] = dot(&v[a], &v[b]);
            dg[a][b] = dot(&dv[a], &v[b]) + dot(&v[a], &dv[b]);
        }
    }
    // Cholesky G = R^T R (R upper, positive diagonal)
    let mut r = [[0.0; 3]; 3];
    for j in 0..3 {
        for i in 0..=j {
            let mut sum = gm[i][j];
            for k in 0..i {
                sum -= r[k][i] * r[k][j];
            }
            if i == j {
                if sum.is_nan() || sum <= 0.0 {
                    return; // degenerate (cannot happen for independent solutions)
                }
                r[i][i] = sum.sqrt();
            } else {
                r[i][j] = sum / r[i][i];
            }
        }
    }
    // R^-1 (upper)
    let mut ri = [[0.0; 3]; 3];
    for i in (0..3).rev() {
        ri[i][i] = 1.0 / r[i][i];
        for j in i + 1..3 {
            let mut sum = 0.0;
            for k in i + 1..=j {
                sum += r[i][k] * ri[k][j];
            }
            ri[i][j] = -sum / r[i][i];
        }
    }
    // X = R^-T dG R^-1, U = dR R^-1 = upper(X) with half diagonal
    let mut x = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            let mut sum = 0.0;
            for c in 0..3 {
                for d in 0..3 {
                    sum += ri[c][a] * dg[c][d] * ri[d][b];
                }
            }
            x[a][b] = sum;
        }
    }
    let mut u = [[0.0; 3]; 3];
    for a in 0..3 {
        u[a][a] = 0.5 * x[a][a];
        for b in a + 1..3 {
            u[a][b] = x[a][b];
        }
    }
    // new columns: V R^-1 (column j of the new basis = sum_k V_k ri[k][j])
    let mut nv: [Column; 3] = [[0.0; 6]; 3];
    for j in 0..3 {
        for k in 0..=j {
            for c in 0..6 {
                nv[j][c] += v[k][c] * ri[k][j];
            }
        }
    }
    // dV_new = (dV - V_new dR) R^-1 = dV R^-1 - V_new U
    let mut ndv: [Column; 3] = [[0.0; 6]; 3];
    for j in 0..3 {
        for c in 0..6 {
            let mut sum = 0.0;
            for k in 0..=j {
                sum += dv[k][c] * ri[k][j];
            }
            for k in 0..=j {
                sum -= nv[k][c] * u[k][j];
            }
            ndv[j][c] = sum;
        }
    }
    *v = nv;
    *dv = ndv;
    if let Some(ps) = paths {
        let len = ps[0].len();
        for i in 0..len {
            let old = [ps[0][i], ps[1][i], ps[2][i]];
            for j in 0..3 {
                ps[j][i] = (0..=j).map(|k| old[k] * ri[k][j]).sum();
            }
        }
    }
}

/// `det A(zeta)` and its derivative.
pub fn det_a(p: &Profile, zeta: f64) -> (f64, f64) {
    integrate(p, zeta, false).det()
}

/// How finely `[0, 1]` is sampled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScanOptions {
    /// intervals of the `zeta` scan
    pub samples: usize,
    /// integration steps (`None`: from the load, see [`Profile::new`])
    pub steps: Option<usize>,
}

impl Default for ScanOptions {
    fn default() -> Self {
        ScanOptions {
            samples: 32,
            steps: None,
        }
    }
}

/// A root of `det A` in `[0, 1]`: simple (a sign change) or double (a tangency).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    pub zeta: f64,
    pub double: bool,
}

/// The result of a scan.
#[derive(Debug, Clone, PartialEq)]
pub struct DetScan {
    /// the roots in `[0, 1]`, increasing
    pub roots: Vec<Root>,
    /// `det A(1)` and its derivative
    pub at_one: (f64, f64),
    /// `det A(0)` (its sign against that at 1 gives the parity of the roots in between)
    pub at_zero: f64,
    /// the largest `|det A|` evaluated
    pub scale: f64,
    /// determinant evaluations spent
    pub evaluations: usize,
    /// integration steps used
    pub steps: usize,
}

/// An extremum of the interpolant below this fraction of the smaller of its interval's
/// two samples is examined.
const EXAMINE: f64 = 0.25;
/// `|det A|` at a local minimum, relative to the larger of its interval's samples, that
/// counts as a double root.
const DOUBLE: f64 = 1e-9;
/// Width to which roots are refined.
const ZETA_TOL: f64 = 1e-13;

struct Evaluator<'a> {
    p: &'a Profile,
    count: usize,
}

impl Evaluator<'_> {
    fn at(&mut self, zeta: f64) -> (f64, f64) {
        self.count += 1;
        det_a(self.p, zeta)
    }

    /// The root in `[a, b]` (`fa`, `fb` of opposite signs): Newton steps kept inside the
    /// shrinking bracket, bisection where they would leave it.
    fn refine(&mut self, mut a: f64, mut fa: f64, mut b: f64, guess: f64) -> f64 {
        let mut x = guess.clamp(a, b);
        for _ in 0..100 {
            if b - a <= ZETA_TOL {
                break;
            }
            let (fx, dx) = self.at(x);
            if fx == 0.0 {
                return x;
            }
            if fx.signum() == fa.signum() {
                a = x;
                fa = fx;
            } else {
                b = x;
            }
            let newton = x - fx / dx;
            let step_ok = newton > a && newton < b && dx != 0.0;
            let next = if step_ok { newton } else { 0.5 * (a + b) };
            if (next - x).abs() <= ZETA_TOL {
                return next;
            }
            x = next;
        }
        0.5 * (a + b)
    }
}

/// The samples of the scan: a quarter of them uniform on `[0, 1/2]`, the rest uniform in
/// `lambda = 1 - 1/zeta` on `[-1, 0]` (`zeta` on `[1/2, 1]`, denser towards 1), where the
/// roots of marginal equilibria crowd (a Galerkin eigenvalue `lambda` near 0 is a root
/// `zeta` near 1).
pub fn zeta_grid(samples: usize) -> Vec<f64> {
    let m = samples.max(4);
    let low = m / 4;
    let mut zs: Vec<f64> = (0..low).map(|k| 0.5 * k as f64 / low as f64).collect();
    let high = m - low;
    for k in 0..=high {
        let lam = -1.0 + k as f64 / high as f64;
        zs.push(1.0 / (1.0 - lam));
    }
    zs
}

/// Every root of `det A(zeta)` in `[0, 1]` for the equilibrium sampled in `p`.
pub fn scan_profile(p: &Profile, opts: ScanOptions) -> DetScan {
    let zs = zeta_grid(opts.samples);
    let m = zs.len() - 1;
    let mut ev = Evaluator { p, count: 0 };
    // the counting function, evaluated by halving the sample range where it changes
    // (O(N) each: one evaluation at 1 settles a stable equilibrium); det A only where it
    // is needed: at 0 and 1 (the parity check of the verdict) and at the ends of the
    // sample intervals that hold roots
    let mut counts: Vec<Option<Option<usize>>> = vec![None; m + 1];
    counts[0] = Some(Some(0));
    let mut count =
        |k: usize| -> Option<usize> { *counts[k].get_or_insert_with(|| count_at(p, zs[k])) };
    let mut vals: Vec<Option<(f64, f64)>> = vec![None; m + 1];
    let mut det = |k: usize, ev: &mut Evaluator<'_>| -> (f64, f64) {
        *vals[k].get_or_insert_with(|| ev.at(zs[k]))
    };
    let at_zero = det(0, &mut ev).0;
    let at_one = det(m, &mut ev);
    let mut roots: Vec<Root> = Vec::new();
    // sample ranges [i, j] still to examine
    let mut stack = vec![(0usize, m)];
    while let Some((i, j)) = stack.pop() {
        match (count(i), count(j)) {
            (Some(ci), Some(cj)) if cj <= ci => {} // no root in [zs[i], zs[j])
            (Some(ci), Some(cj)) if j == i + 1 => {
                let (fa, fb) = (det(i, &mut ev).0, det(j, &mut ev).0);
                isolate(p, &mut ev, (zs[i], fa, ci), (zs[j], fb, cj), &mut roots);
            }
            // a sample where the discrete form is singular: the determinant alone
            (None, _) | (_, None) if j == i + 1 => {
                let (va, vb) = (det(i, &mut ev), det(j, &mut ev));
                det_interval(&mut ev, (zs[i], va), (zs[j], vb), &mut roots)
            }
            _ => {
                let mid = (i + j) / 2;
                stack.push((mid, j));
                stack.push((i, mid));
            }
        }
    }
    roots.sort_by(|x, y| x.zeta.total_cmp(&y.zeta));
    let scale = vals.iter().flatten().map(|v| v.0.abs()).fold(0.0, f64::max);
    DetScan {
        roots,
        at_one,
        at_zero,
        scale,
        evaluations: ev.count,
        steps: p.n,
    }
}

/// [`count_below`] at `zeta`, or next to it where the discrete form is singular there.
pub(crate) fn count_at(p: &Profile, zeta: f64) -> Option<usize> {
    count_below(p, zeta)
        .or_else(|| count_below(p, zeta * (1.0 - 1e-10)))
        .or_else(|| count_below(p, zeta * (1.0 + 1e-10)))
}

/// A bound on how far the counting function's second-order discretisation moves an
/// eigenvalue near `zeta = 1`: `3 (h gamma)^2 / 12` relative.
pub(crate) fn count_error(p: &Profile) -> f64 {
    let hg2 = p.h * p.h * p.gamma2;
    (0.25 * hg2).clamp(1e-9, 0.05)
}

/// Width below which an interval holding several roots reports them as one multiple root.
const ISOLATE_TOL: f64 = 1e-12;

/// The roots in `[a, b)`, `N(b) - N(a)` of them: halved by the count until each part holds
/// one, which is then refined by Newton on `det A` where `det A` changes sign across it, or
/// by bisection of the count where it does not (the two discretisations put a root
/// `O(h^2)` apart; `det A`'s is the accurate one).
fn isolate(
    p: &Profile,
    ev: &mut Evaluator<'_>,
    (a, fa, ca): (f64, f64, usize),
    (b, fb, cb): (f64, f64, usize),
    roots: &mut Vec<Root>,
) {
    let k = cb - ca;
    if k == 0 {
        return;
    }
    if b - a <= ISOLATE_TOL {
        let z = 0.5 * (a + b);
        for _ in 0..k / 2 {
            roots.push(Root {
                zeta: z,
                double: true,
            });
        }
        if k % 2 == 1 {
            roots.push(Root {
                zeta: z,
                double: false,
            });
        }
        return;
    }
    if k == 1 {
        if fa != 0.0 && fb != 0.0 && fa.signum() != fb.signum() {
            let r = ev.refine(a, fa, b, a + (b - a) * fa / (fa - fb));
            roots.push(Root {
                zeta: r,
                double: false,
            });
            return;
        }
        if fa == 0.0 {
            roots.push(Root {
                zeta: a,
                double: false,
            });
            return;
        }
        // no sign change of det A across the count's interval. At the top of the scan
        // (b = 1) the count's root may sit below 1 where det A's, the accurate one (fourth
        // order against second), is just above: det A decides, looking up to the count's
        // error beyond 1, and a root it puts above 1 is no root of [0, 1]
        if b == 1.0 {
            let reach = count_error(p);
            let (fc, _) = ev.at(1.0 + reach);
            if fc != 0.0 && fc.signum() != fb.signum() {
                return;
            }
        }
        // otherwise bisect the count
        let (mut lo, mut hi) = (a, b);
        while hi - lo > ISOLATE_TOL {
            let mid = 0.5 * (lo + hi);
            match count_at(p, mid) {
                Some(c) if c > ca => hi = mid,
                Some(_) => lo = mid,
                None => break,
            }
        }
        roots.push(Root {
            zeta: 0.5 * (lo + hi),
            double: false,
        });
        return;
    }
    let mid = 0.5 * (a + b);
    let Some(cm) = count_at(p, mid) else {
        det_interval(ev, (a, (fa, 0.0)), (b, (fb, 0.0)), roots);
        return;
    };
    let cm = cm.clamp(ca, cb);
    let (fm, _) = ev.at(mid);
    isolate(p, ev, (a, fa, ca), (mid, fm, cm), roots);
    isolate(p, ev, (mid, fm, cm), (b, fb, cb), roots);
}

/// The roots of `det A` in `[a, b]` from the determinant alone: a sign change, or an
/// extremum of the Hermite interpolant dipping through or touching zero.
fn det_interval(
    ev: &mut Evaluator<'_>,
    (a, (fa, da)): (f64, (f64, f64)),
    (b, (fb, db)): (f64, (f64, f64)),
    roots: &mut Vec<Root>,
) {
    let dz = b - a;
    if fa == 0.0 {
        roots.push(Root {
            zeta: a,
            double: false,
        });
        return;
    }
    if fb != 0.0 && fa.signum() != fb.signum() {
        let r = ev.refine(a, fa, b, a + dz * fa / (fa - fb));
        roots.push(Root {
            zeta: r,
            double: false,
        });
        return;
    }
    if fb == 0.0 {
        return; // counted with the next interval (or at 1)
    }
    for t in hermite_extrema(fa, fb, da * dz, db * dz) {
        let pt = hermite(fa, fb, da * dz, db * dz, t);
        // the size of det A varies by orders of magnitude over [0, 1]: "near zero" is
        // judged against the interval's own samples
        let examine = pt.signum() != fa.signum() || pt.abs() < EXAMINE * fa.abs().min(fb.abs());
        if !examine {
            continue;
        }
        let zc = a + t * dz;
        let (fc, _) = ev.at(zc);
        if fc.signum() != fa.signum() {
            for (lo, flo, hi) in [(a, fa, zc), (zc, fc, b)] {
                let r = ev.refine(lo, flo, hi, 0.5 * (lo + hi));
                roots.push(Root {
                    zeta: r,
                    double: false,
                });
            }
            return;
        }
        if let Some(r) = tangency(ev, a, b, zc, fa, fa.abs().max(fb.abs())) {
            roots.extend(r);
            return;
        }
    }
}

/// [`scan_profile`] of an equilibrium.
pub fn scan(shape: &Shape, opts: ScanOptions) -> Result<DetScan, StabilityError> {
    let p = Profile::new(shape, opts.steps)?;
    Ok(scan_profile(&p, opts))
}

/// The cubic Hermite interpolant on `[0, 1]` of values `f0`, `f1` and slopes `d0`, `d1`.
fn hermite(f0: f64, f1: f64, d0: f64, d1: f64, t: f64) -> f64 {
    let t2 = t * t;
    let t3 = t2 * t;
    (2.0 * t3 - 3.0 * t2 + 1.0) * f0
        + (t3 - 2.0 * t2 + t) * d0
        + (-2.0 * t3 + 3.0 * t2) * f1
        + (t3 - t2) * d1
}

/// Interior stationary points of [`hermite`].
fn hermite_extrema(f0: f64, f1: f64, d0: f64, d1: f64) -> Vec<f64> {
    // p'(t) = 3 a t^2 + 2 b t + c
    let a = 2.0 * f0 + d0 - 2.0 * f1 + d1;
    let b = -3.0 * f0 - 2.0 * d0 + 3.0 * f1 - d1;
    let c = d0;
    let (qa, qb, qc) = (3.0 * a, 2.0 * b, c);
    let mut out = Vec::new();
    if qa.abs() <= 1e-14 * (qb.abs() + qc.abs()) {
        if qb != 0.0 {
            out.push(-qc / qb);
        }
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let sq = disc.sqrt();
            let r = -0.5 * (qb + qb.signum() * sq);
            if r != 0.0 {
                out.push(r / qa);
                out.push(qc / r);
            } else {
                out.push(0.0);
            }
        }
    }
    out.retain(|t| *t > 0.0 && *t < 1.0);
    out.sort_by(f64::total_cmp);
    out
}

/// The minimum of `|det A|` on `[a, b]` from `zc` (no sign change at `a`, `zc`, `b`): a
/// sign change met on the way gives two roots, a minimum below `DOUBLE * scale` a double
/// root, otherwise none.
fn tangency(
    ev: &mut Evaluator<'_>,
    a: f64,
    b: f64,
    zc: f64,
    fa: f64,
    scale: f64,
) -> Option<Vec<Root>> {
    const G: f64 = 0.381_966_011_250_105_2;
    let (mut lo, mut hi) = (a, b);
    let mut x = zc;
    let mut fx = ev.at(x).0;
    for _ in 0..60 {
        if hi - lo <= 1e-12 {
            break;
        }
        let u = if x - lo > hi - x {
            x - G * (x - lo)
        } else {
            x + G * (hi - x)
        };
        let fu = ev.at(u).0;
        if fu.signum() != fa.signum() {
            // f(a), f(b) share a sign, f(u) has the other: a pair
            let r1 = ev.refine(a, fa, u, 0.5 * (a + u));
            let r2 = ev.refine(u, fu, b, 0.5 * (u + b));
            return Some(vec![
                Root {
                    zeta: r1,
                    double: false,
                },
                Root {
                    zeta: r2,
                    double: false,
                },
            ]);
        }
        if fu.abs() < fx.abs() {
            if u < x {
                hi = x;
            } else {
                lo = x;
            }
            x = u;
            fx = fu;
        } else if u < x {
            lo = u;
        } else {
            hi = u;
        }
    }
    (fx.abs() <= DOUBLE * scale).then(|| {
        vec![Root {
            zeta: x,
            double: true,
        }]
    })
}
