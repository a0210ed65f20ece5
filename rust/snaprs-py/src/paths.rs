//! Loading paths (paper Sect. 4.1): thin wrappers of `snaprs_paths`: the path itself
//! (`Path`: `snaprs_paths::Path`, eqn `thetasymeasym` for its `(d, theta_A, theta_S)`
//! form), the buckled start and its lead-in (`snaprs_paths::buckled_at_start`), and
//! `follow`: the path followed through its snaps (`snaprs_paths::follow`), as a typed
//! [`PyFollowResult`].

use crate::equilibria::PyEquilibrium;
use crate::errors::{DomainError, NumericalError, ResolutionError};
use crate::follow_result::PyFollowResult;
use pyo3::prelude::*;
use snaprs_paths::{
    buckled_at_start, buckled_start as buckled, FollowError, FollowOptions, LandingOptions, Path,
    StartError,
};
use snaprs_stability::{ScanOptions, StabilityError};

/// A piecewise-linear evolution `tau in [0, 1] -> (d, theta_0, theta_l)` through the
/// vertices (vertex `k` of `n` at `tau = k / (n - 1)`; lengths in `l`, radians).
#[pyclass(frozen, name = "Path", module = "snaprs._core")]
pub struct PyPath {
    path: Path,
}

fn path_of(func: &str, r: Result<Path, snaprs_paths::PathError>) -> PyResult<PyPath> {
    r.map(|path| PyPath { path })
        .map_err(|e| DomainError::new_err(format!("{func}: argument vertices: {e}")))
}

#[pymethods]
impl PyPath {
    /// Through the vertices `(d, theta_0, theta_l)`.
    #[new]
    fn new(vertices: Vec<(f64, f64, f64)>) -> PyResult<PyPath> {
        path_of("Path", Path::new(&vertices))
    }
    /// Through the vertices `(d, theta_A, theta_S)`: `theta_0 = theta_A - theta_S`,
    /// `theta_l = theta_A + theta_S` (eqn `thetasymeasym`).
    #[staticmethod]
    fn from_as(vertices: Vec<(f64, f64, f64)>) -> PyResult<PyPath> {
        path_of("Path.AS", Path::from_as(&vertices))
    }
    /// The vertices `(d, theta_0, theta_l)`.
    #[getter]
    fn vertices(&self) -> Vec<(f64, f64, f64)> {
        self.path
            .vertices()
            .iter()
            .map(|e| (e.d, e.theta_0, e.theta_l))
            .collect()
    }
    /// `(d, theta_0, theta_l)` at `tau` (clamped to `[0, 1]`; the vertices exactly).
    fn at(&self, tau: f64) -> PyResult<(f64, f64, f64)> {
        if tau.is_nan() {
            return Err(DomainError::new_err("Path.at: argument tau: NaN"));
        }
        let e = self.path.at(tau);
        Ok((e.d, e.theta_0, e.theta_l))
    }
    fn __repr__(&self) -> String {
        format!("Path({:?})", self.vertices())
    }
}

/// The stable buckled shape (`m = 2`, curvature sign `p` at `s = 0`) at
/// `theta_0 = theta_l = 0` and end distance `d` (paper Sect. 4.1).
#[pyfunction]
pub fn buckled_start(py: Python<'_>, d: f64, p: i64) -> PyResult<PyEquilibrium> {
    let p = u8::try_from(p).ok().filter(|&p| p <= 1).ok_or_else(|| {
        DomainError::new_err(format!("buckled_start: argument p: {p} must be 0 or 1"))
    })?;
    py.detach(|| buckled(d, p, ScanOptions::default()))
        .map(|shape| PyEquilibrium { shape })
        .ok_or_else(|| {
            DomainError::new_err(format!(
                "buckled_start: no stable buckled shape with p = {p} at d = {d}"
            ))
        })
}

/// A start: an equilibrium at the path's first end conditions, or `"buckled"`.
#[derive(FromPyObject)]
pub enum Start<'py> {
    State(PyRef<'py, PyEquilibrium>),
    Named(String),
}

/// Smallest `ds` (in `tau`): a branch keeps every step, at least `1 / ds` of them.
const DS_MIN: f64 = 1e-7;

