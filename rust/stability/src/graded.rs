//! The verdict of Sect. 3.1 (eqn `solveeq2`) on the graded grid of an equilibrium under
//! high load ([`crate::grid`], `gamma l >` [`GRADED_ABOVE`](crate::grid::GRADED_ABOVE)).
//!
//! The roots of `det A(zeta)` in `[0, 1]` are the eigenvalues of eqn `SLproblem` there, and
//! the counting function ([`count_below`]: the inertia of the constrained form by linear
//! elements, `O(N)`, no exponential growth under tension) locates each by bisection. Its
//! error is second order and element-local, so each eigenvalue is found on the grid and
//! on the grid with every element halved, and halved again, and extrapolated twice
//! (Richardson: `x_12 = z_2 + (z_2 - z_1) / 3`, `x_23` alike, `z = x_23 + (x_23 - x_12) / 15`);
//! `|x_23 - x_12| / 15` estimates the error (a root this puts next to 1 but not at it,
//! or within `1e-6` of it, is found on a fourth grid, halved once more, and extrapolated from the last three), and a
//! root within three such errors of 1 (at least
//! [`ZETA_ONE_TOL`]) is at 1, as the uniform grid's verdict judges a root next to 1
//! ([`crate::verdict`]). A critical equilibrium (a loop
//! between straight parts: sliding it costs `~exp(-gamma dist)`, its `zeta` is 1 to all
//! digits) is decided by the energy reduced along the loop's slide ([`crate::slide`]);
//! the higher variations on the eigenfunction (the null vector of the discrete form at
//! its eigenvalue, inverse iteration on the bordered system, each variation extrapolated
//! from the two finer grids like the eigenvalue) are reported, and decide nothing.

use crate::count_below;
use crate::counting::graded_form;
use crate::detscan::{count_error, DetScan, Root};
use crate::galerkin::{galerkin, GalerkinOptions};
use crate::grid::halved;
use crate::kkt::Kkt;
use crate::profile::{Profile, StabilityError};
use crate::reduced::is_full_period;
use crate::slide::loop_slide;
use crate::verdict::{decide, Judgement, Stability, Verdict, NEAR_ONE, ZETA_ONE_TOL};
use snaprs_elastica::Shape;

/// A root this close to 1 (and not within [`ZETA_ONE_TOL`]) is found on a fourth grid.
const REFINE_NEAR_ONE: f64 = 1e-6;

/// Relative width to which an eigenvalue is bisected: a hundredth of [`ZETA_ONE_TOL`] (the
/// extrapolation weights sum to less than 2 in absolute value).
const BISECT_TOL: f64 = 1e-11;

/// The band `1 -+ delta` the counts decide outside of (as [`crate::verdict::judge`]).
fn band(p: &Profile) -> f64 {
    (4.0 * count_error(p)).max(NEAR_ONE)
}

/// The count at `zeta`, or next to it where the discrete form is singular there.
fn count(p: &Profile, zeta: f64, evals: &mut usize) -> Option<usize> {
    *evals += 1;
    count_below(p, zeta)
        .or_else(|| count_below(p, zeta * (1.0 - 1e-10)))
        .or_else(|| count_below(p, zeta * (1.0 + 1e-10)))
}

/// The eigenvalues of the discrete problem in `(0, top)`, increasing, each bisected on the
/// count to [`BISECT_TOL`].
pub fn eigenvalues_below(p: &Profile, top: f64, evals: &mut usize) -> Option<Vec<f64>> {
    let total = count(p, top, evals)?;
    let mut out = Vec::with_capacity(total);
    // none below the band next to 1 (the common case under tension): bisect from there
    let low = 1.0 - band(p);
    let mut lo = if total > 0 && low < top && count(p, low, evals) == Some(0) {
        low
    } else {
        0.0
    };
    for k in 1..=total {
        // the smallest zeta with N(zeta) >= k, above the previous one
        let (mut a, mut b) = (lo, top);
        while b - a > BISECT_TOL * b {
            let mid = 0.5 * (a + b);
            if count(p, mid, evals)? >= k {
                b = mid;
            } else {
                a = mid;
            }
        }
        let z = 0.5 * (a + b);
        out.push(z);
        lo = a;
    }
    Some(out)
}

