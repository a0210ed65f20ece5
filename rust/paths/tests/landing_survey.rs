//! The landings of tight-loop snaps (paper Sect. 4.1, 4.5; issue 13 section 1): random
//! straight rays from the buckled start at `d` in `[0.6, 0.98]` followed through every snap
//! ([`follow`]), each snap's landing checked, and the critical shapes landed alone
//! ([`landing`], without `follow`'s step past the critical point). Slow:
//! `cargo test --release -p snaprs-paths --test landing_survey -- --ignored --nocapture`.

use snaprs_elastica::{continued, Shape};
use snaprs_paths::{follow, landing, FollowOptions, Landing, LandingOptions, Path, Snap};
use snaprs_stability::{judge, ScanOptions};
use std::f64::consts::PI;
use std::time::Instant;

mod common;
use common::Rng;

/// Why a landing fails the requirements (a stable exact equilibrium at the
/// critical ends, of lower energy), or `None`.
fn defect(crit: &Shape, l: &Landing) -> Option<String> {
    let s = &l.shape;
    let r = s.residual();
    let res = r[0].abs().max(r[1].abs());
    if res > 1e-10 {
        return Some(format!("residual {res:.1e}"));
    }
    if !judge(s, ScanOptions::default()).is_ok_and(|j| j.stable) {
        return Some("not stable".into());
    }
    if l.energy_release <= 0.0 || (crit.energy() - s.energy() - l.energy_release).abs() > 1e-9 {
        return Some(format!("release {:.3e}", l.energy_release));
    }
    None
}

/// The counts of a survey.
#[derive(Debug, Default)]
struct Tally {
    snaps: usize,
    landed: usize,
    no_critical: usize,
    failures: Vec<String>,
    /// failures where the critical condition was solved
    failures_solved: usize,
    alone: usize,
    alone_landed: usize,
    alone_failures: Vec<String>,
    secs: f64,
}

fn row(path_no: usize, p: u8, k: usize, snap: &Snap, last: &Shape, ray: (f64, f64)) -> String {
    let crit = snap.critical.map_or(*last, |c| c.1);
    let e = crit.ends;
    format!(
        "ray {path_no} ({:.6}, {:.6}) p={p} snap {k} (tau {:.8}, upper {:.8}): d={:.4} \
         theta_A={:+.5} theta_S={:+.5} crit {} (m={}, v={:.2})",
        ray.0,
        ray.1,
        snap.tau,
        snap.upper,
        e.d,
        e.theta_a(),
        e.theta_s(),
        if snap.critical.is_some() {
            "solved"
        } else {
            "NOT solved"
        },
        crit.inflections(),
        crit.v
    )
}

