//! `Stability`: the verdict on one equilibrium (`Equilibrium.stability()`, and each item of
//! `stability_batch`), a thin wrapper of `snaprs_stability::stability` (paper Sect. 3.1,
//! eqn `solveeq2`).

use crate::errors::{stability_error, DomainError};
use pyo3::prelude::*;
use snaprs_elastica::Shape;
use snaprs_stability::{stability, GalerkinOptions, ScanOptions, Stability, Verdict};

/// The verdict on one equilibrium (see `Equilibrium.stability`).
#[pyclass(frozen, name = "Stability", module = "snaprs._core")]
pub struct PyStability {
    st: Stability,
}

#[pymethods]
impl PyStability {
    /// "stable", "unstable" or "critical"
    #[getter]
    fn verdict(&self) -> &'static str {
        match self.st.verdict {
            Verdict::Stable => "stable",
            Verdict::Unstable => "unstable",
            Verdict::Critical => "critical",
        }
    }
    /// stable, or critical with the higher variations saying stable
    #[getter]
    fn stable(&self) -> bool {
        self.st.is_stable()
    }
    /// roots of det A(zeta) in [0, 1], increasing (a double root once)
    #[getter]
    fn zeta_roots(&self) -> Vec<f64> {
        self.st.zeta_roots.clone()
    }
    /// whether each root is double
    #[getter]
    fn double_roots(&self) -> Vec<bool> {
        self.st.double.clone()
    }
    /// unstable modes (roots in (0, 1), double ones twice)
    #[getter]
    fn n_unstable(&self) -> usize {
        self.st.n_unstable
    }
    /// smallest eigenvalue lambda = 1 - 1/zeta of the Galerkin cross-check (None if skipped)
    #[getter]
    fn min_eigenvalue(&self) -> Option<f64> {
        self.st.galerkin.as_ref().map(|g| g.min_eigenvalue())
    }
    /// negative eigenvalues of the Galerkin cross-check (None if skipped)
    #[getter]
    fn morse_index(&self) -> Option<usize> {
        self.st.galerkin.as_ref().map(|g| g.morse_index)
    }
    /// delta^3 V .. delta^6 V on the eigenfunction of zeta = 1 (critical only)
    #[getter]
    fn variations(&self) -> Option<(f64, f64, f64, f64)> {
        self.st.variations.map(|v| (v[0], v[1], v[2], v[3]))
    }
    /// for a critical full period (null curvature at both ends): c_4 of the energy reduced
    /// onto the constraint manifold along the sliding mode (max |phi| = 1, B/l), which
    /// decides there instead of the variations
    #[getter]
    fn reduced_quartic(&self) -> Option<f64> {
        self.st.reduced_quartic
    }
    /// for a critical loop between straight tails: K = d^2 V / d delta^2 of the energy
    /// reduced along the loop's slide by delta (B/l^3; positive: stable), which decides
    /// there (snaprs_stability::slide)
    #[getter]
    fn loop_slide(&self) -> Option<f64> {
        self.st.loop_slide.map(|ls| ls.stiffness)
    }
    /// ln |K| of `loop_slide` (finite where K underflows next to the separatrix)
    #[getter]
    fn loop_slide_ln(&self) -> Option<f64> {
        self.st.loop_slide.map(|ls| ls.ln_stiffness)
    }
    /// how the verdict was reached: "eigenvalues", or for a critical equilibrium "reduced
    /// quartic", "loop slide", "higher variations" or "undecided"
    #[getter]
    fn decided_by(&self) -> &'static str {
        self.st.decided_by()
    }
    /// what the higher variations (or the reduced quartic) decide for a critical
    /// equilibrium (None: undecided)
    #[getter]
    fn critical_stable(&self) -> Option<bool> {
        self.st.critical_stable
    }
    /// a root next to 1 whose side neither discretisation resolves (verdict critical)
    #[getter]
    fn ambiguous(&self) -> bool {
        self.st.ambiguous
    }
    /// distance from zeta = 1 within which a root counts as at 1 (1e-9, or three estimated
    /// discretisation errors of a root next to 1)
    #[getter]
    fn zeta_one_tolerance(&self) -> f64 {
        self.st.one_tol
    }
    /// det A evaluations and integration steps the scan used
    #[getter]
    fn evaluations(&self) -> usize {
        self.st.scan.evaluations
    }
    #[getter]
    fn steps(&self) -> usize {
        self.st.scan.steps
    }
    fn __repr__(&self) -> String {
        format!(
            "Stability({}, zeta_roots={:?}, n_unstable={})",
            self.verdict(),
            self.st.zeta_roots,
            self.st.n_unstable
        )
    }
}

fn options(samples: usize, steps: Option<usize>) -> PyResult<ScanOptions> {
    if !(4..=4096).contains(&samples) {
        return Err(DomainError::new_err(format!(
            "stability: argument samples: {samples} outside the allowed range [4, 4096]"
        )));
    }
    if let Some(n) = steps {
        if !(16..=1 << 20).contains(&n) {
            return Err(DomainError::new_err(format!(
                "stability: argument steps: {n} outside the allowed range [16, 1048576]"
            )));
        }
    }
    Ok(ScanOptions { samples, steps })
}

/// `Equilibrium.stability`: the det A scan, and the Galerkin cross-check if `cross_check`.
pub(crate) fn stability_of(
    py: Python<'_>,
    shape: Shape,
    cross_check: bool,
    samples: usize,
    steps: Option<usize>,
) -> PyResult<PyStability> {
    let opts = options(samples, steps)?;
    let cross = cross_check.then(GalerkinOptions::default);
    let st = py
        .detach(|| stability(&shape, opts, cross))
        .map_err(stability_error)?;
    Ok(PyStability { st })
}

/// [`stability_of`] without the scan options (the default scan) for many equilibria, in
/// parallel Rust threads with the GIL released (independent of the number of threads), in
/// blocks with Ctrl-C checks between them ([`crate::pool::par_blocks`]).
pub(crate) fn stability_many(
    py: Python<'_>,
    shapes: &[Shape],
    cross_check: bool,
    threads: Option<i64>,
) -> PyResult<Vec<PyStability>> {
    let cross = cross_check.then(GalerkinOptions::default);
    let out = crate::pool::par_blocks(py, shapes, threads, |sh| {
        stability(sh, ScanOptions::default(), cross)
    })?;
    out.into_iter()
        .map(|r| r.map(|st| PyStability { st }).map_err(stability_error))
        .collect()
}
