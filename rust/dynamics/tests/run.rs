//! Whole runs on short pieces of the paper's Sim. I (Sect. 5.2) with few elements (the
//! suite runs in debug builds too): the static limit, the energy balance through a snap,
//! effects that add nothing when not named, cancelling.

use snaprs_dynamics::{simulate, DynamicsError, Effects, Keyframes, Options, Rayleigh};
use snaprs_paths::{buckled_at_start, FollowOptions, LandingOptions, Path};
use std::f64::consts::PI;

const TA: f64 = 0.16 * PI;

fn start(d: f64, ts: f64) -> snaprs_elastica::Shape {
    let path = Path::from_as(&[(d, TA, ts), (d, TA, ts + 0.01)]).unwrap();
    buckled_at_start(
        &path,
        0,
        FollowOptions::default(),
        LandingOptions::default(),
    )
    .unwrap()
    .shape
}

fn paper() -> Effects {
    Effects {
        damping: Some(Rayleigh {
            mass: 8.25e-3,
            stiffness: 6.06e-3,
        }),
        axial_stiffness: Some(1e6),
        gravity: None,
        contact: None,
    }
}

fn ramp(d: f64, ts0: f64, ts1: f64, duration: f64) -> Keyframes {
    Keyframes::new(
        vec![0.0, duration],
        vec![d, d],
        vec![TA - ts0, TA - ts1],
        vec![TA + ts0, TA + ts1],
    )
    .unwrap()
}

/// Held still, the rod stays at rest at its discrete equilibrium, within the h^2 error of
/// the exact end moments.
#[test]
fn held_still_stays_at_the_equilibrium() {
    let sh = start(0.4, 0.3);
    let kf = ramp(0.4, 0.3, 0.3, 2.0);
    let opts = Options {
        elements: 40,
        ..Options::default()
    };
    let h = simulate(&kf, &sh, &paper(), &opts, &mut |_| true).unwrap();
    let (m0, ml) = sh.end_moments().unwrap();
    assert!(h.kinetic.iter().all(|&k| k < 1e-14));
    let last = h.t.len() - 1;
    assert!((h.m_l[last] - h.m_l[0]).abs() < 1e-9);
    // O(h^2) with h = 1/40: 1.6e-2 relative at most
    assert!(
        (h.m_l[last] - ml).abs() < 1.6e-2 * ml.abs(),
        "{} vs {ml}",
        h.m_l[last]
    );
    assert!((h.m_0[last] - m0).abs() < 1.6e-2 * m0.abs());
}

/// Through the snap of Sim. I at Omega = 1 (theta_S from 0.8 to 1.1, the quasi-static
/// snap at 0.845): kinetic energy
/// appears, and elastic + kinetic + dissipated - work stays put to 1 % of the work.
#[test]
fn energy_balance_through_a_snap() {
    let sh = start(0.4, 0.8);
    let kf = ramp(0.4, 0.8, 1.1, 0.3);
    let opts = Options {
        elements: 30,
        ..Options::default()
    };
    let h = simulate(&kf, &sh, &paper(), &opts, &mut |_| true).unwrap();
    assert!(h.snap.is_some(), "no snap");
    let bal = h.balance_error();
    let worst = bal.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let work = h.work.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(worst < 1e-2 * work, "balance {worst} vs work {work}");
}

/// Without damping nothing is dissipated; gravity named with zero weight gives the same
/// bits as no gravity.
#[test]
fn effects_off_add_nothing() {
    let sh = start(0.4, 0.0);
    let kf = ramp(0.4, 0.0, 0.1, 0.5);
    let opts = Options {
        elements: 20,
        ..Options::default()
    };
    let bare = simulate(&kf, &sh, &Effects::default(), &opts, &mut |_| true).unwrap();
    assert!(bare.dissipated.iter().all(|&x| x == 0.0));
    let a = simulate(&kf, &sh, &paper(), &opts, &mut |_| true).unwrap();
    let zero_g = Effects {
        gravity: Some([0.0, 0.0]),
        ..paper()
    };
    let b = simulate(&kf, &sh, &zero_g, &opts, &mut |_| true).unwrap();
    assert_eq!(a.m_l, b.m_l);
    assert_eq!(a.work, b.work);
    assert_eq!(a.t, b.t);
}

#[test]
fn cancel_stops_the_run() {
    let sh = start(0.4, 0.0);
    let kf = ramp(0.4, 0.0, 0.1, 5.0);
    let opts = Options {
        elements: 10,
        ..Options::default()
    };
    let mut n = 0;
    let r = simulate(&kf, &sh, &paper(), &opts, &mut |_| {
        n += 1;
        n < 3
    });
    assert_eq!(r, Err(DynamicsError::Cancelled));
}

/// A ramp through the first snap of Sim. I and back through the second (theta_S
/// 0.8 -> 1.2 -> -1.2; 10 elements and a loose local error, whose folds lie some 10 %
/// past the exact ones): both
/// found at the rod's steps, the first also as `snap`, the same with any sampling, and
/// only one without the re-arm rule.
#[test]
fn both_snaps_of_a_cycle_at_the_steps() {
    let sh = start(0.4, 0.8);
    let kf = Keyframes::new(
        vec![0.0, 0.4, 3.6],
        vec![0.4; 3],
        vec![TA - 0.8, TA - 1.2, TA + 1.2],
        vec![TA + 0.8, TA + 1.2, TA - 1.2],
    )
    .unwrap();
    let opts = Options {
        elements: 10,
        tolerance: 1e-4,
        ..Options::default()
    };
    let h = simulate(&kf, &sh, &paper(), &opts, &mut |_| true).unwrap();
    assert_eq!(h.snaps.len(), 2, "{:?}", h.snaps);
    assert_eq!(h.snap, Some(h.snaps[0]));
    let (a, b) = (h.snaps[0], h.snaps[1]);
    assert!(a.theta_s > 0.845 && b.theta_s < -0.845, "{a:?} {b:?}");
    assert!(a.step < b.step && a.kinetic > 0.5 && b.kinetic > 0.5);
    let sampled = Options {
        sample_every: Some(0.3),
        ..opts.clone()
    };
    let hs = simulate(&kf, &sh, &paper(), &sampled, &mut |_| true).unwrap();
    assert_eq!(hs.snaps, h.snaps);
    assert!(hs.t.len() < h.t.len() / 10);
    let once = Options {
        snap_rearm: None,
        ..opts
    };
    let h1 = simulate(&kf, &sh, &paper(), &once, &mut |_| true).unwrap();
    assert_eq!(h1.snaps, vec![a]);
}
