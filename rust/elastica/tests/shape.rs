//! The closed forms of `Shape` checked independently: positions against Gauss-Legendre
//! quadrature of `cos theta`, `sin theta` of the returned rotation field, the energy
//! against the quadrature of `theta'^2 / 2`, the curvature against differences of `theta`,
//! the end rotations, the count of inflections, and the buckled closed form.

use snaprs_elastica::{Ends, Family, Shape};
use std::f64::consts::PI;

mod common;
use common::{assert_meets_ends, integrate, Rng};

/// Random shapes of every family, built so that the ends lie on the curve.
fn random_shapes(n: usize) -> Vec<Shape> {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut out = Vec::new();
    while out.len() < n {
        let beta = rng.range(-3.0, 3.0);
        let pick = (rng.next() * 7.0) as u32;
        let (family, k, theta_0, theta_l) = if pick == 0 {
            let xi = rng.range(0.05, 0.999);
            (
                Family::NonInflectional,
                xi,
                beta + rng.range(-6.0, 6.0),
                beta + rng.range(-6.0, 6.0),
            )
        } else {
            let m = (pick - 1) / 2;
            let p = ((pick - 1) % 2) as u8;
            let eta = rng.range(0.05, 0.995);
            let om0 = rng.range(-1.5, 1.5);
            let oml = rng.range(-1.5, 1.5);
            let t0 = beta + 2.0 * (eta * om0.sin()).asin();
            let tl = beta + 2.0 * (eta * oml.sin()).asin();
            (Family::Inflectional { m, p }, eta, t0, tl)
        };
        let ends = Ends::new(0.5, theta_0, theta_l).unwrap();
        if let Ok(s) = Shape::new(family, ends, beta, k) {
            out.push(s);
        }
    }
    out
}

#[test]
fn positions_match_quadrature_of_the_rotation_field() {
    for sh in random_shapes(300) {
        let th = |s: f64| sh.theta(s).unwrap();
        let panels = 40 + (sh.span().abs() * 4.0) as usize;
        for s in [0.3, 1.0] {
            let x = integrate(&|t| th(t).cos(), s, panels);
            let y = integrate(&|t| th(t).sin(), s, panels);
            let (cx, cy) = sh.xy(s).unwrap();
            assert!(
                (cx - x).abs() < 1e-10 && (cy - y).abs() < 1e-10,
                "{:?} beta={} k={} s={s}: closed ({cx}, {cy}) vs quadrature ({x}, {y})",
                sh.family,
                sh.beta,
                sh.k
            );
        }
        // the end-condition quantities are the chord-frame components of (x(l), y(l))
        let (xl, yl) = sh.xy(1.0).unwrap();
        let (sb, cb) = sh.beta.sin_cos();
        assert!((xl - (cb * sh.a_l + sb * sh.b_l)).abs() < 1e-12);
        assert!((yl - (sb * sh.a_l - cb * sh.b_l)).abs() < 1e-12);
    }
}

#[test]
fn end_rotations_energy_curvature_and_inflections() {
    for sh in random_shapes(300) {
        let t0 = sh.theta(0.0).unwrap();
        let tl = sh.theta(1.0).unwrap();
        assert!(
            (t0 - sh.ends.theta_0).abs() < 1e-12,
            "{:?}: {t0} vs {}",
            sh.family,
            sh.ends.theta_0
        );
        assert!(
            (tl - sh.ends.theta_l).abs() < 1e-11,
            "{:?}: {tl} vs {}",
            sh.family,
            sh.ends.theta_l
        );
        let panels = 40 + (sh.span().abs() * 4.0) as usize;
        let kappa = |s: f64| sh.curvature(s).unwrap();
        let e = integrate(&|s| 0.5 * kappa(s) * kappa(s), 1.0, panels);
        assert!(
            (e - sh.energy()).abs() < 1e-9 * (1.0 + e),
            "{:?}: {e} vs {}",
            sh.family,
            sh.energy()
        );
        // curvature = d theta / ds (central differences)
        for s in [0.1, 0.5, 0.9] {
            let h = 1e-5;
            let fd = (sh.theta(s + h).unwrap() - sh.theta(s - h).unwrap()) / (2.0 * h);
            assert!((fd - kappa(s)).abs() < 1e-6 * (1.0 + kappa(s).abs()));
        }
        // interior sign changes of the curvature = m, sign at s = 0 = p (m >= 1)
        if let Family::Inflectional { m, p } = sh.family {
            let n = 4000;
            let mut changes = 0;
            let mut prev = kappa(0.5 / n as f64);
            for i in 1..n {
                let c = kappa((i as f64 + 0.5) / n as f64);
                if c * prev < 0.0 {
                    changes += 1;
                }
                prev = c;
            }
            assert_eq!(changes, m, "{:?} beta={} eta={}", sh.family, sh.beta, sh.k);
            if m > 0 {
                let first = kappa(1e-9);
                assert_eq!(first < 0.0, p == 1, "{:?}", sh.family);
            }
        }
    }
}

