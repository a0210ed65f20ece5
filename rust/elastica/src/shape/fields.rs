//! The fields along the strip: the Jacobi functions at `u(s)`, the rotation `theta(s)`
//! (eqn `rotasol`), `(sin, cos)` of `theta - beta`, the curvature, and the position
//! `(x(s), y(s))` in the chord frame (eqns `X1X2`, `ABAB`).

use super::build::d_integral;
use super::{Family, Shape, ShapeError};
use snaprs_elliptic::batch::ellipj_with_x4;
use snaprs_elliptic::{ellipj_with, epsilon_with, Jacobi};

impl Shape {
    /// The Jacobi functions at `u(s) = u_0 + s (u_l - u_0)` and, if `with_eps`,
    /// `eps(u(s)) - eps(u_0)`.
    fn point(&self, s: f64, with_eps: bool) -> (Jacobi, f64) {
        match &self.sep {
            None => {
                let u = self.u0 + s * self.span();
                let md = &self.modulus;
                let j = ellipj_with(u, md, &self.series, || md.complete_k_dd());
                let eps = if with_eps {
                    let e = |u: f64| {
                        epsilon_with(u, md, &self.series, || {
                            (md.complete_k_dd(), md.complete_ke().1)
                        })
                    };
                    e(u) - e(self.u0)
                } else {
                    0.0
                };
                (j, eps)
            }
            Some(sp) => {
                // from the nearer end, so the boundary layer there keeps its digits
                let ph = if s <= 0.5 {
                    sp.u0.shifted(s * self.len, sp.big_k)
                } else {
                    sp.ul.shifted(-(1.0 - s) * self.len, sp.big_k)
                };
                let (sn, cn, dn, am) = ph.jacobi();
                let eps = if with_eps {
                    2.0f64.mul_add(ph.n - sp.u0.n, ph.w.tanh() - sp.u0.w.tanh())
                } else {
                    0.0
                };
                (Jacobi { sn, cn, dn, am }, eps)
            }
        }
    }

    /// Rotation `theta(s)` (eqn `rotasol`), `s` in units of `l`.
    pub fn theta(&self, s: f64) -> Result<f64, ShapeError> {
        let (j, _) = self.point(s, false);
        Ok(match self.family {
            Family::NonInflectional => self.beta + 2.0 * j.am,
            // psi/2 = asin(eta sn), written as atan2(eta sn, dn) with dn = cos(psi/2): next
            // to the separatrix (eta rounds to 1, k' exact) asin would amplify the rounding
            // of eta where cn is small
            Family::Inflectional { .. } => self.beta + 2.0 * (self.k * j.sn).atan2(j.dn),
        })
    }

    /// `(sin, cos)` of `psi(s) = theta(s) - beta` from the Jacobi functions alone, without
    /// forming `theta`: inflectional `psi/2 = asin(eta sn)` with `cos(psi/2) = dn`, so
    /// `sin psi = 2 eta sn dn`, `cos psi = 1 - 2 eta^2 sn^2`; non-inflectional
    /// `psi = 2 am`, so `sin psi = 2 sn cn`, `cos psi = cn^2 - sn^2`.
    pub fn psi_sin_cos(&self, s: f64) -> (f64, f64) {
        if self.len == 0.0 {
            return (0.0, 1.0);
        }
        let (j, _) = self.point(s, false);
        self.psi_of(&j)
    }

    /// [`Shape::psi_sin_cos`] at every `s` of `ss`, bitwise the same values: away from the
    /// separatrix `K(k)` is computed once for all points and the Jacobi functions four
    /// points at a time ([`snaprs_elliptic::batch::ellipj_with_x4`]), as a sampled profile
    /// of the stability scan wants them.
    pub fn psi_sin_cos_many(&self, ss: &[f64]) -> Vec<(f64, f64)> {
        if self.len == 0.0 || self.sep.is_some() {
            return ss.iter().map(|&s| self.psi_sin_cos(s)).collect();
        }
        let md = &self.modulus;
        let kdd = if md.m != 0.0 && md.kc2 != 0.0 {
            md.complete_k_dd()
        } else {
            (f64::INFINITY, 0.0)
        };
        let span = self.span();
        let mut out = Vec::with_capacity(ss.len());
        for chunk in ss.chunks(4) {
            let mut u = [self.u0; 4];
            for (ul, &s) in u.iter_mut().zip(chunk) {
                *ul = self.u0 + s * span;
            }
            let js = ellipj_with_x4(u, md, &self.series, kdd);
            out.extend(js.iter().take(chunk.len()).map(|j| self.psi_of(j)));
        }
        out
    }

