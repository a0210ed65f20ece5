//! Where the roots of each family lie: the residual of eqn `sistPOSnoflex` sampled on a
//! grid over the family's window in `(beta, v = atanh k)`, and the cells where both of its
//! components change sign, each a seed for Newton.
//!
//! One sample of the inflectional window serves every `(m, p)`: the end amplitudes are
//! `omega_0 = asin(sin chi_0 / eta)` and `omega_l = +-asin(sin chi_l / eta) + m pi`, so
//! `F(omega_l) = +-F(.) + 2 m K` and the same for `E` (eqn `sistPOSnoflex`): four
//! incomplete integrals and the complete pair per sample, whatever `m_max`.

use crate::ends::Ends;
use crate::separatrix::{self, V_SEPARATRIX};
use crate::shape::{Family, Shape};
use snaprs_elliptic::{e_with, f_with, Modulus};
use std::f64::consts::PI;

/// Samples per direction of a window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Resolution {
    /// along `beta`
    pub beta: usize,
    /// along `v`
    pub v: usize,
}

/// The default: every root of the test suite's oracle and of the seed-grid enumerator
/// on the comparison sets is found (see `tests/enumerate.rs`).
pub const RESOLUTION: Resolution = Resolution { beta: 24, v: 24 };

/// Largest `v = atanh k` sampled at end distance `d`: high tension next to `d = l` has
/// `gamma l ~ c / (1 - d)` with `c` the shortening of the boundary layers (at most `8`
/// per layer) and `K ~ gamma l / (2 m)`.
pub fn v_top(d: f64) -> f64 {
    (60.0 + 10.0 / (1.0 - d)).min(1e15)
}

/// Offsets `v_j - v_min` of the samples of a column: linear (`~1.5 / n` apart) for small
/// `v`, where `v ~ k`, growing exponentially up to `v_top`: `top sinh(lambda t)/sinh(lambda)`.
pub fn v_offsets(top: f64, n: usize) -> Vec<f64> {
    const SLOPE: f64 = 1.5;
    // top lambda / sinh(lambda) = SLOPE, by bisection on lambda (decreasing in lambda)
    let (mut lo, mut hi) = (1e-6_f64, 60.0_f64);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if top * mid / mid.sinh() > SLOPE {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let lambda = 0.5 * (lo + hi);
    let last = (n - 1).max(1) as f64;
    (0..n)
        .map(|j| top * (lambda * j as f64 / last).sinh() / lambda.sinh())
        .collect()
}

/// The residual at one sample: `[r_0, r_1]` of eqn `sistPOSnoflex`, or `None` where the
/// family has no shape (outside its window).
type Sample = Option<[f64; 2]>;

/// The inflectional end integrals at one `(beta, v)`, shared by every `(m, p)`.
struct Inflectional {
    k: f64,
    w0: f64,
    wl: f64,
    f0: f64,
    fl: f64,
    e0: f64,
    el: f64,
    big_k: f64,
    big_e: f64,
}

impl Inflectional {
    fn at(ends: Ends, beta: f64, v: f64) -> Option<Inflectional> {
        let chi0 = 0.5 * (ends.theta_0 - beta);
        let chil = 0.5 * (ends.theta_l - beta);
        let (k, kc) = if v < V_SEPARATRIX {
            (v.tanh(), 1.0 / v.cosh())
        } else {
            (1.0, 0.0)
        };
        let (s0, sl) = (chi0.sin() / k, chil.sin() / k);
        if !(s0.abs() <= 1.0 && sl.abs() <= 1.0) {
            return None;
        }
        let (w0, wl) = (s0.asin(), sl.asin());
        if v >= V_SEPARATRIX {
            let (p0, e0) = separatrix::f_e(w0);
            let (pl, el) = separatrix::f_e(wl);
            return Some(Inflectional {
                k,
                w0,
                wl,
                f0: p0.w,
                fl: pl.w,
                e0,
                el,
                big_k: separatrix::complete_k(v),
                big_e: 1.0,
            });
        }
        let md = Modulus::from_parts(k, kc).ok()?;
        let (big_k, big_e) = md.complete_ke();
        // |omega| <= pi/2: no reduction, K is not called for
        let f = |phi: f64| f_with(phi, &md, || (big_k, 0.0)).ok();
        let e = |phi: f64| e_with(phi, &md, || big_e).ok();
        Some(Inflectional {
            k,
            w0,
            wl,
            f0: f(w0)?,
            fl: f(wl)?,
            e0: e(w0)?,
            el: e(wl)?,
            big_k,
            big_e,
        })
    }

    /// The residual of the family `(m, p)` (the same formulas as [`Shape::with_modulus`]).
    fn residual(&self, ends: Ends, beta: f64, m: u32, p: u8) -> Sample {
        let sign_m = if m.is_multiple_of(2) { 1.0 } else { -1.0 };
        let sign_p = if m == 0 || p == 0 { 1.0 } else { -1.0 };
        let two_m = 2.0 * m as f64 * sign_p;
        let ul = two_m.mul_add(self.big_k, sign_m * self.fl);
        let el = two_m.mul_add(self.big_e, sign_m * self.el);
        let len = ul - self.f0;
        if len == 0.0 || !len.is_finite() {
            return None;
        }
        let a = 2.0 * (el - self.e0) / len - 1.0;
        let b = 2.0 * self.k * (sign_m * self.wl.cos() - self.w0.cos()) / len;
        let (sb, cb) = beta.sin_cos();
        let r = [a - ends.d * cb, b - ends.d * sb];
        (r[0].is_finite() && r[1].is_finite()).then_some(r)
    }
}

/// Both components of the residual change sign (or vanish) over the four corners.
fn brackets(corners: [Sample; 4]) -> bool {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for c in corners {
        let Some(r) = c else { return false };
        for i in 0..2 {
            lo[i] = lo[i].min(r[i]);
            hi[i] = hi[i].max(r[i]);
        }
    }
    lo[0] <= 0.0 && hi[0] >= 0.0 && lo[1] <= 0.0 && hi[1] >= 0.0
}

/// A cell of the sampling grid that brackets a root: its corners `(beta, v)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    pub family: Family,
    pub corners: [(f64, f64); 4],
}

