//! The typed results of `follow` (paper Sect. 4.1): per-step arrays over the branches of a
//! `snaprs_paths::FollowedPath`, its events and snaps with their end conditions (from the path, at
//! the event's `tau`) and the landings. Conversion only: no numerics.

use crate::equilibria::PyEquilibrium;
use numpy::PyArray1;
use pyo3::prelude::*;
use snaprs_elastica::{Family, Shape};
use snaprs_paths::{
    Branch, End, Event, EventKind, FollowedPath, Landing, Path, Snap, SnapType, Step,
};

type F64s = Py<PyArray1<f64>>;
type I64s = Py<PyArray1<i64>>;
type Bools = Py<PyArray1<bool>>;

fn eq(py: Python<'_>, shape: Shape) -> PyResult<Py<PyEquilibrium>> {
    Py::new(py, PyEquilibrium { shape })
}

/// The end conditions at `tau` along `path` (eqn `thetasymeasym` for `theta_A`, `theta_S`).
#[derive(Clone, Copy)]
struct EndsAt {
    d: f64,
    theta_0: f64,
    theta_l: f64,
    theta_a: f64,
    theta_s: f64,
}

fn ends_at(path: &Path, tau: f64) -> EndsAt {
    let e = path.at(tau);
    EndsAt {
        d: e.d,
        theta_0: e.theta_0,
        theta_l: e.theta_l,
        theta_a: e.theta_a(),
        theta_s: e.theta_s(),
    }
}

/// An event along a branch other than a snap: `kind` (`"m_change"`, `"p_change"`,
/// `"shift"`, `"bifurcation"`, `"self_contact"`), `tau` and the end conditions there, the states either side
/// and, at a bifurcation, the stable `branches` found at `tau_upper`.
#[pyclass(frozen, name = "FollowEvent", module = "snaprs._core")]
pub struct PyFollowEvent {
    #[pyo3(get)]
    kind: &'static str,
    #[pyo3(get)]
    tau: f64,
    #[pyo3(get)]
    d: f64,
    #[pyo3(get)]
    theta_0: f64,
    #[pyo3(get)]
    theta_l: f64,
    #[pyo3(get, name = "theta_A")]
    theta_a: f64,
    #[pyo3(get, name = "theta_S")]
    theta_s: f64,
    #[pyo3(get)]
    before: Py<PyEquilibrium>,
    #[pyo3(get)]
    after: Py<PyEquilibrium>,
    #[pyo3(get)]
    branches: Vec<Py<PyEquilibrium>>,
    #[pyo3(get)]
    tau_upper: Option<f64>,
}

/// Where a snap lands: the stable `state` at the critical ends and the `energy_release`
/// (critical energy minus the landing's, `B/l`, Sect. 4.5), with the same from the
/// discrete strip (`discrete_release`), how far the strip travels (`descent_distance`,
/// `max |delta theta|` at the nodes, rad), the discretisation error, the `side` pushed to
/// and whether both sides descended alike (`tie`: a symmetric bifurcation).
#[pyclass(frozen, name = "Landing", module = "snaprs._core")]
pub struct PyLanding {
    #[pyo3(get)]
    state: Py<PyEquilibrium>,
    #[pyo3(get)]
    energy_release: f64,
    #[pyo3(get)]
    discrete_release: f64,
    #[pyo3(get)]
    descent_distance: f64,
    #[pyo3(get)]
    discretisation_error: f64,
    #[pyo3(get)]
    side: i8,
    #[pyo3(get)]
    tie: bool,
}

impl PyLanding {
    /// The Python form of a landing.
    pub fn new(py: Python<'_>, l: &Landing) -> PyResult<PyLanding> {
        Ok(PyLanding {
            state: eq(py, l.shape)?,
            energy_release: l.energy_release,
            discrete_release: l.discrete_release,
            descent_distance: l.descent_distance,
            discretisation_error: l.discretisation_error,
            side: l.side,
            tie: l.tie,
        })
    }
}

