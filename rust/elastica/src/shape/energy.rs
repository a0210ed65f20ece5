//! The scalar quantities of one elastica: the number of inflections and the curvature
//! sign `p`, the normalised load `gamma l` (eqn `gammasol`), the elastic energy (eqn
//! `energyexplicit`), the reactions and the end moments (the multipliers of eqn `eptSP`),
//! the resultant's direction inside the rounding of `beta` (eqn `sistPOSnoflex`).

use super::{Family, Shape, ShapeError};

/// Largest correction of `beta` inside its rounding that [`Shape::resultant_direction`]
/// applies, in ulps of `beta` (Newton ends within half an ulp of the root).
pub const TAIL_ULPS: f64 = 4.0;

impl Shape {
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
    ///
    /// The direction is that of [`Shape::resultant_direction`]: under high tension `beta`
    /// sits within `1/(gamma l)^2` of `pi` and `R_y` is `(gamma l)^2` times the distance,
    /// which the rounded `beta` holds only to an ulp of `pi`.
    pub fn reactions(&self) -> (f64, f64) {
        let g2 = self.gamma_l() * self.gamma_l();
        let (sb, cb) = self.resultant_direction();
        (g2 * cb, g2 * sb)
    }

    /// `(sin beta, cos beta)` of the resultant, with `beta` taken to the root of the second
    /// row of eqn `sistPOSnoflex`, `B_m(l) = d sin beta`, inside the rounding of the stored
    /// `beta`: `beta + t` with `t = -r_1 / (d r_1 / d beta)` (one Newton step in `beta`,
    /// `v` fixed), used where `|t| <= TAIL_ULPS` ulps of `beta` (else the stored `beta`,
    /// whose rounding is then not what keeps the shape off the root).
    ///
    /// That is the `beta - j pi` form the reactions need next to `beta = j pi`: with
    /// `beta = j pi + delta`, `sin beta = (-1)^j sin delta` is known to the relative accuracy
    /// of `delta`, and `B_m(l)` gives `delta` to its own rounding (`~eps / (gamma l)`), where
    /// the double `beta` holds it only to `~eps pi` (`R_y` then off by `(gamma l)^2 eps`,
    /// relative `1e-3` for `delta = 1e-14`; `tests/test_tension_reference.py`).
    pub fn resultant_direction(&self) -> (f64, f64) {
        let (sb, cb) = self.beta.sin_cos();
        if self.len == 0.0 {
            return (sb, cb);
        }
        let slope = self.jacobian()[1][0];
        let tail = -(self.b_l - self.ends.d * sb) / slope;
        let ulp = self.beta.abs().next_up() - self.beta.abs();
        if tail.is_finite() && tail.abs() <= TAIL_ULPS * ulp {
            // sin(beta + t) = sin beta + t cos beta, cos(beta + t) = cos beta - t sin beta
            // (t^2 below the rounding)
            (tail.mul_add(cb, sb), (-tail).mul_add(sb, cb))
        } else {
            (sb, cb)
        }
    }

    /// End moments `(M_0, M_l) = (B theta'(0), B theta'(l))` in units of `B/l` (the
    /// multipliers of eqn `eptSP`, counter-clockwise positive): the clamp at `s = l`
    /// applies `M_l` to the strip, the clamp at `s = 0` applies `-M_0`; with the
    /// reactions, `M_l - M_0 = d R_y` (the equilibrium of moments).
    pub fn end_moments(&self) -> Result<(f64, f64), ShapeError> {
        Ok((self.curvature(0.0)?, self.curvature(1.0)?))
    }
}
