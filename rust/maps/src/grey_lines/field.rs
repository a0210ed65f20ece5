//! The function whose zero set is a grey line (module docs of `grey_lines`, Method):
//! for the inflectional family `(m, p)` hinged at `s = 0` on the side `sigma`
//! (`omega_0 = sigma pi/2`, eqn `changev`), `f(v, omega) = |(A_m(l), B_m(l))| - d` with
//! `A_m(l)`, `B_m(l)` of eqn `sistPOSnoflex`, and its samples on the grid in
//! `(v = atanh eta, omega)`: one evaluation of `F(omega)`, `E(omega)` per sample serves
//! every `(m, sigma)`.

use super::{GreyLineOptions, V_CAP, V_DENSE, V_LOW};
use snaprs_elastica::separatrix::{self, V_SEPARATRIX};
use snaprs_elastica::{bracket, Ends, Family, Shape, EXACT_HINGE_KC};
use snaprs_parallel::rayon_prelude::*;
use snaprs_parallel::with_pool;
use std::f64::consts::{FRAC_PI_2, PI};

/// The modulus `eta` as [`Shape::at`] holds it for `v`.
pub(super) fn eta_of(v: f64) -> f64 {
    if v >= V_SEPARATRIX {
        1.0
    } else {
        v.tanh()
    }
}

/// What one `v` contributes to every sample of its row: the modulus, the complete
/// integrals, and the hinge end's `F`, `E` at `+-pi/2` as `Shape` takes them for an end
/// exactly at its inflection (`asin(+-1)`): `+-K`, `+-E(k)` for `k' < EXACT_HINGE_KC`, at
/// `pi/2` rounded below.
#[derive(Debug, Clone, Copy)]
pub(super) struct Row {
    pub(super) v: f64,
    pub(super) eta: f64,
    pub(super) big_k: f64,
    pub(super) big_e: f64,
    /// `F(pi/2)`, `E(pi/2)`, `F(-pi/2)`, `E(-pi/2)` (`K`, `E(k)`, `-K`, `-E(k)` under
    /// high tension)
    pub(super) f_up: f64,
    pub(super) e_up: f64,
    pub(super) f_dn: f64,
    pub(super) e_dn: f64,
}

/// The row of `v`: one non-inflectional shape with end amplitudes `chi = +-pi/2` (for it
/// the amplitudes are `(theta - beta)/2` themselves, with no `asin` round trip).
pub(super) fn row(v: f64) -> Option<Row> {
    let ends = Ends::new(0.5, PI, -PI).ok()?;
    let sh = Shape::at(Family::NonInflectional, ends, 0.0, v).ok()?;
    // the hinge's F(+-pi/2), E(+-pi/2) as Shape takes them for an end exactly at its
    // inflection (sin chi / eta = +-1): +-K, +-E(k) from the complete integrals under
    // high tension (k' < EXACT_HINGE_KC), F, E at pi/2 rounded below
    let (big_k, big_e) = if v >= V_SEPARATRIX {
        (separatrix::complete_k(v), 1.0)
    } else {
        sh.modulus.complete_ke()
    };
    let exact = v >= V_SEPARATRIX || sh.modulus.kc() < EXACT_HINGE_KC;
    let hinge = if v >= V_SEPARATRIX {
        big_k
    } else {
        let kk = sh.modulus.complete_k_dd();
        1.0f64.mul_add(kk.0, kk.1)
    };
    let (f_up, e_up, f_dn, e_dn) = if exact {
        (hinge, big_e, -hinge, -big_e)
    } else {
        (sh.u0, sh.e0, sh.ul, sh.el)
    };
    let out = Row {
        v,
        eta: sh.k,
        big_k,
        big_e,
        f_up,
        e_up,
        f_dn,
        e_dn,
    };
    [big_k, big_e, out.f_up, out.f_dn]
        .iter()
        .all(|x| x.is_finite())
        .then_some(out)
}

/// One sample: the row, the free end's amplitude `omega` and `F(omega)`, `E(omega)`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Sample {
    pub(super) row: Row,
    pub(super) omega: f64,
    pub(super) f_w: f64,
    pub(super) e_w: f64,
}