/// A snap: `tau` (the last stable step of the bisection) and `tau_upper`, the end
/// conditions at `tau`, the last stable state `before`, the direct solve of the critical
/// condition (`tau_critical`, `critical`: None where it did not converge), the `landing`
/// (None, with `landing_error`, where none was found; `after` its state), `snap_type` 1
/// or 2, and `bifurcation` (`"fold-at-clamp"` at a degenerate fold, a tight loop leaving
/// a clamp; `"unstable-symmetric"` where the snap is not at a regular fold).
#[pyclass(frozen, name = "FollowSnap", module = "snaprs._core")]
pub struct PyFollowSnap {
    #[pyo3(get)]
    tau: f64,
    #[pyo3(get)]
    tau_upper: f64,
    #[pyo3(get)]
    d: f64,
    #[pyo3(get)]
    theta_0: f64,
    #[pyo3(get)]
    theta_l: f64,
    #[pyo3(get, name = "theta_A")]
    theta_a: f64,
    #[pyo3(get, name = "theta_S")]
    theta_s: f64,
    #[pyo3(get)]
    before: Py<PyEquilibrium>,
    #[pyo3(get)]
    tau_critical: Option<f64>,
    #[pyo3(get)]
    critical: Option<Py<PyEquilibrium>>,
    #[pyo3(get)]
    landing: Option<Py<PyLanding>>,
    #[pyo3(get)]
    after: Option<Py<PyEquilibrium>>,
    #[pyo3(get)]
    landing_error: Option<String>,
    #[pyo3(get)]
    snap_type: Option<u8>,
    #[pyo3(get)]
    bifurcation: Option<&'static str>,
}

#[pymethods]
impl PyFollowSnap {
    /// always `"snap"`
    #[getter]
    fn kind(&self) -> &'static str {
        "snap"
    }
}

fn event_kind(kind: EventKind) -> &'static str {
    match kind {
        EventKind::MChange => "m_change",
        EventKind::PChange => "p_change",
        EventKind::Shift => "shift",
        EventKind::Bifurcation => "bifurcation",
        EventKind::SelfContact => "self_contact",
    }
}

fn event(py: Python<'_>, path: &Path, e: &Event) -> PyResult<PyFollowEvent> {
    let at = ends_at(path, e.tau);
    Ok(PyFollowEvent {
        kind: event_kind(e.kind),
        tau: e.tau,
        d: at.d,
        theta_0: at.theta_0,
        theta_l: at.theta_l,
        theta_a: at.theta_a,
        theta_s: at.theta_s,
        before: eq(py, e.before)?,
        after: eq(py, e.after)?,
        branches: e
            .branches
            .iter()
            .map(|&s| eq(py, s))
            .collect::<PyResult<_>>()?,
        tau_upper: (!e.branches.is_empty()).then_some(e.beyond),
    })
}

fn snap(py: Python<'_>, path: &Path, b: &Branch, s: &Snap) -> PyResult<PyFollowSnap> {
    let at = ends_at(path, s.tau);
    let landing = match &s.landing {
        Ok(l) => Some(Py::new(py, PyLanding::new(py, l)?)?),
        Err(_) => None,
    };
    Ok(PyFollowSnap {
        tau: s.tau,
        tau_upper: s.upper,
        d: at.d,
        theta_0: at.theta_0,
        theta_l: at.theta_l,
        theta_a: at.theta_a,
        theta_s: at.theta_s,
        before: eq(py, b.steps.last().expect("a step").shape)?,
        tau_critical: s.critical.map(|c| c.0),
        critical: s.critical.map(|c| eq(py, c.1)).transpose()?,
        after: s
            .landing
            .as_ref()
            .ok()
            .map(|l| eq(py, l.shape))
            .transpose()?,
        landing,
        landing_error: s.landing.as_ref().err().map(|e| e.to_string()),
        snap_type: s.snap_type.map(|t| match t {
            SnapType::One => 1,
            SnapType::Two => 2,
        }),
        bifurcation: if s.degenerate {
            Some("fold-at-clamp")
        } else {
            (!s.regular).then_some("unstable-symmetric")
        },
    })
}

/// A path followed through its snaps: per-step arrays over all branches (`segment`: the
/// branch's index, which grows at each snap), the `states`, the `events` (each branch's,
/// then its snap), the `end` of the last branch (`"completed"`, `"snap"`: a snap without
/// landing, `"lost"`, `"unresolved"`: a state beyond the last step could not be judged)
/// with its `end_reason` in words, and the `lead_in` followed from the buckled shape (or
/// None).
#[pyclass(frozen, name = "FollowResult", module = "snaprs._core")]
pub struct PyFollowResult {
    #[pyo3(get)]
    tau: F64s,
    #[pyo3(get)]
    d: F64s,
    #[pyo3(get)]
    theta_0: F64s,
    #[pyo3(get)]
    theta_l: F64s,
    #[pyo3(get)]
    beta: F64s,
    #[pyo3(get)]
    modulus: F64s,
    #[pyo3(get)]
    energy: F64s,
    #[pyo3(get, name = "M_0")]
    m_0: F64s,
    #[pyo3(get, name = "M_l")]
    m_l: F64s,
    #[pyo3(get, name = "R_x")]
    r_x: F64s,
    #[pyo3(get, name = "R_y")]
    r_y: F64s,
    #[pyo3(get)]
    m: I64s,
    #[pyo3(get)]
    p: I64s,
    #[pyo3(get)]
    inflectional: I64s,
    #[pyo3(get)]
    segment: I64s,
    #[pyo3(get)]
    stable: Bools,
    #[pyo3(get)]
    critical: Bools,
    #[pyo3(get)]
    states: Vec<Py<PyEquilibrium>>,
    #[pyo3(get)]
    events: Vec<Py<PyAny>>,
    #[pyo3(get)]
    end: &'static str,
    #[pyo3(get)]
    end_reason: String,
    #[pyo3(get)]
    lead_in: Option<Py<PyFollowResult>>,
}

