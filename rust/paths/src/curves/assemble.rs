//! The traced arcs assembled into the snap curves and their spots (paper Sect. 4.1, 4.3;
//! step 3 of the algorithm in the [module docs](super)): the two halves of type 1 joined at
//! the cusp, the two arcs of type 2 joined at their corner, the red and yellow spots taken
//! from the stops.

use super::polyline::{segments_cross, to_polyline};
use super::resample::resample_keeping_cusp;
use super::spots::{null_moments, Stop};
use super::trace::Arc;
use super::types::{CurveError, CurveOptions, CurvePoint, CurveType, SnapCurve, SnapCurves, Spot};
use super::yellow::yellow_exists;

/// The type 2 curve from its arc through `theta_S = 0` (`a`) and its arc through
/// `|theta_A| = pi` (`b`): one fold if a seed of one lies on the other ([`merged`]), `b`
/// alone where `a` is a single point (stuck at its seed); else two folds meeting at a corner, each cut where it crosses the other
/// (beyond the corner a fold is no longer where the followed state snaps), keeping the
/// part through its own seed (a snap found by following its ray), and joined there.
fn join_at_corner(a: &Arc, b: &Arc) -> Vec<CurvePoint> {
    if a.points.len() < 2 {
        return b.points.clone();
    }
    let (sa, sb) = (&a.points[a.seed], &b.points[b.seed]);
    if to_polyline(&a.points, sb.theta_a, sb.theta_s) < ON_ARC
        || to_polyline(&b.points, sa.theta_a, sa.theta_s) < ON_ARC
    {
        return merged(a, b);
    }
    let xy = |q: &CurvePoint| [q.theta_a, q.theta_s];
    // the crossing nearest to the seeds
    let mut best: Option<(usize, usize, f64)> = None;
    for ka in 0..a.points.len().saturating_sub(1) {
        for kb in 0..b.points.len().saturating_sub(1) {
            if let Some(t) = segments_cross(
                xy(&a.points[ka]),
                xy(&a.points[ka + 1]),
                xy(&b.points[kb]),
                xy(&b.points[kb + 1]),
            ) {
                let cost = ka.abs_diff(a.seed) + kb.abs_diff(b.seed);
                if best.is_none_or(|(ba, bb, _)| cost < ba.abs_diff(a.seed) + bb.abs_diff(b.seed)) {
                    best = Some((ka, kb, t));
                }
            }
        }
    }
    // a's part through its seed up to the corner, then b's from the corner through its
    // seed: oriented so that the corner joins them
    let (mut pa, mut pb): (Vec<CurvePoint>, Vec<CurvePoint>) = match best {
        Some((ka, kb, t)) => {
            let (p0, p1) = (&a.points[ka], &a.points[ka + 1]);
            let corner = CurvePoint {
                theta_a: p0.theta_a + t * (p1.theta_a - p0.theta_a),
                theta_s: p0.theta_s + t * (p1.theta_s - p0.theta_s),
                shape: if t < 0.5 { p0.shape } else { p1.shape },
            };
            let mut pa: Vec<CurvePoint> = if ka >= a.seed {
                a.points[..=ka].to_vec()
            } else {
                a.points[ka + 1..].iter().rev().copied().collect()
            };
            pa.push(corner);
            let pb: Vec<CurvePoint> = if kb >= b.seed {
                b.points[..=kb].iter().rev().copied().collect()
            } else {
                b.points[kb + 1..].to_vec()
            };
            (pa, pb)
        }
        None => (a.points.clone(), b.points.clone()),
    };
    // orient: a's end next to b's start
    let dist =
        |p: &CurvePoint, q: &CurvePoint| (p.theta_a - q.theta_a).hypot(p.theta_s - q.theta_s);
    if best.is_none() {
        let (a0, a1) = (pa[0], pa[pa.len() - 1]);
        let (b0, b1) = (pb[0], pb[pb.len() - 1]);
        let options = [
            (dist(&a1, &b0), false, false),
            (dist(&a1, &b1), false, true),
            (dist(&a0, &b0), true, false),
            (dist(&a0, &b1), true, true),
        ];
        let (_, ra, rb) = options
            .into_iter()
            .min_by(|x, y| x.0.total_cmp(&y.0))
            .expect("four options");
        if ra {
            pa.reverse();
        }
        if rb {
            pb.reverse();
        }
    }
    pa.extend(pb);
    pa
}