#[test]
fn buckled_clamped_strip_closed_form() {
    // theta_0 = theta_l = 0: the m = 2 shapes have beta = 0, gamma l = 4 K(eta),
    // d = 2 E(eta) / K(eta) - 1 (DESIGN.md, fact 4)
    // d >= 0 needs 2 E(eta) >= K(eta), i.e. eta <~ 0.9089
    for eta in [1e-6, 0.1, 0.5, 0.7, 0.9] {
        let kk = snaprs_elliptic::ellipk(eta).unwrap();
        let ee = snaprs_elliptic::ellipe(eta).unwrap();
        let d = 2.0 * ee / kk - 1.0;
        for p in [0, 1] {
            let ends = Ends::new(d, 0.0, 0.0).unwrap();
            let sh = Shape::new(Family::Inflectional { m: 2, p }, ends, 0.0, eta).unwrap();
            let r = sh.residual();
            assert!(r[0].abs() < 1e-14 && r[1].abs() < 1e-14, "eta={eta}: {r:?}");
            assert!((sh.gamma_l() - 4.0 * kk).abs() < 1e-13 * kk);
            let (rx, ry) = sh.reactions();
            assert!((rx - 16.0 * kk * kk).abs() < 1e-12 * rx && ry.abs() < 1e-12 * rx);
        }
    }
    // d -> 1: Euler load gamma l -> 2 pi
    let sh = Shape::new(
        Family::Inflectional { m: 2, p: 0 },
        Ends::new(1.0, 0.0, 0.0).unwrap(),
        0.0,
        1e-8,
    )
    .unwrap();
    assert!((sh.gamma_l() - 2.0 * PI).abs() < 1e-12);
}

#[test]
fn outside_the_window_is_an_error() {
    let ends = Ends::new(0.5, 0.0, 2.5).unwrap();
    // eta below |sin((theta_l - beta)/2)|
    assert!(Shape::new(Family::Inflectional { m: 1, p: 0 }, ends, 0.0, 0.5).is_err());
    // beta outside [max - pi, min + pi]
    assert!(Shape::new(Family::Inflectional { m: 1, p: 0 }, ends, -1.0, 0.99).is_err());
    assert!(Shape::new(Family::NonInflectional, ends, 0.0, 1.5).is_err());
}

#[test]
fn analytic_jacobian_matches_central_differences() {
    let mut compared = 0;
    for sh in random_shapes(400) {
        let j = sh.jacobian();
        let (b, k) = (sh.beta, sh.k);
        let at = |bb: f64, kk: f64| Shape::new(sh.family, sh.ends, bb, kk).map(|s| s.residual());
        let h = 1e-6;
        // skip shapes next to the edges of their window (derivatives blow up there)
        let (Ok(rbp), Ok(rbm), Ok(rkp), Ok(rkm)) =
            (at(b + h, k), at(b - h, k), at(b, k + h), at(b, k - h))
        else {
            continue;
        };
        for i in 0..2 {
            let fd_b = (rbp[i] - rbm[i]) / (2.0 * h);
            let fd_k = (rkp[i] - rkm[i]) / (2.0 * h);
            let scale = 1.0 + j[i][0].abs() + j[i][1].abs();
            assert!(
                (fd_b - j[i][0]).abs() < 1e-5 * scale && (fd_k - j[i][1]).abs() < 1e-5 * scale,
                "{:?} beta={b} k={k} row {i}: analytic {:?} vs fd ({fd_b}, {fd_k})",
                sh.family,
                j[i]
            );
        }
        compared += 1;
    }
    assert!(compared >= 350, "only {compared} shapes compared");
}

#[test]
fn enumeration_finds_both_buckled_shapes_and_checks_out() {
    for d in [0.3, 0.6] {
        let ends = Ends::new(d, 0.0, 0.0).unwrap();
        let eqs = snaprs_elastica::equilibria(ends, 2);
        for p in [0u8, 1] {
            let hit = eqs
                .iter()
                .find(|s| s.family == Family::Inflectional { m: 2, p } && s.beta.abs() < 1e-9);
            let sh = hit.unwrap_or_else(|| panic!("d={d}: no m=2 p={p} buckled shape in {eqs:#?}"));
            let kk = snaprs_elliptic::ellipk(sh.k).unwrap();
            let ee = snaprs_elliptic::ellipe(sh.k).unwrap();
            assert!((2.0 * ee / kk - 1.0 - d).abs() < 1e-12);
        }
        for sh in &eqs {
            assert_meets_ends(sh, ends);
        }
        println!(
            "d={d}: {} equilibria: {:?}",
            eqs.len(),
            eqs.iter()
                .map(|s| (s.family, s.energy()))
                .collect::<Vec<_>>()
        );
    }
}

