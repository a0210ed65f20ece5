//! Maps of stable states (paper Sect. 4, Figs. `fig_map06inclined`, `fig_map06abs`) and
//! the grey lines: thin wrappers of `snaprs_maps`, their results as the typed classes
//! `MapTile` and `GreyLine` with numpy arrays as attributes.

use crate::errors::DomainError;
use crate::pool::par_interruptible;
use numpy::ndarray::{Array2, Array3};
use numpy::{PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use snaprs_elastica::Family;
use snaprs_maps::grey_lines::GreyLineOptions;
use snaprs_maps::{grid, MapGrid, MapSpec, Plane, PointOptions, Tile, TileResult};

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
/// Largest axis of a map, in points (as `snaprs.stable_map` allows).
const AXIS_MAX: usize = 1 << 14;

#[allow(clippy::too_many_arguments)] // the binding's arguments, checked in one place
fn spec_of(
    fname: &str,
    d: f64,
    plane: &str,
    a: &PyReadonlyArray1<'_, f64>,
    b: &PyReadonlyArray1<'_, f64>,
    m_max: i64,
    res: (i64, i64),
    coarse: usize,
) -> PyResult<MapSpec> {
    if !(d.is_finite() && (0.0..=1.0).contains(&d)) {
        return Err(DomainError::new_err(format!(
            "{fname}: argument d: {d} outside the allowed range [0, 1] (units of l)"
        )));
    }
    let plane = plane_of(fname, plane)?;
    let axis = |name: &str, x: &PyReadonlyArray1<'_, f64>| -> PyResult<Vec<f64>> {
        let v = x.as_array().to_vec();
        if v.is_empty() || v.len() > AXIS_MAX {
            return Err(DomainError::new_err(format!(
                "{fname}: argument {name}: {} points outside the allowed range [1, {AXIS_MAX}]",
                v.len()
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
    let (m_max, resolution) = crate::convert::search(fname, m_max, res)?;
    Ok(MapSpec {
        grid: MapGrid {
            d,
            plane,
            a: axis("a", a)?,
            b: axis("b", b)?,
        },
        opts: PointOptions {
            m_max,
            resolution,
            ..PointOptions::default()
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
) -> PyResult<Vec<(usize, usize, usize, usize)>> {
    for (name, n) in [("na", na), ("nb", nb)] {
        if !(1..=AXIS_MAX).contains(&n) {
            return Err(DomainError::new_err(format!(
                "map_tiling: argument {name}: {n} outside the allowed range [1, {AXIS_MAX}]"
            )));
        }
    }
    if !(1..=COARSE_MAX).contains(&coarse) {
        return Err(DomainError::new_err(format!(
            "map_tiling: argument coarse: {coarse} outside the allowed range [1, {COARSE_MAX}]"
        )));
    }
    if tile == 0 {
        return Err(DomainError::new_err(
            "map_tiling: argument tile: 0 outside the allowed range [1, inf)",
        ));
    }
    Ok(grid::tiling(na, nb, coarse, tile)
        .into_iter()
        .map(|t| (t.ci.0, t.ci.1, t.cj.0, t.cj.1))
        .collect())
}

/// State slots per point in the arrays returned (more if a point has more stable states).
const SLOTS: usize = 3;

/// The stable states on the points one tile of a map owns, `rows x cols` from `(i0, j0)`
/// (one result of `map_tiles`): per point `[i, j]` the number of stable states and the
/// flags, per stable state `[i, j, k]` (sorted by family and energy; `-1` or NaN past the
/// count) its `m`, `p`, family (1 inflectional), energy, `beta`, modulus and end moments.
#[pyclass(frozen, name = "MapTile", module = "snaprs._core")]
pub struct PyMapTile {
    #[pyo3(get)]
    i0: usize,
    #[pyo3(get)]
    j0: usize,
    #[pyo3(get)]
    count: Py<PyArray2<u8>>,
    #[pyo3(get)]
    flags: Py<PyArray2<u8>>,
    #[pyo3(get)]
    m: Py<PyArray3<i8>>,
    #[pyo3(get)]
    p: Py<PyArray3<i8>>,
    #[pyo3(get)]
    inflectional: Py<PyArray3<i8>>,
    #[pyo3(get)]
    energy: Py<PyArray3<f64>>,
    #[pyo3(get)]
    beta: Py<PyArray3<f64>>,
    #[pyo3(get)]
    modulus: Py<PyArray3<f64>>,
    #[pyo3(get, name = "M_0")]
    m_0: Py<PyArray3<f64>>,
    #[pyo3(get, name = "M_l")]
    m_l: Py<PyArray3<f64>>,
}

#[pymethods]
impl PyMapTile {
    /// A tile from its arrays (what unpickling calls: tiles computed in another process
    /// come back through a `concurrent.futures` executor).
    #[new]
    #[pyo3(signature = (i0, j0, count, flags, m, p, inflectional, energy, beta, modulus, M_0, M_l))]
    #[allow(non_snake_case, clippy::too_many_arguments)] // the attribute names
    fn new(
        i0: usize,
        j0: usize,
        count: Py<PyArray2<u8>>,
        flags: Py<PyArray2<u8>>,
        m: Py<PyArray3<i8>>,
        p: Py<PyArray3<i8>>,
        inflectional: Py<PyArray3<i8>>,
        energy: Py<PyArray3<f64>>,
        beta: Py<PyArray3<f64>>,
        modulus: Py<PyArray3<f64>>,
        M_0: Py<PyArray3<f64>>,
        M_l: Py<PyArray3<f64>>,
    ) -> Self {
        PyMapTile {
            i0,
            j0,
            count,
            flags,
            m,
            p,
            inflectional,
            energy,
            beta,
            modulus,
            m_0: M_0,
            m_l: M_l,
        }
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let t = slf.get();
        let args = (
            t.i0,
            t.j0,
            t.count.clone_ref(py),
            t.flags.clone_ref(py),
            t.m.clone_ref(py),
            t.p.clone_ref(py),
            t.inflectional.clone_ref(py),
            t.energy.clone_ref(py),
            t.beta.clone_ref(py),
            t.modulus.clone_ref(py),
            t.m_0.clone_ref(py),
            t.m_l.clone_ref(py),
        )
            .into_pyobject(py)?;
        Ok((slf.get_type().into_any(), args))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let shape = self.count.bind(py).shape().to_vec();
        format!("MapTile(i0={}, j0={}, shape={shape:?})", self.i0, self.j0)
    }
}

fn map_tile(py: Python<'_>, r: &TileResult) -> PyMapTile {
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
    PyMapTile {
        i0: r.i0,
        j0: r.j0,
        count: PyArray2::from_owned_array(py, count).unbind(),
        flags: PyArray2::from_owned_array(py, flags).unbind(),
        m: PyArray3::from_owned_array(py, m).unbind(),
        p: PyArray3::from_owned_array(py, p).unbind(),
        inflectional: PyArray3::from_owned_array(py, inflectional).unbind(),
        energy: PyArray3::from_owned_array(py, energy).unbind(),
        beta: PyArray3::from_owned_array(py, beta).unbind(),
        modulus: PyArray3::from_owned_array(py, modulus).unbind(),
        m_0: PyArray3::from_owned_array(py, m0).unbind(),
        m_l: PyArray3::from_owned_array(py, ml).unbind(),
    }
}

/// The stable states on the points owned by each of `tiles` (from [`map_tiling`]), one
/// [`PyMapTile`] per tile, computed on Rust threads with the GIL released, Ctrl-C checked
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
    m_max: i64,
    resolution: (i64, i64),
    coarse: usize,
    threads: Option<i64>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Vec<PyMapTile>> {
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
    Ok(results.iter().map(|r| map_tile(py, r)).collect())
}

/// One grey line (`snaprs_maps::grey_lines::GreyLine`): equilibria of the family
/// `(m, p)` with null moment at the end `end` (0: `s = 0`, 1: `s = l`), at the points
/// `(theta_A, theta_S)` in order (`theta_A` in `[-pi, pi]`), with each one's energy and
/// whether it is stable.
#[pyclass(frozen, name = "GreyLine", module = "snaprs._core")]
pub struct PyGreyLine {
    #[pyo3(get)]
    m: u32,
    #[pyo3(get)]
    p: u8,
    #[pyo3(get)]
    end: u8,
    #[pyo3(get, name = "theta_A")]
    theta_a: Py<PyArray1<f64>>,
    #[pyo3(get, name = "theta_S")]
    theta_s: Py<PyArray1<f64>>,
    #[pyo3(get)]
    energy: Py<PyArray1<f64>>,
    #[pyo3(get)]
    stable: Py<PyArray1<bool>>,
}

#[pymethods]
impl PyGreyLine {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "GreyLine(m={}, p={}, end={}, points={})",
            self.m,
            self.p,
            self.end,
            self.theta_a.bind(py).len()
        )
    }
}

/// The grey lines at end distance `d` (null moment at one end, the clamped-hinged strip).
#[pyfunction]
#[pyo3(signature = (d, m_max=2))]
pub fn grey_lines(py: Python<'_>, d: f64, m_max: i64) -> PyResult<Vec<PyGreyLine>> {
    if !(d.is_finite() && (0.0..=1.0).contains(&d)) {
        return Err(DomainError::new_err(format!(
            "grey_lines: argument d: {d} outside the allowed range [0, 1] (units of l)"
        )));
    }
    let m_max = crate::convert::m_max("grey_lines", m_max)?;
    let lines =
        py.detach(|| snaprs_maps::grey_lines::grey_lines(d, m_max, GreyLineOptions::default()));
    Ok(lines
        .iter()
        .map(|c| {
            let (m, p) = match c.family {
                Family::NonInflectional => (0, 0),
                Family::Inflectional { m, p } => (m, p),
            };
            PyGreyLine {
                m,
                p,
                end: c.end,
                theta_a: PyArray1::from_slice(py, &c.theta_a).unbind(),
                theta_s: PyArray1::from_slice(py, &c.theta_s).unbind(),
                energy: PyArray1::from_slice(py, &c.energy).unbind(),
                stable: PyArray1::from_slice(py, &c.stable).unbind(),
            }
        })
        .collect())
}
