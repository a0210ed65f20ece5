//! Domain maps per `p` (paper Sect. 4.1): thin wrapper of `snaprs_paths::domain`, the map
//! as a typed [`PyDomainMap`] of per-point arrays.

use crate::errors::DomainError;
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use snaprs_elastica::{Family, Shape};
use snaprs_paths::{domain_map_cancellable as build, DomainMap, DomainOptions};

type F64s2 = Py<PyArray2<f64>>;
type I64s2 = Py<PyArray2<i64>>;

/// The domain map of `p` at `d`: the axes `theta_A`, `theta_S` and, at `[i, j]`, the state
/// reached (`m`, `p_state`, `inflectional`: -1 where none is; `energy`, `beta`, `modulus`,
/// `M_0`, `M_l`: NaN there) and the flood fill's `layer` (-1: not reached).
#[pyclass(frozen, name = "DomainMapResult", module = "snaprs._core")]
pub struct PyDomainMap {
    #[pyo3(get)]
    d: f64,
    #[pyo3(get)]
    p: u8,
    #[pyo3(get, name = "theta_A")]
    theta_a: Py<PyArray1<f64>>,
    #[pyo3(get, name = "theta_S")]
    theta_s: Py<PyArray1<f64>>,
    #[pyo3(get)]
    m: I64s2,
    #[pyo3(get)]
    p_state: I64s2,
    #[pyo3(get)]
    inflectional: I64s2,
    #[pyo3(get)]
    energy: F64s2,
    #[pyo3(get)]
    beta: F64s2,
    #[pyo3(get)]
    modulus: F64s2,
    #[pyo3(get, name = "M_0")]
    m_0: F64s2,
    #[pyo3(get, name = "M_l")]
    m_l: F64s2,
    #[pyo3(get)]
    layer: I64s2,
}

impl PyDomainMap {
    fn new(py: Python<'_>, map: &DomainMap) -> PyDomainMap {
        let (na, nb) = (map.a.len(), map.b.len());
        let grid = |f: &dyn Fn(&Shape) -> f64| -> F64s2 {
            let v: Vec<f64> = map
                .states
                .iter()
                .map(|s| s.as_ref().map_or(f64::NAN, f))
                .collect();
            PyArray2::from_owned_array(py, Array2::from_shape_vec((na, nb), v).expect("na * nb"))
                .unbind()
        };
        let ints = |v: Vec<i64>| -> I64s2 {
            PyArray2::from_owned_array(py, Array2::from_shape_vec((na, nb), v).expect("na * nb"))
                .unbind()
        };
        let of = |f: &dyn Fn(&Shape) -> i64| -> I64s2 {
            ints(
                map.states
                    .iter()
                    .map(|s| s.as_ref().map_or(-1, f))
                    .collect(),
            )
        };
        PyDomainMap {
            d: map.d,
            p: map.p,
            theta_a: PyArray1::from_slice(py, &map.a).unbind(),
            theta_s: PyArray1::from_slice(py, &map.b).unbind(),
            m: of(&|s| i64::from(s.inflections())),
            p_state: of(&|s| s.p().map(i64::from).unwrap_or(-1)),
            inflectional: of(&|s| i64::from(matches!(s.family, Family::Inflectional { .. }))),
            energy: grid(&|s| s.energy()),
            beta: grid(&|s| s.beta),
            modulus: grid(&|s| s.k),
            m_0: grid(&|s| s.end_moments().map_or(f64::NAN, |m| m.0)),
            m_l: grid(&|s| s.end_moments().map_or(f64::NAN, |m| m.1)),
            layer: ints(
                map.layer
                    .iter()
                    .map(|&l| if l == u32::MAX { -1 } else { i64::from(l) })
                    .collect(),
            ),
        }
    }
}

/// The domain map of `p` at `d` over a `shape` grid of `extent` (`[a0, a1, b0, b1]` in
/// `theta_A`, `theta_S`): a [`PyDomainMap`].
#[pyfunction]
#[pyo3(signature = (d, p, shape=(129, 129), extent=None, m_max=2, threads=None))]
pub fn domain_map<'py>(
    py: Python<'py>,
    d: f64,
    p: u8,
    shape: (i64, i64),
    extent: Option<[f64; 4]>,
    m_max: i64,
    threads: Option<i64>,
) -> PyResult<PyDomainMap> {
    const MAX_POINTS: usize = 4096 * 4096;
    let shape = crate::convert::size_pair("domain_map", "shape", shape)?;
    if shape.0 == 0 || shape.1 == 0 || shape.0.saturating_mul(shape.1) > MAX_POINTS {
        return Err(DomainError::new_err(format!(
            "domain_map: argument shape: {shape:?} must have 1 to {MAX_POINTS} points"
        )));
    }
    let mut opts = DomainOptions {
        shape,
        m_max: crate::convert::m_max("domain_map", m_max)?,
        threads: crate::n_threads("domain_map", threads)?,
        ..DomainOptions::default()
    };
    if let Some(e) = extent {
        opts.extent = e;
    }
    let map = crate::pool::interruptible(py, |cancel| build(d, p, opts, cancel))?.map_err(|e| {
        let arg = match e {
            snaprs_paths::DomainMapError::Distance(_) => "d",
            snaprs_paths::DomainMapError::P(_) | snaprs_paths::DomainMapError::Start => "p",
            snaprs_paths::DomainMapError::Grid(_) => "extent",
            snaprs_paths::DomainMapError::Interrupted => {
                return pyo3::exceptions::PyKeyboardInterrupt::new_err("interrupted");
            }
        };
        DomainError::new_err(format!("domain_map: argument {arg}: {e}"))
    })?;
    Ok(PyDomainMap::new(py, &map))
}
