//! Sim. I of the paper (Sect. 5.2) at one `d` and `Omega`: timing and the snap.
//! `cargo run --release -p snaprs-dynamics --example sim_one -- 0.4 0.1 [elements] [dt] [tol] [fixed]`

use snaprs_dynamics::{simulate, Effects, Keyframes, Options, Rayleigh};
use snaprs_paths::{buckled_at_start, FollowOptions, LandingOptions, Path};
use std::f64::consts::PI;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let arg = |i: usize, d: f64| a.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (d, om) = (arg(1, 0.4), arg(2, 0.1));
    let n = arg(3, 100.0) as usize;
    let ta = 0.16 * PI;
    let tr = PI / (2.0 * om);
    let ts = [0.0, PI / 2.0, -PI / 2.0, 0.0];
    let kf = Keyframes::new(
        vec![0.0, tr, 3.0 * tr, 4.0 * tr],
        vec![d; 4],
        ts.iter().map(|s| ta - s).collect(),
        ts.iter().map(|s| ta + s).collect(),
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
    let mut opts = Options {
        elements: n,
        ..Options::default()
    };
    opts.dt = arg(4, opts.dt);
    opts.tolerance = arg(5, opts.tolerance);
    opts.adaptive = a.get(6).is_none();
    let t0 = std::time::Instant::now();
    let h = simulate(&kf, &st.shape, &eff, &opts, &mut |_| true).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    let bal = h.balance_error();
    let maxbal = bal.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let maxw = h.work.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    println!(
        "d={d} Omega={om} N={n} wall={wall:.2}s steps={} rejected={} newton={} start_its={} dt_min={:.2e}",
        h.steps, h.rejected, h.newton_iterations, h.start_iterations, h.dt_min
    );
    println!(
        "M_l(0)={:.8} vs exact {:.8}",
        h.m_l[0],
        st.shape.end_moments().unwrap().1
    );
    println!(
        "balance max={maxbal:.3e} (max |work| {maxw:.3e}, dissipated {:.4e})",
        h.dissipated.last().unwrap()
    );
    for s in &h.snaps {
        println!(
            "snap t={:.6} theta_S={:.6} kinetic={:.4} step={}",
            s.t, s.theta_s, s.kinetic, s.step
        );
    }
    if h.snaps.is_empty() {
        println!("no snap");
    }
}
