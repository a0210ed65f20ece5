//! The candidate cells that bracket the roots of eqn `sistPOSnoflex`: a cell of the
//! sampling grid where both residual components change sign (or one does and the other
//! nearly does) over its corners, its recursive 2 x 2 subdivision into leaves, and the Newton
//! seeds it gives (the root of a leaf's bilinear interpolant, eqn `sistPOSnoflex` being
//! close to bilinear over a leaf).

use super::sample::{residuals, Sample, BATCH_V};
use super::window::v_min;
use crate::ends::Ends;
use crate::shape::{Family, Shape};

/// The real roots of `a x^2 + b x + c` (of `b x + c` if `a = 0`), without cancellation.
fn quadratic_roots(a: f64, b: f64, c: f64) -> Vec<f64> {
    if a == 0.0 {
        return if b == 0.0 { Vec::new() } else { vec![-c / b] };
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return Vec::new();
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    if q == 0.0 {
        return vec![0.0];
    }
    vec![q / a, c / q]
}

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

/// [`may_hold`] of four samples inside the window, after a quick rejection of the cells
/// over which neither component changes sign (most cells of a frame).
pub fn may_hold_values(values: [[f64; 2]; 4]) -> bool {
    let changes = |i: usize| {
        let pos = values.iter().all(|r| r[i] > 0.0);
        let neg = values.iter().all(|r| r[i] < 0.0);
        !(pos || neg)
    };
    (changes(0) || changes(1)) && may_hold(values.map(Some))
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

    /// The root of the bilinear interpolant of the corner values nearest the cell's centre,
    /// in the cell's own coordinates `(a, b)` (`(0, 0)` at corner 0, `(1, 1)` at corner 2),
    /// if one lies within `slack` of the cell (`-slack <= a, b <= 1 + slack`). With
    /// `R(a, b) = P + a Q + b (S + a T)`, a root has `P + a Q` parallel to `S + a T`: the
    /// cross product, quadratic in `a`, vanishes, and `b` follows. Where the interpolant
    /// is degenerate (the quadratic vanishes identically) the centre is returned.
    pub fn bilinear_root(&self, slack: f64) -> Option<(f64, f64)> {
        let [r00, r10, r11, r01] = self.values;
        let sub = |x: [f64; 2], y: [f64; 2]| [x[0] - y[0], x[1] - y[1]];
        let cross = |x: [f64; 2], y: [f64; 2]| x[0] * y[1] - x[1] * y[0];
        let (p, q, s) = (r00, sub(r10, r00), sub(r01, r00));
        let t = sub(sub(r11, r10), s);
        let (c2, c1, c0) = (cross(q, t), cross(p, t) + cross(q, s), cross(p, s));
        if !(c0.is_finite() && c1.is_finite() && c2.is_finite()) {
            return None;
        }
        if c2 == 0.0 && c1 == 0.0 {
            return Some((0.5, 0.5));
        }
        let inside = |x: f64| x >= -slack && x <= 1.0 + slack;
        let mut best: Option<(f64, f64)> = None;
        for a in quadratic_roots(c2, c1, c0) {
            // P + a Q + b W = 0 with W = S + a T: b from the projection on W
            let u = [p[0] + a * q[0], p[1] + a * q[1]];
            let w = [s[0] + a * t[0], s[1] + a * t[1]];
            let ww = w[0] * w[0] + w[1] * w[1];
            if ww.is_nan() || ww <= 0.0 {
                continue;
            }
            let b = -(u[0] * w[0] + u[1] * w[1]) / ww;
            let off = |x: f64| (x - 0.5).abs();
            if inside(a)
                && inside(b)
                && best.is_none_or(|(ba, bb)| off(a).max(off(b)) < off(ba).max(off(bb)))
            {
                best = Some((a, b));
            }
        }
        best
    }

    /// The bilinear root ([`Cell::bilinear_root`]) as a Newton seed `(beta, v)`.
    pub fn predicted(&self, ends: Ends, slack: f64) -> Option<(f64, f64)> {
        let (a, b) = self.bilinear_root(slack)?;
        let (beta, dl) = self.lerp(a, b);
        let v = self.v_of(ends, beta, dl);
        (v > 0.0).then_some((beta, v))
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

    /// The bracketing quarters of the cell (residual sampled at the five new points, on the
    /// Carlson lanes with the frame's formulas below `v = BATCH_V`, by [`Shape::at`] above).
    pub fn split(&self, ends: Ends) -> Vec<Cell> {
        // the five new points: the edges' midpoints and the centre
        const NEW: [(usize, usize); 5] = [(1, 0), (0, 1), (1, 1), (2, 1), (1, 2)];
        let grid = NEW.map(|(i, j)| self.lerp(0.5 * i as f64, 0.5 * j as f64));
        let params = grid.map(|(beta, dl)| (beta, self.v_of(ends, beta, dl)));
        // on the Carlson lanes as the frame samples them, or (next to the separatrix)
        // by the shape itself
        let values: Vec<Sample> = if params.iter().all(|p| p.1 < BATCH_V) {
            residuals(self.family, ends, &params)
        } else {
            params
                .iter()
                .map(|&(beta, v)| {
                    let r = Shape::at(self.family, ends, beta, v).ok()?.residual();
                    (r[0].is_finite() && r[1].is_finite()).then_some(r)
                })
                .collect()
        };
        let mut pts = [[None; 3]; 3];
        pts[0][0] = Some((self.corners[0], self.values[0]));
        pts[2][0] = Some((self.corners[1], self.values[1]));
        pts[2][2] = Some((self.corners[2], self.values[2]));
        pts[0][2] = Some((self.corners[3], self.values[3]));
        for (k, &(i, j)) in NEW.iter().enumerate() {
            pts[i][j] = values[k].map(|r| (grid[k], r));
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

#[cfg(test)]
mod tests {
    use super::*;

    fn cell(values: [[f64; 2]; 4]) -> Cell {
        Cell {
            family: Family::NonInflectional,
            corners: [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)],
            values,
        }
    }

    /// The corner values of `r(a, b)` on the unit cell.
    fn sampled(r: impl Fn(f64, f64) -> [f64; 2]) -> Cell {
        cell([r(0.0, 0.0), r(1.0, 0.0), r(1.0, 1.0), r(0.0, 1.0)])
    }

    #[test]
    fn the_bilinear_root_is_exact_for_bilinear_residuals() {
        // affine (T = 0) and bilinear residuals with a known root
        for (a0, b0) in [(0.3, 0.7), (0.05, 0.95), (1.2, 0.4)] {
            let affine =
                sampled(|a, b| [2.0 * (a - a0) + 0.5 * (b - b0), -(a - a0) + 3.0 * (b - b0)]);
            let bilinear =
                sampled(|a, b| [(a - a0) * (1.0 + b), (b - b0) + 0.3 * (a - a0) * (b - b0)]);
            for c in [affine, bilinear] {
                let (a, b) = c.bilinear_root(0.5).unwrap();
                assert!((a - a0).abs() < 1e-14 && (b - b0).abs() < 1e-14, "{a} {b}");
            }
        }
    }

    #[test]
    fn no_bilinear_root_near_the_cell_gives_none() {
        // both components change sign over the corners (the sign pattern brackets), but
        // their zero lines, nearly parallel, cross at (a, b) = (-4.5, 0)
        let c = sampled(|a, b| [b - 0.5 - 0.1 * (a - 0.5), b - 0.6 - 0.12 * (a - 0.5)]);
        assert!(c.brackets());
        assert_eq!(c.bilinear_root(0.5), None);
        let (a, b) = c.bilinear_root(5.0).unwrap();
        assert!((a + 4.5).abs() < 1e-12 && b.abs() < 1e-12, "{a} {b}");
        // a degenerate interpolant (both components proportional): its centre
        let c = sampled(|a, _| [a - 0.5, 2.0 * (a - 0.5)]);
        assert_eq!(c.bilinear_root(0.5), Some((0.5, 0.5)));
    }
}
