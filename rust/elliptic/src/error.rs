//! Typed errors of the elliptic core. Nothing here panics on bad input: every public
//! function checks its domain first and returns one of these.

use std::fmt;

/// Why an elliptic function could not be evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EllipticError {
    /// An argument is NaN or infinite.
    NotFinite { arg: &'static str, value: f64 },
    /// The modulus is outside the domain of this function (e.g. `k > 1` for `K(k)`).
    Modulus { value: f64, allowed: &'static str },
    /// For `k > 1` the Legendre integrals are real only for `|phi| <= arcsin(1/k)`.
    Amplitude { phi: f64, k: f64, limit: f64 },
    /// Batch inputs of inconsistent lengths (`k` must have length 1 or that of the data).
    Length { expected: usize, got: usize },
}

impl fmt::Display for EllipticError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            EllipticError::NotFinite { arg, value } => {
                write!(f, "{arg} must be finite, got {value}")
            }
            EllipticError::Modulus { value, allowed } => {
                write!(
                    f,
                    "modulus k={value} is outside the allowed range {allowed}"
                )
            }
            EllipticError::Amplitude { phi, k, limit } => write!(
                f,
                "amplitude phi={phi} is outside the real branch |phi| <= arcsin(1/k) = {limit} \
                 for modulus k={k} > 1"
            ),
            EllipticError::Length { expected, got } => {
                write!(f, "array of length {got} where {expected} was expected")
            }
        }
    }
}

impl std::error::Error for EllipticError {}

impl EllipticError {
    /// Name of the offending argument (`"phi"`, `"u"` or `"k"`).
    pub fn arg(&self) -> &'static str {
        match *self {
            EllipticError::NotFinite { arg, .. } => arg,
            EllipticError::Modulus { .. } => "k",
            EllipticError::Amplitude { .. } => "phi",
            EllipticError::Length { .. } => "k",
        }
    }
}

pub(crate) fn finite(arg: &'static str, value: f64) -> Result<f64, EllipticError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(EllipticError::NotFinite { arg, value })
    }
}
