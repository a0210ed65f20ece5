//! `Equilibrium`, `equilibria` (all of them, or the stable ones) and the batch forms: thin
//! wrappers of `snaprs_elastica` (paper Sect. 2-3, eqn `sistPOSnoflex`) and
//! `snaprs_stability::stable_equilibria` (Sect. 3.1).

use crate::convert;
use crate::errors::{shape_error, stability_error, DomainError};
use crate::pool::par_blocks;
use crate::stability::{stability_many, stability_of, PyStability};
use crate::statics::{self_contact, PySelfContact};
use numpy::ndarray::ArrayD;
use numpy::{AllowTypeChange, PyArrayDyn, PyArrayLikeDyn, PyReadonlyArray1, PyUntypedArray};
use pyo3::prelude::*;
use snaprs_elastica::{equilibria_with, Ends, Family, Resolution, Shape, ShapeError, ShapeParts};
use snaprs_elliptic::Modulus;
use snaprs_stability::{stable_equilibria, ScanOptions, StabilityError, VerdictBy};

/// One equilibrium of the strip (see `snaprs.equilibria`).
#[pyclass(frozen, name = "Equilibrium", module = "snaprs._core")]
pub struct PyEquilibrium {
    pub(crate) shape: Shape,
}

impl PyEquilibrium {
    /// `f` at every arc length in `s`, like a numpy ufunc: a number (or a 0-d array) gives
    /// a float, any other array-like (a list, a tuple, an integer or non-contiguous array
    /// of any shape) a float64 array of its shape. Every `s` must lie in `[0, 1]` (arc
    /// length in units of `l`): else a `DomainError` naming `field`'s argument `s`.
    fn map_s<'py>(
        &self,
        py: Python<'py>,
        field: &str,
        s: &Bound<'py, PyAny>,
        f: impl Fn(&Shape, f64) -> Result<f64, ShapeError> + Sync,
    ) -> PyResult<Bound<'py, PyAny>> {
        let scalar = |x: f64| -> PyResult<Bound<'py, PyAny>> {
            arc_length(field, x)?;
            Ok(f(&self.shape, x)
                .map_err(shape_error)?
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
        if let Some(&x) = input.iter().find(|x| !(0.0..=1.0).contains(*x)) {
            arc_length(field, x)?;
        }
        let shape = self.shape;
        let out = py.detach(|| {
            let mut out = ArrayD::<f64>::zeros(input.raw_dim());
            for (o, &x) in out.iter_mut().zip(input.iter()) {
                *o = f(&shape, x)?;
            }
            Ok::<_, ShapeError>(out)
        });
        Ok(PyArrayDyn::from_owned_array(py, out.map_err(shape_error)?).into_any())
    }
}

/// An arc length `s` outside `[0, 1]` (or NaN): the fields are defined on the strip only.
fn arc_length(field: &str, s: f64) -> PyResult<()> {
    if (0.0..=1.0).contains(&s) {
        return Ok(());
    }
    Err(DomainError::new_err(format!(
        "Equilibrium.{field}: argument s: {s} must lie in [0, 1] (arc length in units of l)"
    )))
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
        self.shape.p().map_err(shape_error)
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
        self.shape.curvature(0.0).map_err(shape_error)
    }
    #[getter(M_l)]
    fn m_l(&self) -> PyResult<f64> {
        self.shape.curvature(1.0).map_err(shape_error)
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
    ) -> PyResult<PyStability> {
        stability_of(py, self.shape, cross_check, samples, steps)
    }
    /// the self-contact of the centreline (Sect. 3.4) for a strip of `thickness` (units of l)
    #[pyo3(signature = (thickness=0.0))]
    fn self_contact(&self, py: Python<'_>, thickness: f64) -> PyResult<PySelfContact> {
        self_contact(py, self.shape, thickness)
    }
    /// rotation theta(s) (rad), arc length s in [0, 1] (units of l); eqn rotasol
    fn theta<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.map_s(py, "theta", s, |sh, x| sh.theta(x))
    }
    /// curvature theta'(s) (units of 1/l), s in [0, 1]
    fn curvature<'py>(
        &self,
        py: Python<'py>,
        s: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.map_s(py, "curvature", s, |sh, x| sh.curvature(x))
    }
    /// x(s) (units of l), s in [0, 1]; eqn X1X2
    fn x<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.map_s(py, "x", s, |sh, v| sh.xy(v).map(|p| p.0))
    }
    /// y(s) (units of l), s in [0, 1]; eqn X1X2
    fn y<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.map_s(py, "y", s, |sh, v| sh.xy(v).map(|p| p.1))
    }
    /// Pickling: the exact parameters the shape is built from (`Shape::parts`), rebuilt
    /// bit for bit by `_equilibrium_from_parts` (no new solve).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, PartsTuple)> {
        let f = py
            .import("snaprs._core")?
            .getattr("_equilibrium_from_parts")?;
        Ok((f, parts_tuple(&self.shape.parts())))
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

