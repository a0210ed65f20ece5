//! Bounds on the enumerator's size-like arguments (the largest inflection number
//! `m_max`, the sampling [`Resolution`] of the windows of eqn `sistPOSnoflex`, and the
//! length of a batch of end conditions), checked before anything is allocated: memory
//! and work grow with each of them (a [`crate::Frame`] holds one sample per family, column
//! and row), and an allocation that fails aborts the process.

use crate::bracket::{Resolution, EDGE_ROWS};
use std::fmt;

/// Largest `m_max`: a shape with `m` inflections has `gamma l >= (m - 1) pi` (each arc
/// between two inflections spans `2 K / gamma >= pi / gamma`), beyond 3000 here, far past
/// every load the stability scan resolves.
pub const M_MAX: u32 = 1000;
/// Samples per window axis (`n_beta`, `n_v`).
pub const RESOLUTION_MIN: usize = 4;
pub const RESOLUTION_MAX: usize = 1024;
/// Largest number of samples of one frame, `(2 m_max + 2)` families times its columns
/// times its rows (~24 bytes each: 400 MB).
pub const FRAME_SAMPLES_MAX: usize = 1 << 24;
/// Largest `points x (m_max + 1)` of one batch of end conditions: the equilibria found
/// (a few per family and point) are all held at once.
pub const BATCH_MAX: usize = 1 << 23;

/// A size-like argument outside what can be computed.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitError {
    /// the argument(s), as the public functions name them
    pub arg: &'static str,
    /// the value(s) given
    pub value: String,
    /// the allowed range, in words
    pub allowed: String,
}

impl fmt::Display for LimitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} outside the allowed range {}",
            self.value, self.allowed
        )
    }
}

impl std::error::Error for LimitError {}

/// Samples of a frame of `m_max` and `res` (an upper estimate: the regular columns and
/// rows plus the kinks, slivers and edge rows added to them).
pub fn frame_samples(m_max: u32, res: Resolution) -> usize {
    let families = 2 * m_max as usize + 2;
    families * (res.beta + 16) * (res.v + EDGE_ROWS)
}

/// `m_max` in `[0, M_MAX]`.
pub fn check_m_max(m_max: u32) -> Result<(), LimitError> {
    if m_max > M_MAX {
        return Err(LimitError {
            arg: "m_max",
            value: m_max.to_string(),
            allowed: format!("[0, {M_MAX}]"),
        });
    }
    Ok(())
}

/// `res` in `[RESOLUTION_MIN, RESOLUTION_MAX]^2`.
pub fn check_resolution(res: Resolution) -> Result<(), LimitError> {
    let range = RESOLUTION_MIN..=RESOLUTION_MAX;
    if !range.contains(&res.beta) || !range.contains(&res.v) {
        return Err(LimitError {
            arg: "resolution",
            value: format!("({}, {})", res.beta, res.v),
            allowed: format!(
                "[{RESOLUTION_MIN}, {RESOLUTION_MAX}] x [{RESOLUTION_MIN}, {RESOLUTION_MAX}]"
            ),
        });
    }
    Ok(())
}

/// One search: `m_max`, `res`, and the frame they make within [`FRAME_SAMPLES_MAX`].
pub fn check_search(m_max: u32, res: Resolution) -> Result<(), LimitError> {
    check_m_max(m_max)?;
    check_resolution(res)?;
    let n = frame_samples(m_max, res);
    if n > FRAME_SAMPLES_MAX {
        return Err(LimitError {
            arg: "m_max, resolution",
            value: format!(
                "m_max = {m_max} with resolution ({}, {}) ({n} samples)",
                res.beta, res.v
            ),
            allowed: format!(
                "(2 m_max + 2) (n_beta + 16) (n_v + {EDGE_ROWS}) <= {FRAME_SAMPLES_MAX}"
            ),
        });
    }
    Ok(())
}

/// A batch of `points` searches with `m_max`: `points (m_max + 1) <= BATCH_MAX`.
pub fn check_batch(points: usize, m_max: u32) -> Result<(), LimitError> {
    check_m_max(m_max)?;
    if points.saturating_mul(m_max as usize + 1) > BATCH_MAX {
        return Err(LimitError {
            arg: "batch length",
            value: format!("{points} points with m_max = {m_max}"),
            allowed: format!("points (m_max + 1) <= {BATCH_MAX} (split the batch)"),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bracket::RESOLUTION;

    #[test]
    fn bounds_just_inside_and_just_outside() {
        assert!(check_m_max(M_MAX).is_ok());
        assert_eq!(check_m_max(M_MAX + 1).unwrap_err().arg, "m_max");
        assert!(check_search(M_MAX, RESOLUTION).is_ok());
        let r = |beta, v| Resolution { beta, v };
        assert!(check_search(2, r(4, 1024)).is_ok());
        assert!(check_search(2, r(1024, 1024)).is_ok());
        assert_eq!(check_search(2, r(3, 24)).unwrap_err().arg, "resolution");
        assert_eq!(check_search(2, r(24, 1025)).unwrap_err().arg, "resolution");
        // the frame's size: the largest m_max at the finest resolution
        let fine = r(1024, 1024);
        let m = (0..=M_MAX)
            .take_while(|&m| frame_samples(m, fine) <= FRAME_SAMPLES_MAX)
            .last()
            .unwrap();
        assert!(check_search(m, fine).is_ok());
        assert_eq!(
            check_search(m + 1, fine).unwrap_err().arg,
            "m_max, resolution"
        );
        let n = BATCH_MAX / 3;
        assert!(check_batch(n, 2).is_ok());
        assert!(check_batch(n + 1, 2).is_err());
        assert!(check_batch(usize::MAX, 2).is_err());
    }
}
