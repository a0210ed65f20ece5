//! The run: generalised-alpha time integration (Chung and Hulbert 1993) of
//! `M a + C v + f_int(q) = f_ext + f_clamps`, the clamp DOFs prescribed by the keyframes
//! (each step inside one keyframe segment, so the clamp velocities are constant over it),
//! Newton on the free DOFs each step, adaptive steps from the local error estimate, the
//! energy accounts and the dynamic snaps (paper Sect. 5.2).

use crate::clamps::Keyframes;
use crate::element::Section;
use crate::history::{shape_sample, History, Record, Snap, SnapDetector};
use crate::model::{Pattern, Rod, Solver};
use crate::start::{polish, sample};
use crate::{DynamicsError, Effects, Options, INEXTENSIBLE_EA};
use snaprs_elastica::Shape;

const NEWTON_MAX: usize = 12;
/// The step floor (T).
const DT_FLOOR: f64 = 1e-9;
/// Largest `len(shapes_at) (elements + 1)`: the stored shapes (~2.4 GB at the bound).
const SHAPE_VALUES_MAX: usize = 100_000_000;

/// The generalised-alpha parameters for `rho_inf`.
#[derive(Debug, Clone, Copy)]
struct Scheme {
    am: f64,
    af: f64,
    beta: f64,
    gamma: f64,
}

impl Scheme {
    fn new(rho: f64) -> Scheme {
        let am = (2.0 * rho - 1.0) / (rho + 1.0);
        let af = rho / (rho + 1.0);
        let gamma = 0.5 - am + af;
        let beta = 0.25 * (1.0 - am + af).powi(2);
        Scheme {
            am,
            af,
            beta,
            gamma,
        }
    }
}

/// The state at one time: all `3 (N + 1)` DOFs, their velocities and accelerations.
#[derive(Clone)]
struct State {
    t: f64,
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
}

struct Run<'a> {
    rod: Rod,
    alpha: f64,
    sch: Scheme,
    pat: Pattern,
    solver: Solver,
    kf: &'a Keyframes,
    newton_tol: f64,
}

fn check(opts: &Options, effects: &Effects) -> Result<(), DynamicsError> {
    let arg = |arg: &'static str, msg: String| Err(DynamicsError::Argument { arg, msg });
    if !(4..=100_000).contains(&opts.elements) {
        return arg("elements", format!("{} outside [4, 100000]", opts.elements));
    }
    if !(opts.dt.is_finite() && opts.dt > DT_FLOOR) {
        return arg(
            "dt",
            format!("{} must be a finite step above {DT_FLOOR} T", opts.dt),
        );
    }
    if !(opts.tolerance.is_finite() && opts.tolerance > 0.0) {
        return arg(
            "tolerance",
            format!("{} must be finite and > 0", opts.tolerance),
        );
    }
    if !(opts.newton_tolerance.is_finite() && opts.newton_tolerance > 0.0) {
        return arg(
            "newton_tolerance",
            format!("{} must be finite and > 0", opts.newton_tolerance),
        );
    }
    if !(0.0..=1.0).contains(&opts.rho_inf) {
        return arg("rho_inf", format!("{} outside [0, 1]", opts.rho_inf));
    }
    if !(opts.snap_kinetic_energy.is_finite() && opts.snap_kinetic_energy > 0.0) {
        return arg(
            "snap_kinetic_energy",
            format!("{} must be finite and > 0", opts.snap_kinetic_energy),
        );
    }
    if let Some(r) = opts.snap_rearm {
        if !(r.fraction.is_finite() && r.fraction > 0.0 && r.fraction < 1.0) {
            return arg(
                "snap_rearm",
                format!("fraction {} must be in (0, 1)", r.fraction),
            );
        }
        if !(r.window.is_finite() && r.window >= 0.0) {
            return arg(
                "snap_rearm",
                format!("window {} must be finite and >= 0 T", r.window),
            );
        }
    }
    // every stored shape holds ~3 (elements + 1) numbers, all of them kept to the end
    if opts.shapes_at.len().saturating_mul(opts.elements + 1) > SHAPE_VALUES_MAX {
        return arg(
            "shapes_at",
            format!(
                "{} times with {} elements outside the allowed range: len(shapes_at) \
                 (elements + 1) <= {SHAPE_VALUES_MAX}",
                opts.shapes_at.len(),
                opts.elements
            ),
        );
    }
    if let Some(s) = opts.sample_every {
        if !(s.is_finite() && s > 0.0) {
            return arg("sample_every", format!("{s} must be finite and > 0"));
        }
    }
    if let Some(ea) = effects.axial_stiffness {
        if !(ea.is_finite() && ea >= 10.0) {
            return arg(
                "axial_stiffness",
                format!("{ea} must be finite and >= 10 B/l^2"),
            );
        }
    }
    if let Some(r) = effects.damping {
        if !(r.mass.is_finite() && r.mass >= 0.0) {
            return arg(
                "rayleigh_mass",
                format!("{} must be finite and >= 0", r.mass),
            );
        }
        if !(r.stiffness.is_finite() && r.stiffness >= 0.0) {
            return arg(
                "rayleigh_stiffness",
                format!("{} must be finite and >= 0", r.stiffness),
            );
        }
    }
    if let Some(c) = effects.contact {
        if !(c.thickness.is_finite() && c.thickness > 0.0 && c.thickness < 0.5) {
            return arg(
                "thickness",
                format!("{} must be finite, > 0 and < 0.5 l", c.thickness),
            );
        }
        if !(c.stiffness.is_finite() && c.stiffness > 0.0) {
            return arg(
                "contact_stiffness",
                format!("{} must be finite and > 0", c.stiffness),
            );
        }
    }
    if let Some(g) = effects.gravity {
        if !g.iter().all(|x| x.is_finite()) {
            return arg("gravity", format!("{g:?} must be finite"));
        }
    }
    Ok(())
}