/// `((m, p), (d, theta_0, theta_l), beta, (k, k^2, k'^2, k'^2 low part), v, K of the
/// separatrix regime or None, (straight, continuum))`, `m = -1` for the non-inflectional
/// family.
type PartsTuple = (
    (i64, u8),
    (f64, f64, f64),
    f64,
    (f64, f64, f64, f64),
    f64,
    Option<f64>,
    (bool, bool),
);

fn parts_tuple(p: &ShapeParts) -> PartsTuple {
    let family = match p.family {
        Family::NonInflectional => (-1, 0),
        Family::Inflectional { m, p } => (i64::from(m), p),
    };
    let md = p.modulus;
    (
        family,
        (p.ends.d, p.ends.theta_0, p.ends.theta_l),
        p.beta,
        (md.k, md.m, md.kc2, md.kc2_lo),
        p.v,
        p.separatrix_k,
        (p.straight, p.continuum),
    )
}

/// The `Equilibrium` of a pickled parts tuple (`Equilibrium.__reduce__`), rebuilt bit for
/// bit; a tuple that describes no shape raises `DomainError`.
#[pyfunction]
#[pyo3(name = "_equilibrium_from_parts")]
pub fn equilibrium_from_parts(
    family: (i64, u8),
    ends: (f64, f64, f64),
    beta: f64,
    modulus: (f64, f64, f64, f64),
    v: f64,
    separatrix_k: Option<f64>,
    flags: (bool, bool),
) -> PyResult<PyEquilibrium> {
    let ((m, p), (d, theta_0, theta_l), (k, k2, kc2, kc2_lo)) = (family, ends, modulus);
    let (straight, continuum) = flags;
    let bad = |what: String| DomainError::new_err(format!("_equilibrium_from_parts: {what}"));
    let family = if m < 0 {
        Family::NonInflectional
    } else {
        Family::Inflectional {
            m: u32::try_from(m).map_err(|_| bad(format!("argument m: {m} too large")))?,
            p,
        }
    };
    let parts = ShapeParts {
        family,
        ends: Ends::new(d, theta_0, theta_l).map_err(|e| bad(format!("ends: {e}")))?,
        beta,
        modulus: Modulus {
            k,
            m: k2,
            kc2,
            kc2_lo,
        },
        v,
        separatrix_k,
        straight,
        continuum,
    };
    if !([beta, k, k2, kc2, kc2_lo, v].iter().all(|x| x.is_finite())
        && (0.0..=1.0).contains(&k)
        && separatrix_k.is_none_or(f64::is_finite))
    {
        return Err(bad(format!(
            "parameters (beta, k, v) = ({beta}, {k}, {v}) not finite or k outside [0, 1]"
        )));
    }
    let shape = Shape::from_parts(&parts).map_err(|e| bad(format!("no shape: {e}")))?;
    Ok(PyEquilibrium { shape })
}

