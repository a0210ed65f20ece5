//! Arguments checked and converted for the core: the enumerator's resolution and end
//! conditions (one, or many from equal-length arrays), with errors naming the function,
//! the argument and (for arrays) the index. The end conditions are the paper's `(d,
//! theta_0, theta_l)` (Sect. 2, Fig. 1).

use crate::errors::DomainError;
use numpy::PyReadonlyArray1;
use pyo3::prelude::*;
use snaprs_elastica::{Ends, Resolution};

/// The sampling resolution `(n_beta, n_v)` of each family's window, checked.
pub(crate) fn resolution(fname: &str, res: (usize, usize)) -> PyResult<Resolution> {
    const RANGE: std::ops::RangeInclusive<usize> = 4..=1024;
    if !RANGE.contains(&res.0) || !RANGE.contains(&res.1) {
        return Err(DomainError::new_err(format!(
            "{fname}: argument resolution: {res:?} outside the allowed range [4, 1024] x [4, 1024]"
        )));
    }
    Ok(Resolution {
        beta: res.0,
        v: res.1,
    })
}

/// Checked end conditions `(d, theta_0, theta_l)`.
pub(crate) fn ends(fname: &str, d: f64, theta_0: f64, theta_l: f64) -> PyResult<Ends> {
    Ends::new(d, theta_0, theta_l)
        .map_err(|e| DomainError::new_err(format!("{fname}: argument {}: {e}", e.arg())))
}

/// Checked end conditions from three equal-length arrays; errors name the function, the
/// argument and the index.
pub(crate) fn ends_of(
    fname: &str,
    d: &PyReadonlyArray1<'_, f64>,
    theta_0: &PyReadonlyArray1<'_, f64>,
    theta_l: &PyReadonlyArray1<'_, f64>,
) -> PyResult<Vec<Ends>> {
    let (d, t0, tl) = (d.as_array(), theta_0.as_array(), theta_l.as_array());
    if t0.len() != d.len() || tl.len() != d.len() {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "{fname}: d, theta_0 and theta_l must have the same length"
        )));
    }
    (0..d.len())
        .map(|i| {
            Ends::new(d[i], t0[i], tl[i]).map_err(|e| {
                DomainError::new_err(format!("{fname}: argument {} at index {i}: {e}", e.arg()))
            })
        })
        .collect()
}
