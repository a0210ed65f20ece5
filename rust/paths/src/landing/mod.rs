//! The landing of a snap (paper Sect. 4.1 and 4.5): at the critical equilibrium of a
//! snap-back the strip leaves its branch and moves, dynamically, to another stable
//! equilibrium of the same end conditions; the elastic energy released is the difference
//! of the two energies (eqn `energydefinition`, each evaluated by eqn `energyexplicit`,
//! Sect. 4.5).
//!
//! The landing is not guessed. It is the end of an energy descent:
//!
//! 1. the strip is discretised ([`Discrete`]): `N` segments of length `h = l/N`, the node
//!    rotations `theta_0 .. theta_N` with the two end values fixed (eqn `BCkinematics`),
//!    the energy `sum (theta_{i+1} - theta_i)^2 / (2h)` (eqn `energydefinition`), the end
//!    position `h sum cos phi_i = d`, `h sum sin phi_i = 0` with `phi_i` the midpoint
//!    rotation of segment `i` (eqns `BCkinematic`, `BCkinematicdef`, chord frame of
//!    [`Shape::xy`]);
//! 2. the critical shape is sampled at the nodes (and projected onto the discrete
//!    constraints), pushed along the discrete unstable eigenfunction of the reduced Hessian
//!    (the discrete counterpart of the null mode of `delta^2 V`, eqn `varia2`) by a finite
//!    amplitude, on the side where the energy falls;
//!    Where every push falls back to a discrete minimum next to the critical shape (a
//!    tight loop: the discrete fold lies `O(h^2)` beyond the exact one in the end
//!    conditions, so `O(h)` from it in the shape, and no push along the mode leaves that
//!    minimum), a generalised force along the mode is raised until the strip is past the
//!    discrete fold, then removed (the forced escape, `escape.rs`: the discrete counterpart
//!    of the step past the critical point along the path that [`crate::follow()`](fn@crate::follow)
//!    takes, without leaving the critical ends);
//!    Where the critical shape is a degenerate fold (a tight loop leaving a clamp,
//!    [`crate::critical_edge::loop_at_clamp`]: type 2 at `d >~ 0.8`), the unstable
//!    direction is the loop's slide along the strip, a valley flat to rounding (the
//!    loop's tails are straight to `exp(-gamma s)`) and curved in `theta`: there the strip
//!    slides down it instead (`slide.rs`: the constrained minimum with the displacement
//!    along the mode, then along the secant, imposed, continued while the energy does not
//!    rise), on the strip that resolves the loop (up to [`MAX_EDGE_SEGMENTS`]), the loop
//!    moving away from the clamp it leaves (the other side second), until the free
//!    descent takes over;
//! 3. a descent on the constraint manifold (`Discrete::descend`: Newton on the reduced
//!    Hessian, shifted to be positive definite, with a line search and projection back
//!    onto the constraints; the energy decreases at every step) runs to a local minimum;
//! 4. the minimum is polished analytically: Newton ([`newton()`]) from the parameters the
//!    discrete minimum gives (its multipliers are the reaction `R = B gamma^2` at
//!    inclination `beta`, eqn `eptSP`; the curvature signs give `m`, `p`; the first
//!    integral, eqn `psiconstnoflex`, the modulus) or, where that fails, among the stable
//!    equilibria enumerated at the critical ends ([`equilibria`], [`judge`]) the one
//!    nearest to it in `theta(s)` at the nodes ([`LandingOptions::enumerate`] puts the
//!    enumeration first). Either is accepted only if its own discrete minimum (the descent
//!    from it sampled at the nodes) is the one reached and their distance is of the order
//!    of the discretisation error (`O(h^2)`); otherwise [`LandingError::NoMatch`].
//!
//! The Hessian of the discrete Lagrangian is tridiagonal and the constraints are two: every
//! linear solve is a tridiagonal `LDL^T` plus a `2 x 2` Schur complement (`O(N)`), and the
//! inertia of the reduced Hessian follows from the pivots' signs and that of the Schur
//! complement (no dense algebra).
//!
//! [`snap_type`](fn@snap_type) classifies a snap by the jump of the mean rotation `int theta ds`
//! (Sect. 4.1: type 2, the brown curves, lands on the `2 pi`-shifted solution map).
//!
//! The files, in the order of the method:
//! - `discrete.rs`: [`Discrete`], the discrete strip, its constraints, multipliers,
//!   projection, KKT system and lowest mode (step 1, the mode of step 2);
//! - `escape.rs`: the push along the mode and its side (step 2, [`FIRST_PUSH`], [`TIE`]),
//!   and the forced escape ([`FIRST_FORCE`]);
//! - `slide.rs`: the slide down the flat valley of a degenerate snap (step 2);
//! - `descent.rs`: the energy descent (step 3), also under a generalised force;
//! - `polish.rs`: Newton from the parameters of the discrete minimum (step 4);
//! - `matching.rs`: the enumerated candidates, the nearest stable one and the acceptance
//!   checks (step 4);
//! - `snap_type.rs`: [`mean_rotation`], [`snap_type`](fn@snap_type);
//! - `error.rs`: [`LandingError`];
//! - here: the options, the result and [`landing`], with the energy released (the
//!   critical energy minus the landing's, each from eqn `energyexplicit`).
//!
//! The linear algebra of the KKT system (tridiagonal `LDL^T`, Schur complement, inertia) is
//! `snaprs_stability::kkt`, shared with the stability scan's counting function.
//!
//! [`newton()`]: fn@snaprs_elastica::newton
//! [`equilibria`]: snaprs_elastica::equilibria
//! [`judge`]: snaprs_stability::judge

