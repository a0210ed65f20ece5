//! One section of a snap surface (paper Sect. 4.2): at fixed `d`, the snap curve of
//! `p = 0` on the side `theta_A > 0` traced ([`snap_curves`], only that arc), then the
//! critical condition solved at the Lobatto nodes of [`super::param`]'s `z` (each node on
//! the straight line of constant `x` through the curve, from the traced states
//! interpolated in `z`, [`critical_point`]), the nodes doubled until the Chebyshev
//! interpolant of `g` is within the tolerance ([`super::chebyshev`]); the landing of each
//! critical state ([`landing`]).

use super::chebyshev::{coefficients, lobatto, tail_error};
use super::param::{from_plane, g_of, plane_point, value_error, x_of, z_of};
use super::types::{Section, SurfaceError, SurfaceOptions, SurfacePoint};
use crate::critical::critical_point;
use crate::critical_grey::grey_critical_point;
use crate::curves::{snap_curves, stable_inside, CurveOptions, CurvePoint, CurveType};
use crate::landing::{landing, LandingOptions};
use crate::path::Path;
use snaprs_elastica::bracket::v_min;
use snaprs_elastica::Ends;
use snaprs_parallel::rayon_prelude::*;
use std::f64::consts::PI;

/// A traced point in the section's coordinates.
#[derive(Clone, Copy)]
struct Traced {
    z: f64,
    value: f64,
    point: CurvePoint,
}

/// The traced arc (sorted by `z`), `X` and the exact end points at `z = 0` and `z = 1`.
fn trace(
    d: f64,
    kind: CurveType,
    opts: &SurfaceOptions,
) -> Result<(f64, Vec<Traced>), SurfaceError> {
    let copts = CurveOptions {
        spacing: opts.spacing,
        m_max: opts.m_max,
        threads: 1,
        type1: kind == CurveType::One,
        type2: kind == CurveType::Two,
        only_p: Some(0),
        only_side: Some(1.0),
        ..CurveOptions::default()
    };
    let c = snap_curves(d, copts)?;
    let curve = c
        .curves
        .iter()
        .find(|c| c.kind == kind && c.p == 0)
        .ok_or(SurfaceError::NoCurve)?;
    let red = c
        .red
        .iter()
        .find(|s| s.kind == kind && s.p == 0)
        .ok_or(SurfaceError::NoRedSpot)?;
    let (x_max, _) = from_plane(kind, red.point.theta_a, red.point.theta_s);
    if !(x_max.is_finite() && x_max > 0.0) {
        return Err(SurfaceError::NoRedSpot);
    }
    let mut pts: Vec<Traced> = curve
        .points
        .iter()
        .filter_map(|q| {
            let (x, value) = from_plane(kind, q.theta_a, q.theta_s);
            (x >= 0.0 && x <= x_max).then(|| Traced {
                z: z_of(kind, x, x_max),
                value,
                point: *q,
            })
        })
        .collect();
    pts.push(Traced {
        z: 1.0,
        value: from_plane(kind, red.point.theta_a, red.point.theta_s).1,
        point: red.point,
    });
    pts.sort_by(|a, b| a.z.total_cmp(&b.z));
    pts.dedup_by(|a, b| (a.z - b.z).abs() < 1e-12);
    if pts.len() < 3 || (kind == CurveType::One && pts[0].z > 0.0) {
        return Err(SurfaceError::NoCurve);
    }
    Ok((x_max, pts))
}

