//! The exact parameters a [`Shape`] is built from ([`ShapeParts`]) and the shape rebuilt
//! from them, bit for bit: what lets an equilibrium (paper eqn `sistPOSnoflex`) travel
//! (pickled, to another process) without being solved again.

use super::{Family, Shape, ShapeError};
use crate::ends::Ends;
use snaprs_elliptic::Modulus;

/// What determines a [`Shape`]: its family, ends, `beta`, the modulus with its exact
/// complement, `v = atanh k`, `K` where the shape is in the separatrix regime, and the
/// flags of the straight strip and of a continuum's representative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShapeParts {
    pub family: Family,
    pub ends: Ends,
    pub beta: f64,
    pub modulus: Modulus,
    pub v: f64,
    /// `K = v + ln 2` of the separatrix regime, if the shape is in it
    pub separatrix_k: Option<f64>,
    /// the straight strip ([`Shape::straight`])
    pub straight: bool,
    pub continuum: bool,
}

impl Shape {
    /// The parameters this shape was built from.
    pub fn parts(&self) -> ShapeParts {
        ShapeParts {
            family: self.family,
            ends: self.ends,
            beta: self.beta,
            modulus: self.modulus,
            v: self.v,
            separatrix_k: self.sep.map(|s| s.big_k),
            straight: self.len == 0.0,
            continuum: self.continuum,
        }
    }

    /// The shape of [`Shape::parts`], rebuilt by the same arithmetic: equal to the original
    /// in every field, bit for bit.
    pub fn from_parts(p: &ShapeParts) -> Result<Shape, ShapeError> {
        let mut out = if p.straight {
            Shape::straight(p.ends)
        } else {
            Shape::build(p.family, p.ends, p.beta, p.modulus, p.v, p.separatrix_k)?
        };
        out.continuum = p.continuum;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::equilibria;

    /// Every equilibrium of a few end conditions (both families, several `m`, the straight
    /// strip, a separatrix shape) comes back equal in every field, bit for bit.
    #[test]
    fn rebuilt_shapes_are_the_same_bits() {
        let mut n = 0;
        for (d, t0, tl) in [
            (0.4, 0.5, 0.5),
            (0.3, -1.0, 2.0),
            (0.9, 0.1, 0.7),
            (0.05, 0.0, 0.0),
        ] {
            let ends = Ends::new(d, t0, tl).unwrap();
            for sh in equilibria(ends, 3) {
                let back = Shape::from_parts(&sh.parts()).unwrap();
                assert_eq!(format!("{back:?}"), format!("{sh:?}"));
                n += 1;
            }
        }
        let straight = Shape::straight(Ends::new(1.0, 0.0, 0.0).unwrap());
        assert_eq!(Shape::from_parts(&straight.parts()).unwrap(), straight);
        let sep = Shape::at(
            Family::Inflectional { m: 1, p: 0 },
            Ends::new(0.999, 0.0, 0.0).unwrap(),
            0.0,
            400.0,
        );
        if let Ok(sep) = sep {
            assert!(sep.parts().separatrix_k.is_some());
            assert_eq!(
                format!("{:?}", Shape::from_parts(&sep.parts()).unwrap()),
                format!("{sep:?}")
            );
        }
        assert!(n > 10, "{n}");
    }
}
