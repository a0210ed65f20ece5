//! `det A(zeta)` of eqn `solveeq2` by Numerov integration: the three problems `phi^(2)`,
//! `phi^(3)`, `phi^(4)` (`phi'' + zeta w phi = f`, `f = 0, sin theta, cos theta`) started
//! by a fifth-order Taylor step, stepped by Numerov's recursion with its `zeta`-derivative,
//! the integrals of `A` by Simpson's rule on the same nodes, and `det A` with its
//! derivative by Jacobi's formula; or `det A` alone ([`det_value`]: the same value, bit for
//! bit, at about half the cost).

use super::orthonormal::{orthonormalise, M3};
use crate::profile::Profile;
use wide::f64x4;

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

/// Fewest steps between two orthonormalisations of the three solutions (see
/// [`ortho_every`]).
pub const ORTHO_EVERY: usize = 8;

/// Steps between two orthonormalisations on `p`: as many as keep the growth of the
/// solutions between two of them below `e` (`exp(gamma h steps) <= e`, the fastest growth
/// under tension being `exp(gamma s)`), at least [`ORTHO_EVERY`]: 24 on the default grid
/// (24 steps per unit of `gamma l`). A function of the grid and the load only, not of
/// `zeta`.
pub fn ortho_every(p: &Profile) -> usize {
    let gh = p.gamma2.sqrt() * p.h;
    if gh > 0.0 && gh.is_finite() {
        ((1.0 / gh).floor() as usize).clamp(ORTHO_EVERY, 4096)
    } else {
        4096
    }
}

/// One solution of the augmented linear problem: `phi_{i-1}`, `phi_i`, the forcing
/// coefficients `(c_3, c_4)` of `c_3 sin theta + c_4 cos theta`, and the running Simpson
/// sums of `phi cos theta`, `phi sin theta` (weights 1, 4, 2, ..., without `h/3`).
pub(super) type Column = [f64; 6];

/// The solutions with their `zeta`-derivatives.
type Columns = ([Column; 3], [Column; 3]);

/// The three solutions at the nodes, if asked for.
type Paths = Option<[Vec<f64>; 3]>;

/// Simpson's weight of node `i` of `0..=n` (1, 4, 2, ..., 4, 1; without `h/3`).
fn simpson_weight(i: usize, n: usize) -> f64 {
    if i == 0 || i == n {
        1.0
    } else if i % 2 == 1 {
        4.0
    } else {
        2.0
    }
}

/// Integrates the three problems of eqn `solveeq2` at `zeta`.
///
/// Under tension (`w < 0`) the solutions grow like `exp(gamma s)` and align with the
/// dominant one, so that `det A` of the raw columns would cancel to noise beyond
/// `gamma l ~ 20`. Every [`ortho_every`] steps the three columns (each the whole state of
/// a linear problem: the recursion is linear in them) are replaced by an orthonormal basis
/// of their span, `V -> V R^-1` (Gram-Schmidt, `R` with positive diagonal), and their
/// `zeta`-derivatives by the derivative of that map, `dV -> (dV - V R^-1 dR) R^-1` with
/// `dR R^-1` the upper part of `R^-T dG R^-1`, `G = V^T V`. The returned `A` is then
/// `A(zeta) R_total^-1` with `det R_total > 0`: the same roots and signs as `det A`, and
/// its exact derivative. The steps where it happens do not depend on `zeta`. Kept
/// solutions are put in the final basis at the end (each block of nodes by the product of
/// the later `R^-1`).
pub fn integrate(p: &Profile, zeta: f64, keep: bool) -> Integration {
    debug_assert!(!p.is_graded(), "Numerov integrates on the uniform grid");
    let n = p.n;
    let mut paths: Paths = keep.then(|| std::array::from_fn(|_| Vec::with_capacity(n + 1)));
    let (mut v, mut dv) = taylor_start(p, zeta, &mut paths);
    let mut blocks: Vec<(usize, M3)> = Vec::new();
    if keep {
        numerov_steps::<true, true>(p, zeta, &mut v, &mut dv, &mut paths, &mut blocks);
    } else {
        numerov_steps::<true, false>(p, zeta, &mut v, &mut dv, &mut paths, &mut blocks);
    }
    if let Some(ps) = paths.as_mut() {
        to_final_basis(ps, &blocks);
    }
    assemble(&v, &dv, p.h, paths)
}