/// The eigenfunction of the discrete problem at its eigenvalue `z` (inverse iteration on
/// the bordered system at `z`), at every node (null at the ends), normalised to
/// `sum m_i phi_i^2 = 1` and signed so that its largest value is positive.
pub fn eigenfunction(p: &Profile, z: f64) -> Option<Vec<f64>> {
    let s = p.s.as_ref()?;
    let (diag, off, g) = graded_form(p, s, z);
    let kkt = Kkt::new(diag, off, g);
    let m = p.trapezoid_weights();
    let mut x: Vec<f64> = (1..p.n)
        .map(|i| (std::f64::consts::PI * s[i]).sin() + 0.3 * (3.7 * s[i]).cos())
        .collect();
    for _ in 0..4 {
        let r: Vec<f64> = x.iter().zip(&m[1..]).map(|(x, m)| x * m).collect();
        let sol = kkt.solve(0.0, &r, [0.0; 2])?;
        let norm = sol
            .x
            .iter()
            .zip(&m[1..])
            .map(|(x, m)| m * x * x)
            .sum::<f64>()
            .sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        x = sol.x.iter().map(|v| v / norm).collect();
    }
    let top = x
        .iter()
        .copied()
        .fold(0.0f64, |a, v| if v.abs() > a.abs() { v } else { a });
    let sign = if top < 0.0 { -1.0 } else { 1.0 };
    let mut phi = Vec::with_capacity(p.n + 1);
    phi.push(0.0);
    phi.extend(x.iter().map(|v| sign * v));
    phi.push(0.0);
    Some(phi)
}

/// `delta^3 V .. delta^6 V` (signs as in [`crate::verdict`]) on the eigenfunction `phi` of
/// unit `L^2` norm, by the trapezoid rule, and `max |phi|`.
fn variations_l2(p: &Profile, phi: &[f64]) -> ([f64; 4], f64) {
    let m = p.trapezoid_weights();
    let mut out = [0.0; 4];
    for (slot, k) in (3u32..=6).enumerate() {
        let trig = if k % 2 == 1 { &p.sin_tb } else { &p.cos_tb };
        let sum: f64 = (0..=p.n)
            .map(|i| m[i] * phi[i].powi(k as i32) * trig[i])
            .sum();
        // (-1)^((k+1)/2) for odd k, (-1)^(k/2) for even k
        let e = if k % 2 == 1 { k.div_ceil(2) } else { k / 2 };
        let sign = if e % 2 == 0 { 1.0 } else { -1.0 };
        out[slot] = sign * p.gamma2 * sum;
    }
    let top = phi.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    (out, top)
}

/// `delta^3 V .. delta^6 V` on the eigenfunctions of the eigenvalue `z_1` of `p_1` and
/// `z_2` of `p_2` (the same, on the grid and on the grid halved), extrapolated, and
/// normalised to `max |phi| = 1`.
fn variations_pair((p1, z1): (&Profile, f64), (p2, z2): (&Profile, f64)) -> Option<[f64; 4]> {
    let phi1 = eigenfunction(p1, z1)?;
    let phi2 = eigenfunction(p2, z2)?;
    let (v1, _) = variations_l2(p1, &phi1);
    let (v2, top2) = variations_l2(p2, &phi2);
    Some(std::array::from_fn(|j| {
        (v2[j] + (v2[j] - v1[j]) / 3.0) / top2.powi(j as i32 + 3)
    }))
}