/// A whole run from the exact equilibrium `start` (which must lie at the first keyframe)
/// along the keyframes. `control(fraction_done)` is called after every step; returning
/// `false` stops the run with [`DynamicsError::Cancelled`].
pub fn simulate(
    kf: &Keyframes,
    start: &Shape,
    effects: &Effects,
    opts: &Options,
    control: &mut dyn FnMut(f64) -> bool,
) -> Result<History, DynamicsError> {
    check(opts, effects)?;
    let e = start.ends;
    let off = (e.d - kf.d[0]).abs().max((e.theta_0 - kf.theta_0[0]).abs());
    if off.max((e.theta_l - kf.theta_l[0]).abs()) > 1e-9 {
        return Err(DynamicsError::Argument {
            arg: "start",
            msg: format!(
                "its ends (d, theta_0, theta_l) = ({}, {}, {}) are not the first keyframe's ({}, {}, {})",
                e.d, e.theta_0, e.theta_l, kf.d[0], kf.theta_0[0], kf.theta_l[0]
            ),
        });
    }
    let ea = effects.axial_stiffness.unwrap_or(INEXTENSIBLE_EA);
    let rod = Rod {
        elements: opts.elements,
        section: Section { ea, ga: ea, b: 1.0 },
        rotary: 1.0 / ea,
        weight: effects.gravity,
        beta: effects.damping.map(|r| r.stiffness).filter(|&b| b > 0.0),
        contact: effects.contact,
    };
    let mut q = sample(start, opts.elements)?;
    let start_iterations = polish(&rod, &mut q)?;
    let pat = Pattern::new(opts.elements);
    let mut run = Run {
        rod,
        alpha: effects.damping.map_or(0.0, |r| r.mass),
        sch: Scheme::new(opts.rho_inf),
        solver: Solver::new(&pat),
        pat,
        kf,
        newton_tol: opts.newton_tolerance,
    };
    let mut hist = History {
        elements: opts.elements,
        dt: opts.dt,
        dt_min: f64::INFINITY,
        start_iterations,
        ..History::default()
    };
    run.go(q, opts, &mut hist, control)?;
    Ok(hist)
}

/// What the accounts need of an accepted state.
struct Accounts {
    clamp: [f64; 6],
    kinetic: f64,
    elastic: f64,
    potential: f64,
    contact: f64,
    least: f64,
    power: f64,
}