/// Why a branch ended, in words (with the `tau` and, where a state could not be judged,
/// its load).
fn end_reason(end: &End) -> String {
    match *end {
        End::Completed => "the end of the path was reached".to_owned(),
        End::Lost { tau } => format!("the branch could not be continued beyond tau = {tau}"),
        End::Snap { tau, upper } => {
            format!("the strip snaps between tau = {tau} and {upper} and no landing follows")
        }
        End::Unresolved { tau, gamma_l } => format!(
            "a state beyond tau = {tau} could not be judged: gamma l = {gamma_l} is beyond \
             the resolved range"
        ),
    }
}

fn events(py: Python<'_>, path: &Path, r: &FollowedPath) -> PyResult<Vec<Py<PyAny>>> {
    let mut out = Vec::new();
    for (k, b) in r.branches.iter().enumerate() {
        for e in &b.events {
            out.push(Py::new(py, event(py, path, e)?)?.into_any());
        }
        if let Some(s) = r.snaps.get(k) {
            out.push(Py::new(py, snap(py, path, b, s)?)?.into_any());
        }
    }
    Ok(out)
}

impl PyFollowResult {
    /// The result of `snaprs_paths::follow` along `path`, with the lead-in that brought the start there.
    pub fn new(
        py: Python<'_>,
        path: &Path,
        r: &FollowedPath,
        lead_in: Option<Py<PyFollowResult>>,
    ) -> PyResult<PyFollowResult> {
        let steps: Vec<(usize, &Step)> = r
            .branches
            .iter()
            .enumerate()
            .flat_map(|(k, b)| b.steps.iter().map(move |s| (k, s)))
            .collect();
        let col = |f: &dyn Fn(&Step) -> f64| -> F64s {
            PyArray1::from_vec(py, steps.iter().map(|(_, s)| f(s)).collect()).unbind()
        };
        let ints = |f: &dyn Fn(usize, &Step) -> i64| -> I64s {
            PyArray1::from_vec(py, steps.iter().map(|&(k, s)| f(k, s)).collect()).unbind()
        };
        let bools = |f: &dyn Fn(&Step) -> bool| -> Bools {
            PyArray1::from_vec(py, steps.iter().map(|(_, s)| f(s)).collect()).unbind()
        };
        let moment = |s: &Step| s.shape.end_moments().unwrap_or((f64::NAN, f64::NAN));
        let last = r.branches.last().expect("at least one branch");
        Ok(PyFollowResult {
            tau: col(&|s| s.tau),
            d: col(&|s| s.shape.ends.d),
            theta_0: col(&|s| s.shape.ends.theta_0),
            theta_l: col(&|s| s.shape.ends.theta_l),
            beta: col(&|s| s.shape.beta),
            modulus: col(&|s| s.shape.k),
            energy: col(&|s| s.shape.energy()),
            m_0: col(&|s| moment(s).0),
            m_l: col(&|s| moment(s).1),
            r_x: col(&|s| s.shape.reactions().0),
            r_y: col(&|s| s.shape.reactions().1),
            m: ints(&|_, s| i64::from(s.shape.inflections())),
            p: ints(&|_, s| s.shape.p().map(i64::from).unwrap_or(-1)),
            inflectional: ints(&|_, s| {
                i64::from(matches!(s.shape.family, Family::Inflectional { .. }))
            }),
            segment: ints(&|k, _| k as i64),
            stable: bools(&|s| s.stable),
            critical: bools(&|s| s.critical),
            states: steps
                .iter()
                .map(|(_, s)| eq(py, s.shape))
                .collect::<PyResult<_>>()?,
            events: events(py, path, r)?,
            end: match last.end {
                End::Completed => "completed",
                End::Lost { .. } => "lost",
                End::Snap { .. } => "snap",
                End::Unresolved { .. } => "unresolved",
            },
            end_reason: end_reason(&last.end),
            lead_in,
        })
    }
}
