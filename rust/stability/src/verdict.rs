//! The verdict on an equilibrium (paper Sect. 3.1): stable when `det A(zeta)` has no root
//! in `[0, 1]`, unstable when it has one in `(0, 1)`, critical when its only root is
//! `zeta = 1`; then the higher-order variations on the eigenfunction decide
//! (`delta^k V = (-1)^((k+1)/2) gamma^2 B int phi^k sin(theta - beta)` for odd `k`,
//! `(-1)^(k/2) gamma^2 B int phi^k cos(theta - beta)` for even `k`): a non-null odd
//! variation means unstable, the first non-null even one decides by its sign.
//!
//! Except for a full period (null curvature at both ends, `theta_0 = theta_l`: the red
//! spots of type 1 and the yellow spots of type 2 on `theta_S = 0`, Sect. 4.3), whose
//! critical mode slides the strip along its elastica: there `delta^3 V` vanishes exactly
//! and `delta^4 V` leaves out the second-order correction of the constraints, so the
//! energy reduced onto the constraint manifold decides ([`crate::reduced`],
//! `docs/yellow_spots.md`): supercritical (stable) at the red spots, subcritical
//! (unstable) at the yellow ones, for every `d`. The paper's rule on the noise of a null
//! `delta^3 V` judged the yellow ones stable up to `d = 0.3474` only.
//!
//! "Only at 1" is judged against the accuracy of the root: a root within [`NEAR_ONE`] of 1
//! is found again by a second scan on twice the steps, judged by its Richardson value
//! (Numerov's error is `~h^4`), and counts as at 1 within three estimated errors of that
//! (at least [`ZETA_ONE_TOL`]). Shapes under tension with
//! a loop between straight parts have a mode whose `zeta` is exponentially close to 1
//! (sliding the loop along the strip costs almost nothing): these come out critical, and
//! where that root is the only one at 1 the energy reduced along the loop's slide decides
//! ([`crate::slide`], [`Stability::loop_slide`]).

use crate::detscan::{
    count_at, count_error, det_value, integrate, scan_profile, DetScan, ScanOptions,
};
use crate::galerkin::{galerkin, Galerkin, GalerkinOptions};
use crate::graded::{judge_graded, stability_graded};
use crate::grid::is_graded_load;
use crate::profile::{Profile, StabilityError, MAX_STEPS};
use crate::reduced::sliding_quartic;
use crate::slide::{loop_slide, LoopSlide};
use snaprs_elastica::Shape;

/// A root of `det A` within this of `zeta = 1` is "at 1" (critical).
pub const ZETA_ONE_TOL: f64 = 1e-9;
/// Roots closer than this to `zeta = 1` have their discretisation error estimated.
pub const NEAR_ONE: f64 = 1e-3;

/// The root of `det A` nearest to `target`: among the roots found, and the Newton
/// estimate from `zeta = 1` (a root just above 1, outside the scan) when no root lies
/// next to 1.
fn nearest_one(scan: &DetScan, target: f64) -> Option<f64> {
    let (f1, d1) = scan.at_one;
    let above = (d1 != 0.0)
        .then(|| 1.0 - f1 / d1)
        .filter(|z| *z >= 1.0 && scan.roots.iter().all(|r| r.zeta < 1.0 - NEAR_ONE));
    scan.roots
        .iter()
        .map(|r| r.zeta)
        .chain(above)
        .filter(|z| z.is_finite())
        .min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
}

/// A higher variation below this (relative to `gamma^2 int |phi|^k`, with `max |phi| = 1`)
/// counts as null.
pub const VARIATION_TOL: f64 = 1e-8;

/// The three outcomes of the criterion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Verdict {
    Stable,
    Unstable,
    Critical,
}