/// `det A(zeta)` alone: [`integrate`] without the `zeta`-derivatives, the same value bit
/// for bit.
pub fn det_value(p: &Profile, zeta: f64) -> f64 {
    debug_assert!(!p.is_graded(), "Numerov integrates on the uniform grid");
    let mut none: Paths = None;
    let (mut v, mut dv) = taylor_start(p, zeta, &mut none);
    numerov_steps::<false, false>(p, zeta, &mut v, &mut dv, &mut none, &mut Vec::new());
    det3(&assemble(&v, &dv, p.h, None).a)
}

/// The kept solutions in the final basis: the nodes pushed after the `k`-th
/// orthonormalisation (`blocks[k] = (nodes before it, R^-1)`) times the product of every
/// later `R^-1`.
fn to_final_basis(ps: &mut [Vec<f64>; 3], blocks: &[(usize, M3)]) {
    // suffix[k] = R_k^-1 R_{k+1}^-1 ... (R^-1 upper): the map of the nodes kept before
    // the k-th orthonormalisation and after the one before it
    let id: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut suffix: Vec<M3> = vec![id; blocks.len() + 1];
    for k in (0..blocks.len()).rev() {
        let ri = blocks[k].1;
        let next = suffix[k + 1];
        let mut np = [[0.0; 3]; 3];
        for (r, row) in np.iter_mut().enumerate() {
            for (c, x) in row.iter_mut().enumerate() {
                *x = (r..3).map(|q| ri[r][q] * next[q][c]).sum();
            }
        }
        suffix[k] = np;
    }
    let [p0, p1, p2] = ps;
    let mut k = 0;
    for (i, ((a, b), c)) in p0
        .iter_mut()
        .zip(p1.iter_mut())
        .zip(p2.iter_mut())
        .enumerate()
    {
        while k < blocks.len() && blocks[k].0 <= i {
            k += 1;
        }
        // nodes before blocks[k].0 were pushed before the k-th orthonormalisation
        let m = &suffix[k];
        let old = [*a, *b, *c];
        let col = |j: usize| old[0] * m[0][j] + old[1] * m[1][j] + old[2] * m[2][j];
        (*a, *b, *c) = (col(0), col(1), col(2));
    }
}

/// The three solutions at nodes 0 and 1 and their Simpson sums so far.
fn taylor_start(p: &Profile, zeta: f64, paths: &mut Paths) -> Columns {
    let n = p.n;
    let h = p.h;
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
    let weight = |i: usize| simpson_weight(i, n);
    let mut v: [Column; 3] = [[0.0; 6]; 3];
    let mut dv: [Column; 3] = [[0.0; 6]; 3];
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
    (v, dv)
}

/// The three columns as lanes: `lanes[c]` holds component `c` of columns 0, 1, 2 (lane 3
/// unused), so that a step is the same few operations on one SIMD register.
type Lanes = [f64x4; 6];

fn to_lanes(v: &[Column; 3]) -> Lanes {
    std::array::from_fn(|c| f64x4::new([v[0][c], v[1][c], v[2][c], 0.0]))
}

fn from_lanes(l: &Lanes) -> [Column; 3] {
    let a: [[f64; 4]; 6] = l.map(|x| x.to_array());
    std::array::from_fn(|j| std::array::from_fn(|c| a[c][j]))
}

