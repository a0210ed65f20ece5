//! The grey lines of `snaprs_maps::grey_lines` checked against what they claim to be: every
//! point a clamped-hinged equilibrium (rebuilt, and found again by the independent
//! enumerator `snaprs_elastica::equilibria`), with the paper's labels; no stable crossing
//! of a null end moment missed (an oracle following `equilibria` along lines of constant
//! `theta_S`); the mirror symmetries of eqn `mirrorconds`; the seam at `theta_A = +-pi`.
//!
//! The heavy versions are ignored in debug builds:
//! `cargo test --release -p snaprs-maps --test grey_lines -- --ignored`.

use snaprs_elastica::{equilibria, Ends, Family, Shape};
use snaprs_maps::grey_lines::{grey_lines, trace, GreyLine, GreyLineOptions, Traced};
use snaprs_stability::{stability, ScanOptions};
use std::f64::consts::PI;
use std::sync::OnceLock;

const M_MAX: u32 = 2;

/// The lines at `d = 0.3` and `0.6` (default options), computed once for all tests.
fn traced(d: f64) -> &'static [Traced] {
    static D03: OnceLock<Vec<Traced>> = OnceLock::new();
    static D06: OnceLock<Vec<Traced>> = OnceLock::new();
    let cell = if d == 0.3 { &D03 } else { &D06 };
    assert!(d == 0.3 || d == 0.6);
    cell.get_or_init(|| trace(d, M_MAX, GreyLineOptions::default()))
}

fn curves(d: f64) -> Vec<GreyLine> {
    traced(d).iter().map(|t| t.curve.clone()).collect()
}

fn family_mp(f: Family) -> (u32, u8) {
    match f {
        Family::Inflectional { m, p } => (m, p),
        Family::NonInflectional => panic!("a grey line of the non-inflectional family"),
    }
}

/// `(M_hinge, M_other)` of a shape hinged at `end`.
fn moments(sh: &Shape, end: u8) -> (f64, f64) {
    let (m0, ml) = sh.end_moments().expect("end moments");
    if end == 0 {
        (m0, ml)
    } else {
        (ml, m0)
    }
}

fn residual(sh: &Shape) -> f64 {
    let r = sh.residual();
    r[0].abs().max(r[1].abs())
}

#[test]
fn every_point_is_a_clamped_hinged_equilibrium() {
    for d in [0.3, 0.6] {
        let tr = traced(d);
        assert!(tr.len() >= 8, "d={d}: only {} lines", tr.len());
        let (mut worst_r, mut worst_m, mut n) = (0.0f64, 0.0f64, 0);
        for t in tr {
            let c = &t.curve;
            let len = c.theta_a.len();
            assert!(len >= 2);
            assert_eq!(c.theta_s.len(), len);
            assert_eq!(c.energy.len(), len);
            assert_eq!(c.stable.len(), len);
            assert_eq!(t.shapes.len(), len);
            assert!(c.end <= 1);
            let (m, _) = family_mp(c.family);
            assert!(m <= M_MAX);
            for (i, sh) in t.shapes.iter().enumerate() {
                assert_eq!(sh.family, c.family);
                assert_eq!(sh.ends.d, d);
                // the reported point is the shape's, theta_A in [-pi, pi]
                assert!(c.theta_a[i].abs() <= PI, "theta_A {}", c.theta_a[i]);
                assert!((sh.ends.theta_a() - c.theta_a[i]).abs() <= 1e-12);
                assert!((sh.ends.theta_s() - c.theta_s[i]).abs() <= 1e-15);
                assert_eq!(sh.energy(), c.energy[i]);
                // rebuilt from its parameters: an equilibrium (eqn sistPOSnoflex) ...
                let re = Shape::at(sh.family, sh.ends, sh.beta, sh.v).expect("rebuilt");
                let r = residual(&re);
                assert!(r < 1e-10, "d={d} {:?} point {i}: residual {r:e}", c.family);
                // ... with null moment at the hinge (asked: 1e-6; the hinge is exact in
                // floating point, so much less)
                let (mh, mo) = moments(&re, c.end);
                let rel = mh.abs() / (1.0 + mo.abs());
                assert!(
                    rel < 1e-10,
                    "d={d} {:?} end {}: M = {mh:e}",
                    c.family,
                    c.end
                );
                worst_r = worst_r.max(r);
                worst_m = worst_m.max(rel);
                n += 1;
            }
        }
        println!("d={d}: {n} points, worst residual {worst_r:e}, worst |M_hinge|/(1+|M_other|) {worst_m:e}");
    }
}

