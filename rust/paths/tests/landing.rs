//! The landing of a snap (paper Sect. 4.1, 4.5): the stable equilibrium the energy descent
//! from the critical shape reaches, polished analytically; the energy released; the snap
//! type.

use snaprs_elastica::{continued, Family, Shape};
use snaprs_paths::{
    critical_of, follow_branch, landing, mean_rotation, snap_type, End, FollowOptions, Landing,
    LandingError, LandingOptions, Path, SnapType,
};
use snaprs_stability::{judge, ScanOptions};
use std::f64::consts::PI;

mod common;
use common::Rng;

/// The critical shape where the buckled strip `p` snaps along `path`.
fn critical(path: &Path, p: u8) -> Option<Shape> {
    let start = common::buckled(path.at(0.0), p)?;
    let b = follow_branch(path, &start, FollowOptions::default()).ok()?;
    matches!(b.end, End::Snap { .. }).then_some(())?;
    critical_of(path, &b).map(|(_, s)| s)
}

/// What every landing must be: a stable equilibrium at the critical ends, of lower energy,
/// the release its energy difference, the discrete minimum `O(h^2)` from it (within
/// `20 h^2` if `moderate`: curvatures of a few `1/l`).
fn check_landing_with(crit: &Shape, l: &Landing, segments: usize, moderate: bool) {
    let s = &l.shape;
    assert_eq!(s.ends, crit.ends);
    let r = s.residual();
    assert!(r[0].abs().max(r[1].abs()) < 1e-10, "residual {r:?}");
    assert!(judge(s, ScanOptions::default()).unwrap().stable);
    assert!(s.energy() < crit.energy());
    assert!((l.energy_release - (crit.energy() - s.energy())).abs() < 1e-12);
    assert!(l.energy_release > 0.0);
    let h = 1.0 / segments as f64;
    assert!(
        !moderate || l.discretisation_error < 20.0 * h * h,
        "{} vs h^2 = {}",
        l.discretisation_error,
        h * h
    );
    assert!(l.descent_distance > 0.1, "travel {}", l.descent_distance);
    assert_eq!(l.discrete.len(), segments + 1);
    assert_eq!(l.discrete[0], crit.ends.theta_0);
    assert_eq!(l.discrete[segments], crit.ends.theta_l);
}

fn check_landing(crit: &Shape, l: &Landing, segments: usize) {
    check_landing_with(crit, l, segments, true);
}

fn opts(segments: usize, direction: i8) -> LandingOptions {
    LandingOptions {
        segments,
        direction,
        ..LandingOptions::default()
    }
}

