//! # snaprs-stability
//!
//! Stability of an equilibrium of the strip with controlled ends (Cazzolli & Dal Corso
//! 2019, Sect. 3.1): the second variation of the energy (eqn `varia2`) on the perturbations
//! allowed by the constraints (`phi(0) = phi(l) = 0` and eqns `isoperim`) is positive
//! definite iff `det A(zeta)` has no root for `zeta` in `[0, 1]` (eqn `solveeq2`).
//!
//! - [`profile`]: the equilibrium sampled once (`theta`, the weight `w = gamma^2 cos(theta -
//!   beta)`) and reused for every `zeta`;
//! - [`detscan`]: `det A(zeta)` and its `zeta`-derivative by Numerov integration, the scan
//!   of `[0, 1]` that brackets sign changes and detects near-tangencies, roots refined
//!   to 1e-12;
//! - [`grid`]: the graded grid of an equilibrium under high load (`gamma l > 1024`),
//!   fine in its boundary layers; the verdict on it (`graded`: the counting function,
//!   each eigenvalue extrapolated from the grid and its halving);
//! - [`kkt`]: the algebra of a tridiagonal form under two constraints (the bordered
//!   matrix's solves and inertia), for the counting function and the landing's discrete
//!   strip;
//! - [`galerkin`](mod@galerkin): the independent cross-check, `delta^2 V` on a sine basis with the two
//!   constraints projected out, whose negative eigenvalues count the unstable modes;
//! - [`reduced`]: the energy reduced onto the constraint manifold along the sliding mode
//!   of a full period (null curvature at both ends);
//! - [`slide`]: the energy reduced along the slide of a loop between straight tails (a
//!   critical root at 1 under tension);
//! - [`verdict`]: stable / unstable / critical, with higher-order variations at
//!   `zeta = 1`;
//! - [`stable`]: the stable equilibria at one end condition (every equilibrium, each
//!   judged), what the binding's `stable_equilibria` and the maps' points use.

pub mod counting;
pub mod detscan;
pub mod galerkin;
pub mod graded;
pub mod grid;
pub mod kkt;
pub mod profile;
pub mod reduced;
pub mod slide;
pub mod stable;
pub mod verdict;

pub use counting::count_below;
pub use detscan::{det_a, scan, DetScan, ScanOptions};
pub use galerkin::{galerkin, Galerkin, GalerkinOptions};
pub use kkt::{Kkt, KktSolve};
pub use profile::{Profile, StabilityError};
pub use reduced::{is_full_period, sliding_quartic, SlidingQuartic};
pub use slide::{loop_slide, LoopSlide};
pub use stable::{
    judged, stable_among, stable_equilibria, stable_equilibria_framed, StableState, StableStates,
    VerdictBy,
};
pub use verdict::{judge, stability, Judgement, Stability, Verdict};