#[test]
fn the_public_entry_point_is_deterministic() {
    let a = grey_lines(0.3, M_MAX, GreyLineOptions::default());
    assert_eq!(a, curves(0.3));
    assert_eq!(a, grey_lines(0.3, M_MAX, GreyLineOptions::default()));
    assert_eq!(
        GreyLineOptions::default(),
        GreyLineOptions {
            n_v: 160,
            n_omega: 96
        }
    );
}

/// `m` counts the interior zeros of the curvature (not the null one at the hinge) and `p`
/// is the sign of the curvature at `s = 0+` (`0`: positive; `0` for `m = 0`).
#[test]
fn labels_are_the_papers() {
    const N: usize = 4000;
    for d in [0.3, 0.6] {
        let mut checked = 0;
        for t in traced(d) {
            let (m, p) = family_mp(t.curve.family);
            for sh in t.shapes.iter().step_by(5) {
                let k: Vec<f64> = (1..N)
                    .map(|j| sh.curvature(j as f64 / N as f64).unwrap())
                    .collect();
                let scale = k.iter().fold(0.0f64, |a, x| a.max(x.abs()));
                // an inflection within a step of the other end is not resolved: skipped
                let (_, mo) = moments(sh, t.curve.end);
                if mo.abs() < 0.05 * scale || k[0].abs() < 1e-9 * scale {
                    continue;
                }
                let changes = k
                    .windows(2)
                    .filter(|w| (w[0] > 0.0) != (w[1] > 0.0))
                    .count();
                assert_eq!(changes as u32, m, "d={d} {:?}", t.curve.family);
                if m > 0 {
                    assert_eq!(u8::from(k[0] < 0.0), p, "d={d} {:?}", t.curve.family);
                } else {
                    assert_eq!(p, 0);
                }
                checked += 1;
            }
        }
        assert!(checked > 100, "d={d}: {checked}");
    }
}

