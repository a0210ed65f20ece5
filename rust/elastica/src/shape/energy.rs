//! The scalar quantities of one elastica: the number of inflections and the curvature
//! sign `p`, the normalised load `gamma l` (eqn `gammasol`), the elastic energy (eqn
//! `energyexplicit`), the reactions and the end moments (the multipliers of eqn `eptSP`).

use super::{Family, Shape, ShapeError};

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
}