pub(super) fn sample(row: &Row, omega: f64) -> Option<Sample> {
    let (f_w, e_w) = if omega == 0.0 {
        (0.0, 0.0)
    } else if omega == FRAC_PI_2 {
        (row.f_up, row.e_up)
    } else if omega == -FRAC_PI_2 {
        (row.f_dn, row.e_dn)
    } else {
        // chi_0 = (2 omega - 0)/2 = omega exactly, chi_l = 0
        let ends = Ends::new(0.5, 2.0 * omega, 0.0).ok()?;
        let sh = Shape::at(Family::NonInflectional, ends, 0.0, row.v).ok()?;
        (sh.u0, sh.e0)
    };
    (f_w.is_finite() && e_w.is_finite()).then_some(Sample {
        row: *row,
        omega,
        f_w,
        e_w,
    })
}

/// A grey line's family `(m, p)` and the side `sigma` of its hinge (`omega_0 = sigma pi/2`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Branch {
    pub(super) m: u32,
    pub(super) p: u8,
    pub(super) sigma: f64,
}

impl Branch {
    /// The branch of `m` hinged on the side `sigma`, with the paper's `p` (module docs,
    /// Labels): `sigma = +1` is `p = 1` for `m >= 1`, `p = 0` for `m = 0`.
    pub(super) fn new(m: u32, sigma: f64) -> Branch {
        Branch {
            m,
            p: u8::from(m > 0 && sigma > 0.0),
            sigma,
        }
    }

    pub(super) fn p(&self) -> u8 {
        self.p
    }

    pub(super) fn family(&self) -> Family {
        Family::Inflectional {
            m: self.m,
            p: self.p(),
        }
    }

    /// `(A_m(l), B_m(l))` of eqn `sistPOSnoflex` with `omega_0 = sigma pi/2` (the same
    /// formulas as `Shape`), `None` where `u_l = u_0` (no arc).
    pub(super) fn chord(&self, s: &Sample) -> Option<(f64, f64)> {
        let r = &s.row;
        let sign_m = if self.m.is_multiple_of(2) { 1.0 } else { -1.0 };
        let sign_p = if self.p() == 0 { 1.0 } else { -1.0 };
        let two_m = 2.0 * self.m as f64 * sign_p;
        let ul = two_m.mul_add(r.big_k, sign_m * s.f_w);
        let el = two_m.mul_add(r.big_e, sign_m * s.e_w);
        let (u0, e0) = if self.sigma > 0.0 {
            (r.f_up, r.e_up)
        } else {
            (r.f_dn, r.e_dn)
        };
        let len = ul - u0;
        if len == 0.0 || !len.is_finite() {
            return None;
        }
        let a = 2.0 * (el - e0) / len - 1.0;
        let b = 2.0 * r.eta * (sign_m * s.omega.cos() - FRAC_PI_2.cos()) / len;
        Some((a, b))
    }

    /// `f = |(A, B)| - d`: zero on the grey line. Where the arc degenerates (`m = 0`,
    /// both ends at the same hinge) its limit, a straight chord `|(A, B)| = 1`.
    pub(super) fn f(&self, s: &Sample, d: f64) -> f64 {
        match self.chord(s) {
            Some((a, b)) => a.hypot(b) - d,
            None => 1.0 - d,
        }
    }

    /// `(theta_A - beta, theta_S)` of the sample: `theta_0 - beta = 2 sigma asin(eta)`,
    /// `theta_l - beta = 2 asin(eta sin omega)`.
    pub(super) fn rotations(&self, s: &Sample) -> (f64, f64) {
        let c0 = self.sigma * s.row.eta.asin();
        let cl = free_end(s.row.eta, s.omega);
        (c0 + cl, cl - c0)
    }
}

/// `chi_l = (theta_l - beta)/2 = asin(eta sin omega)`, exactly `+-asin(eta)` at the edges.
pub(super) fn free_end(eta: f64, omega: f64) -> f64 {
    if omega.abs() == FRAC_PI_2 {
        omega.signum() * eta.asin()
    } else {
        (eta * omega.sin()).asin()
    }
}

/// The sampling grid: rows in `v`, columns in `omega`.
pub(super) struct SampleGrid {
    pub(super) vs: Vec<f64>,
    pub(super) ws: Vec<f64>,
    /// `samples[i * nw + j]` at `(vs[i], ws[j])`
    pub(super) samples: Vec<Option<Sample>>,
}