/// Independently of the tracing: `equilibria` on either side of a point, `delta` away
/// along the normal to the line in the `(theta_A, theta_S)` plane, holds an equilibrium
/// of the point's energy (to `O(delta)`) whose moment at the hinge end has opposite signs
/// on the two sides and vanishes, interpolated, within `delta/2` of the point; its
/// stability (by the full `stability`, not the tracing's `judge`) is the one stored.
///
/// Not at the point itself: the enumerator runs its Newton in `y = sqrt(v - v_min)` with
/// `v_min` nudged `1e-12` inside the window, which keeps `omega_0` at least `~1.4e-6` from
/// `+-pi/2`, so the states with `|M| <~ 1e-5` next to a hinge (the traced points exactly)
/// are out of its reach (it returns nothing at some of them).
fn assert_found_by_the_enumerator(d: f64, per_curve: usize) {
    let (mut n, mut skipped) = (0, 0);
    for t in traced(d) {
        let c = &t.curve;
        let len = c.theta_a.len();
        // interior points: a line's ends are states hinged at both ends (or on the seam)
        let picks: Vec<usize> = (1..=per_curve)
            .map(|k| k * (len - 1) / (per_curve + 1))
            .filter(|&i| i > 0 && i + 1 < len)
            .collect();
        for &i in &picks {
            let (ta, ts, e) = (c.theta_a[i], c.theta_s[i], c.energy[i]);
            let (ga, gs) = (
                c.theta_a[i + 1] - c.theta_a[i - 1],
                c.theta_s[i + 1] - c.theta_s[i - 1],
            );
            let g = ga.hypot(gs);
            let (na, ns) = (-gs / g, ga / g);
            // the equilibria of the point's energy `delta` away on each side, with their
            // moment at the hinge end
            let side = |delta: f64| -> Vec<(f64, Shape)> {
                let ends = Ends::from_as(d, ta + delta * na, ts + delta * ns).unwrap();
                equilibria(ends, M_MAX + 1)
                    .into_iter()
                    .filter(|s| (s.energy() - e).abs() <= 0.1 * delta.abs().sqrt() * (1.0 + e))
                    .map(|s| (moments(&s, c.end).0, s))
                    .collect()
            };
            // opposite signs, and the interpolated zero within delta/2 of the point; next
            // to a fold M is not linear across, and a smaller delta is tried
            let mut result = None;
            for delta in [1e-4, 1e-5] {
                let (minus, plus) = (side(-delta), side(delta));
                let pair = minus
                    .iter()
                    .flat_map(|a| plus.iter().map(move |b| (*a, *b)))
                    .find(|(a, b)| {
                        (a.0 > 0.0) != (b.0 > 0.0) && (a.0 / (a.0 - b.0) - 0.5).abs() < 0.25
                    });
                // a branch of that energy ends between the two sides
                let fold = minus.len() != plus.len();
                result = Some((pair, fold, minus, plus));
                if result.as_ref().is_some_and(|r| r.0.is_some()) {
                    break;
                }
            }
            let Some((pair, fold, minus, plus)) = result else {
                unreachable!()
            };
            // a fold next to the point, skipped
            if pair.is_none() && fold {
                skipped += 1;
                continue;
            }
            let Some((a, b)) = pair else {
                panic!(
                    "d={d} {:?} end {} point {i} ({ta}, {ts}) E={e}: no sign change of M in {:?} / {:?}",
                    c.family,
                    c.end,
                    minus.iter().map(|x| (x.1.family, x.1.energy(), x.0)).collect::<Vec<_>>(),
                    plus.iter().map(|x| (x.1.family, x.1.energy(), x.0)).collect::<Vec<_>>()
                );
            };
            let st =
                |s: &Shape| stability(s, ScanOptions::default(), None).is_ok_and(|x| x.is_stable());
            let (sa, sb) = (st(&a.1), st(&b.1));
            if sa == sb {
                assert_eq!(
                    sa, c.stable[i],
                    "d={d} {:?} end {} point {i}: stability",
                    c.family, c.end
                );
            }
            n += 1;
        }
    }
    println!("d={d}: {n} points checked, {skipped} next to a fold skipped");
    assert!(
        n > 40 && skipped * 5 < n,
        "d={d}: {n} checked, {skipped} next to a fold"
    );
}

#[test]
fn the_enumerator_finds_the_hinged_equilibria() {
    for d in [0.3, 0.6] {
        assert_found_by_the_enumerator(d, 3);
    }
}

/// A dozen points per line (`cargo test --release -p snaprs-maps --test grey_lines -- --ignored`).
#[test]
#[ignore]
fn the_enumerator_finds_the_hinged_equilibria_many() {
    for d in [0.3, 0.6] {
        assert_found_by_the_enumerator(d, 12);
    }
}

/// The distance from `q` to the polyline of `c` over its segments with a stable end.
fn distance_to_stable(c: &GreyLine, q: (f64, f64)) -> f64 {
    let mut best = f64::INFINITY;
    for i in 1..c.theta_a.len() {
        if !(c.stable[i - 1] || c.stable[i]) {
            continue;
        }
        let a = (c.theta_a[i - 1], c.theta_s[i - 1]);
        let b = (c.theta_a[i], c.theta_s[i]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let l2 = dx * dx + dy * dy;
        let t = if l2 == 0.0 {
            0.0
        } else {
            (((q.0 - a.0) * dx + (q.1 - a.1) * dy) / l2).clamp(0.0, 1.0)
        };
        best = best.min((q.0 - a.0 - t * dx).hypot(q.1 - a.1 - t * dy));
    }
    best
}

/// An equilibrium with its continuous signature `(E, M_0, M_l, R_x, R_y)`.
struct Eq {
    shape: Shape,
    sig: [f64; 5],
}

fn signature(s: &Shape) -> [f64; 5] {
    let (m0, ml) = s.end_moments().unwrap();
    let (rx, ry) = s.reactions();
    [s.energy(), m0, ml, rx, ry]
}

fn sig_distance(a: &[f64; 5], b: &[f64; 5]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / (1.0 + x.abs().max(y.abs())))
        .fold(0.0, f64::max)
}

