//! One elastica through the controlled ends, given its family and parameters: the
//! quantities of the end-condition system (paper eqns `gammasol`-`sistPOSnoflex`), the
//! load, energy, reactions, end moments, and the fields along the strip.
//!
//! Units: `l = 1`, `B = 1` (lengths in `l`, forces in `B/l^2`, moments and energy in `B/l`).
//!
//! Families (see DESIGN.md, pitfall 1):
//! - [`Family::NonInflectional`]: `theta(s) = beta + 2 am(u(s), xi)`, `0 < xi <= 1`,
//!   monotone rotation, no inflection (the paper's `m = 0` with `xi <= 1`);
//! - [`Family::Inflectional`] `{ m, p }`: `theta(s) = beta + 2 arcsin(eta sn(u(s), eta))`,
//!   `0 < eta < 1`, with `m` interior inflection points and `p` the sign of the curvature at
//!   `s = 0` (`p = 0`: positive). It also holds the paper's `m = 0, xi > 1` case
//!   (`eta = 1/xi`, footnote to eqn `rotasol`); for `m = 0` the sign of the curvature
//!   follows from the solution and `p` is ignored.
//!
//! In both, `u(s) = u0 + s (ul - u0)` with `u0`, `ul` the incomplete integrals of the first
//! kind at the end amplitudes.

use crate::ends::Ends;
use crate::separatrix::{self, Phase, V_SEPARATRIX};
use snaprs_elliptic::{
    e_with, ellipj_with, epsilon_with, f_with, reduce_pi, rf_rd, EllipticError, Jacobi, Modulus,
    Series,
};
use std::f64::consts::PI;
use std::fmt;

/// Which mother curve, and for the inflectional one the number of inflections `m` and
/// the curvature sign `p` at `s = 0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Family {
    NonInflectional,
    Inflectional { m: u32, p: u8 },
}

/// Why a parameter pair does not define an elastica through the given ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShapeError {
    /// The modulus (`xi` or `eta`) is outside `(0, 1]` / `(0, 1)`.
    Modulus { value: f64 },
    /// For the inflectional family, `eta < |sin((theta_end - beta)/2)|` or `beta` outside
    /// `[max(theta_0, theta_l) - pi, min(theta_0, theta_l) + pi]`: the ends cannot lie on it.
    Window { beta: f64, eta: f64 },
    /// `u_l = u_0`: no arc between the ends (the straight strip, `d = 1`, `theta_0 = theta_l`).
    Degenerate,
    /// An elliptic function failed (should not happen inside the window).
    Elliptic(EllipticError),
}

impl fmt::Display for ShapeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ShapeError::Modulus { value } => write!(f, "modulus {value} outside (0, 1]"),
            ShapeError::Window { beta, eta } => write!(
                f,
                "(beta={beta}, eta={eta}) outside the window where the ends lie on the curve"
            ),
            ShapeError::Degenerate => write!(f, "degenerate arc (u_l = u_0)"),
            ShapeError::Elliptic(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ShapeError {}

impl From<EllipticError> for ShapeError {
    fn from(e: EllipticError) -> Self {
        ShapeError::Elliptic(e)
    }
}

/// One candidate elastica: family, resultant inclination `beta`, modulus `k` (`xi` or
/// `eta`), and the end conditions it is evaluated against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    pub family: Family,
    pub ends: Ends,
    pub beta: f64,
    /// `xi` (non-inflectional) or `eta` (inflectional)
    pub k: f64,
    /// the modulus with its complement `k'` carried exactly (see [`Shape::with_modulus`])
    pub modulus: Modulus,
    /// `v = atanh k` (`k = tanh v`, `k' = 1/cosh v`): the Newton variable, finite for any
    /// shape, also where `k'` underflows (see [`crate::separatrix`])
    pub v: f64,
    series: Series,
    /// next to the separatrix (`v >= V_SEPARATRIX`): `K` and the end phases
    sep: Option<Sep>,
    /// `u_l - u_0`
    len: f64,
    /// end amplitudes: `chi_0, chi_l` (non-inflectional) or `omega_0, omega_l`
    pub amp0: f64,
    pub ampl: f64,
    /// `u_0 = F(amp0, k)`, `u_l = F(ampl, k)`
    pub u0: f64,
    pub ul: f64,
    /// `E(amp0, k)`, `E(ampl, k)`
    pub e0: f64,
    pub el: f64,
    /// `A_m(l)`, `B_m(l)` of eqn `sistPOSnoflex`
    pub a_l: f64,
    pub b_l: f64,
    /// `A_m(l) + 1` and `A_m(l) - 1`, each accurate where it is small
    a_plus: f64,
    a_minus: f64,
    /// one representative of a continuum of equilibria with the same energy (`d = 0`,
    /// `theta_S = 0`: the figure-eight can be clamped at any of its points)
    pub continuum: bool,
}

