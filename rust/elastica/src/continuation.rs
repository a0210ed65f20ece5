//! One equilibrium continued to nearby end conditions: Newton from its parameters, in its
//! own family or, where an inflection point has crossed an end (a grey line of the maps,
//! where `m` changes), in the neighbouring families. What maps and loading paths step with.

use crate::bracket::v_min;
use crate::ends::Ends;
use crate::newton::newton;
use crate::shape::{Family, Shape};

/// The families an equilibrium of `family` can pass into as an inflection point crosses an
/// end (a grey line): `m +- 1`, with `p` kept (crossing at `s = l`) or flipped (at `s = 0`);
/// and `m +- 2` where two cross at once (a symmetric shape through the point where the grey
/// lines of both ends meet).
pub fn neighbours(family: Family, m_max: u32) -> Vec<Family> {
    let Family::Inflectional { m, p } = family else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for m2 in [m.wrapping_sub(1), m + 1, m.wrapping_sub(2), m + 2] {
        if m2 > m_max {
            continue;
        }
        if m2 == 0 {
            out.push(Family::Inflectional { m: 0, p: 0 });
        } else {
            out.push(Family::Inflectional { m: m2, p });
            out.push(Family::Inflectional {
                m: m2,
                p: 1 - p.min(1),
            });
        }
    }
    out
}

/// Newton for `family` at `ends` from the state `from`, seeded at the same `beta` and the
/// same height above the window's lower edge (the coordinate Newton runs in for the
/// inflectional family: the edge moves with the ends).
fn newton_from(from: &Shape, family: Family, ends: Ends) -> Option<Shape> {
    let beta = from.beta;
    let v = match family {
        Family::Inflectional { .. } => {
            let y2 = match from.family {
                Family::Inflectional { .. } => (from.v - v_min(from.ends, beta)).max(0.0),
                Family::NonInflectional => 0.0,
            };
            v_min(ends, beta) + y2
        }
        Family::NonInflectional => from.v,
    };
    newton(family, ends, beta, v).ok()
}

/// The equilibrium `from` continued to `ends`: Newton in its own family, or, where that
/// fails (an inflection point crossed an end: a grey line), in the neighbouring families;
/// the candidate closest to `from` in energy and end moments.
pub fn continued(from: &Shape, ends: Ends, m_max: u32) -> Option<Shape> {
    if let Some(sh) = newton_from(from, from.family, ends) {
        return Some(sh);
    }
    let key = energy_and_moments;
    let k0 = key(from);
    neighbours(from.family, m_max)
        .into_iter()
        .filter_map(|f| newton_from(from, f, ends))
        .map(|sh| {
            let k = key(&sh);
            let dist = k.iter().zip(k0).map(|(a, b)| (a - b).abs()).sum::<f64>();
            (dist, sh)
        })
        .filter(|(dist, _)| dist.is_finite())
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, sh)| sh)
}

/// Energy and end moments `(E, M_0, M_l)`: what tells one equilibrium of given end
/// conditions from another (NaN where the moments cannot be evaluated).
pub fn energy_and_moments(s: &Shape) -> [f64; 3] {
    let (m0, ml) = s.end_moments().unwrap_or((f64::NAN, f64::NAN));
    [s.energy(), m0, ml]
}
