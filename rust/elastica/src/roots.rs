//! One-dimensional roots: Brent's method on a bracket (Brent 1973, *Algorithms for
//! Minimization without Derivatives*, ch. 4), refining a sign change to rounding. Used by
//! the grey lines of the maps (`snaprs_maps::grey_lines`) on each crossed grid edge of
//! `|(A, B)| - d` (eqn `sistPOSnoflex`).

/// Brent's root finder on `[a, b]` with `fa = g(a)`, `fb = g(b)`, `fa fb <= 0`: the root
/// to `2 eps |x| + 1e-300` (a few ulps), at most 200 steps (inverse quadratic
/// interpolation, secant, or bisection, whichever Brent's rule accepts). An end where `g`
/// is zero is returned as it is; `NaN` if `g` is not finite at an iterate (the caller
/// treats that as no root).
pub fn brent(g: impl Fn(f64) -> f64, mut a: f64, mut b: f64, mut fa: f64, mut fb: f64) -> f64 {
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let (mut c, mut fc) = (a, fa);
    let mut e = b - a;
    let mut dd = e;
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            e = b - a;
            dd = e;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 1e-300;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol || fb == 0.0 {
            return b;
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            if 2.0 * p < (3.0 * xm * q - (tol * q).abs()).min((e * q).abs()) {
                e = dd;
                dd = p / q;
            } else {
                dd = xm;
                e = dd;
            }
        } else {
            dd = xm;
            e = dd;
        }
        a = b;
        fa = fb;
        b += if dd.abs() > tol { dd } else { tol.copysign(xm) };
        fb = g(b);
        if !fb.is_finite() {
            return f64::NAN;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_a_simple_root() {
        let g = |x: f64| x * x - 2.0;
        let r = brent(g, 0.0, 2.0, g(0.0), g(2.0));
        assert!((r - 2f64.sqrt()).abs() < 1e-15);
    }
}
