//! The evaluation of a snap surface between its sections (paper Sect. 4.2): each section
//! is a Chebyshev interpolant of `g(z)` ([`super::param`]); between sections, at fixed
//! `z`, Lagrange interpolation in `d` on the (up to) [`STENCIL`] nearest sections of the
//! same run (a run: consecutive sections that exist), and the same for the red spot's
//! `X(d)`, both scaled by the red spot's size ([`scale`]).
//! The error estimate is the sections' own (along `z`) plus the interval's in `d`, which
//! the caller measured on held-back sections (the refinement in `d`).

use super::chebyshev::evaluate;
use super::param::{value_error, value_of, z_of};
use crate::curves::CurveType;

/// Sections in the Lagrange interpolation in `d` (quintic): the sections are refined
/// where the surface bends (`d = 0.1 - 0.2`, where the cusp's `theta_S` saturates, and
/// next to `d = 1`), and a higher order needs fewer of them for the same error.
pub const STENCIL: usize = 6;

/// The scale of the red spot in `d`: type 1 shrinks to the origin as `d -> 1` with
/// `theta_A^{sb1,bif} ~ 2 sqrt(1 - d)` (the null-moment state, `2E/K - 1 = d`, `eta^2 ~
/// 1 - d`), and its section self-similarly (`|theta_S| / X` stays finite): `X / sqrt(1 - d)`
/// and `g / X^(2/3)` are interpolated in `d`, smooth up to `d = 1`. Type 2 tends to
/// `|theta_S| = 2 pi - |theta_A|` (finite): not scaled.
fn scale(kind: CurveType, d: f64) -> f64 {
    match kind {
        CurveType::One => (1.0 - d).sqrt(),
        CurveType::Two => 1.0,
    }
}

/// The scale of `g` on a section with red spot at `x_max`.
fn g_scale(kind: CurveType, x_max: f64) -> f64 {
    match kind {
        CurveType::One => x_max.powf(2.0 / 3.0),
        CurveType::Two => 1.0,
    }
}

/// A surface ready to evaluate.
#[derive(Debug, Clone, PartialEq)]
pub struct Interpolant {
    kind: CurveType,
    d: Vec<f64>,
    /// `X` per section (NaN: the section is missing)
    x_max: Vec<f64>,
    coefficients: Vec<Vec<f64>>,
    g_error: Vec<f64>,
    /// error in `d` per interval `[d_k, d_k+1]` (value units)
    d_error: Vec<f64>,
}

/// Why an [`Interpolant`] cannot be built.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InterpolantError {
    /// the arrays differ in length (`d_error` one shorter)
    Lengths,
    /// `d` not strictly increasing
    Order,
}

impl Interpolant {
    /// From the sections' `d` (increasing), `X` (NaN where missing), coefficients, errors
    /// in `g`, and the errors in `d` of the intervals between them.
    pub fn new(
        kind: CurveType,
        d: Vec<f64>,
        x_max: Vec<f64>,
        coefficients: Vec<Vec<f64>>,
        g_error: Vec<f64>,
        d_error: Vec<f64>,
    ) -> Result<Interpolant, InterpolantError> {
        let n = d.len();
        if x_max.len() != n
            || coefficients.len() != n
            || g_error.len() != n
            || d_error.len() + 1 != n.max(1)
        {
            return Err(InterpolantError::Lengths);
        }
        if d.windows(2)
            .any(|w| w[0].partial_cmp(&w[1]) != Some(std::cmp::Ordering::Less))
        {
            return Err(InterpolantError::Order);
        }
        Ok(Interpolant {
            kind,
            d,
            x_max,
            coefficients,
            g_error,
            d_error,
        })
    }

