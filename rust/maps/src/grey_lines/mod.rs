//! The grey lines of the maps of stable states (Cazzolli & Dal Corso 2019, Sect. 4, Fig.
//! `fig_map06abs`): at a fixed end distance `d`, the curves of the `(theta_A, theta_S)`
//! plane (eqn `thetasymeasym`) along which an equilibrium has null moment (null curvature)
//! at one end, i.e. the clamped-hinged strip. There an inflection point passes through
//! that end and the number `m` of interior inflection points of the state changes.
//!
//! Units: `l = 1`, `B = 1` (`d` in `l`, rotations in radians, energy in `B/l`).
//!
//! # Method
//!
//! The curves are computed from the clamped-hinged condition itself, as the paper
//! prescribes ("imposing the condition of null moment at one of the two strip's ends"
//! in eqn `sistPOSnoflex`), not by scanning end conditions for sign changes of `M_0`.
//! For the inflectional family `Family::Inflectional { m, p }` of
//! [`snaprs_elastica::Shape`] (`theta = beta + 2 asin(eta sn(u))`, `eta = tanh v`, eqn
//! `rotasol`) the curvature at `s = 0` is `2 eta (u_l - u_0) cn(u_0)`, null when the end
//! amplitude is `omega_0 = sigma pi/2`, `sigma = +-1` (eqn `changev`:
//! `sin((theta_0 - beta)/2) = sigma eta`). The amplitude `omega` of the other end is free
//! in `[-pi/2, pi/2]` (`omega_l = (-1)^m omega + (-1)^p m pi`), and `A_m(l)`, `B_m(l)` of
//! eqn `sistPOSnoflex` depend on `(v, omega)` only, not on `beta` nor `d`: the system
//! `(A, B) = d (cos beta, sin beta)` splits into the one equation
//! `f(v, omega) = |(A, B)| - d = 0` and `beta = atan2(B, A)`. The zero set of `f` over
//! `(v, omega)` is the grey line of that family; `beta` rotates the reference frame
//! (`beta = 0`) onto the chord: `theta_0 = beta + 2 sigma asin(eta)`,
//! `theta_l = beta + 2 asin(eta sin omega)`.
//!
//! - `f` is sampled on a grid in `(v, omega)` (`v` from [`V_LOW`] to
//!   `min(bracket::v_top(d), V_DENSE)` spaced as [`snaprs_elastica::bracket::v_offsets`],
//!   and where `v_top(d)` is beyond [`V_DENSE`] `n_v / 2` more rows up to
//!   `min(v_top(d), V_CAP)` evenly spaced in `ln v`; `omega` in `[-pi/2, pi/2]` with both
//!   edges). One evaluation of the incomplete integrals `F(omega)`, `E(omega)` per sample
//!   serves every `(m, sigma)`: `F(omega_l) = (-1)^m F(omega) + (-1)^p 2 m K`, the same for
//!   `E`; the hinge's as [`Shape`] takes them for an end exactly at its inflection
//!   (`F(sigma pi/2) = sigma K`, `E = sigma E(k)` from the complete integrals under high
//!   tension).
//! - Its zero contour is traced by marching squares (saddles split by the cell's mean);
//!   each crossing of a grid edge is refined by Brent's method to `~1e-15`, so every
//!   point of a curve is an equilibrium to rounding, not an interpolation.
//! - Each point is rebuilt as a [`Shape`] (`Shape::at(family, ends, beta, v)`) with the
//!   hinge exact in floating point: `theta_0`, `beta` (and, if needed, `v`, by at most
//!   `1e-13` relative) move by a few ulps until `sin((theta_0 - beta)/2) / eta` evaluates
//!   to exactly `sigma`, so that the shape's `omega_0` is `asin(+-1)` and its moment at
//!   the hinge is zero to rounding (an end amplitude `1 ulp` inside would put `omega_0`
//!   `1.5e-8` away from `pi/2`, `asin` being a square root there, and the residual would
//!   be `~1e-8`); for such an end `Shape` takes `u_0 = sigma K`, `E(omega_0) = sigma E(k)`
//!   from the complete integrals where `k' < EXACT_HINGE_KC` (`v > 14.6`; not `F` at
//!   `pi/2` rounded, which falls short of `K` by `~6e-17 cosh v`, below `6e-11` for
//!   larger `k'`), so the hinge is exact at any tension. Where the other end is a
//!   hinge too (`omega = +-pi/2`, the ends of a line) both are made exact. The residual of
//!   eqn `sistPOSnoflex` of every point is `~1e-14` (up to `~2e-10` under high tension
//!   with the other end within `~1e-5` of its inflection).
//! - `theta_A` is brought into `[-pi, pi]` by `2 j pi` shifts (eqn `shifting`: the
//!   solution set is invariant under `theta_A -> theta_A + 2 j pi`); a curve is split
//!   where it crosses `theta_A = +-pi`, with the crossing point itself (an equilibrium,
//!   found by Newton on `f = 0`, `theta_A = +-pi`) ending one piece and starting the next.
//! - Only the side `sigma = -1` is traced: the side `sigma = +1` is its mirror image by
//!   Conf. c of eqn `mirrorconds` (the reflection in the chord: `theta -> -theta`,
//!   `beta -> -beta`, `omega -> -omega` at both ends, `(theta_A, theta_S) -> -(theta_A,
//!   theta_S)`, family `(m, 1 - p)`), and the hinge at `s = l` the image by Conf. b
//!   (`s -> l - s`: `theta_0 -> -theta_l`, `theta_l -> -theta_0`, `beta -> -beta`,
//!   `theta_A -> -theta_A`, `theta_S` unchanged). Every image point is rebuilt as its own
//!   [`Shape`] (exact hinge, energy from it); stability, which the mirrors leave
//!   unchanged, is judged once per traced point. (The unit tests trace `sigma = +1`
//!   directly and find the images.)
//! - Stability of each point: [`snaprs_stability::verdict::judge`] (the verdict of
//!   [`snaprs_stability::stability`] at a fraction of the cost) with the default
//!   [`snaprs_stability::ScanOptions`]; a state it cannot judge (a load beyond its resolved range) counts
//!   as not stable. The paper draws the grey lines only where this is stable.
//!
//! # Labels
//!
//! A state on a grey line is on the edge between the families `(m, p)` and
//! `(m + 1, 1 - p)` (the inflection point at the end enters the strip or leaves it). The
//! label is the paper's: `m` counts the interior inflection points only (not the null
//! curvature at the end) and `p` is the sign of the curvature at `s = 0+` (footnote to
//! the definition of `p`; `p = 0` positive). In `Shape`'s convention (`u` increasing
//! from `u_0 = F(omega_0)`) that is `omega_0 = -(-1)^p pi/2` for `m >= 1`, i.e.
//! `sigma = -1` for `p = 0` and `sigma = +1` for `p = 1` (the paper writes
//! `omega_0 = (-1)^p pi/2`: the opposite sign, from the direction in which it runs `u`);
//! for `m = 0` both `sigma` occur and `p` is ignored (reported as 0). The other pairings
//! (`(m, p = 0)` with `sigma = +1`, `(m, 1)` with `-1`) are the same states as
//! `(m - 1, 1)` and `(m - 1, 0)` (the first interior zero of `cn` is then the end:
//! `sn(2K - u) = sn(u)`), so they are not traced again. On the hinge at `s = l` (Conf. b)
//! the label of the mirror image is `(m, (p + m) mod 2)`.
//!
//! # Limits
//!
//! Under high tension (`d -> l`) the lines run far out in `v`: the line of `m = 0`
//! hinged at `s = 0` grows in `v` (the far end's `omega` from `-pi/2` up) to a fold, at
//! `v = 76.26` for `d = 0.95` and `v = 395.46` for `d = 0.99` (the separatrix closed
//! form of `tests/grey_lines_taut.rs`), then turns back with the far end closing in on
//! its inflection (`pi/2 - omega ~ e^-(K - F(omega))`) and ends at the loop hinged at both
//! ends, `(theta_A, theta_S) = (pi, pi)` at `K = 2 E(k) / (1 - d)` (`v = 39.3`, `199.3`).
//! That last stretch is traced only as far as `omega` resolves it in double and the rows
//! catch it: the lines stop on it within `~1e-5` (`d = 0.95`, `v = 67.4`) and `0.05`
//! (`d = 0.99`, `v = 395.1`) of `(pi, pi)`; the states beyond differ from it by less
//! than the rounding of `theta` once `pi/2 - omega < 1e-16`. The grid stops at
//! `min(bracket::v_top(d), V_CAP)`. The stability of the high-tension states is also the
//! costly part: the tracing takes `~0.03 s` at `d = 0.3`, `~0.2 s` at `d = 0.6`, `~1 s`
//! at `d = 0.9`, `~2-3 s` at `d = 0.95, 0.99` (release, two cores, `m_max = 2`).
//!
//! # Files
//!
//! - `field`: `f(v, omega)` of each family sampled on the `(v, omega)` grid (eqn
//!   `sistPOSnoflex` with `omega_0 = sigma pi/2`);
//! - `contour`: marching squares on the signs of `f`;
//! - `trace`: the crossings of the grid edges refined by Brent's method
//!   ([`snaprs_elastica::roots::brent`]) into runs of points;
//! - `seam`: the `2 j pi` shifts of `theta_A` (eqn `shifting`) and the crossings of
//!   `theta_A = +-pi`;
//! - `rebuild`: each point rebuilt as a [`Shape`] with the hinge exact in floating point;
//! - `mirror`: its images by Conf. b and c of eqn `mirrorconds`, and its stability.

