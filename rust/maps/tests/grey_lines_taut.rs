//! The grey lines next to the taut strip (`d -> l`, Sect. 4 of the paper): the line of
//! `m = 0` hinged at `s = 0` runs far into high tension (`v = atanh eta` in the hundreds),
//! past the old `v = 30` cap of the tracer. There the elliptic functions are those of the
//! separatrix (`k = 1`, corrections `O(k'^2 K) < 1e-24` for `v > 30`) and the line has a
//! closed form, checked point by point: with the hinge `omega_0 = -pi/2` and the free end
//! `omega`, `theta_0 - beta = -pi`, `theta_l - beta = 2 omega`, `F(omega) = gd^-1(omega)`,
//! `E(omega) = sin omega`, `K = v + ln 2`, `E(k) = 1`, so that with `x = 2 / (u_l - u_0)`
//! eqn `sistPOSnoflex` reads `|(x (1 + sin omega) - 1, x cos omega)| = d`:
//! `x = (1 - sqrt(1 - 2 (1 - d^2) / (1 + sin omega))) / 2` (the long root),
//! `v = 2/x - ln 2 - gd^-1(omega)`, `theta_S = omega + pi/2`,
//! `theta_A = atan2(x cos omega, x (1 + sin omega) - 1) + omega - pi/2`.
//! Along it `v` grows to a fold (the largest `v(omega)`), after which the line turns back
//! with the far end closing in on its inflection (`omega -> pi/2`) and ends at the loop
//! hinged at both ends, `(theta_A, theta_S) = (pi, pi)` at `K = 2 E(k) / (1 - d)`.

use snaprs_elastica::roots::brent;
use snaprs_elastica::{Ends, Family, Shape};
use snaprs_maps::grey_lines::{trace, GreyLineOptions, Traced, V_DENSE};
use std::f64::consts::{FRAC_PI_2, LN_2, PI};

/// `(x, v, theta_A)` of the closed form at the free end amplitude `omega`.
fn closed_form(d: f64, omega: f64) -> (f64, f64, f64) {
    let (s, c) = omega.sin_cos();
    let x = 0.5 * (1.0 - (1.0 - 2.0 * (1.0 - d * d) / (1.0 + s)).sqrt());
    let v = 2.0 / x - LN_2 - s.atanh();
    let ta = (x * c).atan2(x.mul_add(1.0 + s, -1.0)) + omega - FRAC_PI_2;
    (x, v, ta)
}

/// The fold of the closed form: `(omega, v)` at the largest `v` (golden section).
fn fold(d: f64) -> (f64, f64) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (0.0, FRAC_PI_2 - 1e-6);
    for _ in 0..200 {
        let (p, q) = (b - g * (b - a), a + g * (b - a));
        if closed_form(d, p).1 > closed_form(d, q).1 {
            b = q;
        } else {
            a = p;
        }
    }
    let w = 0.5 * (a + b);
    (w, closed_form(d, w).1)
}

fn residual(sh: &Shape) -> f64 {
    let r = sh.residual();
    r[0].abs().max(r[1].abs())
}

/// Brings `x` within `pi` of `y` by `2 pi` shifts (eqn `shifting`).
fn near(x: f64, y: f64) -> f64 {
    x - 2.0 * PI * ((x - y) / (2.0 * PI)).round()
}

/// The line of `m = 0` hinged at `s = 0` on the side `omega_0 = -pi/2` (the one that goes
/// beyond `V_DENSE`).
fn the_m0_line(tr: &[Traced]) -> &Traced {
    let high: Vec<&Traced> = tr
        .iter()
        .filter(|t| {
            t.curve.family == Family::Inflectional { m: 0, p: 0 }
                && t.curve.end == 0
                && t.shapes[0].amp0 == -FRAC_PI_2
                && t.shapes.iter().any(|s| s.v > V_DENSE)
        })
        .collect();
    assert_eq!(high.len(), 1, "one line of m = 0 into high tension");
    high[0]
}

