//! The events along a followed branch besides its end (paper Sect. 4.1, the lines of the
//! domain maps, Figs. `fig_incremdxp06`, `fig_collectiond1`-`fig_collectiond2`; Sect. 4.3):
//! the grey lines crossed (an inflection point through an end: an `m` change, dashed, or a
//! `p` change, continuous), located by bisection and solved on the line
//! ([`family_events`], [`grey_point`]), and the crossings of `theta_S = (2j + 1) pi`
//! (dash-dotted: where the representation in the domain map shifts, eqns `shifting`,
//! `shiftingrule`; [`shift_events`]), and where the followed state first touches itself
//! (Sect. 3.4, Fig. `fig_selfcomp`: [`contact_events`], located by bisection on
//! [`Shape::self_contact`] of the centreline, zero thickness). The pitchforks are in
//! [`super::pitchfork`].

use super::step::{FollowOptions, Step};
use crate::path::Path;
use snaprs_elastica::bracket::v_min;
use snaprs_elastica::{continued, Family, Shape};
use std::f64::consts::PI;

/// What happens to the followed state at an [`Event`] (paper Sect. 4.1, the lines of the
/// domain maps, and Sect. 4.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// an inflection point crosses an end, `p` kept (dashed grey line)
    MChange,
    /// an inflection point crosses an end and `p` flips (continuous grey line)
    PChange,
    /// `theta_S` crosses an odd multiple of `pi` (dash-dotted grey line): the state varies
    /// smoothly, its representation in the domain map shifts (eqn `shiftingrule`)
    Shift,
    /// the followed state stops being stable, or its branch ends, and stable branches go
    /// on from it (a pitchfork, red spot): [`Event::branches`] lists them
    Bifurcation,
    /// the centreline first touches itself (Sect. 3.4: [`Shape::self_contact`] of zero
    /// thickness switches to touching; `before` clear of itself, `after` touching)
    SelfContact,
}

/// An event along the path, at `tau` (within [`FollowOptions::tol`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    pub kind: EventKind,
    pub tau: f64,
    /// the state just before (for a bifurcation: the critical state at `tau`)
    pub before: Shape,
    /// the state just after (for a bifurcation: the branch followed on)
    pub after: Shape,
    /// at a bifurcation, the stable branches beyond it (at [`Event::beyond`]), ordered by
    /// `M_0` then `p`; empty for the other kinds
    pub branches: Vec<Shape>,
    /// at a bifurcation, the `tau` at which the branches were found
    pub beyond: f64,
}

/// The `m` and `p` changes between consecutive steps (grey lines crossed), each located
/// by bisection on "continued from the step before keeps its family" to `tol`; not
/// across a bifurcation (there the change is the bifurcation's).
pub(super) fn family_events(
    path: &Path,
    steps: &[Step],
    known: &[Event],
    opts: FollowOptions,
) -> Vec<Event> {
    let mut out = Vec::new();
    for w in steps.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        if a.shape.family == b.shape.family
            || known
                .iter()
                .any(|e| e.tau >= a.tau - opts.tol && e.beyond <= b.tau + opts.tol)
        {
            continue;
        }
        let (mut lo, mut hi, mut hi_shape) = (a.tau, b.tau, b.shape);
        let mut lo_shape = a.shape;
        while hi - lo > opts.tol {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            match continued(&lo_shape, path.at(mid), opts.m_max) {
                Some(sh) if sh.family == a.shape.family => {
                    lo = mid;
                    lo_shape = sh;
                }
                Some(sh) => {
                    hi = mid;
                    hi_shape = sh;
                }
                None => break,
            }
        }
        // the line itself: the state of either family on its window's edge (an end's
        // curvature null), solved for directly; the bisection's bracket where that fails
        let line = [a.shape.family, hi_shape.family]
            .into_iter()
            .find_map(|f| grey_point(path, f, lo_shape.beta, 0.5 * (lo + hi)))
            .filter(|(t, _)| *t >= a.tau - opts.tol && *t <= b.tau + opts.tol);
        if let Some((t, sh)) = line {
            // the states either side, `tol` from the line (on it the curvature at an end
            // vanishes, and with it the sign that defines `p` there)
            // (continued from the steps before and after: on the followed branch)
            (lo, hi) = (t, t);
            let near = |from: &Step, tau: f64| {
                continued(&from.shape, path.at(tau.clamp(0.0, 1.0)), opts.m_max)
            };
            lo_shape = near(a, t - opts.tol)
                .filter(|s| s.family == a.shape.family)
                .unwrap_or(sh);
            // (right at the line Newton may fail: nearer the step then, or the step itself)
            hi_shape = [t + opts.tol, t + 1e-3 * (b.tau - t)]
                .into_iter()
                .find_map(|tau| near(b, tau).filter(|s| s.family == b.shape.family))
                .unwrap_or(b.shape);
        }
        let same_p = a.shape.p().ok() == hi_shape.p().ok();
        if same_p && a.shape.inflections() == hi_shape.inflections() {
            // the family's form changed, not the shape's (the separatrix between the
            // non-inflectional family and the inflectional one without inflection point)
            continue;
        }
        let kind = if same_p {
            EventKind::MChange
        } else {
            EventKind::PChange
        };
        out.push(Event {
            kind,
            tau: 0.5 * (lo + hi),
            before: lo_shape,
            after: hi_shape,
            branches: Vec::new(),
            beyond: hi,
        });
    }
    out
}