/// Two arcs of the same fold (a seed of one on the other), e.g. one lost next to the red
/// spot that the other reaches: along a type 2 curve `|theta_S|` grows from the axis to the
/// red spot, so `a` is kept and extended by the points of `b` beyond either of its ends in
/// `|theta_S|`.
fn merged(a: &Arc, b: &Arc) -> Vec<CurvePoint> {
    let rising = |pts: &[CurvePoint]| {
        let mut v = pts.to_vec();
        if v[0].theta_s.abs() > v[v.len() - 1].theta_s.abs() {
            v.reverse();
        }
        v
    };
    let (pa, pb) = (rising(&a.points), rising(&b.points));
    let (lo, hi) = (pa[0].theta_s.abs(), pa[pa.len() - 1].theta_s.abs());
    let mut out: Vec<CurvePoint> = pb
        .iter()
        .filter(|q| q.theta_s.abs() < lo)
        .copied()
        .collect();
    out.extend(pa);
    out.extend(pb.iter().filter(|q| q.theta_s.abs() > hi).copied());
    out
}

/// Distance from an arc within which a seed lies on it (radians).
const ON_ARC: f64 = 2e-3;

/// The snap curves and their spots from the traced arcs, each curve resampled where
/// [`CurveOptions::points`] asks.
pub(super) fn assemble(
    d: f64,
    arcs: Vec<Arc>,
    opts: &CurveOptions,
) -> Result<SnapCurves, CurveError> {
    let (red, yellow) = spots_of(&arcs);
    let mut raw: Vec<(CurveType, u8, Vec<CurvePoint>)> = Vec::new();
    // type 1: the two halves of each p joined at the cusp, ordered by theta_A
    for p in [0u8, 1] {
        let halves: Vec<&Arc> = arcs
            .iter()
            .filter(|a| a.kind == CurveType::One && a.p == p)
            .collect();
        let mut pts: Vec<CurvePoint> = Vec::new();
        for h in halves {
            let mut v = h.points.clone();
            v.sort_by(|a, b| a.theta_a.total_cmp(&b.theta_a));
            pts.extend(v);
        }
        pts.sort_by(|a, b| a.theta_a.total_cmp(&b.theta_a));
        pts.dedup_by(|a, b| {
            (a.theta_a - b.theta_a).abs() < 1e-9 && (a.theta_s - b.theta_s).abs() < 1e-9
        });
        // (none where only the other p, or only type 2, was traced)
        if !pts.is_empty() {
            raw.push((CurveType::One, p, pts));
        }
    }
    for p in [0u8, 1] {
        for side in [1.0, -1.0] {
            let two: Vec<&Arc> = arcs
                .iter()
                .filter(|a| a.kind == CurveType::Two && a.p == p && a.side == side)
                .collect();
            let pts = match two[..] {
                [a] => a.points.clone(),
                [a, b] => join_at_corner(a, b),
                _ => continue,
            };
            raw.push((CurveType::Two, p, pts));
        }
    }
    let curves = raw
        .into_iter()
        .map(|(kind, p, pts)| SnapCurve {
            kind,
            p,
            points: if opts.points > 0 {
                resample_keeping_cusp(d, &pts, opts.points, opts.m_max)
            } else {
                pts
            },
        })
        .collect();
    Ok(SnapCurves {
        d,
        curves,
        red,
        yellow,
    })
}

