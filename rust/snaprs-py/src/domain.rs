//! Domain maps per `p`: thin wrapper of `snaprs_paths::domain`.

use crate::errors::DomainError;
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use snaprs_elastica::Family;
use snaprs_paths::{domain_map_cancellable as build, DomainOptions};

/// The domain map of `p` at `d` over a `shape` grid of `extent` (`[a0, a1, b0, b1]` in
/// `theta_A`, `theta_S`): a dict of the axes and per-point arrays (`reached`, `m`, `p`,
/// `inflectional`, `energy`, `beta`, `modulus`, `M_0`, `M_l`, `layer`).
#[pyfunction]
#[pyo3(signature = (d, p, shape=(129, 129), extent=None, m_max=2, threads=None))]
pub fn domain_map<'py>(
    py: Python<'py>,
    d: f64,
    p: u8,
    shape: (usize, usize),
    extent: Option<[f64; 4]>,
    m_max: u32,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    const MAX_POINTS: usize = 4096 * 4096;
    if shape.0 == 0 || shape.1 == 0 || shape.0.saturating_mul(shape.1) > MAX_POINTS {
        return Err(DomainError::new_err(format!(
            "domain_map: argument shape: {shape:?} must have 1 to {MAX_POINTS} points"
        )));
    }
    let mut opts = DomainOptions {
        shape,
        m_max,
        threads: crate::n_threads(threads),
        ..DomainOptions::default()
    };
    if let Some(e) = extent {
        opts.extent = e;
    }
    let map = crate::pool::interruptible(py, |cancel| build(d, p, opts, cancel))?.map_err(|e| {
        let arg = match e {
            snaprs_paths::DomainError::Distance(_) => "d",
            snaprs_paths::DomainError::P(_) | snaprs_paths::DomainError::Start => "p",
            snaprs_paths::DomainError::Grid(_) => "extent",
            snaprs_paths::DomainError::Interrupted => {
                return pyo3::exceptions::PyKeyboardInterrupt::new_err("interrupted");
            }
        };
        DomainError::new_err(format!("domain_map: argument {arg}: {e}"))
    })?;
    let (na, nb) = (map.a.len(), map.b.len());
    let grid = |f: &dyn Fn(&snaprs_elastica::Shape) -> f64| -> Bound<'py, PyArray2<f64>> {
        let v: Vec<f64> = map
            .states
            .iter()
            .map(|s| s.as_ref().map_or(f64::NAN, f))
            .collect();
        PyArray2::from_owned_array(py, Array2::from_shape_vec((na, nb), v).expect("na * nb"))
    };
    let ints = |f: &dyn Fn(&snaprs_elastica::Shape) -> i64| -> Bound<'py, PyArray2<i64>> {
        let v: Vec<i64> = map
            .states
            .iter()
            .map(|s| s.as_ref().map_or(-1, f))
            .collect();
        PyArray2::from_owned_array(py, Array2::from_shape_vec((na, nb), v).expect("na * nb"))
    };
    let dict = PyDict::new(py);
    dict.set_item("d", map.d)?;
    dict.set_item("p", map.p)?;
    dict.set_item("theta_A", PyArray1::from_slice(py, &map.a))?;
    dict.set_item("theta_S", PyArray1::from_slice(py, &map.b))?;
    dict.set_item("m", ints(&|s| i64::from(s.inflections())))?;
    dict.set_item("p_state", ints(&|s| s.p().map(i64::from).unwrap_or(-1)))?;
    dict.set_item(
        "inflectional",
        ints(&|s| i64::from(matches!(s.family, Family::Inflectional { .. }))),
    )?;
    dict.set_item("energy", grid(&|s| s.energy()))?;
    dict.set_item("beta", grid(&|s| s.beta))?;
    dict.set_item("modulus", grid(&|s| s.k))?;
    dict.set_item("M_0", grid(&|s| s.end_moments().map_or(f64::NAN, |m| m.0)))?;
    dict.set_item("M_l", grid(&|s| s.end_moments().map_or(f64::NAN, |m| m.1)))?;
    let layer: Vec<i64> = map
        .layer
        .iter()
        .map(|&l| if l == u32::MAX { -1 } else { i64::from(l) })
        .collect();
    dict.set_item(
        "layer",
        PyArray2::from_owned_array(
            py,
            Array2::from_shape_vec((na, nb), layer).expect("na * nb"),
        ),
    )?;
    Ok(dict)
}
