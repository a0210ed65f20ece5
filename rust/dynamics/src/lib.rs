//! # snaprs-dynamics
//!
//! The dynamic strip for scenes that call for inertia (paper Sect. 5.2, Sim. I and II,
//! Fig. `snapex1`): a planar geometrically exact rod whose clamps follow prescribed
//! position and rotation histories, started from the exact analytical equilibrium.
//! Units: `l = B = rho = 1`, time in `T = sqrt(rho l^4 / B)`, energies in `B/l`.
//!
//! - **Rod model**: planar Simo-Reissner beam elements ([`element`]; two nodes with
//!   `(x, y, theta)`, one-point integration), like the paper's ABAQUS B21 elements. Chosen
//!   over a discrete elastic rod because the clamps prescribe the nodal rotations exactly
//!   (a discrete elastic rod clamps an edge direction, half an element off the end) and the
//!   end moments and reactions come straight out as the clamp DOFs' reactions.
//! - **Inextensibility**: a penalty. Without `extensibility` the axial and shear stiffness
//!   are `EA = GA = 1e7 B/l^2` ([`INEXTENSIBLE_EA`]): the axial strain is `|N| / EA`, below
//!   `1e-5` for the forces of the paper's paths (`|R| < 100 B/l^2`), so shapes and moments
//!   differ from the inextensible rod by `~1e-5` relative. With it, `EA` as given and
//!   `GA = EA`. The rotary inertia per length is `j = rho B / EA` (a rectangular section,
//!   `I / A = B / EA`), `1e-7 l^2` or `1e-6 l^2` for the paper's `EA = 1e6`.
//! - **Time integration** ([`integrate`]): generalised-alpha (Chung and Hulbert 1993),
//!   implicit, Newton on the banded free-DOF system each step. Chosen because it is
//!   second-order accurate and damps the unresolved stiff axial/shear penalty modes
//!   (`omega ~ 3e3 / T`) through `rho_inf < 1` while leaving the resolved bending modes
//!   almost undamped (an energy-momentum scheme would keep the penalty modes ringing;
//!   HHT is the special case `alpha_m = 0`). Adaptive steps from the scheme's local error
//!   estimate `dt^2 |beta - 1/6| |a_{n+1} - a_n|`: small through a snap, long where the
//!   ends move slowly.
//! - **Damping**: Rayleigh `C = alpha M + beta K`, both terms, the stiffness-proportional
//!   one with the material tangent (Kelvin-Voigt damping stresses; [`element`]) inside the
//!   implicit scheme (an explicit scheme would need steps of `~1e-8 T` with it).
//! - **Linear algebra**: `nalgebra-sparse`'s Cholesky (CSC, symbolic factorisation reused
//!   every Newton iteration) on the banded, symmetric Newton matrix
//!   `M / (beta dt^2) + (gamma / (beta dt)) C + K`; it is positive definite unless a step is
//!   far too long past an instability, and a failed factorisation rejects the step (it is
//!   retried shorter). `nalgebra` alone has no sparse or banded factorisation; `faer`
//!   would also do, but is a much larger dependency for a 300-unknown band.
//! - Self-contact ([`contact`]): a penalty between non-neighbouring segments closer than
//!   the thickness, only when named.
//! - Only the named effects are assembled: without damping no damping force, matrix term
//!   or dissipation; without gravity no load vector; without self-contact no pair search;
//!   the inertia always.
//! - Dynamic snaps ([`SnapDetector`], at the integrator's own steps, so independent of
//!   the sampling): the kinetic energy first exceeds `snap_kinetic_energy`; a later snap
//!   once it has stayed below a tenth of it for `1 T` ([`Rearm`], an option).
//! - Energy accounting each step ([`History`]): elastic, kinetic, potential of the weight,
//!   dissipated (trapezoidal rule of the damping power), and the work of the clamps
//!   (trapezoidal rule of their reactions times their displacements).

pub mod clamps;
pub mod contact;
pub mod element;
pub mod history;
pub mod integrate;
pub mod model;
pub mod start;

pub use clamps::Keyframes;
pub use contact::{Contact, CONTACT_STIFFNESS};
pub use history::{History, Rearm, ShapeSample, Snap, SnapDetector};
pub use integrate::simulate;

use std::fmt;

/// Axial and shear stiffness of the penalty that makes the rod inextensible (B/l^2).
pub const INEXTENSIBLE_EA: f64 = 1e7;

/// Rayleigh damping `C = alpha M + beta K` (`alpha` in `1/T`, `beta` in `T`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rayleigh {
    pub mass: f64,
    pub stiffness: f64,
}

/// The effects besides inertia, each `None` when the scene does not name it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Effects {
    pub damping: Option<Rayleigh>,
    /// `EA` in B/l^2 (`extensibility`)
    pub axial_stiffness: Option<f64>,
    /// weight per length `(g_x, g_y)` in B/l^3 (`gravity`)
    pub gravity: Option<[f64; 2]>,
    /// the self-contact penalty (`self_contact`)
    pub contact: Option<Contact>,
}

/// Discretisation and run options.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    pub elements: usize,
    /// the largest time step (T); the fixed step if not `adaptive`
    pub dt: f64,
    pub adaptive: bool,
    /// local error allowed per step (units of l) when `adaptive`
    pub tolerance: f64,
    /// Newton stops when the largest correction is below this (l, rad)
    pub newton_tolerance: f64,
    /// spectral radius at infinite frequency of the generalised-alpha scheme, in `[0, 1]`
    pub rho_inf: f64,
    /// kinetic energy (B/l) above which the strip has snapped
    pub snap_kinetic_energy: f64,
    /// when a later crossing is a new snap ([`Rearm`]); `None`: only the first
    pub snap_rearm: Option<Rearm>,
    /// record every step (`None`) or the first step at least this long (T) after the last
    pub sample_every: Option<f64>,
    /// times (T) at which to store the shape (the steps end there)
    pub shapes_at: Vec<f64>,
}

/// The documented default largest step (T).
pub const DEFAULT_DT: f64 = 0.02;
/// The default Newton tolerance: the largest correction of a converged step (l, rad).
pub const DEFAULT_NEWTON_TOLERANCE: f64 = 1e-10;
/// The documented default local error per step (l).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

impl Default for Options {
    fn default() -> Options {
        Options {
            elements: 100,
            dt: DEFAULT_DT,
            adaptive: true,
            tolerance: DEFAULT_TOLERANCE,
            newton_tolerance: DEFAULT_NEWTON_TOLERANCE,
            rho_inf: 0.8,
            snap_kinetic_energy: 0.5,
            snap_rearm: Some(Rearm::default()),
            sample_every: None,
            shapes_at: Vec::new(),
        }
    }
}

/// Why a run could not be done.
#[derive(Debug, Clone, PartialEq)]
pub enum DynamicsError {
    /// A bad argument, named.
    Argument { arg: &'static str, msg: String },
    /// The start is not usable (not at the first keyframe, unstable, not convergent).
    Start(String),
    /// The step fell below its floor at time `t` (T).
    Convergence { t: f64, msg: String },
    /// Stopped by the caller.
    Cancelled,
}

impl fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DynamicsError::Argument { arg, msg } => write!(f, "argument {arg}: {msg}"),
            DynamicsError::Start(m) => write!(f, "start: {m}"),
            DynamicsError::Convergence { t, msg } => write!(f, "at t = {t} T: {msg}"),
            DynamicsError::Cancelled => write!(f, "cancelled"),
        }
    }
}

impl std::error::Error for DynamicsError {}
