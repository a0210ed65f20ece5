//! The sampling of both windows at one end condition (eqn `sistPOSnoflex`): the part that
//! does not depend on `theta_A` ([`Frame`], shared by a map's column at fixed `d` and
//! `theta_S`), its columns in `beta' = beta - theta_A`, and the cells of one end condition
//! (the frame rotated to `theta_A`, the non-inflectional window closed around one period
//! of `beta`).

use super::cell::{may_hold_values, Cell};
use super::sample::{complete_batch, fed_batch, non_ab, Complete, Inflectional, NonTrig, Sample};
use super::window::{v_min, v_offsets, v_top, Resolution};
use crate::ends::Ends;
use crate::shape::Family;
use std::f64::consts::PI;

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

/// One column of samples at `beta' = beta - theta_A`: per row, one [`Pre`] per family,
/// row after row in one vector (row `j`, family `f` at `j * families + f`).
#[derive(Debug, Clone, PartialEq)]
struct Column {
    beta_p: f64,
    rows: Vec<Pre>,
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
    /// the complete integrals of the non-inflectional rows
    non_complete: Vec<Option<Complete>>,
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
            non_complete: complete_batch(&non_rows),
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
        let pts = Inflectional::column(frame_ends, beta_p, &vs);
        let mut rows = Vec::with_capacity(pts.len() * fams.len());
        for pt in &pts {
            match pt {
                Some(pt) => rows.extend(fams.iter().map(|&(m, p)| pt.ab(m, p))),
                None => rows.extend(std::iter::repeat_n(None, fams.len())),
            }
        }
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
    /// [`Shape::with_modulus`](crate::shape::Shape::with_modulus)).
    fn non_column(&self, frame_ends: Ends, rows: &[Option<Complete>], beta_p: f64) -> Column {
        let chi0 = 0.5 * (frame_ends.theta_0 - beta_p);
        let chil = 0.5 * (frame_ends.theta_l - beta_p);
        let items: Vec<(&Complete, f64)> = rows
            .iter()
            .flatten()
            .flat_map(|cp| [(cp, chi0), (cp, chil)])
            .collect();
        let fed = fed_batch(&items);
        let trig = NonTrig::new(chi0, chil);
        let mut next = fed.chunks(2);
        let rows = rows
            .iter()
            .map(|cp| {
                let cp = cp.as_ref()?;
                let pair = next.next()?;
                non_ab(cp, &trig, pair[0], pair[1])
            })
            .collect();
        Column { beta_p, rows }
    }

    fn non_inflectional_columns(&mut self, frame_ends: Ends) -> Vec<Column> {
        let nb = self.res.beta;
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
            .map(|b| self.non_column(frame_ends, &self.non_complete, b))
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
        self.infl_cells(ta, frame_ends, &mut out);
        self.non_cells(ta, frame_ends, &mut out);
        out
    }

    /// A column rotated to `theta_A`: `beta` and the residual of every row and family, row
    /// after row in one vector (every row of a column holds one sample per family, so row
    /// `j`, family `f` is at `j * families + f`: one allocation a column, not one a row).
    fn rotated(&self, ta: f64, col: &Column) -> (f64, Vec<Sample>) {
        let beta = ta + col.beta_p;
        let (sb, cb) = beta.sin_cos();
        let rows = col
            .rows
            .iter()
            .map(|pre| {
                pre.and_then(|[a, b]| {
                    let r = [a - self.d * cb, b - self.d * sb];
                    (r[0].is_finite() && r[1].is_finite()).then_some(r)
                })
            })
            .collect();
        (beta, rows)
    }

    /// The inflectional cells of [`Frame::cells`]: the frame's columns and those at
    /// `beta = j pi` inside the window.
    fn infl_cells(&self, ta: f64, frame_ends: Ends, out: &mut Vec<Cell>) {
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
        let rows = self.infl_offsets.len();
        let nf = fams.len();
        let infl: Vec<(f64, Vec<Sample>)> = infl.iter().map(|c| self.rotated(ta, c)).collect();
        let offsets = &self.infl_offsets[..rows];
        for w in infl.windows(2) {
            let ((b0, c0), (b1, c1)) = (&w[0], &w[1]);
            // rows j and j + 1 of both columns, family after family (no indexing)
            let lower = c0.chunks_exact(nf).zip(c1.chunks_exact(nf));
            let upper = c0.chunks_exact(nf).zip(c1.chunks_exact(nf)).skip(1);
            for (((lo0, lo1), (hi0, hi1)), v) in lower.zip(upper).zip(offsets.windows(2)) {
                let (v0, v1) = (v[0], v[1]);
                let corners = lo0.iter().zip(lo1).zip(hi1).zip(hi0);
                for ((((a, b), c), dd), &(m, p)) in corners.zip(&fams) {
                    if let (Some(a), Some(b), Some(c), Some(dd)) = (*a, *b, *c, *dd) {
                        if may_hold_values([a, b, c, dd]) {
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
    }

    /// The non-inflectional cells of [`Frame::cells`]: one period of `beta` around
    /// `theta_A`, closed around.
    fn non_cells(&self, ta: f64, frame_ends: Ends, out: &mut Vec<Cell>) {
        // non-inflectional: one period of beta around theta_A, closed around
        let mut non: Vec<std::borrow::Cow<'_, Column>> =
            self.non.iter().map(std::borrow::Cow::Borrowed).collect();
        for j in [-2.0, -1.0, 0.0, 1.0, 2.0] {
            let bp = j * PI - ta;
            if bp > -PI && bp < PI && !self.non.iter().any(|c| c.beta_p == bp) {
                non.push(std::borrow::Cow::Owned(self.non_column(
                    frame_ends,
                    &self.non_complete,
                    bp,
                )));
            }
        }
        non.sort_by(|a, b| a.beta_p.total_cmp(&b.beta_p));
        let non: Vec<(f64, Vec<Sample>)> = non.iter().map(|c| self.rotated(ta, c)).collect();
        let nb = non.len();
        for i in 0..nb {
            let ((b0, c0), (b1, c1)) = (&non[i], &non[(i + 1) % nb]);
            // the cell that closes the period: its far side one period on
            let b1 = if i + 1 == nb { b1 + 2.0 * PI } else { *b1 };
            for j in 0..self.non_rows.len().saturating_sub(1) {
                // one family: row j is sample j
                let corners = [c0[j], c1[j], c1[j + 1], c0[j + 1]];
                let (v0, v1) = (self.non_rows[j], self.non_rows[j + 1]);
                if let [Some(a), Some(b), Some(c), Some(dd)] = corners {
                    if may_hold_values([a, b, c, dd]) {
                        out.push(Cell {
                            family: Family::NonInflectional,
                            corners: [(*b0, v0), (b1, v0), (b1, v1), (*b0, v1)],
                            values: [a, b, c, dd],
                        });
                    }
                }
            }
        }
    }
}