/// The oracle: along `theta_S = ts`, `n + 1` points `theta_A` in `[-pi, pi]`, the
/// equilibria (`m <= 3`) continued between neighbours (mutual nearest by the signature,
/// and clearly nearer than the next: the signature is continuous along a branch, also
/// where its family label changes at a hinge); every sign change of `M_0` or `M_l` of a
/// pair that is stable on both sides is a crossing of a stable grey line, returned as
/// `(theta_A, end)` (interpolated) with the step `h`.
fn oracle(d: f64, ts: f64, n: usize) -> (Vec<(f64, u8)>, f64) {
    let h = 2.0 * PI / n as f64;
    let at: Vec<Vec<Eq>> = (0..=n)
        .map(|k| {
            let ends = Ends::from_as(d, -PI + h * k as f64, ts).unwrap();
            equilibria(ends, 3)
                .into_iter()
                .map(|shape| Eq {
                    sig: signature(&shape),
                    shape,
                })
                .collect()
        })
        .collect();
    let stable =
        |s: &Shape| stability(s, ScanOptions::default(), None).is_ok_and(|x| x.is_stable());
    // the nearest of a set by the signature, if clearly nearer than the second nearest
    let nearest = |sig: &[f64; 5], set: &[Eq]| -> Option<(usize, f64)> {
        let mut ds: Vec<(usize, f64)> = set
            .iter()
            .enumerate()
            .map(|(j, e)| (j, sig_distance(sig, &e.sig)))
            .collect();
        ds.sort_by(|a, b| a.1.total_cmp(&b.1));
        let first = *ds.first()?;
        let clear = ds.get(1).is_none_or(|second| first.1 < 0.5 * second.1);
        clear.then_some(first)
    };
    let mut out = Vec::new();
    for k in 0..n {
        for (i, a) in at[k].iter().enumerate() {
            let Some((j, dist)) = nearest(&a.sig, &at[k + 1]) else {
                continue;
            };
            let b = &at[k + 1][j];
            if dist > 1.0 || nearest(&b.sig, &at[k]).map(|x| x.0) != Some(i) {
                continue;
            }
            for end in [0u8, 1] {
                let idx = 1 + end as usize;
                let (ma, mb) = (a.sig[idx], b.sig[idx]);
                if (ma > 0.0) != (mb > 0.0) && stable(&a.shape) && stable(&b.shape) {
                    out.push((-PI + h * (k as f64 + ma / (ma - mb)), end));
                }
            }
        }
    }
    (out, h)
}

/// The oracle's crossings farther than two steps from every stable segment of `lines`
/// hinged at the same end.
fn misses(crossings: &[(f64, u8)], h: f64, ts: f64, lines: &[GreyLine]) -> Vec<(f64, u8, f64)> {
    crossings
        .iter()
        .filter_map(|&(ta, end)| {
            let dist = lines
                .iter()
                .filter(|c| c.end == end)
                .map(|c| distance_to_stable(c, (ta, ts)))
                .fold(f64::INFINITY, f64::min);
            (dist > 2.0 * h).then_some((ta, end, dist))
        })
        .collect()
}

fn assert_oracle(d: f64, lines_s: &[f64], n: usize) {
    let lines = curves(d);
    let mut total = 0;
    for &ts in lines_s {
        let (crossings, h) = oracle(d, ts, n);
        let missed = misses(&crossings, h, ts, &lines);
        assert!(missed.is_empty(), "d={d} theta_S={ts}: missed {missed:?}");
        // and the check is able to fail: without the families of the lines crossed, the
        // crossings are reported
        let crossed: Vec<Family> = crossings
            .iter()
            .filter_map(|&(ta, end)| {
                lines
                    .iter()
                    .filter(|c| c.end == end)
                    .min_by(|a, b| {
                        distance_to_stable(a, (ta, ts)).total_cmp(&distance_to_stable(b, (ta, ts)))
                    })
                    .map(|c| c.family)
            })
            .collect();
        let without: Vec<GreyLine> = lines
            .iter()
            .filter(|c| !crossed.contains(&c.family))
            .cloned()
            .collect();
        if !crossings.is_empty() {
            assert!(
                !misses(&crossings, h, ts, &without).is_empty(),
                "d={d} theta_S={ts}"
            );
        }
        total += crossings.len();
    }
    assert!(total > 0, "d={d}: the oracle saw no crossing at all");
}

#[test]
fn no_stable_crossing_is_missed() {
    assert_oracle(0.6, &[0.6], 160);
    assert_oracle(0.3, &[-1.5], 160);
}

