//! Maps of stable states and the grey lines: thin wrappers of `snaprs_maps`.

use crate::equilibria::resolution;
use crate::errors::DomainError;
use crate::pool::par_interruptible;
use numpy::ndarray::{Array2, Array3};
use numpy::{PyArray2, PyArray3, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use snaprs_elastica::Family;
use snaprs_maps::{grid, hinge, Grid, Options, Plane, Spec, Tile, TileResult};

fn plane_of(fname: &str, plane: &str) -> PyResult<Plane> {
    match plane {
        "theta0-thetal" => Ok(Plane::Theta0Thetal),
        "thetaA-thetaS" => Ok(Plane::ThetaAThetaS),
        _ => Err(DomainError::new_err(format!(
            "{fname}: argument plane: {plane:?} is not one of \"theta0-thetal\", \"thetaA-thetaS\""
        ))),
    }
}

/// Largest cell of the adaptive scheme, in points.
const COARSE_MAX: usize = 64;

#[allow(clippy::too_many_arguments)] // the binding's arguments, checked in one place
fn spec_of(
    fname: &str,
    d: f64,
    plane: &str,
    a: &PyReadonlyArray1<'_, f64>,
    b: &PyReadonlyArray1<'_, f64>,
    m_max: u32,
    res: (usize, usize),
    coarse: usize,
) -> PyResult<Spec> {
    if !(d.is_finite() && (0.0..=1.0).contains(&d)) {
        return Err(DomainError::new_err(format!(
            "{fname}: argument d: {d} outside the allowed range [0, 1] (units of l)"
        )));
    }
    let plane = plane_of(fname, plane)?;
    let axis = |name: &str, x: &PyReadonlyArray1<'_, f64>| -> PyResult<Vec<f64>> {
        let v = x.as_array().to_vec();
        if v.is_empty() {
            return Err(DomainError::new_err(format!(
                "{fname}: argument {name}: empty axis"
            )));
        }
        if let Some(i) = v.iter().position(|t| !t.is_finite()) {
            return Err(DomainError::new_err(format!(
                "{fname}: argument {name}: {} at index {i} is not finite",
                v[i]
            )));
        }
        Ok(v)
    };
    if !(1..=COARSE_MAX).contains(&coarse) {
        return Err(DomainError::new_err(format!(
            "{fname}: argument coarse: {coarse} outside the allowed range [1, {COARSE_MAX}]"
        )));
    }
    Ok(Spec {
        grid: Grid {
            d,
            plane,
            a: axis("a", a)?,
            b: axis("b", b)?,
        },
        opts: Options {
            m_max,
            resolution: resolution(fname, res)?,
            ..Options::default()
        },
        coarse,
    })
}

/// The tiles of `tile x tile` cells of a map with axes of `na`, `nb` points and cells of
/// `coarse` points: `(ci0, ci1, cj0, cj1)` each, in row-major order.
#[pyfunction]
#[pyo3(signature = (na, nb, coarse, tile))]
pub fn map_tiling(
    na: usize,
    nb: usize,
    coarse: usize,
    tile: usize,
) -> Vec<(usize, usize, usize, usize)> {
    grid::tiling(na, nb, coarse, tile)
        .into_iter()
        .map(|t| (t.ci.0, t.ci.1, t.cj.0, t.cj.1))
        .collect()
}

/// State slots per point in the arrays returned (more if a point has more stable states).
const SLOTS: usize = 3;

fn tile_dict<'py>(py: Python<'py>, r: &TileResult) -> PyResult<Bound<'py, PyDict>> {
    let k = r
        .points
        .iter()
        .map(|p| p.states.len())
        .max()
        .unwrap_or(0)
        .max(SLOTS);
    let (rows, cols) = (r.rows, r.cols);
    let mut count = Array2::<u8>::zeros((rows, cols));
    let mut flags = Array2::<u8>::zeros((rows, cols));
    let mut m = Array3::<i8>::from_elem((rows, cols, k), -1);
    let mut p = Array3::<i8>::from_elem((rows, cols, k), -1);
    let mut inflectional = Array3::<i8>::from_elem((rows, cols, k), -1);
    let nan = || Array3::<f64>::from_elem((rows, cols, k), f64::NAN);
    let (mut energy, mut beta, mut modulus, mut m0, mut ml) = (nan(), nan(), nan(), nan(), nan());
    for (idx, pt) in r.points.iter().enumerate() {
        let (i, j) = (idx / cols.max(1), idx % cols.max(1));
        count[[i, j]] = pt.states.len().min(255) as u8;
        flags[[i, j]] = pt.flags;
        for (s, st) in pt.states.iter().enumerate() {
            let sh = &st.shape;
            let (fm, fp, fi) = match sh.family {
                Family::NonInflectional => (0, 0, 0),
                Family::Inflectional { m, p } => (m as i8, p as i8, 1),
            };
            m[[i, j, s]] = fm;
            p[[i, j, s]] = sh.p().map(|x| x as i8).unwrap_or(fp);
            inflectional[[i, j, s]] = fi;
            energy[[i, j, s]] = sh.energy();
            beta[[i, j, s]] = sh.beta;
            modulus[[i, j, s]] = sh.k;
            let (a, b) = sh.end_moments().unwrap_or((f64::NAN, f64::NAN));
            m0[[i, j, s]] = a;
            ml[[i, j, s]] = b;
        }
    }
    let dict = PyDict::new(py);
    dict.set_item("i0", r.i0)?;
    dict.set_item("j0", r.j0)?;
    dict.set_item("count", PyArray2::from_owned_array(py, count))?;
    dict.set_item("flags", PyArray2::from_owned_array(py, flags))?;
    dict.set_item("m", PyArray3::from_owned_array(py, m))?;
    dict.set_item("p", PyArray3::from_owned_array(py, p))?;
    dict.set_item("inflectional", PyArray3::from_owned_array(py, inflectional))?;
    dict.set_item("energy", PyArray3::from_owned_array(py, energy))?;
    dict.set_item("beta", PyArray3::from_owned_array(py, beta))?;
    dict.set_item("modulus", PyArray3::from_owned_array(py, modulus))?;
    dict.set_item("M_0", PyArray3::from_owned_array(py, m0))?;
    dict.set_item("M_l", PyArray3::from_owned_array(py, ml))?;
    Ok(dict)
}

