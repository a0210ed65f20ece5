//! The eigenfunction at zeta = 1 of one equilibrium by the uniform grid's shooting (det A
//! null vector) and by the graded grid's counting form, with the curvature, on a few
//! points: `cargo run --release -p snaprs-stability --example modes -- d theta_A theta_S index`.
use snaprs_elastica::{equilibria, Ends};
use snaprs_stability::detscan::integrate;
use snaprs_stability::graded::{eigenfunction, eigenvalues_below};
use snaprs_stability::Profile;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let ends = Ends::from_as(a[0], a[1], a[2]).unwrap();
    let sh = equilibria(ends, 2)[a[3] as usize];
    println!("{:?} gl={}", sh.family, sh.gamma_l());
    let p = Profile::new(&sh, Some(8192)).unwrap();
    let zeta = a.get(4).copied().unwrap_or(1.0);
    let it = integrate(&p, zeta, true);
    let nodes: Vec<f64> = (0..=8192).map(|i| i as f64 / 8192.0).collect();
    let pu = Profile::at_nodes(&sh, nodes).unwrap();
    let mut ev = 0;
    let zs = eigenvalues_below(&pu, 1.01, &mut ev).unwrap();
    println!("FE eigenvalues below 1.01 (uniform 8192): {zs:?}");
    let zfe = zs
        .iter()
        .copied()
        .min_by(|x, y| (x - 1.0).abs().total_cmp(&(y - 1.0).abs()))
        .unwrap();
    let fe = eigenfunction(&pu, zfe).unwrap();
    let fetop = fe.iter().fold(0.0f64, |m, x| m.max(x.abs()));

    let m = it.a;
    let cross = |r: [f64; 3], s: [f64; 3]| {
        [
            r[1] * s[2] - r[2] * s[1],
            r[2] * s[0] - r[0] * s[2],
            r[0] * s[1] - r[1] * s[0],
        ]
    };
    let nrm = |v: [f64; 3]| v.iter().map(|x| x * x).sum::<f64>();
    let c = [cross(m[0], m[1]), cross(m[0], m[2]), cross(m[1], m[2])]
        .into_iter()
        .max_by(|x, y| nrm(*x).total_cmp(&nrm(*y)))
        .unwrap();
    let ps = it.paths.unwrap();
    let phi: Vec<f64> = (0..=p.n)
        .map(|i| c[0] * ps[0][i] + c[1] * ps[1][i] + c[2] * ps[2][i])
        .collect();
    let top = phi.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    println!("A(1) rows {:?}", m);
    for k in 0..=64 {
        let i = k * p.n / 64;
        let s = i as f64 / p.n as f64;
        println!(
            "s={s:.4} kappa={:+.3e} phi_shoot={:+.4e} phi_fe={:+.4e}",
            sh.curvature(s).unwrap(),
            phi[i] / top,
            fe[i] / fetop
        );
    }
}