/// Five lines of constant `theta_S` on each side, 400 points each, at `d = 0.3` and `0.6`
/// (about 30 s in release).
#[test]
#[ignore]
fn no_stable_crossing_is_missed_many() {
    let ts = [-2.7, -2.1, -1.5, -0.9, -0.3, 0.3, 0.9, 1.5, 2.1, 2.7];
    for d in [0.3, 0.6] {
        assert_oracle(d, &ts, 400);
    }
}

fn mirror_family(f: Family, conf: char) -> Family {
    let (m, p) = family_mp(f);
    let p = match (m, conf) {
        (0, _) => 0,
        (_, 'b') => ((u32::from(p) + m) % 2) as u8,
        _ => 1 - p,
    };
    Family::Inflectional { m, p }
}

/// Conf. b of eqn `mirrorconds` (`theta_A -> -theta_A`, `theta_S` kept): the lines with
/// null `M_l` are the mirror images of those with null `M_0`, point by point, with the
/// family `(m, (p + m) mod 2)`, the same energy and stability. Their shapes are checked
/// directly (null `M_l` and residual in `every_point_is_a_clamped_hinged_equilibrium`; the
/// stability of a sample here).
#[test]
fn lines_at_s_l_mirror_those_at_s_0() {
    for d in [0.3, 0.6] {
        let cs = curves(d);
        let (at0, at1): (Vec<&GreyLine>, Vec<&GreyLine>) = cs.iter().partition(|c| c.end == 0);
        assert_eq!(at0.len(), at1.len());
        for c1 in &at1 {
            let image = at0.iter().find(|c0| {
                c0.family == mirror_family(c1.family, 'b')
                    && c0.theta_a.len() == c1.theta_a.len()
                    && c0
                        .theta_a
                        .iter()
                        .zip(&c1.theta_a)
                        .all(|(a, b)| (a + b).abs() <= 1e-12)
                    && c0
                        .theta_s
                        .iter()
                        .zip(&c1.theta_s)
                        .all(|(a, b)| (a - b).abs() <= 1e-12)
            });
            let c0 = image.unwrap_or_else(|| panic!("d={d}: no mirror of {:?}", c1.family));
            assert_eq!(c0.stable, c1.stable);
            for (a, b) in c0.energy.iter().zip(&c1.energy) {
                assert!((a - b).abs() <= 1e-10 * (1.0 + a), "{a} {b}");
            }
        }
        // the stability of the images judged directly
        for t in traced(d).iter().filter(|t| t.curve.end == 1) {
            for (i, sh) in t.shapes.iter().enumerate().step_by(25) {
                let st = stability(sh, ScanOptions::default(), None).is_ok_and(|s| s.is_stable());
                assert_eq!(
                    st, t.curve.stable[i],
                    "d={d} {:?} point {i}",
                    t.curve.family
                );
            }
        }
    }
}

/// Conf. c (`theta_A -> -theta_A`, `theta_S -> -theta_S`, family `(m, 1 - p)`): the lines
/// hinged at `s = 0` on either side of the hinge (`omega_0 = -pi/2` and `+pi/2`) are each
/// other's images.
#[test]
fn the_two_sides_of_the_hinge_mirror_each_other() {
    for d in [0.3, 0.6] {
        let cs = curves(d);
        for c in cs.iter().filter(|c| c.end == 0) {
            let image = cs.iter().find(|o| {
                o.end == 0
                    && o.family == mirror_family(c.family, 'c')
                    && o.theta_a.len() == c.theta_a.len()
                    && o.theta_a
                        .iter()
                        .zip(&c.theta_a)
                        .all(|(a, b)| (a + b).abs() <= 1e-12)
                    && o.theta_s
                        .iter()
                        .zip(&c.theta_s)
                        .all(|(a, b)| (a + b).abs() <= 1e-12)
                    && o.stable == c.stable
            });
            assert!(image.is_some(), "d={d}: no image of {:?}", c.family);
        }
    }
}

