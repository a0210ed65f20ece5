//! `Equilibrium` and `equilibria`: thin wrappers of `snaprs_elastica`.

use crate::errors::DomainError;
use numpy::ndarray::ArrayD;
use numpy::{AllowTypeChange, PyArrayDyn, PyArrayLikeDyn, PyReadonlyArray1, PyUntypedArray};
use pyo3::prelude::*;
use snaprs_elastica::{equilibria_with, Ends, Family, Resolution, Shape, ShapeError};

fn shape_err(e: ShapeError) -> PyErr {
    pyo3::exceptions::PyArithmeticError::new_err(format!("elastica field: {e}"))
}

/// One equilibrium of the strip (see `snaprs.equilibria`).
#[pyclass(frozen, name = "Equilibrium", module = "snaprs._core")]
pub struct PyEquilibrium {
    pub(crate) shape: Shape,
}

impl PyEquilibrium {
    /// `f` at every arc length in `s`, like a numpy ufunc: a number (or a 0-d array) gives
    /// a float, any other array-like (a list, a tuple, an integer or non-contiguous array
    /// of any shape) a float64 array of its shape.
    fn map_s<'py>(
        &self,
        py: Python<'py>,
        s: &Bound<'py, PyAny>,
        f: impl Fn(&Shape, f64) -> Result<f64, ShapeError> + Sync,
    ) -> PyResult<Bound<'py, PyAny>> {
        let scalar = |x: f64| -> PyResult<Bound<'py, PyAny>> {
            Ok(f(&self.shape, x)
                .map_err(shape_err)?
                .into_pyobject(py)?
                .into_any())
        };
        if s.is_none() {
            return Err(pyo3::exceptions::PyTypeError::new_err(
                "s must be a number or an array-like of numbers, not None",
            ));
        }
        if s.cast::<PyUntypedArray>().is_err() {
            if let Ok(x) = s.extract::<f64>() {
                return scalar(x);
            }
        }
        let arr: PyArrayLikeDyn<'py, f64, AllowTypeChange> = s.extract()?;
        let input = arr.as_array();
        if input.ndim() == 0 {
            return scalar(input.iter().copied().next().unwrap_or(f64::NAN));
        }
        let shape = self.shape;
        let out = py.detach(|| {
            let mut out = ArrayD::<f64>::zeros(input.raw_dim());
            for (o, &x) in out.iter_mut().zip(input.iter()) {
                *o = f(&shape, x)?;
            }
            Ok::<_, ShapeError>(out)
        });
        Ok(PyArrayDyn::from_owned_array(py, out.map_err(shape_err)?).into_any())
    }
}

#[pymethods]
impl PyEquilibrium {
    /// "inflectional" or "non-inflectional"
    #[getter]
    fn family(&self) -> &'static str {
        match self.shape.family {
            Family::NonInflectional => "non-inflectional",
            Family::Inflectional { .. } => "inflectional",
        }
    }
    #[getter]
    fn m(&self) -> u32 {
        self.shape.inflections()
    }
    #[getter]
    fn p(&self) -> PyResult<u8> {
        self.shape.p().map_err(shape_err)
    }
    #[getter]
    fn beta(&self) -> f64 {
        self.shape.beta
    }
    #[getter]
    fn eta(&self) -> Option<f64> {
        matches!(self.shape.family, Family::Inflectional { .. }).then_some(self.shape.k)
    }
    #[getter]
    fn xi(&self) -> Option<f64> {
        matches!(self.shape.family, Family::NonInflectional).then_some(self.shape.k)
    }
    /// complementary modulus `sqrt(1 - k^2)`, exact also where `k` rounds to 1
    #[getter]
    fn k_complement(&self) -> f64 {
        self.shape.modulus.kc()
    }
    /// one representative of a continuum of equal-energy equilibria (d = 0, theta_0 = theta_l)
    #[getter]
    fn continuum(&self) -> bool {
        self.shape.continuum
    }
    #[getter]
    fn gamma_l(&self) -> f64 {
        self.shape.gamma_l()
    }
    #[getter]
    fn energy(&self) -> f64 {
        self.shape.energy()
    }
    #[getter(R_x)]
    fn r_x(&self) -> f64 {
        self.shape.reactions().0
    }
    #[getter(R_y)]
    fn r_y(&self) -> f64 {
        self.shape.reactions().1
    }
    #[getter(M_0)]
    fn m_0(&self) -> PyResult<f64> {
        self.shape.curvature(0.0).map_err(shape_err)
    }
    #[getter(M_l)]
    fn m_l(&self) -> PyResult<f64> {
        self.shape.curvature(1.0).map_err(shape_err)
    }
    #[getter]
    fn d(&self) -> f64 {
        self.shape.ends.d
    }
    #[getter]
    fn theta_0(&self) -> f64 {
        self.shape.ends.theta_0
    }
    #[getter]
    fn theta_l(&self) -> f64 {
        self.shape.ends.theta_l
    }
    #[getter]
    fn residual(&self) -> (f64, f64) {
        let r = self.shape.residual();
        (r[0], r[1])
    }
    /// the stability of this equilibrium (det A scan + Galerkin cross-check)
    #[pyo3(signature = (cross_check=true, samples=32, steps=None))]
    fn stability(
        &self,
        py: Python<'_>,
        cross_check: bool,
        samples: usize,
        steps: Option<usize>,
    ) -> PyResult<crate::stability::PyStability> {
        crate::stability::judge(py, self.shape, cross_check, samples, steps)
    }
    /// rotation theta(s)
    fn theta<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.map_s(py, s, |sh, x| sh.theta(x))
    }
    /// curvature theta'(s)
    fn curvature<'py>(
        &self,
        py: Python<'py>,
        s: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.map_s(py, s, |sh, x| sh.curvature(x))
    }
    /// x(s)
    fn x<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.map_s(py, s, |sh, v| sh.xy(v).map(|p| p.0))
    }
    /// y(s)
    fn y<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.map_s(py, s, |sh, v| sh.xy(v).map(|p| p.1))
    }
    fn __repr__(&self) -> String {
        let k = match self.shape.family {
            Family::NonInflectional => format!("xi={:.12}", self.shape.k),
            Family::Inflectional { .. } => format!("eta={:.12}", self.shape.k),
        };
        format!(
            "Equilibrium({}, m={}, beta={:.12}, {k}, energy={:.9})",
            self.family(),
            self.m(),
            self.shape.beta,
            self.shape.energy()
        )
    }
}

