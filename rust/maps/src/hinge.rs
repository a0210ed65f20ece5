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
//!   `min(bracket::v_top(d), V_CAP)` spaced as [`snaprs_elastica::bracket::v_offsets`], `omega`
//!   in `[-pi/2, pi/2]` with both edges). One evaluation of the incomplete integrals
//!   `F(omega)`, `E(omega)` per sample serves every `(m, sigma)`:
//!   `F(omega_l) = (-1)^m F(omega) + (-1)^p 2 m K`, the same for `E`.
//! - Its zero contour is traced by marching squares (saddles split by the cell's mean);
//!   each crossing of a grid edge is refined by Brent's method to `~1e-15`, so every
//!   point of a curve is an equilibrium to rounding, not an interpolation.
//! - Each point is rebuilt as a [`Shape`] (`Shape::at(family, ends, beta, v)`) with the
//!   hinge exact in floating point: `theta_0`, `beta` (and, if needed, `v`, by at most
//!   `1e-13` relative) move by a few ulps until `sin((theta_0 - beta)/2) / eta` evaluates
//!   to exactly `sigma`, so that the shape's `omega_0` is `asin(+-1)` and its moment at
//!   the hinge is zero to rounding (an end amplitude `1 ulp` inside would put `omega_0`
//!   `1.5e-8` away from `pi/2`, `asin` being a square root there, and the residual would
//!   be `~1e-8`); where the other end is a hinge too (`omega = +-pi/2`, the ends of a
//!   line) both are made exact. The residual of eqn `sistPOSnoflex` of every point is
//!   `~1e-14` (up to `~1e-11` under high tension with the other end nearly hinged).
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
//!   [`ScanOptions`]; a state it cannot judge (a load beyond its resolved range) counts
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
//! The hinge is `omega_0 = pi/2` rounded, at `u_0 = F(pi/2, eta)` as `Shape` evaluates
//! it: next to the separatrix (`k' = 1 / cosh v` tiny) that falls short of `K` by
//! `~6e-17 / k'`, and from `v ~ 38` on it cannot reach `K` at all (the end then sits on
//! the straight tail of the curve, where `M_0 ~ e^-K` for a whole band of states: the line
//! is ill-defined in double precision). The grid stops at [`V_CAP`]
//! (`K - F(pi/2) < 1e-3`, `M_0 < 1e-14`); from `d ~ 0.88` on the line of `m = 0` (the
//! first to need high tension) ends there, and the larger `d` the more of the lines
//! do. The stability of the high-tension states is also the costly part: the tracing
//! takes `~0.03 s` at `d = 0.3`, `~0.2 s` at `d = 0.6`, `~1 s` at `d = 0.9` (release, two
//! cores, `m_max = 2`).

use snaprs_elastica::separatrix::{self, V_SEPARATRIX};
use snaprs_elastica::{bracket, Ends, Family, Shape};
use snaprs_parallel::rayon_prelude::*;
use snaprs_parallel::{resolve_threads, with_pool};
use snaprs_stability::verdict::judge;
use snaprs_stability::ScanOptions;
use std::f64::consts::{FRAC_PI_2, PI};