/// The lines are whole: consecutive points close (no jump across the plot, no lost
/// stretch), and a line ends only where it must: at a state hinged at both ends (where it
/// goes on in the family `m +- 1`), or at `theta_A = +-pi`, where it goes on from the
/// opposite side (eqn `shifting`) at the same state and in the same family. (The third
/// way out, high tension next to a double hinge, `grey_lines_taut.rs`, is not reached at these `d`.)
#[test]
fn lines_end_only_at_double_hinges_and_at_the_seam() {
    let mut seams = 0;
    for d in [0.3, 0.6] {
        let tr = traced(d);
        for t in tr {
            let c = &t.curve;
            for (a, s) in c.theta_a.windows(2).zip(c.theta_s.windows(2)) {
                let gap = (a[1] - a[0]).hypot(s[1] - s[0]);
                assert!(gap < 0.25, "d={d} {:?}: gap {gap} at {a:?} {s:?}", c.family);
            }
            let len = c.theta_a.len();
            for i in [0, len - 1] {
                let sh = &t.shapes[i];
                let (mh, mo) = moments(sh, c.end);
                let double = mo.abs() <= 1e-9 * (1.0 + mh.abs() + sh.gamma_l().powi(2));
                let on_seam = (c.theta_a[i].abs() - PI).abs() <= 1e-12;
                assert!(
                    double || on_seam,
                    "d={d} {:?} end {}: the line stops at ({}, {}) with M_other = {mo}",
                    c.family,
                    c.end,
                    c.theta_a[i],
                    c.theta_s[i]
                );
                if double {
                    continue;
                }
                seams += 1;
                let across = tr.iter().map(|o| &o.curve).any(|o| {
                    o.end == c.end
                        && o.family == c.family
                        && [0, o.theta_a.len() - 1].iter().any(|&j| {
                            (o.theta_a[j] + c.theta_a[i]).abs() <= 1e-12
                                && (o.theta_s[j] - c.theta_s[i]).abs() <= 1e-12
                                && (o.energy[j] - c.energy[i]).abs() <= 1e-9 * (1.0 + c.energy[i])
                        })
                });
                assert!(
                    across,
                    "d={d} {:?}: no continuation at {}",
                    c.family, c.theta_a[i]
                );
            }
        }
    }
    assert!(seams > 0);
}

#[test]
fn bad_input_gives_nothing_and_no_panic() {
    let small = GreyLineOptions { n_v: 8, n_omega: 8 };
    for d in [
        0.0,
        1.0,
        -0.1,
        1.5,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        assert!(grey_lines(d, 2, small).is_empty(), "d={d}");
    }
    for (n_v, n_omega) in [(0, 10), (1, 10), (10, 0), (10, 1), (usize::MAX, usize::MAX)] {
        assert!(grey_lines(0.5, 2, GreyLineOptions { n_v, n_omega }).is_empty());
    }
    // extremes that must merely not panic
    for d in [1e-12, 1e-3, 0.999, 1.0 - 1e-12] {
        let _ = grey_lines(d, 2, small);
    }
    let _ = grey_lines(0.5, u32::MAX, GreyLineOptions { n_v: 6, n_omega: 6 });
    let _ = grey_lines(0.5, 2, GreyLineOptions { n_v: 2, n_omega: 2 });
    let _ = grey_lines(0.5, 0, GreyLineOptions { n_v: 3, n_omega: 3 });
}

/// Halving or doubling the grid changes neither the branches nor where they are stable:
/// every stable point of one lies on a stable segment of the other (release:
/// `cargo test --release -p snaprs-maps --test grey_lines -- --ignored`).
#[test]
#[ignore]
fn the_grid_resolves_every_branch() {
    for d in [0.3, 0.6] {
        let base = curves(d);
        for opts in [
            GreyLineOptions {
                n_v: 80,
                n_omega: 48,
            },
            GreyLineOptions {
                n_v: 320,
                n_omega: 192,
            },
        ] {
            let other = grey_lines(d, M_MAX, opts);
            for (a, b) in [(&base, &other), (&other, &base)] {
                for c in a.iter() {
                    for i in (0..c.theta_a.len()).filter(|&i| c.stable[i]) {
                        let q = (c.theta_a[i], c.theta_s[i]);
                        let dist = b
                            .iter()
                            .filter(|o| o.end == c.end && o.family == c.family)
                            .map(|o| distance_to_stable(o, q))
                            .fold(f64::INFINITY, f64::min);
                        assert!(dist < 2e-2, "d={d} {opts:?} {:?} {q:?}: {dist}", c.family);
                    }
                }
            }
        }
    }
}