/// The separatrix regime of a shape: `K = v + ln 2` and `u_0`, `u_l` as phases.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Sep {
    big_k: f64,
    u0: Phase,
    ul: Phase,
}

/// Below this modulus [`Shape::jacobian_v`] differences the residual.
pub const SMALL_K: f64 = 1e-3;

/// `D(phi, k) = (F - E)/k^2 = int_0^phi sin^2 / Delta` (DLMF 19.2.6) without the
/// cancellation of `F - E` at small `k`: `(s^3/3) R_D(c^2, Delta^2, 1) + 2 n D(K)` for
/// `phi = n pi + r` (DLMF 19.25.2).
fn d_integral(phi: f64, md: &Modulus) -> f64 {
    let red = reduce_pi(phi);
    let (s, c2) = (red.s, red.c * red.c);
    let part = if s == 0.0 {
        0.0
    } else {
        s * s * s / 3.0 * rf_rd(c2, (md.kc2 * s).mul_add(s, c2), 1.0).1
    };
    if red.n == 0.0 {
        red.sign * part
    } else {
        let full = rf_rd(0.0, md.kc2, 1.0).1 / 3.0;
        (2.0 * red.n).mul_add(full, red.sign * part)
    }
}

/// `atanh k` from a modulus whose complement is exact: `ln((1 + k)/k')`.
fn v_of(md: &Modulus) -> f64 {
    if md.kc2 > 0.25 {
        md.k.atanh()
    } else {
        ((1.0 + md.k) / md.kc()).ln()
    }
}

impl Shape {
    /// The elastica of `family` with resultant inclination `beta` and modulus
    /// `k = tanh v`, `k' = 1/cosh v` (both exact to rounding for any `v > 0`): the form
    /// every solver uses. From `v = V_SEPARATRIX` on (`k' < 1e-130`, the high-tension
    /// shapes of `d -> l`) the elliptic functions take their separatrix forms, exact in
    /// double there ([`crate::separatrix`]).
    pub fn at(family: Family, ends: Ends, beta: f64, v: f64) -> Result<Shape, ShapeError> {
        if !(v > 0.0 && v.is_finite()) {
            return Err(ShapeError::Modulus { value: v.tanh() });
        }
        if v < V_SEPARATRIX {
            let md = Modulus::from_parts(v.tanh(), 1.0 / v.cosh())?;
            return Shape::build(family, ends, beta, md, v, None);
        }
        let md = Modulus::from_parts(1.0, 1.0 / v.cosh())?;
        Shape::build(family, ends, beta, md, v, Some(separatrix::complete_k(v)))
    }

    /// Evaluates the elastica of `family` with parameters `(beta, k)` through `ends`.
    pub fn new(family: Family, ends: Ends, beta: f64, k: f64) -> Result<Shape, ShapeError> {
        let md = Modulus::new(k).map_err(|_| ShapeError::Modulus { value: k })?;
        Shape::with_modulus(family, ends, beta, md)
    }

    /// [`Shape::new`] with the modulus given as a [`Modulus`], whose complement `k'` may be
    /// known exactly (`Modulus::from_parts`): shapes next to the separatrix (tight curls
    /// under high tension) have `1 - k` far below the resolution of `k` itself.
    pub fn with_modulus(
        family: Family,
        ends: Ends,
        beta: f64,
        md: Modulus,
    ) -> Result<Shape, ShapeError> {
        Shape::build(family, ends, beta, md, v_of(&md), None)
    }

