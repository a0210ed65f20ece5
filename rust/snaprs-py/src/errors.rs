//! Core errors as the exception classes defined in `python/snaprs/errors.py`.

use pyo3::PyErr;
use snaprs_elliptic::EllipticError;

pyo3::import_exception!(snaprs.errors, DomainError);
pyo3::import_exception!(snaprs.errors, ResolutionError);
pyo3::import_exception!(snaprs.errors, ConvergenceError);

/// `DomainError` (a `ValueError`) naming the function, the argument and the allowed range.
pub fn domain_error(func: &str, e: EllipticError, index: Option<usize>) -> PyErr {
    let at = index
        .map(|i| format!(" (at flat index {i})"))
        .unwrap_or_default();
    DomainError::new_err(format!("{func}: argument {}: {e}{at}", e.arg()))
}

// --- numerical failures of the paths binding (paths.rs) ---
pyo3::import_exception!(snaprs.errors, NumericalError);