#[test]
fn the_fold_at_theta_a_0_1_lands_on_the_other_buckled_shape() {
    // d = 0.5, theta_A = 0.1: the p = 0 shape snaps at theta_S* = 1.2903467 (a fold)
    let path = Path::from_as(&[(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]).unwrap();
    let crit = critical(&path, 0).expect("the fold");
    assert!((crit.ends.theta_s() - 1.290_346_705).abs() < 1e-8);
    let l = landing(&crit, LandingOptions::default()).unwrap();
    check_landing(&crit, &l, 128);
    // type 1: m = 2 before and after, p flipped (Sect. 4.1)
    assert_eq!(crit.family, Family::Inflectional { m: 2, p: 0 });
    assert_eq!(l.shape.family, Family::Inflectional { m: 2, p: 1 });
    assert_eq!(l.shape.p().unwrap(), 1);
    assert_eq!(snap_type(&crit, &l.shape).unwrap(), SnapType::One);
    // at a fold one side descends and the option does not matter
    assert!(!l.tie);
    let other = landing(&crit, opts(128, -l.side)).unwrap();
    assert_eq!(other.shape, l.shape);
    // by Newton from the discrete minimum (the default) or among the enumerated
    // equilibria: the same equilibrium
    assert!(l.from_newton);
    let listed = landing(
        &crit,
        LandingOptions {
            enumerate: true,
            ..LandingOptions::default()
        },
    )
    .unwrap();
    assert!(!listed.from_newton);
    assert!((listed.shape.energy() - l.shape.energy()).abs() < 1e-10);
    assert!((listed.shape.beta - l.shape.beta).abs() < 1e-9);
}

#[test]
fn the_symmetric_bifurcation_lands_on_mirror_images() {
    // theta_A = 0, d = 0.5: the symmetric p = 0 shape loses stability at theta_S* =
    // 1.4774570739; the two sides of the push are mirror images (eqn mirrorconds, Conf. b:
    // theta_A -> -theta_A maps theta(s) to -theta(l - s)), and so are their landings, of
    // equal energy
    let path = Path::from_as(&[(0.5, 0.0, 0.0), (0.5, 0.0, 1.6)]).unwrap();
    let crit = critical(&path, 0).expect("the bifurcation");
    assert!((crit.ends.theta_s() - 1.477_457_073_9).abs() < 1e-7);
    let plus = landing(&crit, opts(128, 1)).unwrap();
    let minus = landing(&crit, opts(128, -1)).unwrap();
    for l in [&plus, &minus] {
        check_landing(&crit, l, 128);
        assert!(l.tie, "both sides descend equally");
        assert_eq!(snap_type(&crit, &l.shape).unwrap(), SnapType::One);
    }
    assert_eq!((plus.side, minus.side), (1, -1));
    assert!((plus.energy_release - minus.energy_release).abs() < 1e-9);
    for i in 0..=64 {
        let s = i as f64 / 64.0;
        let (a, b) = (
            plus.shape.theta(s).unwrap(),
            minus.shape.theta(1.0 - s).unwrap(),
        );
        assert!((a + b).abs() < 1e-8, "s = {s}: {a} vs {b}");
    }
    // the descents are mirror images too (node i against node N - i)
    let n = plus.discrete.len() - 1;
    let mut apart = 0.0f64;
    for i in 0..=n {
        assert!((plus.discrete[i] + minus.discrete[n - i]).abs() < 1e-6);
        apart = apart.max((plus.discrete[i] - minus.discrete[i]).abs());
    }
    // and meet: both land on the symmetric p = 1 buckled shape (its own mirror image)
    assert!(apart < 1e-6, "{apart}");
    assert_eq!(plus.shape.family, Family::Inflectional { m: 2, p: 1 });
    assert!(mean_rotation(&plus.shape).unwrap().abs() < 1e-9);
}

#[test]
fn the_release_does_not_depend_on_the_discretisation() {
    let path = Path::from_as(&[(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]).unwrap();
    let crit = critical(&path, 0).unwrap();
    let ls: Vec<Landing> = [48, 96, 192]
        .into_iter()
        .map(|n| {
            let l = landing(&crit, opts(n, 1)).unwrap();
            check_landing(&crit, &l, n);
            l
        })
        .collect();
    for l in &ls[1..] {
        assert!((l.energy_release - ls[0].energy_release).abs() < 1e-10);
        assert_eq!(l.shape.family, ls[0].shape.family);
    }
    // the discrete release converges to it as h^2 (ratio 4 per halving of h)
    let err: Vec<f64> = ls
        .iter()
        .map(|l| (l.discrete_release - l.energy_release).abs())
        .collect();
    for w in err.windows(2) {
        let ratio = w[0] / w[1];
        assert!((3.5..4.5).contains(&ratio), "{err:?}");
    }
    for w in ls.windows(2) {
        let ratio = w[0].discretisation_error / w[1].discretisation_error;
        assert!((3.5..4.5).contains(&ratio), "ratio {ratio}");
    }
}

#[test]
fn a_type_2_snap_turns_the_strip_over() {
    // d = 0.3, theta_S = -0.5, theta_A decreasing from 0: the p = 0 shape snaps at
    // theta_A* = -5.0967 onto an m = 2 shape with the same p whose mean rotation has
    // dropped by more than pi (the 2 pi-shifted solution map, Sect. 4.1)
    let path = Path::from_as(&[(0.3, 0.0, 0.0), (0.3, 0.0, -0.5), (0.3, -6.0, -0.5)]).unwrap();
    let crit = critical(&path, 0).unwrap();
    assert!(
        (crit.ends.theta_a() + 5.0967).abs() < 1e-3,
        "{:?}",
        crit.ends
    );
    let l = landing(&crit, LandingOptions::default()).unwrap();
    check_landing(&crit, &l, 128);
    let jump = mean_rotation(&l.shape).unwrap() - mean_rotation(&crit).unwrap();
    assert!(jump < -PI, "jump {jump}");
    assert_eq!(snap_type(&crit, &l.shape).unwrap(), SnapType::Two);
    assert_eq!(crit.family, Family::Inflectional { m: 2, p: 0 });
    assert_eq!(l.shape.family, Family::Inflectional { m: 2, p: 0 });
}

#[test]
fn bad_options_are_refused() {
    let path = Path::from_as(&[(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]).unwrap();
    let crit = critical(&path, 0).unwrap();
    for o in [opts(8, 1), opts(128, 0), opts(128, 2)] {
        let e = landing(&crit, o).unwrap_err();
        assert_eq!(e, LandingError::Options);
        assert!(e.to_string().contains("segments"));
    }
}

/// The symmetric snap (`theta_A = 0`, `theta_S` increasing from 0, the buckled `p = 0`
/// start) at distance `d`: `(E_0, Delta E)`.
fn symmetric_release(d: f64) -> (f64, f64) {
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 0.0, 3.5)]).unwrap();
    let crit = critical(&path, 0).unwrap();
    let l = landing(&crit, LandingOptions::default()).unwrap();
    check_landing(&crit, &l, 128);
    assert_eq!(snap_type(&crit, &l.shape).unwrap(), SnapType::One);
    (crit.energy(), l.energy_release)
}