/// One grey line: equilibria with null moment at one end.
#[derive(Debug, Clone, PartialEq)]
pub struct HingeCurve {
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
pub struct HingeOptions {
    /// samples of `v = atanh eta` (rows of the grid)
    pub n_v: usize,
    /// samples of the free end amplitude `omega` in `[-pi/2, pi/2]`
    pub n_omega: usize,
}

impl Default for HingeOptions {
    /// `160 x 96`. The branches are large: `80 x 48`, and even `24 x 16`, find every
    /// stable crossing the test suite's oracle finds at `d = 0.3` and `0.6` (sign changes
    /// of `M_0`, `M_l` along lines of constant `theta_S`, `tests/hinge.rs`), and the
    /// lines of `80 x 48` and `320 x 192` lie within `0.02` of these. What the default
    /// buys is the density of points (one per grid edge crossed, `0.02-0.12 rad` apart in
    /// `(theta_A, theta_S)`, enough for a plot) at a cost that stays well under 0.5 s
    /// (release, `d = 0.6`, `m_max = 2`: `~0.2 s` on two cores, mostly the stability of
    /// the ~600 traced points).
    fn default() -> Self {
        HingeOptions {
            n_v: 160,
            n_omega: 96,
        }
    }
}

/// Smallest `v = atanh eta` sampled (`eta ~ 1e-3`: a nearly straight strip, whose chord
/// `~1 - eta^2` exceeds any `d < 1 - 1e-6`).
pub const V_LOW: f64 = 1e-3;
/// Largest `v` sampled: there `K - F(pi/2 rounded) = 6e-17 cosh(v) < 1e-3` (see the
/// module's Limits).
pub const V_CAP: f64 = 30.0;
/// Largest `m` traced (larger `m_max` are clamped to it): every state with `m > 2` is
/// unstable (paper, Sect. 4), and the work grows with `m_max`.
pub const M_LIMIT: u32 = 16;
/// Largest grid (`n_v * n_omega`) accepted; larger options give an empty answer.
pub const MAX_SAMPLES: usize = 1 << 20;
/// A rebuilt point whose residual of eqn `sistPOSnoflex` exceeds this (units of `l`) is
/// dropped (the curve is split there). They are `~1e-14` at moderate loads; next to a
/// far end that is nearly a hinge under high tension (`gamma l ~ 50`, `d ~ 0.9`) the
/// rounding of its amplitude makes them `~1e-11`.
pub const REBUILD_TOL: f64 = 1e-9;

/// The modulus `eta` as [`Shape::at`] holds it for `v`.
fn eta_of(v: f64) -> f64 {
    if v >= V_SEPARATRIX {
        1.0
    } else {
        v.tanh()
    }
}

/// What one `v` contributes to every sample of its row: the modulus, the complete
/// integrals, and the hinge end's `F`, `E` at `+-pi/2` rounded (as `Shape` evaluates the
/// end amplitude `asin(+-1)`).
#[derive(Debug, Clone, Copy)]
struct Row {
    v: f64,
    eta: f64,
    big_k: f64,
    big_e: f64,
    /// `F(pi/2)`, `E(pi/2)`, `F(-pi/2)`, `E(-pi/2)` with `pi/2` rounded
    f_up: f64,
    e_up: f64,
    f_dn: f64,
    e_dn: f64,
}

/// The row of `v`: one non-inflectional shape with end amplitudes `chi = +-pi/2` (for it
/// the amplitudes are `(theta - beta)/2` themselves, with no `asin` round trip).
fn row(v: f64) -> Option<Row> {
    let ends = Ends::new(0.5, PI, -PI).ok()?;
    let sh = Shape::at(Family::NonInflectional, ends, 0.0, v).ok()?;
    let (big_k, big_e) = if v >= V_SEPARATRIX {
        (separatrix::complete_k(v), 1.0)
    } else {
        sh.modulus.complete_ke()
    };
    let out = Row {
        v,
        eta: sh.k,
        big_k,
        big_e,
        f_up: sh.u0,
        e_up: sh.e0,
        f_dn: sh.ul,
        e_dn: sh.el,
    };
    [big_k, big_e, out.f_up, out.f_dn]
        .iter()
        .all(|x| x.is_finite())
        .then_some(out)
}

/// One sample: the row, the free end's amplitude `omega` and `F(omega)`, `E(omega)`.
#[derive(Debug, Clone, Copy)]
struct Sample {
    row: Row,
    omega: f64,
    f_w: f64,
    e_w: f64,
}

fn sample(row: &Row, omega: f64) -> Option<Sample> {
    let (f_w, e_w) = if omega == 0.0 {
        (0.0, 0.0)
    } else if omega == FRAC_PI_2 {
        (row.f_up, row.e_up)
    } else if omega == -FRAC_PI_2 {
        (row.f_dn, row.e_dn)
    } else {
        // chi_0 = (2 omega - 0)/2 = omega exactly, chi_l = 0
        let ends = Ends::new(0.5, 2.0 * omega, 0.0).ok()?;
        let sh = Shape::at(Family::NonInflectional, ends, 0.0, row.v).ok()?;
        (sh.u0, sh.e0)
    };
    (f_w.is_finite() && e_w.is_finite()).then_some(Sample {
        row: *row,
        omega,
        f_w,
        e_w,
    })
}

/// A grey line's family `(m, p)` and the side `sigma` of its hinge (`omega_0 = sigma pi/2`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Branch {
    m: u32,
    p: u8,
    sigma: f64,
}

impl Branch {
    /// The branch of `m` hinged on the side `sigma`, with the paper's `p` (module docs,
    /// Labels): `sigma = +1` is `p = 1` for `m >= 1`, `p = 0` for `m = 0`.
    fn new(m: u32, sigma: f64) -> Branch {
        Branch {
            m,
            p: u8::from(m > 0 && sigma > 0.0),
            sigma,
        }
    }

    fn p(&self) -> u8 {
        self.p
    }

    fn family(&self) -> Family {
        Family::Inflectional {
            m: self.m,
            p: self.p(),
        }
    }

    /// `(A_m(l), B_m(l))` of eqn `sistPOSnoflex` with `omega_0 = sigma pi/2` (the same
    /// formulas as `Shape`), `None` where `u_l = u_0` (no arc).
    fn chord(&self, s: &Sample) -> Option<(f64, f64)> {
        let r = &s.row;
        let sign_m = if self.m.is_multiple_of(2) { 1.0 } else { -1.0 };
        let sign_p = if self.p() == 0 { 1.0 } else { -1.0 };
        let two_m = 2.0 * self.m as f64 * sign_p;
        let ul = two_m.mul_add(r.big_k, sign_m * s.f_w);
        let el = two_m.mul_add(r.big_e, sign_m * s.e_w);
        let (u0, e0) = if self.sigma > 0.0 {
            (r.f_up, r.e_up)
        } else {
            (r.f_dn, r.e_dn)
        };
        let len = ul - u0;
        if len == 0.0 || !len.is_finite() {
            return None;
        }
        let a = 2.0 * (el - e0) / len - 1.0;
        let b = 2.0 * r.eta * (sign_m * s.omega.cos() - FRAC_PI_2.cos()) / len;
        Some((a, b))
    }

    /// `f = |(A, B)| - d`: zero on the grey line. Where the arc degenerates (`m = 0`,
    /// both ends at the same hinge) its limit, a straight chord `|(A, B)| = 1`.
    fn f(&self, s: &Sample, d: f64) -> f64 {
        match self.chord(s) {
            Some((a, b)) => a.hypot(b) - d,
            None => 1.0 - d,
        }
    }

    /// `(theta_A - beta, theta_S)` of the sample: `theta_0 - beta = 2 sigma asin(eta)`,
    /// `theta_l - beta = 2 asin(eta sin omega)`.
    fn rotations(&self, s: &Sample) -> (f64, f64) {
        let c0 = self.sigma * s.row.eta.asin();
        let cl = free_end(s.row.eta, s.omega);
        (c0 + cl, cl - c0)
    }
}

/// `chi_l = (theta_l - beta)/2 = asin(eta sin omega)`, exactly `+-asin(eta)` at the edges.
fn free_end(eta: f64, omega: f64) -> f64 {
    if omega.abs() == FRAC_PI_2 {
        omega.signum() * eta.asin()
    } else {
        (eta * omega.sin()).asin()
    }
}

