//! Loading paths: thin wrapper of `snaprs_paths::run` (the path followed through its snaps).

use crate::equilibria::PyEquilibrium;
use crate::errors::{DomainError, ResolutionError};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use snaprs_elastica::Family;
use snaprs_paths::{
    run, End, EventKind, FollowError, FollowOptions, LandingOptions, Path, SnapType, Step,
};
use snaprs_stability::StabilityError;

/// Follows `start` along the piecewise-linear path through `vertices` (`(d, theta_0,
/// theta_l)`, or `(d, theta_A, theta_S)` with `as_`) through its snaps: a dict of per-step
/// arrays over all branches (`segment`: the branch's index, which grows at each snap), the
/// end of the last branch (`"completed"`, `"snap"`: a snap without landing, `"lost"`), and
/// `events`, each a dict with `kind`, `tau` and its states; a snap's also has `tau_upper`,
/// `tau_critical` and `critical` (None where the direct solve did not converge),
/// `landing`, `energy_release` and `snap_type` (None, with `landing_error`, where no
/// landing was found).
#[pyfunction]
#[pyo3(signature = (vertices, start, as_=false, max_step=1.0 / 64.0, tol=1e-10, m_max=2, branch=0, direction=1))]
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
    direction: i8,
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
    if direction != 1 && direction != -1 {
        return Err(DomainError::new_err(format!(
            "follow: argument direction: {direction} must be +1 or -1"
        )));
    }
    let opts = FollowOptions {
        max_step,
        tol,
        m_max,
        branch,
        ..FollowOptions::default()
    };
    let land = LandingOptions {
        direction,
        m_max,
        ..LandingOptions::default()
    };
    let shape = start.shape;
    let r = py
        .detach(|| run(&path, &shape, opts, land))
        .map_err(|e| match e {
            FollowError::Start => DomainError::new_err(format!("follow: argument start: {e}")),
            FollowError::Stability(StabilityError::Unresolved { .. }) => {
                ResolutionError::new_err(format!("follow: {e}"))
            }
            FollowError::Stability(_) => {
                pyo3::exceptions::PyArithmeticError::new_err(format!("follow: {e}"))
            }
        })?;
    let steps: Vec<(usize, &Step)> = r
        .branches
        .iter()
        .enumerate()
        .flat_map(|(k, b)| b.steps.iter().map(move |s| (k, s)))
        .collect();
    let dict = PyDict::new(py);
    let col = |f: &dyn Fn(&Step) -> f64| -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, steps.iter().map(|(_, s)| f(s)).collect())
    };
    let ints = |f: &dyn Fn(&Step) -> i64| -> Bound<'py, PyArray1<i64>> {
        PyArray1::from_vec(py, steps.iter().map(|(_, s)| f(s)).collect())
    };
    dict.set_item("tau", col(&|s| s.tau))?;
    dict.set_item("d", col(&|s| s.shape.ends.d))?;
    dict.set_item("theta_0", col(&|s| s.shape.ends.theta_0))?;
    dict.set_item("theta_l", col(&|s| s.shape.ends.theta_l))?;
    dict.set_item("beta", col(&|s| s.shape.beta))?;
    dict.set_item("modulus", col(&|s| s.shape.k))?;
    dict.set_item("energy", col(&|s| s.shape.energy()))?;
    let moment = |s: &Step| s.shape.end_moments().unwrap_or((f64::NAN, f64::NAN));
    dict.set_item("M_0", col(&|s| moment(s).0))?;
    dict.set_item("M_l", col(&|s| moment(s).1))?;
    dict.set_item("R_x", col(&|s| s.shape.reactions().0))?;
    dict.set_item("R_y", col(&|s| s.shape.reactions().1))?;
    dict.set_item("m", ints(&|s| i64::from(s.shape.inflections())))?;
    dict.set_item("p", ints(&|s| s.shape.p().map(i64::from).unwrap_or(-1)))?;
    dict.set_item(
        "inflectional",
        ints(&|s| i64::from(matches!(s.shape.family, Family::Inflectional { .. }))),
    )?;
    dict.set_item(
        "segment",
        PyArray1::from_vec(py, steps.iter().map(|(k, _)| *k as i64).collect()),
    )?;
    dict.set_item(
        "stable",
        PyArray1::from_vec(py, steps.iter().map(|(_, s)| s.stable).collect()),
    )?;
    dict.set_item(
        "critical",
        PyArray1::from_vec(py, steps.iter().map(|(_, s)| s.critical).collect()),
    )?;
    let states: Vec<PyEquilibrium> = steps
        .iter()
        .map(|(_, s)| PyEquilibrium { shape: s.shape })
        .collect();
    dict.set_item("states", states)?;
    let eq = |shape| PyEquilibrium { shape };
    let events = PyList::empty(py);
    for (k, b) in r.branches.iter().enumerate() {
        for e in &b.events {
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
            ev.set_item("before", eq(e.before))?;
            ev.set_item("after", eq(e.after))?;
            let branches: Vec<PyEquilibrium> = e.branches.iter().map(|&s| eq(s)).collect();
            ev.set_item("branches", branches)?;
            ev.set_item("beyond", e.beyond)?;
            events.append(ev)?;
        }
        let Some(snap) = r.snaps.get(k) else {
            continue;
        };
        let ev = PyDict::new(py);
        ev.set_item("kind", "snap")?;
        ev.set_item("regular", snap.regular)?;
        ev.set_item("tau", snap.tau)?;
        ev.set_item("tau_upper", snap.upper)?;
        ev.set_item("before", eq(b.steps.last().expect("a step").shape))?;
        match snap.critical {
            Some((tc, sh)) => {
                ev.set_item("tau_critical", tc)?;
                ev.set_item("critical", eq(sh))?;
            }
            None => {
                ev.set_item("tau_critical", py.None())?;
                ev.set_item("critical", py.None())?;
            }
        }
        match &snap.landing {
            Ok(l) => {
                ev.set_item("landing", eq(l.shape))?;
                ev.set_item("after", eq(l.shape))?;
                ev.set_item("energy_release", l.energy_release)?;
                ev.set_item("landing_error", py.None())?;
            }
            Err(e) => {
                ev.set_item("landing", py.None())?;
                ev.set_item("after", py.None())?;
                ev.set_item("energy_release", py.None())?;
                ev.set_item("landing_error", e.to_string())?;
            }
        }
        ev.set_item(
            "snap_type",
            match snap.snap_type {
                Some(SnapType::One) => Some(1),
                Some(SnapType::Two) => Some(2),
                None => None,
            },
        )?;
        events.append(ev)?;
    }
    dict.set_item("events", events)?;
    let last = r.branches.last().expect("at least one branch");
    let end = match last.end {
        End::Completed => "completed",
        End::Lost { .. } => "lost",
        End::Snap { .. } => "snap",
    };
    dict.set_item("end", end)?;
    Ok(dict)
}