#[test]
fn every_enumerated_equilibrium_meets_its_end_conditions() {
    // up to d = 0.95 with large rotations: there the equilibria are tight curls with
    // 1 - eta far below 1e-16, reached through the complementary modulus
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let mut cases: Vec<Ends> = (0..4)
        .map(|_| {
            Ends::from_as(
                rng.range(0.05, 0.95),
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
            )
            .unwrap()
        })
        .collect();
    // a case the (beta, eta) parametrisation could not reach (1 - eta ~ 1e-20)
    cases.push(
        Ends::new(
            0.944_727_281_072_594_1,
            -4.449_616_363_035_633,
            -0.195_490_737_681_797,
        )
        .unwrap(),
    );
    for ends in cases {
        let eqs = snaprs_elastica::equilibria(ends, 2);
        assert!(!eqs.is_empty(), "{ends:?}: no equilibrium");
        for sh in &eqs {
            assert_meets_ends(sh, ends);
        }
    }
}

#[test]
fn large_rotations_use_the_shift_rule() {
    let base = Ends::from_as(0.6, 0.4, 0.9).unwrap();
    let far = Ends::from_as(0.6, 0.4 + 2.0 * PI * 159.0, 0.9).unwrap();
    let a = snaprs_elastica::equilibria(base, 2);
    let b = snaprs_elastica::equilibria(far, 2);
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.family, y.family);
        assert!((x.energy() - y.energy()).abs() < 1e-9 * (1.0 + x.energy()));
        assert!((y.theta(0.0).unwrap() - far.theta_0).abs() < 1e-9);
        assert!((y.theta(1.0).unwrap() - far.theta_l).abs() < 1e-9);
    }
}

#[test]
fn hard_cases_give_finite_distinct_equilibria() {
    // many-turn non-inflectional loops (theta_S = 10 pi), theta_A = +-pi, |theta_S| near
    // pi, tiny d: every equilibrium returned is finite, meets its ends, and appears once
    let cases = [
        (0.3, -10.0 * PI, 10.0 * PI),
        (0.6, PI, PI),
        (0.6, -PI, -PI),
        (0.5, -3.0, 3.1),
        (1e-3, 0.2, -0.3),
    ];
    for (d, t0, tl) in cases {
        let ends = Ends::new(d, t0, tl).unwrap();
        let eqs = snaprs_elastica::equilibria(ends, 2);
        assert!(!eqs.is_empty(), "{ends:?}");
        for (i, a) in eqs.iter().enumerate() {
            assert!(a.energy().is_finite() && a.residual().iter().all(|r| r.abs() < 1e-10));
            for b in &eqs[..i] {
                let same_shape = a.family == b.family
                    && (a.energy() - b.energy()).abs() < 1e-9 * a.energy()
                    && (a.theta(0.5).unwrap() - b.theta(0.5).unwrap()).abs() < 1e-7;
                assert!(!same_shape, "{ends:?}: duplicate {:?}", a.family);
            }
        }
    }
}

#[test]
fn psi_sin_cos_is_the_rotation_relative_to_the_force() {
    for sh in random_shapes(200) {
        for s in [0.0, 0.17, 0.5, 0.83, 1.0] {
            let psi = sh.theta(s).unwrap() - sh.beta;
            let (sp, cp) = sh.psi_sin_cos(s);
            assert!(
                (sp - psi.sin()).abs() < 1e-12 && (cp - psi.cos()).abs() < 1e-12,
                "{:?} s={s}: ({sp}, {cp}) vs {psi}",
                sh.family
            );
        }
    }
}

/// Under high tension with almost parallel clamps the resultant is within `1e-7 ..
/// 1e-14` of `beta = pi`: the reactions satisfy the balance of moments `M_l - M_0 = d R_y`
/// to the rounding of the moments (`~1e2` ulps of `gamma l` here; from the rounded `beta`, `R_y` was off by
/// `(gamma l)^2` ulps of `pi`: `~1e-3` of itself at `d = 0.99998`; the 50-digit table is
/// `tests/test_tension_reference.py`).
#[test]
fn reactions_balance_the_moments_next_to_beta_pi() {
    let mut n = 0;
    for d in [0.99, 0.9998, 0.99998] {
        for dt in [1e-3, 1e-6, 1e-8] {
            let ends = Ends::new(d, 0.5, 0.5 + dt).unwrap();
            for sh in snaprs_elastica::equilibria(ends, 2) {
                if sh.inflections() != 2 {
                    continue;
                }
                let (m0, ml) = sh.end_moments().unwrap();
                let (_, ry) = sh.reactions();
                assert!((sh.beta - PI).abs() < 2e-6, "{}", sh.beta);
                let scale = m0.abs() + ml.abs();
                assert!(
                    (ml - m0 - d * ry).abs() <= 512.0 * f64::EPSILON * scale,
                    "d={d} dt={dt}: {} vs {}",
                    ml - m0,
                    d * ry
                );
                n += 1;
            }
        }
    }
    assert_eq!(n, 18);
}
