//! Domain maps per `p` (paper Sect. 4.1, Figs. `fig_incremdxp06`, `fig_collectiond1`,
//! `fig_collectiond2`): at a fixed `d`, the stable state the strip reaches at each point of
//! the `theta_A - theta_S` plane when the end rotations evolve from `theta_A = theta_S = 0`
//! starting from the buckled shape of curvature sign `p` at `s = 0`, without snapping.
//!
//! The state at a point is the one continued ([`continued`]) from a neighbouring point
//! already reached, provided it is stable, keeps the map's `p` (crossing a continuous grey
//! line flips `p`: the state then belongs to the other map, and the point is white here)
//! and does not jump (its energy changes by no more than the end moments allow over the
//! step). The points are reached in layers from the origin (a breadth-first flood fill):
//! each layer's points are continued in parallel from the points reached before it, each
//! from its first reached neighbour in a fixed order, so the map is the same for any
//! number of threads. Unreached points are white: no stable state of this `p` is reachable
//! there without a snap (blue, green and red in the paper are the reached points with
//! `m = 0, 1, 2`).

use crate::start::buckled_start;
use snaprs_elastica::{continued, Ends, Shape};
use snaprs_stability::{judge, ScanOptions};
use std::fmt;
use std::sync::atomic::{AtomicBool, Ordering};

/// The grid and how each point is judged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DomainOptions {
    /// points along `theta_A` and along `theta_S`
    pub shape: (usize, usize),
    /// `[theta_A lo, theta_A hi, theta_S lo, theta_S hi]` (radians; must contain the origin)
    pub extent: [f64; 4],
    /// largest number of inflection points the state may pass into
    pub m_max: u32,
    pub scan: ScanOptions,
    pub threads: usize,
}

impl Default for DomainOptions {
    fn default() -> Self {
        let two_pi = 2.0 * std::f64::consts::PI;
        DomainOptions {
            shape: (129, 129),
            extent: [-two_pi, two_pi, -two_pi, two_pi],
            m_max: 2,
            scan: ScanOptions::default(),
            threads: 1,
        }
    }
}

/// Why a domain map could not be built.
#[derive(Debug, Clone, PartialEq)]
pub enum DomainMapError {
    /// `d` outside `(0, 1)`: no buckled shape to start from
    Distance(f64),
    /// `p` is not 0 or 1
    P(u8),
    /// the grid is empty, or its extent does not contain the origin or is not finite
    Grid(String),
    /// no stable buckled shape with this `p` at `d`
    Start,
    /// stopped through the cancel flag ([`domain_map_cancellable`])
    Interrupted,
}

impl fmt::Display for DomainMapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DomainMapError::Distance(d) => write!(
                f,
                "d={d} is outside the allowed range (0, 1): the buckled start needs 0 < d < l"
            ),
            DomainMapError::P(p) => write!(f, "p={p} must be 0 or 1"),
            DomainMapError::Grid(why) => write!(f, "{why}"),
            DomainMapError::Start => write!(f, "no stable buckled shape with this p at this d"),
            DomainMapError::Interrupted => write!(f, "interrupted"),
        }
    }
}

impl std::error::Error for DomainMapError {}

/// The map: `states[i * nb + j]` at `(a[i], b[j])` = `(theta_A, theta_S)`, None where no
/// stable state of this `p` is reached; `layer` the flood fill's layer that reached it.
#[derive(Debug, Clone, PartialEq)]
pub struct DomainMap {
    pub d: f64,
    pub p: u8,
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    pub states: Vec<Option<Shape>>,
    pub layer: Vec<u32>,
}

fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if n == 1 {
        return vec![0.5 * (lo + hi)];
    }
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect()
}

/// Whether `next` (at `to`) continues `from` without a jump: the energy changes by at most
/// twice what the end moments do work over the step (`dE = M_l dtheta_l - M_0 dtheta_0`
/// to first order), plus a second-order allowance.
fn no_jump(from: &Shape, next: &Shape) -> bool {
    let (Ok((m0, ml)), Ok(_)) = (from.end_moments(), next.end_moments()) else {
        return false;
    };
    let d0 = (next.ends.theta_0 - from.ends.theta_0).abs();
    let dl = (next.ends.theta_l - from.ends.theta_l).abs();
    let h = d0.max(dl);
    let allowed = 2.0 * (m0.abs() * d0 + ml.abs() * dl) + 10.0 * h * h * (1.0 + from.energy());
    (next.energy() - from.energy()).abs() <= allowed + 1e-9
}

/// The domain map of `p` at `d`.
pub fn domain_map(d: f64, p: u8, opts: DomainOptions) -> Result<DomainMap, DomainMapError> {
    domain_map_cancellable(d, p, opts, &AtomicBool::new(false))
}

