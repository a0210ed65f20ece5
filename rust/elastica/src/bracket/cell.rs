//! The candidate cells that bracket the roots of eqn `sistPOSnoflex`: a cell of the
//! sampling grid where both residual components change sign (or one does and the other
//! nearly does) over its corners, its recursive 2 x 2 subdivision into leaves, and the Newton
//! seeds it gives.

use super::sample::Sample;
use super::window::v_min;
use crate::ends::Ends;
use crate::shape::{Family, Shape};

/// The range `(lo, hi)` of each residual component over the four corners, `None` if a
/// corner is outside the window.
fn ranges(corners: [Sample; 4]) -> Option<([f64; 2], [f64; 2])> {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for c in corners {
        let r = c?;
        for i in 0..2 {
            lo[i] = lo[i].min(r[i]);
            hi[i] = hi[i].max(r[i]);
        }
    }
    Some((lo, hi))
}

/// Both components of the residual change sign (or vanish) over the four corners.
pub fn brackets(corners: [Sample; 4]) -> bool {
    ranges(corners)
        .is_some_and(|(lo, hi)| lo[0] <= 0.0 && hi[0] >= 0.0 && lo[1] <= 0.0 && hi[1] >= 0.0)
}

/// A component "nearly" changes sign over a cell when its values come closer to zero than
/// this fraction of their spread (a shallow valley dipping below zero between samples:
/// two roots next to a fold, invisible to the signs at the corners alone).
pub const NEAR: f64 = 0.25;

/// The cell may hold a root: one component changes sign over the corners and the other
/// changes sign or nearly does ([`NEAR`]). Such cells are split; Newton runs only from
/// leaves that [`brackets`].
pub fn may_hold(corners: [Sample; 4]) -> bool {
    let Some((lo, hi)) = ranges(corners) else {
        return false;
    };
    let sign = |i: usize| lo[i] <= 0.0 && hi[i] >= 0.0;
    let near = |i: usize| sign(i) || lo[i].abs().min(hi[i].abs()) < NEAR * (hi[i] - lo[i]);
    (sign(0) && near(1)) || (sign(1) && near(0))
}

/// A cell of the sampling grid that may hold a root ([`may_hold`]): its corners in the grid's own
/// coordinates `(beta, delta)`, ordered `(0,0), (1,0), (1,1), (0,1)` (first index along
/// `beta`), and the residual there. For the inflectional family `delta = v - v_min(beta)`
/// (the grid follows the lower edge of the window), for the non-inflectional one `v`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    pub family: Family,
    pub corners: [(f64, f64); 4],
    pub values: [[f64; 2]; 4],
}

/// Splits of a bracketing cell: depth of the recursive 2 x 2 subdivision applied to
/// every bracketing cell, so that two roots sharing a coarse cell (a pair next to a fold)
/// fall into different leaves.
pub const SPLIT_DEPTH: u32 = 2;

impl Cell {
    /// `v` of a point in grid coordinates.
    pub fn v_of(&self, ends: Ends, beta: f64, delta: f64) -> f64 {
        match self.family {
            Family::Inflectional { .. } => v_min(ends, beta) + delta,
            Family::NonInflectional => delta,
        }
    }

    fn lerp(&self, a: f64, b: f64) -> (f64, f64) {
        let w = [(1.0 - a) * (1.0 - b), a * (1.0 - b), a * b, (1.0 - a) * b];
        let mut p = (0.0, 0.0);
        for (c, wi) in self.corners.iter().zip(w) {
            p.0 += wi * c.0;
            p.1 += wi * c.1;
        }
        p
    }

    /// The cell's centre as a Newton seed `(beta, v)`.
    pub fn centre(&self, ends: Ends) -> (f64, f64) {
        let (b, dl) = self.lerp(0.5, 0.5);
        (b, self.v_of(ends, b, dl))
    }

    /// Its corners as Newton seeds `(beta, v)`.
    pub fn corner_seeds(&self, ends: Ends) -> [(f64, f64); 4] {
        self.corners.map(|(b, dl)| (b, self.v_of(ends, b, dl)))
    }

    /// Whether `(beta, v)` lies in the cell's bounding box (grid coordinates), widened by
    /// `slack` of its size.
    pub fn holds(&self, ends: Ends, beta: f64, v: f64, slack: f64) -> bool {
        let delta = match self.family {
            Family::Inflectional { .. } => v - v_min(ends, beta),
            Family::NonInflectional => v,
        };
        let (mut b0, mut b1, mut v0, mut v1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for (cb, cv) in self.corners {
            b0 = b0.min(cb);
            b1 = b1.max(cb);
            v0 = v0.min(cv);
            v1 = v1.max(cv);
        }
        let (db, dv) = (slack * (b1 - b0), slack * (v1 - v0));
        beta >= b0 - db && beta <= b1 + db && delta >= v0 - dv && delta <= v1 + dv
    }

    /// The bracketing quarters of the cell (residual sampled at the five new points).
    pub fn split(&self, ends: Ends) -> Vec<Cell> {
        let at = |a: f64, b: f64| -> Option<((f64, f64), [f64; 2])> {
            let (beta, dl) = self.lerp(a, b);
            let r = Shape::at(self.family, ends, beta, self.v_of(ends, beta, dl))
                .ok()?
                .residual();
            (r[0].is_finite() && r[1].is_finite()).then_some(((beta, dl), r))
        };
        let mut pts = [[None; 3]; 3];
        for (i, row) in pts.iter_mut().enumerate() {
            for (j, p) in row.iter_mut().enumerate() {
                *p = match (i, j) {
                    (0, 0) => Some((self.corners[0], self.values[0])),
                    (2, 0) => Some((self.corners[1], self.values[1])),
                    (2, 2) => Some((self.corners[2], self.values[2])),
                    (0, 2) => Some((self.corners[3], self.values[3])),
                    _ => at(0.5 * i as f64, 0.5 * j as f64),
                };
            }
        }
        let mut out = Vec::new();
        for i in 0..2 {
            for j in 0..2 {
                let q = [pts[i][j], pts[i + 1][j], pts[i + 1][j + 1], pts[i][j + 1]];
                if let [Some(a), Some(b), Some(c), Some(d)] = q {
                    let values = [a.1, b.1, c.1, d.1];
                    if may_hold(values.map(Some)) {
                        out.push(Cell {
                            family: self.family,
                            corners: [a.0, b.0, c.0, d.0],
                            values,
                        });
                    }
                }
            }
        }
        out
    }

    /// The bracketing leaves after [`SPLIT_DEPTH`] subdivisions of the quarters that may
    /// hold a root (a bracketing cell none of whose quarters may is its own leaf).
    pub fn leaves(&self, ends: Ends) -> Vec<Cell> {
        let mut cur = vec![*self];
        for _ in 0..SPLIT_DEPTH {
            let mut next = Vec::new();
            for c in &cur {
                let q = c.split(ends);
                if q.is_empty() {
                    next.push(*c);
                } else {
                    next.extend(q);
                }
            }
            cur = next;
        }
        cur.retain(|c| c.brackets());
        cur
    }

    /// Whether the cell touches the lower edge of the inflectional window.
    pub fn on_edge(&self) -> bool {
        matches!(self.family, Family::Inflectional { .. })
            && self.corners.iter().any(|c| c.1 == 0.0)
    }

    /// Both components change sign over the corners.
    pub fn brackets(&self) -> bool {
        brackets(self.values.map(Some))
    }
}