/// The state of `family` on a grey line crossed by the path (the curvature null at an end:
/// `v` on the window's lower edge, [`v_min`]): Newton on the end conditions in
/// `(beta, tau)` from `(beta, tau)`, the Jacobian by central differences.
pub(super) fn grey_point(path: &Path, family: Family, beta: f64, tau: f64) -> Option<(f64, Shape)> {
    if !matches!(family, Family::Inflectional { .. }) {
        return None;
    }
    let line = GreyLine { path, family };
    line.two_unknowns(beta, tau)
        .or_else(|| line.beta_held(beta, tau))
}

/// The states of `family` on the window's lower edge along `path`, at `(beta, tau)`: where
/// [`grey_point`] looks for the grey line.
struct GreyLine<'a> {
    path: &'a Path,
    family: Family,
}

impl GreyLine<'_> {
    /// The state at `x = (beta, tau)`, `v` on the window's edge.
    fn at(&self, x: [f64; 2]) -> Option<Shape> {
        let ends = self.path.at(x[1]);
        Shape::at(self.family, ends, x[0], v_min(ends, x[0])).ok()
    }

    /// The end-condition residual of [`GreyLine::at`], where finite.
    fn res(&self, x: [f64; 2]) -> Option<[f64; 2]> {
        let r = self.at(x)?.residual();
        r.iter().all(|v| v.is_finite()).then_some(r)
    }

    /// [`grey_point`] in `(beta, tau)`.
    fn two_unknowns(&self, beta: f64, tau: f64) -> Option<(f64, Shape)> {
        let mut x = [beta, tau];
        let mut r = self.res(x)?;
        for _ in 0..30 {
            let norm = r[0].abs().max(r[1].abs());
            if norm <= GREY_TOL {
                return self.at(x).map(|sh| (x[1], sh));
            }
            let hs = [1e-7 * (1.0 + x[0].abs()), 1e-8];
            let mut j = [[0.0; 2]; 2];
            for c in 0..2 {
                let (mut xp, mut xm) = (x, x);
                xp[c] += hs[c];
                xm[c] -= hs[c];
                let (rp, rm) = (self.res(xp)?, self.res(xm)?);
                for i in 0..2 {
                    j[i][c] = (rp[i] - rm[i]) / (2.0 * hs[c]);
                }
            }
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if det == 0.0 || !det.is_finite() {
                return None;
            }
            let dx = [
                -(r[0] * j[1][1] - j[0][1] * r[1]) / det,
                -(j[0][0] * r[1] - r[0] * j[1][0]) / det,
            ];
            let mut t = 1.0;
            let mut next = None;
            for _ in 0..20 {
                let xn = [x[0] + t * dx[0], x[1] + t * dx[1]];
                if (0.0..=1.0).contains(&xn[1]) {
                    if let Some(rn) = self.res(xn) {
                        if rn[0].abs().max(rn[1].abs()) < norm {
                            next = Some((xn, rn));
                            break;
                        }
                    }
                }
                t *= 0.5;
            }
            (x, r) = next?;
        }
        None
    }

    /// [`grey_point`] where both ends reach their edge at once (a symmetric shape crossing
    /// both grey lines, `m +- 2`: the edge has a kink in `beta` there): `beta` held, the
    /// secant method on `r_0` in `tau`, `r_1` checked (it vanishes by symmetry).
    fn beta_held(&self, beta: f64, tau: f64) -> Option<(f64, Shape)> {
        let (mut t0, mut t1) = (tau, tau + 1e-7);
        let (mut f0, mut f1) = (self.res([beta, t0])?[0], self.res([beta, t1])?[0]);
        for _ in 0..40 {
            if f1.abs() <= GREY_TOL {
                let r = self.res([beta, t1])?;
                return (r[1].abs() <= 1e2 * GREY_TOL && (0.0..=1.0).contains(&t1))
                    .then(|| self.at([beta, t1]).map(|sh| (t1, sh)))
                    .flatten();
            }
            if f1 == f0 {
                return None;
            }
            let t2 = t1 - f1 * (t1 - t0) / (f1 - f0);
            if !(0.0..=1.0).contains(&t2) {
                return None;
            }
            (t0, f0) = (t1, f1);
            t1 = t2;
            f1 = self.res([beta, t1])?[0];
        }
        None
    }
}