#[test]
fn the_m0_line_runs_past_the_old_cap_to_its_fold_and_back() {
    // (theta_A, theta_S) where the line stopped at the old cap v = 30
    for (d, old_end) in [(0.95, (1.2969, 1.3646)), (0.99, (0.5315, 0.5684))] {
        let tr = trace(d, 2, GreyLineOptions::default());
        let t = the_m0_line(&tr);
        let c = &t.curve;
        let n = c.theta_a.len();
        let (w_fold, v_fold) = fold(d);
        let mut checked = 0;
        let mut passed_old_end = false;
        let mut worst = 0.0f64;
        for (i, sh) in t.shapes.iter().enumerate() {
            // an equilibrium with its hinge exact: null moment, residual to rounding
            let (m0, _) = sh.end_moments().expect("end moments");
            assert!(m0.abs() <= 1e-9, "d={d} point {i}: M_0 = {m0}");
            assert!(
                residual(sh) <= 1e-9,
                "d={d} point {i}: residual {}",
                residual(sh)
            );
            assert_eq!(sh.amp0, -FRAC_PI_2);
            assert!(
                sh.v <= v_fold * (1.0 + 1e-9),
                "d={d}: v = {} past the fold",
                sh.v
            );
            passed_old_end |= sh.v > 31.0 && c.theta_s[i] > old_end.1 + 0.5;
            // the closed form, where the far end is well away from its inflection (closer,
            // `v(omega)` is steep: `dv/domega ~ 1 / cos omega`)
            worst = worst.max(residual(sh));
            if sh.v > V_DENSE && FRAC_PI_2 - sh.ampl > 1e-3 {
                let w = sh.ampl;
                let (_, v, ta) = closed_form(d, w);
                assert!((c.theta_s[i] - (w + FRAC_PI_2)).abs() <= 1e-12);
                assert!((sh.v - v).abs() <= 1e-9 * v, "d={d}: v {} vs {v}", sh.v);
                let da = (near(c.theta_a[i], ta) - ta).abs();
                assert!(da <= 1e-9, "d={d}: theta_A {} vs {ta}", c.theta_a[i]);
                checked += 1;
            }
        }
        assert!(passed_old_end, "d={d}: the line stops at the old cap");
        eprintln!(
            "d={d}: {n} points, {checked} against the closed form, worst residual {worst:e}, \
             fold v = {v_fold}, last point ({}, {}) at v = {}",
            c.theta_a[n - 1],
            c.theta_s[n - 1],
            t.shapes[n - 1].v
        );
        assert!(
            checked >= 20,
            "d={d}: only {checked} points in high tension"
        );
        // it reaches the fold (within the rows' spacing there, ~2 %) and turns back:
        // the last point is past it, on the way to the loop hinged at both ends at (pi, pi)
        let v_max = t.shapes.iter().map(|s| s.v).fold(0.0, f64::max);
        assert!(
            v_max >= 0.999 * v_fold,
            "d={d}: v_max {v_max}, fold {v_fold}"
        );
        let last = &t.shapes[n - 1];
        assert!(
            last.ampl > w_fold && last.v < v_max,
            "d={d}: ends before the fold"
        );
        let to_corner = (PI - c.theta_a[n - 1]).hypot(PI - c.theta_s[n - 1]);
        assert!(to_corner < 0.05, "d={d}: ends {to_corner} from (pi, pi)");
    }
}

/// Where the lines end: the loop hinged at both ends (`theta_0 = 0`, `theta_l = 2 pi`,
/// `beta = pi`, `omega_0 = -pi/2`, `omega_l = pi/2`), an equilibrium at `K = 2 E(k)/(1 - d)`
/// (`A_0(l) = 2 E/K - 1 = -d`, `B_0(l) = 0`), i.e. `v = 2/(1 - d) - ln 2` to `O(k'^2)`: both
/// hinges exact (`u = -+K`) where `F(pi/2 rounded)` could not reach `K` (`v > 38`).
#[test]
fn the_lines_end_at_the_loop_hinged_at_both_ends() {
    let fam = Family::Inflectional { m: 0, p: 0 };
    for d in [0.95, 0.99] {
        let ends = Ends::new(d, 0.0, 2.0 * PI).unwrap();
        let r = |v: f64| Shape::at(fam, ends, PI, v).map_or(f64::NAN, |s| s.residual()[0]);
        let v0 = 2.0 / (1.0 - d) - LN_2;
        let v = brent(r, v0 - 1.0, v0 + 1.0, r(v0 - 1.0), r(v0 + 1.0));
        assert!(
            (v - v0).abs() <= 1e-12 * v0,
            "d={d}: v = {v}, closed form {v0}"
        );
        let sh = Shape::at(fam, ends, PI, v).unwrap();
        assert!(residual(&sh) <= 1e-14, "d={d}: residual {}", residual(&sh));
        let (m0, ml) = sh.end_moments().unwrap();
        assert!(m0.abs() <= 1e-12 && ml.abs() <= 1e-12, "d={d}: {m0} {ml}");
        assert_eq!((sh.ends.theta_a(), sh.ends.theta_s()), (PI, PI));
    }
}
