//! Snap surfaces (paper Sect. 4.2): thin wrapper of `snaprs_paths::surface`, the sections
//! of a tile as plain dicts of numpy arrays (picklable, for any executor) and the
//! interpolant between sections as a class.

use crate::errors::DomainError;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use snaprs_elastica::Family;
use snaprs_paths::surface::{sections, Interpolant, Section, SurfaceOptions};
use snaprs_paths::{snap_type, CurveType, SnapType};

/// Two arrays of one length (values and errors).
type Pair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

fn kind_of(func: &str, kind: u8) -> PyResult<CurveType> {
    match kind {
        1 => Ok(CurveType::One),
        2 => Ok(CurveType::Two),
        _ => Err(DomainError::new_err(format!(
            "{func}: argument kind: {kind} outside the allowed values {{1, 2}}"
        ))),
    }
}

fn m_p(f: Family) -> (i64, i64) {
    match f {
        Family::NonInflectional => (0, -1),
        Family::Inflectional { m, p } => (i64::from(m), i64::from(p)),
    }
}

fn section_dict<'py>(py: Python<'py>, s: &Section) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let col = |f: &dyn Fn(&snaprs_paths::surface::SurfacePoint) -> f64| {
        PyArray1::from_vec(py, s.points.iter().map(f).collect())
    };
    let icol = |f: &dyn Fn(&snaprs_paths::surface::SurfacePoint) -> i64| {
        PyArray1::from_vec(py, s.points.iter().map(f).collect())
    };
    out.set_item("d", s.d)?;
    out.set_item("ok", true)?;
    out.set_item("message", "")?;
    out.set_item("x_max", s.x_max)?;
    out.set_item(
        "coefficients",
        PyArray1::from_vec(py, s.coefficients.clone()),
    )?;
    out.set_item("g_error", s.g_error)?;
    out.set_item("error", s.error)?;
    out.set_item("z", col(&|p| p.z))?;
    out.set_item("theta_A", col(&|p| p.theta_a))?;
    out.set_item("theta_S", col(&|p| p.theta_s))?;
    out.set_item("m", icol(&|p| m_p(p.shape.family).0))?;
    out.set_item("p", icol(&|p| m_p(p.shape.family).1))?;
    out.set_item("beta", col(&|p| p.shape.beta))?;
    out.set_item("v", col(&|p| p.shape.v))?;
    out.set_item("energy", col(&|p| p.shape.energy()))?;
    out.set_item("residual", col(&|p| p.residual))?;
    out.set_item(
        "energy_after",
        col(&|p| p.landing.map_or(f64::NAN, |l| l.energy())),
    )?;
    out.set_item(
        "m_after",
        icol(&|p| p.landing.map_or(-1, |l| m_p(l.family).0)),
    )?;
    out.set_item(
        "p_after",
        icol(&|p| p.landing.map_or(-1, |l| m_p(l.family).1)),
    )?;
    out.set_item(
        "snap_type",
        icol(&|p| {
            p.landing
                .and_then(|l| snap_type(&p.shape, &l).ok())
                .map_or(0, |t| match t {
                    SnapType::One => 1,
                    SnapType::Two => 2,
                })
        }),
    )?;
    Ok(out)
}