/// [`domain_map`], stopped with [`DomainMapError::Interrupted`] once `cancel` is set
/// (checked before each point).
pub fn domain_map_cancellable(
    d: f64,
    p: u8,
    opts: DomainOptions,
    cancel: &AtomicBool,
) -> Result<DomainMap, DomainMapError> {
    check(d, p, &opts)?;
    let (na, nb) = opts.shape;
    let [a0, a1, b0, b1] = opts.extent;
    let (a, b) = (linspace(a0, a1, na), linspace(b0, b1, nb));
    let fill = Flood {
        d,
        p,
        opts,
        a: &a,
        b: &b,
        cancel,
    };
    let start = buckled_start(d, p, opts.scan).ok_or(DomainMapError::Start)?;
    // the grid point nearest the origin, reached from the buckled shape
    let near = |v: &[f64]| {
        (0..v.len())
            .min_by(|&i, &j| v[i].abs().total_cmp(&v[j].abs()))
            .expect("non-empty")
    };
    let k0 = near(&a) * nb + near(&b);
    let mut states: Vec<Option<Shape>> = vec![None; na * nb];
    let mut layer = vec![u32::MAX; na * nb];
    let first = fill
        .ends_at(k0)
        .and_then(|e| continued(&start, e, opts.m_max))
        .filter(|s| s.p() == Ok(p) && judge(s, opts.scan).is_ok_and(|j| j.stable))
        .ok_or(DomainMapError::Start)?;
    states[k0] = Some(first);
    layer[k0] = 0;
    // which neighbour each point was already tried from (bit per direction)
    let mut tried = vec![0u8; na * nb];
    let mut frontier = vec![k0];
    let mut depth = 0u32;
    snaprs_parallel::with_pool(opts.threads, || {
        use snaprs_parallel::rayon_prelude::*;
        while !frontier.is_empty() {
            depth += 1;
            let jobs = fill.jobs(&frontier, &states, &tried);
            let results: Vec<(usize, u8, Option<Shape>)> = jobs
                .par_iter()
                .map(|(q, parents)| fill.reach(*q, parents, &states))
                .collect();
            frontier.clear();
            if cancel.load(Ordering::Relaxed) {
                return;
            }
            for (q, mask, s) in results {
                tried[q] |= mask;
                if s.is_some() {
                    states[q] = s;
                    layer[q] = depth;
                    frontier.push(q);
                }
            }
        }
    });
    if cancel.load(Ordering::Relaxed) {
        return Err(DomainMapError::Interrupted);
    }
    Ok(DomainMap {
        d,
        p,
        a,
        b,
        states,
        layer,
    })
}

/// The arguments of [`domain_map`] checked.
fn check(d: f64, p: u8, opts: &DomainOptions) -> Result<(), DomainMapError> {
    if !(d > 0.0 && d < 1.0) {
        return Err(DomainMapError::Distance(d));
    }
    if p > 1 {
        return Err(DomainMapError::P(p));
    }
    let (na, nb) = opts.shape;
    let [a0, a1, b0, b1] = opts.extent;
    if na == 0 || nb == 0 {
        return Err(DomainMapError::Grid(
            "shape must have at least one point per axis".into(),
        ));
    }
    let contains_origin = a0 <= 0.0 && 0.0 <= a1 && b0 <= 0.0 && 0.0 <= b1;
    if !(opts.extent.iter().all(|x| x.is_finite()) && contains_origin) {
        return Err(DomainMapError::Grid(format!(
            "extent {:?} must be finite and contain theta_A = theta_S = 0",
            opts.extent
        )));
    }
    Ok(())
}

/// The flood fill of one map: the grid `(a[i], b[j])` (point `k = i * nb + j`) at `d`.
struct Flood<'a> {
    d: f64,
    p: u8,
    opts: DomainOptions,
    a: &'a [f64],
    b: &'a [f64],
    cancel: &'a AtomicBool,
}

impl Flood<'_> {
    /// The end conditions at point `k`.
    fn ends_at(&self, k: usize) -> Option<Ends> {
        let nb = self.b.len();
        Ends::from_as(self.d, self.a[k / nb], self.b[k % nb]).ok()
    }

    /// The four neighbours of point `k` (by direction: `-a`, `+a`, `-b`, `+b`).
    fn neighbours(&self, k: usize) -> [Option<usize>; 4] {
        let (na, nb) = (self.a.len(), self.b.len());
        let (i, j) = (k / nb, k % nb);
        [
            (i > 0).then(|| k - nb),
            (i + 1 < na).then(|| k + nb),
            (j > 0).then(|| k - 1),
            (j + 1 < nb).then(|| k + 1),
        ]
    }

    /// The next layer's points, each with its reached neighbours not tried yet (direction,
    /// point), in a fixed order.
    fn jobs(
        &self,
        frontier: &[usize],
        states: &[Option<Shape>],
        tried: &[u8],
    ) -> Vec<(usize, Vec<(usize, usize)>)> {
        let mut candidates: Vec<usize> = frontier
            .iter()
            .flat_map(|&k| self.neighbours(k))
            .flatten()
            .filter(|&q| states[q].is_none())
            .collect();
        candidates.sort_unstable();
        candidates.dedup();
        // each candidate from its reached neighbours not tried yet, in a fixed order
        candidates
            .into_iter()
            .map(|q| {
                let parents = self
                    .neighbours(q)
                    .into_iter()
                    .enumerate()
                    .filter_map(|(dir, n)| n.map(|n| (dir, n)))
                    .filter(|&(dir, n)| states[n].is_some() && tried[q] & (1 << dir) == 0)
                    .collect();
                (q, parents)
            })
            .collect()
    }

    /// Point `q` continued from its `parents` in turn: `(q, the directions tried, the
    /// first stable state of this p reached without a jump)`.
    fn reach(
        &self,
        q: usize,
        parents: &[(usize, usize)],
        states: &[Option<Shape>],
    ) -> (usize, u8, Option<Shape>) {
        let (p, opts) = (self.p, self.opts);
        if self.cancel.load(Ordering::Relaxed) {
            return (q, 0, None);
        }
        let mut mask = 0u8;
        let Some(ends) = self.ends_at(q) else {
            return (q, 0xff, None);
        };
        for &(dir, n) in parents {
            mask |= 1 << dir;
            let from = states[n].as_ref().expect("reached");
            let next = continued(from, ends, opts.m_max).filter(|s| {
                s.p() == Ok(p) && no_jump(from, s) && judge(s, opts.scan).is_ok_and(|j| j.stable)
            });
            if next.is_some() {
                return (q, mask, next);
            }
        }
        (q, mask, None)
    }
}
