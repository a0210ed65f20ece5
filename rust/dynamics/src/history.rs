//! What a run returns: the clamp reactions in the analytical model's conventions (paper
//! eqn `eptSP`, Fig. 1), the energy accounts, the dynamic snaps (paper Sect. 5.2: the
//! kinetic energy exceeds a threshold; a later snap once the strip has come to rest again,
//! [`Rearm`], found by [`SnapDetector`] at the integrator's own steps) and the shapes at
//! requested times.

/// One sampled history; all arrays have one entry per recorded time.
///
/// Sign conventions are those of `snaprs_elastica::Shape::{reactions, end_moments}`:
/// `m_l` is the counter-clockwise moment the clamp at `s = l` applies to the strip,
/// `m_0` minus the one the clamp at `s = 0` applies; `(r_x, r_y)` is minus the force the
/// clamp at `s = l` applies (the force the clamp at `s = 0` applies in a static state,
/// where both agree; the paper's Fig. `snapex1` plots the right end's reaction), and
/// `(r_x_0, r_y_0)` the force the clamp at `s = 0` applies.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    pub t: Vec<f64>,
    pub d: Vec<f64>,
    pub theta_0: Vec<f64>,
    pub theta_l: Vec<f64>,
    pub m_0: Vec<f64>,
    pub m_l: Vec<f64>,
    pub r_x: Vec<f64>,
    pub r_y: Vec<f64>,
    pub r_x_0: Vec<f64>,
    pub r_y_0: Vec<f64>,
    /// kinetic energy (B/l)
    pub kinetic: Vec<f64>,
    /// elastic energy, bending plus axial and shear (B/l)
    pub elastic: Vec<f64>,
    /// potential energy of the weight (B/l; zero without gravity)
    pub potential: Vec<f64>,
    /// energy of the self-contact penalty (B/l; zero without self-contact)
    pub contact: Vec<f64>,
    /// least distance between non-neighbouring segments (l; NaN without self-contact)
    pub least_distance: Vec<f64>,
    /// energy dissipated by the Rayleigh damping since `t = 0` (B/l)
    pub dissipated: Vec<f64>,
    /// work done by the clamps since `t = 0` (B/l)
    pub work: Vec<f64>,
    /// the first dynamic snap (`snaps[0]`)
    pub snap: Option<Snap>,
    /// every dynamic snap, in time order: the first crossing of the threshold, then each
    /// crossing after the strip has come to rest again ([`Rearm`])
    pub snaps: Vec<Snap>,
    /// the first recorded time (T) at which two non-neighbouring segments are closer than
    /// the thickness (only with self-contact)
    pub first_contact: Option<f64>,
    pub shapes: Vec<ShapeSample>,
    /// accepted time steps
    pub steps: usize,
    /// rejected (retried) time steps
    pub rejected: usize,
    pub newton_iterations: usize,
    /// Newton iterations of the static solve at `t = 0`
    pub start_iterations: usize,
    pub elements: usize,
    /// the largest step allowed (T)
    pub dt: f64,
    /// the smallest step taken (T)
    pub dt_min: f64,
}

/// A dynamic snap: the kinetic energy crosses the threshold upwards (time interpolated
/// linearly between the two steps around the crossing; the ends there, eqn
/// `thetasymeasym` for `theta_a`, `theta_s`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Snap {
    pub t: f64,
    pub d: f64,
    pub theta_0: f64,
    pub theta_l: f64,
    /// `(theta_0 + theta_l) / 2`
    pub theta_a: f64,
    /// `(theta_l - theta_0) / 2`
    pub theta_s: f64,
    /// the kinetic energy at the end of the step that crossed the threshold (B/l)
    pub kinetic: f64,
    /// that step's number (1 = the first accepted step)
    pub step: usize,
}

impl Snap {
    pub(crate) fn new(t: f64, [d, theta_0, theta_l]: [f64; 3], kinetic: f64, step: usize) -> Snap {
        Snap {
            t,
            d,
            theta_0,
            theta_l,
            theta_a: 0.5 * (theta_0 + theta_l),
            theta_s: 0.5 * (theta_l - theta_0),
            kinetic,
            step,
        }
    }
}

/// When a later snap counts: after a snap, the kinetic energy must stay below
/// `fraction` times the threshold for `window` (T) of the integrator's steps before a
/// new crossing is a new snap. Within a snap's transient the kinetic energy swings
/// through zero twice a period of the lowest modes (about 0.2-0.3 T in Sim. I and II) as
/// it trades with the elastic energy; those swings must not count. The default
/// (`0.1`, `1 T`) is several such periods and shorter than the time between the two snaps
/// of a Sim. I cycle (3.1 T at `Omega = 1`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rearm {
    pub fraction: f64,
    /// T
    pub window: f64,
}

impl Default for Rearm {
    fn default() -> Rearm {
        Rearm {
            fraction: 0.1,
            window: 1.0,
        }
    }
}

/// Finds the dynamic snaps step by step: the first upward crossing of `threshold` by the
/// kinetic energy, then (with a [`Rearm`] rule) each upward crossing once it has stayed
/// below `fraction * threshold` for `window`; without one, only the first.
#[derive(Debug, Clone)]
pub struct SnapDetector {
    threshold: f64,
    rearm: Option<Rearm>,
    armed: bool,
    /// the time the kinetic energy last fell below the re-arm level (None: above it)
    quiet_since: Option<f64>,
}

impl SnapDetector {
    pub fn new(threshold: f64, rearm: Option<Rearm>) -> SnapDetector {
        SnapDetector {
            threshold,
            rearm,
            armed: true,
            quiet_since: None,
        }
    }

