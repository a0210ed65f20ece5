//! `Shape::self_contact` (paper Sect. 3.4) checked against a brute-force segment
//! intersection of the finely sampled centreline, on random shapes of every family
//! (including the looping non-inflectional ones); the pairs are local minima of the
//! distance, crossings meet to `1e-10`, and a thicker strip touches wherever a thinner one
//! does.

use snaprs_elastica::{equilibria, Ends, Family, Shape};

mod common;
use common::Rng;

/// Random shapes of every family, modulus and span (loops: the non-inflectional family
/// and the inflectional one next to the separatrix).
fn random_shapes(n: usize, seed: u64) -> Vec<Shape> {
    let mut rng = Rng(seed);
    let mut out = Vec::new();
    while out.len() < n {
        let beta = rng.range(-3.0, 3.0);
        let pick = (rng.next() * 7.0) as u32;
        let (family, k, theta_0, theta_l) = if pick == 0 {
            let xi = if rng.next() < 0.5 {
                rng.range(0.05, 0.999)
            } else {
                rng.range(0.9, 0.9999)
            };
            (
                Family::NonInflectional,
                xi,
                beta + rng.range(-12.0, 12.0),
                beta + rng.range(-12.0, 12.0),
            )
        } else {
            let m = (pick - 1) / 2;
            let p = ((pick - 1) % 2) as u8;
            // half of them next to the separatrix: loops, crossing where eta > ~0.909
            let eta = if rng.next() < 0.5 {
                rng.range(0.05, 0.999)
            } else {
                rng.range(0.88, 0.9999)
            };
            let om0 = rng.range(-1.5, 1.5);
            let oml = rng.range(-1.5, 1.5);
            let t0 = beta + 2.0 * (eta * om0.sin()).asin();
            let tl = beta + 2.0 * (eta * oml.sin()).asin();
            (Family::Inflectional { m: 2 * m + 1, p }, eta, t0, tl)
        };
        let ends = Ends::new(0.4, theta_0, theta_l).unwrap();
        if let Ok(s) = Shape::new(family, ends, beta, k) {
            if s.gamma_l() < 60.0 {
                out.push(s);
            }
        }
    }
    out
}

/// Equilibria (every `m <= 3`) at random end conditions with the ends close together,
/// where the strip often crosses itself.
fn random_equilibria(n: usize, seed: u64) -> Vec<Shape> {
    let mut rng = Rng(seed);
    let mut out = Vec::new();
    while out.len() < n {
        let ends = Ends::new(
            rng.range(0.02, 0.2),
            rng.range(-3.0, 3.0),
            rng.range(-3.0, 3.0),
        )
        .unwrap();
        out.extend(
            equilibria(ends, 3)
                .into_iter()
                .filter(|s| s.gamma_l() < 60.0),
        );
    }
    out.truncate(n);
    out
}

fn sampled(sh: &Shape, n: usize) -> Vec<(f64, f64)> {
    (0..=n)
        .map(|i| sh.xy(i as f64 / n as f64).unwrap())
        .collect()
}

/// The parameters `(s1, s2)` of every crossing of two non-adjacent segments.
fn crossings(pts: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let n = pts.len() - 1;
    let mut out = Vec::new();
    for i in 0..n {
        let (a, b) = (pts[i], pts[i + 1]);
        for j in (i + 2)..n {
            let (c, d) = (pts[j], pts[j + 1]);
            let r = (b.0 - a.0, b.1 - a.1);
            let s = (d.0 - c.0, d.1 - c.1);
            let den = r.0 * s.1 - r.1 * s.0;
            if den == 0.0 {
                continue;
            }
            let q = (c.0 - a.0, c.1 - a.1);
            let t = (q.0 * s.1 - q.1 * s.0) / den;
            let u = (q.0 * r.1 - q.1 * r.0) / den;
            if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u) {
                out.push(((i as f64 + t) / n as f64, (j as f64 + u) / n as f64));
            }
        }
    }
    out
}

fn dist(sh: &Shape, s1: f64, s2: f64) -> f64 {
    let (a, b) = (sh.xy(s1).unwrap(), sh.xy(s2).unwrap());
    (a.0 - b.0).hypot(a.1 - b.1)
}

