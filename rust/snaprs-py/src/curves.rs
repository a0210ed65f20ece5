//! Snap curves at fixed `d` (paper Sect. 4.1, 4.3): thin wrapper of
//! `snaprs_paths::curves`, the curves and spots as typed classes; and the shifting rule
//! (eqn `shiftingrule`) over an array, `snaprs_elastica::ends::shift_theta_a`.

use crate::equilibria::PyEquilibrium;
use crate::errors::{ConvergenceError, DomainError};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use snaprs_paths::{snap_curves as trace, CurveError, CurveOptions, CurvePoint, CurveType};

fn type_number(kind: CurveType) -> u8 {
    match kind {
        CurveType::One => 1,
        CurveType::Two => 2,
    }
}

/// A red or yellow spot on the snap curve of `type` and `p`: `(theta_A, theta_S)` and the
/// critical `state` there.
#[pyclass(frozen, name = "SpotResult", module = "snaprs._core")]
pub struct PySpot {
    #[pyo3(get, name = "type")]
    kind: u8,
    #[pyo3(get)]
    p: u8,
    #[pyo3(get, name = "theta_A")]
    theta_a: f64,
    #[pyo3(get, name = "theta_S")]
    theta_s: f64,
    #[pyo3(get)]
    state: Py<PyEquilibrium>,
}

/// One traced snap curve of `type` and `p`: per point `theta_A` (continued from the
/// origin), `theta_S`, the critical state's `energy`, `M_0`, `M_l`, `m`, and the `states`.
#[pyclass(frozen, name = "SnapCurveResult", module = "snaprs._core")]
pub struct PySnapCurve {
    #[pyo3(get, name = "type")]
    kind: u8,
    #[pyo3(get)]
    p: u8,
    #[pyo3(get, name = "theta_A")]
    theta_a: Py<PyArray1<f64>>,
    #[pyo3(get, name = "theta_S")]
    theta_s: Py<PyArray1<f64>>,
    #[pyo3(get)]
    energy: Py<PyArray1<f64>>,
    #[pyo3(get, name = "M_0")]
    m_0: Py<PyArray1<f64>>,
    #[pyo3(get, name = "M_l")]
    m_l: Py<PyArray1<f64>>,
    #[pyo3(get)]
    m: Py<PyArray1<i64>>,
    #[pyo3(get)]
    states: Vec<Py<PyEquilibrium>>,
}

/// The snap curves at `d` and their red and yellow spots.
#[pyclass(frozen, name = "SnapCurvesResult", module = "snaprs._core")]
pub struct PySnapCurves {
    #[pyo3(get)]
    d: f64,
    #[pyo3(get)]
    curves: Vec<Py<PySnapCurve>>,
    #[pyo3(get)]
    red: Vec<Py<PySpot>>,
    #[pyo3(get)]
    yellow: Vec<Py<PySpot>>,
}

fn spot(py: Python<'_>, s: &snaprs_paths::Spot) -> PyResult<Py<PySpot>> {
    let pt = &s.point;
    let state = Py::new(py, PyEquilibrium { shape: pt.shape })?;
    Py::new(
        py,
        PySpot {
            kind: type_number(s.kind),
            p: s.p,
            theta_a: pt.theta_a,
            theta_s: pt.theta_s,
            state,
        },
    )
}

fn curve(py: Python<'_>, c: &snaprs_paths::SnapCurve) -> PyResult<Py<PySnapCurve>> {
    let col = |f: &dyn Fn(&CurvePoint) -> f64| {
        PyArray1::from_vec(py, c.points.iter().map(f).collect()).unbind()
    };
    let m = |q: &CurvePoint| q.shape.end_moments().unwrap_or((f64::NAN, f64::NAN));
    let inflections = c
        .points
        .iter()
        .map(|q| i64::from(q.shape.inflections()))
        .collect();
    let states = c
        .points
        .iter()
        .map(|q| Py::new(py, PyEquilibrium { shape: q.shape }))
        .collect::<PyResult<_>>()?;
    Py::new(
        py,
        PySnapCurve {
            kind: type_number(c.kind),
            p: c.p,
            theta_a: col(&|q| q.theta_a),
            theta_s: col(&|q| q.theta_s),
            energy: col(&|q| q.shape.energy()),
            m_0: col(&|q| m(q).0),
            m_l: col(&|q| m(q).1),
            m: PyArray1::from_vec(py, inflections).unbind(),
            states,
        },
    )
}

