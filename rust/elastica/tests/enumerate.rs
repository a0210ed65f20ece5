//! The fast enumerator checked against the brute-force seed grid, and on the hard and
//! degenerate end conditions, every equilibrium checked independently by quadrature.

mod common;
use common::{assert_meets_ends, Rng};
use snaprs_elastica::{equilibria, seeded, Ends, Family, Shape};
use std::f64::consts::PI;

/// Every root the seed grid finds, the cells find (same family, same energy).
fn assert_contains_seeded(ends: Ends) {
    let fast = equilibria(ends, 2);
    for s in seeded(ends, 2) {
        let hit = fast.iter().any(|f| {
            f.family == s.family && (f.energy() - s.energy()).abs() < 1e-8 * (1.0 + s.energy())
        });
        assert!(
            hit,
            "{ends:?}: {:?} beta={} v={} energy={} missed",
            s.family,
            s.beta,
            s.v,
            s.energy()
        );
    }
    for sh in &fast {
        assert_meets_ends(sh, ends);
    }
}

#[test]
fn cells_find_every_root_of_the_seed_grid() {
    let mut rng = Rng(0x5eed_0001);
    for _ in 0..6 {
        let ends = Ends::new(rng.range(0.02, 0.9), rng.range(-PI, PI), rng.range(-PI, PI)).unwrap();
        assert_contains_seeded(ends);
    }
}

/// The comparison on 600 points (about a minute in release; every failure it finds goes
/// into `regressions_of_the_cell_search`):
/// `cargo test --release -p snaprs-elastica --test enumerate -- --ignored`.
#[test]
#[ignore]
fn cells_find_every_root_of_the_seed_grid_many() {
    let mut rng = Rng(0x5eed_0002);
    for _ in 0..600 {
        let ends = Ends::new(rng.range(0.0, 0.95), rng.range(-PI, PI), rng.range(-PI, PI)).unwrap();
        assert_contains_seeded(ends);
    }
}

#[test]
fn regressions_of_the_cell_search() {
    // root pairs sharing a coarse cell, roots 1e-4 above the window's edge (m changes);
    // found by the 600-point comparison below
    for (d, t0, tl) in [
        (
            0.588_322_596_504_423_2,
            1.202_556_642_783_407_6,
            -0.841_560_468_724_331_5,
        ),
        (
            0.330_074_687_554_962_8,
            1.352_113_808_664_434_2,
            0.657_024_687_017_489_1,
        ),
        (
            0.470_543_241_735_405_1,
            -1.692_649_522_166_138_8,
            1.498_653_072_191_024_7,
        ),
        (
            0.475_292_475_437_182_2,
            -2.123_000_162_567_865_8,
            0.140_219_451_077_784_9,
        ),
        (
            0.949_173_803_879_214_1,
            0.280_701_556_736_414_4,
            -1.903_049_494_788_082_5,
        ),
    ] {
        assert_contains_seeded(Ends::new(d, t0, tl).unwrap());
    }
}

fn families_of(eqs: &[Shape]) -> Vec<Family> {
    eqs.iter().map(|s| s.family).collect()
}

#[test]
fn high_tension_next_to_d_equal_l() {
    // the ends rotated, d = l - 1e-6: boundary layers of width 1/gamma joined by straight
    // parts. With theta = (0.5, 0.3) the layers turn the short way (m = 1, p = 1,
    // gamma l ~ 8e4) or loop (m = 1, p = 0; m = 2 with one more loop: gamma l ~ 8e6,
    // 1 - eta ~ e^(-4e6), below any double)
    let ends = Ends::new(0.999_999, 0.5, 0.3).unwrap();
    let eqs = equilibria(ends, 2);
    assert_eq!(
        families_of(&eqs),
        [
            Family::Inflectional { m: 1, p: 0 },
            Family::Inflectional { m: 1, p: 1 },
            Family::Inflectional { m: 2, p: 0 },
            Family::Inflectional { m: 2, p: 1 },
        ]
    );
    for sh in &eqs {
        assert_meets_ends(sh, ends);
        assert!(sh.gamma_l() > 5e4, "{:?}", sh.family);
    }
    assert!(eqs.iter().filter(|s| s.gamma_l() > 5e6).count() == 3);
    // one layer turning each way: only the monotone (non-inflectional) shape
    let ends = Ends::new(0.999_999, 0.5, -0.3).unwrap();
    let eqs = equilibria(ends, 2);
    assert_eq!(families_of(&eqs), [Family::NonInflectional]);
    assert_meets_ends(&eqs[0], ends);
    // and the same count at d = 0.99, where the seed grid cannot reach the loops
    let ends = Ends::new(0.99, 0.5, 0.3).unwrap();
    let eqs = equilibria(ends, 2);
    assert_eq!(eqs.len(), 4);
    for sh in &eqs {
        assert_meets_ends(sh, ends);
    }
}

