//! Self-contact of one elastica (paper Sect. 3.4, Fig. `fig_selfcomp`): the least distance
//! between non-neighbouring parts of the centreline `(x(s), y(s))` (eqns `X1X2`, `ABAB`) and,
//! where the strip touches or crosses itself, the contact pair `s1 < s2` with
//! `x(s1) = x(s2)`, `y(s1) = y(s2)` (the paper's condition of first self-contact).
//!
//! What counts (see [`Shape::self_contact`]): the *contact pairs* are the local minima of
//! `D(s1, s2) = |r(s1) - r(s2)|^2` over the triangle `0 <= s1 < s2 <= 1` other than the
//! trivial valley `s1 = s2`. Such a minimum is non-neighbouring by construction: inside the
//! triangle it has `t(s1) = +-t(s2)` (the chord normal to both tangents) or `D = 0` (a
//! crossing closes a loop), on an edge (`s1 = 0` or `s2 = 1`) the chord is normal to the
//! other tangent; either way the tangent turns, in total variation, by at least `pi/2`
//! between `s1` and `s2` (`pi` inside), so that `s2 - s1 >= pi / (2 kappa_max)` with
//! `kappa_max = max |theta'|` (`<= 2 gamma` for the elastica): the neighbours of a point,
//! however close, are never a pair. With a `thickness` `h` the strip touches where a pair is
//! at most `h` apart. A pair of arc `s2 - s1` of the order of `h` would need the strip bent
//! to a radius of the order of `h` (`1 / kappa_max <= 2 (s2 - s1) / pi`), where its faces
//! meet in any case (a half-turn of radius `h / 2` brings the legs' centrelines `h` apart):
//! so the pairs do not depend on `h`, only the verdict does, and a thicker strip touches
//! wherever a thinner one does.
//!
//! How: the centreline is sampled at `N` points (`N = max(256, 8 gamma l)`, at most 4096:
//! the shapes vary on the scale `1 / gamma`), every sampled local minimum of `D` away from
//! the diagonal is a seed, refined by a projected Newton descent of `D / 2` in the box
//! (closed-form gradient and Hessian from the tangent `(cos theta, sin theta)` and the
//! curvature `theta'`) to the `1e-10` the fields carry; refinements that slide into the
//! valley `s1 = s2` (turning below `pi/4` between them) are dropped. Where several lobes
//! nearly coincide (a periodic shape of many inflections at a small `d`), the valleys of
//! `D` along them are flat below the sampling and not every crossing in them is seeded:
//! `touching` and the least distance hold, `pairs` may then miss some of the crossings.

use super::{Shape, ShapeError};
use std::f64::consts::PI;

/// One contact pair: a non-trivial local minimum of the distance between two points of the
/// centreline, `s1 < s2` (arc lengths in `l`), `distance` in `l` (0 where it crosses itself).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPair {
    pub s1: f64,
    pub s2: f64,
    pub distance: f64,
}

/// The self-contact of an elastica ([`Shape::self_contact`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SelfContact {
    /// the pair of least distance (NaN where there is none)
    pub s1: f64,
    pub s2: f64,
    /// the least distance between non-neighbouring parts (`l`; `+inf` where no part of the
    /// strip comes back towards another: no contact pair)
    pub distance: f64,
    /// `distance <= thickness` (within [`TOUCH`])
    pub touching: bool,
    /// every contact pair found, by distance
    pub pairs: Vec<ContactPair>,
}

/// Distances within this of the thickness count as touching (`l`): the resolution of the
/// fields `x(s)`, `y(s)` and of the refinement.
pub const TOUCH: f64 = 1e-12;

/// The least turning of the tangent (total variation, radians) between the two points of
/// a contact pair the refinement accepts (a genuine one has at least `pi/2`).
const MIN_TURN: f64 = PI / 4.0;

/// `D / 2` at a pair, its gradient and Hessian in `(s1, s2)`.
type Quadratic = (f64, [f64; 2], [[f64; 2]; 2]);

/// One point of the centreline: rotation, position, unit tangent and curvature.
#[derive(Clone, Copy)]
struct Point {
    theta: f64,
    r: [f64; 2],
    t: [f64; 2],
    kappa: f64,
}

impl Shape {
    fn contact_point(&self, s: f64) -> Result<Point, ShapeError> {
        let (x, y) = self.xy(s)?;
        let th = self.theta(s)?;
        let (st, ct) = th.sin_cos();
        Ok(Point {
            theta: th,
            r: [x, y],
            t: [ct, st],
            kappa: self.curvature(s)?,
        })
    }

