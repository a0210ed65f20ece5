//! A loading path: the end conditions as a piecewise-linear function of `tau in [0, 1]`,
//! through the given vertices (vertex `k` of `n` at `tau = k / (n - 1)`). Linear in
//! `(d, theta_0, theta_l)` is linear in `(d, theta_A, theta_S)` too (eqn `thetasymeasym`).

use snaprs_elastica::{Ends, EndsError};
use std::fmt;

/// Why a path could not be built.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathError {
    /// Fewer than two vertices.
    TooShort,
    /// A vertex is not a valid end condition.
    Vertex { index: usize, error: EndsError },
}

impl fmt::Display for PathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PathError::TooShort => write!(f, "a path needs at least two vertices"),
            PathError::Vertex { index, error } => write!(f, "vertex {index}: {error}"),
        }
    }
}

impl std::error::Error for PathError {}

/// The end conditions along a path.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    vertices: Vec<Ends>,
}

impl Path {
    /// Through the vertices `(d, theta_0, theta_l)` (units of `l`, radians).
    pub fn new(vertices: &[(f64, f64, f64)]) -> Result<Path, PathError> {
        Path::build(vertices, Ends::new)
    }

    /// Through the vertices `(d, theta_A, theta_S)` (eqn `thetasymeasym`).
    pub fn from_as(vertices: &[(f64, f64, f64)]) -> Result<Path, PathError> {
        Path::build(vertices, Ends::from_as)
    }

    fn build(
        vertices: &[(f64, f64, f64)],
        ends: impl Fn(f64, f64, f64) -> Result<Ends, EndsError>,
    ) -> Result<Path, PathError> {
        if vertices.len() < 2 {
            return Err(PathError::TooShort);
        }
        let vertices = vertices
            .iter()
            .enumerate()
            .map(|(index, &(d, a, b))| {
                ends(d, a, b).map_err(|error| PathError::Vertex { index, error })
            })
            .collect::<Result<_, _>>()?;
        Ok(Path { vertices })
    }

    /// The vertices.
    pub fn vertices(&self) -> &[Ends] {
        &self.vertices
    }

    /// The end conditions at `tau` (clamped to `[0, 1]`).
    pub fn at(&self, tau: f64) -> Ends {
        let n = self.vertices.len() - 1;
        let t = tau.clamp(0.0, 1.0) * n as f64;
        let k = (t.floor() as usize).min(n - 1);
        let f = t - k as f64;
        let (a, b) = (self.vertices[k], self.vertices[k + 1]);
        let lerp = |x: f64, y: f64| {
            if f == 0.0 {
                x
            } else if f == 1.0 {
                y
            } else {
                x + f * (y - x)
            }
        };
        Ends {
            d: lerp(a.d, b.d),
            theta_0: lerp(a.theta_0, b.theta_0),
            theta_l: lerp(a.theta_l, b.theta_l),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertices_are_reached_and_segments_are_linear() {
        let p = Path::from_as(&[(0.5, 0.0, 0.0), (0.5, 0.4, 0.0), (0.3, 0.4, 1.0)]).unwrap();
        let e = p.at(0.5);
        assert_eq!((e.d, e.theta_a(), e.theta_s()), (0.5, 0.4, 0.0));
        let e = p.at(0.75);
        assert!((e.d - 0.4).abs() < 1e-15 && (e.theta_s() - 0.5).abs() < 1e-15);
        assert!((e.theta_a() - 0.4).abs() < 1e-15);
        assert_eq!(p.at(1.0), p.vertices()[2]);
        assert_eq!(p.at(-3.0), p.vertices()[0]);
        assert!(matches!(
            Path::new(&[(0.5, 0.0, 0.0)]),
            Err(PathError::TooShort)
        ));
        assert!(matches!(
            Path::new(&[(0.5, 0.0, 0.0), (1.5, 0.0, 0.0)]),
            Err(PathError::Vertex { index: 1, .. })
        ));
    }
}