#[test]
fn d_equal_l_is_the_straight_strip_or_nothing() {
    for t in [0.0, 2.0 * PI, -4.0 * PI] {
        let ends = Ends::new(1.0, t, t).unwrap();
        let eqs = equilibria(ends, 2);
        assert_eq!(eqs.len(), 1, "{t}");
        let sh = &eqs[0];
        assert_eq!((sh.gamma_l(), sh.energy()), (0.0, 0.0));
        assert_eq!(sh.end_moments().unwrap(), (0.0, 0.0));
        for s in [0.0, 0.3, 1.0] {
            assert!((sh.theta(s).unwrap() - t).abs() < 1e-12);
            let (x, y) = sh.xy(s).unwrap();
            assert!((x - s).abs() < 1e-12 && y.abs() < 1e-12);
        }
    }
    for (t0, tl) in [(0.3, 0.3), (0.0, 2.0 * PI), (0.1, -0.1)] {
        assert!(equilibria(Ends::new(1.0, t0, tl).unwrap(), 2).is_empty());
    }
}

#[test]
fn force_free_arc_is_returned_once() {
    // the arc through theta = -+pi/4 has chord sin(pi/4)/(pi/4) along theta_A = 0
    let ts = PI / 4.0;
    let ends = Ends::from_as(ts.sin() / ts, 0.0, ts).unwrap();
    let eqs = equilibria(ends, 2);
    let arcs: Vec<&Shape> = eqs.iter().filter(|s| s.gamma_l() < 1e-2).collect();
    assert_eq!(arcs.len(), 1, "{eqs:#?}");
    let arc = arcs[0];
    assert_eq!(
        (arc.family, arc.k, arc.gamma_l()),
        (Family::NonInflectional, 0.0, 0.0)
    );
    assert!((arc.energy() - 2.0 * ts * ts).abs() < 1e-14);
    assert!((arc.curvature(0.4).unwrap() - 2.0 * ts).abs() < 1e-14);
    assert_meets_ends(arc, ends);
    // the closed circle at d = 0
    let ends = Ends::new(0.0, -PI, PI).unwrap();
    let eqs = equilibria(ends, 2);
    let circle = eqs.iter().find(|s| s.gamma_l() == 0.0).expect("the circle");
    assert!((circle.energy() - 2.0 * PI * PI).abs() < 1e-13);
    assert_meets_ends(circle, ends);
}

#[test]
fn figure_eight_continuum_has_one_representative_per_family() {
    for t in [0.3, 0.0, -2.0] {
        let ends = Ends::new(0.0, t, t).unwrap();
        let eqs = equilibria(ends, 2);
        let reps: Vec<&Shape> = eqs.iter().filter(|s| s.continuum).collect();
        assert_eq!(
            reps.iter().map(|s| s.family).collect::<Vec<_>>(),
            [
                Family::Inflectional { m: 2, p: 0 },
                Family::Inflectional { m: 2, p: 1 }
            ],
            "{eqs:#?}"
        );
        let e8 = reps[0].energy();
        for rep in &reps {
            assert_meets_ends(rep, ends);
            assert!((rep.energy() - e8).abs() < 1e-12 * e8);
            // the continuum: the same modulus with any beta in the window is a solution
            let lo = t - PI;
            for j in 1..8 {
                let beta = lo + 2.0 * PI * j as f64 / 8.0;
                if let Ok(other) = Shape::at(rep.family, ends, beta, rep.v) {
                    let r = other.residual();
                    assert!(
                        r[0].abs() < 1e-12 && r[1].abs() < 1e-12,
                        "beta={beta}: {r:?}"
                    );
                    assert!((other.energy() - e8).abs() < 1e-10 * e8);
                }
            }
        }
        // 2 E(eta)/K(eta) = 1
        let kk = snaprs_elliptic::ellipk(reps[0].k).unwrap();
        let ee = snaprs_elliptic::ellipe(reps[0].k).unwrap();
        assert!((2.0 * ee / kk - 1.0).abs() < 1e-13);
        assert!(eqs.iter().all(|s| !s.continuum || s.inflections() == 2));
    }
}

