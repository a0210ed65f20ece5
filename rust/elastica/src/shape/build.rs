//! The elastica from its family and parameters `(beta, k)` (eqns `gammasol`-`sistPOSnoflex`):
//! the end amplitudes (`chi` or `omega`), the incomplete integrals `F`, `E` at them (or
//! their separatrix forms), `u_l - u_0`, and `A_m(l)`, `B_m(l)` of eqn `sistPOSnoflex` in
//! forms free of cancellation; and the degenerate shapes (the straight strip, the
//! force-free circular arc) and the copy rotated by a period (eqn `transfperiod`).

use super::{Family, Sep, Shape, ShapeError};
use crate::ends::Ends;
use crate::separatrix::{self, Phase, V_SEPARATRIX};
use crate::tails;
use snaprs_elliptic::{
    e_with, f_with, reduce_pi, rf_rd, rf_rd_lanes, rf_rd_x4, rf_x4, EPlan, FPlan, Modulus, Series,
};
use std::f64::consts::PI;

/// `D(phi, k) = (F - E)/k^2 = int_0^phi sin^2 / Delta` (DLMF 19.2.6) without the
/// cancellation of `F - E` at small `k`: `(s^3/3) R_D(c^2, Delta^2, 1) + 2 n D(K)` for
/// `phi = n pi + r` (DLMF 19.25.2).
pub(super) fn d_integral(phi: f64, md: &Modulus) -> f64 {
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

/// An end exactly at an inflection point of the inflectional curve (`sin chi / k = +-1`
/// in floating point, `omega = +-pi/2`: a hinge, as the grey lines rebuild it): its
/// amplitude is `n pi/2` for an odd whole `n`, and its integrals `F = n K`, `E = n E(k)`,
/// `D = n D(K)` are taken from the complete integrals, not from the rounded `pi/2` (whose
/// `F` falls short of `K` by `~6e-17 cosh v`, and from `v ~ 38` on cannot reach it).
type Hinges = (Option<f64>, Option<f64>);

/// The end amplitudes: `(chi_0, chi_l)` (non-inflectional) or `(omega_0, omega_l)`
/// (inflectional, eqn `sistPOSnoflex`), checked against the family's window, and which
/// of them is an exact hinge ([`Hinges`]: the odd `n` of its amplitude `n pi/2`).
fn end_amplitudes(
    family: Family,
    ends: Ends,
    beta: f64,
    md: &Modulus,
    sep_k: Option<f64>,
    (chi0, chil): (f64, f64),
) -> Result<((f64, f64), Hinges), ShapeError> {
    let k = md.k;
    Ok(match family {
        Family::NonInflectional => {
            // k = 0: the force-free arc (Shape::force_free)
            if !(0.0..=1.0).contains(&k) {
                return Err(ShapeError::Modulus { value: k });
            }
            ((chi0, chil), (None, None))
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
            let (w0, wl) = (omega_of(chi0, s0, md), omega_of(chil, sl, md));
            let hinges = (
                (s0.abs() == 1.0).then_some(s0),
                (sl.abs() == 1.0).then_some(sign_m * sl + 2.0 * sign_p * m as f64),
            );
            ((w0, sign_m * wl + sign_p * (m as f64) * PI), hinges)
        }
    })
}

/// Largest `k' = 1/cosh v` (`v > 14.6`) below which an end exactly at its inflection takes
/// its integrals from the complete ones ([`Hinges`]): for larger `k'` the rounded `pi/2`
/// is a hinge to within `6e-17 / k' < 6e-11` in `u` (the end moment `~1e-16`), and the
/// shapes there keep their integrals bitwise (the solvers' window-edge states).
pub const EXACT_HINGE_KC: f64 = 1.0 / 1_048_576.0;

/// The integrals of the ends that are exact hinges ([`Hinges`]) set from the complete
/// integrals where `k' < EXACT_HINGE_KC` or on the separatrix: `F = n K`, `E = n E(k)`,
/// `D = n D(K)` (on the separatrix the phase `u = 2 j K + w` with `w = +-K` and `E = n`).
fn exact_hinges(md: &Modulus, ints: &mut EndIntegrals, hinges: Hinges) {
    if hinges == (None, None) || (ints.sep.is_none() && md.kc() >= EXACT_HINGE_KC) {
        return;
    }
    if let Some(sep) = ints.sep.as_mut() {
        let big_k = sep.big_k;
        let phase = |n: f64| {
            let j = (0.5 * n).round();
            Phase {
                n: j,
                w: (n - 2.0 * j) * big_k,
            }
        };
        if let Some(n) = hinges.0 {
            sep.u0 = phase(n);
            (ints.u0, ints.e0) = (sep.u0.u(big_k), n);
        }
        if let Some(n) = hinges.1 {
            sep.ul = phase(n);
            (ints.ul, ints.el) = (sep.ul.u(big_k), n);
        }
        return;
    }
    let (kk, big_e) = (md.complete_k_dd(), md.complete_ke().1);
    let big_f = |n: f64| n.mul_add(kk.0, n * kk.1);
    let full_d = rf_rd(0.0, md.kc2, 1.0).1 / 3.0;
    if let Some(n) = hinges.0 {
        (ints.u0, ints.e0) = (big_f(n), n * big_e);
        if let Some(d) = ints.d.as_mut() {
            d.0 = n * full_d;
        }
    }
    if let Some(n) = hinges.1 {
        (ints.ul, ints.el) = (big_f(n), n * big_e);
        if let Some(d) = ints.d.as_mut() {
            d.1 = n * full_d;
        }
    }
}

/// The end amplitude `omega = asin(q)`, `q = sin chi / k` (`|q| <= 1`, the window as
/// checked, and `q = +-1` an end exactly at its inflection, as the grey lines rebuild it).
/// Next to the separatrix (`k'^2 < 1/4`) inside the window the cosine is taken from `k^2
/// cos^2 omega = (|cos chi| - k')(|cos chi| + k')` with the exact complement: the rounded
/// `q` loses the distance to the edge (for `v >~ 18.4`, `k` itself rounds to 1), and with
/// it the end amplitude of a tight loop's tail.
fn omega_of(chi: f64, q: f64, md: &Modulus) -> f64 {
    if q.abs() == 1.0 || md.kc2 > 0.25 {
        return q.asin();
    }
    let (ca, kc) = (chi.cos().abs(), md.kc());
    let cw2 = (ca - kc) * (ca + kc);
    if cw2 <= 0.0 {
        return q.asin();
    }
    q.atan2(cw2.sqrt() / md.k)
}

/// The end integrals of a shape: `u_0 = F(amp0)`, `u_l = F(ampl)`, `E` at both, and (away
/// from the separatrix) `D = (F - E)/k^2` at both ([`d_integral`]); next to the separatrix
/// the end phases.
struct EndIntegrals {
    u0: f64,
    ul: f64,
    e0: f64,
    el: f64,
    /// `(D(amp0), D(ampl))`, `None` next to the separatrix
    d: Option<(f64, f64)>,
    sep: Option<Sep>,
}

/// `F`, `E` and `D` at both end amplitudes. Away from the separatrix (`0 < k < 1`) the
/// Carlson integrals of both ends run side by side: `R_F` of the two `F` on SIMD lanes, the
/// pairs `R_F, R_D` of the two `E` and the two `D` on four (and the complete `E(k)` and
/// `D(K)` on two more lanes where an amplitude passes `pi/2`, `K(k)` once), each lane
/// bitwise the one-point call, so the values are exactly those of [`f_with`], [`e_with`]
/// and [`d_integral`] (tested) at about a fifth of their cost.
fn end_integrals(
    md: &Modulus,
    sep_k: Option<f64>,
    amp0: f64,
    ampl: f64,
) -> Result<EndIntegrals, ShapeError> {
    if let Some(big_k) = sep_k {
        let ((p0, e0), (pl, el)) = (separatrix::f_e(amp0), separatrix::f_e(ampl));
        let sep = Sep {
            big_k,
            u0: p0,
            ul: pl,
        };
        return Ok(EndIntegrals {
            u0: p0.u(big_k),
            ul: pl.u(big_k),
            e0,
            el,
            d: None,
            sep: Some(sep),
        });
    }
    if !(md.is_ordinary() && md.kc2 > 0.0) {
        return end_integrals_one_by_one(md, amp0, ampl);
    }
    let (r0, rl) = (reduce_pi(amp0), reduce_pi(ampl));
    let fp = [
        FPlan::with_reduced(amp0, md, r0)?,
        FPlan::with_reduced(ampl, md, rl)?,
    ];
    let ep = [
        EPlan::with_reduced(amp0, md, r0)?,
        EPlan::with_reduced(ampl, md, rl)?,
    ];
    let rf2 = rf_x4(
        [fp[0].x, fp[1].x, 1.0, 1.0],
        [fp[0].y, fp[1].y, 1.0, 1.0],
        [1.0; 4],
    );
    let e_args = |p: &EPlan| {
        if p.needs_carlson() {
            (p.x, p.y, p.z)
        } else {
            (1.0, 1.0, 1.0)
        }
    };
    let (a0, al) = (e_args(&ep[0]), e_args(&ep[1]));
    let (rf4, rd4) = rf_rd_x4(
        [a0.0, al.0, fp[0].x, fp[1].x],
        [a0.1, al.1, fp[0].y, fp[1].y],
        [a0.2, al.2, 1.0, 1.0],
    );
    let red = [fp[0].reduced(), fp[1].reduced()];
    let far = red[0].2 != 0.0 || red[1].2 != 0.0;
    // the complete integrals, only where an amplitude passes pi/2: E(k) from
    // R_F, R_D(0, 1, k'^2) as Modulus::complete_ke forms it (Legendre's relation next to
    // k = 1), D(K) = R_D(0, k'^2, 1) / 3
    let (kdd, big_e, full_d) = if far {
        let (cf, cd) = rf_rd_lanes([0.0; 2], [1.0, md.kc2], [md.kc2, 1.0]);
        (
            md.complete_k_dd(),
            md.complete_e_from(cf[0], cd[0]),
            cd[1] / 3.0,
        )
    } else {
        ((f64::NAN, f64::NAN), f64::NAN, f64::NAN)
    };
    let f = |i: usize| {
        let rf = if fp[i].needs_carlson() { rf2[i] } else { 0.0 };
        fp[i].finish(rf, || kdd)
    };
    let e = |i: usize| {
        let (rf, rd) = if ep[i].needs_carlson() {
            (rf4[i], rd4[i])
        } else {
            (0.0, 0.0)
        };
        ep[i].finish(rf, rd, || big_e)
    };
    let d = |i: usize| {
        let (s, sign, n) = red[i];
        let part = if s == 0.0 {
            0.0
        } else {
            s * s * s / 3.0 * rd4[2 + i]
        };
        if n == 0.0 {
            sign * part
        } else {
            (2.0 * n).mul_add(full_d, sign * part)
        }
    };
    Ok(EndIntegrals {
        u0: f(0),
        ul: f(1),
        e0: e(0),
        el: e(1),
        d: Some((d(0), d(1))),
        sep: None,
    })
}

/// An end within rounding of its straight tail (`am = (2 n + 1) pi/2`, [`crate::tails`])
/// at it: `F`, `E`, `D` there the complete integrals times `2 n + 1`.
fn at_tails(md: &Modulus, ints: &mut EndIntegrals, amps: [f64; 2]) {
    let odd = amps.map(tails::at_tail);
    if odd == [None, None] || !(md.is_ordinary() && md.kc2 > 0.0) {
        return;
    }
    let kk = md.complete_k_dd().0;
    let (big_k, big_e) = (kk, md.complete_ke().1);
    let full_d = d_integral(std::f64::consts::FRAC_PI_2, md);
    let mut d = ints.d.unwrap_or((f64::NAN, f64::NAN));
    if let Some(j) = odd[0] {
        ints.u0 = j * big_k;
        ints.e0 = j * big_e;
        d.0 = j * full_d;
    }
    if let Some(j) = odd[1] {
        ints.ul = j * big_k;
        ints.el = j * big_e;
        d.1 = j * full_d;
    }
    if ints.d.is_some() {
        ints.d = Some(d);
    }
}

/// [`end_integrals`] away from the separatrix by the one-point functions (`k = 1`, or a
/// modulus outside `[0, 1)`, where they decide the domain).
fn end_integrals_one_by_one(
    md: &Modulus,
    amp0: f64,
    ampl: f64,
) -> Result<EndIntegrals, ShapeError> {
    let f = |phi: f64| f_with(phi, md, || md.complete_k_dd());
    let e = |phi: f64| e_with(phi, md, || md.complete_ke().1);
    Ok(EndIntegrals {
        u0: f(amp0)?,
        ul: f(ampl)?,
        e0: e(amp0)?,
        el: e(ampl)?,
        d: Some((d_integral(amp0, md), d_integral(ampl, md))),
        sep: None,
    })
}

/// `(A_m(l) + 1, A_m(l) - 1, B_m(l))` of eqn `sistPOSnoflex`.
fn chord_forms(
    family: Family,
    md: &Modulus,
    ints: &EndIntegrals,
    (chi0, chil): (f64, f64),
    (amp0, ampl): (f64, f64),
    len: f64,
) -> (f64, f64, f64) {
    let (sep, e0, el, d) = (ints.sep, ints.e0, ints.el, ints.d);
    let k = md.k;
    // A_m(l) as A + 1 and A - 1, each free of cancellation where it is small (A -> -1:
    // tension along the chord; A -> +1: compression), so that r_0 = A - d cos beta
    // keeps its digits next to d = l (see Shape::residual)
    let de = el - e0;
    match family {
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
            let (d0, dl) = d.unwrap_or_else(|| (d_integral(chi0, md), d_integral(chil, md)));
            let dd = dl - d0;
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
                let (d0, dl) = d.unwrap_or_else(|| (d_integral(amp0, md), d_integral(ampl, md)));
                -2.0 * k * k * (dl - d0) / len
            };
            (
                2.0 * de / len,
                minus,
                2.0 * k * (ampl.cos() - amp0.cos()) / len,
            )
        }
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

    pub(super) fn build(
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
        // end amplitudes: chi (non-inflectional) or omega (inflectional)
        let ((amp0, ampl), hinges) = end_amplitudes(family, ends, beta, &md, sep_k, (chi0, chil))?;
        let mut ints = end_integrals(&md, sep_k, amp0, ampl)?;
        if family == Family::NonInflectional && sep_k.is_none() {
            at_tails(&md, &mut ints, [amp0, ampl]);
        }
        exact_hinges(&md, &mut ints, hinges);
        let (u0, ul, e0, el, sep) = (ints.u0, ints.ul, ints.e0, ints.el, ints.sep);
        let len = match sep {
            None => ul - u0,
            // exact where u_0, u_l sit in the same half period far out (2 n K >> w)
            Some(sp) => (2.0 * (sp.ul.n - sp.u0.n)).mul_add(sp.big_k, sp.ul.w - sp.u0.w),
        };
        if len == 0.0 || !len.is_finite() {
            return Err(ShapeError::Degenerate);
        }
        let (a_plus, a_minus, b_l) =
            chord_forms(family, &md, &ints, (chi0, chil), (amp0, ampl), len);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The side-by-side end integrals equal the one-point functions bitwise.
    #[test]
    fn lanes_equal_the_one_point_integrals_bitwise() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for i in 0..20_000 {
            let v = match i % 4 {
                0 => next() * 0.1,
                1 => next() * 3.0,
                2 => 3.0 + next() * 30.0,
                _ => 1e-9 * next(),
            };
            let md = Modulus::from_parts(v.tanh(), 1.0 / v.cosh()).unwrap();
            let amp = |x: f64| match i % 3 {
                0 => (x - 0.5) * PI,
                1 => (x - 0.5) * 9.0 * PI,
                _ => (x - 0.5) * 1e-6,
            };
            let (a0, al) = (amp(next()), amp(next()));
            let fast = end_integrals(&md, None, a0, al).unwrap();
            let slow = end_integrals_one_by_one(&md, a0, al).unwrap();
            let bits = |x: &EndIntegrals| {
                let (d0, dl) = x.d.unwrap();
                [x.u0, x.ul, x.e0, x.el, d0, dl].map(f64::to_bits)
            };
            assert_eq!(bits(&fast), bits(&slow), "v={v} amps={a0} {al}");
        }
    }

    /// An end exactly at its inflection (`sin chi / eta = +-1`) is a hinge at any
    /// tension: `u = n K` from the complete integrals and a null curvature there, also
    /// where `F` at `pi/2` rounded cannot reach `K` (`v > 38`), and on the separatrix.
    #[test]
    fn an_end_exactly_at_its_inflection_is_a_hinge() {
        for v in [20.0, 40.0, 100.0, 400.0] {
            for m in 0..3u32 {
                for p in 0..2u8 {
                    for sigma in [-1.0, 1.0] {
                        let beta = 0.3;
                        let ends = Ends::new(0.9, beta + sigma * PI, beta + 1.4).unwrap();
                        let fam = Family::Inflectional { m, p };
                        let Ok(sh) = Shape::at(fam, ends, beta, v) else {
                            continue;
                        };
                        assert_eq!(sh.amp0, sigma * std::f64::consts::FRAC_PI_2);
                        let big_k = if v < V_SEPARATRIX {
                            sh.modulus.complete_k_dd().0
                        } else {
                            separatrix::complete_k(v)
                        };
                        assert_eq!(sh.u0, sigma * big_k, "v={v} {fam:?} {sigma}");
                        let c0 = sh.curvature(0.0).unwrap();
                        assert!(c0.abs() <= 1e-12 * sh.len.abs(), "v={v} {fam:?}: {c0}");
                        // the other end hinged too, at s = l
                        let ends = Ends::new(0.9, beta + sigma * PI, beta - sigma * PI).unwrap();
                        if let Ok(sh) = Shape::at(fam, ends, beta, v) {
                            let cl = sh.curvature(1.0).unwrap();
                            assert!(cl.abs() <= 1e-12 * sh.len.abs(), "v={v} {fam:?}: {cl}");
                            assert_eq!(sh.ul - sh.u0, sh.len);
                        }
                    }
                }
            }
        }
    }
}