/// The sampling grid: rows in `v`, columns in `omega`.
struct Grid {
    vs: Vec<f64>,
    ws: Vec<f64>,
    /// `samples[i * nw + j]` at `(vs[i], ws[j])`
    samples: Vec<Option<Sample>>,
}

impl Grid {
    fn nw(&self) -> usize {
        self.ws.len()
    }
    fn at(&self, i: usize, j: usize) -> Option<&Sample> {
        self.samples[i * self.nw() + j].as_ref()
    }
}

fn grid(d: f64, opts: HingeOptions, threads: usize) -> Grid {
    let top = bracket::v_top(d).min(V_CAP);
    let vs: Vec<f64> = bracket::v_offsets(top - V_LOW, opts.n_v)
        .into_iter()
        .map(|o| V_LOW + o)
        .collect();
    let nw = opts.n_omega;
    let ws: Vec<f64> = (0..nw)
        .map(|j| {
            if j == 0 {
                -FRAC_PI_2
            } else if j == nw - 1 {
                FRAC_PI_2
            } else if 2 * j + 1 == nw {
                0.0
            } else {
                -FRAC_PI_2 + PI * j as f64 / (nw - 1) as f64
            }
        })
        .collect();
    let rows: Vec<Vec<Option<Sample>>> = with_pool(threads, || {
        vs.par_iter()
            .map(|&v| match row(v) {
                Some(r) => ws.iter().map(|&w| sample(&r, w)).collect(),
                None => vec![None; nw],
            })
            .collect()
    });
    Grid {
        samples: rows.into_iter().flatten().collect(),
        vs,
        ws,
    }
}

/// An edge of the grid: along `v` (`omega = ws[j]` fixed) from row `i` to `i + 1`, or
/// along `omega` (`v = vs[i]` fixed) from column `j` to `j + 1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Edge {
    V { i: usize, j: usize },
    W { i: usize, j: usize },
}

/// Edge ids: `V` edges first.
struct Edges {
    nv: usize,
    nw: usize,
}

impl Edges {
    fn count(&self) -> usize {
        (self.nv - 1) * self.nw + self.nv * (self.nw - 1)
    }
    fn id(&self, e: Edge) -> usize {
        match e {
            Edge::V { i, j } => i * self.nw + j,
            Edge::W { i, j } => (self.nv - 1) * self.nw + i * (self.nw - 1) + j,
        }
    }
    fn edge(&self, id: usize) -> Edge {
        let nvv = (self.nv - 1) * self.nw;
        if id < nvv {
            Edge::V {
                i: id / self.nw,
                j: id % self.nw,
            }
        } else {
            let r = id - nvv;
            Edge::W {
                i: r / (self.nw - 1),
                j: r % (self.nw - 1),
            }
        }
    }
    fn ends(&self, e: Edge) -> ((usize, usize), (usize, usize)) {
        match e {
            Edge::V { i, j } => ((i, j), (i + 1, j)),
            Edge::W { i, j } => ((i, j), (i, j + 1)),
        }
    }
}

/// A traced path of crossed edges, in order; `closed` if it returns to its start.
struct Path {
    edges: Vec<usize>,
    closed: bool,
}

const NONE: usize = usize::MAX;

/// Marching squares on the signs of `f` (`f >= 0` counts as positive): the crossed
/// edges linked through the cells, walked into paths (open ones from their free ends
/// first, then the closed loops), in a fixed order.
fn contours(vals: &[Option<f64>], nv: usize, nw: usize) -> Vec<Path> {
    let ed = Edges { nv, nw };
    let at = |i: usize, j: usize| vals[i * nw + j];
    let crossed = |e: Edge| {
        let (a, b) = ed.ends(e);
        match (at(a.0, a.1), at(b.0, b.1)) {
            (Some(x), Some(y)) => (x >= 0.0) != (y >= 0.0),
            _ => false,
        }
    };
    let mut adj = vec![[NONE; 2]; ed.count()];
    let mut link = |a: usize, b: usize| {
        for (x, y) in [(a, b), (b, a)] {
            let slot = &mut adj[x];
            if slot[0] == NONE {
                slot[0] = y;
            } else if slot[1] == NONE {
                slot[1] = y;
            }
        }
    };
    for i in 0..nv - 1 {
        for j in 0..nw - 1 {
            let c = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
            let [Some(c00), Some(_), Some(_), Some(_)] = c else {
                continue;
            };
            // cyclic order: bottom (c00-c10), right (c10-c11), top (c11-c01), left (c01-c00)
            let sides = [
                Edge::V { i, j },
                Edge::W { i: i + 1, j },
                Edge::V { i, j: j + 1 },
                Edge::W { i, j },
            ];
            let hit: Vec<usize> = (0..4).filter(|&s| crossed(sides[s])).collect();
            let id = |s: usize| ed.id(sides[s]);
            match hit.len() {
                2 => link(id(hit[0]), id(hit[1])),
                4 => {
                    // a saddle: the cell's mean decides which diagonal pair is joined
                    let mean = c.iter().flatten().sum::<f64>() / 4.0;
                    if (mean >= 0.0) == (c00 >= 0.0) {
                        // c00 and c11 joined: cut off c10 (bottom, right) and c01 (top, left)
                        link(id(0), id(1));
                        link(id(2), id(3));
                    } else {
                        link(id(0), id(3));
                        link(id(1), id(2));
                    }
                }
                _ => {}
            }
        }
    }
    let degree = |e: usize| adj[e].iter().filter(|&&x| x != NONE).count();
    let mut seen = vec![false; ed.count()];
    let mut paths = Vec::new();
    let walk = |start: usize, seen: &mut Vec<bool>| -> Path {
        let mut edges = vec![start];
        seen[start] = true;
        let mut cur = start;
        let mut closed = false;
        loop {
            let next = adj[cur].iter().copied().find(|&n| n != NONE && !seen[n]);
            match next {
                Some(n) => {
                    seen[n] = true;
                    edges.push(n);
                    cur = n;
                }
                None => {
                    if edges.len() > 2 && adj[cur].contains(&start) {
                        closed = true;
                    }
                    break;
                }
            }
        }
        Path { edges, closed }
    };
    for pass in [1, 2] {
        for e in 0..ed.count() {
            if !seen[e] && degree(e) == pass && crossed(ed.edge(e)) {
                paths.push(walk(e, &mut seen));
            }
        }
    }
    paths
}

