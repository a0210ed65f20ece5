//! Why a landing (paper Sect. 4.1, 4.5) was not found.

use snaprs_elastica::ShapeError;
use snaprs_stability::StabilityError;
use std::fmt;

/// Why no landing was found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LandingError {
    /// `segments < 16`, or `direction` not `+-1`.
    Options,
    /// The critical shape could not be sampled.
    Shape(ShapeError),
    /// The discrete end constraints could not be met (at `d = l`, or a Newton failure).
    Constraints,
    /// The descent did not reach a minimum within its iteration cap.
    Descent,
    /// Every push up to the largest amplitude, and every generalised force up to the
    /// largest (the forced escape), fell back next to the critical state, on the given
    /// strip and on the refined one: no snap from there in the discrete model. `lowest` is the lowest eigenvalue of the
    /// discrete `delta^2 V` (eqn `varia2`, per unit `int phi^2 ds`, units `B/l`) at the
    /// sampled critical shape: `O(h^2)` at a true critical point, clearly positive where
    /// the "critical" shape is in fact stable.
    NoEscape { lowest: f64 },
    /// No stable equilibrium of the critical ends matches the descended minimum: the
    /// nearest (in `max |delta theta|` at the nodes) is `distance` away, against the
    /// accepted `bound` (or its discrete minimum is another one).
    NoMatch { distance: f64, bound: f64 },
    /// The stability of a candidate could not be judged.
    Stability(StabilityError),
}

impl fmt::Display for LandingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LandingError::Options => {
                write!(
                    f,
                    "landing options: segments must be >= 16, direction +1 or -1"
                )
            }
            LandingError::Shape(e) => write!(f, "the critical shape: {e}"),
            LandingError::Constraints => {
                write!(f, "the discrete end constraints could not be met")
            }
            LandingError::Descent => write!(f, "the energy descent did not converge"),
            LandingError::NoEscape { lowest } => write!(
                f,
                "every push fell back next to the critical state (no snap found; lowest \
                 eigenvalue of the discrete second variation there {lowest:.3e} B/l)"
            ),
            LandingError::NoMatch { distance, bound } => write!(
                f,
                "no stable equilibrium matches the descended state: the nearest is {distance:.3e} \
                 away (accepted: {bound:.3e}, and the same discrete minimum)"
            ),
            LandingError::Stability(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for LandingError {}

impl From<StabilityError> for LandingError {
    fn from(e: StabilityError) -> Self {
        LandingError::Stability(e)
    }
}

impl From<ShapeError> for LandingError {
    fn from(e: ShapeError) -> Self {
        LandingError::Shape(e)
    }
}