    /// The self-contact of the centreline (paper Sect. 3.4): every contact pair (the
    /// non-trivial local minima of the distance between two of its points, see the module
    /// notes for which pairs count), the least `distance` and its pair `s1 < s2`, and
    /// `touching` where that is at most `thickness` (`l`, `>= 0`; 0: the centreline
    /// itself, touching where it touches or crosses itself; the pairs do not depend on it).
    /// Of pairs at equal distance (crossings: all 0) the one with the smaller `s2 - s1`
    /// (the innermost loop) is reported.
    pub fn self_contact(&self, thickness: f64) -> Result<SelfContact, ShapeError> {
        let h = if thickness.is_finite() {
            thickness.max(0.0)
        } else {
            0.0
        };
        let n = ((8.0 * self.gamma_l()).ceil() as usize).clamp(256, 4096);
        let pts: Vec<Point> = (0..n)
            .map(|i| self.contact_point(i as f64 / (n - 1) as f64))
            .collect::<Result<_, _>>()?;
        // total variation of theta from the start to each sample
        let mut tv = vec![0.0; n];
        for i in 1..n {
            tv[i] = tv[i - 1] + (pts[i].theta - pts[i - 1].theta).abs();
        }
        let turn = |s1: f64, s2: f64| -> f64 {
            let idx = |s: f64| ((s * (n - 1) as f64).round() as usize).min(n - 1);
            tv[idx(s2)] - tv[idx(s1)]
        };
        let mut pairs: Vec<ContactPair> = Vec::new();
        for (i, j) in grid_minima(&pts) {
            let (s1, s2) = (i as f64 / (n - 1) as f64, j as f64 / (n - 1) as f64);
            let Some(p) = self.refine(s1, s2)? else {
                continue;
            };
            if turn(p.s1, p.s2) < MIN_TURN {
                continue;
            }
            if pairs
                .iter()
                .all(|q| (q.s1 - p.s1).abs() > 1e-7 || (q.s2 - p.s2).abs() > 1e-7)
            {
                pairs.push(p);
            }
        }
        pairs.sort_by(|a, b| {
            let tie = (a.distance - b.distance).abs() <= TOUCH;
            if tie {
                (a.s2 - a.s1)
                    .total_cmp(&(b.s2 - b.s1))
                    .then(a.s1.total_cmp(&b.s1))
            } else {
                a.distance.total_cmp(&b.distance)
            }
        });
        Ok(match pairs.first() {
            Some(&best) => SelfContact {
                s1: best.s1,
                s2: best.s2,
                distance: best.distance,
                touching: best.distance <= h + TOUCH,
                pairs,
            },
            None => SelfContact {
                s1: f64::NAN,
                s2: f64::NAN,
                distance: f64::INFINITY,
                touching: false,
                pairs,
            },
        })
    }

    /// Whether the centreline touches itself at `thickness`: [`Shape::self_contact`]'s
    /// `touching`, decided first on a coarse sampling, which settles "no" in most states
    /// at a few percent of the cost (what `follow` asks at every step).
    ///
    /// The sampling `r_0 .. r_{n-1}`, `n >= 64`, step `h = 1/(n-1)`, is refined until the
    /// sampled rotation turns by at most 1/2 rad a step. A pair at distance `<= thickness`
    /// then has a sampled pair `(i, j)` within `h/2` of it in each coordinate, so that
    /// `|r_i - r_j| <= h + thickness` (`|r'| = 1`), and `j >= i + 2` (a contact pair needs
    /// the tangent to turn by `pi/2`, which takes more than two steps). Where no such
    /// sampled pair exists the strip does not touch; else the full
    /// [`Shape::self_contact`] decides.
    pub fn touches(&self, thickness: f64) -> Result<bool, ShapeError> {
        let h = if thickness.is_finite() {
            thickness.max(0.0)
        } else {
            0.0
        };
        let mut n = ((4.0 * self.gamma_l()).ceil() as usize + 1).clamp(64, 4096);
        let pts = loop {
            let mut pts = Vec::with_capacity(n);
            let mut fine = true;
            let mut last = f64::NAN;
            for i in 0..n {
                let s = i as f64 / (n - 1) as f64;
                let th = self.theta(s)?;
                if (th - last).abs() > 0.5 {
                    fine = false;
                    break;
                }
                last = th;
                pts.push(self.xy(s)?);
            }
            if fine {
                break pts;
            }
            if n >= 4096 {
                return Ok(self.self_contact(h)?.touching);
            }
            n = (2 * n).min(4096);
        };
        let step = 1.0 / (n - 1) as f64;
        let reach = (step + h + TOUCH).powi(2);
        for i in 0..n {
            let a = pts[i];
            for b in &pts[(i + 2).min(n)..] {
                if (a.0 - b.0).powi(2) + (a.1 - b.1).powi(2) <= reach {
                    return Ok(self.self_contact(h)?.touching);
                }
            }
        }
        Ok(false)
    }