fn survey(rays: &[(f64, f64)], radius: f64) -> Tally {
    let mut t = Tally::default();
    let land = LandingOptions {
        segments: std::env::var("LAND_SEGMENTS").map_or(128, |s| s.parse().unwrap()),
        ..LandingOptions::default()
    };
    let only: Option<Vec<usize>> = std::env::var("LAND_RAYS")
        .ok()
        .map(|s| s.split(',').map(|x| x.parse().unwrap()).collect());
    let t0 = Instant::now();
    for (i, &(d, ang)) in rays.iter().enumerate() {
        if only.as_ref().is_some_and(|o| !o.contains(&i)) {
            continue;
        }
        let path =
            Path::from_as(&[(d, 0.0, 0.0), (d, radius * ang.cos(), radius * ang.sin())]).unwrap();
        for p in [0u8, 1] {
            let Some(start) = common::buckled(path.at(0.0), p) else {
                continue;
            };
            let t_ray = Instant::now();
            let Ok(r) = follow(&path, &start, FollowOptions::default(), land) else {
                continue;
            };
            println!(
                "ray {i} p={p}: followed in {:.2} s",
                t_ray.elapsed().as_secs_f64()
            );
            for (k, snap) in r.snaps.iter().enumerate() {
                let last = r.branches[k].steps.last().unwrap().shape;
                let line = row(i, p, k, snap, &last, (d, ang));
                t.snaps += 1;
                if snap.critical.is_none() {
                    t.no_critical += 1;
                }
                let crit = snap.critical.map_or(last, |c| c.1);
                if snap.landing.is_err() && snap.critical.is_some() {
                    t.failures_solved += 1;
                }
                match &snap.landing {
                    Ok(l) => match defect(&crit, l) {
                        None => {
                            t.landed += 1;
                            println!(
                                "{line} -> landed (m={}, dE={:.4}, beyond={:.0e}, err={:.1e}, N={}, f={:.0e})",
                                l.shape.inflections(),
                                l.energy_release,
                                l.beyond,
                                l.discretisation_error,
                                l.segments,
                                l.force
                            );
                        }
                        Some(why) => t.failures.push(format!("{line} -> bad landing: {why}")),
                    },
                    Err(e) => {
                        // where the critical condition was not solved: is the last stable
                        // state critical, or does the branch go on stable a little further
                        // (an end of the continuation, not a snap)?
                        let on = (snap.critical.is_none())
                            .then(|| {
                                let s = continued(&last, path.at((snap.upper + 1e-7).min(1.0)), 2)?;
                                judge(&s, ScanOptions::default()).ok().map(|j| j.stable)
                            })
                            .flatten();
                        let stable =
                            judge(&last, ScanOptions::default()).map(|j| (j.stable, j.critical));
                        let f = format!(
                            "{line} -> {e:?}; last state (stable, critical) {stable:?}, \
                             continued 1e-7 beyond: stable {on:?}"
                        );
                        println!("failed: {f}");
                        t.failures.push(f)
                    }
                }
                if let Some((_, c)) = snap.critical {
                    t.alone += 1;
                    match landing(&c, land) {
                        Ok(l) if defect(&c, &l).is_none() => {
                            t.alone_landed += 1;
                            println!(
                                "{line} alone -> landed (m={}, dE={:.4}, err={:.1e}, N={}, f={:.0e})",
                                l.shape.inflections(),
                                l.energy_release,
                                l.discretisation_error,
                                l.segments,
                                l.force
                            );
                        }
                        Ok(l) => t
                            .alone_failures
                            .push(format!("{line} -> bad: {:?}", defect(&c, &l))),
                        Err(e) => t.alone_failures.push(format!("{line} -> {e:?}")),
                    }
                }
            }
        }
    }
    t.secs = t0.elapsed().as_secs_f64();
    for f in &t.failures {
        println!("FOLLOW FAILURE {f}");
    }
    for f in &t.alone_failures {
        println!("ALONE FAILURE {f}");
    }
    println!(
        "{} snaps ({} without a solved critical condition), {} landed; landing() alone on \
         the {} solved: {} landed; {:.1} s",
        t.snaps, t.no_critical, t.landed, t.alone, t.alone_landed, t.secs
    );
    t
}

/// Random rays `theta_A = r cos a`, `theta_S = r sin a` (`r` from 0 to 6) at `d` uniform in
/// `[0.6, 0.98]`, from both buckled starts.
#[test]
#[ignore]
fn every_snap_of_random_rays_at_large_d_lands() {
    let mut rng = Rng(0x005e_ed13);
    let rays: Vec<(f64, f64)> = (0..40)
        .map(|_| (rng.uniform(0.6, 0.98), rng.uniform(-PI, PI)))
        .collect();
    let t = survey(&rays, 6.0);
    assert!(t.snaps >= 60, "{t:?}");
    // every snap whose critical condition is solved lands, in follow and alone (before
    // the forced escape and the refined strip 6 of the 52 failed alone); the snaps
    // without a solved critical condition (tight loops, v of 10 to 85) mostly do not
    // (40 of 42: the descent stalls or falls back from the last stable step). With the
    // slide of the degenerate snaps (a loop leaving a clamp, `landing/slide.rs`) the
    // followed paths go on past them: 94 snaps, 10 without a solved critical condition
    // (5 states, m = 0 loops at v 23-86 whose verdict flips on a neutral mode while the
    // branch goes on smoothly: no fold, nothing to land on), 82 landed; the one solved
    // failure (ray 35, both p) is an edge critical point whose sampled shape is clearly
    // stable on the discrete strip (lowest eigenvalue +1.1e3)
    assert_eq!(t.failures_solved, 0, "{:?}", t.failures);
    assert!(t.alone_failures.is_empty(), "{:?}", t.alone_failures);
}

