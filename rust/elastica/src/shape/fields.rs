//! The fields along the strip: the Jacobi functions at `u(s)`, the rotation `theta(s)`
//! (eqn `rotasol`), `(sin, cos)` of `theta - beta`, the curvature, and the position
//! `(x(s), y(s))` in the chord frame (eqns `X1X2`, `ABAB`).

use super::build::d_integral;
use super::{Family, Shape, ShapeError};
use snaprs_elliptic::batch::ellipj_with_x4;
use snaprs_elliptic::{ellipj_with, epsilon_with, Jacobi};

/// Nodes between two exactly evaluated ones in [`Shape::psi_sin_cos_uniform`].
pub const UNIFORM_ANCHOR: usize = 8;

/// Largest offset in `u` from an anchor in [`Shape::psi_sin_cos_uniform`].
pub const OFFSET_MAX: f64 = 0.3;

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

    /// `K(k)` as a double-double for a batch of Jacobi functions of this shape's modulus
    /// ([`snaprs_elliptic::batch::ellipj_with_x4`]); unused, so not computed, where `k = 0`
    /// or `k = 1`.
    fn batch_k_dd(&self) -> (f64, f64) {
        let md = &self.modulus;
        if md.m != 0.0 && md.kc2 != 0.0 {
            md.complete_k_dd()
        } else {
            (f64::INFINITY, 0.0)
        }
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
        let kdd = self.batch_k_dd();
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

    /// [`Shape::psi_sin_cos`] at the `n + 1` uniform nodes `s_i = i h`, `h = 1/n` (`s_n =
    /// 1`), the grid of the stability scan, to a few ulp (absolute) of the one-point values:
    /// the Jacobi functions at every [`UNIFORM_ANCHOR`]-th node (fewer where the offsets
    /// would exceed [`OFFSET_MAX`] in `u`) as [`Shape::psi_sin_cos_many`] computes them, and
    /// at the nodes in between by the addition theorem from the anchor before them and the
    /// offset `m h (u_l - u_0)` (DLMF 22.8.1-3: `sn(u + v) = (sn u cn v dn v + sn v cn u
    /// dn u) / (1 - k^2 sn^2 u sn^2 v)`, `cn`, `dn` alike), each offset computed once.
    /// Every node is one addition away from an exact anchor (no accumulation); on the
    /// scan's default grid (24 steps per unit of `gamma l`) an eighth of the Jacobi
    /// evaluations. Next to the separatrix, as [`Shape::psi_sin_cos_many`].
    pub fn psi_sin_cos_uniform(&self, n: usize) -> Vec<(f64, f64)> {
        let h = 1.0 / n.max(1) as f64;
        let nodes = |i: usize| if i >= n { 1.0 } else { i as f64 * h };
        if self.len == 0.0 || self.sep.is_some() || n < 2 * UNIFORM_ANCHOR {
            let ss: Vec<f64> = (0..=n).map(nodes).collect();
            return self.psi_sin_cos_many(&ss);
        }
        let md = &self.modulus;
        let kdd = self.batch_k_dd();
        let span = self.span();
        // anchors every `every` nodes, so that the offsets stay below OFFSET_MAX (beyond,
        // next to k = 1, the denominator 1 - k^2 sn^2 u sn^2 v cancels)
        let every = ((OFFSET_MAX / (h * span.abs())).floor() as usize + 1).clamp(1, UNIFORM_ANCHOR);
        if every == 1 {
            let ss: Vec<f64> = (0..=n).map(nodes).collect();
            return self.psi_sin_cos_many(&ss);
        }
        // the anchors (every `every`-th node and the last one), four at a time
        let anchors: Vec<usize> = (0..=n).step_by(every).chain([n]).collect();
        let mut at: Vec<Jacobi> = Vec::with_capacity(anchors.len());
        for chunk in anchors.chunks(4) {
            let mut u = [self.u0; 4];
            for (ul, &i) in u.iter_mut().zip(chunk) {
                *ul = self.u0 + nodes(i) * span;
            }
            let js = ellipj_with_x4(u, md, &self.series, kdd);
            at.extend(js.iter().take(chunk.len()).copied());
        }
        // the offsets m h (u_l - u_0), m = 1..UNIFORM_ANCHOR-1
        let mut off = [[0.0; 3]; UNIFORM_ANCHOR];
        for (m, o) in off.iter_mut().enumerate().take(every).skip(1) {
            let j = ellipj_with(m as f64 * h * span, md, &self.series, || kdd);
            *o = [j.sn, j.cn, j.dn];
        }
        let m2 = md.m;
        let mut out = Vec::with_capacity(n + 1);
        for i in 0..=n {
            let (a, m) = (i / every, i % every);
            if m == 0 || i == n {
                let j = if i == n { at[anchors.len() - 1] } else { at[a] };
                out.push(self.psi_of(&j));
                continue;
            }
            let j1 = &at[a];
            let [s2, c2, d2] = off[m];
            let (s1, c1, d1) = (j1.sn, j1.cn, j1.dn);
            let den = 1.0 / (-m2 * (s1 * s2)).mul_add(s1 * s2, 1.0);
            let sn = s1.mul_add(c2 * d2, s2 * (c1 * d1)) * den;
            let cn = c1.mul_add(c2, -(s1 * d1) * (s2 * d2)) * den;
            let dn = d1.mul_add(d2, -m2 * (s1 * c1) * (s2 * c2)) * den;
            out.push(self.psi_of(&Jacobi {
                sn,
                cn,
                dn,
                am: 0.0,
            }));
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

    /// The uniform grid's `(sin, cos)(psi)` by the addition theorem is the one-point value
    /// to a few ulp and the rounding of `u(s)` itself.
    #[test]
    fn psi_sin_cos_uniform_is_the_one_point_values() {
        let ends = Ends::new(0.6, -0.4, 0.9).unwrap();
        let mut worst = 0.0f64;
        for family in [Family::NonInflectional, Family::Inflectional { m: 2, p: 1 }] {
            for v in [1e-6, 0.4, 2.0, 6.0, 15.0, 400.0] {
                for beta in [-2.5, -0.2, 0.3, 1.1] {
                    let Ok(sh) = Shape::at(family, ends, beta, v) else {
                        continue;
                    };
                    for n in [10, 128, 1000] {
                        let uni = sh.psi_sin_cos_uniform(n);
                        assert_eq!(uni.len(), n + 1);
                        for (i, u) in uni.iter().enumerate() {
                            let s = if i == n {
                                1.0
                            } else {
                                i as f64 * (1.0 / n as f64)
                            };
                            let one = sh.psi_sin_cos(s);
                            let err = (u.0 - one.0).abs().max((u.1 - one.1).abs());
                            // psi changes by at most 2 du: the rounding of u(s)
                            let u_s = (sh.u0 + s * sh.span()).abs();
                            let tol = 4.0 * f64::EPSILON * (1.0 + u_s);
                            worst = worst.max(err / tol);
                            assert!(
                                err <= tol,
                                "{family:?} v={v} beta={beta} n={n} s={s} u={u_s}: {u:?} {one:?}"
                            );
                        }
                    }
                }
            }
        }
        assert!(worst > 0.0);
    }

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
