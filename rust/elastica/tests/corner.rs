//! The loop hinged at both ends at `theta_A = pi` (issue 15): at `d = 0.6` the grey lines
//! of the two ends meet on `theta_A = pi` at `theta_S* = 3.0880774511404`, where the state
//! (`beta = pi`, the kink of the inflectional window's lower edge) has null moments at both
//! ends. Within `~1e-4` of it the enumerator found no state of `m <= 1` (the maps flagged
//! the points `MISSED`): Newton in `(beta, sqrt(v - v_min))` has a basin of `~1e-9` in
//! `beta` there. Each state is now found, checked by its residual and by a continuation
//! in small steps from a neighbour that the enumerator always found.

use snaprs_elastica::newton::accepted_residual;
use snaprs_elastica::{continued, equilibria, Ends, Family, Shape};
use std::f64::consts::PI;

const D: f64 = 0.6;
const STAR: f64 = 3.088_077_451_140_429;

fn loops(ends: Ends) -> Vec<Shape> {
    equilibria(ends, 2)
        .into_iter()
        .filter(|s| (s.energy() - 39.9856).abs() < 0.01)
        .collect()
}

/// The state continued from `theta_S = STAR + from` to `STAR + to` at fixed `theta_A`,
/// in twenty steps, each from the last.
fn walked(theta_a: f64, from: f64, to: f64) -> Shape {
    let ends = |off: f64| Ends::from_as(D, theta_a, STAR + off).unwrap();
    let start = loops(ends(from));
    assert_eq!(start.len(), 1, "the neighbour at {from}: {start:?}");
    let mut sh = start[0];
    for k in 1..=20 {
        let off = from + (to - from) * k as f64 / 20.0;
        sh = continued(&sh, ends(off), 2).unwrap_or_else(|| panic!("no continuation at {off}"));
    }
    sh
}

#[test]
fn the_loop_hinged_at_both_ends_is_found_next_to_theta_a_pi() {
    for theta_a in [PI, PI - 1e-4, -PI + 1e-4] {
        for off in [-1e-4, -1e-5, 1e-5, 1e-4] {
            let ends = Ends::from_as(D, theta_a, STAR + off).unwrap();
            let found = loops(ends);
            assert_eq!(found.len(), 1, "theta_A={theta_a} off={off}: {found:?}");
            let sh = found[0];
            let r = sh.residual();
            assert!(
                r[0].abs().max(r[1].abs()) <= accepted_residual(&sh),
                "{off}: residual {r:?}"
            );
            // both ends next to an inflection
            let (m0, ml) = sh.end_moments().unwrap();
            assert!(m0.abs() < 2e-2 && ml.abs() < 2e-2, "{off}: {m0} {ml}");
            // the same state as continued from a point the enumerator always found
            let far = if off > 0.0 { 2e-3 } else { -2e-3 };
            let w = walked(theta_a, far, off);
            assert!(
                (w.energy() - sh.energy()).abs() < 1e-9 * sh.energy(),
                "{off}: {} vs {}",
                w.energy(),
                sh.energy()
            );
            let (wm0, wml) = w.end_moments().unwrap();
            assert!((wm0 - m0).abs() < 1e-8 && (wml - ml).abs() < 1e-8);
            if theta_a == PI {
                // the symmetric state: m = 0 above the line, m = 2, p = 1 below it
                let want = if off > 0.0 {
                    Family::Inflectional { m: 0, p: 0 }
                } else {
                    Family::Inflectional { m: 2, p: 1 }
                };
                assert_eq!(sh.family, want, "{off}");
            }
        }
    }
}