fn options(
    max_step: f64,
    tol: f64,
    m_max: i64,
    branch: usize,
    direction: i8,
    contact: bool,
) -> PyResult<(FollowOptions, LandingOptions)> {
    // every accepted step is kept: at least 1 / ds of them along the path
    if !(max_step.is_finite() && (DS_MIN..=1.0).contains(&max_step)) {
        return Err(DomainError::new_err(format!(
            "follow: argument ds: {max_step} outside the allowed range [{DS_MIN:e}, 1]"
        )));
    }
    if !(tol.is_finite() && (1e-14..=1e-2).contains(&tol)) {
        return Err(DomainError::new_err(format!(
            "follow: argument tol: {tol} outside the allowed range [1e-14, 1e-2]"
        )));
    }
    if direction != 1 && direction != -1 {
        return Err(DomainError::new_err(format!(
            "follow: argument direction: {direction} must be +1 or -1"
        )));
    }
    let m_max = crate::convert::m_max("follow", m_max)?;
    let opts = FollowOptions {
        max_step,
        tol,
        m_max,
        branch,
        contact,
        ..FollowOptions::default()
    };
    let land = LandingOptions {
        direction,
        m_max,
        ..LandingOptions::default()
    };
    Ok((opts, land))
}

fn follow_err(e: FollowError) -> PyErr {
    match e {
        FollowError::Start => DomainError::new_err(format!("follow: argument start: {e}")),
        FollowError::Stability(StabilityError::Unresolved { .. }) => {
            ResolutionError::new_err(format!("follow: {e}"))
        }
        FollowError::Stability(StabilityError::Shape(_)) => {
            NumericalError::new_err(format!("follow: {e}"))
        }
    }
}

fn start_err(e: StartError) -> PyErr {
    match e {
        StartError::NoBuckled { .. } => DomainError::new_err(format!("follow: {e}")),
        StartError::Snaps { .. } => DomainError::new_err(format!(
            "follow: argument start: {e}; start from an Equilibrium instead"
        )),
        StartError::Follow(e) => follow_err(e),
    }
}

/// The state `start` names at the path's start, and the lead-in that brought it there.
fn start_of(
    py: Python<'_>,
    path: &Path,
    start: Start<'_>,
    p: Option<i64>,
    opts: (FollowOptions, LandingOptions),
) -> PyResult<(snaprs_elastica::Shape, Option<Py<PyFollowResult>>)> {
    let name = match start {
        Start::State(e) => return Ok((e.shape, None)),
        Start::Named(name) => name,
    };
    if name != "buckled" {
        return Err(DomainError::new_err(format!(
            "follow: argument start: '{name}' is not 'buckled' or an Equilibrium"
        )));
    }
    let p = match p {
        Some(p @ (0 | 1)) => p as u8,
        _ => {
            let p = p.map_or("None".to_string(), |p| p.to_string());
            return Err(DomainError::new_err(format!(
                "follow: argument p: {p} must be 0 or 1 with start='buckled'"
            )));
        }
    };
    let s = py
        .detach(|| buckled_at_start(path, p, opts.0, opts.1))
        .map_err(start_err)?;
    let lead_in = match &s.lead_in {
        Some((leg, r)) => Some(Py::new(py, PyFollowResult::new(py, leg, r, None)?)?),
        None => None,
    };
    Ok((s.shape, lead_in))
}

/// Follows `start` (an `Equilibrium` at the path's first end conditions, or `"buckled"`
/// with `p`: the buckled shape at `theta_0 = theta_l = 0`, brought to the path's start
/// along a straight lead-in that must not snap) along `path` through its snaps: a
/// [`PyFollowResult`].
#[pyfunction]
#[pyo3(signature = (path, start, p=None, max_step=1.0 / 64.0, tol=1e-10, m_max=2, branch=0, direction=1, self_contact=true))]
#[allow(clippy::too_many_arguments)]
pub fn follow(
    py: Python<'_>,
    path: PyRef<'_, PyPath>,
    start: Start<'_>,
    p: Option<i64>,
    max_step: f64,
    tol: f64,
    m_max: i64,
    branch: usize,
    direction: i8,
    self_contact: bool,
) -> PyResult<PyFollowResult> {
    let (opts, land) = options(max_step, tol, m_max, branch, direction, self_contact)?;
    let path = &path.path;
    let (from, lead_in) = start_of(py, path, start, p, (opts, land))?;
    let r = py
        .detach(|| snaprs_paths::follow(path, &from, opts, land))
        .map_err(follow_err)?;
    PyFollowResult::new(py, path, &r, lead_in)
}
