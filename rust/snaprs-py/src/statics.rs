//! The static results of one equilibrium beyond its stability: its self-contact
//! (`Equilibrium.self_contact`, paper Sect. 3.4, `snaprs_elastica::Shape::self_contact`) and
//! the landing of a snap from a critical state (`landing`, Sect. 3.5 / 4.1,
//! `snaprs_paths::landing`). Conversion, GIL release and errors only.

use crate::equilibria::PyEquilibrium;
use crate::errors::{shape_error, DomainError, NumericalError, ResolutionError};
use crate::follow_result::PyLanding;
use pyo3::prelude::*;
use snaprs_elastica::Shape;
use snaprs_paths::{LandingError, LandingOptions};
use snaprs_stability::StabilityError;

/// The self-contact of an equilibrium's centreline (Sect. 3.4): the pair `s1 < s2` (arc
/// lengths in `l`) of least `distance` (`l`) among the non-trivial local minima of the
/// distance between two of its points (NaN, `inf` where there is none), `touching`
/// where that is at most the `thickness` asked for, and every such pair as
/// `(s1, s2, distance)` in `pairs`, by distance.
#[pyclass(frozen, name = "SelfContact", module = "snaprs._core")]
pub struct PySelfContact {
    #[pyo3(get)]
    s1: f64,
    #[pyo3(get)]
    s2: f64,
    #[pyo3(get)]
    distance: f64,
    #[pyo3(get)]
    touching: bool,
    #[pyo3(get)]
    thickness: f64,
    #[pyo3(get)]
    pairs: Vec<(f64, f64, f64)>,
}

#[pymethods]
impl PySelfContact {
    fn __repr__(&self) -> String {
        format!(
            "SelfContact(s1={:.10}, s2={:.10}, distance={:.3e}, touching={}, thickness={})",
            self.s1,
            self.s2,
            self.distance,
            if self.touching { "True" } else { "False" },
            self.thickness
        )
    }
}

/// [`PySelfContact`] of `shape` for a strip of `thickness` (`l`, finite, `>= 0`).
pub fn self_contact(py: Python<'_>, shape: Shape, thickness: f64) -> PyResult<PySelfContact> {
    if !(thickness.is_finite() && thickness >= 0.0) {
        return Err(DomainError::new_err(format!(
            "Equilibrium.self_contact: argument thickness: {thickness} must be finite and >= 0 \
             (units of l)"
        )));
    }
    let c = py
        .detach(|| shape.self_contact(thickness))
        .map_err(shape_error)?;
    Ok(PySelfContact {
        s1: c.s1,
        s2: c.s2,
        distance: c.distance,
        touching: c.touching,
        thickness,
        pairs: c.pairs.iter().map(|p| (p.s1, p.s2, p.distance)).collect(),
    })
}

/// Where a snap from `critical` (a marginally stable equilibrium, e.g. a snap curve's
/// critical state) lands: the energy descent of a discrete strip of `segments` segments
/// along its unstable mode (side `direction` where both descend alike), polished to the
/// exact stable equilibrium at the same ends (`snaprs_paths::landing`).
#[pyfunction]
#[pyo3(signature = (critical, segments=128, direction=1, m_max=2, enumerate=false))]
pub fn landing(
    py: Python<'_>,
    critical: PyRef<'_, PyEquilibrium>,
    segments: usize,
    direction: i8,
    m_max: i64,
    enumerate: bool,
) -> PyResult<PyLanding> {
    if !(16..=4096).contains(&segments) {
        return Err(DomainError::new_err(format!(
            "landing: argument segments: {segments} outside the allowed range [16, 4096]"
        )));
    }
    if direction != 1 && direction != -1 {
        return Err(DomainError::new_err(format!(
            "landing: argument direction: {direction} must be +1 or -1"
        )));
    }
    let opts = LandingOptions {
        segments,
        direction,
        m_max: crate::convert::m_max("landing", m_max)?,
        enumerate,
        ..LandingOptions::default()
    };
    let shape = critical.shape;
    match py.detach(|| snaprs_paths::landing(&shape, opts)) {
        Ok(l) => PyLanding::new(py, &l),
        Err(e @ LandingError::Stability(StabilityError::Unresolved { .. })) => {
            Err(ResolutionError::new_err(format!("landing: {e}")))
        }
        Err(e) => Err(NumericalError::new_err(format!("landing: {e}"))),
    }
}
