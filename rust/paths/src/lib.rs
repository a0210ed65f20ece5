//! # snaprs-paths
//!
//! Quasi-static loading paths of the strip with controlled ends (Cazzolli & Dal Corso 2019,
//! Sect. 4.1): the end conditions evolve with a time-like parameter `tau`, the strip
//! follows its equilibrium branch while that stays stable, and where it stops being stable
//! (a fold of the response: snap-back) the point is located by bisection, as the paper does.
//!
//! - [`path`]: a piecewise-linear evolution `tau -> (d, theta_0, theta_l)`;
//! - [`follow`](mod@follow): a whole path through its snaps ([`follow()`]), followed on from
//!   each landing; one branch followed to its end ([`follow_branch`]: continuation with step
//!   control, stability judged at every step), its events and pitchforks;
//! - [`critical`]: the critical condition (`det J = 0` with the end conditions) solved
//!   directly, the independent check of the bisection, and [`regular_fold`];
//! - [`landing`](mod@landing): where the strip lands after a snap (energy descent of a
//!   discrete strip from the critical shape, polished analytically), the energy released
//!   (Sect. 4.5) and the snap type (Sect. 4.1);
//! - [`curves`]: the snap curves at fixed `d` (Sect. 4.1) traced by continuing the fold in
//!   the second parameter, and their red and yellow spots (Sect. 4.3);
//! - [`domain`]: the domain maps per `p` (Sect. 4.1): the state reached from the buckled
//!   start at each point of the plane, by a flood fill of continuations;
//! - [`surface`]: the universal snap surfaces (Sect. 4.2) from sections at many `d`;
//! - [`start`]: the buckled start, and the lead-in that brings it to a path's start.

pub mod critical;
pub mod critical_edge;
pub mod critical_grey;
pub mod curves;
pub mod domain;
pub mod follow;
pub mod landing;
pub mod path;
pub mod start;
pub mod surface;

pub use critical::{critical_point, regular_fold};
pub use critical_edge::edge_critical_point;
pub use critical_grey::grey_critical_point;
pub use curves::{
    snap_curves, CurveError, CurveOptions, CurvePoint, CurveType, SnapCurve, SnapCurves, Spot,
};
pub use domain::{domain_map, domain_map_cancellable, DomainMap, DomainMapError, DomainOptions};
pub use follow::{
    critical_of, follow, follow_branch, follow_branch_from, Branch, End, Event, EventKind,
    FollowError, FollowOptions, FollowedPath, Snap, Step, MAX_SNAPS,
};
pub use landing::{
    landing, mean_rotation, snap_type, Discrete, Landing, LandingError, LandingOptions, SnapType,
};
pub use path::{Path, PathError};
pub use start::{buckled_at_start, buckled_start, lead_in_path, BuckledStart, StartError};
