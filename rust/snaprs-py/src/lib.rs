//! `snaprs._core`: the pyo3 binding. It converts arguments, releases the GIL around every
//! Rust computation, and maps core errors to the exception classes of
//! `snaprs.errors`. It holds no numerics.

use numpy::{PyReadonlyArray1, PyReadwriteArray1};
use pyo3::prelude::*;
use snaprs_elliptic as el;
use snaprs_elliptic::batch::{self, BatchError};
use snaprs_elliptic::EllipticError;

mod convert;
mod curves;
mod domain;
mod dynamics;
mod equilibria;
mod errors;
mod follow_result;
mod maps;
mod paths;
mod pool;
mod stability;
mod statics;
mod surface;
use errors::domain_error;

fn n_threads(fname: &str, t: Option<i64>) -> PyResult<usize> {
    convert::threads(fname, t)
}

fn scalar(func: &str, r: Result<f64, EllipticError>) -> PyResult<f64> {
    r.map_err(|e| domain_error(func, e, None))
}

fn batch_result(func: &str, n: usize, r: Result<(), BatchError>) -> PyResult<()> {
    r.map_err(|(i, e)| domain_error(func, e, if n > 1 { Some(i) } else { None }))
}

/// Slices of contiguous arrays (the Python layer guarantees contiguity).
fn slice<'a>(name: &str, a: &'a PyReadonlyArray1<'_, f64>) -> PyResult<&'a [f64]> {
    a.as_slice()
        .map_err(|_| pyo3::exceptions::PyValueError::new_err(format!("{name} must be contiguous")))
}

macro_rules! binary {
    ($scalar:ident, $into:ident, $core:path, $batch:path, $name:literal) => {
        #[pyfunction]
        fn $scalar(py: Python<'_>, x: f64, k: f64) -> PyResult<f64> {
            scalar($name, py.detach(|| $core(x, k)))
        }

        #[pyfunction]
        #[pyo3(signature = (x, k, out, threads=None))]
        fn $into(
            py: Python<'_>,
            x: PyReadonlyArray1<'_, f64>,
            k: PyReadonlyArray1<'_, f64>,
            mut out: PyReadwriteArray1<'_, f64>,
            threads: Option<i64>,
        ) -> PyResult<()> {
            let (xs, ks) = (slice("x", &x)?, slice("k", &k)?);
            let os = out
                .as_slice_mut()
                .map_err(|_| pyo3::exceptions::PyValueError::new_err("out must be contiguous"))?;
            let n = xs.len();
            let t = n_threads($name, threads)?;
            batch_result($name, n, py.detach(|| $batch(xs, ks, os, t)))
        }
    };
}

binary!(
    ellipf,
    ellipf_into,
    el::ellipf,
    batch::ellipf_batch,
    "ellipf"
);
binary!(
    ellipeinc,
    ellipeinc_into,
    el::ellipeinc,
    batch::ellipeinc_batch,
    "ellipeinc"
);
binary!(
    jacobi_epsilon,
    jacobi_epsilon_into,
    el::jacobi_epsilon,
    batch::jacobi_epsilon_batch,
    "jacobi_epsilon"
);

macro_rules! unary {
    ($scalar:ident, $into:ident, $core:path, $batch:path, $name:literal) => {
        #[pyfunction]
        fn $scalar(k: f64) -> PyResult<f64> {
            scalar($name, $core(k))
        }

        #[pyfunction]
        #[pyo3(signature = (k, out, threads=None))]
        fn $into(
            py: Python<'_>,
            k: PyReadonlyArray1<'_, f64>,
            mut out: PyReadwriteArray1<'_, f64>,
            threads: Option<i64>,
        ) -> PyResult<()> {
            let ks = slice("k", &k)?;
            let os = out
                .as_slice_mut()
                .map_err(|_| pyo3::exceptions::PyValueError::new_err("out must be contiguous"))?;
            let n = ks.len();
            let t = n_threads($name, threads)?;
            batch_result($name, n, py.detach(|| $batch(ks, os, t)))
        }
    };
}

unary!(
    ellipk,
    ellipk_into,
    el::ellipk,
    batch::ellipk_batch,
    "ellipk"
);
unary!(
    ellipe,
    ellipe_into,
    el::ellipe,
    batch::ellipe_batch,
    "ellipe"
);

/// `(sn, cn, dn, am)` at one point.
#[pyfunction]
fn ellipj(py: Python<'_>, u: f64, k: f64) -> PyResult<(f64, f64, f64, f64)> {
    let j = py
        .detach(|| el::ellipj(u, k))
        .map_err(|e| domain_error("ellipj", e, None))?;
    Ok((j.sn, j.cn, j.dn, j.am))
}

