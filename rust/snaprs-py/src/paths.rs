//! Loading paths: thin wrapper of `snaprs_paths::follow` and its critical point.

use crate::equilibria::PyEquilibrium;
use crate::errors::{DomainError, ResolutionError};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use snaprs_elastica::Family;
use snaprs_paths::{
    critical_of, follow as follow_path, End, EventKind, FollowError, FollowOptions, Path,
};
use snaprs_stability::StabilityError;

/// Follows `start` along the piecewise-linear path through `vertices` (`(d, theta_0,
/// theta_l)`, or `(d, theta_A, theta_S)` with `as_`): a dict of per-step arrays, the end
/// (`"completed"`, `"snap"`, `"lost"`) and, for a snap, `tau` by bisection (`tau_snap`,
/// with `tau_upper`) and by the direct solve of the critical condition (`tau_critical`,
/// None where it did not converge) with the critical equilibrium.
#[pyfunction]
#[pyo3(signature = (vertices, start, as_=false, max_step=1.0 / 64.0, tol=1e-10, m_max=2, branch=0))]
#[allow(clippy::too_many_arguments)]
pub fn follow<'py>(
    py: Python<'py>,
    vertices: Vec<(f64, f64, f64)>,
    start: PyRef<'py, PyEquilibrium>,
    as_: bool,
    max_step: f64,
    tol: f64,
    m_max: u32,
    branch: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let path = if as_ {
        Path::from_as(&vertices)
    } else {
        Path::new(&vertices)
    }
    .map_err(|e| DomainError::new_err(format!("follow: argument path: {e}")))?;
    if !(max_step.is_finite() && max_step > 0.0 && max_step <= 1.0) {
        return Err(DomainError::new_err(format!(
            "follow: argument ds: {max_step} outside the allowed range (0, 1]"
        )));
    }
    if !(tol.is_finite() && (1e-14..=1e-2).contains(&tol)) {
        return Err(DomainError::new_err(format!(
            "follow: argument tol: {tol} outside the allowed range [1e-14, 1e-2]"
        )));
    }
    let opts = FollowOptions {
        max_step,
        tol,
        m_max,
        branch,
        ..FollowOptions::default()
    };
    let shape = start.shape;
    let (branch, critical) = py
        .detach(|| {
            follow_path(&path, &shape, opts).map(|b| {
                let c = critical_of(&path, &b);
                (b, c)
            })
        })
        .map_err(|e| match e {
            FollowError::Start => DomainError::new_err(format!("follow: argument start: {e}")),
            FollowError::Stability(StabilityError::Unresolved { .. }) => {
                ResolutionError::new_err(format!("follow: {e}"))
            }
            FollowError::Stability(_) => {
                pyo3::exceptions::PyArithmeticError::new_err(format!("follow: {e}"))
            }
        })?;
    let dict = PyDict::new(py);
    let col = |f: &dyn Fn(&snaprs_paths::Step) -> f64| -> Vec<f64> {
        branch.steps.iter().map(f).collect()
    };
    let arr = |v: Vec<f64>| PyArray1::from_vec(py, v);
    dict.set_item("tau", arr(col(&|s| s.tau)))?;
    dict.set_item("d", arr(col(&|s| s.shape.ends.d)))?;
    dict.set_item("theta_0", arr(col(&|s| s.shape.ends.theta_0)))?;
    dict.set_item("theta_l", arr(col(&|s| s.shape.ends.theta_l)))?;
    dict.set_item("beta", arr(col(&|s| s.shape.beta)))?;
    dict.set_item("modulus", arr(col(&|s| s.shape.k)))?;
    dict.set_item("energy", arr(col(&|s| s.shape.energy())))?;
    let moments: Vec<(f64, f64)> = branch
        .steps
        .iter()
        .map(|s| s.shape.end_moments().unwrap_or((f64::NAN, f64::NAN)))
        .collect();
    dict.set_item("M_0", arr(moments.iter().map(|m| m.0).collect()))?;
    dict.set_item("M_l", arr(moments.iter().map(|m| m.1).collect()))?;
    dict.set_item("R_x", arr(col(&|s| s.shape.reactions().0)))?;
    dict.set_item("R_y", arr(col(&|s| s.shape.reactions().1)))?;
    let ints = |f: &dyn Fn(&snaprs_paths::Step) -> i64| -> Vec<i64> {
        branch.steps.iter().map(f).collect()
    };
    dict.set_item(
        "m",
        PyArray1::from_vec(py, ints(&|s| s.shape.inflections() as i64)),
    )?;
    dict.set_item(
        "p",
        PyArray1::from_vec(py, ints(&|s| s.shape.p().map(i64::from).unwrap_or(-1))),
    )?;
    dict.set_item(
        "inflectional",
        PyArray1::from_vec(
            py,
            ints(&|s| i64::from(matches!(s.shape.family, Family::Inflectional { .. }))),
        ),
    )?;
    dict.set_item(
        "stable",
        PyArray1::from_vec(py, branch.steps.iter().map(|s| s.stable).collect()),
    )?;
    dict.set_item(
        "critical",
        PyArray1::from_vec(py, branch.steps.iter().map(|s| s.critical).collect()),
    )?;
    let states: Vec<PyEquilibrium> = branch
        .steps
        .iter()
        .map(|s| PyEquilibrium { shape: s.shape })
        .collect();
    dict.set_item("states", states)?;
    let events = PyList::empty(py);
    for e in &branch.events {
        let ev = PyDict::new(py);
        ev.set_item(
            "kind",
            match e.kind {
                EventKind::MChange => "m_change",
                EventKind::PChange => "p_change",
                EventKind::Shift => "shift",
                EventKind::Bifurcation => "bifurcation",
            },
        )?;
        ev.set_item("tau", e.tau)?;
        ev.set_item("before", PyEquilibrium { shape: e.before })?;
        ev.set_item("after", PyEquilibrium { shape: e.after })?;
        let branches: Vec<PyEquilibrium> = e
            .branches
            .iter()
            .map(|&shape| PyEquilibrium { shape })
            .collect();
        ev.set_item("branches", branches)?;
        ev.set_item("beyond", e.beyond)?;
        events.append(ev)?;
    }
    dict.set_item("events", events)?;
    match branch.end {
        End::Completed => dict.set_item("end", "completed")?,
        End::Lost { tau } => {
            dict.set_item("end", "lost")?;
            dict.set_item("tau_end", tau)?;
        }
        End::Snap { tau, upper } => {
            dict.set_item("end", "snap")?;
            dict.set_item("tau_snap", tau)?;
            dict.set_item("tau_upper", upper)?;
            match critical {
                Some((tc, sh)) => {
                    dict.set_item("tau_critical", tc)?;
                    dict.set_item("critical_state", PyEquilibrium { shape: sh })?;
                }
                None => {
                    dict.set_item("tau_critical", py.None())?;
                    dict.set_item("critical_state", py.None())?;
                }
            }
        }
    }
    Ok(dict)
}
