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

/// Integrates the three problems of eqn `solveeq2` at `zeta`.
pub fn integrate(p: &Profile, zeta: f64, keep: bool) -> Integration {
    let n = p.n;
    let h = p.h;
    let q = h * h / 12.0;
    // the forcing of each problem at node i
    let forcing = |j: usize, i: usize| match j {
        0 => 0.0,
        1 => p.sin_t[i],
        _ => p.cos_t[i],
    };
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
    let mut y = [[0.0f64; 3]; 2]; // [previous, current] per problem
    let mut z = [[0.0f64; 3]; 2];
    let mut paths: Option<[Vec<f64>; 3]> =
        keep.then(|| std::array::from_fn(|_| Vec::with_capacity(n + 1)));
    // Simpson sums: value (y) and derivative (z) of int y cos, int y sin
    let mut ic = [0.0f64; 3];
    let mut is = [0.0f64; 3];
    let mut dic = [0.0f64; 3];
    let mut dis = [0.0f64; 3];
    let weight = |i: usize| {
        if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        }
    };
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
        y[0][j] = y0;
        y[1][j] = y1;
        z[0][j] = 0.0;
        z[1][j] = z1;
        let (wt0, wt1) = (weight(0), weight(1));
        ic[j] += wt0 * y0 * p.cos_t[0] + wt1 * y1 * p.cos_t[1];
        is[j] += wt0 * y0 * p.sin_t[0] + wt1 * y1 * p.sin_t[1];
        dic[j] += wt1 * z1 * p.cos_t[1];
        dis[j] += wt1 * z1 * p.sin_t[1];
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
        for j in 0..3 {
            let rhs = q * (forcing(j, i + 1) + 10.0 * forcing(j, i) + forcing(j, i - 1));
            let yn = (2.0 * bi * y[1][j] - am * y[0][j] + rhs) / ap;
            let zn = (2.0 * bi * z[1][j]
                - am * z[0][j]
                - q * (10.0 * wi * y[1][j] + wm * y[0][j] + wp * yn))
                / ap;
            y[0][j] = y[1][j];
            y[1][j] = yn;
            z[0][j] = z[1][j];
            z[1][j] = zn;
            ic[j] += wt * yn * cp;
            is[j] += wt * yn * sp;
            dic[j] += wt * zn * cp;
            dis[j] += wt * zn * sp;
            if let Some(ps) = paths.as_mut() {
                ps[j].push(yn);
            }
        }
    }
    let k = h / 3.0;
    let mut a = [[0.0; 3]; 3];
    let mut da = [[0.0; 3]; 3];
    for j in 0..3 {
        a[0][j] = y[1][j];
        a[1][j] = k * ic[j];
        a[2][j] = k * is[j];
        da[0][j] = z[1][j];
        da[1][j] = k * dic[j];
        da[2][j] = k * dis[j];
    }
    Integration { a, da, paths }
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
            samples: 16,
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
    /// the largest `|det A|` sampled (the scale of "near zero")
    pub scale: f64,
    /// determinant evaluations spent
    pub evaluations: usize,
    /// integration steps used
    pub steps: usize,
}

/// Relative size of `|det A|` below which an extremum of the interpolant is examined.
const EXAMINE: f64 = 0.05;
/// Relative size of `|det A|` at a local minimum that counts as a double root.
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

/// Every root of `det A(zeta)` in `[0, 1]` for the equilibrium sampled in `p`.
pub fn scan_profile(p: &Profile, opts: ScanOptions) -> DetScan {
    let m = opts.samples.max(2);
    let mut ev = Evaluator { p, count: 0 };
    let zs: Vec<f64> = (0..=m).map(|k| k as f64 / m as f64).collect();
    let vals: Vec<(f64, f64)> = zs.iter().map(|&z| ev.at(z)).collect();
    let scale = vals.iter().map(|v| v.0.abs()).fold(0.0, f64::max);
    let mut roots: Vec<Root> = Vec::new();
    for k in 0..m {
        let (a, b) = (zs[k], zs[k + 1]);
        let ((fa, da), (fb, db)) = (vals[k], vals[k + 1]);
        let dz = b - a;
        if fa == 0.0 {
            roots.push(Root {
                zeta: a,
                double: false,
            });
            continue;
        }
        if fb != 0.0 && fa.signum() != fb.signum() {
            let guess = a + dz * fa / (fa - fb);
            let r = ev.refine(a, fa, b, guess);
            roots.push(Root {
                zeta: r,
                double: false,
            });
            continue;
        }
        if fb == 0.0 {
            continue; // counted with the next interval (or at 1)
        }
        // no sign change: the extrema of the Hermite cubic on [a, b]
        for t in hermite_extrema(fa, fb, da * dz, db * dz) {
            let pt = hermite(fa, fb, da * dz, db * dz, t);
            let examine = pt.signum() != fa.signum() || pt.abs() < EXAMINE * scale;
            if !examine {
                continue;
            }
            let zc = a + t * dz;
            let (fc, _) = ev.at(zc);
            if fc.signum() != fa.signum() {
                // a close pair
                for (lo, flo, hi) in [(a, fa, zc), (zc, fc, b)] {
                    let r = ev.refine(lo, flo, hi, 0.5 * (lo + hi));
                    roots.push(Root {
                        zeta: r,
                        double: false,
                    });
                }
                break;
            }
            // a touch, or a near miss: golden-section search of |det A| on [a, b]
            if let Some(r) = tangency(&mut ev, a, b, zc, fa, scale) {
                roots.extend(r);
                break;
            }
        }
    }
    roots.sort_by(|x, y| x.zeta.total_cmp(&y.zeta));
    DetScan {
        roots,
        at_one: vals[m],
        scale,
        evaluations: ev.count,
        steps: p.n,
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