mod contour;
mod field;
mod mirror;
mod rebuild;
mod seam;
mod trace;

use field::{sample_grid, Branch};
use mirror::{build, Built};
use seam::{pieces, BuildSpec};
use snaprs_elastica::{Family, Shape};
use snaprs_parallel::rayon_prelude::*;
use snaprs_parallel::{resolve_threads, with_pool};
use std::f64::consts::PI;
use trace::runs;

/// One grey line: equilibria with null moment at one end.
#[derive(Debug, Clone, PartialEq)]
pub struct GreyLine {
    /// the family of the equilibria on the line (Shape's `family`)
    pub family: Family,
    /// 0: null moment at s = 0; 1: at s = l
    pub end: u8,
    /// points along the curve, in order, theta_A in [-pi, pi]
    pub theta_a: Vec<f64>,
    pub theta_s: Vec<f64>,
    /// energy (B/l) of the equilibrium at each point
    pub energy: Vec<f64>,
    /// whether it is stable
    pub stable: Vec<bool>,
}

/// Resolution of the tracing: samples in v and in omega_l.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GreyLineOptions {
    /// samples of `v = atanh eta` (rows of the grid)
    pub n_v: usize,
    /// samples of the free end amplitude `omega` in `[-pi/2, pi/2]`
    pub n_omega: usize,
}

