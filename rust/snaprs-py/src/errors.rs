//! Core errors as the exception classes defined in `python/snaprs/errors.py`.

use pyo3::PyErr;
use snaprs_elastica::ShapeError;
use snaprs_elliptic::EllipticError;
use snaprs_stability::StabilityError;

pyo3::import_exception!(snaprs.errors, DomainError);
pyo3::import_exception!(snaprs.errors, ResolutionError);
pyo3::import_exception!(snaprs.errors, ConvergenceError);
pyo3::import_exception!(snaprs.errors, NumericalError);

/// `DomainError` (a `ValueError`) naming the function, the argument and the allowed range.
pub fn domain_error(func: &str, e: EllipticError, index: Option<usize>) -> PyErr {
    let at = index
        .map(|i| format!(" (at flat index {i})"))
        .unwrap_or_default();
    DomainError::new_err(format!("{func}: argument {}: {e}{at}", e.arg()))
}

/// A field of an equilibrium that could not be evaluated: `NumericalError` (an
/// `ArithmeticError`).
pub fn shape_error(e: ShapeError) -> PyErr {
    NumericalError::new_err(format!("elastica field: {e}"))
}

/// A stability that could not be judged: `ResolutionError` for a load beyond the resolved
/// range, `NumericalError` for a profile that could not be sampled.
pub fn stability_error(e: StabilityError) -> PyErr {
    match e {
        StabilityError::Unresolved { .. } => ResolutionError::new_err(format!("stability: {e}")),
        StabilityError::Shape(_) => NumericalError::new_err(format!("stability: {e}")),
    }
}
