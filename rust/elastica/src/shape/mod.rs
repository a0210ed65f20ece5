//! One elastica through the controlled ends, given its family and parameters: the
//! quantities of the end-condition system (paper eqns `gammasol`-`sistPOSnoflex`), the
//! load, energy, reactions, end moments, and the fields along the strip.
//!
//! Units: `l = 1`, `B = 1` (lengths in `l`, forces in `B/l^2`, moments and energy in `B/l`).
//!
//! Families (see DESIGN.md, pitfall 1):
//! - [`Family::NonInflectional`]: `theta(s) = beta + 2 am(u(s), xi)`, `0 < xi <= 1`,
//!   monotone rotation, no inflection (the paper's `m = 0` with `xi <= 1`);
//! - [`Family::Inflectional`] `{ m, p }`: `theta(s) = beta + 2 arcsin(eta sn(u(s), eta))`,
//!   `0 < eta < 1`, with `m` interior inflection points and `p` the sign of the curvature at
//!   `s = 0` (`p = 0`: positive). It also holds the paper's `m = 0, xi > 1` case
//!   (`eta = 1/xi`, footnote to eqn `rotasol`); for `m = 0` the sign of the curvature
//!   follows from the solution and `p` is ignored.
//!
//! In both, `u(s) = u0 + s (ul - u0)` with `u0`, `ul` the incomplete integrals of the first
//! kind at the end amplitudes.
//!
//! - `build`: the shape from its family and parameters (end amplitudes, incomplete
//!   integrals, `A_m(l)`, `B_m(l)` of eqn `sistPOSnoflex`), and the straight strip, the
//!   force-free arc and the rotated copy (eqn `transfperiod`);
//! - `residual`: the residual of eqn `sistPOSnoflex` and its Jacobians;
//! - `energy`: the load (eqn `gammasol`), energy (eqn `energyexplicit`), reactions and end
//!   moments (eqn `eptSP`);
//! - `fields`: `theta`, the curvature and `(x, y)` along `s` (eqns `rotasol`, `X1X2`, `ABAB`);
//! - `contact`: the self-contact of the centreline (Sect. 3.4);
//! - `parts`: the exact parameters of a shape and the shape rebuilt from them (pickling).

mod build;
mod contact;
mod energy;
mod fields;
mod parts;
mod residual;

pub use build::EXACT_HINGE_KC;
pub use contact::{ContactPair, SelfContact, TOUCH};
pub use parts::ShapeParts;
pub use residual::SMALL_K;

use crate::ends::Ends;
use crate::separatrix::Phase;
use snaprs_elliptic::{EllipticError, Modulus, Series};
use std::fmt;

/// Which mother curve, and for the inflectional one the number of inflections `m` and
/// the curvature sign `p` at `s = 0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Family {
    NonInflectional,
    Inflectional { m: u32, p: u8 },
}

/// Why a parameter pair does not define an elastica through the given ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShapeError {
    /// The modulus (`xi` or `eta`) is outside `(0, 1]` / `(0, 1)`.
    Modulus { value: f64 },
    /// For the inflectional family, `eta < |sin((theta_end - beta)/2)|` or `beta` outside
    /// `[max(theta_0, theta_l) - pi, min(theta_0, theta_l) + pi]`: the ends cannot lie on it.
    Window { beta: f64, eta: f64 },
    /// `u_l = u_0`: no arc between the ends (the straight strip, `d = 1`, `theta_0 = theta_l`).
    Degenerate,
    /// An elliptic function failed (should not happen inside the window).
    Elliptic(EllipticError),
}

impl fmt::Display for ShapeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ShapeError::Modulus { value } => write!(f, "modulus {value} outside (0, 1]"),
            ShapeError::Window { beta, eta } => write!(
                f,
                "(beta={beta}, eta={eta}) outside the window where the ends lie on the curve"
            ),
            ShapeError::Degenerate => write!(f, "degenerate arc (u_l = u_0)"),
            ShapeError::Elliptic(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ShapeError {}

impl From<EllipticError> for ShapeError {
    fn from(e: EllipticError) -> Self {
        ShapeError::Elliptic(e)
    }
}

/// One candidate elastica: family, resultant inclination `beta`, modulus `k` (`xi` or
/// `eta`), and the end conditions it is evaluated against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    pub family: Family,
    pub ends: Ends,
    pub beta: f64,
    /// `xi` (non-inflectional) or `eta` (inflectional)
    pub k: f64,
    /// the modulus with its complement `k'` carried exactly (see [`Shape::with_modulus`])
    pub modulus: Modulus,
    /// `v = atanh k` (`k = tanh v`, `k' = 1/cosh v`): the Newton variable, finite for any
    /// shape, also where `k'` underflows (see [`crate::separatrix`])
    pub v: f64,
    series: Series,
    /// next to the separatrix (`v >= V_SEPARATRIX`): `K` and the end phases
    sep: Option<Sep>,
    /// `u_l - u_0`
    len: f64,
    /// end amplitudes: `chi_0, chi_l` (non-inflectional) or `omega_0, omega_l`
    pub amp0: f64,
    pub ampl: f64,
    /// `u_0 = F(amp0, k)`, `u_l = F(ampl, k)`
    pub u0: f64,
    pub ul: f64,
    /// `E(amp0, k)`, `E(ampl, k)`
    pub e0: f64,
    pub el: f64,
    /// `A_m(l)`, `B_m(l)` of eqn `sistPOSnoflex`
    pub a_l: f64,
    pub b_l: f64,
    /// `A_m(l) + 1` and `A_m(l) - 1`, each accurate where it is small
    a_plus: f64,
    a_minus: f64,
    /// one representative of a continuum of equilibria with the same energy (`d = 0`,
    /// `theta_S = 0`: the figure-eight can be clamped at any of its points)
    pub continuum: bool,
}

/// The separatrix regime of a shape: `K = v + ln 2` and `u_0`, `u_l` as phases.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Sep {
    big_k: f64,
    u0: Phase,
    ul: Phase,
}
