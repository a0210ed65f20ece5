//! The snap type (paper Sect. 4.1): type 1 (orange curves) lands on the same solution
//! map, type 2 (brown curves) on the `2 pi`-shifted one (eqns `transfperiod`,
//! `shiftingrule`), told apart by the jump of the mean rotation `int theta ds`.

use snaprs_elastica::{Shape, ShapeError};
use std::f64::consts::PI;

/// `int_0^l theta ds` of `shape` (composite Simpson on 256 intervals; analytic samples).
pub fn mean_rotation(shape: &Shape) -> Result<f64, ShapeError> {
    let n = 256;
    let h = 1.0 / n as f64;
    let mut sum = 0.0;
    for i in 0..=n {
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        sum += w * shape.theta(i as f64 * h)?;
    }
    Ok(sum * h / 3.0)
}

/// The two snap-back types of Sect. 4.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SnapType {
    /// Type 1 (orange curves): the strip lands on the same solution map; the paper observes
    /// `m = 2` before and after, with `p` flipped.
    One,
    /// Type 2 (brown curves): the strip turns over, the landing belongs to the
    /// `2 pi`-shifted solution map (eqns `transfperiod`, `shiftingrule`).
    Two,
}

/// The snap type from the jump of the mean rotation `J = int (theta_landing -
/// theta_critical) ds`: the `2 pi`-shifted map (type 2) turns the interior over while the
/// ends stay, the type 1 snap-through only flips the strip across its chord. `|J| > pi/2`
/// is type 2, otherwise type 1: on 94 snaps of random paths (`tests/landing.rs`) type 1
/// snaps have `|J| <= 0.85` and the others `|J| >= 1.88` (3.3 to 4.0, and two small snaps
/// just past `|theta_A| = pi` at `d ~ 0.1` with 1.9 and 2.0), so the threshold sits in a
/// wide gap. Deliberately not "m = 2 and p flipped", which is the paper's observation about
/// type 1 (Sect. 4.1) and what this classification lets one test.
pub fn snap_type(critical: &Shape, landing: &Shape) -> Result<SnapType, ShapeError> {
    let jump = mean_rotation(landing)? - mean_rotation(critical)?;
    Ok(if jump.abs() > 0.5 * PI {
        SnapType::Two
    } else {
        SnapType::One
    })
}