#[test]
fn touching_agrees_with_brute_force_segment_intersection() {
    let (mut crossed, mut clear) = (0, 0);
    let shapes = random_shapes(80, 0x5eed_c0de_1234_5678);
    for sh in shapes.into_iter().chain(random_equilibria(100, 7)) {
        let c = sh.self_contact(0.0).unwrap();
        // the coarse decision is the full one's
        assert_eq!(sh.touches(0.0).unwrap(), c.touching, "{c:?}");
        // near-tangent states are left out: the polyline cannot tell them
        if c.distance > 1e-12 && c.distance < 1e-3 {
            continue;
        }
        let n = 800 + (20.0 * sh.gamma_l()) as usize;
        let xs = crossings(&sampled(&sh, n));
        assert_eq!(
            c.touching,
            !xs.is_empty(),
            "{:?} beta={} k={}: contact {c:?}, polyline crossings {xs:?}",
            sh.family,
            sh.beta,
            sh.k
        );
        if c.touching {
            crossed += 1;
            // the reported pair is a crossing, met to 1e-10, next to one of the polyline's
            assert!(c.distance < 1e-10, "{c:?}");
            assert!(dist(&sh, c.s1, c.s2) < 1e-10);
            assert!(
                xs.iter()
                    .any(|&(a, b)| (a - c.s1).abs() < 2e-3 && (b - c.s2).abs() < 2e-3),
                "{c:?} not among {xs:?}"
            );
            // every transversal, isolated polyline crossing is one of the pairs (where lobes
            // nearly coincide the valleys of the distance are flat below the sampling and
            // only some of their crossings are seeded: the module notes)
            let angle = |a: f64, b: f64| {
                let t = sh.theta(a).unwrap() - sh.theta(b).unwrap();
                t.sin().abs()
            };
            for &(a, b) in &xs {
                let isolated = xs
                    .iter()
                    .all(|&(a2, b2)| (a2 == a && b2 == b) || (a2 - a).abs() + (b2 - b).abs() > 0.1);
                if !isolated || angle(a, b) < 0.2 || xs.len() > 3 {
                    continue;
                }
                assert!(
                    c.pairs
                        .iter()
                        .any(|p| (a - p.s1).abs() < 1e-4 && (b - p.s2).abs() < 1e-4),
                    "crossing ({a}, {b}) not among {:?}",
                    c.pairs
                );
            }
        } else {
            clear += 1;
        }
    }
    assert!(
        crossed >= 20 && clear >= 20,
        "crossed {crossed}, clear {clear}"
    );
}

#[test]
fn pairs_are_local_minima_of_the_distance() {
    let shapes = random_shapes(40, 0x0123_4567_89ab_cdef);
    for sh in shapes.into_iter().chain(random_equilibria(30, 11)) {
        let c = sh.self_contact(0.0).unwrap();
        for p in &c.pairs {
            assert!(p.s1 < p.s2 && p.s1 >= 0.0 && p.s2 <= 1.0);
            let d0 = dist(&sh, p.s1, p.s2);
            assert!((d0 - p.distance).abs() < 1e-12);
            for (a, b) in [(1.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, -1.0)] {
                for h in [1e-3, -1e-3] {
                    let (s1, s2) = (p.s1 + h * a, p.s2 + h * b);
                    if (0.0..=1.0).contains(&s1) && (0.0..=1.0).contains(&s2) && s1 < s2 {
                        assert!(
                            dist(&sh, s1, s2) >= d0 - 1e-12,
                            "{p:?} not a local minimum ({s1}, {s2})"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn thicker_strips_touch_where_thinner_ones_do() {
    let shapes = random_shapes(20, 0xfeed_beef_0000_0001);
    for sh in shapes.into_iter().chain(random_equilibria(20, 13)) {
        let mut was = false;
        let bare = sh.self_contact(0.0).unwrap();
        for h in [0.0, 0.005, 0.02, 0.05, 0.1, 0.3] {
            let c = sh.self_contact(h).unwrap();
            assert!(c.touching || !was, "touching at a smaller thickness only");
            was = c.touching;
            assert_eq!(c.touching, c.distance <= h + 1e-12);
            assert_eq!(sh.touches(h).unwrap(), c.touching);
            // the pairs are the strip's, whatever its thickness
            assert_eq!(c.pairs, bare.pairs);
        }
    }
}

#[test]
fn the_straight_and_the_buckled_strip_at_moderate_d_do_not_touch() {
    let ends = Ends::new(0.6, 0.0, 0.0).unwrap();
    for sh in equilibria(ends, 2) {
        let c = sh.self_contact(0.0).unwrap();
        if sh.inflections() == 2 {
            assert!(!c.touching, "{c:?}");
        }
    }
    let c = Shape::straight(Ends::new(1.0, 0.0, 0.0).unwrap())
        .self_contact(0.0)
        .unwrap();
    assert!(!c.touching && c.distance.is_infinite() && c.pairs.is_empty());
}
