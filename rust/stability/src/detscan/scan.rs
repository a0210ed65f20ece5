//! The scan of `zeta` over `[0, 1]` for the roots of `det A(zeta)` (eqn `solveeq2`): the
//! samples, the counting function halving the sample range where it changes, and `det A`
//! at the ends of the intervals that hold roots (refined in `refine`).

use super::refine::{det_interval, isolate, Evaluator, Root};
use crate::counting::count_below;
use crate::profile::{Profile, StabilityError};
use snaprs_elastica::Shape;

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
///
/// On a graded profile ([`crate::grid`]) the roots come from the counting function alone
/// (`det A` is integrated on the uniform grid only; its values are NaN).
pub fn scan_profile(p: &Profile, opts: ScanOptions) -> DetScan {
    if p.is_graded() {
        return crate::graded::scan_graded(p);
    }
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
    // det A(0) alone (its value is the same bit for bit; the derivative is integrated
    // only where an interval from 0 needs it)
    let at_zero = ev.value(zs[0]);
    let at_one = det(m, &mut ev);
    let mut roots: Vec<Root> = Vec::new();
    // sample ranges [i, j] still to examine
    let mut stack = vec![(0usize, m)];
    while let Some((i, j)) = stack.pop() {
        match (count(i), count(j)) {
            (Some(ci), Some(cj)) if cj <= ci => {} // no root in [zs[i], zs[j])
            (Some(ci), Some(cj)) if j == i + 1 => {
                let fa = if i == 0 { at_zero } else { det(i, &mut ev).0 };
                let fb = det(j, &mut ev).0;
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
    let scale = vals
        .iter()
        .flatten()
        .map(|v| v.0.abs())
        .fold(at_zero.abs(), f64::max);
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

/// [`scan_profile`] of an equilibrium.
pub fn scan(shape: &Shape, opts: ScanOptions) -> Result<DetScan, StabilityError> {
    let p = Profile::new(shape, opts.steps)?;
    Ok(scan_profile(&p, opts))
}