/// Everything the judgement rests on.
#[derive(Debug, Clone, PartialEq)]
pub struct Stability {
    pub verdict: Verdict,
    /// roots of `det A` in `[0, 1]`, increasing (a double root once)
    pub zeta_roots: Vec<f64>,
    /// whether each root is double (a tangency)
    pub double: Vec<bool>,
    /// unstable modes: roots in `(0, 1)`, double ones twice
    pub n_unstable: usize,
    /// for a critical equilibrium: `delta^3 V .. delta^6 V` on the eigenfunction of
    /// `zeta = 1` (normalised to `max |phi| = 1`), and what they decide (`None`: all null)
    pub variations: Option<[f64; 4]>,
    /// for a critical full period: `c_4` of the energy reduced onto the constraint
    /// manifold along the sliding mode (`max |phi| = 1`, `B/l`), which then decides
    /// instead of the variations ([`crate::reduced`])
    pub reduced_quartic: Option<f64>,
    /// for a critical loop between straight tails (one root at 1, not a full period): the
    /// energy reduced along the loop's slide ([`crate::slide`]), which then decides
    pub loop_slide: Option<LoopSlide>,
    pub critical_stable: Option<bool>,
    /// the count of roots below 1 and the sign of `det A` disagree: a root next to 1 whose
    /// side is not resolved (the verdict is then critical, undecided)
    pub ambiguous: bool,
    /// distance from `zeta = 1` within which a root counts as at 1: `ZETA_ONE_TOL`, or
    /// three estimated discretisation errors of a root next to 1
    pub one_tol: f64,
    /// the scan's bookkeeping (the finer one where a root lies next to 1)
    pub scan: DetScan,
    /// the Galerkin cross-check, if asked for
    pub galerkin: Option<Galerkin>,
}

impl Stability {
    /// How the verdict was reached: `"eigenvalues"` (no root of `det A` at 1), or for a
    /// critical equilibrium `"reduced quartic"` (a full period, [`crate::reduced`]), `"loop
    /// slide"` ([`crate::slide`]), `"higher variations"` (the paper's rule), `"undecided"`.
    pub fn decided_by(&self) -> &'static str {
        if self.verdict != Verdict::Critical {
            "eigenvalues"
        } else if self.critical_stable.is_none() {
            "undecided"
        } else if self.reduced_quartic.is_some() {
            "reduced quartic"
        } else if self.loop_slide.is_some() {
            "loop slide"
        } else {
            "higher variations"
        }
    }

    /// Stable: no root in `[0, 1]`, or critical with the higher variations saying stable.
    pub fn is_stable(&self) -> bool {
        match self.verdict {
            Verdict::Stable => true,
            Verdict::Unstable => false,
            Verdict::Critical => self.critical_stable == Some(true),
        }
    }
}