/// Both snap curves of each `p` at `d` (type 1 and type 2, in the `theta_A - theta_S`
/// plane with `theta_A` continued from the origin), traced by continuing the fold, with
/// the red and yellow spots: a [`PySnapCurves`].
#[pyfunction]
#[pyo3(signature = (d, spacing=0.05, points=0, m_max=2, threads=None, type2=true))]
pub fn snap_curves<'py>(
    py: Python<'py>,
    d: f64,
    spacing: f64,
    points: i64,
    m_max: i64,
    threads: Option<i64>,
    type2: bool,
) -> PyResult<PySnapCurves> {
    if !(d.is_finite() && d > 0.0 && d < 1.0) {
        return Err(DomainError::new_err(format!(
            "snap_curves: argument d: {d} outside the allowed range (0, 1) (units of l)"
        )));
    }
    if !(spacing.is_finite() && (1e-4..=0.5).contains(&spacing)) {
        return Err(DomainError::new_err(format!(
            "snap_curves: argument spacing: {spacing} outside the allowed range [1e-4, 0.5]"
        )));
    }
    let points = crate::convert::size("snap_curves", "points", points)?;
    if points > 1_000_000 {
        return Err(DomainError::new_err(format!(
            "snap_curves: argument points: {points} outside the allowed range [0, 1000000]"
        )));
    }
    let opts = CurveOptions {
        spacing,
        points,
        m_max: crate::convert::m_max("snap_curves", m_max)?,
        threads: crate::n_threads("snap_curves", threads)?,
        type2,
        ..CurveOptions::default()
    };
    let r = py.detach(|| trace(d, opts)).map_err(|e| match e {
        CurveError::Distance(_) => DomainError::new_err(format!("snap_curves: argument d: {e}")),
        _ => ConvergenceError::new_err(format!("snap_curves: {e}")),
    })?;
    let spots = |v: &[snaprs_paths::Spot]| -> PyResult<Vec<Py<PySpot>>> {
        v.iter().map(|s| spot(py, s)).collect()
    };
    Ok(PySnapCurves {
        d: r.d,
        curves: r
            .curves
            .iter()
            .map(|c| curve(py, c))
            .collect::<PyResult<_>>()?,
        red: spots(&r.red)?,
        yellow: spots(&r.yellow)?,
    })
}

/// The `d` below which the type 2 curve meets `theta_S = 0` at a yellow spot (paper Sect.
/// 4.3, footnote: `d <= 0.369 l`), `snaprs_paths::curves::yellow_threshold`: `(d, error,
/// d_coarse, d_fine)`, the root of the criterion on two grids and Richardson's value.
#[pyfunction]
pub fn yellow_threshold(py: Python<'_>) -> PyResult<(f64, f64, f64, f64)> {
    py.detach(snaprs_paths::curves::yellow_threshold)
        .map(|t| (t.d, t.error, t.d_coarse, t.d_fine))
        .ok_or_else(|| {
            ConvergenceError::new_err(
                "yellow_threshold: the criterion has no sign change in d in [0.30, 0.45]",
            )
        })
}

/// `theta_A` shifted into `[-pi, pi]` by eqn `shiftingrule`, elementwise (a new array).
#[pyfunction]
pub fn shifted<'py>(
    py: Python<'py>,
    theta_a: PyReadonlyArray1<'py, f64>,
) -> Bound<'py, PyArray1<f64>> {
    let out: Vec<f64> = theta_a
        .as_array()
        .iter()
        .map(|&a| snaprs_elastica::ends::shift_theta_a(a))
        .collect();
    PyArray1::from_vec(py, out)
}
