//! # snaprs-maps
//!
//! Maps of the stable equilibria of the strip over a plane of end rotations at a fixed end
//! distance `d` (Cazzolli & Dal Corso 2019, Sect. 4, Figs. `fig_map06inclined`,
//! `fig_map06abs`), and the grey lines across them where the number of inflection points of
//! a stable state changes (null moment at one end: the clamped-hinged strip).
//!
//! - [`point`]: the stable states at one end condition, enumerated or continued from a
//!   neighbour;
//! - [`grid`]: a map over a grid, in independent tiles of cells, enumerating only on a
//!   lattice and along the region boundaries;
//! - [`grey_lines`]: the grey lines, traced from the clamped-hinged condition directly.

pub mod grey_lines;
pub mod grid;
pub mod point;

pub use grid::{run_map, run_tile, tiles, MapGrid, MapSpec, Plane, Tile, TileResult};
pub use point::{flags, Point, PointOptions, StableState};
