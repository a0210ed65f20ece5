//! Arguments checked and converted for the core: the size-like arguments (any Python
//! integer, negative ones a `DomainError` naming them: [`size`]; `m_max`, the
//! enumerator's resolution, batch lengths, `threads`: bounded by
//! `snaprs_elastica::limits` before anything is allocated), the end conditions (one, or many from equal-length arrays), with errors naming the function,
//! the argument and (for arrays) the index. The end conditions are the paper's `(d,
//! theta_0, theta_l)` (Sect. 2, Fig. 1).

use crate::errors::DomainError;
use numpy::PyReadonlyArray1;
use pyo3::prelude::*;
use pyo3::PyErr;
use snaprs_elastica::{limits, Ends, LimitError, Resolution};

/// A size-like argument (a count, a grid's side) as Python gives it, any integer that
/// fits 64 bits: negative ones get a `DomainError` naming `arg` here, where extracting a
/// `usize` raised pyo3's `OverflowError` without the name. Bounds above are the callers'.
pub(crate) fn size(fname: &str, arg: &str, value: i64) -> PyResult<usize> {
    usize::try_from(value).map_err(|_| {
        DomainError::new_err(format!(
            "{fname}: argument {arg}: {value} is negative (a size: 0 or more)"
        ))
    })
}

/// A pair of sizes ([`size`]), e.g. a grid's `shape` or a `resolution`.
pub(crate) fn size_pair(fname: &str, arg: &str, pair: (i64, i64)) -> PyResult<(usize, usize)> {
    if pair.0 < 0 || pair.1 < 0 {
        return Err(DomainError::new_err(format!(
            "{fname}: argument {arg}: {pair:?} has a negative entry (sizes: 0 or more)"
        )));
    }
    Ok((size(fname, arg, pair.0)?, size(fname, arg, pair.1)?))
}

/// The sampling resolution `(n_beta, n_v)` of each family's window, checked.
pub(crate) fn resolution(fname: &str, res: (i64, i64)) -> PyResult<Resolution> {
    let res = size_pair(fname, "resolution", res)?;
    let res = Resolution {
        beta: res.0,
        v: res.1,
    };
    limits::check_resolution(res).map_err(|e| limit_error(fname, &e))?;
    Ok(res)
}

/// `DomainError` for a size-like argument beyond what can be computed.
pub(crate) fn limit_error(fname: &str, e: &LimitError) -> PyErr {
    DomainError::new_err(format!("{fname}: argument {}: {e}", e.arg))
}

/// One search's `m_max` and `resolution`, checked together (the frame they make) before
/// anything is allocated ([`snaprs_elastica::limits::check_search`]).
pub(crate) fn search(fname: &str, m_max: i64, res: (i64, i64)) -> PyResult<(u32, Resolution)> {
    let m = in_range(fname, m_max)?;
    let res = resolution(fname, res)?;
    limits::check_search(m, res).map_err(|e| limit_error(fname, &e))?;
    Ok((m, res))
}

/// `m_max` of a call that searches at the default resolution.
pub(crate) fn m_max(fname: &str, m_max: i64) -> PyResult<u32> {
    let m = in_range(fname, m_max)?;
    limits::check_search(m, snaprs_elastica::bracket::RESOLUTION)
        .map_err(|e| limit_error(fname, &e))?;
    Ok(m)
}

/// `m_max` (any Python integer that fits 64 bits) in `[0, M_MAX]`.
fn in_range(fname: &str, m_max: i64) -> PyResult<u32> {
    match u32::try_from(m_max) {
        Ok(m) if m <= limits::M_MAX => Ok(m),
        _ => Err(DomainError::new_err(format!(
            "{fname}: argument m_max: {m_max} outside the allowed range [0, {}]",
            limits::M_MAX
        ))),
    }
}

/// A batch of `points` searches with `m_max` ([`snaprs_elastica::limits::check_batch`]).
pub(crate) fn batch(fname: &str, points: usize, m_max: u32) -> PyResult<()> {
    limits::check_batch(points, m_max).map_err(|e| limit_error(fname, &e))
}

/// Largest `threads`: more than this many Rust threads per call is never useful, and
/// spawning them could exhaust the process.
pub(crate) const THREADS_MAX: usize = 1024;

/// `threads` (`None` or 0: every core) checked and resolved.
pub(crate) fn threads(fname: &str, threads: Option<i64>) -> PyResult<usize> {
    let threads = threads.map(|t| size(fname, "threads", t)).transpose()?;
    if let Some(t) = threads.filter(|&t| t > THREADS_MAX) {
        return Err(DomainError::new_err(format!(
            "{fname}: argument threads: {t} outside the allowed range [0, {THREADS_MAX}] \
             (0 or None: every core)"
        )));
    }
    Ok(snaprs_parallel::resolve_threads(threads))
}

/// Checked end conditions `(d, theta_0, theta_l)`.
pub(crate) fn ends(fname: &str, d: f64, theta_0: f64, theta_l: f64) -> PyResult<Ends> {
    Ends::new(d, theta_0, theta_l)
        .map_err(|e| DomainError::new_err(format!("{fname}: argument {}: {e}", e.arg())))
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
