//! A map: the stable states at every point of a grid of end rotations at fixed `d`,
//! computed in independent tiles of cells.
//!
//! The grid is cut into cells of `coarse x coarse` points. A cell's four corners are
//! enumerated afresh ([`point::cold`]); where they hold the same stable states (the first
//! corner's continue one to one onto each other corner's, also across a grey line where
//! their `m` changes; none critical or unjudged) the cell's other points continue the
//! states of their nearest corner by Newton ([`point::warm`]), each judged again and
//! enumerated afresh wherever that fails; where the corners differ the cell is halved in
//! each direction and each half treated the same way, down to single points. So the
//! enumeration runs only along the region boundaries and on a lattice, and every point's
//! result depends only on the point and its cell (a pure function of the lattice): the
//! map is bitwise the same for any tile size and thread count. `coarse = 1` enumerates
//! every point.
//!
//! What continuation can miss: a stable state that exists at none of a cell's four corners
//! (a region narrower than a cell with its boundary nowhere on the corners).
//! `coarse = 1` never misses one.

use crate::point::{self, Point, PointOptions};
use snaprs_elastica::{Ends, EndsError, Frame};
use std::collections::HashMap;
use std::ops::Range;

/// The plane of end rotations the map spans.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plane {
    /// first axis `theta_0`, second `theta_l`
    Theta0Thetal,
    /// first axis `theta_A`, second `theta_S` (eqn `thetasymeasym`)
    ThetaAThetaS,
}

/// The points of a map: `d` and the two axes (radians).
#[derive(Debug, Clone, PartialEq)]
pub struct MapGrid {
    pub d: f64,
    pub plane: Plane,
    pub a: Vec<f64>,
    pub b: Vec<f64>,
}

impl MapGrid {
    /// The end conditions at point `(i, j)`.
    pub fn ends(&self, i: usize, j: usize) -> Result<Ends, EndsError> {
        let (a, b) = (self.a[i], self.b[j]);
        match self.plane {
            Plane::Theta0Thetal => Ends::new(self.d, a, b),
            Plane::ThetaAThetaS => Ends::from_as(self.d, a, b),
        }
    }
}

/// Everything that defines a map's values.
#[derive(Debug, Clone, PartialEq)]
pub struct MapSpec {
    pub grid: MapGrid,
    pub opts: PointOptions,
    /// cell size in points (`1`: every point enumerated)
    pub coarse: usize,
}

/// Cells along an axis of `n` points.
pub fn cells(n: usize, coarse: usize) -> usize {
    if n <= 1 {
        1
    } else {
        (n - 1).div_ceil(coarse.max(1))
    }
}

/// The points cell `c` owns along an axis of `n` points: `[c s, (c+1) s)`, the last cell
/// up to and including `n - 1`; and its corner indices.
fn owned(c: usize, n: usize, coarse: usize) -> (Range<usize>, usize, usize) {
    let s = coarse.max(1);
    let last = c + 1 >= cells(n, s);
    let lo = c * s;
    let hi = ((c + 1) * s).min(n.saturating_sub(1));
    let end = if last { n } else { hi };
    (lo..end, lo, hi)
}

/// A block of cells `[ci.0, ci.1) x [cj.0, cj.1)`: the unit of parallel (or distributed)
/// work.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Tile {
    pub ci: (usize, usize),
    pub cj: (usize, usize),
}

/// The tiles of `tile x tile` cells covering the grid, in row-major order.
pub fn tiles(spec: &MapSpec, tile: usize) -> Vec<Tile> {
    tiling(spec.grid.a.len(), spec.grid.b.len(), spec.coarse, tile)
}