mod descent;
mod discrete;
mod error;
mod escape;
mod matching;
mod polish;
mod slide;
mod snap_type;

pub use discrete::Discrete;
pub use error::LandingError;
pub use escape::{FIRST_FORCE, FIRST_PUSH, FORCE_STEP, MAX_FORCE, MAX_PUSH, TIE};
pub use matching::SAME_AS_CRITICAL;
pub(crate) use matching::{apart, key_scale};
pub use snap_type::{mean_rotation, snap_type, SnapType};

use escape::{escape, Escape, Start};
use matching::{analytic, distance, Candidate};
use snaprs_elastica::Shape;
use snaprs_stability::ScanOptions;

/// How a landing is computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LandingOptions {
    /// segments `N` of the discrete strip (at least 16)
    pub segments: usize,
    /// The side of the push where both sides descend equally (a symmetric bifurcation,
    /// `theta_A = 0`, whose two landings are mirror images, eqn `mirrorconds` Conf. b):
    /// `+1` pushes towards a larger mean rotation `int theta ds`, `-1` towards a smaller one.
    /// At a fold only one side descends, and it is taken whatever this says. Default `+1`.
    pub direction: i8,
    /// largest `m` of the equilibria the landing is looked for among
    pub m_max: u32,
    /// the stability scan that judges the candidates
    pub scan: ScanOptions,
    /// How the discrete minimum is polished. `false` (the default): Newton from the
    /// parameters of the discrete minimum ([`newton()`]: reaction from the multipliers,
    /// family from the curvature signs, modulus from the first integral), falling back to
    /// the enumeration where that finds no stable equilibrium apart from the critical one
    /// or fails the checks. `true`: the stable equilibrium nearest to the minimum among
    /// those enumerated at the critical ends ([`equilibria`], judged by [`judge`]),
    /// falling back to Newton. The acceptance checks are the same (see [`landing`]), so
    /// both return the same landing or an error (the survey test compares them); the
    /// enumeration is most of the cost (5-25 ms a landing against 2-3 ms).
    ///
    /// [`newton()`]: fn@snaprs_elastica::newton
    /// [`equilibria`]: snaprs_elastica::equilibria
    /// [`judge`]: snaprs_stability::judge
    pub enumerate: bool,
}

