//! # snaprs-elastica
//!
//! Equilibria of an inextensible elastic strip whose ends are kinematically controlled
//! (Cazzolli & Dal Corso 2019, Sect. 2-3): the end conditions ([`Ends`]), one elastica
//! through them given its family and parameters ([`Shape`]), with the end-condition
//! residual of eqn `sistPOSnoflex`, the load, energy, reactions, end moments and fields.
//! Units: `l = 1`, `B = 1`.

pub mod bracket;
pub mod continuation;
pub mod corner;
pub mod ends;
pub mod enumerate;
pub mod limits;
pub mod newton;
pub mod roots;
pub mod separatrix;
pub mod shape;
pub mod tails;

pub use bracket::{Frame, Resolution};
pub use continuation::{continued, energy_and_moments, neighbours};
pub use ends::{Ends, EndsError};
pub use enumerate::{equilibria, equilibria_framed, equilibria_with, families, seeded};
pub use limits::LimitError;
pub use newton::{newton, shape_at, NewtonError};
pub use roots::brent;
pub use shape::{ContactPair, Family, SelfContact, Shape, ShapeError, ShapeParts, EXACT_HINGE_KC};