/// [`tiles`] of a grid of `na x nb` points with cells of `coarse` points.
pub fn tiling(na: usize, nb: usize, coarse: usize, tile: usize) -> Vec<Tile> {
    let t = tile.max(1);
    let (ca, cb) = (cells(na, coarse), cells(nb, coarse));
    let mut out = Vec::new();
    for i in (0..ca).step_by(t) {
        for j in (0..cb).step_by(t) {
            out.push(Tile {
                ci: (i, (i + t).min(ca)),
                cj: (j, (j + t).min(cb)),
            });
        }
    }
    out
}

/// The values of a tile: the points it owns, `rows x cols` from `(i0, j0)`, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct TileResult {
    pub i0: usize,
    pub j0: usize,
    pub rows: usize,
    pub cols: usize,
    pub points: Vec<Point>,
}

struct TileRun<'a> {
    spec: &'a MapSpec,
    /// enumerated points (corners are shared by up to four cells)
    memo: HashMap<(usize, usize), Point>,
    out: HashMap<(usize, usize), Point>,
    /// the enumerator's samples per `theta_S` (a pure function of it: sharing them changes
    /// no bit of a point's result)
    frames: HashMap<u64, Frame>,
}

impl TileRun<'_> {
    fn cold(&mut self, i: usize, j: usize) -> Point {
        if let Some(p) = self.memo.get(&(i, j)) {
            return p.clone();
        }
        let p = match self.spec.grid.ends(i, j) {
            Ok(e) => {
                // the samples shared by every point of the same theta_S: the grid's own
                // value in the theta_A - theta_S plane, the ends' otherwise
                let ts = match self.spec.grid.plane {
                    Plane::ThetaAThetaS => self.spec.grid.b[j],
                    Plane::Theta0Thetal => e.theta_s(),
                };
                let (d, opts) = (self.spec.grid.d, &self.spec.opts);
                let frame = self
                    .frames
                    .entry(ts.to_bits())
                    .or_insert_with(|| point::frame(d, ts, opts));
                point::cold_framed(e, frame, opts)
            }
            // the axes are checked by the caller; an invalid point has no states
            Err(_) => Point::unresolved(),
        };
        self.memo.insert((i, j), p.clone());
        p
    }

    /// A (sub)cell with corners `lo..=hi` on each axis, owning the points of the ranges
    /// `ri` (first axis) and `rj` (second).
    fn cell(
        &mut self,
        (ri, lo_i, hi_i): (Range<usize>, usize, usize),
        cj: (Range<usize>, usize, usize),
    ) {
        let (rj, lo_j, hi_j) = cj.clone();
        if hi_i - lo_i <= 1 && hi_j - lo_j <= 1 {
            for i in ri {
                for j in rj.clone() {
                    let p = self.cold(i, j);
                    self.out.insert((i, j), p);
                }
            }
            return;
        }
        let corners = [(lo_i, lo_j), (hi_i, lo_j), (hi_i, hi_j), (lo_i, hi_j)];
        let values: Vec<Point> = corners.iter().map(|&(i, j)| self.cold(i, j)).collect();
        let uniform = self.uniform(&corners, &values);
        if uniform {
            for i in ri {
                for j in rj.clone() {
                    let p = match corners.iter().position(|&c| c == (i, j)) {
                        Some(k) => values[k].clone(),
                        None => self.warm(i, j, &corners, &values),
                    };
                    self.out.insert((i, j), p);
                }
            }
            return;
        }
        let halves = |r: Range<usize>, lo: usize, hi: usize| {
            if hi - lo >= 2 {
                let mid = (lo + hi) / 2;
                vec![(r.start..mid, lo, mid), (mid..r.end, mid, hi)]
            } else {
                vec![(r, lo, hi)]
            }
        };
        for hi_part in halves(ri, lo_i, hi_i) {
            for hj_part in halves(rj.clone(), lo_j, hi_j) {
                self.cell(hi_part.clone(), hj_part);
            }
        }
    }

    /// The corners hold the same stable states: all clean, and the first corner's states
    /// continue one to one onto each other corner's (across a grey line too, where their
    /// `m` changes: only where a state appears, disappears or loses stability is the cell
    /// halved).
    fn uniform(&self, corners: &[(usize, usize); 4], values: &[Point]) -> bool {
        if !values.iter().all(Point::clean) {
            return false;
        }
        let n = values[0].states.len();
        if values.iter().any(|p| p.states.len() != n) {
            return false;
        }
        (1..4).all(|k| {
            let (i, j) = corners[k];
            self.spec.grid.ends(i, j).is_ok_and(|e| {
                point::continues_onto(&values[0], &values[k], e, self.spec.opts.m_max)
            })
        })
    }

    /// Point `(i, j)` from its nearest corner's states (ties: the first corner), or
    /// enumerated afresh where the continuation fails.
    fn warm(
        &mut self,
        i: usize,
        j: usize,
        corners: &[(usize, usize); 4],
        values: &[Point],
    ) -> Point {
        let key = |k: usize| {
            let (di, dj) = (i.abs_diff(corners[k].0), j.abs_diff(corners[k].1));
            (di.max(dj), di + dj, k)
        };
        let k = (0..4).min_by_key(|&k| key(k)).unwrap_or(0);
        let warmed = self
            .spec
            .grid
            .ends(i, j)
            .ok()
            .and_then(|e| point::warm(e, &values[k], &self.spec.opts));
        warmed.unwrap_or_else(|| self.cold(i, j))
    }
}

