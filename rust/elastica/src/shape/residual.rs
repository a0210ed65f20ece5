//! The residual of the end-condition system (eqn `sistPOSnoflex`) and its Jacobians in
//! `(beta, k)` (analytic) and in `(beta, v = atanh k)` (the Newton variables).

use super::{Family, Shape};

/// Below this modulus [`Shape::jacobian_v`] differences the residual.
pub const SMALL_K: f64 = 1e-3;

impl Shape {
    /// Residual of the end-condition system (eqn `sistPOSnoflex`):
    /// `[A_m(l) - d cos beta, B_m(l) - d sin beta]`, zero at an equilibrium.
    pub fn residual(&self) -> [f64; 2] {
        let (sb, cb) = self.beta.sin_cos();
        let d = self.ends.d;
        // A - d cos beta = (A + 1) - (1 - d) - 2 d cos^2(beta/2)
        //                = (A - 1) + (1 - d) + 2 d sin^2(beta/2):
        // next to d = l both A and d cos beta are ~ -+1 and their difference ~ 1 - d
        let r0 = if cb < 0.0 {
            let c = (0.5 * self.beta).cos();
            self.a_plus - (2.0 * d * c).mul_add(c, 1.0 - d)
        } else {
            let s = (0.5 * self.beta).sin();
            self.a_minus + (2.0 * d * s).mul_add(s, 1.0 - d)
        };
        [r0, self.b_l - d * sb]
    }

    /// Jacobian of [`Shape::residual`] with respect to `(beta, k)`, analytic:
    /// `J[i][0] = d r_i / d beta`, `J[i][1] = d r_i / d k`. From `dF/dphi = 1/D`,
    /// `dE/dphi = D`, `dF/dk = (E - k'^2 F)/(k k'^2) - k sin cos / (k'^2 D)`,
    /// `dE/dk = (E - F)/k` (DLMF 19.4.1-2) and the chain rule through the end amplitudes.
    /// Singular where an end of an inflectional shape has zero curvature (`cos omega = 0`)
    /// and at `k = 1`.
    pub fn jacobian(&self) -> [[f64; 2]; 2] {
        let k = self.k;
        let kc2 = self.modulus.kc2;
        let len = self.span();
        let de = self.el - self.e0;
        // d/dk of F and E at amplitude phi (values f, e known)
        let f_k = |phi: f64, f: f64, e: f64| {
            let (s, c) = phi.sin_cos();
            let dd = (kc2 * s).mul_add(s, c * c).max(0.0).sqrt();
            (e - kc2 * f) / (k * kc2) - k * s * c / (kc2 * dd)
        };
        let e_k = |f: f64, e: f64| (e - f) / k;
        let (sb, cb) = self.beta.sin_cos();
        let d = self.ends.d;
        let (a_b, a_k, b_b, b_k) = match self.family {
            Family::NonInflectional => {
                let (c0, cl) = (self.amp0, self.ampl);
                let dn = |chi: f64| {
                    let (s, c) = chi.sin_cos();
                    (kc2 * s).mul_add(s, c * c).max(0.0).sqrt()
                };
                let (d0, dl) = (dn(c0), dn(cl));
                // chi = (theta - beta)/2: d chi / d beta = -1/2
                let u_b = |dd: f64| -0.5 / dd;
                let e_b = |dd: f64| -0.5 * dd;
                let l_b = u_b(dl) - u_b(d0);
                let l_k = f_k(cl, self.ul, self.el) - f_k(c0, self.u0, self.e0);
                let de_b = e_b(dl) - e_b(d0);
                let de_k = e_k(self.ul, self.el) - e_k(self.u0, self.e0);
                let k2 = k * k;
                let a_b = 2.0 / k2 * (de_b / len - de * l_b / (len * len));
                let a_k = 4.0 / (k2 * k) * (1.0 - de / len)
                    + 2.0 / k2 * (de_k / len - de * l_k / (len * len));
                let dn_b = |chi: f64, dd: f64| k2 * chi.sin() * chi.cos() / (2.0 * dd);
                let dn_k = |chi: f64, dd: f64| -k * chi.sin() * chi.sin() / dd;
                let dd_b = dn_b(cl, dl) - dn_b(c0, d0);
                let dd_k = dn_k(cl, dl) - dn_k(c0, d0);
                let ddn = dl - d0;
                let b_b = 2.0 / k2 * (dd_b / len - ddn * l_b / (len * len));
                let b_k =
                    -4.0 / (k2 * k) * ddn / len + 2.0 / k2 * (dd_k / len - ddn * l_k / (len * len));
                (a_b, a_k, b_b, b_k)
            }
            Family::Inflectional { .. } => {
                let (w0, wl) = (self.amp0, self.ampl);
                let chi0 = 0.5 * (self.ends.theta_0 - self.beta);
                let chil = 0.5 * (self.ends.theta_l - self.beta);
                // d omega / d beta = -cos chi / (2 eta cos omega), d omega / d eta = -tan omega / eta
                let w_b = |chi: f64, w: f64| -chi.cos() / (2.0 * k * w.cos());
                let w_k = |w: f64| -w.tan() / k;
                // D(omega) = cos chi
                let u_b = |chi: f64, w: f64| w_b(chi, w) / chi.cos();
                let u_k = |chi: f64, w: f64, f: f64, e: f64| f_k(w, f, e) + w_k(w) / chi.cos();
                let ee_b = |chi: f64, w: f64| chi.cos() * w_b(chi, w);
                let ee_k = |chi: f64, w: f64, f: f64, e: f64| e_k(f, e) + chi.cos() * w_k(w);
                let l_b = u_b(chil, wl) - u_b(chi0, w0);
                let l_k = u_k(chil, wl, self.ul, self.el) - u_k(chi0, w0, self.u0, self.e0);
                let de_b = ee_b(chil, wl) - ee_b(chi0, w0);
                let de_k = ee_k(chil, wl, self.ul, self.el) - ee_k(chi0, w0, self.u0, self.e0);
                let a_b = 2.0 / len * (de_b - 0.5 * (self.a_l + 1.0) * l_b);
                let a_k = 2.0 / len * (de_k - 0.5 * (self.a_l + 1.0) * l_k);
                let dcos = wl.cos() - w0.cos();
                let dcos_b = -wl.sin() * w_b(chil, wl) + w0.sin() * w_b(chi0, w0);
                let dcos_k = -wl.sin() * w_k(wl) + w0.sin() * w_k(w0);
                let b_b = 2.0 * k * dcos_b / len - self.b_l * l_b / len;
                let b_k = 2.0 * dcos / len + 2.0 * k * dcos_k / len - self.b_l * l_k / len;
                (a_b, a_k, b_b, b_k)
            }
        };
        [[a_b + d * sb, a_k], [b_b - d * cb, b_k]]
    }

