//! Snap curves at fixed `d`: thin wrapper of `snaprs_paths::curves`.

use crate::equilibria::PyEquilibrium;
use crate::errors::{ConvergenceError, DomainError};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use snaprs_paths::{snap_curves as trace, CurveError, CurveOptions, CurvePoint, CurveType};

fn type_number(kind: CurveType) -> u8 {
    match kind {
        CurveType::One => 1,
        CurveType::Two => 2,
    }
}

fn spot<'py>(
    py: Python<'py>,
    kind: CurveType,
    p: u8,
    pt: &CurvePoint,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("type", type_number(kind))?;
    d.set_item("p", p)?;
    d.set_item("theta_A", pt.theta_a)?;
    d.set_item("theta_S", pt.theta_s)?;
    d.set_item("state", PyEquilibrium { shape: pt.shape })?;
    Ok(d)
}

/// Both snap curves of each `p` at `d` (type 1 and type 2, in the `theta_A - theta_S`
/// plane with `theta_A` continued from the origin), traced by continuing the fold, with
/// the red and yellow spots: a dict `{d, curves: [{type, p, theta_A, theta_S, energy, M_0,
/// M_l, m, states}], red: [{type, p, theta_A, theta_S, state}], yellow: [...]}`.
#[pyfunction]
#[pyo3(signature = (d, spacing=0.05, points=0, m_max=2, threads=None, type2=true))]
pub fn snap_curves<'py>(
    py: Python<'py>,
    d: f64,
    spacing: f64,
    points: usize,
    m_max: u32,
    threads: Option<usize>,
    type2: bool,
) -> PyResult<Bound<'py, PyDict>> {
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
    if points > 1_000_000 {
        return Err(DomainError::new_err(format!(
            "snap_curves: argument points: {points} outside the allowed range [0, 1000000]"
        )));
    }
    let opts = CurveOptions {
        spacing,
        points,
        m_max,
        threads: crate::n_threads(threads),
        type2,
        ..CurveOptions::default()
    };
    let r = py.detach(|| trace(d, opts)).map_err(|e| match e {
        CurveError::Distance(_) => DomainError::new_err(format!("snap_curves: argument d: {e}")),
        _ => ConvergenceError::new_err(format!("snap_curves: {e}")),
    })?;
    let out = PyDict::new(py);
    out.set_item("d", r.d)?;
    let mut curves = Vec::new();
    for c in &r.curves {
        let cd = PyDict::new(py);
        cd.set_item("type", type_number(c.kind))?;
        cd.set_item("p", c.p)?;
        let col = |f: &dyn Fn(&CurvePoint) -> f64| {
            PyArray1::from_vec(py, c.points.iter().map(f).collect())
        };
        cd.set_item("theta_A", col(&|q| q.theta_a))?;
        cd.set_item("theta_S", col(&|q| q.theta_s))?;
        cd.set_item("energy", col(&|q| q.shape.energy()))?;
        let m = |q: &CurvePoint| q.shape.end_moments().unwrap_or((f64::NAN, f64::NAN));
        cd.set_item("M_0", col(&|q| m(q).0))?;
        cd.set_item("M_l", col(&|q| m(q).1))?;
        cd.set_item(
            "m",
            PyArray1::from_vec(
                py,
                c.points
                    .iter()
                    .map(|q| i64::from(q.shape.inflections()))
                    .collect(),
            ),
        )?;
        let states: Vec<PyEquilibrium> = c
            .points
            .iter()
            .map(|q| PyEquilibrium { shape: q.shape })
            .collect();
        cd.set_item("states", states)?;
        curves.push(cd);
    }
    out.set_item("curves", curves)?;
    let spots = |v: &[snaprs_paths::Spot]| -> PyResult<Vec<Bound<'py, PyDict>>> {
        v.iter().map(|s| spot(py, s.kind, s.p, &s.point)).collect()
    };
    out.set_item("red", spots(&r.red)?)?;
    out.set_item("yellow", spots(&r.yellow)?)?;
    Ok(out)
}