/// Residual to which [`grey_point`] solves.
const GREY_TOL: f64 = 1e-12;

/// Where `theta_S` crosses an odd multiple of `pi` between the first and the last step
/// (exactly: `theta_S` is linear in `tau` along each piece of the path), with the state
/// continued there from the step before.
pub(super) fn shift_events(path: &Path, steps: &[Step], opts: FollowOptions) -> Vec<Event> {
    let (Some(first), Some(last)) = (steps.first(), steps.last()) else {
        return Vec::new();
    };
    let vs = path.vertices();
    let n = vs.len() - 1;
    let mut out = Vec::new();
    for k in 0..n {
        let (t0, t1) = (k as f64 / n as f64, (k + 1) as f64 / n as f64);
        let (s0, s1) = (vs[k].theta_s(), vs[k + 1].theta_s());
        let (lo, hi) = (s0.min(s1), s0.max(s1));
        let mut j = ((lo / PI - 1.0) / 2.0).ceil();
        while (2.0 * j + 1.0) * PI <= hi {
            let target = (2.0 * j + 1.0) * PI;
            j += 1.0;
            if s1 == s0 || target <= lo {
                continue;
            }
            let tau = t0 + (t1 - t0) * (target - s0) / (s1 - s0);
            if tau < first.tau || tau > last.tau {
                continue;
            }
            let before = steps
                .iter()
                .rev()
                .find(|s| s.tau <= tau)
                .expect("tau >= the first step");
            if let Some(sh) = continued(&before.shape, path.at(tau), opts.m_max) {
                out.push(Event {
                    kind: EventKind::Shift,
                    tau,
                    before: sh,
                    after: sh,
                    branches: Vec::new(),
                    beyond: tau,
                });
            }
        }
    }
    out
}

/// Whether a state's centreline touches or crosses itself ([`Shape::touches`]: the
/// `touching` of [`Shape::self_contact`] at zero thickness, a coarse sampling first); a
/// state whose fields fail counts as clear.
fn touching(sh: &Shape) -> bool {
    sh.touches(0.0).unwrap_or(false)
}

/// Where the followed state first touches itself (Sect. 3.4): between consecutive steps
/// the first clear of itself and the second touching, located by bisection on
/// "continued from the clear side and touching" to `tol` in `tau` (the contact switches
/// once there: the least distance falls through 0 linearly in `tau`).
pub(super) fn contact_events(path: &Path, steps: &[Step], opts: FollowOptions) -> Vec<Event> {
    let mut out = Vec::new();
    let mut was = steps.first().map(|s| touching(&s.shape));
    for w in steps.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let now = touching(&b.shape);
        if was == Some(false) && now {
            let (mut lo, mut hi) = (a.tau, b.tau);
            let (mut lo_shape, mut hi_shape) = (a.shape, b.shape);
            while hi - lo > opts.tol {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let Some(sh) = continued(&lo_shape, path.at(mid), opts.m_max) else {
                    break;
                };
                if touching(&sh) {
                    hi = mid;
                    hi_shape = sh;
                } else {
                    lo = mid;
                    lo_shape = sh;
                }
            }
            out.push(Event {
                kind: EventKind::SelfContact,
                tau: 0.5 * (lo + hi),
                before: lo_shape,
                after: hi_shape,
                branches: Vec::new(),
                beyond: hi,
            });
        }
        was = Some(now);
    }
    out
}