/// Numerov's recursion from node 1 to node `n`, with its `zeta`-derivative if `DERIV`,
/// the Simpson sums, and the orthonormalisation every [`ortho_every`] steps (each
/// recorded in `blocks` with the number of nodes kept before it, if `KEEP`).
fn numerov_steps<const DERIV: bool, const KEEP: bool>(
    p: &Profile,
    zeta: f64,
    v: &mut [Column; 3],
    dv: &mut [Column; 3],
    paths: &mut Paths,
    blocks: &mut Vec<(usize, M3)>,
) {
    let n = p.n;
    let h = p.h;
    let q = h * h / 12.0;
    let zq = zeta * q;
    let every = ortho_every(p);
    let (w, st, ct) = (&p.w[..=n], &p.sin_t[..=n], &p.cos_t[..=n]);
    let [mut x0, mut x1, mut x2, mut x3, mut x4, mut x5] = to_lanes(v);
    let [mut d0, mut d1, mut d2, mut d3, mut d4, mut d5] = to_lanes(dv);
    let sp = f64x4::splat;
    let mut i = 1;
    while i < n {
        // steps i..stop (the last one computes node `stop`, a multiple of `every`), then
        // an orthonormalisation (not after the last node)
        let stop = ((i / every + 1) * every).min(n);
        for i in i..stop {
            let (wm, wi, wp) = (w[i - 1], w[i], w[i + 1]);
            let am = sp(-zq.mul_add(wm, 1.0));
            let bi2 = sp(2.0 * (-5.0 * zq).mul_add(wi, 1.0));
            let inv_ap = sp(1.0 / zq.mul_add(wp, 1.0));
            // Simpson's weight of node i + 1
            let wt = if i + 1 == n {
                1.0
            } else if (i + 1) % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let (cp, snp) = (sp(wt * ct[i + 1]), sp(wt * st[i + 1]));
            let fs = sp(q * (st[i + 1] + 10.0 * st[i] + st[i - 1]));
            let fc = sp(q * (ct[i + 1] + 10.0 * ct[i] + ct[i - 1]));
            let rhs = x2.mul_add(fs, x3 * fc);
            let yn = bi2.mul_add(x1, am.mul_add(x0, rhs)) * inv_ap;
            if DERIV {
                let (qm, qi, qp) = (sp(q * wm), sp(10.0 * q * wi), sp(q * wp));
                let drhs = d2.mul_add(fs, d3 * fc);
                let src = qi.mul_add(x1, qm.mul_add(x0, qp * yn));
                let zn = (bi2.mul_add(d1, am.mul_add(d0, drhs)) - src) * inv_ap;
                d0 = d1;
                d1 = zn;
                d4 = zn.mul_add(cp, d4);
                d5 = zn.mul_add(snp, d5);
            }
            x0 = x1;
            x1 = yn;
            x4 = yn.mul_add(cp, x4);
            x5 = yn.mul_add(snp, x5);
            if KEEP {
                if let Some(ps) = paths.as_mut() {
                    let y = yn.to_array();
                    for (pj, yj) in ps.iter_mut().zip(y) {
                        pj.push(yj);
                    }
                }
            }
        }
        i = stop;
        if i < n {
            // node i was the last pushed: (i + 1) nodes kept before this
            let mut cv = from_lanes(&[x0, x1, x2, x3, x4, x5]);
            let mut cdv = from_lanes(&[d0, d1, d2, d3, d4, d5]);
            if let Some(ri) = orthonormalise::<DERIV>(&mut cv, &mut cdv, h) {
                if KEEP {
                    blocks.push((i + 1, ri));
                }
                [x0, x1, x2, x3, x4, x5] = to_lanes(&cv);
                [d0, d1, d2, d3, d4, d5] = to_lanes(&cdv);
            }
        }
    }
    *v = from_lanes(&[x0, x1, x2, x3, x4, x5]);
    *dv = from_lanes(&[d0, d1, d2, d3, d4, d5]);
}

/// `A` (and `dA / d zeta`) from the end values and the Simpson sums.
fn assemble(v: &[Column; 3], dv: &[Column; 3], h: f64, paths: Paths) -> Integration {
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

/// `det A(zeta)` and its derivative.
pub fn det_a(p: &Profile, zeta: f64) -> (f64, f64) {
    integrate(p, zeta, false).det()
}

#[cfg(test)]
mod tests {
    use super::*;
    use snaprs_elastica::{Ends, Family, Shape};

    /// `det_value` is `det_a`'s value bit for bit; the kept solutions are those of the
    /// integration in its final basis (the determinant of their end values and Simpson
    /// sums is `det A`), whatever the number of orthonormalisations.
    #[test]
    fn value_alone_and_kept_solutions_agree_with_the_integration() {
        let ends = Ends::new(0.6, -0.4, 0.9).unwrap();
        for (family, beta, v) in [
            (Family::Inflectional { m: 2, p: 1 }, 0.3, 0.4),
            (Family::Inflectional { m: 1, p: 0 }, -0.2, 2.0),
            (Family::NonInflectional, 1.1, 3.0),
        ] {
            let Ok(sh) = Shape::at(family, ends, beta, v) else {
                continue;
            };
            let p = Profile::new(&sh, None).unwrap();
            for zeta in [0.0, 0.37, 1.0] {
                let it = integrate(&p, zeta, true);
                assert_eq!(det_value(&p, zeta).to_bits(), it.det().0.to_bits());
                let ps = it.paths.as_ref().unwrap();
                let mut a = [[0.0; 3]; 3];
                for j in 0..3 {
                    a[0][j] = ps[j][p.n];
                    a[1][j] = p.simpson(|i| ps[j][i] * p.cos_t[i]);
                    a[2][j] = p.simpson(|i| ps[j][i] * p.sin_t[i]);
                }
                let (d, want) = (det3(&a), it.det().0);
                assert!(
                    (d - want).abs() <= 1e-9 * want.abs().max(1e-12),
                    "{family:?} zeta={zeta}: {d} against {want}"
                );
            }
        }
    }
}
