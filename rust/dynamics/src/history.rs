//! What a run returns: the clamp reactions in the analytical model's conventions (paper
//! eqn `eptSP`, Fig. 1), the energy accounts, the dynamic snap (the first time the kinetic
//! energy exceeds a threshold, paper Sect. 5.2) and the shapes at requested times.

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
    pub snap: Option<Snap>,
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

/// The dynamic snap: the kinetic energy first exceeds the threshold (time interpolated
/// linearly between the two steps around the crossing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Snap {
    pub t: f64,
    pub d: f64,
    pub theta_0: f64,
    pub theta_l: f64,
    /// the first sampled kinetic energy above the threshold (B/l)
    pub kinetic: f64,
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