    /// One accepted step from `(t0, k0)` to `(t1, k1)` (T, B/l): the time of the crossing
    /// if the step makes a snap.
    pub fn step(&mut self, t0: f64, k0: f64, t1: f64, k1: f64) -> Option<f64> {
        if self.armed {
            if k1 > self.threshold {
                self.armed = false;
                self.quiet_since = None;
                let w = ((self.threshold - k0) / (k1 - k0)).clamp(0.0, 1.0);
                return Some(t0 + w * (t1 - t0));
            }
            return None;
        }
        let r = self.rearm?;
        if k1 < r.fraction * self.threshold {
            let since = *self.quiet_since.get_or_insert(t1);
            self.armed = t1 - since >= r.window;
        } else {
            self.quiet_since = None;
        }
        None
    }
}

/// The centreline and rotations at the nodes at time `t`.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeSample {
    pub t: f64,
    pub s: Vec<f64>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub theta: Vec<f64>,
}

/// The state of one recorded instant.
pub(crate) struct Record {
    pub t: f64,
    pub ends: [f64; 3],
    /// the generalised forces of the clamps on the strip at their six DOFs
    pub clamp: [f64; 6],
    pub kinetic: f64,
    pub elastic: f64,
    pub potential: f64,
    pub contact: f64,
    pub least: f64,
    pub dissipated: f64,
    pub work: f64,
}

impl History {
    pub(crate) fn push(&mut self, r: &Record) {
        self.t.push(r.t);
        self.d.push(r.ends[0]);
        self.theta_0.push(r.ends[1]);
        self.theta_l.push(r.ends[2]);
        self.m_0.push(-r.clamp[2]);
        self.m_l.push(r.clamp[5]);
        self.r_x.push(-r.clamp[3]);
        self.r_y.push(-r.clamp[4]);
        self.r_x_0.push(r.clamp[0]);
        self.r_y_0.push(r.clamp[1]);
        self.kinetic.push(r.kinetic);
        self.elastic.push(r.elastic);
        self.potential.push(r.potential);
        self.contact.push(r.contact);
        self.least_distance.push(r.least);
        self.dissipated.push(r.dissipated);
        self.work.push(r.work);
    }

    /// `elastic + kinetic + potential + contact + dissipated - work`, minus its value at `t = 0`:
    /// zero for an exact energy balance.
    pub fn balance_error(&self) -> Vec<f64> {
        let e = |i: usize| {
            self.elastic[i]
                + self.kinetic[i]
                + self.potential[i]
                + self.contact[i]
                + self.dissipated[i]
                - self.work[i]
        };
        let e0 = e(0);
        (0..self.t.len()).map(|i| e(i) - e0).collect()
    }
}

pub(crate) fn shape_sample(t: f64, q: &[f64], elements: usize) -> ShapeSample {
    let n = elements + 1;
    ShapeSample {
        t,
        s: (0..n).map(|i| i as f64 / elements as f64).collect(),
        x: (0..n).map(|i| q[3 * i]).collect(),
        y: (0..n).map(|i| q[3 * i + 1]).collect(),
        theta: (0..n).map(|i| q[3 * i + 2]).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The snap times of a kinetic energy `k(t)` sampled every `dt` up to `end`.
    fn detect(k: impl Fn(f64) -> f64, dt: f64, end: f64, rearm: Option<Rearm>) -> Vec<f64> {
        let mut det = SnapDetector::new(0.5, rearm);
        let n = (end / dt).round() as usize;
        (1..=n)
            .filter_map(|i| {
                let (t0, t1) = ((i - 1) as f64 * dt, i as f64 * dt);
                det.step(t0, k(t0), t1, k(t1))
            })
            .collect()
    }

    /// Unit bumps of width 0.05 at the centres.
    fn bumps(centres: &'static [f64]) -> impl Fn(f64) -> f64 {
        move |t| {
            centres
                .iter()
                .map(|c| (-((t - c) / 0.05).powi(2)).exp())
                .sum()
        }
    }

    /// A transient swinging through zero (bumps 0.25 T apart) is one snap; a burst after a
    /// quiet 2.4 T another; a burst 0.8 T after the transient died is not; without a
    /// re-arm rule only the first counts. The crossing is interpolated between the steps.
    #[test]
    fn later_snaps_need_the_strip_at_rest_for_the_window() {
        let r = Some(Rearm::default());
        let got = detect(bumps(&[1.0, 1.25, 1.5, 1.75, 4.2]), 0.01, 6.0, r);
        assert_eq!(got.len(), 2, "{got:?}");
        // exp(-((t - c) / 0.05)^2) = 0.5 at t = c - 0.05 sqrt(ln 2)
        let lead = 0.05 * 2f64.ln().sqrt();
        assert!((got[0] - (1.0 - lead)).abs() < 2e-4 && (got[1] - (4.2 - lead)).abs() < 2e-4);
        assert_eq!(detect(bumps(&[1.0, 2.0]), 0.01, 3.0, r).len(), 1);
        assert_eq!(detect(bumps(&[1.0, 2.3]), 0.01, 3.0, r).len(), 2);
        let once = detect(bumps(&[1.0, 4.2]), 0.01, 6.0, None);
        assert_eq!(once.len(), 1);
        // the same snaps on a finer step
        let fine = detect(bumps(&[1.0, 1.25, 1.5, 1.75, 4.2]), 0.001, 6.0, r);
        assert!(fine.len() == 2 && (fine[1] - got[1]).abs() < 2e-4);
    }
}