#[test]
fn the_energy_release_of_the_paper() {
    // Sect. 4.5: Delta E / E_0 = 0.884 at d = l/4; Delta E peaks at about 76.67 B/l near
    // d = 0.189 l
    let (e0, de) = symmetric_release(0.25);
    assert!((de / e0 - 0.884).abs() < 5e-4, "{}", de / e0);
    // "about 76.67": 76.653 here, a peak (0.189 beats 0.18 and 0.2), 0.02 % below the
    // paper's value
    let (_, de) = symmetric_release(0.189);
    assert!((de - 76.67).abs() < 0.03, "{de}");
    for d in [0.18, 0.2] {
        let (_, side) = symmetric_release(d);
        assert!(side < de - 0.1, "d = {d}: {side} vs {de}");
    }
}

/// What the landings on a set of paths showed.
#[derive(Debug, Default)]
struct Tally {
    snaps: usize,
    landed: usize,
    type1: usize,
    type2: usize,
    /// type 1 snaps that do not keep m = 2 or do not flip p, at `|theta_A*| <= pi` and
    /// beyond (the grey region of the maps, eqn `shiftingrule`)
    type1_exceptions: Vec<String>,
    type1_exceptions_grey: Vec<String>,
    failures: Vec<String>,
    /// failures at critical shapes next to the separatrix or with a tight loop (`v > 3`)
    failures_looped: usize,
    /// landings where the default polish (Newton first) finds another equilibrium than
    /// the enumeration, or none
    newton_disagrees: Vec<String>,
    newton_fails: Vec<String>,
}