impl Default for LandingOptions {
    fn default() -> Self {
        LandingOptions {
            segments: 128,
            direction: 1,
            m_max: 2,
            scan: ScanOptions::default(),
            enumerate: false,
        }
    }
}

/// The stable equilibrium a snap lands on.
#[derive(Debug, Clone, PartialEq)]
pub struct Landing {
    /// the landing equilibrium, at the critical shape's ends
    pub shape: Shape,
    /// critical energy minus landing energy (`B/l`, Sect. 4.5), `>= 0`
    pub energy_release: f64,
    /// the same from the discrete model (critical shape sampled and projected, minus the
    /// descended minimum): `O(h^2)` from [`Landing::energy_release`]
    pub discrete_release: f64,
    /// `max_i |theta_landing(s_i) - theta_critical(s_i)|` over the nodes: how far the strip
    /// travels
    pub descent_distance: f64,
    /// `max_i |theta_discrete_i - theta_landing(s_i)|`: the discretisation error
    pub discretisation_error: f64,
    /// Newton iterations of the descent (all pushes)
    pub iterations: usize,
    /// the push amplitude that escaped the critical state (`max |delta theta|`, radians;
    /// after a forced escape how far the force moved the strip; after a slide how far the
    /// strip slid, `max |delta theta|` from the critical shape)
    pub push: f64,
    /// the generalised force along the unstable mode of a forced escape (`B/l^2`), `0`
    /// where a push escaped (see [`FIRST_FORCE`])
    pub force: f64,
    /// the steps of the slide down the valley of a degenerate snap (a loop leaving a
    /// clamp: see `slide.rs`), `0` where a push or a force escaped
    pub slide: usize,
    /// the segments of the discrete strip that landed: [`LandingOptions::segments`], or
    /// where that found no landing the finer strip that resolves the critical shape's
    /// curvature (see [`RESOLVED`])
    pub segments: usize,
    /// the side pushed to: the sign of the push's mean rotation
    pub side: i8,
    /// both sides descended equally (a symmetric bifurcation), `side` is the option's
    pub tie: bool,
    /// the discrete minimum `theta_0 .. theta_N`
    pub discrete: Vec<f64>,
    /// the analytic landing came from Newton on parameters estimated from the discrete
    /// minimum (else from the enumeration)
    pub from_newton: bool,
    /// how far along the loading path past the critical point the descent ran (`tau`):
    /// 0, or where it fell back at the critical ends (the discrete strip's fold lies
    /// beyond the exact one), the small step past it at which the descent escaped, the
    /// landing then continued back to the critical ends ([`crate::follow()`](fn@crate::follow))
    pub beyond: f64,
}

/// The landing of the snap at `critical` (a marginally stable equilibrium, e.g. from
/// [`crate::critical_of`]): the stable equilibrium of `critical.ends` the energy descent
/// from it reaches, polished analytically, and the energy released (Sect. 4.5). See the
/// module documentation for the method and [`LandingOptions`] for the side pushed to.
///
/// The push along the discrete unstable mode `v` starts at [`FIRST_PUSH`] and doubles
/// while the minimum reached is nearer the critical shape than every stable equilibrium
/// of the critical ends (the discrete fold lies `O(h^2)` from the analytic one, so the
/// discrete strip may still have a minimum next to the critical shape). The side is the
/// one of lower energy after the push, unless the two energy changes are equal within
/// [`TIE`] (a symmetric bifurcation): then `opts.direction`.
pub fn landing(critical: &Shape, opts: LandingOptions) -> Result<Landing, LandingError> {
    if opts.segments < 16 || !(opts.direction == 1 || opts.direction == -1) {
        return Err(LandingError::Options);
    }
    if crate::critical_edge::loop_at_clamp(critical) {
        // a loop leaving a clamp (a degenerate snap): the slide needs the loop resolved
        // from the start (on a coarse strip the lattice pins it)
        // (where the slide fails, the given strip as for any snap, then the finest)
        let segments = refined(critical, opts.segments, MAX_SEGMENTS)?;
        let finer = refined(critical, opts.segments, MAX_EDGE_SEGMENTS)?;
        let mut r = landing_on(critical, LandingOptions { segments, ..opts });
        for n in [opts.segments, finer] {
            let again = matches!(
                r,
                Err(LandingError::NoEscape { .. }
                    | LandingError::NoMatch { .. }
                    | LandingError::Descent)
            );
            if again && n != segments {
                r = landing_on(
                    critical,
                    LandingOptions {
                        segments: n,
                        ..opts
                    },
                );
            }
        }
        return r;
    }
    let r = landing_on(critical, opts);
    match r {
        Err(
            LandingError::NoEscape { .. } | LandingError::NoMatch { .. } | LandingError::Descent,
        ) => {
            let segments = refined(critical, opts.segments, MAX_SEGMENTS)?;
            if segments > opts.segments {
                landing_on(critical, LandingOptions { segments, ..opts })
            } else {
                r
            }
        }
        _ => r,
    }
}