    fn psi_of(&self, j: &Jacobi) -> (f64, f64) {
        match self.family {
            Family::NonInflectional => (2.0 * j.sn * j.cn, (j.cn - j.sn) * (j.cn + j.sn)),
            Family::Inflectional { .. } => {
                let ks = self.k * j.sn;
                (2.0 * ks * j.dn, (-2.0 * ks).mul_add(ks, 1.0))
            }
        }
    }

    /// Curvature `theta'(s)` (units of `1/l`).
    pub fn curvature(&self, s: f64) -> Result<f64, ShapeError> {
        let (j, _) = self.point(s, false);
        let len = self.span();
        Ok(match self.family {
            Family::NonInflectional => 2.0 * len * j.dn,
            Family::Inflectional { .. } => 2.0 * self.k * len * j.cn,
        })
    }

    /// Position `(x(s), y(s))` in the chord frame (eqns `X1X2`, `ABAB`), units of `l`.
    ///
    /// For the non-inflectional family the paper's form `2/xi^2 (eps - eps_0)/len - ...`
    /// cancels to `1e-16/xi^2`; it is evaluated as
    /// `a = s - 2 (D(phi) - D(chi_0)) / len`, `b = 2 (sin^2 chi_0 - sin^2 phi) / ((dn + dn_0) len)`
    /// with `phi = am(u(s))`, `D = (F - E)/xi^2` (the same algebra as `A_m(l)`, `B_m(l)`).
    pub fn xy(&self, s: f64) -> Result<(f64, f64), ShapeError> {
        let len = self.span();
        if len == 0.0 {
            // the straight strip (Shape::straight): along theta_0
            let (st, ct) = self.ends.theta_0.sin_cos();
            return Ok((s * ct, s * st));
        }
        let k = self.k;
        let (a, b) = match self.family {
            Family::NonInflectional if self.sep.is_none() => {
                let (j, _) = self.point(s, false);
                let (j0, _) = self.point(0.0, false);
                let (phi, chi0) = (j.am, self.amp0);
                let dd = d_integral(phi, &self.modulus) - d_integral(chi0, &self.modulus);
                (
                    s - 2.0 * dd / len,
                    2.0 * (chi0 - phi).sin() * (chi0 + phi).sin() / ((j.dn + j0.dn) * len),
                )
            }
            Family::NonInflectional => {
                let (j, eps) = self.point(s, true);
                let (j0, _) = self.point(0.0, false);
                let k2 = k * k;
                (
                    2.0 / k2 * eps / len - (2.0 - k2) / k2 * s,
                    2.0 / k2 * (j.dn - j0.dn) / len,
                )
            }
            Family::Inflectional { .. } => {
                let (j, eps) = self.point(s, true);
                let (j0, _) = self.point(0.0, false);
                (2.0 * eps / len - s, 2.0 * k * (j.cn - j0.cn) / len)
            }
        };
        let (sb, cb) = self.beta.sin_cos();
        Ok((cb * a + sb * b, sb * a - cb * b))
    }
}

#[cfg(test)]
mod tests {
    use crate::shape::{Family, Shape};
    use crate::Ends;

    /// The profile's batch of `(sin, cos)(psi)` is the one-point value bitwise.
    #[test]
    fn psi_sin_cos_many_equals_one_by_one_bitwise() {
        let ends = Ends::new(0.6, -0.4, 0.9).unwrap();
        let ss: Vec<f64> = (0..=257).map(|i| i as f64 / 257.0).collect();
        for family in [Family::NonInflectional, Family::Inflectional { m: 2, p: 1 }] {
            for v in [1e-6, 0.4, 2.0, 15.0, 400.0] {
                for beta in [-2.5, -0.2, 0.3, 1.1] {
                    let Ok(sh) = Shape::at(family, ends, beta, v) else {
                        continue;
                    };
                    let many = sh.psi_sin_cos_many(&ss);
                    for (&s, m) in ss.iter().zip(&many) {
                        let one = sh.psi_sin_cos(s);
                        assert_eq!(
                            (m.0.to_bits(), m.1.to_bits()),
                            (one.0.to_bits(), one.1.to_bits()),
                            "{family:?} v={v} beta={beta} s={s}"
                        );
                    }
                }
            }
        }
    }
}
