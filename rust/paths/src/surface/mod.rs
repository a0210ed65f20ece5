//! The universal snap surfaces (paper Sect. 4.2, Fig. `snap3d`; the spots of Sect. 4.3):
//! the critical end conditions of snap type 1 and type 2 over `(d, theta_A, theta_S)`,
//! built from sections at many `d` (the fold traced at each `d`, [`crate::curves`]).
//!
//! # Method
//! 1. **A section** ([`section`]): at fixed `d` only the snap curve of `p = 0` on the side
//!    `theta_A > 0` is traced (the other octants follow by the mirror symmetries, eqn
//!    `mirrorconds`, which the tests check rather than impose); in the parametrisation of
//!    [`param`] (`z`, `g`: smooth through the cusp and the red spot) the critical
//!    condition is solved at the Lobatto nodes of `z` on lines of constant `x`
//!    ([`crate::critical_point`]), doubling the nodes until the Chebyshev interpolant of
//!    `g` ([`chebyshev`]) is within a quarter of the tolerance; the landing of each node's
//!    critical state ([`crate::landing()`]).
//! 2. **Between sections** ([`Interpolant`]): Lagrange interpolation in `d` (quintic, [`STENCIL`]) at
//!    fixed `z`. The sections' `d` are chosen by the caller (the Python layer refines an
//!    interval where the section at its midpoint, held back, differs from the
//!    interpolation of the others by more than the tolerance); each section depends on
//!    its `d` only, so a surface is the same for any tiling, thread count or executor.
//!
//! # Files
//! - `mod.rs` (this file); `types.rs`: options, sections, points, errors;
//! - `param.rs`: the parametrisation `x, value <-> z, g` of each type;
//! - `chebyshev.rs`: Lobatto nodes, coefficients, evaluation, the tail estimate;
//! - `section.rs`: one section, and a tile of them ([`sections`]);
//! - `interp.rs`: [`Interpolant`], the evaluation between sections.

pub mod chebyshev;
mod interp;
pub mod param;
mod section;
mod types;

pub use interp::{Interpolant, InterpolantError, STENCIL};
pub use section::{section, sections, G_FLOOR};
pub use types::{Section, SurfaceError, SurfaceOptions, SurfacePoint};