/// Judges `shape` by the `det A` scan, and cross-checks by Galerkin if `cross` is given.
pub fn stability(
    shape: &Shape,
    opts: ScanOptions,
    cross: Option<GalerkinOptions>,
) -> Result<Stability, StabilityError> {
    let mut p = Profile::new(shape, opts.steps)?;
    if p.is_graded() {
        return stability_graded(shape, p, cross);
    }
    let mut scan = scan_profile(&p, opts);
    // a root next to zeta = 1 decides by its side of 1: there the scan is repeated on
    // twice the steps, the root's discretisation error estimated (Numerov, error ~h^4:
    // 16/15 of the change), and a root within three such errors of 1 counts as at 1
    let mut one_tol = ZETA_ONE_TOL;
    let mut extrapolated: Option<(f64, f64)> = None;
    if let Some(z1) = nearest_one(&scan, 1.0).filter(|z| (z - 1.0).abs() < NEAR_ONE) {
        let fine_p = Profile::new(shape, Some(2 * p.n))?;
        let fine = scan_profile(&fine_p, opts);
        // the same root on the finer grid: the one nearest to z1
        if let Some(z2) = nearest_one(&fine, z1) {
            // Numerov's error ~h^4: z2 is off by ~(z2 - z1)/15; Richardson's value and
            // three such errors
            let err = (z2 - z1).abs() / 15.0;
            one_tol = one_tol.max(3.0 * err);
            extrapolated = Some((z2, z2 + (z2 - z1) / 15.0));
        }
        p = fine_p;
        scan = fine;
    }
    let (f1, d1) = scan.at_one;
    let mut zeta_roots = Vec::new();
    let mut double = Vec::new();
    let mut n_unstable = 0;
    let mut at_one = false;
    // the root at 1 on this grid (the eigenfunction is taken there: a root exponentially
    // close to 1 has det A(1) far from 0 and A(1) no null vector)
    let mut zeta_one: Option<f64> = None;
    for r in &scan.roots {
        // the root the error was estimated for is judged by its extrapolated value
        let z = match extrapolated {
            Some((z2, zx)) if r.zeta == z2 => zx,
            _ => r.zeta,
        };
        if z >= 1.0 - one_tol {
            at_one = true;
            zeta_one.get_or_insert(r.zeta);
        } else if z > 0.0 {
            n_unstable += if r.double { 2 } else { 1 };
        }
        zeta_roots.push(r.zeta);
        double.push(r.double);
    }
    // a root just above 1 (outside the scan) within the tolerance
    if !at_one && d1 != 0.0 && (f1 / d1).abs() <= one_tol {
        at_one = true;
        zeta_one = Some(1.0 - f1 / d1);
        zeta_roots.push(1.0 - f1 / d1);
        double.push(false);
    }
    // the roots in [0, 1) against the sign change of det A between 0 and 1 (the
    // orthonormalised determinant keeps the sign): a disagreement means a root next to 1
    // whose side neither discretisation resolves (the count is second order, det A fourth)
    let below: usize = scan
        .roots
        .iter()
        .filter(|r| r.zeta < 1.0)
        .map(|r| if r.double { 2 } else { 1 })
        .sum();
    let parity = usize::from(scan.at_zero.signum() != scan.at_one.0.signum());
    let ambiguous = scan.at_one.0 != 0.0 && below % 2 != parity;
    let verdict = if ambiguous {
        Verdict::Critical
    } else if n_unstable > 0 {
        Verdict::Unstable
    } else if at_one {
        Verdict::Critical
    } else {
        Verdict::Stable
    };
    let mut slide = None;
    let (variations, reduced_quartic, critical_stable) = if verdict == Verdict::Critical
        && !ambiguous
    {
        let v = higher_variations(&p, zeta_one.unwrap_or(1.0)).unwrap_or([f64::NAN; 4]);
        match sliding_quartic(shape, Some(p.n))? {
            // a full period: the reduced energy decides
            Some(sq) => {
                let c4 = sq.quartic;
                let decided = (c4.abs() > VARIATION_TOL * p.gamma2.max(1.0)).then_some(c4 > 0.0);
                (Some(v), Some(c4), decided)
            }
            // one root at 1 and a loop between straight tails: its slide decides
            None => match loop_slide(shape).filter(|_| n_at_one(&scan, one_tol) == 1) {
                Some(ls) => {
                    slide = Some(ls);
                    (Some(v), None, Some(ls.is_stable()))
                }
                None => (Some(v), None, decide(&v, &p)),
            },
        }
    } else {
        (None, None, None)
    };
    let galerkin = cross.map(|g| galerkin(shape, g)).transpose()?;
    Ok(Stability {
        verdict,
        zeta_roots,
        double,
        n_unstable,
        variations,
        reduced_quartic,
        loop_slide: slide,
        critical_stable,
        ambiguous,
        one_tol,
        scan,
        galerkin,
    })
}

/// The roots of the scan within `one_tol` of 1 (or just above it, outside the scan).
fn n_at_one(scan: &DetScan, one_tol: f64) -> usize {
    let (f1, d1) = scan.at_one;
    let inside = scan
        .roots
        .iter()
        .filter(|r| r.zeta >= 1.0 - one_tol)
        .count();
    let above = usize::from(inside == 0 && d1 != 0.0 && (f1 / d1).abs() <= one_tol);
    inside + above
}

