//! Where the roots of each family lie: the residual of eqn `sistPOSnoflex` sampled on a
//! grid over the family's window in `(beta, v = atanh k)`, and the cells where both of its
//! components change sign, each a seed for Newton.
//!
//! One sample of the inflectional window serves every `(m, p)`: the end amplitudes are
//! `omega_0 = asin(sin chi_0 / eta)` and `omega_l = +-asin(sin chi_l / eta) + m pi`, so
//! `F(omega_l) = +-F(.) + 2 m K` and the same for `E` (eqn `sistPOSnoflex`): four
//! incomplete integrals and the complete pair per sample, whatever `m_max`.

use crate::ends::Ends;
use crate::separatrix::{self, V_SEPARATRIX};
use crate::shape::{Family, Shape};
use snaprs_elliptic::{reduce_pi, rf_rd_lanes, Modulus};
use std::f64::consts::PI;

/// Samples per direction of a window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Resolution {
    /// along `beta`
    pub beta: usize,
    /// along `v`
    pub v: usize,
}

/// The default: every root of the test suite's oracle and of the seed-grid enumerator
/// on the comparison sets is found (see `tests/enumerate.rs`).
pub const RESOLUTION: Resolution = Resolution { beta: 24, v: 24 };

/// Largest `v = atanh k` sampled at end distance `d`: high tension next to `d = l` has
/// `gamma l ~ c / (1 - d)` with `c` the shortening of the boundary layers (at most `8`
/// per layer) and `K ~ gamma l / (2 m)`.
pub fn v_top(d: f64) -> f64 {
    (60.0 + 10.0 / (1.0 - d)).min(1e15)
}

