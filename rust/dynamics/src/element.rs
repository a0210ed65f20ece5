//! One planar Simo-Reissner (Reissner 1972) beam element: two nodes with `(x, y, theta)`,
//! linear interpolation and one-point (reduced) Gauss integration at the midpoint, so
//! neither shear nor membrane locking occurs. Strains at the midpoint:
//! axial `eps = r' . t(theta_m) - 1`, shear `gam = r' . n(theta_m)`, curvature
//! `kap = (theta_b - theta_a) / h`, with `t = (cos, sin)`, `n = (-sin, cos)`; energy
//! `h/2 (EA eps^2 + GA gam^2 + B kap^2)` (the inextensible elastica of the paper, Sect. 2,
//! is the limit `EA, GA -> inf`). The stiffness-proportional Rayleigh term is the
//! Kelvin-Voigt form `beta K_mat u'`: damping stresses `beta (EA eps', GA gam', B kap')`
//! with `K_mat = h (EA de de^T + GA dg dg^T + B dk dk^T)` the material part of the tangent
//! stiffness (its dissipation is never negative and a rigid rotation is not damped).

use nalgebra::{SMatrix, SVector};

pub type V6 = SVector<f64, 6>;
pub type M6 = SMatrix<f64, 6, 6>;

/// Section stiffnesses in units of `B = 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// axial stiffness `EA` (B/l^2)
    pub ea: f64,
    /// shear stiffness `GA` (B/l^2)
    pub ga: f64,
    /// bending stiffness (1 in core units)
    pub b: f64,
}

/// Strains of one element and their first derivatives with respect to the element's six
/// DOFs `(x_a, y_a, theta_a, x_b, y_b, theta_b)`.
pub struct Strains {
    pub eps: f64,
    pub gam: f64,
    pub kap: f64,
    pub de: V6,
    pub dg: V6,
    pub dk: V6,
    /// `(t_x, t_y, n_x, n_y)` at the midpoint
    tn: [f64; 4],
    h: f64,
}

impl Strains {
    pub fn new(u: &V6, h: f64) -> Strains {
        let gx = (u[3] - u[0]) / h;
        let gy = (u[4] - u[1]) / h;
        let th = 0.5 * (u[2] + u[5]);
        let (s, c) = th.sin_cos();
        let (tx, ty, nx, ny) = (c, s, -s, c);
        let eps = gx * tx + gy * ty - 1.0;
        let gam = gx * nx + gy * ny;
        let kap = (u[5] - u[2]) / h;
        let ih = 1.0 / h;
        let de = V6::from([-tx * ih, -ty * ih, 0.5 * gam, tx * ih, ty * ih, 0.5 * gam]);
        let g1 = -0.5 * (1.0 + eps);
        let dg = V6::from([-nx * ih, -ny * ih, g1, nx * ih, ny * ih, g1]);
        let dk = V6::from([0.0, 0.0, -ih, 0.0, 0.0, ih]);
        Strains {
            eps,
            gam,
            kap,
            de,
            dg,
            dk,
            tn: [tx, ty, nx, ny],
            h,
        }
    }

    /// `(d2 eps, d2 gam)`: the second derivatives of the axial and shear strains.
    pub fn second(&self) -> (M6, M6) {
        let ih = 1.0 / self.h;
        let [tx, ty, nx, ny] = self.tn;
        // the chord derivative directions and the midpoint rotation direction
        let gxv = V6::from([-ih, 0.0, 0.0, ih, 0.0, 0.0]);
        let gyv = V6::from([0.0, -ih, 0.0, 0.0, ih, 0.0]);
        let tv = V6::from([0.0, 0.0, 0.5, 0.0, 0.0, 0.5]);
        let sym = |a: &V6| a * tv.transpose() + tv * a.transpose();
        let (sx, sy, tt) = (sym(&gxv), sym(&gyv), tv * tv.transpose());
        let d2e = sx * nx + sy * ny - tt * (1.0 + self.eps);
        let d2g = -(sx * tx + sy * ty) - tt * self.gam;
        (d2e, d2g)
    }
}

/// Elastic energy of the element (B/l).
pub fn energy(st: &Strains, sec: &Section, h: f64) -> f64 {
    0.5 * h * (sec.ea * st.eps * st.eps + sec.ga * st.gam * st.gam + sec.b * st.kap * st.kap)
}

/// Internal force `dW/du` of the element.
pub fn force(st: &Strains, sec: &Section, h: f64) -> V6 {
    (st.de * (sec.ea * st.eps) + st.dg * (sec.ga * st.gam) + st.dk * (sec.b * st.kap)) * h
}

/// Material part of the tangent, `h (EA de de^T + GA dg dg^T + B dk dk^T)`.
pub fn material(st: &Strains, sec: &Section, h: f64) -> M6 {
    (st.de * st.de.transpose() * sec.ea
        + st.dg * st.dg.transpose() * sec.ga
        + st.dk * st.dk.transpose() * sec.b)
        * h
}

/// Geometric part of the tangent weighted by the stresses `(n_eps, n_gam)`:
/// `h (n_eps d2 eps + n_gam d2 gam)`.
pub fn geometric(st: &Strains, n_eps: f64, n_gam: f64, h: f64) -> M6 {
    let (d2e, d2g) = st.second();
    (d2e * n_eps + d2g * n_gam) * h
}

/// The strain rates `(eps', gam', kap')` at the element velocities `ud`.
pub fn rates(st: &Strains, ud: &V6) -> (f64, f64, f64) {
    (st.de.dot(ud), st.dg.dot(ud), st.dk.dot(ud))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sec() -> Section {
        Section {
            ea: 50.0,
            ga: 30.0,
            b: 1.0,
        }
    }

    /// The force is the gradient of the energy and the tangent the gradient of the force
    /// (central differences).
    #[test]
    fn derivatives_match_differences() {
        let u = V6::from([0.1, -0.2, 0.3, 0.15, -0.17, 0.9]);
        let h = 0.07;
        let s = sec();
        let st = Strains::new(&u, h);
        let f = force(&st, &s, h);
        let k = material(&st, &s, h) + geometric(&st, s.ea * st.eps, s.ga * st.gam, h);
        let e = 1e-6;
        for i in 0..6 {
            let mut up = u;
            let mut um = u;
            up[i] += e;
            um[i] -= e;
            let (sp, sm) = (Strains::new(&up, h), Strains::new(&um, h));
            let fd = (energy(&sp, &s, h) - energy(&sm, &s, h)) / (2.0 * e);
            assert!(
                (fd - f[i]).abs() < 1e-7 * (1.0 + f[i].abs()),
                "{i}: {fd} vs {}",
                f[i]
            );
            let kd = (force(&sp, &s, h) - force(&sm, &s, h)) / (2.0 * e);
            for j in 0..6 {
                assert!((kd[j] - k[(j, i)]).abs() < 1e-5 * (1.0 + k[(j, i)].abs()));
            }
        }
    }

    /// A rigid motion strains nothing: no energy, no force.
    #[test]
    fn rigid_motion_is_free() {
        let h = 0.1;
        let a: f64 = 0.7;
        let u = V6::from([0.3, 0.4, a, 0.3 + h * a.cos(), 0.4 + h * a.sin(), a]);
        let st = Strains::new(&u, h);
        assert!(energy(&st, &sec(), h) < 1e-28);
        assert!(force(&st, &sec(), h).norm() < 1e-12);
    }
}