/// Brent's root finder on `[a, b]` with `g(a) g(b) <= 0`: the root to `tol`.
fn brent(g: impl Fn(f64) -> f64, mut a: f64, mut b: f64, mut fa: f64, mut fb: f64) -> f64 {
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let (mut c, mut fc) = (a, fa);
    let mut e = b - a;
    let mut dd = e;
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            e = b - a;
            dd = e;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 1e-300;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol || fb == 0.0 {
            return b;
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            if 2.0 * p < (3.0 * xm * q - (tol * q).abs()).min((e * q).abs()) {
                e = dd;
                dd = p / q;
            } else {
                dd = xm;
                e = dd;
            }
        } else {
            dd = xm;
            e = dd;
        }
        a = b;
        fa = fb;
        b += if dd.abs() > tol { dd } else { tol.copysign(xm) };
        fb = g(b);
        if !fb.is_finite() {
            return f64::NAN;
        }
    }
    b
}

/// A point of a grey line in the reference frame: its parameters `(v, omega)`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Param {
    v: f64,
    omega: f64,
}

/// `f` at an arbitrary `(v, omega)`.
fn eval(br: Branch, d: f64, p: Param) -> Option<(Sample, f64)> {
    let s = sample(&row(p.v)?, p.omega)?;
    Some((s, br.f(&s, d)))
}

/// The zero of `f` on a crossed edge.
fn refine(br: Branch, d: f64, grid: &Grid, e: Edge) -> Option<Param> {
    match e {
        Edge::V { i, j } => {
            let w = grid.ws[j];
            let (a, b) = (grid.at(i, j)?, grid.at(i + 1, j)?);
            let v = brent(
                |v| eval(br, d, Param { v, omega: w }).map_or(f64::NAN, |x| x.1),
                grid.vs[i],
                grid.vs[i + 1],
                br.f(a, d),
                br.f(b, d),
            );
            v.is_finite().then_some(Param { v, omega: w })
        }
        Edge::W { i, j } => {
            let r = grid.at(i, j)?.row;
            let (a, b) = (grid.at(i, j)?, grid.at(i, j + 1)?);
            let w = brent(
                |w| sample(&r, w).map_or(f64::NAN, |s| br.f(&s, d)),
                grid.ws[j],
                grid.ws[j + 1],
                br.f(a, d),
                br.f(b, d),
            );
            w.is_finite().then_some(Param {
                v: grid.vs[i],
                omega: w,
            })
        }
    }
}

/// What the reference frame gives at a point: `beta = atan2(B, A)` (in `(-pi, pi]`) and
/// `(theta_A - beta, theta_S)`.
fn frame(br: Branch, d: f64, p: Param) -> Option<(f64, f64, f64)> {
    let (s, _) = eval(br, d, p)?;
    let (a, b) = br.chord(&s)?;
    let (ta_rel, ts) = br.rotations(&s);
    Some((b.atan2(a), ta_rel, ts))
}

/// `x` moved by `n` ulps (towards `+inf` for `n > 0`).
fn ulps(x: f64, n: i64) -> f64 {
    let mut y = x;
    for _ in 0..n.unsigned_abs() {
        y = if n > 0 { y.next_up() } else { y.next_down() };
    }
    y
}

/// Offsets `0, 1, -1, 2, -2, ...` up to `+-n`.
fn around(n: i64) -> impl Iterator<Item = i64> {
    (0..=2 * n).map(|i| if i % 2 == 1 { i / 2 + 1 } else { -(i / 2) })
}

/// A `v'` next to `v` (within `1e-13` relative) whose modulus `eta(v') = tanh v'` divides
/// `s` to exactly 1 in rounding.
fn v_with_eta(s: f64, v: f64) -> Option<f64> {
    if !(s > 0.0 && s < 1.0) || v >= V_SEPARATRIX {
        return None;
    }
    let mut w = s.atanh();
    let mut up = None;
    for _ in 0..64 {
        let t = w.tanh();
        if s / t == 1.0 {
            return ((w - v).abs() <= 1e-13 * (1.0 + v)).then_some(w);
        }
        // tanh stepped over s: no v gives it
        if up.is_some_and(|u| u != (t < s)) {
            return None;
        }
        up = Some(t < s);
        w = if t < s { w.next_up() } else { w.next_down() };
    }
    None
}