    fn build(
        family: Family,
        ends: Ends,
        beta: f64,
        md: Modulus,
        v: f64,
        sep_k: Option<f64>,
    ) -> Result<Shape, ShapeError> {
        let k = md.k;
        let chi0 = 0.5 * (ends.theta_0 - beta);
        let chil = 0.5 * (ends.theta_l - beta);
        let f = |phi: f64| f_with(phi, &md, || md.complete_k_dd());
        let e = |phi: f64| e_with(phi, &md, || md.complete_ke().1);
        // end amplitudes: chi (non-inflectional) or omega (inflectional)
        let (amp0, ampl) = match family {
            Family::NonInflectional => {
                // k = 0: the force-free arc (Shape::force_free)
                if !(0.0..=1.0).contains(&k) {
                    return Err(ShapeError::Modulus { value: k });
                }
                (chi0, chil)
            }
            Family::Inflectional { m, p } => {
                if !(k > 0.0 && (md.kc2 > 0.0 || sep_k.is_some())) {
                    return Err(ShapeError::Modulus { value: k });
                }
                let (s0, sl) = (chi0.sin() / k, chil.sin() / k);
                let lo = ends.theta_0.max(ends.theta_l) - PI;
                let hi = ends.theta_0.min(ends.theta_l) + PI;
                if s0.abs() > 1.0 || sl.abs() > 1.0 || beta < lo || beta > hi {
                    return Err(ShapeError::Window { beta, eta: k });
                }
                let sign_m = if m % 2 == 0 { 1.0 } else { -1.0 };
                let sign_p = if m == 0 || p == 0 { 1.0 } else { -1.0 };
                (s0.asin(), sign_m * sl.asin() + sign_p * (m as f64) * PI)
            }
        };
        let (u0, ul, e0, el, sep) = match sep_k {
            None => (f(amp0)?, f(ampl)?, e(amp0)?, e(ampl)?, None),
            Some(big_k) => {
                let ((p0, e0), (pl, el)) = (separatrix::f_e(amp0), separatrix::f_e(ampl));
                let sep = Sep {
                    big_k,
                    u0: p0,
                    ul: pl,
                };
                (p0.u(big_k), pl.u(big_k), e0, el, Some(sep))
            }
        };
        let len = match sep {
            None => ul - u0,
            // exact where u_0, u_l sit in the same half period far out (2 n K >> w)
            Some(sp) => (2.0 * (sp.ul.n - sp.u0.n)).mul_add(sp.big_k, sp.ul.w - sp.u0.w),
        };
        if len == 0.0 || !len.is_finite() {
            return Err(ShapeError::Degenerate);
        }
        // A_m(l) as A + 1 and A - 1, each free of cancellation where it is small (A -> -1:
        // tension along the chord; A -> +1: compression), so that r_0 = A - d cos beta
        // keeps its digits next to d = l (see Shape::residual)
        let de = el - e0;
        let (a_plus, a_minus, b_l) = match family {
            // k = 1 - 0: D = F - E
            Family::NonInflectional if sep.is_some() => (
                2.0 * de / len,
                -2.0 * (len - de) / len,
                2.0 * (chil.cos().abs() - chi0.cos().abs()) / len,
            ),
            // A = 1 - 2 (D(chi_l) - D(chi_0)) / len with D = (F - E)/k^2, and
            // dn_l - dn_0 = k^2 (sin^2 chi_0 - sin^2 chi_l) / (dn_l + dn_0): free of the
            // 1/k^2 cancellation of the paper's forms, so small-xi shapes (next to the
            // force-free circular arc) keep full accuracy
            Family::NonInflectional => {
                let dn = |chi: f64| {
                    let (s, c) = chi.sin_cos();
                    (md.kc2 * s).mul_add(s, c * c).max(0.0).sqrt()
                };
                let dsin2 = (chi0 - chil).sin() * (chi0 + chil).sin();
                let dd = d_integral(chil, &md) - d_integral(chi0, &md);
                let minus = -2.0 * dd / len;
                (
                    // (E - k'^2 F)/k^2 cancels by 1/k^2: only where A -> -1 (tension, k
                    // near 1) is it needed
                    if k <= 0.5 {
                        minus + 2.0
                    } else {
                        2.0 * (-md.kc2).mul_add(len, de) / (k * k * len)
                    },
                    minus,
                    2.0 * dsin2 / ((dn(chil) + dn(chi0)) * len),
                )
            }
            Family::Inflectional { .. } => {
                let minus = if sep.is_some() {
                    -2.0 * (len - de) / len
                } else {
                    -2.0 * k * k * (d_integral(ampl, &md) - d_integral(amp0, &md)) / len
                };
                (
                    2.0 * de / len,
                    minus,
                    2.0 * k * (ampl.cos() - amp0.cos()) / len,
                )
            }
        };
        let a_l = if a_plus.abs() < a_minus.abs() {
            a_plus - 1.0
        } else {
            a_minus + 1.0
        };
        Ok(Shape {
            family,
            ends,
            beta,
            k,
            modulus: md,
            v,
            series: Series::new(&md),
            sep,
            len,
            amp0,
            ampl,
            u0,
            ul,
            e0,
            el,
            a_l,
            b_l,
            a_plus,
            a_minus,
            continuum: false,
        })
    }

    /// Number of interior inflection points `m`.
    pub fn inflections(&self) -> u32 {
        match self.family {
            Family::NonInflectional => 0,
            Family::Inflectional { m, .. } => m,
        }
    }

    /// `p`: 0 if the curvature at `s = 0` (or just after it, if it vanishes there) is
    /// positive, 1 if negative (paper, Sect. 2).
    pub fn p(&self) -> Result<u8, ShapeError> {
        let c0 = self.curvature(0.0)?;
        let c = if c0 == 0.0 { self.curvature(1e-9)? } else { c0 };
        Ok(u8::from(c < 0.0))
    }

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