/// The critical state at `z` on the line of constant `x`, from the traced states next to
/// it; the traced end points at `z = 0` and `z = 1` are exact (the spots) and kept.
fn node(d: f64, kind: CurveType, z: f64, x_max: f64, tr: &[Traced]) -> Option<SurfacePoint> {
    let make = |q: CurvePoint| {
        let r = q.shape.residual();
        SurfacePoint {
            z,
            theta_a: q.theta_a,
            theta_s: q.theta_s,
            shape: q.shape,
            residual: r[0].abs().max(r[1].abs()),
            landing: None,
        }
    };
    if z == 0.0 && tr[0].z == 0.0 {
        return Some(make(tr[0].point));
    }
    if z == 1.0 {
        return Some(make(tr[tr.len() - 1].point));
    }
    let k = tr.partition_point(|t| t.z <= z).clamp(1, tr.len() - 1) - 1;
    let (a, b) = (&tr[k], &tr[k + 1]);
    let f = ((z - a.z) / (b.z - a.z)).clamp(0.0, 1.0);
    // next to the cusp (type 1) or the yellow spot (type 2) at z = 0 the value and v go as
    // z^2 (param.rs), beta as z
    let f2 = if a.z == 0.0 { f * f } else { f };
    let value_g = a.value + f2 * (b.value - a.value);
    let x = x_of(kind, z, x_max);
    // guesses: the states interpolated in z (in the family of the nearer one, which may
    // differ across a grey line), then each traced state as it is
    let (near, far) = if f < 0.5 { (a, b) } else { (b, a) };
    // (beta, v) interpolated, and (beta, v - v_min) (the offset from the window edge,
    // null at the red spot: there the end curvatures vanish, v = v_min), in the family of
    // the nearer state, or of the traced one where the other is a spot of another family
    let (sa, sb) = (&a.point.shape, &b.point.shape);
    let fam = if sa.family == sb.family || (b.z < 1.0 && a.z > 0.0) {
        near.point.shape
    } else if b.z == 1.0 {
        *sa
    } else {
        *sb
    };
    let beta = sa.beta + f * (sb.beta - sa.beta);
    let mut interp = fam;
    interp.beta = beta;
    interp.v = sa.v + f2 * (sb.v - sa.v);
    let mut edge = interp;
    let off = |s: &snaprs_elastica::Shape| (s.v - v_min(s.ends, s.beta)).max(0.0);
    let guess_pt = plane_point(kind, x, value_g);
    if let Ok(ends) = Ends::from_as(d, guess_pt[0], guess_pt[1]) {
        edge.v = v_min(ends, beta) + off(sa) + f2 * (off(sb) - off(sa));
    }
    let guesses = [interp, edge, near.point.shape, far.point.shape];
    let copts = CurveOptions::default();
    for w in [0.02, 0.06, 0.15] {
        // the candidates from every guess; where they differ, the marginally stable one
        // (as the trace checks its points: one of the states just inside, towards the
        // origin, is stable; next to the cusp the unstable asymmetric branches fold too)
        let mut cands: Vec<SurfacePoint> = Vec::new();
        for g in &guesses {
            let p0 = plane_point(kind, x, value_g - w);
            let p1 = plane_point(kind, x, value_g + w);
            let Ok(path) = Path::from_as(&[(d, p0[0], p0[1]), (d, p1[0], p1[1])]) else {
                continue;
            };
            // (type 2 next to a grey line, where that Newton fails: solved across the window
            // edge; type 1 is left as its dataset was made)
            let Some((tau, shape)) = critical_point(&path, g, 0.5).or_else(|| {
                (kind == CurveType::Two)
                    .then(|| grey_critical_point(&path, g, 0.5))
                    .flatten()
            }) else {
                continue;
            };
            let e = path.at(tau);
            let (_, value) = from_plane(kind, e.theta_a(), e.theta_s());
            // on its line, next to the guess, and on the right side of the ends
            let ok_value = match kind {
                CurveType::One => value >= 0.0,
                CurveType::Two => (PI..2.0 * PI).contains(&value),
            };
            // (the fallback of critical_point that holds beta solves the symmetric
            // bifurcation, on the lines theta_A = 0 or pi only: off them a state with the
            // guess's beta unchanged is that branch, not the fold)
            let held = shape.beta == g.beta;
            if (value - value_g).abs() < w && ok_value && !held {
                let mut q = make(CurvePoint {
                    theta_a: e.theta_a(),
                    theta_s: e.theta_s(),
                    shape,
                });
                // exactly on the line of constant x
                match kind {
                    CurveType::One => q.theta_a = x,
                    CurveType::Two => q.theta_s = -x,
                }
                if !cands
                    .iter()
                    .any(|c| (from_plane(kind, c.theta_a, c.theta_s).1 - value).abs() < 1e-9)
                {
                    cands.push(q);
                }
            }
        }
        match cands.len() {
            0 => continue,
            1 => return cands.pop(),
            _ => {
                let stable: Vec<&SurfacePoint> = cands
                    .iter()
                    .filter(|c| {
                        let cp = CurvePoint {
                            theta_a: c.theta_a,
                            theta_s: c.theta_s,
                            shape: c.shape,
                        };
                        let r = cp.theta_a.hypot(cp.theta_s).max(1e-300);
                        stable_inside(d, &cp, [-cp.theta_a / r, -cp.theta_s / r], &copts)
                    })
                    .collect();
                if let [one] = stable[..] {
                    return Some(*one);
                }
                // none or several judged: the one nearest the guess
                return cands.into_iter().min_by(|p, q| {
                    let vp = from_plane(kind, p.theta_a, p.theta_s).1;
                    let vq = from_plane(kind, q.theta_a, q.theta_s).1;
                    (vp - value_g).abs().total_cmp(&(vq - value_g).abs())
                });
            }
        }
    }
    None
}