impl SampleGrid {
    pub(super) fn nw(&self) -> usize {
        self.ws.len()
    }
    pub(super) fn at(&self, i: usize, j: usize) -> Option<&Sample> {
        self.samples[i * self.nw() + j].as_ref()
    }
}

/// The rows: `n_v` from [`V_LOW`] to `min(bracket::v_top(d), V_DENSE)` spaced as
/// [`bracket::v_offsets`], and where `v_top(d)` is beyond [`V_DENSE`] `n_v / 2` more up to
/// `min(v_top(d), V_CAP)`, evenly spaced in `ln v` (the high-tension part of the lines,
/// where they turn slowly with `v`).
pub(super) fn rows_v(d: f64, n_v: usize) -> Vec<f64> {
    let top = bracket::v_top(d).min(V_CAP);
    let mut vs: Vec<f64> = bracket::v_offsets(top.min(V_DENSE) - V_LOW, n_v)
        .into_iter()
        .map(|o| V_LOW + o)
        .collect();
    if top > V_DENSE {
        let n = (n_v / 2).max(2);
        let ratio = (top / V_DENSE).ln() / n as f64;
        vs.extend((1..=n).map(|j| V_DENSE * (ratio * j as f64).exp()));
    }
    vs
}

pub(super) fn sample_grid(d: f64, opts: GreyLineOptions, threads: usize) -> SampleGrid {
    let vs = rows_v(d, opts.n_v);
    let nw = opts.n_omega;
    let ws: Vec<f64> = (0..nw)
        .map(|j| {
            if j == 0 {
                -FRAC_PI_2
            } else if j == nw - 1 {
                FRAC_PI_2
            } else if 2 * j + 1 == nw {
                0.0
            } else {
                -FRAC_PI_2 + PI * j as f64 / (nw - 1) as f64
            }
        })
        .collect();
    let rows: Vec<Vec<Option<Sample>>> = with_pool(threads, || {
        vs.par_iter()
            .map(|&v| match row(v) {
                Some(r) => ws.iter().map(|&w| sample(&r, w)).collect(),
                None => vec![None; nw],
            })
            .collect()
    });
    SampleGrid {
        samples: rows.into_iter().flatten().collect(),
        vs,
        ws,
    }
}

/// A point of a grey line in the reference frame: its parameters `(v, omega)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Param {
    pub(super) v: f64,
    pub(super) omega: f64,
}

/// `f` at an arbitrary `(v, omega)`.
pub(super) fn eval(br: Branch, d: f64, p: Param) -> Option<(Sample, f64)> {
    let s = sample(&row(p.v)?, p.omega)?;
    Some((s, br.f(&s, d)))
}

/// The grid of the default options at `d`, on one thread (for the unit tests).
#[cfg(test)]
pub(super) fn grid_of(d: f64) -> SampleGrid {
    sample_grid(d, GreyLineOptions::default(), 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pairings left out, `(m, p = 0)` hinged at `omega_0 = +pi/2` and `(m, 1)` at
    /// `-pi/2`, are the states of `(m - 1, 1)` and `(m - 1, 0)` on the same side: the same
    /// `f` at every sample (and the same shape), so tracing them would repeat lines.
    #[test]
    fn the_other_pairings_repeat_the_family_below() {
        let d = 0.6;
        let g = grid_of(d);
        for m in 1..=3 {
            for (p, sigma) in [(0u8, 1.0), (1, -1.0)] {
                let odd = Branch { m, p, sigma };
                let below = Branch::new(m - 1, sigma);
                let mut compared = 0;
                // (below v ~ 12: beyond, the hinge's F(pi/2 rounded) falls short of K by
                // 6e-17 cosh(v), and the two parametrisations by twice that)
                for s in g.samples.iter().flatten().filter(|s| s.row.v < 12.0) {
                    let (Some(a), Some(b)) = (odd.chord(s), below.chord(s)) else {
                        continue;
                    };
                    compared += 1;
                    let tol = 1e-11 * (1.0 + s.row.big_k);
                    assert!(
                        (a.0 - b.0).abs() < tol && (a.1 - b.1).abs() < tol,
                        "m={m} p={p}: {a:?} vs {b:?} at v={} omega={}",
                        s.row.v,
                        s.omega
                    );
                }
                assert!(compared > 1000);
            }
        }
    }
}
