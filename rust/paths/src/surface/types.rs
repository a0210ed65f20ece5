//! The public types of the snap surfaces (paper Sect. 4.2): the options of a section, a
//! section (the critical points at one `d` and their interpolant), a point with its
//! critical state and landing, and the errors.

use crate::curves::{CurveError, CurveType};
use snaprs_elastica::Shape;
use std::fmt;

/// How a section is computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceOptions {
    /// target error of the section's interpolant in its value (radians; a quarter of it is
    /// asked of the interpolation along the section, the rest is left to the one in `d`)
    pub tol: f64,
    /// the Lobatto nodes start at this many intervals (doubled while the error is above)
    pub nodes_min: usize,
    /// and stop at this many
    pub nodes_max: usize,
    /// the landing of each critical state ([`crate::landing()`])
    pub landing: bool,
    /// the step of the trace the nodes start from ([`crate::CurveOptions::spacing`])
    pub spacing: f64,
    /// largest number of inflection points considered
    pub m_max: u32,
}

impl Default for SurfaceOptions {
    fn default() -> Self {
        SurfaceOptions {
            tol: 1e-8,
            nodes_min: 8,
            nodes_max: 128,
            landing: true,
            spacing: 0.05,
            m_max: 2,
        }
    }
}

/// One critical point of a section, on its line of constant `x`
/// ([`super::param`]), with `theta_A`, `theta_S` of the traced octant (`p = 0`,
/// `theta_A > 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// the node `z` in `[0, 1]`
    pub z: f64,
    pub theta_a: f64,
    pub theta_s: f64,
    /// the critical (marginally stable) state
    pub shape: Shape,
    /// `max(|r_0|, |r_1|)` of its end conditions (eqn `sistPOSnoflex`)
    pub residual: f64,
    /// the stable state the snap lands on (`None`: not asked, or no landing found)
    pub landing: Option<Shape>,
}

/// The section of a surface at one `d`.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    pub d: f64,
    pub kind: CurveType,
    /// the argument `x` at the red spot (type 1: `theta_A^{sb1,bif}`; type 2: `|theta_S|`
    /// on `theta_A = pi`)
    pub x_max: f64,
    /// the nodes, `z` from 1 down to 0 (Lobatto order)
    pub points: Vec<SurfacePoint>,
    /// Chebyshev coefficients of `g(z)` ([`super::chebyshev`])
    pub coefficients: Vec<f64>,
    /// the error estimate of the interpolant in `g`
    pub g_error: f64,
    /// the same in the value (radians), at its largest over the section
    pub error: f64,
}

/// Why a section could not be computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SurfaceError {
    /// `d` outside `(0, 1)`.
    Distance(f64),
    /// The snap curves could not be traced.
    Curve(CurveError),
    /// No curve of this type was traced at this `d`.
    NoCurve,
    /// The curve has no red spot (its end at `x = X`).
    NoRedSpot,
    /// The critical condition could not be solved at this node.
    Node { z: f64 },
}

impl fmt::Display for SurfaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SurfaceError::Distance(d) => write!(f, "d = {d} outside (0, 1)"),
            SurfaceError::Curve(e) => write!(f, "{e}"),
            SurfaceError::NoCurve => write!(f, "no snap curve of this type traced"),
            SurfaceError::NoRedSpot => write!(f, "the snap curve has no red spot"),
            SurfaceError::Node { z } => write!(f, "no critical state at the node z = {z}"),
        }
    }
}

impl std::error::Error for SurfaceError {}

impl From<CurveError> for SurfaceError {
    fn from(e: CurveError) -> Self {
        SurfaceError::Curve(e)
    }
}