/// The section of the surface of `kind` at `d` (see the module docs).
pub fn section(d: f64, kind: CurveType, opts: &SurfaceOptions) -> Result<Section, SurfaceError> {
    if !(d > 0.0 && d < 1.0) {
        return Err(SurfaceError::Distance(d));
    }
    let (x_max, mut known) = trace(d, kind, opts)?;
    let mut n = opts.nodes_min.max(2);
    let zs = lobatto(n);
    // the first nodes one after the other from the red spot (z = 1) to the cusp, each
    // from the traced and the solved states next to it: next to the cusp two folds meet
    // (the snap's and another), and the nearer guess keeps the solve on the snap's
    let mut points: Vec<Option<SurfacePoint>> = Vec::with_capacity(n + 1);
    for &z in &zs {
        let q = node(d, kind, z, x_max, &known);
        if let Some(q) = q {
            add_known(&mut known, kind, &q);
        }
        points.push(q);
    }
    if let Some(j) = points.iter().position(|p| p.is_none()) {
        return Err(SurfaceError::Node { z: zs[j] });
    }
    if !monotonic(kind, &points) {
        return Err(SurfaceError::Node { z: f64::NAN });
    }
    loop {
        let pts: Vec<SurfacePoint> = points.iter().flatten().copied().collect();
        let g: Vec<f64> = pts
            .iter()
            .map(|p| g_of(kind, from_plane(kind, p.theta_a, p.theta_s).1))
            .collect();
        let c = coefficients(&g);
        let g_max = g.iter().fold(0.0f64, |m, v| m.max(*v));
        let g_error = tail_error(&c, G_FLOOR);
        let error = value_error(g_max, g_error);
        // the nodes of 2n (the old ones at the even places), each between two solved
        // ones; where one of them cannot be solved (next to the red spot, where the
        // critical state's end curvatures vanish and its parametrisation is singular), or
        // the values stop being monotonic, the section keeps n nodes, and its error
        let z2 = lobatto(2 * n);
        let fresh: Vec<Option<SurfacePoint>> = if error <= 0.25 * opts.tol || 2 * n > opts.nodes_max
        {
            Vec::new()
        } else {
            (0..n)
                .into_par_iter()
                .map(|i| node(d, kind, z2[2 * i + 1], x_max, &known))
                .collect()
        };
        let mut merged = Vec::with_capacity(2 * n + 1);
        if !fresh.is_empty() {
            for i in 0..n {
                merged.push(points[i]);
                merged.push(fresh[i]);
            }
            merged.push(points[n]);
        }
        if fresh.is_empty() || fresh.iter().any(|p| p.is_none()) || !monotonic(kind, &merged) {
            let mut pts = pts;
            if opts.landing {
                pts.par_iter_mut().for_each(|p| {
                    // (a landing that releases no energy is the critical state itself:
                    // at the red spot, a pitchfork, and next to the cusp the descent may
                    // stay there; no landing)
                    p.landing = landing(&p.shape, LandingOptions::default())
                        .ok()
                        .filter(|l| l.energy_release > MIN_RELEASE)
                        .map(|l| l.shape);
                });
            }
            return Ok(Section {
                d,
                kind,
                x_max,
                points: pts,
                coefficients: c,
                g_error,
                error,
            });
        }
        for q in fresh.iter().flatten() {
            add_known(&mut known, kind, q);
        }
        points = merged;
        n *= 2;
    }
}

/// The least energy a landing releases (`B/l`): below, the descent stayed at the
/// critical state.
pub const MIN_RELEASE: f64 = 1e-9;

/// A solved node added to the states the next ones start from (kept sorted in `z`).
fn add_known(known: &mut Vec<Traced>, kind: CurveType, q: &SurfacePoint) {
    let value = from_plane(kind, q.theta_a, q.theta_s).1;
    let k = known.partition_point(|t| t.z < q.z);
    if known.get(k).is_some_and(|t| t.z == q.z) {
        return;
    }
    known.insert(
        k,
        Traced {
            z: q.z,
            value,
            point: CurvePoint {
                theta_a: q.theta_a,
                theta_s: q.theta_s,
                shape: q.shape,
            },
        },
    );
}

/// Whether the values of the nodes (Lobatto order, `z` from 1 down to 0) increase along
/// them: along a section `|theta_S|` (type 1) and `theta_A` (type 2) decrease with `z`,
/// so a node that breaks the order converged to another critical state.
fn monotonic(kind: CurveType, pts: &[Option<SurfacePoint>]) -> bool {
    let v: Vec<f64> = pts
        .iter()
        .flatten()
        .map(|p| from_plane(kind, p.theta_a, p.theta_s).1)
        .collect();
    v.windows(2).all(|w| w[1] >= w[0])
}

/// The accuracy of the node values in `g` (the critical solve's, `~1e-12` in the end
/// conditions, but up to `~6e-11` in `g` as observed on held-back nodes: next to the cusp
/// the line of constant `theta_A` is nearly tangent to the curve).
pub const G_FLOOR: f64 = 1e-10;

/// The sections at each of `ds` (a tile of the surface), in parallel on `threads`; each
/// depends on its `d` only.
pub fn sections(
    ds: &[f64],
    kind: CurveType,
    opts: &SurfaceOptions,
    threads: usize,
) -> Vec<Result<Section, SurfaceError>> {
    snaprs_parallel::with_pool(snaprs_parallel::resolve_threads(Some(threads)), || {
        ds.par_iter().map(|&d| section(d, kind, opts)).collect()
    })
}