impl Cell {
    /// The mean of the corners, the first Newton seed.
    pub fn centre(&self) -> (f64, f64) {
        let mut b = 0.0;
        let mut v = 0.0;
        for (cb, cv) in self.corners {
            b += 0.25 * cb;
            v += 0.25 * cv;
        }
        (b, v)
    }

    /// Whether `(beta, v)` lies in the cell's bounding box, widened by `slack` of its size.
    pub fn holds(&self, beta: f64, v: f64, slack: f64) -> bool {
        let (mut b0, mut b1, mut v0, mut v1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for (cb, cv) in self.corners {
            b0 = b0.min(cb);
            b1 = b1.max(cb);
            v0 = v0.min(cv);
            v1 = v1.max(cv);
        }
        let (db, dv) = (slack * (b1 - b0), slack * (v1 - v0));
        beta >= b0 - db && beta <= b1 + db && v >= v0 - dv && v <= v1 + dv
    }
}

/// Every cell of the inflectional window (all `(m, p)` with `m <= m_max`) and of the
/// non-inflectional one that brackets a root, in a fixed order.
pub fn cells(ends: Ends, m_max: u32, res: Resolution) -> Vec<Cell> {
    let mut out = Vec::new();
    let offsets = v_offsets(v_top(ends.d), res.v);
    inflectional_cells(ends, m_max, res, &offsets, &mut out);
    non_inflectional_cells(ends, res, &offsets, &mut out);
    out
}

fn inflectional_cells(
    ends: Ends,
    m_max: u32,
    res: Resolution,
    offsets: &[f64],
    out: &mut Vec<Cell>,
) {
    let lo = ends.theta_0.max(ends.theta_l) - PI;
    let hi = ends.theta_0.min(ends.theta_l) + PI;
    if hi <= lo {
        return;
    }
    let fams: Vec<(u32, u8)> = std::iter::once((0, 0))
        .chain((1..=m_max).flat_map(|m| [(m, 0), (m, 1)]))
        .collect();
    // columns from just inside the window's ends (where eta_min = 1) across it, plus the
    // kinks of the lower boundary eta_min(beta) = max(|sin chi_0|, |sin chi_l|) at
    // beta = theta_A + j pi (a chord across a kink would cut off the roots just above it)
    let nb = res.beta.max(2);
    let width = hi - lo;
    let mut betas: Vec<f64> = (0..nb)
        .map(|i| lo + width * (i as f64 / (nb - 1) as f64).clamp(1e-6, 1.0 - 1e-6))
        .collect();
    let ta = ends.theta_a();
    for j in [-2.0, -1.0, 0.0, 1.0, 2.0] {
        let kink = ta + j * PI;
        if kink > betas[0] && kink < betas[nb - 1] {
            betas.push(kink);
        }
    }
    betas.sort_by(f64::total_cmp);
    let mut prev: Option<Vec<(f64, f64, Vec<Sample>)>> = None;
    for beta in betas {
        let eta_min = (0.5 * (ends.theta_0 - beta))
            .sin()
            .abs()
            .max((0.5 * (ends.theta_l - beta)).sin().abs());
        // just inside the window, so that rounding of tanh keeps |sin chi / eta| <= 1
        let v_min = (eta_min.atanh() * (1.0 + 1e-12) + 1e-12).max(1e-4);
        let col: Vec<(f64, f64, Vec<Sample>)> = offsets
            .iter()
            .map(|&dv| {
                let v = v_min + dv;
                let samples = match Inflectional::at(ends, beta, v) {
                    Some(pt) => fams
                        .iter()
                        .map(|&(m, p)| pt.residual(ends, beta, m, p))
                        .collect(),
                    None => vec![None; fams.len()],
                };
                (beta, v, samples)
            })
            .collect();
        if let Some(pc) = &prev {
            for j in 0..offsets.len() - 1 {
                for (f, &(m, p)) in fams.iter().enumerate() {
                    let corners = [&pc[j], &pc[j + 1], &col[j + 1], &col[j]];
                    if brackets(corners.map(|c| c.2[f])) {
                        out.push(Cell {
                            family: Family::Inflectional { m, p },
                            corners: corners.map(|c| (c.0, c.1)),
                        });
                    }
                }
            }
        }
        prev = Some(col);
    }
}

fn non_inflectional_cells(ends: Ends, res: Resolution, offsets: &[f64], out: &mut Vec<Cell>) {
    let family = Family::NonInflectional;
    let mid = ends.theta_a();
    let nb = res.beta;
    // one period of beta, closed around; the first row next to xi = 0 (the force-free
    // circular arc), the others from V_MIN on
    const V_MIN: f64 = 1e-3;
    const V_FIRST: f64 = 1e-8;
    let row = |j: usize| if j == 0 { V_FIRST } else { V_MIN + offsets[j] };
    let sample = |beta: f64, v: f64| -> Sample {
        let r = Shape::at(family, ends, beta, v).ok()?.residual();
        (r[0].is_finite() && r[1].is_finite()).then_some(r)
    };
    let cols: Vec<(f64, Vec<Sample>)> = (0..nb)
        .map(|i| {
            let beta = mid - PI + 2.0 * PI * i as f64 / nb as f64;
            (
                beta,
                (0..offsets.len()).map(|j| sample(beta, row(j))).collect(),
            )
        })
        .collect();
    for i in 0..nb {
        let (b0, c0) = &cols[i];
        let (b1, c1) = &cols[(i + 1) % nb];
        let b1 = if i + 1 == nb { b1 + 2.0 * PI } else { *b1 };
        for j in 0..offsets.len() - 1 {
            let (v0, v1) = (row(j), row(j + 1));
            if brackets([c0[j], c1[j], c1[j + 1], c0[j + 1]]) {
                out.push(Cell {
                    family,
                    corners: [(*b0, v0), (b1, v0), (b1, v1), (*b0, v1)],
                });
            }
        }
    }
}