#[test]
fn small_distances_and_the_edge_of_the_inflectional_window() {
    // d -> 0 (the ends meet), |theta_S| at and next to pi (the inflectional window
    // shrinks to a point), theta_A = +-pi: finite, distinct, meeting their ends
    let cases = [
        (0.0, 0.2, 0.5),
        (1e-9, 0.2, 0.5),
        (1e-9, -1.0, 2.0),
        (1e-3, 0.2, 0.5),
        (0.5, -PI / 2.0, PI / 2.0 + 2.0 * PI),
        (0.4, -PI / 2.0, PI / 2.0),
        (0.4, -PI / 2.0 + 1e-9, PI / 2.0),
        (0.4, 0.0, 2.0 * PI),
        (0.6, PI - 0.3, PI + 0.3),
        (0.3, -10.0 * PI, 10.0 * PI),
    ];
    for (d, t0, tl) in cases {
        let ends = Ends::new(d, t0, tl).unwrap();
        let eqs = equilibria(ends, 2);
        assert!(!eqs.is_empty(), "{ends:?}");
        for (i, a) in eqs.iter().enumerate() {
            assert_meets_ends(a, ends);
            for b in &eqs[..i] {
                let same = (a.energy() - b.energy()).abs() < 1e-9 * (1.0 + a.energy())
                    && (a.end_moments().unwrap().0 - b.end_moments().unwrap().0).abs() < 1e-7;
                assert!(!same, "{ends:?}: duplicate {:?} {:?}", a.family, b.family);
            }
        }
    }
}

#[test]
fn separatrix_shapes_with_eta_within_1e_12_of_1() {
    let ends = Ends::new(0.95, 1.0, -2.5).unwrap();
    let eqs = equilibria(ends, 2);
    let near: Vec<&Shape> = eqs.iter().filter(|s| s.modulus.kc() < 1e-6).collect();
    assert!(!near.is_empty(), "{eqs:#?}");
    for sh in near {
        assert_meets_ends(sh, ends);
    }
}

#[test]
fn copies_at_a_symmetric_bifurcation_are_one_equilibrium() {
    // d = 0.1, theta_A = 0 next to the pitchfork of the symmetric m = 2 shape: Newton
    // reached it from several cells with beta ~ 1e-10 apart and R_y ~ 1e-9 apart (the
    // Jacobian nearly singular), which a per-component relative tolerance kept as four
    // equilibria (regression: a map point with five "stable states")
    let ends = Ends::from_as(0.1, 0.0, 0.9400041010741114).unwrap();
    let found = equilibria(ends, 2);
    for (i, a) in found.iter().enumerate() {
        for b in &found[i + 1..] {
            let (ea, eb) = (a.energy(), b.energy());
            let (ma, mb) = (a.end_moments().unwrap(), b.end_moments().unwrap());
            let near = (ea - eb).abs() < 1e-8 * ea.abs()
                && (ma.0 - mb.0).abs() < 1e-6
                && (ma.1 - mb.1).abs() < 1e-6;
            assert!(!near, "{:?} twice: {ea} {eb} {ma:?} {mb:?}", a.family);
        }
    }
    let symmetric = found
        .iter()
        .filter(|s| s.family == Family::Inflectional { m: 2, p: 0 } && s.beta.abs() < 1e-6)
        .count();
    assert_eq!(symmetric, 1);
}