/// The higher variations of [`crate::verdict`] on the eigenfunction of the eigenvalue
/// nearest 1, from the counting form on `n` uniform steps and on `2 n` (extrapolated): for
/// a root of `det A` whose eigenfunction the shooting does not resolve (a root
/// exponentially close to 1, where `A(zeta)` is numerically regular at every `zeta`).
#[allow(dead_code)]
pub(crate) fn variations_by_count(shape: &Shape, n: usize) -> Option<[f64; 4]> {
    let nodes = |n: usize| -> Vec<f64> {
        (0..=n)
            .map(|i| if i == n { 1.0 } else { i as f64 / n as f64 })
            .collect()
    };
    let p1 = Profile::at_nodes(shape, nodes(n)).ok()?;
    let p2 = Profile::at_nodes(shape, nodes(2 * n)).ok()?;
    let top = 1.0 + band(&p1);
    let mut evals = 0;
    let nearest = |p: &Profile, evals: &mut usize| -> Option<f64> {
        eigenvalues_below(p, top, evals)?
            .into_iter()
            .min_by(|x, y| (x - 1.0).abs().total_cmp(&(y - 1.0).abs()))
    };
    let z1 = nearest(&p1, &mut evals)?;
    let z2 = nearest(&p2, &mut evals)?;
    variations_pair((&p1, z1), (&p2, z2))
}

/// The equilibrium judged on the graded profile `p`.
pub fn stability_graded(
    shape: &Shape,
    p: Profile,
    cross: Option<GalerkinOptions>,
) -> Result<Stability, StabilityError> {
    let unresolved = StabilityError::Unresolved {
        gamma_l: shape.gamma_l(),
    };
    let nodes = p.s.as_ref().ok_or(unresolved)?;
    let fine = Profile::at_nodes(shape, halved(nodes))?;
    let finer = Profile::at_nodes(shape, halved(fine.s.as_ref().ok_or(unresolved)?))?;
    let top = 1.0 + band(&p);
    let mut evals = 0;
    let z1 = eigenvalues_below(&p, top, &mut evals).ok_or(unresolved)?;
    let z2 = eigenvalues_below(&fine, top, &mut evals).ok_or(unresolved)?;
    let z3 = eigenvalues_below(&finer, top, &mut evals).ok_or(unresolved)?;
    let mut zeta_roots = Vec::new();
    let mut n_unstable = 0;
    let mut at_one: Option<(f64, f64)> = None; // (z2, z3) of the root at 1
    let mut one_tol = ZETA_ONE_TOL;
    let mut nearest = f64::INFINITY;
    // a fourth grid, for a root that the first three put next to 1 but not at it
    let mut z4: Option<Vec<f64>> = None;
    for (k, ((&a, &b), &c)) in z1.iter().zip(&z2).zip(&z3).enumerate() {
        // Richardson twice: the second-order term from each pair, then the fourth-order
        // one from their difference, which estimates the error of x_23
        let (x12, x23) = (b + (b - a) / 3.0, c + (c - b) / 3.0);
        let mut zx = x23 + (x23 - x12) / 15.0;
        let mut tol = ZETA_ONE_TOL.max(3.0 * (x23 - x12).abs() / 15.0);
        let off = (zx - 1.0).abs();
        if off > ZETA_ONE_TOL && (off <= tol || off <= REFINE_NEAR_ONE) {
            if z4.is_none() {
                let finest = Profile::at_nodes(shape, halved(finer.s.as_ref().ok_or(unresolved)?))?;
                z4 = Some(eigenvalues_below(&finest, top, &mut evals).ok_or(unresolved)?);
            }
            if let Some(&d) = z4.as_ref().and_then(|z| z.get(k)) {
                let x34 = d + (d - c) / 3.0;
                zx = x34 + (x34 - x23) / 15.0;
                tol = ZETA_ONE_TOL.max(3.0 * (x34 - x23).abs() / 15.0);
            }
        }
        if (zx - 1.0).abs() < nearest {
            nearest = (zx - 1.0).abs();
            one_tol = tol;
        }
        if zx < 1.0 - tol {
            n_unstable += 1;
            zeta_roots.push(zx);
        } else if zx <= 1.0 + tol {
            zeta_roots.push(zx);
            if at_one.is_none() {
                at_one = Some((b, c));
            }
        }
    }
    let verdict = if n_unstable > 0 {
        Verdict::Unstable
    } else if at_one.is_some() {
        Verdict::Critical
    } else {
        Verdict::Stable
    };
    let at_one_count = zeta_roots.len() - n_unstable;
    let mut slide = None;
    let (variations, critical_stable) = match at_one {
        // several modes at 1 (loops sliding independently): the variations along one of
        // them do not decide; not judged stable (a stopgap, see the module's notes)
        Some(_) if verdict == Verdict::Critical && at_one_count > 1 => (None, Some(false)),
        Some((a, b)) if verdict == Verdict::Critical => {
            if is_full_period(shape) {
                // the reduced energy along the sliding mode is integrated on the uniform
                // grid only
                return Err(unresolved);
            }
            // on the two finer grids: the variations' nullity is judged to 1e-8
            let v = variations_pair((&fine, a), (&finer, b)).ok_or(unresolved)?;
            // a loop between straight tails: the energy reduced along its slide decides
            // (`crate::slide`). Otherwise reported, not deciding: along a loop sliding
            // between straight parts the paper's delta^4 V leaves out the second-order
            // correction of the constraints, so without the slide's energy the state is
            // left undecided (not stable, as the paper counts it, Sect. 4)
            let _ = decide(&v, &finer);
            slide = loop_slide(shape);
            (Some(v), slide.map(|ls| ls.is_stable()))
        }
        _ => (None, None),
    };
    let galerkin = cross.map(|g| galerkin(shape, g)).transpose()?;
    let double = vec![false; zeta_roots.len()];
    let roots = zeta_roots
        .iter()
        .map(|&zeta| Root {
            zeta,
            double: false,
        })
        .collect();
    Ok(Stability {
        verdict,
        zeta_roots,
        double,
        n_unstable,
        variations,
        reduced_quartic: None,
        loop_slide: slide,
        critical_stable,
        ambiguous: false,
        one_tol,
        scan: parity_scan(roots, count(&finer, 1.0, &mut evals), evals, finer.n),
        galerkin,
    })
}