/// The stable states on the points owned by each of `tiles` (from [`map_tiling`]), one
/// dict of arrays per tile, computed on Rust threads with the GIL released, Ctrl-C checked
/// and `progress(tiles_done)` called every 25 ms; bitwise independent of the tiling and of
/// `threads`.
#[pyfunction]
#[pyo3(signature = (d, plane, a, b, tiles, m_max=2, resolution=(24, 24), coarse=16, threads=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn map_tiles<'py>(
    py: Python<'py>,
    d: f64,
    plane: &str,
    a: PyReadonlyArray1<'py, f64>,
    b: PyReadonlyArray1<'py, f64>,
    tiles: Vec<(usize, usize, usize, usize)>,
    m_max: u32,
    resolution: (usize, usize),
    coarse: usize,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let spec = spec_of("stable_map", d, plane, &a, &b, m_max, resolution, coarse)?;
    let (ca, cb) = (
        grid::cells(spec.grid.a.len(), coarse),
        grid::cells(spec.grid.b.len(), coarse),
    );
    let tiles: Vec<Tile> = tiles
        .into_iter()
        .map(|(i0, i1, j0, j1)| {
            if i0 < i1 && i1 <= ca && j0 < j1 && j1 <= cb {
                Ok(Tile {
                    ci: (i0, i1),
                    cj: (j0, j1),
                })
            } else {
                Err(DomainError::new_err(format!(
                    "stable_map: argument tiles: ({i0}, {i1}, {j0}, {j1}) outside the {ca} x {cb} cells"
                )))
            }
        })
        .collect::<PyResult<_>>()?;
    let results = par_interruptible(py, &tiles, threads, progress, |&tile| {
        grid::run_tile(&spec, tile)
    })?;
    results.iter().map(|r| tile_dict(py, r)).collect()
}

/// The grey lines at end distance `d` (null moment at one end, the clamped-hinged strip):
/// one dict per curve with `m`, `p`, `end` (0: at `s = 0`, 1: at `s = l`) and the arrays
/// `theta_A`, `theta_S`, `energy`, `stable`.
#[pyfunction]
#[pyo3(signature = (d, m_max=2))]
pub fn hinge_curves<'py>(py: Python<'py>, d: f64, m_max: u32) -> PyResult<Vec<Bound<'py, PyDict>>> {
    if !(d.is_finite() && (0.0..=1.0).contains(&d)) {
        return Err(DomainError::new_err(format!(
            "hinge_curves: argument d: {d} outside the allowed range [0, 1] (units of l)"
        )));
    }
    let curves = py.detach(|| hinge::hinge_curves(d, m_max, hinge::HingeOptions::default()));
    curves
        .iter()
        .map(|c| {
            let dict = PyDict::new(py);
            let (m, p) = match c.family {
                Family::NonInflectional => (0, 0),
                Family::Inflectional { m, p } => (m, p),
            };
            dict.set_item("m", m)?;
            dict.set_item("p", p)?;
            dict.set_item("end", c.end)?;
            dict.set_item("theta_A", numpy::PyArray1::from_slice(py, &c.theta_a))?;
            dict.set_item("theta_S", numpy::PyArray1::from_slice(py, &c.theta_s))?;
            dict.set_item("energy", numpy::PyArray1::from_slice(py, &c.energy))?;
            dict.set_item("stable", numpy::PyArray1::from_slice(py, &c.stable))?;
            Ok(dict)
        })
        .collect()
}