impl Default for GreyLineOptions {
    /// `160 x 96`. The branches are large: `80 x 48`, and even `24 x 16`, find every
    /// stable crossing the test suite's oracle finds at `d = 0.3` and `0.6` (sign changes
    /// of `M_0`, `M_l` along lines of constant `theta_S`, `tests/grey_lines.rs`), and the
    /// lines of `80 x 48` and `320 x 192` lie within `0.02` of these. What the default
    /// buys is the density of points (one per grid edge crossed, `0.02-0.12 rad` apart in
    /// `(theta_A, theta_S)`, enough for a plot) at a cost that stays well under 0.5 s
    /// (release, `d = 0.6`, `m_max = 2`: `~0.2 s` on two cores, mostly the stability of
    /// the ~600 traced points).
    fn default() -> Self {
        GreyLineOptions {
            n_v: 160,
            n_omega: 96,
        }
    }
}

/// Smallest `v = atanh eta` sampled (`eta ~ 1e-3`: a nearly straight strip, whose chord
/// `~1 - eta^2` exceeds any `d < 1 - 1e-6`).
pub const V_LOW: f64 = 1e-3;
/// End of the densely sampled rows (the grid of the lines up to moderate tension; the
/// rows beyond are spaced evenly in `ln v`, see the module's Method).
pub const V_DENSE: f64 = 30.0;
/// Largest `v` sampled (with `bracket::v_top(d) = 60 + 10/(1 - d)`, the enumerator's
/// bound, whichever is smaller; it binds from `d ~ 0.999` on): see the module's Limits.
pub const V_CAP: f64 = 1e4;
/// Largest `m` traced (larger `m_max` are clamped to it): every state with `m > 2` is
/// unstable (paper, Sect. 4), and the work grows with `m_max`.
pub const M_LIMIT: u32 = 16;
/// Largest grid (`n_v * n_omega`) accepted; larger options give an empty answer.
pub const MAX_SAMPLES: usize = 1 << 20;
/// A rebuilt point whose residual of eqn `sistPOSnoflex` exceeds this (units of `l`) is
/// dropped (the curve is split there). They are `~1e-14` at moderate loads; next to a
/// far end that is nearly a hinge under high tension (`gamma l ~ 50`, `d ~ 0.9`) the
/// rounding of its amplitude makes them `~1e-11`, and `~2e-10` with the far end within
/// `1e-5` of its inflection (`d = 0.95`, `v ~ 67`).
pub const REBUILD_TOL: f64 = 1e-9;

