//! The stable equilibria at one end condition (Cazzolli & Dal Corso 2019, Sect. 4): every
//! equilibrium ([`snaprs_elastica::equilibria_framed`]), each judged
//! ([`snaprs_stability::judge`], through [`snaprs_stability::stable_equilibria_framed`]); or, inside a cell of the map where the
//! corners agree, the stable states of a neighbouring point continued by Newton and judged
//! again.

use snaprs_elastica::{continued, energy_and_moments, Ends, Family, Frame, Resolution, Shape};
pub use snaprs_stability::StableState;
use snaprs_stability::{
    stable_among, stable_equilibria_framed, ScanOptions, StableStates, VerdictBy,
};

/// Flags of a map point ([`Point::flags`]).
pub mod flags {
    /// The stable states were continued from a neighbouring point of the map (whose
    /// cell corners all have the same stable families), not enumerated afresh.
    pub const WARM: u8 = 1;
    /// A stable state rests on the critical case (a root of `det A` at `zeta = 1`, decided
    /// by the higher-order variations): the point lies on a stability boundary.
    pub const CRITICAL: u8 = 2;
    /// An equilibrium could not be judged (a load beyond the resolved range, `gamma l >
    /// 1024`): it is not counted, so the count may be low.
    pub const UNRESOLVED: u8 = 4;
    /// No stable state was found at `0 < d < l`, where the energy has a minimiser, and
    /// every equilibrium found was judged ([`UNRESOLVED`] not set: an unjudged one may be
    /// the minimiser): the enumerator missed a root, or the verdict on the minimiser is
    /// wrong. The misses within ~1e-4 of where the grey lines of the two ends meet at
    /// `theta_A = +-pi` (the loop hinged at both ends, at the kink of its window's edge)
    /// are fixed (`snaprs_elastica::corner`), and so are `theta_A = theta_S = +-pi` at
    /// `d >= 0.9` (the loop centred between straight tails: found by
    /// `snaprs_elastica::tails`, judged by its slide, `snaprs_stability::slide`).
    pub const MISSED: u8 = 8;
}

/// The stable states at one end condition, sorted by family and energy.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    pub states: Vec<StableState>,
    /// [`flags`]
    pub flags: u8,
}

impl Point {
    /// The families of the stable states, in order: what the regions of a map are told
    /// apart by (their number and their `(m, p)`).
    pub fn signature(&self) -> Vec<Family> {
        self.states.iter().map(|s| s.shape.family).collect()
    }

    /// No state, flagged [`flags::UNRESOLVED`]: a point that could not be evaluated.
    pub fn unresolved() -> Point {
        Point {
            states: Vec::new(),
            flags: flags::UNRESOLVED,
        }
    }

    /// No flag other than [`flags::WARM`]: nothing next to a stability boundary, nothing
    /// unjudged or missed.
    pub fn clean(&self) -> bool {
        self.flags & !flags::WARM == 0
    }
}

/// How a point is evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointOptions {
    /// largest number of inflection points enumerated (only `m <= 2` can be stable)
    pub m_max: u32,
    /// the enumerator's sampling of each family's window
    pub resolution: Resolution,
    /// the stability scan
    pub scan: ScanOptions,
}

impl Default for PointOptions {
    fn default() -> Self {
        PointOptions {
            m_max: 2,
            resolution: snaprs_elastica::bracket::RESOLUTION,
            scan: ScanOptions::default(),
        }
    }
}

fn sort(states: &mut [StableState]) {
    states.sort_by(|a, b| {
        a.shape
            .family
            .cmp(&b.shape.family)
            .then(a.shape.energy().total_cmp(&b.shape.energy()))
    });
}

/// The maps judge by [`snaprs_stability::judge`] ([`VerdictBy::Judge`]).
const VERDICT: VerdictBy = VerdictBy::Judge;

/// The point of the stable states `found`: sorted, flagged [`flags::CRITICAL`] if one
/// rests on the critical case, [`flags::UNRESOLVED`] if an equilibrium could not be judged.
fn point_of(found: StableStates) -> Point {
    let mut states = found.states;
    let mut fl = 0;
    if states.iter().any(|s| s.critical) {
        fl |= flags::CRITICAL;
    }
    if found.error.is_some() {
        fl |= flags::UNRESOLVED;
    }
    sort(&mut states);
    Point { states, flags: fl }
}

/// Every stable equilibrium at `ends`: all equilibria with `m <= m_max`, each judged.
pub fn cold(ends: Ends, opts: &PointOptions) -> Point {
    cold_framed(ends, &frame(ends.d, ends.theta_s(), opts), opts)
}

/// The enumerator's `theta_A`-independent samples for end distance `d` and `theta_S`.
pub fn frame(d: f64, theta_s: f64, opts: &PointOptions) -> Frame {
    Frame::new(d, theta_s, opts.m_max, opts.resolution)
}

/// [`cold`] on the samples of `frame` (built by [`frame`] for this `d` and, up to
/// rounding, this `theta_S`).
pub fn cold_framed(ends: Ends, frame: &Frame, opts: &PointOptions) -> Point {
    let mut p = point_of(stable_equilibria_framed(ends, frame, opts.scan, VERDICT));
    if p.states.is_empty()
        && p.flags & flags::UNRESOLVED == 0
        && ends.d > 0.0
        && ends.d < 1.0
        && opts.m_max >= 2
    {
        p.flags |= flags::MISSED;
    }
    p
}

/// Two equilibria are the same when energy and end moments agree to this (as the
/// enumerator's deduplication).
const SAME: f64 = 1e-9;

fn same(a: &Shape, b: &Shape) -> bool {
    let (ka, kb) = (energy_and_moments(a), energy_and_moments(b));
    ka.iter()
        .zip(kb)
        .all(|(x, y)| (x - y).abs() <= SAME * (1.0 + x.abs().max(y.abs())))
}

/// The stable states of `from` continued to `ends` ([`continued`]), each judged again;
/// `None` unless every one converges, stays stable and distinct, and no flag is raised:
/// then the caller enumerates afresh ([`cold`]).
pub fn warm(ends: Ends, from: &Point, opts: &PointOptions) -> Option<Point> {
    let mut shapes: Vec<Shape> = Vec::with_capacity(from.states.len());
    for s in &from.states {
        let sh = continued(&s.shape, ends, opts.m_max)?;
        if shapes.iter().any(|o| same(o, &sh)) {
            return None;
        }
        shapes.push(sh);
    }
    let mut p = point_of(stable_among(shapes, opts.scan, VERDICT));
    if p.states.len() != from.states.len() || p.flags != 0 {
        return None;
    }
    p.flags = flags::WARM;
    Some(p)
}

/// Whether the stable states of `a` continue ([`continued`]) one to one onto those of `b`
/// (at `b`'s end conditions): the same states, whatever their `m` (a grey line may lie
/// between them), none appearing or disappearing.
pub fn continues_onto(a: &Point, b: &Point, ends_b: Ends, m_max: u32) -> bool {
    if a.states.len() != b.states.len() {
        return false;
    }
    let mut used = vec![false; b.states.len()];
    for s in &a.states {
        let Some(sh) = continued(&s.shape, ends_b, m_max) else {
            return false;
        };
        match b
            .states
            .iter()
            .enumerate()
            .position(|(k, t)| !used[k] && same(&t.shape, &sh))
        {
            Some(k) => used[k] = true,
            None => return false,
        }
    }
    true
}
