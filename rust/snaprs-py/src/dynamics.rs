//! `simulate_rod`: the dynamic strip of `snaprs_dynamics` (paper Sect. 5.2, Sim. I/II),
//! run with the GIL released, Ctrl-C polled and progress reported; the history returned
//! as a dict of numpy arrays (wrapped in `snaprs.dynamics.RodHistory`). Conversion only.

use crate::equilibria::PyEquilibrium;
use crate::errors::{ConvergenceError, DomainError};
use crate::pool::interruptible_progress;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use snaprs_dynamics::{
    simulate, Contact, DynamicsError, Effects, Keyframes, Options, Rayleigh, Rearm, Snap,
    CONTACT_STIFFNESS,
};
use std::sync::atomic::Ordering;

fn error(e: DynamicsError) -> PyErr {
    match e {
        DynamicsError::Argument { arg, msg } => {
            DomainError::new_err(format!("simulate_rod: argument {arg}: {msg}"))
        }
        DynamicsError::Start(m) => {
            DomainError::new_err(format!("simulate_rod: argument start: {m}"))
        }
        DynamicsError::Convergence { .. } => {
            ConvergenceError::new_err(format!("simulate_rod: {e}"))
        }
        DynamicsError::Cancelled => pyo3::exceptions::PyKeyboardInterrupt::new_err("interrupted"),
    }
}

/// The run; see `snaprs.dynamics.simulate_rod` for the arguments and units.
#[pyfunction]
#[pyo3(signature = (t, d, theta_0, theta_l, start, *, damping=None, axial_stiffness=None,
    gravity=None, thickness=None, contact_stiffness=None, elements=100, dt=None, adaptive=true, tolerance=None, newton_tolerance=None, rho_inf=0.8,
    snap_kinetic_energy=0.5, snap_rearm=Some((0.1, 1.0)), sample_every=None, shapes_at=Vec::new(), progress=None))]
#[allow(clippy::too_many_arguments)] // the binding's arguments, checked in one place
pub fn simulate_rod<'py>(
    py: Python<'py>,
    t: PyReadonlyArray1<'py, f64>,
    d: PyReadonlyArray1<'py, f64>,
    theta_0: PyReadonlyArray1<'py, f64>,
    theta_l: PyReadonlyArray1<'py, f64>,
    start: PyRef<'py, PyEquilibrium>,
    damping: Option<(f64, f64)>,
    axial_stiffness: Option<f64>,
    gravity: Option<(f64, f64)>,
    thickness: Option<f64>,
    contact_stiffness: Option<f64>,
    elements: usize,
    dt: Option<f64>,
    adaptive: bool,
    tolerance: Option<f64>,
    newton_tolerance: Option<f64>,
    rho_inf: f64,
    snap_kinetic_energy: f64,
    snap_rearm: Option<(f64, f64)>,
    sample_every: Option<f64>,
    shapes_at: Vec<f64>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let kf = Keyframes::new(
        t.as_array().to_vec(),
        d.as_array().to_vec(),
        theta_0.as_array().to_vec(),
        theta_l.as_array().to_vec(),
    )
    .map_err(error)?;
    let effects = Effects {
        damping: damping.map(|(mass, stiffness)| Rayleigh { mass, stiffness }),
        axial_stiffness,
        gravity: gravity.map(|(x, y)| [x, y]),
        contact: thickness.map(|thickness| Contact {
            thickness,
            stiffness: contact_stiffness.unwrap_or(CONTACT_STIFFNESS),
        }),
    };
    let defaults = Options::default();
    let opts = Options {
        elements,
        dt: dt.unwrap_or(defaults.dt),
        adaptive,
        tolerance: tolerance.unwrap_or(defaults.tolerance),
        newton_tolerance: newton_tolerance.unwrap_or(defaults.newton_tolerance),
        rho_inf,
        snap_kinetic_energy,
        snap_rearm: snap_rearm.map(|(fraction, window)| Rearm { fraction, window }),
        sample_every,
        shapes_at,
    };
    let shape = start.shape;
    let hist = interruptible_progress(py, progress, |cancel, done| {
        simulate(&kf, &shape, &effects, &opts, &mut |frac| {
            done.store(frac.to_bits(), Ordering::Relaxed);
            !cancel.load(Ordering::Relaxed)
        })
    })?
    .map_err(error)?;
    let out = PyDict::new(py);
    let arrays: [(&str, &Vec<f64>); 17] = [
        ("t", &hist.t),
        ("d", &hist.d),
        ("theta_0", &hist.theta_0),
        ("theta_l", &hist.theta_l),
        ("M_0", &hist.m_0),
        ("M_l", &hist.m_l),
        ("R_x", &hist.r_x),
        ("R_y", &hist.r_y),
        ("R_x_0", &hist.r_x_0),
        ("R_y_0", &hist.r_y_0),
        ("kinetic", &hist.kinetic),
        ("elastic", &hist.elastic),
        ("potential", &hist.potential),
        ("contact", &hist.contact),
        ("least_distance", &hist.least_distance),
        ("dissipated", &hist.dissipated),
        ("work", &hist.work),
    ];
    for (k, v) in arrays {
        out.set_item(k, PyArray1::from_slice(py, v))?;
    }
    let snap = |s: &Snap| (s.t, s.d, s.theta_0, s.theta_l, s.kinetic, s.step);
    out.set_item("snap", hist.snap.as_ref().map(snap))?;
    out.set_item("snaps", hist.snaps.iter().map(snap).collect::<Vec<_>>())?;
    out.set_item("first_contact", hist.first_contact)?;
    let shapes: Vec<_> = hist
        .shapes
        .iter()
        .map(|s| {
            (
                s.t,
                PyArray1::from_slice(py, &s.s),
                PyArray1::from_slice(py, &s.x),
                PyArray1::from_slice(py, &s.y),
                PyArray1::from_slice(py, &s.theta),
            )
        })
        .collect();
    out.set_item("shapes", shapes)?;
    out.set_item("steps", hist.steps)?;
    out.set_item("rejected", hist.rejected)?;
    out.set_item("newton_iterations", hist.newton_iterations)?;
    out.set_item("start_iterations", hist.start_iterations)?;
    out.set_item("elements", hist.elements)?;
    out.set_item("dt", hist.dt)?;
    out.set_item("dt_min", hist.dt_min)?;
    Ok(out)
}