/// Evaluates one tile.
pub fn run_tile(spec: &MapSpec, tile: Tile) -> TileResult {
    let (na, nb) = (spec.grid.a.len(), spec.grid.b.len());
    let mut run = TileRun {
        spec,
        memo: HashMap::new(),
        out: HashMap::new(),
        frames: HashMap::new(),
    };
    let (mut i0, mut i1, mut j0, mut j1) = (usize::MAX, 0, usize::MAX, 0);
    for ci in tile.ci.0..tile.ci.1 {
        for cj in tile.cj.0..tile.cj.1 {
            let oi = owned(ci, na, spec.coarse);
            let oj = owned(cj, nb, spec.coarse);
            i0 = i0.min(oi.0.start);
            i1 = i1.max(oi.0.end);
            j0 = j0.min(oj.0.start);
            j1 = j1.max(oj.0.end);
            run.cell(oi, oj);
        }
    }
    if i1 <= i0 || j1 <= j0 {
        return TileResult {
            i0: 0,
            j0: 0,
            rows: 0,
            cols: 0,
            points: Vec::new(),
        };
    }
    let mut points = Vec::with_capacity((i1 - i0) * (j1 - j0));
    for i in i0..i1 {
        for j in j0..j1 {
            points.push(run.out.remove(&(i, j)).unwrap_or(Point::unresolved()));
        }
    }
    TileResult {
        i0,
        j0,
        rows: i1 - i0,
        cols: j1 - j0,
        points,
    }
}

/// The whole map, row-major `a.len() x b.len()`, on `threads` threads (tiles of `tile x
/// tile` cells in parallel); bitwise the same for any `tile` and `threads`.
pub fn run_map(spec: &MapSpec, tile: usize, threads: usize) -> Vec<Point> {
    let ts = tiles(spec, tile);
    let results: Vec<TileResult> = snaprs_parallel::with_pool(threads, || {
        use snaprs_parallel::rayon_prelude::*;
        ts.par_iter().map(|&t| run_tile(spec, t)).collect()
    });
    assemble(spec, &results)
}

/// Tiles' values put in place, row-major.
pub fn assemble(spec: &MapSpec, results: &[TileResult]) -> Vec<Point> {
    let nb = spec.grid.b.len();
    let mut out = vec![Point::unresolved(); spec.grid.a.len() * nb];
    for r in results {
        for (k, p) in r.points.iter().enumerate() {
            let (i, j) = (r.i0 + k / r.cols, r.j0 + k % r.cols);
            out[i * nb + j] = p.clone();
        }
    }
    out
}