/// [`judge`] decides the side of an eigenvalue next to 1 by itself only when `det A` shows
/// it farther than this from 1 (a thousand times the tolerance of "at 1").
pub const CLEAR_OF_ONE: f64 = 1e-6;

/// Steps per unit of `gamma l` (and fewest steps) of the coarse profile on which [`judge`]
/// first counts: the count's error is then ~`(h gamma)^2 / 4 = 0.4 %`.
pub const COUNT_STEPS_PER_GAMMA: f64 = 8.0;
pub const COUNT_MIN_STEPS: usize = 64;

/// What a map needs of an equilibrium: whether it is stable ([`Stability::is_stable`]) and
/// whether that rests on the critical case (a root of `det A` at `zeta = 1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Judgement {
    pub stable: bool,
    pub critical: bool,
}

/// What the counting function just below and above `zeta = 1` (at `1 -+ delta`, `delta`
/// four times the count's discretisation error on `p`, at least [`NEAR_ONE`]) settles:
/// `Ok(stable)` where it is clear-cut, else the two counts (the one above is not evaluated
/// where the one below already decides).
fn by_counts(p: &Profile) -> Result<bool, (Option<usize>, Option<usize>)> {
    let delta = (4.0 * count_error(p)).max(NEAR_ONE);
    let below = count_at(p, 1.0 - delta);
    if below.is_some_and(|n| n >= 1) {
        return Ok(false);
    }
    let above = count_at(p, 1.0 + delta);
    if above == Some(0) {
        return Ok(true);
    }
    Err((below, above))
}

/// [`stability`]'s decision, from two evaluations of the counting function where it is
/// clear-cut (first on a coarse profile, [`COUNT_STEPS_PER_GAMMA`], then on the scan's): no eigenvalue below `1 + delta` is stable, one below `1 - delta` unstable,
/// with `delta` four times the count's discretisation error (at least [`NEAR_ONE`]); a
/// single eigenvalue in between by the parity of the roots of `det A` in `(0, 1)`, where
/// that is clear ([`CLEAR_OF_ONE`]); anything else by the full [`stability`].
/// The same verdict at a fraction of the cost (no `det A` integration, no root
/// isolation): what sweeps over many end conditions use.
pub fn judge(shape: &Shape, opts: ScanOptions) -> Result<Judgement, StabilityError> {
    let clear = |stable| Judgement {
        stable,
        critical: false,
    };
    // first on a coarse profile: most equilibria have no eigenvalue within a few percent
    // of 1, and the count needs no more
    if opts.steps.is_none() {
        let gl = shape.gamma_l();
        if gl.is_finite() && !is_graded_load(gl) {
            let n =
                ((gl * COUNT_STEPS_PER_GAMMA).ceil() as usize).clamp(COUNT_MIN_STEPS, MAX_STEPS);
            if let Ok(stable) = by_counts(&Profile::new(shape, Some(n))?) {
                return Ok(clear(stable));
            }
        }
    }
    let p = Profile::new(shape, opts.steps)?;
    if p.is_graded() {
        return judge_graded(shape, p);
    }
    let (below, above) = match by_counts(&p) {
        Ok(stable) => return Ok(clear(stable)),
        Err(counts) => counts,
    };
    if (below, above) == (Some(0), Some(1)) {
        // one eigenvalue next to 1 and none below it: its side is the parity of the roots
        // of det A (fourth order) between 0 and 1, taken where det A also shows it clear
        // of 1 (else the full scan judges it, critical cases included)
        let f0 = det_value(&p, 0.0);
        let f1 = det_value(&p, 1.0);
        if f0 != 0.0 && f1 != 0.0 {
            let below_one = f0.signum() != f1.signum();
            // the root below 1 - c (an odd count of sign changes up to there), or none
            // in [1, 1 + c]
            let c = if below_one {
                -CLEAR_OF_ONE
            } else {
                CLEAR_OF_ONE
            };
            let fc = det_value(&p, 1.0 + c);
            let clear_of_one = if below_one {
                fc != 0.0 && fc.signum() != f0.signum()
            } else {
                fc != 0.0 && fc.signum() == f1.signum()
            };
            if clear_of_one {
                return Ok(clear(!below_one));
            }
        }
    }
    let st = stability(shape, opts, None)?;
    Ok(Judgement {
        stable: st.is_stable(),
        critical: st.verdict == Verdict::Critical,
    })
}

