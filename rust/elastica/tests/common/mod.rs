//! Helpers shared by the elastica test files: Gauss-Legendre quadrature (uniform and
//! graded towards the ends, for boundary layers), a small deterministic generator, and
//! the independent check of an equilibrium's end conditions.
#![allow(dead_code)]

use snaprs_elastica::{Ends, Shape};
use std::f64::consts::PI;

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
pub fn gauss(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let kf = k as f64;
                    let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// `int_0^s f` by composite 20-point Gauss-Legendre on `panels` panels.
pub fn integrate(f: &dyn Fn(f64) -> f64, s: f64, panels: usize) -> f64 {
    let g = gauss(20);
    let h = s / panels as f64;
    let mut sum = 0.0;
    for p in 0..panels {
        let a = p as f64 * h;
        for &(x, w) in &g {
            sum += w * 0.5 * h * f(a + 0.5 * h * (x + 1.0));
        }
    }
    sum
}

pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// `int_0^1 f` by 20-point Gauss-Legendre on panels graded geometrically towards both
/// ends and the interior `centres` from the width `w` (a boundary layer `1/gamma`) and
/// uniform (`n` panels) elsewhere.
pub fn integrate_graded(f: &dyn Fn(f64) -> f64, w: f64, n: usize, centres: &[f64]) -> f64 {
    let mut edges = vec![0.0, 1.0];
    for i in 0..n {
        edges.push(i as f64 / n as f64);
    }
    let mut h = (w * 1e-3).min(0.5 / n as f64);
    while h < 0.5 {
        edges.push(h);
        edges.push(1.0 - h);
        for &c in centres {
            edges.extend([c - h, c + h].into_iter().filter(|e| *e > 0.0 && *e < 1.0));
        }
        h *= 1.5;
    }
    edges.sort_by(f64::total_cmp);
    edges.dedup();
    let g = gauss(20);
    let mut sum = 0.0;
    for e in edges.windows(2) {
        let (a, b) = (e[0], e[1]);
        for &(x, wt) in &g {
            sum += wt * 0.5 * (b - a) * f(a + 0.5 * (b - a) * (x + 1.0));
        }
    }
    sum
}

/// The end conditions of an equilibrium, checked independently: quadrature of
/// `cos theta`, `sin theta` of its rotation field (graded to resolve boundary layers of
/// width `1/gamma`), and its end rotations.
pub fn assert_meets_ends(sh: &Shape, ends: Ends) {
    let th = |s: f64| sh.theta(s).unwrap();
    let g = sh.gamma_l().max(1.0);
    let n = 60 + (sh.span().abs().min(1e4) * 4.0) as usize;
    // under high tension (v large, K = v + ln 2) the loops inside the strip are layers of
    // width 1/gamma too, centred where u(s) = 2 j K
    let mut centres = Vec::new();
    if g > 1e3 {
        let kk = sh.v + std::f64::consts::LN_2;
        let (a, b) = (sh.u0.min(sh.ul), sh.u0.max(sh.ul));
        let mut j = (a / (2.0 * kk)).ceil();
        while 2.0 * j * kk < b {
            centres.push((2.0 * j * kk - sh.u0) / (sh.ul - sh.u0));
            j += 1.0;
        }
    }
    let x = integrate_graded(&|t| th(t).cos(), 1.0 / g, n, &centres);
    let y = integrate_graded(&|t| th(t).sin(), 1.0 / g, n, &centres);
    assert!(
        (x - ends.d).abs() < 1e-10 && y.abs() < 1e-10,
        "{ends:?} {:?}: ({x}, {y})",
        sh.family
    );
    assert!((th(0.0) - ends.theta_0).abs() < 1e-11 && (th(1.0) - ends.theta_l).abs() < 1e-10);
}