/// The sampling resolution `(n_beta, n_v)` of each family's window, checked.
pub(crate) fn resolution(fname: &str, res: (usize, usize)) -> PyResult<Resolution> {
    const RANGE: std::ops::RangeInclusive<usize> = 4..=1024;
    if !RANGE.contains(&res.0) || !RANGE.contains(&res.1) {
        return Err(DomainError::new_err(format!(
            "{fname}: argument resolution: {res:?} outside the allowed range [4, 1024] x [4, 1024]"
        )));
    }
    Ok(Resolution {
        beta: res.0,
        v: res.1,
    })
}

/// Every equilibrium with `m <= m_max` of the end conditions `(d, theta_0, theta_l)`.
#[pyfunction]
#[pyo3(signature = (d, theta_0, theta_l, m_max=2, resolution=(24, 24)))]
pub fn equilibria(
    py: Python<'_>,
    d: f64,
    theta_0: f64,
    theta_l: f64,
    m_max: u32,
    resolution: (usize, usize),
) -> PyResult<Vec<PyEquilibrium>> {
    let res = self::resolution("equilibria", resolution)?;
    let ends = Ends::new(d, theta_0, theta_l)
        .map_err(|e| DomainError::new_err(format!("equilibria: argument {}: {e}", e.arg())))?;
    let found = py.detach(|| equilibria_with(ends, m_max, res));
    Ok(found
        .into_iter()
        .map(|shape| PyEquilibrium { shape })
        .collect())
}

/// Checked end conditions from three equal-length arrays; errors name the function, the
/// argument and the index.
pub(crate) fn ends_of(
    fname: &str,
    d: &PyReadonlyArray1<'_, f64>,
    theta_0: &PyReadonlyArray1<'_, f64>,
    theta_l: &PyReadonlyArray1<'_, f64>,
) -> PyResult<Vec<Ends>> {
    let (d, t0, tl) = (d.as_array(), theta_0.as_array(), theta_l.as_array());
    if t0.len() != d.len() || tl.len() != d.len() {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "{fname}: d, theta_0 and theta_l must have the same length"
        )));
    }
    (0..d.len())
        .map(|i| {
            Ends::new(d[i], t0[i], tl[i]).map_err(|e| {
                DomainError::new_err(format!("{fname}: argument {} at index {i}: {e}", e.arg()))
            })
        })
        .collect()
}

/// `f` over `items` on Rust threads with the GIL released, one item per task, in blocks of
/// [`BLOCK`] with Ctrl-C checked between them; the results in order, independent of the
/// number of threads.
pub(crate) fn par_blocks<T: Sync, R: Send>(
    py: Python<'_>,
    items: &[T],
    threads: Option<usize>,
    f: impl Fn(&T) -> R + Sync,
) -> PyResult<Vec<R>> {
    let t = snaprs_parallel::resolve_threads(threads);
    let mut out = Vec::with_capacity(items.len());
    for block in items.chunks(BLOCK) {
        let done: Vec<R> = py.detach(|| {
            snaprs_parallel::with_pool(t, || {
                use snaprs_parallel::rayon_prelude::*;
                block.par_iter().map(&f).collect()
            })
        });
        out.extend(done);
        py.check_signals()?;
    }
    Ok(out)
}

/// Items handed to the thread pool at a time; Ctrl-C is checked between blocks.
const BLOCK: usize = 512;

/// [`equilibria`] at many end conditions (equal-length 1-D arrays), in parallel Rust
/// threads with the GIL released; one list of equilibria per point, independent of the
/// number of threads. Interruptible (Ctrl-C) between blocks of [`BLOCK`] points.
#[pyfunction]
#[pyo3(signature = (d, theta_0, theta_l, m_max=2, threads=None, resolution=(24, 24)))]
pub fn equilibria_batch(
    py: Python<'_>,
    d: PyReadonlyArray1<'_, f64>,
    theta_0: PyReadonlyArray1<'_, f64>,
    theta_l: PyReadonlyArray1<'_, f64>,
    m_max: u32,
    threads: Option<usize>,
    resolution: (usize, usize),
) -> PyResult<Vec<Vec<PyEquilibrium>>> {
    let res = self::resolution("equilibria_batch", resolution)?;
    let ends = ends_of("equilibria_batch", &d, &theta_0, &theta_l)?;
    // one point per task: an enumeration is long enough to be worth a thread on its own
    let out = par_blocks(py, &ends, threads, |e| equilibria_with(*e, m_max, res))?;
    Ok(out
        .into_iter()
        .map(|v| v.into_iter().map(|shape| PyEquilibrium { shape }).collect())
        .collect())
}