/// `delta^3 .. delta^6` of eqn (k-th variation) on the eigenfunction of the root `zeta`
/// at 1: `phi = C_2 phi^(2) + C_3 phi^(3) + C_4 phi^(4)` with `C` the null vector of
/// `A(zeta)`. At the root itself, not at 1: a mode whose root is exponentially close to 1
/// (a loop sliding between straight parts under tension) has `d det A / d zeta` as large,
/// so that `A(1)` is regular and its "null vector" none of the modes.
///
/// The null vector is the largest cross product of two rows of `A(zeta)`, whether or not
/// `A(zeta)` is numerically singular: at the type 2 red spots (a critical sliding mode,
/// `rust/paths/tests/yellow.rs`) it is not (its scaled smallest singular value is ~0.7 of
/// the largest) and the variations are still those of the paper's rule. A loop sliding
/// between straight parts under tension has no such vector either; its load is above the
/// graded grid's threshold (`crate::grid`) except for short tails, where the variations
/// are reported but do not make it stable (`critical_stable` needs `delta^3 V` null).
/// `None` is not returned (kept for the graded verdict's counterpart,
/// `crate::graded::variations_by_count`).
fn higher_variations(p: &Profile, zeta: f64) -> Option<[f64; 4]> {
    let it = integrate(p, zeta, true);
    let a = it.a;
    // the null vector of a (numerically) singular 3 x 3 matrix: the largest cross product
    // of two of its rows
    let cross = |r: [f64; 3], s: [f64; 3]| {
        [
            r[1] * s[2] - r[2] * s[1],
            r[2] * s[0] - r[0] * s[2],
            r[0] * s[1] - r[1] * s[0],
        ]
    };
    let norm = |v: [f64; 3]| v.iter().map(|x| x * x).sum::<f64>();
    let cands = [cross(a[0], a[1]), cross(a[0], a[2]), cross(a[1], a[2])];
    let c = cands
        .into_iter()
        .max_by(|x, y| norm(*x).total_cmp(&norm(*y)))
        .unwrap_or([0.0; 3]);
    let Some(paths) = it.paths else {
        return Some([f64::NAN; 4]);
    };
    let phi: Vec<f64> = (0..=p.n)
        .map(|i| c[0] * paths[0][i] + c[1] * paths[1][i] + c[2] * paths[2][i])
        .collect();
    let top = phi.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if top == 0.0 {
        return Some([f64::NAN; 4]);
    }
    let phi: Vec<f64> = phi.iter().map(|x| x / top).collect();
    let mut out = [0.0; 4];
    for (slot, k) in (3u32..=6).enumerate() {
        let sign = if (k / 2) % 2 == 0 { 1.0 } else { -1.0 };
        let v = if k % 2 == 1 {
            // (-1)^((k+1)/2)
            let s = if k.div_ceil(2) % 2 == 0 { 1.0 } else { -1.0 };
            s * p.gamma2 * p.simpson(|i| phi[i].powi(k as i32) * p.sin_tb[i])
        } else {
            sign * p.gamma2 * p.simpson(|i| phi[i].powi(k as i32) * p.cos_tb[i])
        };
        out[slot] = v;
    }
    Some(out)
}

/// What the higher variations decide: the first non-null one, odd meaning unstable, even
/// by its sign.
pub(crate) fn decide(v: &[f64; 4], p: &Profile) -> Option<bool> {
    for (slot, k) in (3u32..=6).enumerate() {
        let scale = p.gamma2.max(1.0);
        if v[slot].abs() > VARIATION_TOL * scale {
            return Some(k % 2 == 0 && v[slot] > 0.0);
        }
    }
    None
}