/// The rebuilt equilibrium of `br` at the reference point `p` rotated by `beta`:
/// `Shape::at(family, ends, beta, v)` with the hinge at `s = 0` exact in floating point
/// (`sin((theta_0 - beta)/2) / eta == sigma`, so that the shape's `omega_0` is `asin(sigma)`),
/// and, where `omega = +-pi/2`, the hinge that the other end also is. `theta_0`, `beta` and
/// `v` move by a few ulps for it (`v` by at most `1e-13` relative).
///
/// The end amplitude `(theta_0 - beta)/2` can only move by the quantum of the difference
/// (half the ulp of the larger of `theta_0`, `beta`), and `sin` of it hits `+-eta`
/// exactly only for some `eta`: where `eta` is next to 1 (`sin` flat) a few steps of
/// `theta_0` find it, elsewhere `v` moves to the `eta` of the rounded sine. With both ends
/// hinged, `beta` and `theta_0 - beta` are put on a common lattice so that
/// `theta_l - beta = +-(theta_0 - beta)` holds exactly.
fn rebuild(br: Branch, d: f64, p: Param, beta: f64) -> Option<Shape> {
    let family = br.family();
    let far_hinge = p.omega.abs() == FRAC_PI_2;
    let tau = p.omega.signum();
    let eta = eta_of(p.v);
    let x0 = br.sigma * eta.asin();
    // the modulus for an end amplitude sine s: v itself, or (second pass) the v' next to
    // it with s / eta(v') == sigma
    let modulus = |s: f64, adjust_v: bool| -> Option<f64> {
        if s / eta == br.sigma {
            Some(p.v)
        } else if adjust_v {
            v_with_eta(s.abs(), p.v).filter(|&v| s / eta_of(v) == br.sigma)
        } else {
            None
        }
    };
    let finish = |b: f64, t0: f64, tl: f64, v: f64| -> Option<Shape> {
        let ends = Ends::new(d, t0, tl).ok()?;
        let sh = Shape::at(family, ends, b, v).ok()?;
        (sh.amp0 == br.sigma * FRAC_PI_2).then_some(sh)
    };
    for adjust_v in [false, true] {
        if far_hinge {
            // a lattice of spacing q holding beta, theta_0 and theta_l (|theta| < |beta| + 4)
            let scale = beta.abs() + 4.0;
            let q = scale.next_up() - scale;
            let b = (beta / q).round() * q;
            let dd0 = (2.0 * x0 / q).round();
            for n in around(64) {
                let dd = (dd0 + n as f64) * q;
                let (t0, tl) = (b + dd, if tau == br.sigma { b + dd } else { b - dd });
                let s = (0.5 * (t0 - b)).sin();
                let Some(v) = modulus(s, adjust_v) else {
                    continue;
                };
                if (0.5 * (tl - b)).sin() / eta_of(v) != tau {
                    continue;
                }
                if let Some(sh) = finish(b, t0, tl, v) {
                    return Some(sh);
                }
            }
            continue;
        }
        for db in around(8) {
            let b = ulps(beta, db);
            let target = b + 2.0 * x0;
            // theta_0 stepped by the quantum of theta_0 - beta
            let q = target.abs().max(b.abs()).max(f64::MIN_POSITIVE);
            let quantum = q.next_up() - q;
            for n in around(48) {
                let t0 = (n as f64).mul_add(quantum, target);
                let Some(v) = modulus((0.5 * (t0 - b)).sin(), adjust_v) else {
                    continue;
                };
                // the free end as close as rounding allows, inside the window
                let eta_v = eta_of(v);
                let mut tl = b + 2.0 * free_end(eta_v, p.omega);
                for _ in 0..8 {
                    if ((0.5 * (tl - b)).sin() / eta_v).abs() <= 1.0 {
                        break;
                    }
                    tl = if tl > b { tl.next_down() } else { tl.next_up() };
                }
                if let Some(sh) = finish(b, t0, tl, v) {
                    return Some(sh);
                }
            }
        }
    }
    None
}

/// The mirror image by Conf. b of eqn `mirrorconds` (`s -> l - s` and the reflection in
/// the normal to the chord through its centre): `theta_0 -> -theta_l`,
/// `theta_l -> -theta_0`, `beta -> -beta`, the family `(m, (p + m) mod 2)` (the curvature at
/// `s = 0` is the original's at `s = l`). A hinge at `s = 0` becomes one at `s = l`, exact in
/// floating point as the original's (`sin` is odd, negation exact).
fn mirror_b(sh: &Shape) -> Option<Shape> {
    let Family::Inflectional { m, p } = sh.family else {
        return None;
    };
    let pb = if m == 0 {
        0
    } else {
        ((u32::from(p) + m) % 2) as u8
    };
    let ends = Ends::new(sh.ends.d, -sh.ends.theta_l, -sh.ends.theta_0).ok()?;
    Shape::at(Family::Inflectional { m, p: pb }, ends, -sh.beta, sh.v).ok()
}

/// The mirror image by Conf. c of eqn `mirrorconds` (the reflection in the chord):
/// `theta -> -theta`, `beta -> -beta`, the family `(m, 1 - p)` (`(0, 0)` for `m = 0`),
/// `omega -> -omega` at both ends: the hinge side `sigma` flips, exact as the original's.
fn mirror_c(sh: &Shape) -> Option<Shape> {
    let Family::Inflectional { m, p } = sh.family else {
        return None;
    };
    let pc = if m == 0 { 0 } else { 1 - p };
    let ends = Ends::new(sh.ends.d, -sh.ends.theta_0, -sh.ends.theta_l).ok()?;
    Shape::at(Family::Inflectional { m, p: pc }, ends, -sh.beta, sh.v).ok()
}

/// A point to be rebuilt: the branch, its parameters, and the frame's `beta` with the
/// `2 j pi` shift that brings `theta_A` into `[-pi, pi]` already applied.
#[derive(Debug, Clone, Copy)]
struct Spec {
    br: Branch,
    p: Param,
    beta: f64,
}

/// A rebuilt point: the shape hinged at `s = 0` on the side `sigma = -1`, its images by
/// Conf. c (hinged at `s = 0`, `sigma = +1`), b and b c (hinged at `s = l`), and its
/// stability (that of the images too: the mirrors leave the second variation unchanged).
#[derive(Debug, Clone)]
struct Built {
    shape: Shape,
    c: Shape,
    b: Shape,
    bc: Shape,
    stable: bool,
}

fn residual_norm(sh: &Shape) -> f64 {
    let r = sh.residual();
    if r[0].is_finite() && r[1].is_finite() {
        r[0].abs().max(r[1].abs())
    } else {
        f64::INFINITY
    }
}

