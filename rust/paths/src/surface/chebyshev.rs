//! Chebyshev interpolation on `[0, 1]` at the Lobatto (Clenshaw-Curtis) nodes, used along
//! each section of a snap surface (paper Sect. 4.2): the nodes `z_j = (1 + cos(pi j/N))/2`
//! (nested: those of `N` are the even ones of `2N`), the coefficients of the interpolant
//! (a discrete cosine transform), its evaluation (Clenshaw) and the error estimate from the
//! last coefficients.

use std::f64::consts::PI;

/// The `N + 1` Lobatto nodes on `[0, 1]`, from `z = 1` (`j = 0`) down to `z = 0` (`j = N`).
pub fn lobatto(n: usize) -> Vec<f64> {
    (0..=n)
        .map(|j| {
            if 2 * j == n {
                0.5
            } else {
                0.5 * (1.0 + (PI * j as f64 / n as f64).cos())
            }
        })
        .collect()
}

/// The Chebyshev coefficients `c_0 .. c_N` of the interpolant through `values` at
/// [`lobatto`]`(N)` (in the variable `t = 2 z - 1`).
pub fn coefficients(values: &[f64]) -> Vec<f64> {
    let n = values.len() - 1;
    if n == 0 {
        return values.to_vec();
    }
    (0..=n)
        .map(|k| {
            let s: f64 = values
                .iter()
                .enumerate()
                .map(|(j, f)| {
                    let w = if j == 0 || j == n { 0.5 } else { 1.0 };
                    // cos(pi j k / N) with the product reduced mod 2N (exact at the nodes)
                    let r = (j * k) % (2 * n);
                    w * f * (PI * r as f64 / n as f64).cos()
                })
                .sum();
            let c = 2.0 * s / n as f64;
            if k == 0 || k == n {
                0.5 * c
            } else {
                c
            }
        })
        .collect()
}

/// The interpolant with coefficients `c` at `z` in `[0, 1]` (Clenshaw's recurrence).
pub fn evaluate(c: &[f64], z: f64) -> f64 {
    let t = 2.0 * z - 1.0;
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c.iter().skip(1).rev() {
        let b0 = 2.0 * t * b1 - b2 + ck;
        b2 = b1;
        b1 = b0;
    }
    c.first().copied().unwrap_or(0.0) + t * b1 - b2
}

/// The error estimate of the interpolant: twice the sum of the magnitudes of its last two
/// coefficients (the tail of a geometrically converging series is of their order), and
/// never below `floor` (the accuracy of the values themselves).
pub fn tail_error(c: &[f64], floor: f64) -> f64 {
    let n = c.len();
    let tail = if n >= 2 {
        c[n - 1].abs() + c[n - 2].abs()
    } else {
        f64::INFINITY
    };
    (2.0 * tail).max(floor)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_a_smooth_function() {
        let f = |z: f64| (3.0 * z).sin() / (1.5 - z);
        for n in [8usize, 16, 32] {
            let z = lobatto(n);
            let v: Vec<f64> = z.iter().map(|&x| f(x)).collect();
            let c = coefficients(&v);
            // exact at the nodes
            for (zj, vj) in z.iter().zip(&v) {
                assert!((evaluate(&c, *zj) - vj).abs() < 1e-12);
            }
            // the estimate bounds the error between the nodes
            let est = tail_error(&c, 1e-14);
            let err = (0..=1000)
                .map(|i| {
                    let x = i as f64 / 1000.0;
                    (evaluate(&c, x) - f(x)).abs()
                })
                .fold(0.0f64, f64::max);
            assert!(err <= est, "n = {n}: error {err} above the estimate {est}");
        }
    }

    #[test]
    fn nodes_are_nested() {
        let (a, b) = (lobatto(8), lobatto(16));
        for (j, z) in a.iter().enumerate() {
            assert_eq!(*z, b[2 * j]);
        }
    }
}
