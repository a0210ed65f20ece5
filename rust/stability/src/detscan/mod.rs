//! `det A(zeta)` of eqn `solveeq2` and its roots in `[0, 1]`.
//!
//! The three problems `phi^(2)`, `phi^(3)`, `phi^(4)` (`phi'' + zeta w phi = f` with
//! `f = 0, sin theta, cos theta`; `phi^(1)` drops out as `C_1 = 0`) are integrated together
//! by Numerov's method on the profile's uniform grid (global error `O(h^4)`, started by a
//! fifth-order Taylor step), the six integrals of `A` by Simpson's rule on the same nodes,
//! and the `zeta`-derivative of everything by differentiating the recursion itself, so that
//! `d det A / d zeta` is exact for the computed `det A`.
//!
//! The scan samples `det A` and its derivative on `[0, 1]`; between two samples a sign
//! change is a root, refined by safeguarded Newton; without one, the cubic Hermite
//! interpolant of the two samples reveals an interior extremum that may dip through zero
//! (a close pair of roots) or touch it (a double root), which a sign-change scan alone
//! misses: the determinant is evaluated there, and the pair bracketed or the tangency
//! located by a golden-section search of `|det A|`.
//!
//! - `numerov`: the integration of the three problems and `det A` with its derivative;
//! - `orthonormal`: the orthonormalisation that keeps the columns independent under tension;
//! - `scan`: the sampled scan of `[0, 1]` guided by the counting function;
//! - `refine`: the roots of one interval: isolation by the count, safeguarded Newton on
//!   `det A`, the Hermite interpolant's extrema and the tangencies.

mod numerov;
mod orthonormal;
mod refine;
mod scan;

pub use numerov::{det_a, det_value, integrate, ortho_every, Integration, ORTHO_EVERY};
pub use refine::Root;
pub(crate) use scan::{count_at, count_error};
pub use scan::{scan, scan_profile, zeta_grid, DetScan, ScanOptions};
