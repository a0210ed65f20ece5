//! The start of the paper's loading paths (Sect. 4.1): a buckled strip at
//! `theta_A = theta_S = 0`.

use snaprs_elastica::{equilibria, Ends, Family, Shape};
use snaprs_stability::{judge, ScanOptions};

/// The buckled stable start (`m = 2`, curvature sign `p` at `s = 0`) at
/// `theta_A = theta_S = 0` (paper Sect. 4.1), judged stable with `scan`; None where there
/// is none (`d` outside `(0, 1)`).
pub fn buckled_start(d: f64, p: u8, scan: ScanOptions) -> Option<Shape> {
    let ends = Ends::from_as(d, 0.0, 0.0).ok()?;
    equilibria(ends, 2)
        .into_iter()
        .filter(|s| s.family == Family::Inflectional { m: 2, p })
        .find(|s| judge(s, scan).is_ok_and(|j| j.stable))
}