/// `(sn, cn, dn, am)` over arrays, written into four output arrays.
#[pyfunction]
#[pyo3(signature = (u, k, sn, cn, dn, am, threads=None))]
#[allow(clippy::too_many_arguments)]
fn ellipj_into(
    py: Python<'_>,
    u: PyReadonlyArray1<'_, f64>,
    k: PyReadonlyArray1<'_, f64>,
    mut sn: PyReadwriteArray1<'_, f64>,
    mut cn: PyReadwriteArray1<'_, f64>,
    mut dn: PyReadwriteArray1<'_, f64>,
    mut am: PyReadwriteArray1<'_, f64>,
    threads: Option<i64>,
) -> PyResult<()> {
    let (us, ks) = (slice("u", &u)?, slice("k", &k)?);
    let n = us.len();
    let t = n_threads("ellipj", threads)?;
    let bad = |_| pyo3::exceptions::PyValueError::new_err("outputs must be contiguous");
    let outs = [
        sn.as_slice_mut().map_err(bad)?,
        cn.as_slice_mut().map_err(bad)?,
        dn.as_slice_mut().map_err(bad)?,
        am.as_slice_mut().map_err(bad)?,
    ];
    if outs.iter().any(|o| o.len() != n) {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "outputs must have the length of u",
        ));
    }
    batch_result(
        "ellipj",
        n,
        py.detach(|| batch::ellipj_batch(us, ks, outs, t)),
    )
}

/// Number of threads a call with `threads=None` uses.
#[pyfunction]
fn default_threads() -> usize {
    snaprs_parallel::resolve_threads(None)
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(ellipf, m)?)?;
    m.add_function(wrap_pyfunction!(ellipf_into, m)?)?;
    m.add_function(wrap_pyfunction!(ellipeinc, m)?)?;
    m.add_function(wrap_pyfunction!(ellipeinc_into, m)?)?;
    m.add_function(wrap_pyfunction!(ellipk, m)?)?;
    m.add_function(wrap_pyfunction!(ellipk_into, m)?)?;
    m.add_function(wrap_pyfunction!(ellipe, m)?)?;
    m.add_function(wrap_pyfunction!(ellipe_into, m)?)?;
    m.add_function(wrap_pyfunction!(ellipj, m)?)?;
    m.add_function(wrap_pyfunction!(ellipj_into, m)?)?;
    m.add_function(wrap_pyfunction!(jacobi_epsilon, m)?)?;
    m.add_function(wrap_pyfunction!(jacobi_epsilon_into, m)?)?;
    m.add_function(wrap_pyfunction!(default_threads, m)?)?;
    m.add_class::<equilibria::PyEquilibrium>()?;
    m.add_function(wrap_pyfunction!(equilibria::equilibrium_from_parts, m)?)?;
    m.add_function(wrap_pyfunction!(equilibria::equilibria, m)?)?;
    m.add_function(wrap_pyfunction!(equilibria::equilibria_batch, m)?)?;
    m.add_function(wrap_pyfunction!(equilibria::stability_batch, m)?)?;
    m.add_class::<stability::PyStability>()?;
    m.add_class::<maps::PyMapTile>()?;
    m.add_class::<maps::PyGreyLine>()?;
    m.add_function(wrap_pyfunction!(maps::map_tiling, m)?)?;
    m.add_function(wrap_pyfunction!(maps::map_tiles, m)?)?;
    m.add_function(wrap_pyfunction!(maps::grey_lines, m)?)?;
    m.add_class::<paths::PyPath>()?;
    m.add_class::<follow_result::PyFollowResult>()?;
    m.add_class::<follow_result::PyFollowEvent>()?;
    m.add_class::<follow_result::PyFollowSnap>()?;
    m.add_class::<follow_result::PyLanding>()?;
    m.add_class::<statics::PySelfContact>()?;
    m.add_function(wrap_pyfunction!(statics::landing, m)?)?;
    m.add_function(wrap_pyfunction!(paths::buckled_start, m)?)?;
    m.add_function(wrap_pyfunction!(paths::follow, m)?)?;
    m.add_class::<domain::PyDomainMap>()?;
    m.add_function(wrap_pyfunction!(domain::domain_map, m)?)?;
    m.add_class::<curves::PySnapCurves>()?;
    m.add_class::<curves::PySnapCurve>()?;
    m.add_class::<curves::PySpot>()?;
    m.add_function(wrap_pyfunction!(curves::snap_curves, m)?)?;
    m.add_function(wrap_pyfunction!(curves::shifted, m)?)?;
    m.add_class::<surface::PySurfaceInterpolant>()?;
    m.add_function(wrap_pyfunction!(surface::surface_sections, m)?)?;
    m.add_function(wrap_pyfunction!(curves::yellow_threshold, m)?)?;
    m.add_function(wrap_pyfunction!(dynamics::simulate_rod, m)?)?;
    Ok(())
}
