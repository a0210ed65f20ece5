//! The public types of the snap curves (paper Sect. 4.1, 4.3): the options, the curve
//! types 1 and 2 (orange and brown), a point of a curve with its critical state (and its
//! `theta_A` shifted into `[-pi, pi]`, eqn `shiftingrule`), the curves, the red and yellow
//! spots, and the errors.

use crate::follow::FollowError;
use snaprs_elastica::ends::shift_theta_a;
use snaprs_elastica::Shape;
use snaprs_stability::ScanOptions;
use std::fmt;

/// How the curves are traced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveOptions {
    /// target step of the trace in the `theta_A - theta_S` plane (radians)
    pub spacing: f64,
    /// points per curve after resampling (equally spaced in arclength); 0 keeps the traced
    /// points
    pub points: usize,
    /// largest number of inflection points considered
    pub m_max: u32,
    /// threads (0: all cores)
    pub threads: usize,
    /// the stability scan
    pub scan: ScanOptions,
    /// check the state just inside every traced point stable (one [`judge`](snaprs_stability::judge) a point)
    pub check_stable: bool,
    /// trace the type 2 curves too
    pub type2: bool,
    /// trace the type 1 curves (`false` with `type2`: type 2 only, e.g. one section of
    /// the type 2 surface, [`crate::surface`])
    pub type1: bool,
    /// trace only the curves of this buckled start `p` (`None`: both)
    pub only_p: Option<u8>,
    /// trace only the arcs whose seed rays have this sign of `theta_A` (`+1.0` or `-1.0`;
    /// `None`: both): one half of a type 1 curve (cusp to red spot), one type 2 curve
    pub only_side: Option<f64>,
}

impl Default for CurveOptions {
    fn default() -> Self {
        CurveOptions {
            spacing: 0.05,
            points: 0,
            m_max: 2,
            threads: 0,
            scan: ScanOptions::default(),
            check_stable: true,
            type2: true,
            type1: true,
            only_p: None,
            only_side: None,
        }
    }
}

/// Snap-back type (paper Sect. 4.1): orange (type 1) or brown (type 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CurveType {
    One,
    Two,
}

/// One point of a snap curve: the end rotations and the critical (marginally stable)
/// state there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvePoint {
    pub theta_a: f64,
    pub theta_s: f64,
    pub shape: Shape,
}

impl CurvePoint {
    /// `theta_A` shifted into `[-pi, pi]` (eqn `shiftingrule`).
    pub fn theta_a_shifted(&self) -> f64 {
        shift_theta_a(self.theta_a)
    }
}

/// A traced snap curve: its type, the `p` of the buckled start whose state snaps on it,
/// and its points in order.
#[derive(Debug, Clone, PartialEq)]
pub struct SnapCurve {
    pub kind: CurveType,
    pub p: u8,
    pub points: Vec<CurvePoint>,
}

/// Red (pitchfork, no snap) or yellow (unstable-symmetric bifurcation at snap) spot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spot {
    pub kind: CurveType,
    pub p: u8,
    pub point: CurvePoint,
}

/// Both snap curves of each `p` at one `d`, and their spots.
#[derive(Debug, Clone, PartialEq)]
pub struct SnapCurves {
    pub d: f64,
    pub curves: Vec<SnapCurve>,
    pub red: Vec<Spot>,
    pub yellow: Vec<Spot>,
}

/// Why the curves could not be traced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CurveError {
    /// `d` outside `(0, 1)`.
    Distance(f64),
    /// No buckled stable start of this `p`.
    Start(u8),
    /// Following a seed ray failed.
    Follow(FollowError),
    /// No seed ray gave a resolvable critical state for this curve.
    Seed { kind: CurveType, p: u8 },
}

impl fmt::Display for CurveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CurveError::Distance(d) => write!(f, "d = {d} outside (0, 1)"),
            CurveError::Start(p) => write!(f, "no stable buckled start with p = {p}"),
            CurveError::Follow(e) => write!(f, "{e}"),
            CurveError::Seed { kind, p } => {
                write!(f, "no seed found for the {kind:?} curve of p = {p}")
            }
        }
    }
}

impl std::error::Error for CurveError {}

impl From<FollowError> for CurveError {
    fn from(e: FollowError) -> Self {
        CurveError::Follow(e)
    }
}
