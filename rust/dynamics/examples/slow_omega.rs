//! The slow-`Omega` study of Sim. I (paper Sect. 5.2; docs/dynamics.md): the first
//! quarter of the cycle, `theta_S` from 0 to `ts_end` at rate `Omega / T`, and the first
//! upward crossing of several kinetic energy levels (the snap at 0.5 B/l, lower ones for
//! the onset), against the quasi-static fold.
//! `cargo run --release -p snaprs-dynamics --example slow_omega -- d omega ts_end
//!  [elements dt tol rho_inf newton_tol]`

use snaprs_dynamics::{simulate, Effects, Keyframes, Options, Rayleigh};
use snaprs_paths::{buckled_at_start, FollowOptions, LandingOptions, Path};
use std::f64::consts::PI;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let arg = |i: usize, d: f64| a.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (d, om, ts_end) = (arg(1, 0.4), arg(2, 0.01), arg(3, 0.9));
    let defaults = Options::default();
    let opts = Options {
        elements: arg(4, 100.0) as usize,
        dt: arg(5, defaults.dt),
        tolerance: arg(6, defaults.tolerance),
        rho_inf: arg(7, defaults.rho_inf),
        newton_tolerance: arg(8, defaults.newton_tolerance),
        ..defaults
    };
    let ta = 0.16 * PI;
    let kf = Keyframes::new(
        vec![0.0, ts_end / om],
        vec![d; 2],
        vec![ta, ta - ts_end],
        vec![ta, ta + ts_end],
    )
    .unwrap();
    let path = Path::from_as(&[(d, ta, 0.0), (d, ta, 0.1)]).unwrap();
    let st = buckled_at_start(
        &path,
        0,
        FollowOptions::default(),
        LandingOptions::default(),
    )
    .unwrap();
    let eff = Effects {
        damping: Some(Rayleigh {
            mass: 8.25e-3,
            stiffness: 6.06e-3,
        }),
        axial_stiffness: Some(1e6),
        gravity: None,
        contact: None,
    };
    let t0 = std::time::Instant::now();
    let h = simulate(&kf, &st.shape, &eff, &opts, &mut |_| true).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    print!(
        "d={d} Omega={om} N={} dt={} tol={:e} rho_inf={} newton={:e} wall={wall:.1}s steps={} snap_theta_S=",
        opts.elements, opts.dt, opts.tolerance, opts.rho_inf, opts.newton_tolerance, h.steps
    );
    match h.snap {
        Some(s) => print!("{:.7}", s.theta_s),
        None => print!("none"),
    }
    // the first upward crossing of each level, interpolated between the recorded steps
    for level in [0.5, 0.05, 5e-3, 5e-4, 5e-5] {
        let i = h.kinetic.iter().position(|&k| k > level);
        let ts = i.filter(|&i| i > 0).map(|i| {
            let w = (level - h.kinetic[i - 1]) / (h.kinetic[i] - h.kinetic[i - 1]);
            let t = h.t[i - 1] + w * (h.t[i] - h.t[i - 1]);
            om * t
        });
        match ts {
            Some(x) => print!(" ke>{level:e}:{x:.7}"),
            None => print!(" ke>{level:e}:none"),
        }
    }
    let kmin = h.kinetic[1..].iter().fold(f64::INFINITY, |m, &k| m.min(k));
    println!(" ke_min={kmin:.2e} ke_at_start={:.2e}", h.kinetic[0]);
}