/// The equilibria at `ends`: all of them, or (`stable`) the stable ones by the full verdict
/// (`snaprs_stability::stable_equilibria` with `VerdictBy::Stability`: what
/// `Equilibrium.stability()` says), the first that cannot be judged an error.
fn found(
    ends: Ends,
    m_max: u32,
    res: Resolution,
    stable: bool,
) -> Result<Vec<Shape>, StabilityError> {
    if !stable {
        return Ok(equilibria_with(ends, m_max, res));
    }
    let st = stable_equilibria(
        ends,
        m_max,
        res,
        ScanOptions::default(),
        VerdictBy::Stability,
    );
    match st.error {
        Some(e) => Err(e),
        None => Ok(st.states.into_iter().map(|s| s.shape).collect()),
    }
}

fn wrap(shapes: Vec<Shape>) -> Vec<PyEquilibrium> {
    shapes
        .into_iter()
        .map(|shape| PyEquilibrium { shape })
        .collect()
}

/// The name errors give: `snaprs.equilibria` or `snaprs.stable_equilibria` (and `_batch`).
fn name(stable: bool, batch: bool) -> &'static str {
    match (stable, batch) {
        (false, false) => "equilibria",
        (true, false) => "stable_equilibria",
        (false, true) => "equilibria_batch",
        (true, true) => "stable_equilibria_batch",
    }
}

/// Every equilibrium with `m <= m_max` of the end conditions `(d, theta_0, theta_l)`, or
/// with `stable` every stable one.
#[pyfunction]
#[pyo3(signature = (d, theta_0, theta_l, m_max=2, resolution=(24, 24), stable=false))]
pub fn equilibria(
    py: Python<'_>,
    d: f64,
    theta_0: f64,
    theta_l: f64,
    m_max: i64,
    resolution: (i64, i64),
    stable: bool,
) -> PyResult<Vec<PyEquilibrium>> {
    let fname = name(stable, false);
    let (m_max, res) = convert::search(fname, m_max, resolution)?;
    let ends = convert::ends(fname, d, theta_0, theta_l)?;
    let shapes = py
        .detach(|| found(ends, m_max, res, stable))
        .map_err(stability_error)?;
    Ok(wrap(shapes))
}

/// [`equilibria`] at many end conditions (equal-length 1-D arrays), in parallel Rust
/// threads with the GIL released; one list of equilibria per point, independent of the
/// number of threads. Interruptible (Ctrl-C) between blocks of points
/// ([`crate::pool::par_blocks`]).
#[pyfunction]
#[pyo3(signature = (d, theta_0, theta_l, m_max=2, threads=None, resolution=(24, 24), stable=false))]
#[allow(clippy::too_many_arguments)] // the binding's arguments, checked in one place
pub fn equilibria_batch(
    py: Python<'_>,
    d: PyReadonlyArray1<'_, f64>,
    theta_0: PyReadonlyArray1<'_, f64>,
    theta_l: PyReadonlyArray1<'_, f64>,
    m_max: i64,
    threads: Option<i64>,
    resolution: (i64, i64),
    stable: bool,
) -> PyResult<Vec<Vec<PyEquilibrium>>> {
    let fname = name(stable, true);
    let (m_max, res) = convert::search(fname, m_max, resolution)?;
    convert::batch(fname, d.as_array().len(), m_max)?;
    let ends = convert::ends_of(fname, &d, &theta_0, &theta_l)?;
    // one point per task: an enumeration is long enough to be worth a thread on its own
    let out = par_blocks(py, &ends, threads, |e| found(*e, m_max, res, stable))?;
    out.into_iter()
        .map(|r| r.map(wrap).map_err(stability_error))
        .collect()
}

/// The stability of many equilibria (`Equilibrium.stability(cross_check)` with the default
/// scan), in parallel Rust threads with the GIL released, independent of the number of
/// threads.
#[pyfunction]
#[pyo3(signature = (equilibria, cross_check=false, threads=None))]
pub fn stability_batch(
    py: Python<'_>,
    equilibria: Vec<PyRef<'_, PyEquilibrium>>,
    cross_check: bool,
    threads: Option<i64>,
) -> PyResult<Vec<PyStability>> {
    let shapes: Vec<Shape> = equilibria.iter().map(|e| e.shape).collect();
    stability_many(py, &shapes, cross_check, threads)
}