/// The factor by which [`landing`] refines the discrete strip where it found no landing
/// (up to [`MAX_SEGMENTS`]): a tight loop (curvature `~ 2 gamma` of tens to hundreds of
/// `1/l`, `v >~ 5`) needs `h |theta'|` well below 1, or its discrete strip pins the loop
/// between nodes and has minima the exact strip has not.
pub const REFINED: usize = 4;
/// The finest discrete strip [`landing`] tries.
pub const MAX_SEGMENTS: usize = 2048;
/// The finest discrete strip of a degenerate snap (a loop leaving a clamp,
/// [`crate::critical_edge::loop_at_clamp`]): its loop is tighter (`v` up to ~200 at `d =
/// 0.98`) and its landing is a slide of the loop along the strip, which the lattice must
/// not pin.
pub const MAX_EDGE_SEGMENTS: usize = 8192;
/// The rotation `h max |theta'|` over a segment of the critical shape a refined strip
/// keeps to.
pub const RESOLVED: f64 = 0.1;

/// The segments of the refined strip: `segments` times the least power of [`REFINED`]
/// with `h max |theta'| <= RESOLVED` on the critical shape, at most `max` (`segments`
/// itself where it already resolves the curvature).
fn refined(critical: &Shape, segments: usize, max: usize) -> Result<usize, LandingError> {
    const SAMPLES: usize = 1024;
    let mut k = 0.0f64;
    for i in 0..=SAMPLES {
        k = k.max(critical.curvature(i as f64 / SAMPLES as f64)?.abs());
    }
    let mut n = segments;
    while k / (n as f64) > RESOLVED && n * REFINED <= max {
        n *= REFINED;
    }
    Ok(n)
}

/// [`landing`] on the discrete strip of `opts.segments` segments.
fn landing_on(critical: &Shape, opts: LandingOptions) -> Result<Landing, LandingError> {
    let start = Start::new(critical, opts.segments)?;
    // the other equilibria of the critical ends, enumerated when first needed
    let mut cands: Option<Vec<Candidate>> = None;
    let Escape {
        theta,
        side,
        tie,
        near,
        push,
        force,
        iterations,
        slide,
    } = escape(critical, &start, &mut cands, opts)?;
    let e_disc = start.disc.energy(&theta);
    // the analytic equilibrium: the nearest stable one, or from Newton
    let (shape, dist, from_newton) = analytic(critical, &start, &theta, near, &mut cands, opts)?;
    let travel = distance(&start.crit_nodes, &shape, &start.nodes)?;
    Ok(Landing {
        energy_release: critical.energy() - shape.energy(),
        discrete_release: start.e0 - e_disc,
        descent_distance: travel,
        discretisation_error: dist,
        iterations,
        push,
        force,
        slide,
        segments: opts.segments,
        side,
        tie,
        discrete: theta,
        from_newton,
        shape,
        beyond: 0.0,
    })
}