    /// A local minimum of `D / 2 = |r(s1) - r(s2)|^2 / 2` in the box `0 <= s1, s2 <= 1`
    /// from `(s1, s2)`: projected Newton (the Hessian where positive definite, else the
    /// gradient), a backtracking line search on `D`, the bounds active where the gradient
    /// pushes against them. None where it lands in the valley `s1 = s2`.
    fn refine(&self, mut s1: f64, mut s2: f64) -> Result<Option<ContactPair>, ShapeError> {
        let eval = |s1: f64, s2: f64| -> Result<Quadratic, ShapeError> {
            let (a, b) = (self.contact_point(s1)?, self.contact_point(s2)?);
            let w = [a.r[0] - b.r[0], a.r[1] - b.r[1]];
            let dot = |u: [f64; 2], v: [f64; 2]| u[0] * v[0] + u[1] * v[1];
            let normal = |t: [f64; 2]| [-t[1], t[0]];
            let f = 0.5 * dot(w, w);
            let g = [dot(w, a.t), -dot(w, b.t)];
            let c = dot(a.t, b.t);
            let hm = [
                [1.0 + a.kappa * dot(w, normal(a.t)), -c],
                [-c, 1.0 - b.kappa * dot(w, normal(b.t))],
            ];
            Ok((f, g, hm))
        };
        let (mut f, mut g, mut hm) = eval(s1, s2)?;
        for _ in 0..100 {
            let free = [!(s1 <= 0.0 && g[0] > 0.0), !(s2 >= 1.0 && g[1] < 0.0)];
            let dx = match free {
                [true, true] => {
                    let det = hm[0][0] * hm[1][1] - hm[0][1] * hm[1][0];
                    if hm[0][0] > 0.0 && det > 0.0 {
                        [
                            -(hm[1][1] * g[0] - hm[0][1] * g[1]) / det,
                            -(hm[0][0] * g[1] - hm[1][0] * g[0]) / det,
                        ]
                    } else {
                        [-g[0], -g[1]]
                    }
                }
                [true, false] => [
                    if hm[0][0] > 0.0 {
                        -g[0] / hm[0][0]
                    } else {
                        -g[0]
                    },
                    0.0,
                ],
                [false, true] => [
                    0.0,
                    if hm[1][1] > 0.0 {
                        -g[1] / hm[1][1]
                    } else {
                        -g[1]
                    },
                ],
                [false, false] => break,
            };
            if dx[0].abs().max(dx[1].abs()) < 1e-15 {
                break;
            }
            let mut alpha = 1.0;
            let mut next = None;
            for _ in 0..50 {
                let (n1, n2) = (
                    (s1 + alpha * dx[0]).clamp(0.0, 1.0),
                    (s2 + alpha * dx[1]).clamp(0.0, 1.0),
                );
                let e = eval(n1, n2)?;
                if e.0 < f || (e.0 == f && e.0 == 0.0) {
                    next = Some((n1, n2, e));
                    break;
                }
                alpha *= 0.5;
            }
            let Some((n1, n2, e)) = next else { break };
            let moved = (n1 - s1).abs().max((n2 - s2).abs());
            (s1, s2) = (n1, n2);
            (f, g, hm) = e;
            if moved < 1e-14 || f == 0.0 {
                break;
            }
        }
        if s2 - s1 < 1e-9 {
            return Ok(None);
        }
        Ok(Some(ContactPair {
            s1,
            s2,
            distance: (2.0 * f).sqrt(),
        }))
    }
}

/// The sampled local minima `(i, j)`, `i < j`, of `D_ij = |r_i - r_j|^2` (each at most
/// equal to its eight neighbours in the triangle, the diagonal `D_ii = 0` among them, so
/// that no seed lies next to it); rows computed three at a time.
fn grid_minima(pts: &[Point]) -> Vec<(usize, usize)> {
    let n = pts.len();
    let d2 = |i: usize, j: usize| {
        let (a, b) = (pts[i].r, pts[j].r);
        (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
    };
    // D of row i at every column (the lower triangle mirrored: D is symmetric)
    let row = |i: usize| -> Vec<f64> { (0..n).map(|j| d2(i, j)).collect() };
    let mut out = Vec::new();
    let mut prev: Option<Vec<f64>> = None;
    let mut cur = row(0);
    for i in 0..n {
        let next = (i + 1 < n).then(|| row(i + 1));
        for j in (i + 2)..n {
            let v = cur[j];
            let mut min = true;
            'nb: for (di, r) in [(-1i32, prev.as_ref()), (0, Some(&cur)), (1, next.as_ref())] {
                let Some(r) = r else { continue };
                for dj in -1i32..=1 {
                    if di == 0 && dj == 0 {
                        continue;
                    }
                    let jj = j as i64 + i64::from(dj);
                    if jj < 0 || jj >= n as i64 {
                        continue;
                    }
                    if r[jj as usize] < v {
                        min = false;
                        break 'nb;
                    }
                }
            }
            if min {
                out.push((i, j));
            }
        }
        prev = Some(cur);
        cur = next.unwrap_or_default();
    }
    out
}