#[test]
fn the_cusp_of_the_snap_curve_is_one_equilibrium() {
    // d = 0.5: the type 1 snap curve of (2, 0) meets theta_A = 0 at theta_S = 1.47745707745
    // (snaprs.snap_curves(0.5)), where the asymmetric pair merges with the symmetric state:
    // a triple root, reached by Newton along its curved valley (v - v_c ~ beta^2) with
    // beta ~ 1e-7 .. 1e-6 and kept as 2-3 copies before
    let ends = Ends::from_as(0.5, 0.0, 1.4774570774503253).unwrap();
    let found = equilibria(ends, 2);
    let copies: Vec<&Shape> = found
        .iter()
        .filter(|s| s.family == Family::Inflectional { m: 2, p: 0 })
        .collect();
    assert_eq!(copies.len(), 1, "{copies:#?}");
    assert!(copies[0].beta.abs() < 1e-5 && (copies[0].energy() - 51.120464841).abs() < 1e-8);
    // just below the cusp the three roots are apart (beta = 0, +-3.3e-5) and stay three
    let ends = Ends::from_as(0.5, 0.0, 1.477457073899635).unwrap();
    let three = equilibria(ends, 2)
        .into_iter()
        .filter(|s| s.family == Family::Inflectional { m: 2, p: 0 })
        .count();
    assert_eq!(three, 3);
}

#[test]
fn shapes_with_a_null_end_moment_are_found() {
    // end conditions exactly on a grey line of the maps (found by the clamped-hinged tracer,
    // rust/maps/src/grey_lines/): the shape's root lies on the lower edge of its window, which
    // the window's edge used to keep 1e-12 inside (out of Newton's reach: regression, the
    // enumerator returned nothing at the first point)
    for (d, ta, ts, both) in [
        (0.3, 0.5595719578826477, 1.9800399637965438, false),
        (0.6, 0.01909091694360121, 1.3312572238359235, false),
        (0.6, 0.0, 1.3236361763731048, true), // null at both ends
    ] {
        let ends = Ends::from_as(d, ta, ts).unwrap();
        let found = equilibria(ends, 2);
        let hinged = found.iter().any(|s| {
            let (m0, ml) = s.end_moments().unwrap();
            m0.abs() < 1e-8 && (!both || ml.abs() < 1e-8)
        });
        assert!(
            hinged,
            "d={d} ({ta}, {ts}): {:?}",
            found.iter().map(|s| s.end_moments()).collect::<Vec<_>>()
        );
    }
}

/// The equilibria at the default resolution and on windows sampled twice as finely agree
/// (family, `beta` and `v` to 1e-12): the leaves' bilinear filter and the predicted Newton
/// starts ([`snaprs_elastica::enumerate::LEAF_SLACK`]) against other cells and leaves. The
/// same on 2000 points in `tests/test_equilibria_resolution.py`, and on 1e4 in
/// `docs/benchmarks.md` (`examples/coldpoint`).
#[test]
fn a_twice_finer_grid_finds_the_same_equilibria() {
    use snaprs_elastica::{bracket::RESOLUTION, equilibria_with, Resolution};
    let fine = Resolution {
        beta: 2 * RESOLUTION.beta,
        v: 2 * RESOLUTION.v,
    };
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(1.0);
    let same =
        |a: &Shape, b: &Shape| a.family == b.family && close(a.beta, b.beta) && close(a.v, b.v);
    let mut rng = Rng(0x5eed_0015);
    let mut total = 0;
    for _ in 0..40 {
        let (d, ta, ts) = (rng.range(0.0, 1.0), rng.range(-PI, PI), rng.range(-PI, PI));
        let ends = Ends::new(d, ta - ts, ta + ts).unwrap();
        let a = equilibria(ends, 2);
        let b = equilibria_with(ends, 2, fine);
        let agree = a.len() == b.len()
            && a.iter().all(|x| b.iter().any(|y| same(x, y)))
            && b.iter().all(|y| a.iter().any(|x| same(x, y)));
        assert!(
            agree,
            "{ends:?}: {} at the default, {} finer",
            a.len(),
            b.len()
        );
        total += a.len();
    }
    assert!(total > 40, "{total} equilibria");
}