fn build(d: f64, spec: &Spec) -> Option<Built> {
    let ok =
        |sh: Shape| (residual_norm(&sh) <= REBUILD_TOL && sh.energy().is_finite()).then_some(sh);
    let shape = ok(rebuild(spec.br, d, spec.p, spec.beta)?)?;
    let c = ok(mirror_c(&shape)?)?;
    let b = ok(mirror_b(&shape)?)?;
    let bc = ok(mirror_b(&c)?)?;
    let stable = judge(&shape, ScanOptions::default()).is_ok_and(|j| j.stable);
    Some(Built {
        shape,
        c,
        b,
        bc,
        stable,
    })
}

/// Newton on `f = 0`, `theta_A = target` between two consecutive points `a`, `b` of a
/// path, whose `theta_A` lie on either side of `target` (`beta` continued from `beta_a`).
fn crossing(
    br: Branch,
    d: f64,
    (a, ta_a, beta_a): (Param, f64, f64),
    (b, ta_b): (Param, f64),
    target: f64,
) -> Option<(Param, f64)> {
    let g = |p: Param| -> Option<[f64; 2]> {
        if p.v.is_nan() || p.v <= 0.0 || p.omega.abs() > FRAC_PI_2 {
            return None;
        }
        let (s, f) = eval(br, d, p)?;
        let (ca, cb) = br.chord(&s)?;
        let raw = cb.atan2(ca);
        let beta = raw + 2.0 * PI * ((beta_a - raw) / (2.0 * PI)).round();
        Some([f, beta + br.rotations(&s).0 - target])
    };
    let t = ((target - ta_a) / (ta_b - ta_a)).clamp(0.0, 1.0);
    let mut p = Param {
        v: a.v + t * (b.v - a.v),
        omega: a.omega + t * (b.omega - a.omega),
    };
    let (hv, hw) = (
        1e-7 * (b.v - a.v).abs().max(1e-6 * (1.0 + a.v)),
        1e-7 * (b.omega - a.omega).abs().max(1e-6),
    );
    for _ in 0..30 {
        let r = g(p)?;
        if r[0].abs() <= 1e-15 && r[1].abs() <= 1e-14 {
            break;
        }
        let rv = g(Param { v: p.v + hv, ..p })?;
        let rw = g(Param {
            omega: (p.omega + hw).min(FRAC_PI_2),
            ..p
        })?;
        let hw_eff = (p.omega + hw).min(FRAC_PI_2) - p.omega;
        if hw_eff == 0.0 {
            return None;
        }
        let j = [
            [(rv[0] - r[0]) / hv, (rw[0] - r[0]) / hw_eff],
            [(rv[1] - r[1]) / hv, (rw[1] - r[1]) / hw_eff],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let dv = -(j[1][1] * r[0] - j[0][1] * r[1]) / det;
        let dw = -(-j[1][0] * r[0] + j[0][0] * r[1]) / det;
        let next = Param {
            v: p.v + dv,
            omega: (p.omega + dw).clamp(-FRAC_PI_2, FRAC_PI_2),
        };
        if (dv.abs() <= 1e-15 * p.v && dw.abs() <= 1e-15) || next == p {
            p = next;
            break;
        }
        p = next;
    }
    // the point must be a root and lie between a and b
    let r = g(p)?;
    let lo_v = a.v.min(b.v) - 1e-9 * (1.0 + a.v);
    let hi_v = a.v.max(b.v) + 1e-9 * (1.0 + a.v);
    let inside = p.v >= lo_v && p.v <= hi_v;
    if !(r[0].abs() <= 1e-13 && r[1].abs() <= 1e-12 && inside) {
        return None;
    }
    let (raw, _, _) = frame(br, d, p)?;
    Some((p, raw + 2.0 * PI * ((beta_a - raw) / (2.0 * PI)).round()))
}

/// A point within this of `theta_A = +-pi` is on the seam.
const SEAM_TOL: f64 = 1e-12;

/// The pieces of one path with `theta_A` in `[-pi, pi]`: each a list of specs.
fn pieces(br: Branch, d: f64, pts: &[Param]) -> Vec<Vec<Spec>> {
    let mut out: Vec<Vec<Spec>> = Vec::new();
    let mut cur: Vec<Spec> = Vec::new();
    // (param, raw theta_A, continued beta, its 2 j pi shift) of the previous point
    let mut prev: Option<(Param, f64, f64, f64)> = None;
    for &p in pts {
        let Some((raw, ta_rel, _)) = frame(br, d, p) else {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            prev = None;
            continue;
        };
        let beta = match prev {
            Some((_, _, bp, _)) => raw + 2.0 * PI * ((bp - raw) / (2.0 * PI)).round(),
            None => raw,
        };
        let ta = beta + ta_rel;
        // the shift of the previous point holds while theta_A stays within rounding of
        // its interval (a point on theta_A = +-pi does not start a piece of its own)
        let jc = match prev {
            Some((_, _, _, jp)) if (ta - jp).abs() <= PI + SEAM_TOL => jp,
            _ => 2.0 * PI * (ta / (2.0 * PI)).round(),
        };
        if let Some((pp, ta_p, beta_p, jp)) = prev {
            if jp != jc {
                // theta_A crosses an odd multiple of pi between the two points
                let target = 0.5 * (jp + jc);
                if (ta_p - target).abs() <= SEAM_TOL {
                    // the previous point is on the seam: it starts the next piece too
                    // (and ends the current one, unless it is all of it)
                    if cur.len() > 1 {
                        out.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                    cur.push(Spec {
                        br,
                        p: pp,
                        beta: beta_p - jc,
                    });
                } else if let Some((q, bq)) = crossing(br, d, (pp, ta_p, beta_p), (p, ta), target) {
                    cur.push(Spec {
                        br,
                        p: q,
                        beta: bq - jp,
                    });
                    out.push(std::mem::take(&mut cur));
                    cur.push(Spec {
                        br,
                        p: q,
                        beta: bq - jc,
                    });
                } else {
                    out.push(std::mem::take(&mut cur));
                }
            }
        }
        cur.push(Spec {
            br,
            p,
            beta: beta - jc,
        });
        prev = Some((p, ta, beta, jc));
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Every grey line at end distance d with m <= m_max, d in (0, 1) (return an empty Vec otherwise).
///
/// The lines of every family `Family::Inflectional { m, p }`, `m <= m_max` (clamped to
/// [`M_LIMIT`]): first those with null moment at `s = 0` (`end = 0`; the side
/// `omega_0 = -pi/2`, then its mirror `+pi/2`), then their images with null moment at
/// `s = l` (`end = 1`), in a fixed order independent of the number of threads. A line is
/// one connected piece of at least two points: it ends where it leaves the grid (at the
/// edge `omega = +-pi/2`, a state hinged at both ends, where the line goes on in the
/// family `m +- 1`; or at [`V_CAP`]) and at `theta_A = +-pi`, where it goes on from the
/// opposite side (the crossing point ends one piece and, shifted by `2 pi`, starts the
/// next). A closed line repeats its first point at the end.
///
/// Each point is an equilibrium with `theta_0 = theta_A - theta_S`,
/// `theta_l = theta_A + theta_S` (eqn `thetasymeasym`) and null moment at `end` to
/// rounding; see [`trace`] for the equilibria themselves.
pub fn hinge_curves(d: f64, m_max: u32, opts: HingeOptions) -> Vec<HingeCurve> {
    trace(d, m_max, opts).into_iter().map(|t| t.curve).collect()
}

/// A grey line with the equilibrium at each of its points.
#[derive(Debug, Clone)]
pub struct Traced {
    pub curve: HingeCurve,
    /// `shapes[i]` is the equilibrium at point `i`, `Shape::at(family, ends, beta, v)`
    /// with `ends` the point's `(theta_A, theta_S)` (to rounding), zero curvature at the
    /// hinge end
    pub shapes: Vec<Shape>,
}

/// [`hinge_curves`] with the rebuilt equilibria ([`Traced::shapes`]).
pub fn trace(d: f64, m_max: u32, opts: HingeOptions) -> Vec<Traced> {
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
    let grid = grid(d, opts, threads);
    let m_max = m_max.min(M_LIMIT);
    // the side sigma = -1 is traced; sigma = +1 is its image by Conf. c
    let branches: Vec<Branch> = (0..=m_max).map(|m| Branch::new(m, -1.0)).collect();
    let mut specs: Vec<Vec<Spec>> = Vec::new();
    for (br, run) in runs(d, &grid, &branches, threads) {
        specs.extend(pieces(br, d, &run));
    }
    let flat: Vec<Spec> = specs.iter().flatten().copied().collect();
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

/// The zero contours of `f` for each branch on the grid, as runs of refined points (one
/// per crossed grid edge, in order along the contour; a closed contour repeats its first
/// point at the end; a failed refinement splits a run).
fn runs(d: f64, grid: &Grid, branches: &[Branch], threads: usize) -> Vec<(Branch, Vec<Param>)> {
    let (nv, nw) = (grid.vs.len(), grid.nw());
    let ed = Edges { nv, nw };
    let mut paths: Vec<(Branch, Path)> = Vec::new();
    for &br in branches {
        let vals: Vec<Option<f64>> = grid
            .samples
            .iter()
            .map(|s| s.as_ref().map(|s| br.f(s, d)))
            .collect();
        for p in contours(&vals, nv, nw) {
            paths.push((br, p));
        }
    }
    // every crossing refined at once
    let jobs: Vec<(Branch, usize)> = paths
        .iter()
        .flat_map(|(br, p)| p.edges.iter().map(move |&e| (*br, e)))
        .collect();
    let refined: Vec<Option<Param>> = with_pool(threads, || {
        jobs.par_iter()
            .map(|&(br, e)| refine(br, d, grid, ed.edge(e)))
            .collect()
    });
    let mut out = Vec::new();
    let mut next = refined.into_iter();
    for (br, path) in &paths {
        let mut pts: Vec<Option<Param>> = next.by_ref().take(path.edges.len()).collect();
        if path.closed {
            if let Some(first) = pts.first().copied() {
                pts.push(first);
            }
        }
        for run in pts.split(|p| p.is_none()) {
            let run: Vec<Param> = run.iter().flatten().copied().collect();
            if run.len() >= 2 {
                out.push((*br, run));
            }
        }
    }
    out
}

/// The curve of a run of rebuilt points (`theta_A` clamped into `[-pi, pi]`: the
/// crossing points at `+-pi` are there to rounding).
fn curve_of<'a>(family: Family, end: u8, pts: impl Iterator<Item = (&'a Shape, bool)>) -> Traced {
    let mut c = HingeCurve {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn grid_of(d: f64) -> Grid {
        grid(d, HingeOptions::default(), 1)
    }

    /// The side `sigma = +1`, traced directly, is the image by Conf. c of `sigma = -1`
    /// (`omega -> -omega` at the same `v`): what [`trace`] relies on.
    #[test]
    fn sigma_plus_is_the_mirror_of_sigma_minus() {
        for d in [0.3, 0.6] {
            let g = grid_of(d);
            for m in 0..=2 {
                let minus: Vec<Param> = runs(d, &g, &[Branch::new(m, -1.0)], 1)
                    .into_iter()
                    .flat_map(|(_, r)| r)
                    .collect();
                let plus: Vec<Param> = runs(d, &g, &[Branch::new(m, 1.0)], 1)
                    .into_iter()
                    .flat_map(|(_, r)| r)
                    .collect();
                assert!(!minus.is_empty(), "d={d} m={m}: no line");
                let near = |p: &Param, set: &[Param]| {
                    set.iter()
                        .map(|q| (p.v - q.v).abs() / (1.0 + p.v) + (p.omega + q.omega).abs())
                        .fold(f64::INFINITY, f64::min)
                };
                for p in &plus {
                    assert!(near(p, &minus) < 1e-9, "d={d} m={m}: {p:?} has no mirror");
                }
                for p in &minus {
                    assert!(near(p, &plus) < 1e-9, "d={d} m={m}: {p:?} has no mirror");
                }
            }
        }
    }

    /// The pairings left out, `(m, p = 0)` hinged at `omega_0 = +pi/2` and `(m, 1)` at
    /// `-pi/2`, are the states of `(m - 1, 1)` and `(m - 1, 0)` on the same side: the same
    /// `f` at every sample (and the same shape), so tracing them would repeat lines.
    #[test]
    fn the_other_pairings_repeat_the_family_below() {
        let d = 0.6;
        let g = grid_of(d);
        for m in 1..=3 {
            for (p, sigma) in [(0u8, 1.0), (1, -1.0)] {
                let odd = Branch { m, p, sigma };
                let below = Branch::new(m - 1, sigma);
                let mut compared = 0;
                // (below v ~ 12: beyond, the hinge's F(pi/2 rounded) falls short of K by
                // 6e-17 cosh(v), and the two parametrisations by twice that)
                for s in g.samples.iter().flatten().filter(|s| s.row.v < 12.0) {
                    let (Some(a), Some(b)) = (odd.chord(s), below.chord(s)) else {
                        continue;
                    };
                    compared += 1;
                    let tol = 1e-11 * (1.0 + s.row.big_k);
                    assert!(
                        (a.0 - b.0).abs() < tol && (a.1 - b.1).abs() < tol,
                        "m={m} p={p}: {a:?} vs {b:?} at v={} omega={}",
                        s.row.v,
                        s.omega
                    );
                }
                assert!(compared > 1000);
            }
        }
    }

    /// Marching squares on synthetic fields: a circle is one closed path, a line across
    /// the grid an open one from edge to edge, two circles (a saddle between them) two
    /// paths; consecutive edges of a path always share a cell.
    #[test]
    fn contours_of_synthetic_fields() {
        let (nv, nw) = (41, 31);
        let field = |f: &dyn Fn(f64, f64) -> f64| -> Vec<Option<f64>> {
            (0..nv)
                .flat_map(|i| (0..nw).map(move |j| (i, j)))
                .map(|(i, j)| Some(f(i as f64 / 10.0 - 2.0, j as f64 / 10.0 - 1.5)))
                .collect()
        };
        let ed = Edges { nv, nw };
        // consecutive edges of a path share a cell
        let adjacent = |a: usize, b: usize| {
            let cells = |e: Edge| -> Vec<(usize, usize)> {
                match e {
                    Edge::V { i, j } => vec![(i, j), (i, j.wrapping_sub(1))],
                    Edge::W { i, j } => vec![(i, j), (i.wrapping_sub(1), j)],
                }
            };
            let (ca, cb) = (cells(ed.edge(a)), cells(ed.edge(b)));
            ca.iter().any(|c| cb.contains(c))
        };
        let circle = contours(&field(&|x, y| x * x + y * y - 1.0), nv, nw);
        assert_eq!(circle.len(), 1);
        assert!(circle[0].closed && circle[0].edges.len() > 40);
        let line = contours(&field(&|x, y| y - 0.3 * x - 0.05), nv, nw);
        assert_eq!(line.len(), 1);
        assert!(!line[0].closed);
        let two = contours(
            &field(&|x, y| ((x - 1.0).powi(2) + y * y - 0.9) * ((x + 1.0).powi(2) + y * y - 0.9)),
            nv,
            nw,
        );
        assert_eq!(two.len(), 2);
        for p in circle.iter().chain(&line).chain(&two) {
            for w in p.edges.windows(2) {
                assert!(
                    adjacent(w[0], w[1]),
                    "{:?} {:?}",
                    ed.edge(w[0]),
                    ed.edge(w[1])
                );
            }
        }
    }

    #[test]
    fn brent_finds_a_simple_root() {
        let g = |x: f64| x * x - 2.0;
        let r = brent(g, 0.0, 2.0, g(0.0), g(2.0));
        assert!((r - 2f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn exact_hinge_search_many() {
        let mut x: u64 = 0x1234_5678;
        let mut rnd = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut fails = 0;
        for i in 0..20000 {
            let v = 1e-3 * (30e3f64).powf(rnd());
            let beta = -7.0 + 14.0 * rnd();
            let omega = if i % 10 == 0 {
                FRAC_PI_2
            } else {
                -1.5 + 3.0 * rnd()
            };
            let br = Branch::new((i % 3) as u32, if i % 2 == 0 { -1.0 } else { 1.0 });
            if rebuild(br, 0.5, Param { v, omega }, beta).is_none() {
                fails += 1;
                eprintln!("fail v={v} beta={beta} omega={omega} {br:?}");
            }
        }
        assert_eq!(fails, 0);
    }

    #[test]
    fn exact_hinge_search() {
        // for moduli across the range the rebuilt end amplitude is exactly +-pi/2
        for v in [1e-3, 0.05, 0.4, 1.0, 3.0, 8.0, 17.0, 25.0] {
            for beta in [-3.0, -0.7, 0.0, 0.2, 2.9] {
                let br = Branch::new(1, -1.0);
                let p = Param { v, omega: 0.3 };
                let sh = rebuild(br, 0.5, p, beta).expect("an exact hinge");
                assert_eq!(sh.amp0, -FRAC_PI_2);
                assert!(sh.curvature(0.0).unwrap().abs() < 1e-13 * (1.0 + sh.gamma_l()));
            }
        }
    }
}