    /// The stencil (indices) and the Lagrange weights at `d`, or `None` outside the
    /// sections or where a section next to `d` is missing.
    fn stencil(&self, d: f64) -> Option<(Vec<usize>, Vec<f64>, usize)> {
        let n = self.d.len();
        if n == 0 || !(d >= self.d[0] && d <= self.d[n - 1]) {
            return None;
        }
        let ok = |i: usize| self.x_max[i].is_finite();
        if n == 1 {
            return ok(0).then(|| (vec![0], vec![1.0], 0));
        }
        let k = self.d.partition_point(|&x| x <= d).clamp(1, n - 1) - 1;
        if !(ok(k) && ok(k + 1)) {
            return None;
        }
        // the run of existing sections round k, k + 1; the stencil centred on the
        // interval (k - 1 .. k + 2) moved inside the run
        let (mut rs, mut re) = (k, k + 1);
        while rs > 0 && ok(rs - 1) {
            rs -= 1;
        }
        while re + 1 < n && ok(re + 1) {
            re += 1;
        }
        let m = (re - rs + 1).min(STENCIL);
        let lo = (k.saturating_sub(STENCIL / 2 - 1)).clamp(rs, re + 1 - m);
        let hi = lo + m - 1;
        let idx: Vec<usize> = (lo..=hi).collect();
        let w = idx
            .iter()
            .map(|&i| {
                idx.iter()
                    .filter(|&&j| j != i)
                    .map(|&j| (d - self.d[j]) / (self.d[i] - self.d[j]))
                    .product::<f64>()
            })
            .collect();
        Some((idx, w, k))
    }

    /// `X(d)`: the argument at the red spot (NaN outside).
    pub fn x_max(&self, d: f64) -> f64 {
        self.stencil(d)
            .map_or(f64::NAN, |(idx, w, _)| self.x_max_at(d, &idx, &w))
    }

    fn x_max_at(&self, d: f64, idx: &[usize], w: &[f64]) -> f64 {
        let k = self.kind;
        scale(k, d)
            * idx
                .iter()
                .zip(w)
                .map(|(&i, wi)| wi * self.x_max[i] / scale(k, self.d[i]))
                .sum::<f64>()
    }

    /// The surface's value at `(d, x)` and its error estimate (both NaN outside: `x`
    /// beyond `X(d)` or below 0, `d` outside the sections or next to a missing one).
    pub fn value(&self, d: f64, x: f64) -> (f64, f64) {
        let Some((idx, w, k)) = self.stencil(d) else {
            return (f64::NAN, f64::NAN);
        };
        let kd = self.kind;
        let xm = self.x_max_at(d, &idx, &w);
        if !(x >= 0.0 && x <= xm) {
            return (f64::NAN, f64::NAN);
        }
        let z = z_of(kd, x, xm);
        let sc = g_scale(kd, xm);
        let g: f64 = sc
            * idx
                .iter()
                .zip(&w)
                .map(|(&i, wi)| {
                    wi * evaluate(&self.coefficients[i], z) / g_scale(kd, self.x_max[i])
                })
                .sum::<f64>();
        let ge = sc
            * idx
                .iter()
                .map(|&i| self.g_error[i] / g_scale(kd, self.x_max[i]))
                .fold(0.0f64, f64::max);
        let de = if self.d.len() > 1 {
            self.d_error[k]
        } else {
            0.0
        };
        (value_of(self.kind, g), value_error(g, ge) + de)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::chebyshev::{coefficients, lobatto};

    #[test]
    fn reproduces_a_smooth_surface() {
        // g(d, z) = (1 + d)(1 - z^2), X(d) = 1 + d^2 (type 2: not scaled, polynomial in d)
        let ds: Vec<f64> = (0..9).map(|i| 0.1 + 0.1 * i as f64).collect();
        let zs = lobatto(8);
        let coef: Vec<Vec<f64>> = ds
            .iter()
            .map(|d| {
                coefficients(
                    &zs.iter()
                        .map(|z| (1.0 + d) * (1.0 - z * z))
                        .collect::<Vec<_>>(),
                )
            })
            .collect();
        let it = Interpolant::new(
            CurveType::Two,
            ds.clone(),
            ds.iter().map(|d| 1.0 + d * d).collect(),
            coef,
            vec![1e-12; 9],
            vec![0.0; 8],
        )
        .unwrap();
        let (d, x): (f64, f64) = (0.43, 0.5);
        let xm = 1.0 + d * d;
        // (type 2: z = (x / X)^(1/3), param.rs)
        let z = (x / xm).cbrt();
        let exact = std::f64::consts::PI + ((1.0 + d) * (1.0 - z * z)).powf(1.5);
        let (v, _) = it.value(d, x);
        assert!((v - exact).abs() < 1e-12, "{v} {exact}");
        assert!(it.value(d, xm + 1e-9).0.is_nan());
        assert!(it.value(0.05, 0.1).0.is_nan());
    }
}