/// The red and the yellow spots at the stops of the arcs (Sect. 4.3).
fn spots_of(arcs: &[Arc]) -> (Vec<Spot>, Vec<Spot>) {
    let mut red = Vec::new();
    let mut yellow = Vec::new();
    for arc in arcs {
        for s in &arc.stops {
            match (arc.kind, s) {
                (CurveType::One, Stop::ThetaSZero(q)) | (CurveType::Two, Stop::ThetaAPi(q)) => red
                    .push(Spot {
                        kind: arc.kind,
                        p: arc.p,
                        point: *q,
                    }),
                // a bifurcation only where the state there has null curvature at both ends
                // (Sect. 4.3, footnote: m = 1, only for d <= 0.369) and is critical by its
                // sliding mode alone ([`yellow_exists`]; the tight loop on the separatrix
                // where the type 2 curve meets theta_S = 0 next to |theta_A| = 2 pi at large
                // d has end moments below the null-moment threshold too, but is no spot)
                (CurveType::Two, Stop::ThetaSZero(q))
                    if null_moments(&q.shape) && yellow_exists(&q.shape) =>
                {
                    yellow.push(Spot {
                        kind: arc.kind,
                        p: arc.p,
                        point: *q,
                    })
                }
                (_, Stop::Cusp(q)) => {
                    // the two halves of type 1 share their cusp: recorded once
                    let dup = yellow.iter().any(|y: &Spot| {
                        y.kind == arc.kind
                            && y.p == arc.p
                            && (y.point.theta_a - q.theta_a).abs() < 1e-6
                            && (y.point.theta_s - q.theta_s).abs() < 1e-6
                    });
                    if !dup {
                        yellow.push(Spot {
                            kind: arc.kind,
                            p: arc.p,
                            point: *q,
                        })
                    }
                }
                _ => {}
            }
        }
    }
    (red, yellow)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curves::null_moment_state;

    fn arc(seed: usize, xy: &[(f64, f64)]) -> Arc {
        // (the shapes play no part in the join)
        let shape = [0u8, 1]
            .into_iter()
            .find_map(|p| null_moment_state(0.5, false, 1.0, p))
            .unwrap()
            .shape;
        Arc {
            kind: CurveType::Two,
            p: 0,
            side: 1.0,
            seed,
            points: xy
                .iter()
                .map(|&(theta_a, theta_s)| CurvePoint {
                    theta_a,
                    theta_s,
                    shape,
                })
                .collect(),
            stops: [Stop::Lost, Stop::Lost],
        }
    }

    #[test]
    fn an_arc_stuck_at_its_seed_adds_no_stray_point() {
        // (d = 0.33 before the grey-line solve: the arc next to the axis could not leave
        // its seed at (5.17, -0.52), and the join kept it as a stray first point)
        let b = arc(
            2,
            &[
                (5.92, 0.0),
                (5.42, -0.36),
                (5.09, -0.57),
                (4.0, -1.5),
                (3.2, -2.2),
            ],
        );
        let lone = arc(0, &[(5.17, -0.9)]);
        assert_eq!(join_at_corner(&lone, &b), b.points);
        // an arc whose seed lies on the other: the other holds it
        let short = arc(1, &[(5.5, -0.3), (5.17, -0.5196), (5.15, -0.53)]);
        let j: Vec<(f64, f64)> = join_at_corner(&short, &b)
            .iter()
            .map(|q| (q.theta_a, q.theta_s))
            .collect();
        assert_eq!(
            j,
            [
                (5.92, 0.0),
                (5.5, -0.3),
                (5.17, -0.5196),
                (5.15, -0.53),
                (5.09, -0.57),
                (4.0, -1.5),
                (3.2, -2.2)
            ]
        );
        // the other way round (the arc lost next to the red spot, the other reaching it)
        let lost = arc(0, &[(5.92, 0.0), (5.42, -0.36), (5.09, -0.57), (4.0, -1.5)]);
        let far = arc(1, &[(4.5, -1.1), (4.0, -1.5), (3.5, -1.9), (3.2, -2.2)]);
        let j = join_at_corner(&lost, &far);
        assert_eq!(j.len(), 6);
        assert_eq!((j[5].theta_a, j[5].theta_s), (3.2, -2.2));
    }
}