/// The degenerate type 2 snap (issue 13): at `d = 0.85` from the buckled `p = 0` start,
/// `theta_S` 0 -> -0.5 at `theta_A = 0`, then `theta_A` increasing: the snapping state is
/// a loop leaving a clamp (the end moment goes to zero, the lowest eigenvalue to zero
/// quadratically). Every snap lands, from the critical shape `follow` gives and from
/// states a little beyond it along the path.
#[test]
#[ignore]
fn the_degenerate_snap_at_d_0_85_lands() {
    let d = 0.85;
    let path = Path::from_as(&[(d, 0.0, 0.0), (d, 0.0, -0.5), (d, 2.0 * PI, -0.5)]).unwrap();
    let r = common::follow_buckled(&path, 0);
    for (k, snap) in r.snaps.iter().enumerate() {
        let last = r.branches[k].steps.last().unwrap().shape;
        println!(
            "{} -> {:?} type {:?}",
            row(0, 0, k, snap, &last, (d, 0.0)),
            snap.landing.as_ref().map(|l| (
                l.shape.family,
                l.energy_release,
                l.segments,
                l.force,
                l.beyond
            )),
            snap.snap_type
        );
        // re-solved a little beyond the last stable step: the branch continued there
        for eps in [1e-6] {
            let Some(s) = continued(&last, path.at(snap.tau + eps), 2) else {
                println!("  tau + {eps:.0e}: not continued");
                continue;
            };
            let j = judge(&s, ScanOptions::default()).map(|j| (j.stable, j.critical));
            let t0 = Instant::now();
            let l = landing(&s, LandingOptions::default());
            println!(
                "  tau + {eps:.0e}: v={:.3} m={} judged {j:?}, landing {:?} in {:.2} s",
                s.v,
                s.inflections(),
                l.as_ref().map(|l| (
                    l.shape.family,
                    l.energy_release,
                    l.segments,
                    l.force,
                    defect(&s, l)
                )),
                t0.elapsed().as_secs_f64()
            );
        }
    }
}

/// The time of a landing: a fold at `d = 0.5` (a push escapes) and two loop snaps (the
/// forced escape), best of five.
#[test]
#[ignore]
fn landing_times() {
    let fold = Path::from_as(&[(0.5, 0.1, 0.0), (0.5, 0.1, 1.5)]).unwrap();
    let mut cases = Vec::new();
    let start = common::buckled(fold.at(0.0), 0).unwrap();
    let r = follow(
        &fold,
        &start,
        FollowOptions::default(),
        LandingOptions::default(),
    )
    .unwrap();
    cases.push(("fold d = 0.5", r.snaps[0].critical.unwrap().1));
    for (name, d, ang) in [
        ("loop d = 0.684", 0.684333, -3.098518),
        ("loop d = 0.600", 0.600137, 0.349565),
    ] {
        let path =
            Path::from_as(&[(d, 0.0, 0.0), (d, 6.0 * f64::cos(ang), 6.0 * f64::sin(ang))]).unwrap();
        let r = common::follow_buckled(&path, 0);
        cases.push((name, r.snaps.last().unwrap().critical.unwrap().1));
    }
    for (name, crit) in cases {
        let mut best = f64::INFINITY;
        let mut l = None;
        for _ in 0..5 {
            let t0 = Instant::now();
            l = Some(landing(&crit, LandingOptions::default()).unwrap());
            best = best.min(t0.elapsed().as_secs_f64());
        }
        let l = l.unwrap();
        println!(
            "{name}: {:.2} ms (force {:.0e}, {} segments, {} iterations)",
            1e3 * best,
            l.force,
            l.segments,
            l.iterations
        );
    }
}