/// Follows the buckled shapes along `paths`, lands every snap, prints one row per snap:
/// `d, theta_A*, theta_S*, critical (m, p), landing (m, p), mean-rotation jump, Delta E,
/// type`.
fn survey(paths: &[Path]) -> Tally {
    let mut t = Tally::default();
    for path in paths {
        for p in [0, 1] {
            let Some(crit) = critical(path, p) else {
                continue;
            };
            t.snaps += 1;
            let e = crit.ends;
            let row = format!(
                "d={:.4} theta_A*={:+.5} theta_S*={:+.5} crit (m={}, p={}, v={:.2})",
                e.d,
                e.theta_a(),
                e.theta_s(),
                crit.inflections(),
                crit.p().unwrap(),
                crit.v
            );
            let listed = LandingOptions {
                enumerate: true,
                ..LandingOptions::default()
            };
            match landing(&crit, listed) {
                Ok(l) => {
                    check_landing_with(&crit, &l, 128, false);
                    t.landed += 1;
                    let fast = landing(&crit, LandingOptions::default());
                    match fast {
                        Ok(f) => {
                            if (f.shape.energy() - l.shape.energy()).abs() > 1e-9
                                || f.shape.family != l.shape.family
                            {
                                t.newton_disagrees.push(format!("{row}: {:?}", f.shape));
                            }
                        }
                        Err(e) => t.newton_fails.push(format!("{row}: {e}")),
                    }
                    let jump = mean_rotation(&l.shape).unwrap() - mean_rotation(&crit).unwrap();
                    let ty = snap_type(&crit, &l.shape).unwrap();
                    let (m, lp) = (l.shape.inflections(), l.shape.p().unwrap());
                    let mid = l.shape.theta(0.5).unwrap() - crit.theta(0.5).unwrap();
                    let line = format!(
                        "{row} -> landing (m={m}, p={lp}) jump={jump:+.4} mid={mid:+.4} \
                         dE={:.4} {ty:?}{}",
                        l.energy_release,
                        if l.from_newton { " (Newton)" } else { "" }
                    );
                    println!("{line}");
                    match ty {
                        SnapType::One => {
                            t.type1 += 1;
                            let kept = crit.inflections() == 2 && m == 2 && lp != crit.p().unwrap();
                            if !kept && e.theta_a().abs() <= PI {
                                t.type1_exceptions.push(line);
                            } else if !kept {
                                t.type1_exceptions_grey.push(line);
                            }
                        }
                        SnapType::Two => t.type2 += 1,
                    }
                }
                Err(err) => {
                    let line = format!("{row} -> {err}");
                    println!("{line}");
                    if crit.v > 3.0 {
                        t.failures_looped += 1;
                    }
                    t.failures.push(line);
                }
            }
        }
    }
    println!(
        "{} snaps, {} landed: {} type 1 ({} + {} beyond |theta_A| = pi not m = 2 with p \
         flipped), {} type 2; {} failed ({} at critical shapes with v > 3)",
        t.snaps,
        t.landed,
        t.type1,
        t.type1_exceptions.len(),
        t.type1_exceptions_grey.len(),
        t.type2,
        t.failures.len(),
        t.failures_looped
    );
    for l in t.type1_exceptions.iter().chain(&t.type1_exceptions_grey) {
        println!("type 1 exception: {l}");
    }
    t
}

/// Random straight paths `theta_S: 0 -> 2.8` at fixed `d`, `theta_A`, and paths into the
/// type 2 region (`theta_S` held, `|theta_A|` growing past pi):
/// `cargo test --release -p snaprs-paths --test landing -- --ignored --nocapture`.
#[test]
#[ignore]
fn snap_types_on_random_paths() {
    let mut rng = Rng(0x1a4d);
    let mut paths = Vec::new();
    for _ in 0..60 {
        let d = rng.uniform(0.1, 0.9);
        let ta = rng.uniform(-PI, PI);
        paths.push(Path::from_as(&[(d, ta, 0.0), (d, ta, 2.8)]).unwrap());
    }
    for _ in 0..40 {
        let d = rng.uniform(0.1, 0.9);
        let ts = rng.uniform(-1.0, 1.0);
        let sign = if rng.uniform(0.0, 1.0) < 0.5 {
            -1.0
        } else {
            1.0
        };
        paths
            .push(Path::from_as(&[(d, 0.0, 0.0), (d, 0.0, ts), (d, sign * 2.0 * PI, ts)]).unwrap());
    }
    let t = survey(&paths);
    assert!(t.landed >= 80, "{t:?}");
    assert!(t.type1 >= 50 && t.type2 >= 15, "{t:?}");
    // the paper (Sect. 4.1): type 1 keeps m = 2 and flips p, everywhere (the two small
    // snaps at d ~ 0.1, theta_A* ~ -3.23, with a mean-rotation jump ~ -1.9, are type 2:
    // they keep p)
    assert!(t.type1_exceptions.is_empty(), "{:?}", t.type1_exceptions);
    assert!(
        t.type1_exceptions_grey.is_empty(),
        "{:?}",
        t.type1_exceptions_grey
    );
    // where no landing is found the critical shape sits next to the separatrix (a branch
    // end of the continuation, not a snap: the shape is still stable) or has a tight loop
    assert_eq!(t.failures_looped, t.failures.len(), "{:?}", t.failures);
    // the polish by Newton alone finds the same landings, or none (never another)
    println!("Newton alone found none for: {:?}", t.newton_fails);
    assert!(t.newton_disagrees.is_empty(), "{:?}", t.newton_disagrees);
    assert!(
        t.newton_fails.len() <= t.landed / 10,
        "{:?}",
        t.newton_fails
    );
}