    /// Jacobian of [`Shape::residual`] with respect to `(beta, v)`, `k = tanh v`: the
    /// Newton variables. Ordinary moduli: [`Shape::jacobian`] with `dk/dv = k'^2`. Next to
    /// the separatrix `v` enters only through `K = v + ln 2` (`dK/dv = 1`, `E(k) = 1`):
    /// `u_l - u_0` grows by `2 (n_l - n_0)` per unit of `v` and `A_m(l) + 1`, `B_m(l)`
    /// scale with `1/(u_l - u_0)`.
    ///
    /// For `k < SMALL_K` the analytic forms lose `~1e-16 / k^2` to cancellation (`F - E`
    /// and its derivatives are `O(k^2)`), so there both columns are central differences
    /// of the residual, which is accurate at any `k` (relative error `~1e-10`).
    pub fn jacobian_v(&self) -> [[f64; 2]; 2] {
        if self.k < SMALL_K {
            return self.jacobian_v_differences();
        }
        let j = self.jacobian();
        match &self.sep {
            None => {
                let dkdv = self.modulus.kc2;
                [[j[0][0], j[0][1] * dkdv], [j[1][0], j[1][1] * dkdv]]
            }
            Some(sp) => {
                let l_v = 2.0 * (sp.ul.n - sp.u0.n);
                let len = self.len;
                [
                    [j[0][0], -(self.a_l + 1.0) * l_v / len],
                    [j[1][0], -self.b_l * l_v / len],
                ]
            }
        }
    }

    fn jacobian_v_differences(&self) -> [[f64; 2]; 2] {
        let r = |beta: f64, v: f64| {
            Shape::at(self.family, self.ends, beta, v)
                .map(|s| s.residual())
                .unwrap_or([f64::NAN; 2])
        };
        let hb = 1e-6 * (1.0 + self.beta.abs());
        let hv = 1e-5 * self.v;
        let (bp, bm) = (r(self.beta + hb, self.v), r(self.beta - hb, self.v));
        let (vp, vm) = (r(self.beta, self.v + hv), r(self.beta, self.v - hv));
        [
            [(bp[0] - bm[0]) / (2.0 * hb), (vp[0] - vm[0]) / (2.0 * hv)],
            [(bp[1] - bm[1]) / (2.0 * hb), (vp[1] - vm[1]) / (2.0 * hv)],
        ]
    }
}
