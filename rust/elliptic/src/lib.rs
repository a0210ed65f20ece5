//! # snaprs-elliptic
//!
//! Legendre elliptic integrals and Jacobi elliptic functions as the elastica needs them:
//! unbounded amplitudes (rotations of many turns), moduli up to and including `k = 1`
//! (the separatrix of the elastica, where `K(k)` diverges) and beyond it (`k > 1`, the
//! paper's `xi > 1`).
//!
//! ## Conventions
//! Every function takes the **modulus** `k` (as in the paper and DLMF), *not* the
//! parameter `m = k^2` of scipy and mpmath: scipy's `ellipkinc(phi, m)` is
//! `ellipf(phi, sqrt(m))` here. Internally the complementary parameter is formed as
//! `k'^2 = (1 - k)(1 + k)`, never as `1 - k*k`.
//!
//! | function | definition | domain |
//! |---|---|---|
//! | [`ellipf`] | `F(phi,k) = int_0^phi dt / sqrt(1 - k^2 sin^2 t)` | any `phi` for `k < 1`; `|phi| < pi/2` at `k = 1` (else `+-inf`); `|phi| <= arcsin(1/k)` for `k > 1` |
//! | [`ellipeinc`] | `E(phi,k) = int_0^phi sqrt(1 - k^2 sin^2 t) dt` | any `phi` for `k <= 1`; `|phi| <= arcsin(1/k)` for `k > 1` |
//! | [`ellipk`], [`ellipe`] | `K(k) = F(pi/2, k)`, `E(k) = E(pi/2, k)` | `|k| <= 1` (`K(1) = inf`) |
//! | [`ellipj`] | `sn, cn, dn, am` with `F(am(u,k), k) = u` | any `u`, any `k` |
//! | [`jacobi_epsilon`] | `eps(u,k) = int_0^u dn^2(t,k) dt` | any `u`, any `k` |
//!
//! Identities that hold to rounding (checked in the tests):
//! `F(pi/2, k) = K(k)`; `F(phi + n pi, k) = F(phi, k) + 2 n K(k)`;
//! `sn^2 + cn^2 = 1`; `dn^2 + k^2 sn^2 = 1`; `F(am(u, k), k) = u` for `k < 1`;
//! Legendre's relation `E K' + E' K - K K' = pi/2`.
//!
//! ```
//! use snaprs_elliptic::{ellipf, ellipk, ellipj};
//! let k = 0.7;
//! assert!((ellipf(std::f64::consts::FRAC_PI_2, k).unwrap() - ellipk(k).unwrap()).abs() < 1e-15);
//! let j = ellipj(0.3, k).unwrap();
//! assert!((j.sn * j.sn + j.cn * j.cn - 1.0).abs() < 1e-15);
//! ```
//!
//! Accuracy is measured against mpmath tables (`tests/data/elliptic_reference.tsv`) in ulp,
//! divided by the condition number of the function in its first argument; the budgets
//! (4 ulp for `F`, `am`, `sn`, `cn`, `dn`; 16 ulp for `E` and `eps`) are asserted by
//! `tests/accuracy.rs`. Errors are typed ([`EllipticError`]); nothing panics.

pub mod accuracy;
mod angle;
pub mod batch;
mod carlson;
mod dd;
mod error;
mod jacobi;
mod legendre;
mod modulus;
mod pulse;
mod reduce;
mod trig;

pub use carlson::{rf, rf_lanes, rf_rd, rf_rd_lanes, rf_rd_x4, rf_x4};
pub use error::EllipticError;
pub use jacobi::{
    ellipj, ellipj_reciprocal, ellipj_with, epsilon_reciprocal, epsilon_with, jacobi_epsilon,
    Jacobi, Series,
};
pub use legendre::{e_with, ellipeinc, ellipf, f_with, EPlan, FPlan};
pub use modulus::{complete_k_dd_lanes, ellipe, ellipk, Modulus};
pub use reduce::reduce_pi;