/// [`crate::judge`] on the graded profile `p`: the counts just below and above 1 where
/// they are clear-cut, else [`stability_graded`].
pub fn judge_graded(shape: &Shape, p: Profile) -> Result<Judgement, StabilityError> {
    let delta = band(&p);
    let mut evals = 0;
    let below = count(&p, 1.0 - delta, &mut evals);
    if below.is_some_and(|n| n >= 1) {
        return Ok(Judgement {
            stable: false,
            critical: false,
        });
    }
    if below == Some(0) && count(&p, 1.0 + delta, &mut evals) == Some(0) {
        return Ok(Judgement {
            stable: true,
            critical: false,
        });
    }
    let st = stability_graded(shape, p, None)?;
    Ok(Judgement {
        stable: st.is_stable(),
        critical: st.verdict == Verdict::Critical,
    })
}

/// The scan's record on a graded grid, where `det A` is not integrated: `at_zero = 1` and
/// `at_one = ((-1)^N(1), 0)`, the sign of the discrete characteristic function (which
/// changes at every eigenvalue, as `det A` does at a simple root), `scale = 1`.
fn parity_scan(
    roots: Vec<Root>,
    n_one: Option<usize>,
    evaluations: usize,
    steps: usize,
) -> DetScan {
    let sign = match n_one {
        Some(n) if n % 2 == 1 => -1.0,
        Some(_) => 1.0,
        None => 0.0,
    };
    DetScan {
        roots,
        at_one: (sign, 0.0),
        at_zero: 1.0,
        scale: 1.0,
        evaluations,
        steps,
    }
}

/// The roots in `[0, 1]` of the graded profile `p` alone (no extrapolation): what
/// [`crate::detscan::scan_profile`] reports on a graded grid ([`parity_scan`]).
pub(crate) fn scan_graded(p: &Profile) -> DetScan {
    let mut evals = 0;
    let roots = eigenvalues_below(p, 1.0, &mut evals)
        .unwrap_or_default()
        .into_iter()
        .map(|zeta| Root {
            zeta,
            double: false,
        })
        .collect();
    let n_one = count(p, 1.0, &mut evals);
    parity_scan(roots, n_one, evals, p.n)
}