/// The critical shapes (solved directly) of the snaps of the buckled start `p` followed
/// along the ray from the origin towards `6 (cos ang, sin ang)` in `(theta_A, theta_S)`
/// at `d`, with the path and `tau*`.
fn ray_snaps(d: f64, ang: f64, p: u8) -> (Path, Vec<(f64, Shape)>) {
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 6.0 * ang.cos(), 6.0 * ang.sin())]).unwrap();
    let r = common::follow_buckled(&path, p);
    let crits = r.snaps.iter().filter_map(|s| s.critical).collect();
    (path, crits)
}

/// The landing of the descent at the ends `eps` further along `path` than the critical
/// point `tc` (where the discrete strip is past its fold), from the critical shape,
/// continued back to the critical ends (`follow`'s fallback before the forced escape).
fn landed_beyond(path: &Path, tc: f64, crit: &Shape, eps: f64) -> Shape {
    let mut pushed = *crit;
    pushed.ends = path.at(tc + eps);
    let l = landing(&pushed, LandingOptions::default()).unwrap();
    assert_eq!(l.force, 0.0, "a push escapes there");
    continued(&l.shape, crit.ends, 2).unwrap()
}

#[test]
fn a_tight_loop_whose_discrete_fold_lies_beyond_lands_by_a_forced_escape() {
    // d = 0.684, the ray towards theta_A = 6 cos(-3.0985) (p = 0): the type 2 snap at a
    // loop (m = 1, v ~ 7.1, theta_A* = -5.99) whose discrete fold lies beyond the exact one
    // (every push falls back to a discrete minimum O(h) from the critical shape, on strips
    // of 128 to 2048 segments); a generalised force along the mode pushes it past
    let (path, snaps) = ray_snaps(0.684333, -3.098518, 0);
    let (tc, crit) = snaps.last().unwrap();
    assert_eq!(crit.inflections(), 1);
    assert!(crit.v > 5.0 && (crit.ends.theta_a() + 5.9915).abs() < 1e-3);
    let l = landing(crit, LandingOptions::default()).unwrap();
    check_landing_with(crit, &l, l.segments, false);
    assert!(l.force > 0.0, "a forced escape");
    assert_eq!(snap_type(crit, &l.shape).unwrap(), SnapType::Two);
    // the same state as the descent a step further along the path (where the discrete
    // strip is past its fold), continued back
    let back = landed_beyond(&path, *tc, crit, 1e-4);
    assert!((back.energy() - l.shape.energy()).abs() < 1e-9);
    assert_eq!(back.family, l.shape.family);
    // and the descent's: the discrete minimum within O(h^2) of it, four times nearer on a
    // strip twice as fine
    let fine = landing(crit, opts(2 * l.segments, 1)).unwrap();
    assert!((fine.shape.energy() - l.shape.energy()).abs() < 1e-9);
    let ratio = l.discretisation_error / fine.discretisation_error;
    assert!((3.0..5.0).contains(&ratio), "{ratio}");
}

#[test]
fn loop_snaps_at_d_0_6_land_alone() {
    // d = 0.60 and 0.62, rays from the buckled p = 0 start: the strip snaps at a loop
    // (m = 1, v ~ 4.1 and 4.6, type 2 at |theta_A*| > pi) whose discrete fold lies just
    // beyond the exact one; the landing alone (without follow's step past the critical
    // point) escapes by a small force and finds the landing of that step
    for (d, ang, theta_a, release) in [
        (0.600137, 0.349565, 4.38016, 63.3771),
        (0.623999, -2.815605, -4.50777, 76.1924),
    ] {
        let (path, snaps) = ray_snaps(d, ang, 0);
        let (tc, crit) = snaps.last().unwrap();
        assert_eq!(crit.inflections(), 1);
        assert!((crit.ends.theta_a() - theta_a).abs() < 1e-4);
        let l = landing(crit, LandingOptions::default()).unwrap();
        check_landing_with(crit, &l, l.segments, false);
        assert!(l.force > 0.0 && l.force <= 0.01, "{}", l.force);
        assert_eq!(snap_type(crit, &l.shape).unwrap(), SnapType::Two);
        let back = landed_beyond(&path, *tc, crit, 1e-4);
        assert!((back.energy() - l.shape.energy()).abs() < 1e-9);
        assert!(
            (l.energy_release - release).abs() < 1e-3,
            "{}",
            l.energy_release
        );
    }
}