/// Offsets `v_j - v_min` of the samples of a column: linear (`~1.5 / n` apart) for small
/// `v`, where `v ~ k`, growing exponentially up to `v_top`: `top sinh(lambda t)/sinh(lambda)`.
pub fn v_offsets(top: f64, n: usize) -> Vec<f64> {
    const SLOPE: f64 = 1.5;
    // top lambda / sinh(lambda) = SLOPE, by bisection on lambda (decreasing in lambda)
    let (mut lo, mut hi) = (1e-6_f64, 60.0_f64);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if top * mid / mid.sinh() > SLOPE {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let lambda = 0.5 * (lo + hi);
    let last = (n - 1).max(1) as f64;
    (0..n)
        .map(|j| top * (lambda * j as f64 / last).sinh() / lambda.sinh())
        .collect()
}

/// `K`, `E` and `D = (K - E)/k^2` of one modulus from one Carlson pair (DLMF 19.25.1);
/// next to the separatrix `K = v + ln 2`, `E = 1`.
#[derive(Debug, Clone, Copy)]
struct Complete {
    md: Modulus,
    k: f64,
    e: f64,
    d: f64,
}

/// The complete integrals for each `v`, the Carlson pairs on parallel lanes (each lane
/// bitwise the one-lane value).
fn complete_batch(vs: &[f64]) -> Vec<Option<Complete>> {
    let mds: Vec<Option<Modulus>> = vs
        .iter()
        .map(|&v| {
            if v >= V_SEPARATRIX {
                Modulus::from_parts(1.0, 0.0).ok()
            } else {
                Modulus::from_parts(v.tanh(), 1.0 / v.cosh()).ok()
            }
        })
        .collect();
    let mut out = Vec::with_capacity(vs.len());
    for (vc, mc) in vs.chunks(LANES).zip(mds.chunks(LANES)) {
        let mut z = [1.0; LANES];
        for (l, md) in mc.iter().enumerate() {
            if let Some(md) = md {
                z[l] = md.kc2.max(f64::MIN_POSITIVE);
            }
        }
        let (rf, rd) = rf_rd_lanes([0.0; LANES], [1.0; LANES], z);
        for (l, (&v, md)) in vc.iter().zip(mc).enumerate() {
            out.push(md.map(|md| {
                if v >= V_SEPARATRIX {
                    let k = separatrix::complete_k(v);
                    Complete {
                        md,
                        k,
                        e: 1.0,
                        d: k - 1.0,
                    }
                } else {
                    let (k, b) = (rf[l], md.kc2 / 3.0 * rd[l]);
                    Complete {
                        md,
                        k,
                        e: md.kc2.mul_add(k, md.m * b),
                        d: k - b,
                    }
                }
            }));
        }
    }
    out
}

/// Lanes of the batched Carlson evaluations.
const LANES: usize = 4;

/// `(F, E, D)` for many `(modulus, amplitude)` pairs, four Carlson pairs at a time:
/// `F = s R_F`, `D = s^3 R_D / 3`, `E = F - k^2 D` with `x = cos^2 r`, `y = 1 - k^2 sin^2 r`,
/// `z = 1` (DLMF 19.25.5), plus `2 n` complete integrals for `phi = n pi + r`.
fn fed_batch(items: &[(&Complete, f64)]) -> Vec<(f64, f64, f64)> {
    let mut out = Vec::with_capacity(items.len());
    for chunk in items.chunks(LANES) {
        let mut x = [1.0; LANES];
        let mut y = [1.0; LANES];
        let mut red = [reduce_pi(0.0); LANES];
        for (l, &(cp, phi)) in chunk.iter().enumerate() {
            red[l] = reduce_pi(phi);
            let (s, c2) = (red[l].s, red[l].c * red[l].c);
            x[l] = c2;
            y[l] = (cp.md.kc2 * s).mul_add(s, c2);
        }
        let (rf, rd) = rf_rd_lanes(x, y, [1.0; LANES]);
        for (l, &(cp, _)) in chunk.iter().enumerate() {
            let r = red[l];
            let s = r.s;
            let (f, d) = if s == 0.0 {
                (0.0, 0.0)
            } else {
                (r.sign * s * rf[l], r.sign * s * s * s / 3.0 * rd[l])
            };
            let e = (-cp.md.m).mul_add(d, f);
            let two_n = 2.0 * r.n;
            out.push(if two_n == 0.0 {
                (f, e, d)
            } else {
                (
                    two_n.mul_add(cp.k, f),
                    two_n.mul_add(cp.e, e),
                    two_n.mul_add(cp.d, d),
                )
            });
        }
    }
    out
}

/// The residual at one sample: `[r_0, r_1]` of eqn `sistPOSnoflex`, or `None` where the
/// family has no shape (outside its window).
type Sample = Option<[f64; 2]>;

/// The inflectional end integrals at one `(beta, v)`, shared by every `(m, p)`.
struct Inflectional {
    k: f64,
    cos_w0: f64,
    cos_wl: f64,
    f0: f64,
    fl: f64,
    e0: f64,
    el: f64,
    big_k: f64,
    big_e: f64,
}

impl Inflectional {
    /// One column of the window at `beta`: the samples at `vs`, `None` outside it.
    fn column(ends: Ends, beta: f64, vs: &[f64]) -> Vec<Option<Inflectional>> {
        let sc0 = (0.5 * (ends.theta_0 - beta)).sin();
        let scl = (0.5 * (ends.theta_l - beta)).sin();
        let cps = complete_batch(vs);
        let mut items = Vec::with_capacity(2 * vs.len());
        let mut amps = Vec::with_capacity(vs.len());
        for cp in cps.iter() {
            let amp = cp.as_ref().and_then(|cp| {
                let (s0, sl) = (sc0 / cp.md.k, scl / cp.md.k);
                (s0.abs() <= 1.0 && sl.abs() <= 1.0).then(|| (s0.asin(), sl.asin()))
            });
            if let (Some(cp), Some((w0, wl))) = (cp, amp) {
                items.push((cp, w0));
                items.push((cp, wl));
            }
            amps.push(amp);
        }
        // |omega| <= pi/2: no complete integral enters
        let fed = fed_batch(&items);
        let mut next = fed.chunks(2);
        cps.iter()
            .zip(amps)
            .map(|(cp, amp)| {
                let (cp, (w0, wl)) = (cp.as_ref()?, amp?);
                let pair = next.next()?;
                Some(Inflectional {
                    k: cp.md.k,
                    cos_w0: w0.cos(),
                    cos_wl: wl.cos(),
                    f0: pair[0].0,
                    fl: pair[1].0,
                    e0: pair[0].1,
                    el: pair[1].1,
                    big_k: cp.k,
                    big_e: cp.e,
                })
            })
            .collect()
    }

    /// `(A_m(l), B_m(l))` of the family `(m, p)` (the same formulas as
    /// [`Shape::with_modulus`]); the residual is `[A - d cos beta, B - d sin beta]`.
    fn ab(&self, m: u32, p: u8) -> Option<[f64; 2]> {
        let sign_m = if m.is_multiple_of(2) { 1.0 } else { -1.0 };
        let sign_p = if m == 0 || p == 0 { 1.0 } else { -1.0 };
        let two_m = 2.0 * m as f64 * sign_p;
        let ul = two_m.mul_add(self.big_k, sign_m * self.fl);
        let el = two_m.mul_add(self.big_e, sign_m * self.el);
        let len = ul - self.f0;
        if len == 0.0 || !len.is_finite() {
            return None;
        }
        let a = 2.0 * (el - self.e0) / len - 1.0;
        let b = 2.0 * self.k * (sign_m * self.cos_wl - self.cos_w0) / len;
        (a.is_finite() && b.is_finite()).then_some([a, b])
    }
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

/// Lower edge of the inflectional window in `v`: `atanh(max(|sin chi_0|, |sin chi_l|))`,
/// the smallest double whose `tanh` is not below it (so that `|sin chi / eta| <= 1` holds in
/// rounding, with the end that binds exactly at its inflection: the shapes with a null end
/// moment, on a grey line of the maps, lie on this edge and are reached by Newton).
pub fn v_min(ends: Ends, beta: f64) -> f64 {
    window_edge(ends, beta).0
}

/// [`v_min`] and its slope in `beta` (`chi = (theta - beta)/2` of the end that binds:
/// `d atanh|sin chi| / d beta = -sign(sin chi) / (2 cos chi)`).
pub fn window_edge(ends: Ends, beta: f64) -> (f64, f64) {
    // sin itself, as the shape and the samples evaluate it (sin_cos may differ by an ulp)
    let (chi0, chil) = (0.5 * (ends.theta_0 - beta), 0.5 * (ends.theta_l - beta));
    let (s0, sl) = (chi0.sin(), chil.sin());
    let (s, chi) = if s0.abs() >= sl.abs() {
        (s0, chi0)
    } else {
        (sl, chil)
    };
    let c = chi.cos();
    let a = s.abs();
    let mut v = a.atanh();
    // atanh and tanh are each within an ulp or two: a few steps at most
    for _ in 0..8 {
        if !(v.is_finite() && v.tanh() < a) {
            break;
        }
        v = v.next_up();
    }
    if v < 1e-4 {
        (1e-4, 0.0)
    } else {
        (v, -s.signum() / (2.0 * c))
    }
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

/// Rows (in `y = sqrt(v - v_min)`) between the lower edge of the inflectional window and
/// its first regular row.
pub const EDGE_ROWS: usize = 4;

/// Every cell of the inflectional window (all `(m, p)` with `m <= m_max`) and of the
/// non-inflectional one that brackets a root, in a fixed order.
pub fn cells(ends: Ends, m_max: u32, res: Resolution) -> Vec<Cell> {
    Frame::new(ends.d, ends.theta_s(), m_max, res).cells(ends)
}

/// The family's samples before the rotation by `beta`: `(A_m(l), B_m(l))`, so that the
/// residual is `[A - d cos beta, B - d sin beta]`.
type Pre = Option<[f64; 2]>;

/// One column of samples at `beta' = beta - theta_A`: per row, one [`Pre`] per family.
#[derive(Debug, Clone, PartialEq)]
struct Column {
    beta_p: f64,
    rows: Vec<Vec<Pre>>,
}

/// The part of the sampling that does not depend on `theta_A`: at fixed `d` and
/// `theta_S`, the end amplitudes are functions of `beta' = beta - theta_A` alone
/// (`theta_0 - beta = -theta_S - beta'`, `theta_l - beta = theta_S - beta'`), and so are
/// `A_m(l)`, `B_m(l)` and the window's lower edge; only the rotation `d (cos beta,
/// sin beta)` of the chord is not. A map's column at fixed `theta_S` shares one frame; the
/// columns that follow `theta_A` itself (`beta = j pi`, the slivers of `d -> l`) are
/// sampled per end condition ([`Frame::cells`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub d: f64,
    pub theta_s: f64,
    pub m_max: u32,
    pub res: Resolution,
    /// `v - v_min` of the inflectional rows, and `v` of the non-inflectional ones
    infl_offsets: Vec<f64>,
    non_rows: Vec<f64>,
    infl: Vec<Column>,
    non: Vec<Column>,
    /// `[lo', hi']`: the inflectional window in `beta'`
    infl_window: (f64, f64),
    /// spacing of the regular columns (inflectional, non-inflectional)
    steps: (f64, f64),
}

/// The inflectional families sampled, in their order in [`Column::rows`].
fn infl_families(m_max: u32) -> Vec<(u32, u8)> {
    std::iter::once((0, 0))
        .chain((1..=m_max).flat_map(|m| [(m, 0), (m, 1)]))
        .collect()
}

/// Lowest sample of the non-inflectional rows next to `xi = 0` (the force-free circular
/// arc), and the first regular one.
const V_FIRST: f64 = 1e-8;
const V_MIN: f64 = 1e-3;

impl Frame {
    /// The `theta_A`-independent samples at end distance `d` and `theta_S`.
    pub fn new(d: f64, theta_s: f64, m_max: u32, res: Resolution) -> Frame {
        let offsets = v_offsets(v_top(d), res.v);
        // next to the window's lower edge the residual grows like sqrt(v - v_min): rows
        // there evenly spaced in y = sqrt(v - v_min) up to the first regular row, so that
        // the small pockets of sign next to the edge (roots where m changes) are sampled
        let mut edge = offsets.clone();
        if let Some(&first) = offsets.get(1) {
            edge.extend((1..EDGE_ROWS).map(|j| first * (j as f64 / EDGE_ROWS as f64).powi(2)));
            edge.sort_by(f64::total_cmp);
        }
        let non_rows: Vec<f64> = (0..offsets.len())
            .map(|j| if j == 0 { V_FIRST } else { V_MIN + offsets[j] })
            .collect();
        // the end conditions in the frame: theta_A = 0
        let frame_ends = Ends {
            d,
            theta_0: -theta_s,
            theta_l: theta_s,
        };
        let mut f = Frame {
            d,
            theta_s,
            m_max,
            res,
            infl_offsets: edge,
            non_rows,
            infl: Vec::new(),
            non: Vec::new(),
            infl_window: (theta_s.abs() - PI, PI - theta_s.abs()),
            steps: (0.0, 0.0),
        };
        f.infl = f.inflectional_columns(frame_ends);
        f.non = f.non_inflectional_columns(frame_ends);
        f
    }

    /// The inflectional samples at `beta'` (frame ends: `theta_A = 0`).
    fn infl_column(&self, frame_ends: Ends, beta_p: f64) -> Column {
        let fams = infl_families(self.m_max);
        let v0 = v_min(frame_ends, beta_p);
        let vs: Vec<f64> = self.infl_offsets.iter().map(|&dv| v0 + dv).collect();
        let rows = Inflectional::column(frame_ends, beta_p, &vs)
            .into_iter()
            .map(|pt| match pt {
                Some(pt) => fams.iter().map(|&(m, p)| pt.ab(m, p)).collect(),
                None => vec![None; fams.len()],
            })
            .collect();
        Column { beta_p, rows }
    }

    fn inflectional_columns(&mut self, frame_ends: Ends) -> Vec<Column> {
        let (lo, hi) = self.infl_window;
        if hi <= lo {
            return Vec::new();
        }
        // columns from just inside the window's ends (where eta_min = 1) across it, plus
        // - the kinks of the lower boundary eta_min(beta) = max(|sin chi_0|, |sin chi_l|)
        //   at beta = theta_A + j pi (a chord across a kink would cut off the roots just
        //   above it),
        // - (per end condition, in `cells`) the force along the chord, beta = j pi: next
        //   to d = l the roots lie in slivers |beta - j pi| < sqrt(2 (1 - d))
        //   (r_0 = A - d cos beta with A -> -+1), which the uniform columns step over
        let nb = self.res.beta.max(2);
        let width = hi - lo;
        // Chebyshev-spaced: denser towards the ends, where v_min(beta) grows fastest
        let mut betas: Vec<f64> = (0..nb)
            .map(|i| {
                let t = i as f64 / (nb - 1) as f64;
                lo + width * (0.5 - 0.5 * (PI * t).cos()).clamp(1e-6, 1.0 - 1e-6)
            })
            .collect();
        // towards the window's ends v_min grows without bound (an end's tangent turns
        // normal to the force): columns graded geometrically there keep the cells in the
        // corners (shapes next to the separatrix with an end on its straight part) from
        // shearing
        let first = 1.0 / (nb - 1) as f64;
        for x in [1e-4, 1e-3, 1e-2, 0.25, 0.5].map(|f| if f < 0.2 { f } else { f * first }) {
            if x < first {
                betas.push(lo + width * x);
                betas.push(hi - width * x);
            }
        }
        let step = width / (nb - 1) as f64;
        self.steps.0 = step;
        let (b0, b1) = (betas[0], betas[nb - 1]);
        for j in [-2.0, -1.0, 0.0, 1.0, 2.0] {
            // around a kink both ends are near zero curvature: columns at a quarter and
            // half step on either side resolve the pockets of sign there
            let kink = j * PI;
            for special in
                std::iter::once(kink).chain([-0.5, -0.25, 0.25, 0.5].map(|f| kink + f * step))
            {
                if special > b0 && special < b1 {
                    betas.push(special);
                }
            }
        }
        betas.sort_by(f64::total_cmp);
        betas
            .into_iter()
            .map(|b| self.infl_column(frame_ends, b))
            .collect()
    }

    /// The non-inflectional samples at `beta'` (`A = 1 - 2 (D_l - D_0) / len`,
    /// `B = 2 (sin^2 chi_0 - sin^2 chi_l) / ((dn_l + dn_0) len)`, as in
    /// [`Shape::with_modulus`]).
    fn non_column(&self, frame_ends: Ends, rows: &[Option<Complete>], beta_p: f64) -> Column {
        let chi0 = 0.5 * (frame_ends.theta_0 - beta_p);
        let chil = 0.5 * (frame_ends.theta_l - beta_p);
        let items: Vec<(&Complete, f64)> = rows
            .iter()
            .flatten()
            .flat_map(|cp| [(cp, chi0), (cp, chil)])
            .collect();
        let fed = fed_batch(&items);
        let (s0, c0) = chi0.sin_cos();
        let (sl, cl) = chil.sin_cos();
        let dsin2 = (chi0 - chil).sin() * (chi0 + chil).sin();
        let mut next = fed.chunks(2);
        let rows = rows
            .iter()
            .map(|cp| {
                let Some(cp) = cp.as_ref() else {
                    return vec![None];
                };
                let Some(pair) = next.next() else {
                    return vec![None];
                };
                let ((f0, _, d0), (fl, _, dl)) = (pair[0], pair[1]);
                let len = fl - f0;
                let dn = |s: f64, c: f64| (cp.md.kc2 * s).mul_add(s, c * c).max(0.0).sqrt();
                let a = 1.0 - 2.0 * (dl - d0) / len;
                let b = 2.0 * dsin2 / ((dn(sl, cl) + dn(s0, c0)) * len);
                vec![(a.is_finite() && b.is_finite()).then_some([a, b])]
            })
            .collect();
        Column { beta_p, rows }
    }

    fn non_inflectional_columns(&mut self, frame_ends: Ends) -> Vec<Column> {
        let nb = self.res.beta;
        let rows = complete_batch(&self.non_rows);
        // uniform over one period of beta' (closed around),
        let mut betas: Vec<f64> = (0..nb)
            .map(|i| -PI + 2.0 * PI * i as f64 / nb as f64)
            .collect();
        // and where an end's amplitude chi = (theta - beta)/2 crosses +-pi/2: next to the
        // separatrix F(chi) steps by 2K across a width ~k' there (the columns at
        // beta = j pi, the slivers of d -> l, follow theta_A: see `cells`)
        let step = 2.0 * PI / nb as f64;
        self.steps.1 = step;
        for j in [-2.0, -1.0, 0.0, 1.0, 2.0] {
            for theta in [frame_ends.theta_0, frame_ends.theta_l] {
                let c = theta - PI + 2.0 * j * PI;
                for special in [c, c - 0.25 * step, c + 0.25 * step] {
                    if special > -PI && special < PI && !betas.contains(&special) {
                        betas.push(special);
                    }
                }
            }
        }
        betas.sort_by(f64::total_cmp);
        betas
            .into_iter()
            .map(|b| self.non_column(frame_ends, &rows, b))
            .collect()
    }

    /// The cells of `ends` (whose `d` and `theta_S` are the frame's, up to rounding): the
    /// frame's columns rotated to `theta_A`, with the columns at `beta = j pi` sampled
    /// here.
    pub fn cells(&self, ends: Ends) -> Vec<Cell> {
        let ta = ends.theta_a();
        let frame_ends = Ends {
            d: self.d,
            theta_0: -self.theta_s,
            theta_l: self.theta_s,
        };
        let mut out = Vec::new();
        // inflectional: the frame's columns and those at beta = j pi inside the window
        let mut infl: Vec<std::borrow::Cow<'_, Column>> =
            self.infl.iter().map(std::borrow::Cow::Borrowed).collect();
        if let (Some(first), Some(last)) = (self.infl.first(), self.infl.last()) {
            for j in [-2.0, -1.0, 0.0, 1.0, 2.0] {
                let bp = j * PI - ta;
                if bp > first.beta_p && bp < last.beta_p {
                    infl.push(std::borrow::Cow::Owned(self.infl_column(frame_ends, bp)));
                }
            }
        }
        infl.sort_by(|a, b| a.beta_p.total_cmp(&b.beta_p));
        let fams = infl_families(self.m_max);
        // each column rotated once: beta and the residual of every row and family
        let rotated = |col: &Column| -> (f64, Vec<Vec<Sample>>) {
            let beta = ta + col.beta_p;
            let (sb, cb) = beta.sin_cos();
            let rows = col
                .rows
                .iter()
                .map(|row| {
                    row.iter()
                        .map(|pre| {
                            pre.and_then(|[a, b]| {
                                let r = [a - self.d * cb, b - self.d * sb];
                                (r[0].is_finite() && r[1].is_finite()).then_some(r)
                            })
                        })
                        .collect()
                })
                .collect();
            (beta, rows)
        };
        let rows = self.infl_offsets.len();
        let infl: Vec<(f64, Vec<Vec<Sample>>)> = infl.iter().map(|c| rotated(c)).collect();
        for w in infl.windows(2) {
            let ((b0, c0), (b1, c1)) = (&w[0], &w[1]);
            for j in 0..rows.saturating_sub(1) {
                for (f, &(m, p)) in fams.iter().enumerate() {
                    let corners = [c0[j][f], c1[j][f], c1[j + 1][f], c0[j + 1][f]];
                    if let [Some(a), Some(b), Some(c), Some(dd)] = corners {
                        if may_hold(corners) {
                            let (v0, v1) = (self.infl_offsets[j], self.infl_offsets[j + 1]);
                            out.push(Cell {
                                family: Family::Inflectional { m, p },
                                corners: [(*b0, v0), (*b1, v0), (*b1, v1), (*b0, v1)],
                                values: [a, b, c, dd],
                            });
                        }
                    }
                }
            }
        }
        // non-inflectional: one period of beta around theta_A, closed around
        let mut non: Vec<std::borrow::Cow<'_, Column>> =
            self.non.iter().map(std::borrow::Cow::Borrowed).collect();
        let complete_rows = if (-2..=2).any(|j| {
            let bp = j as f64 * PI - ta;
            bp > -PI && bp < PI
        }) {
            complete_batch(&self.non_rows)
        } else {
            Vec::new()
        };
        for j in [-2.0, -1.0, 0.0, 1.0, 2.0] {
            let bp = j * PI - ta;
            if bp > -PI && bp < PI && !self.non.iter().any(|c| c.beta_p == bp) {
                non.push(std::borrow::Cow::Owned(self.non_column(
                    frame_ends,
                    &complete_rows,
                    bp,
                )));
            }
        }
        non.sort_by(|a, b| a.beta_p.total_cmp(&b.beta_p));
        let non: Vec<(f64, Vec<Vec<Sample>>)> = non.iter().map(|c| rotated(c)).collect();
        let nb = non.len();
        for i in 0..nb {
            let ((b0, c0), (b1, c1)) = (&non[i], &non[(i + 1) % nb]);
            // the cell that closes the period: its far side one period on
            let b1 = if i + 1 == nb { b1 + 2.0 * PI } else { *b1 };
            for j in 0..self.non_rows.len().saturating_sub(1) {
                let corners = [c0[j][0], c1[j][0], c1[j + 1][0], c0[j + 1][0]];
                let (v0, v1) = (self.non_rows[j], self.non_rows[j + 1]);
                if let [Some(a), Some(b), Some(c), Some(dd)] = corners {
                    if may_hold(corners) {
                        out.push(Cell {
                            family: Family::NonInflectional,
                            corners: [(*b0, v0), (b1, v0), (b1, v1), (*b0, v1)],
                            values: [a, b, c, dd],
                        });
                    }
                }
            }
        }
        out
    }
}