impl Run<'_> {
    fn accounts(&self, s: &State) -> Accounts {
        let rod = &self.rod;
        let ev = rod.eval(&s.q, &s.v, None);
        let n = 3 * rod.elements;
        let mut clamp = [0.0; 6];
        clamp[..3].copy_from_slice(&ev.force[..3]);
        clamp[3..].copy_from_slice(&ev.force[n..n + 3]);
        let mut kinetic = 0.0;
        for g in 3..n {
            kinetic += 0.5 * rod.mass(g) * s.v[g] * s.v[g];
        }
        let potential = match rod.weight {
            Some([gx, gy]) => (1..rod.elements)
                .map(|i| -rod.h() * (gx * s.q[3 * i] + gy * s.q[3 * i + 1]))
                .sum(),
            None => 0.0,
        };
        let power = ev.power
            + if self.alpha > 0.0 {
                2.0 * self.alpha * kinetic
            } else {
                0.0
            };
        Accounts {
            clamp,
            kinetic,
            elastic: ev.energy,
            potential,
            contact: ev.contact,
            least: ev.least,
            power,
        }
    }

    /// The free DOFs' velocity of the quasi-static motion at `s` under the clamps' rates:
    /// `K_ff v_f = -K_fc v_c`, the coupling `K_fc v_c` by a central difference of the
    /// static force along the clamps' motion.
    fn quasi_static_velocity(&mut self, s: &mut State) -> Result<(), DynamicsError> {
        let statics = Rod {
            beta: None,
            ..self.rod
        };
        let n = 3 * statics.elements;
        let zero = vec![0.0; s.q.len()];
        let eps = 1e-6;
        let (mut qp, mut qm) = (s.q.clone(), s.q.clone());
        for g in (0..3).chain(n..n + 3) {
            qp[g] += eps * s.v[g];
            qm[g] -= eps * s.v[g];
        }
        let (fp, fm) = (
            statics.eval(&qp, &zero, None).force,
            statics.eval(&qm, &zero, None).force,
        );
        let mut r: Vec<f64> = (3..n).map(|g| -(fp[g] - fm[g]) / (2.0 * eps)).collect();
        let mut vals = vec![0.0; self.pat.nnz()];
        statics.eval(&s.q, &zero, Some((&self.pat, &mut vals, 1.0, 0.0)));
        self.solver.factor(&vals).map_err(|_| {
            DynamicsError::Start("the start's tangent stiffness is not positive definite".into())
        })?;
        self.solver.solve(&mut r);
        s.v[3..n].copy_from_slice(&r);
        Ok(())
    }

    /// Impose the clamps at the end of a step on segment `seg`.
    fn clamp(&self, s: &mut State, seg: usize) {
        let (pose, rate) = self.kf.poses(seg, s.t);
        let n = 3 * self.rod.elements;
        for k in 0..3 {
            for (g, j) in [(k, k), (n + k, 3 + k)] {
                s.q[g] = pose[j];
                s.v[g] = rate[j];
                s.a[g] = 0.0;
            }
        }
    }

    /// One step from `s0` of length `h` on segment `seg`: the new state and the Newton
    /// iterations, or `None` if Newton failed.
    fn step(&mut self, s0: &State, h: f64, seg: usize) -> Option<(State, usize)> {
        let Scheme {
            am,
            af,
            beta,
            gamma,
        } = self.sch;
        let rod = self.rod;
        let n = 3 * rod.elements;
        let mut s = State {
            t: s0.t + h,
            q: s0.q.clone(),
            v: s0.v.clone(),
            a: s0.a.clone(),
        };
        // the clamps' rates over this step (one segment: constant)
        let (_, rate) = self.kf.poses(seg, s0.t);
        for g in 3..n {
            s.q[g] = s0.q[g] + h * s0.v[g] + 0.5 * h * h * s0.a[g];
        }
        self.clamp(&mut s, seg);
        let mut v0 = s0.v.clone();
        v0[..3].copy_from_slice(&rate[..3]);
        v0[n..n + 3].copy_from_slice(&rate[3..]);
        let cm = (1.0 - am) / (beta * h * h);
        let cv = (1.0 - af) * gamma / (beta * h);
        let mut qa = vec![0.0; s.q.len()];
        let mut va = vec![0.0; s.q.len()];
        let mut vals = vec![0.0; self.pat.nnz()];
        let mut r = vec![0.0; rod.free()];
        for it in 1..=NEWTON_MAX {
            for g in 3..n {
                s.a[g] = (s.q[g] - s0.q[g] - h * s0.v[g] - h * h * (0.5 - beta) * s0.a[g])
                    / (beta * h * h);
                s.v[g] = s0.v[g] + h * ((1.0 - gamma) * s0.a[g] + gamma * s.a[g]);
            }
            for g in 0..s.q.len() {
                qa[g] = (1.0 - af) * s.q[g] + af * s0.q[g];
                va[g] = (1.0 - af) * s.v[g] + af * v0[g];
            }
            vals.iter_mut().for_each(|x| *x = 0.0);
            let ev = rod.eval(&qa, &va, Some((&self.pat, &mut vals, 1.0 - af, cv)));
            for g in 3..n {
                let m = rod.mass(g);
                let aa = (1.0 - am) * s.a[g] + am * s0.a[g];
                let mut ri = m * aa + self.alpha * m * va[g] + ev.force[g];
                if let Some([gx, gy]) = rod.weight {
                    ri -= rod.h() * [gx, gy, 0.0][g % 3];
                }
                r[g - 3] = -ri;
                vals[self.pat.at(g - 3, g - 3)] += m * (cm + self.alpha * cv);
            }
            self.solver.factor(&vals).ok()?;
            self.solver.solve(&mut r);
            let mut big = 0.0f64;
            for (k, dq) in r.iter().enumerate() {
                s.q[k + 3] += dq;
                big = big.max(dq.abs());
            }
            if !big.is_finite() {
                return None;
            }
            if big < self.newton_tol {
                for g in 3..n {
                    s.a[g] = (s.q[g] - s0.q[g] - h * s0.v[g] - h * h * (0.5 - beta) * s0.a[g])
                        / (beta * h * h);
                    s.v[g] = s0.v[g] + h * ((1.0 - gamma) * s0.a[g] + gamma * s.a[g]);
                }
                return Some((s, it));
            }
        }
        None
    }

    /// The local error estimate of a step (l): `h^2 |beta - 1/6| max |a_1 - a_0|` over the
    /// translations of the free nodes.
    fn error(&self, s0: &State, s1: &State, h: f64) -> f64 {
        let c = h * h * (self.sch.beta - 1.0 / 6.0).abs();
        let mut e = 0.0f64;
        for i in 1..self.rod.elements {
            for g in [3 * i, 3 * i + 1] {
                e = e.max((s1.a[g] - s0.a[g]).abs());
            }
        }
        c * e
    }

    fn go(
        &mut self,
        q: Vec<f64>,
        opts: &Options,
        hist: &mut History,
        control: &mut dyn FnMut(f64) -> bool,
    ) -> Result<(), DynamicsError> {
        let kf = self.kf;
        let effects_contact = self.rod.contact;
        let end = kf.end();
        let nd = q.len();
        let mut s = State {
            t: 0.0,
            q,
            v: vec![0.0; nd],
            a: vec![0.0; nd],
        };
        self.clamp(&mut s, 0);
        // the strip starts moving with the clamps quasi-statically: the velocity of the
        // equilibrium under the clamps' rates (K_ff v_f = -K_fc v_c), no acceleration; a
        // strip at rest under moving clamps would start with an impulse of the damping
        self.quasi_static_velocity(&mut s)?;
        let mut acc = self.accounts(&s);
        let (mut work, mut dissipated) = (0.0, 0.0);
        let record = |hist: &mut History, s: &State, acc: &Accounts, work: f64, dis: f64| {
            hist.push(&Record {
                t: s.t,
                ends: kf.ends_at(s.t),
                clamp: acc.clamp,
                kinetic: acc.kinetic,
                elastic: acc.elastic,
                potential: acc.potential,
                contact: acc.contact,
                least: acc.least,
                dissipated: dis,
                work,
            });
        };
        record(hist, &s, &acc, work, dissipated);
        let mut breaks: Vec<f64> = kf.t[1..].to_vec();
        let mut shape_times: Vec<f64> = opts
            .shapes_at
            .iter()
            .copied()
            .filter(|x| (0.0..=end).contains(x))
            .collect();
        shape_times.sort_by(f64::total_cmp);
        breaks.extend(shape_times.iter().copied().filter(|&x| x > 0.0));
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
        let mut next_shape = 0;
        while next_shape < shape_times.len() && shape_times[next_shape] <= 0.0 {
            hist.shapes.push(shape_sample(0.0, &s.q, self.rod.elements));
            next_shape += 1;
        }
        let mut last_sample = 0.0;
        let mut dt = if opts.adaptive {
            opts.dt.min(1e-3)
        } else {
            opts.dt
        };
        let mut bi = 0;
        let mut snaps = SnapDetector::new(opts.snap_kinetic_energy, opts.snap_rearm);
        while s.t < end {
            while bi < breaks.len() && breaks[bi] <= s.t {
                bi += 1;
            }
            let tb = breaks.get(bi).copied().unwrap_or(end);
            let mut h = dt.min(tb - s.t);
            if s.t + 1.05 * h >= tb {
                h = tb - s.t;
            }
            let seg = kf.segment(s.t);
            let (s1, its) = match self.step(&s, h, seg) {
                Some(x) => x,
                None => {
                    hist.rejected += 1;
                    dt = 0.25 * h;
                    if dt < DT_FLOOR {
                        return Err(DynamicsError::Convergence {
                            t: s.t,
                            msg: format!("Newton failed with steps down to {dt:e} T"),
                        });
                    }
                    continue;
                }
            };
            hist.newton_iterations += its;
            let mut s1 = s1;
            if h == tb - s.t {
                s1.t = tb;
            }
            if opts.adaptive {
                let err = self.error(&s, &s1, h);
                let fac = if err > 0.0 {
                    0.9 * (opts.tolerance / err).cbrt()
                } else {
                    2.0
                };
                if err > opts.tolerance && h > 1e3 * DT_FLOOR {
                    hist.rejected += 1;
                    dt = h * fac.clamp(0.2, 0.9);
                    continue;
                }
                // a step cut short by a breakpoint does not shrink the next one
                let base = if h < dt { dt } else { h };
                dt = (base * fac.clamp(0.5, 2.0)).min(opts.dt);
            }
            let acc1 = self.accounts(&s1);
            let n = 3 * self.rod.elements;
            let mut dw = 0.0;
            for (k, g) in [0, 1, 2, n, n + 1, n + 2].into_iter().enumerate() {
                dw += 0.5 * (acc.clamp[k] + acc1.clamp[k]) * (s1.q[g] - s.q[g]);
            }
            work += dw;
            dissipated += 0.5 * (acc.power + acc1.power) * h;
            if let Some(ts) = snaps.step(s.t, acc.kinetic, s1.t, acc1.kinetic) {
                let snap = Snap::new(ts, kf.ends_at(ts), acc1.kinetic, hist.steps + 1);
                hist.snap.get_or_insert(snap);
                hist.snaps.push(snap);
            }
            if let Some(c) = effects_contact {
                if hist.first_contact.is_none() && acc1.least < c.thickness {
                    hist.first_contact = Some(s1.t);
                }
            }
            hist.steps += 1;
            hist.dt_min = hist.dt_min.min(h);
            s = s1;
            acc = acc1;
            let due = opts
                .sample_every
                .is_none_or(|e| s.t - last_sample >= e * (1.0 - 1e-9));
            if due || s.t >= end {
                record(hist, &s, &acc, work, dissipated);
                last_sample = s.t;
            }
            while next_shape < shape_times.len() && shape_times[next_shape] <= s.t {
                hist.shapes.push(shape_sample(s.t, &s.q, self.rod.elements));
                next_shape += 1;
            }
            if !control(s.t / end) {
                return Err(DynamicsError::Cancelled);
            }
        }
        Ok(())
    }
}