    /// `u_l - u_0` (the paper's `gamma l` up to sign and, for `xi`, a factor `xi`).
    pub fn span(&self) -> f64 {
        self.len
    }

    /// Normalised load `gamma l = sqrt(R / B) l` (eqn `gammasol`).
    pub fn gamma_l(&self) -> f64 {
        match self.family {
            Family::NonInflectional => self.k * self.span().abs(),
            Family::Inflectional { .. } => self.span().abs(),
        }
    }

    /// Elastic energy `(1/2) int theta'^2 ds` in units of `B/l` (eqn `energyexplicit`).
    pub fn energy(&self) -> f64 {
        let len = self.span();
        match self.family {
            Family::NonInflectional => 2.0 * len * (self.el - self.e0),
            Family::Inflectional { .. } => 2.0 * len * (self.el - self.e0 - self.modulus.kc2 * len),
        }
    }

    /// Reactions `(R_x, R_y) = gamma^2 (cos beta, sin beta)` in units of `B/l^2`: the
    /// Lagrange multipliers of eqn `eptSP` (`R = B gamma^2` at inclination `beta`, Fig. 1),
    /// the force the clamp at `s = 0` applies to the strip (the clamp at `s = l` applies
    /// the opposite; `B theta'' + R_x sin theta - R_y cos theta = 0`). `R_x > 0` pushes the
    /// ends together (the buckled strip), `R_x < 0` pulls them apart.
    pub fn reactions(&self) -> (f64, f64) {
        let g2 = self.gamma_l() * self.gamma_l();
        let (sb, cb) = self.beta.sin_cos();
        (g2 * cb, g2 * sb)
    }

    /// End moments `(M_0, M_l) = (B theta'(0), B theta'(l))` in units of `B/l` (the
    /// multipliers of eqn `eptSP`, counter-clockwise positive): the clamp at `s = l`
    /// applies `M_l` to the strip, the clamp at `s = 0` applies `-M_0`; with the
    /// reactions, `M_l - M_0 = d R_y` (the equilibrium of moments).
    pub fn end_moments(&self) -> Result<(f64, f64), ShapeError> {
        Ok((self.curvature(0.0)?, self.curvature(1.0)?))
    }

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

    /// The same equilibrium for the ends `ends`, which are these rotated by `shift` (a
    /// multiple of `2 pi`, eqn `transfperiod`): `beta + shift` (the degenerate shapes
    /// keep their form).
    pub fn rotated(&self, ends: Ends, shift: f64) -> Option<Shape> {
        let mut out = if self.len == 0.0 {
            Shape::straight(ends)
        } else if self.v == 0.0 {
            Shape::build(self.family, ends, self.beta, self.modulus, 0.0, None).ok()?
        } else {
            Shape::at(self.family, ends, self.beta + shift, self.v).ok()?
        };
        out.continuum = self.continuum;
        Some(out)
    }

    /// The straight strip along `theta_0` (`d = l`, `theta_0 = theta_l = 2 j pi`): no
    /// bending, and reactions that the equilibrium leaves undetermined (any tension, and
    /// any compression below the clamped Euler load, balance it); reported as zero.
    pub fn straight(ends: Ends) -> Shape {
        let md = Modulus::from_parts(0.0, 1.0).expect("k = 0 is a modulus");
        Shape {
            family: Family::NonInflectional,
            ends,
            beta: ends.theta_0,
            k: 0.0,
            modulus: md,
            v: 0.0,
            series: Series::new(&md),
            sep: None,
            len: 0.0,
            amp0: 0.0,
            ampl: 0.0,
            u0: 0.0,
            ul: 0.0,
            e0: 0.0,
            el: 0.0,
            a_l: 1.0,
            b_l: 0.0,
            a_plus: 2.0,
            a_minus: 0.0,
            continuum: false,
        }
    }

    /// The force-free circular arc `theta(s) = theta_0 + (theta_l - theta_0) s` (the
    /// non-inflectional family at `xi = 0`, where `beta` is undetermined and set to 0),
    /// if it meets the ends: its chord `e^(i theta_A) sin(theta_S)/theta_S` equals
    /// `(d, 0)` to `tol`.
    pub fn force_free(ends: Ends, tol: f64) -> Option<Shape> {
        let ts = ends.theta_s();
        if ts == 0.0 {
            return None;
        }
        let r = ts.sin() / ts;
        let (sa, ca) = ends.theta_a().sin_cos();
        if (r * ca - ends.d).abs() > tol || (r * sa).abs() > tol {
            return None;
        }
        let md = Modulus::from_parts(0.0, 1.0).ok()?;
        Shape::build(Family::NonInflectional, ends, 0.0, md, 0.0, None).ok()
    }
}
