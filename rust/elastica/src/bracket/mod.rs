//! Where the roots of each family lie: the residual of eqn `sistPOSnoflex` sampled on a
//! grid over the family's window in `(beta, v = atanh k)`, and the cells where both of its
//! components change sign, each a seed for Newton.
//!
//! One sample of the inflectional window serves every `(m, p)`: the end amplitudes are
//! `omega_0 = asin(sin chi_0 / eta)` and `omega_l = +-asin(sin chi_l / eta) + m pi`, so
//! `F(omega_l) = +-F(.) + 2 m K` and the same for `E` (eqn `sistPOSnoflex`): four
//! incomplete integrals and the complete pair per sample, whatever `m_max`.
//!
//! - `window`: the windows' geometry (resolution, rows in `v`, the lower edge `v_min`);
//! - `sample`: the batched elliptic integrals and the inflectional end integrals;
//! - `cell`: the cells that may hold a root, their subdivision and seeds;
//! - `frame`: the `theta_A`-independent sampling ([`Frame`]) and the cells of one end
//!   condition ([`cells`]).

mod cell;
mod frame;
mod sample;
mod window;

pub use cell::{brackets, may_hold, Cell, NEAR, SPLIT_DEPTH};
pub use frame::{cells, Frame, EDGE_ROWS};
pub use window::{v_min, v_offsets, v_top, window_edge, Resolution, RESOLUTION};