/// The sections of the snap surface of `kind` (1 or 2) at each of `ds` (one tile), each
/// a dict: `d`, `ok`, `message`, `x_max` (the red spot's `theta_A`, type 1, or
/// `|theta_S|`, type 2), the Chebyshev `coefficients` of `g(z)`, `g_error`, `error`, and
/// per node `z`, `theta_A`, `theta_S`, `m`, `p`, `beta`, `v`, `energy`, `residual`,
/// `energy_after`, `m_after`, `p_after`, `snap_type` (of the landing; NaN/-1/0 where none).
#[pyfunction]
#[pyo3(signature = (kind, ds, tol=1e-8, nodes_min=8, nodes_max=128, landing=true, spacing=0.05, threads=None))]
#[allow(clippy::too_many_arguments)]
pub fn surface_sections<'py>(
    py: Python<'py>,
    kind: u8,
    ds: Vec<f64>,
    tol: f64,
    nodes_min: usize,
    nodes_max: usize,
    landing: bool,
    spacing: f64,
    threads: Option<i64>,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let func = "surface_sections";
    let kind = kind_of(func, kind)?;
    if let Some(d) = ds
        .iter()
        .find(|d| !(d.is_finite() && **d > 0.0 && **d < 1.0))
    {
        return Err(DomainError::new_err(format!(
            "{func}: argument ds: {d} outside the allowed range (0, 1) (units of l)"
        )));
    }
    if !(tol.is_finite() && (1e-12..=1.0).contains(&tol)) {
        return Err(DomainError::new_err(format!(
            "{func}: argument tol: {tol} outside the allowed range [1e-12, 1]"
        )));
    }
    if !(2..=1024).contains(&nodes_min) || !(nodes_min..=1024).contains(&nodes_max) {
        return Err(DomainError::new_err(format!(
            "{func}: arguments nodes_min, nodes_max: {nodes_min}, {nodes_max} outside \
             2 <= nodes_min <= nodes_max <= 1024"
        )));
    }
    if !(spacing.is_finite() && (1e-3..=0.5).contains(&spacing)) {
        return Err(DomainError::new_err(format!(
            "{func}: argument spacing: {spacing} outside the allowed range [1e-3, 0.5]"
        )));
    }
    let opts = SurfaceOptions {
        tol,
        nodes_min,
        nodes_max,
        landing,
        spacing,
        ..SurfaceOptions::default()
    };
    let threads = crate::n_threads(func, threads)?;
    let r = py.detach(|| sections(&ds, kind, &opts, threads));
    r.iter()
        .zip(&ds)
        .map(|(s, d)| match s {
            Ok(s) => section_dict(py, s),
            Err(e) => {
                let out = PyDict::new(py);
                out.set_item("d", *d)?;
                out.set_item("ok", false)?;
                out.set_item("message", e.to_string())?;
                Ok(out)
            }
        })
        .collect()
}

/// The snap surface between its sections: `value(d, x)` (type 1: `|theta_S|` at
/// `x = |theta_A|`; type 2: `theta_A` in `[pi, 2 pi)` at `x = |theta_S|`) and its error
/// estimate, by Lagrange interpolation in `d` of the sections' Chebyshev
/// interpolants (`snaprs_paths::surface::Interpolant`).
#[pyclass(frozen, name = "SurfaceInterpolant", module = "snaprs._core")]
pub struct PySurfaceInterpolant {
    inner: Interpolant,
}

#[pymethods]
impl PySurfaceInterpolant {
    #[new]
    fn new(
        kind: u8,
        d: Vec<f64>,
        x_max: Vec<f64>,
        coefficients: Vec<Vec<f64>>,
        g_error: Vec<f64>,
        d_error: Vec<f64>,
    ) -> PyResult<Self> {
        let kind = kind_of("SurfaceInterpolant", kind)?;
        Interpolant::new(kind, d, x_max, coefficients, g_error, d_error)
            .map(|inner| PySurfaceInterpolant { inner })
            .map_err(|e| {
                DomainError::new_err(format!(
                    "SurfaceInterpolant: arguments: {e:?} (d increasing; x_max, \
                     coefficients, g_error of its length, d_error one shorter)"
                ))
            })
    }

    /// `(value, error)` at one point (NaN outside).
    fn value(&self, d: f64, x: f64) -> (f64, f64) {
        self.inner.value(d, x)
    }

    /// `(values, errors)` at points (arrays of one length).
    fn values<'py>(
        &self,
        py: Python<'py>,
        d: PyReadonlyArray1<'py, f64>,
        x: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Pair<'py>> {
        let (d, x) = (d.as_slice()?, x.as_slice()?);
        if d.len() != x.len() {
            return Err(DomainError::new_err(format!(
                "SurfaceInterpolant.values: arguments d, x: lengths {} and {} differ",
                d.len(),
                x.len()
            )));
        }
        let (v, e): (Vec<f64>, Vec<f64>) = py.detach(|| {
            d.iter()
                .zip(x)
                .map(|(&a, &b)| self.inner.value(a, b))
                .unzip()
        });
        Ok((PyArray1::from_vec(py, v), PyArray1::from_vec(py, e)))
    }

    /// `X(d)`, the argument at the red spot (NaN outside).
    fn x_max<'py>(
        &self,
        py: Python<'py>,
        d: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let v: Vec<f64> = d.as_slice()?.iter().map(|&a| self.inner.x_max(a)).collect();
        Ok(PyArray1::from_vec(py, v))
    }
}