/// Every grey line at end distance d with m <= m_max, d in (0, 1) (return an empty Vec otherwise).
///
/// The lines of every family `Family::Inflectional { m, p }`, `m <= m_max` (clamped to
/// [`M_LIMIT`]): first those with null moment at `s = 0` (`end = 0`; the side
/// `omega_0 = -pi/2`, then its mirror `+pi/2`), then their images with null moment at
/// `s = l` (`end = 1`), in a fixed order independent of the number of threads. A line is
/// one connected piece of at least two points: it ends where it leaves the grid (at the
/// edge `omega = +-pi/2`, a state hinged at both ends, where the line goes on in the
/// family `m +- 1`; or where its far end comes too close to its inflection for `omega`
/// to resolve, next to a double hinge under high tension, see the module's Limits; or at
/// the grid's top) and at `theta_A = +-pi`, where it goes on from the
/// opposite side (the crossing point ends one piece and, shifted by `2 pi`, starts the
/// next). A closed line repeats its first point at the end.
///
/// Each point is an equilibrium with `theta_0 = theta_A - theta_S`,
/// `theta_l = theta_A + theta_S` (eqn `thetasymeasym`) and null moment at `end` to
/// rounding; see [`trace`] for the equilibria themselves.
pub fn grey_lines(d: f64, m_max: u32, opts: GreyLineOptions) -> Vec<GreyLine> {
    trace(d, m_max, opts).into_iter().map(|t| t.curve).collect()
}

/// A grey line with the equilibrium at each of its points.
#[derive(Debug, Clone)]
pub struct Traced {
    pub curve: GreyLine,
    /// `shapes[i]` is the equilibrium at point `i`, `Shape::at(family, ends, beta, v)`
    /// with `ends` the point's `(theta_A, theta_S)` (to rounding), zero curvature at the
    /// hinge end
    pub shapes: Vec<Shape>,
}

/// [`grey_lines`] with the rebuilt equilibria ([`Traced::shapes`]).
pub fn trace(d: f64, m_max: u32, opts: GreyLineOptions) -> Vec<Traced> {
    if !(d > 0.0 && d < 1.0) || opts.n_v < 2 || opts.n_omega < 2 {
        return Vec::new();
    }
    if opts
        .n_v
        .checked_mul(opts.n_omega)
        .is_none_or(|n| n > MAX_SAMPLES)
    {
        return Vec::new();
    }
    let threads = resolve_threads(None);
    let grid = sample_grid(d, opts, threads);
    let m_max = m_max.min(M_LIMIT);
    // the side sigma = -1 is traced; sigma = +1 is its image by Conf. c
    let branches: Vec<Branch> = (0..=m_max).map(|m| Branch::new(m, -1.0)).collect();
    let mut specs: Vec<Vec<BuildSpec>> = Vec::new();
    for (br, run) in runs(d, &grid, &branches, threads) {
        specs.extend(pieces(br, d, &run));
    }
    let flat: Vec<BuildSpec> = specs.iter().flatten().copied().collect();
    let built: Vec<Option<Built>> =
        with_pool(threads, || flat.par_iter().map(|sp| build(d, sp)).collect());
    // assemble: a point that could not be rebuilt splits its piece; each piece gives four
    // lines, kept in the order [sigma = -1 at s = 0, sigma = +1 at s = 0, their images at s = l]
    let mut out: [Vec<Traced>; 4] = Default::default();
    let mut next = built.iter();
    for piece in &specs {
        let mut cur: Vec<&Built> = Vec::new();
        let mut flush = |cur: &mut Vec<&Built>| {
            if cur.len() >= 2 {
                let pick: [fn(&Built) -> &Shape; 4] = [|b| &b.shape, |b| &b.c, |b| &b.b, |b| &b.bc];
                for (k, get) in pick.iter().enumerate() {
                    let pts = cur.iter().map(|b| (get(b), b.stable));
                    out[k].push(curve_of(get(cur[0]).family, u8::from(k >= 2), pts));
                }
            }
            cur.clear();
        };
        for _ in piece {
            match next.next() {
                Some(Some(b)) => cur.push(b),
                _ => flush(&mut cur),
            }
        }
        flush(&mut cur);
    }
    out.into_iter().flatten().collect()
}

/// The curve of a run of rebuilt points (`theta_A` clamped into `[-pi, pi]`: the
/// crossing points at `+-pi` are there to rounding).
fn curve_of<'a>(family: Family, end: u8, pts: impl Iterator<Item = (&'a Shape, bool)>) -> Traced {
    let mut c = GreyLine {
        family,
        end,
        theta_a: Vec::new(),
        theta_s: Vec::new(),
        energy: Vec::new(),
        stable: Vec::new(),
    };
    let mut shapes = Vec::new();
    for (sh, st) in pts {
        c.theta_a.push(sh.ends.theta_a().clamp(-PI, PI));
        c.theta_s.push(sh.ends.theta_s());
        c.energy.push(sh.energy());
        c.stable.push(st);
        shapes.push(*sh);
    }
    Traced { curve: c, shapes }
}
