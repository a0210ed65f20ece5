//! The roots of `det A(zeta)` (eqn `solveeq2`) in one interval of the scan: isolated by
//! the counting function, refined by safeguarded Newton on `det A` where it changes sign;
//! without a sign change, the extrema of the cubic Hermite interpolant of the two samples
//! examined for a close pair of roots or a tangency (a double root, located by a
//! golden-section search of `|det A|`).

use super::numerov::{det_a, det_value};
use super::scan::{count_at, count_error};
use crate::profile::Profile;

/// A root of `det A` in `[0, 1]`: simple (a sign change) or double (a tangency).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    pub zeta: f64,
    pub double: bool,
}

/// An extremum of the interpolant below this fraction of the smaller of its interval's
/// two samples is examined.
const EXAMINE: f64 = 0.25;
/// `|det A|` at a local minimum, relative to the larger of its interval's samples, that
/// counts as a double root.
const DOUBLE: f64 = 1e-9;
/// Width to which roots are refined.
const ZETA_TOL: f64 = 1e-13;

pub(super) struct Evaluator<'a> {
    pub(super) p: &'a Profile,
    pub(super) count: usize,
}

impl Evaluator<'_> {
    pub(super) fn at(&mut self, zeta: f64) -> (f64, f64) {
        self.count += 1;
        det_a(self.p, zeta)
    }

    /// `det A(zeta)` alone ([`det_value`]: the value of [`Evaluator::at`] bit for bit, at
    /// about half the cost).
    pub(super) fn value(&mut self, zeta: f64) -> f64 {
        self.count += 1;
        det_value(self.p, zeta)
    }

    /// The root in `[a, b]` (`fa`, `fb` of opposite signs): Newton steps kept inside the
    /// shrinking bracket, bisection where they would leave it.
    fn refine(&mut self, mut a: f64, mut fa: f64, mut b: f64, guess: f64) -> f64 {
        let mut x = guess.clamp(a, b);
        for _ in 0..100 {
            if b - a <= ZETA_TOL {
                break;
            }
            let (fx, dx) = self.at(x);
            if fx == 0.0 {
                return x;
            }
            if fx.signum() == fa.signum() {
                a = x;
                fa = fx;
            } else {
                b = x;
            }
            let newton = x - fx / dx;
            let step_ok = newton > a && newton < b && dx != 0.0;
            let next = if step_ok { newton } else { 0.5 * (a + b) };
            if (next - x).abs() <= ZETA_TOL {
                return next;
            }
            x = next;
        }
        0.5 * (a + b)
    }
}

/// Width below which an interval holding several roots reports them as one multiple root.
const ISOLATE_TOL: f64 = 1e-12;

/// The roots in `[a, b)`, `N(b) - N(a)` of them: halved by the count until each part holds
/// one, which is then refined by Newton on `det A` where `det A` changes sign across it, or
/// by bisection of the count where it does not (the two discretisations put a root
/// `O(h^2)` apart; `det A`'s is the accurate one).
pub(super) fn isolate(
    p: &Profile,
    ev: &mut Evaluator<'_>,
    (a, fa, ca): (f64, f64, usize),
    (b, fb, cb): (f64, f64, usize),
    roots: &mut Vec<Root>,
) {
    let k = cb - ca;
    if k == 0 {
        return;
    }
    if b - a <= ISOLATE_TOL {
        let z = 0.5 * (a + b);
        for _ in 0..k / 2 {
            roots.push(Root {
                zeta: z,
                double: true,
            });
        }
        if k % 2 == 1 {
            roots.push(Root {
                zeta: z,
                double: false,
            });
        }
        return;
    }
    if k == 1 {
        if fa != 0.0 && fb != 0.0 && fa.signum() != fb.signum() {
            let r = ev.refine(a, fa, b, a + (b - a) * fa / (fa - fb));
            roots.push(Root {
                zeta: r,
                double: false,
            });
            return;
        }
        if fa == 0.0 {
            roots.push(Root {
                zeta: a,
                double: false,
            });
            return;
        }
        // no sign change of det A across the count's interval. At the top of the scan
        // (b = 1) the count's root may sit below 1 where det A's, the accurate one (fourth
        // order against second), is just above: det A decides, looking up to the count's
        // error beyond 1, and a root it puts above 1 is no root of [0, 1]
        if b == 1.0 {
            let reach = count_error(p);
            let fc = ev.value(1.0 + reach);
            if fc != 0.0 && fc.signum() != fb.signum() {
                return;
            }
        }
        // otherwise bisect the count
        let (mut lo, mut hi) = (a, b);
        while hi - lo > ISOLATE_TOL {
            let mid = 0.5 * (lo + hi);
            match count_at(p, mid) {
                Some(c) if c > ca => hi = mid,
                Some(_) => lo = mid,
                None => break,
            }
        }
        roots.push(Root {
            zeta: 0.5 * (lo + hi),
            double: false,
        });
        return;
    }
    let mid = 0.5 * (a + b);
    let Some(cm) = count_at(p, mid) else {
        det_interval(ev, (a, (fa, 0.0)), (b, (fb, 0.0)), roots);
        return;
    };
    let cm = cm.clamp(ca, cb);
    let fm = ev.value(mid);
    isolate(p, ev, (a, fa, ca), (mid, fm, cm), roots);
    isolate(p, ev, (mid, fm, cm), (b, fb, cb), roots);
}

/// The roots of `det A` in `[a, b]` from the determinant alone: a sign change, or an
/// extremum of the Hermite interpolant dipping through or touching zero.
pub(super) fn det_interval(
    ev: &mut Evaluator<'_>,
    (a, (fa, da)): (f64, (f64, f64)),
    (b, (fb, db)): (f64, (f64, f64)),
    roots: &mut Vec<Root>,
) {
    let dz = b - a;
    if fa == 0.0 {
        roots.push(Root {
            zeta: a,
            double: false,
        });
        return;
    }
    if fb != 0.0 && fa.signum() != fb.signum() {
        let r = ev.refine(a, fa, b, a + dz * fa / (fa - fb));
        roots.push(Root {
            zeta: r,
            double: false,
        });
        return;
    }
    if fb == 0.0 {
        return; // counted with the next interval (or at 1)
    }
    for t in hermite_extrema(fa, fb, da * dz, db * dz) {
        let pt = hermite(fa, fb, da * dz, db * dz, t);
        // the size of det A varies by orders of magnitude over [0, 1]: "near zero" is
        // judged against the interval's own samples
        let examine = pt.signum() != fa.signum() || pt.abs() < EXAMINE * fa.abs().min(fb.abs());
        if !examine {
            continue;
        }
        let zc = a + t * dz;
        let fc = ev.value(zc);
        if fc.signum() != fa.signum() {
            for (lo, flo, hi) in [(a, fa, zc), (zc, fc, b)] {
                let r = ev.refine(lo, flo, hi, 0.5 * (lo + hi));
                roots.push(Root {
                    zeta: r,
                    double: false,
                });
            }
            return;
        }
        if let Some(r) = tangency(ev, a, b, zc, fa, fa.abs().max(fb.abs())) {
            roots.extend(r);
            return;
        }
    }
}

/// The cubic Hermite interpolant on `[0, 1]` of values `f0`, `f1` and slopes `d0`, `d1`.
fn hermite(f0: f64, f1: f64, d0: f64, d1: f64, t: f64) -> f64 {
    let t2 = t * t;
    let t3 = t2 * t;
    (2.0 * t3 - 3.0 * t2 + 1.0) * f0
        + (t3 - 2.0 * t2 + t) * d0
        + (-2.0 * t3 + 3.0 * t2) * f1
        + (t3 - t2) * d1
}

/// Interior stationary points of [`hermite`].
fn hermite_extrema(f0: f64, f1: f64, d0: f64, d1: f64) -> Vec<f64> {
    // p'(t) = 3 a t^2 + 2 b t + c
    let a = 2.0 * f0 + d0 - 2.0 * f1 + d1;
    let b = -3.0 * f0 - 2.0 * d0 + 3.0 * f1 - d1;
    let c = d0;
    let (qa, qb, qc) = (3.0 * a, 2.0 * b, c);
    let mut out = Vec::new();
    if qa.abs() <= 1e-14 * (qb.abs() + qc.abs()) {
        if qb != 0.0 {
            out.push(-qc / qb);
        }
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let sq = disc.sqrt();
            let r = -0.5 * (qb + qb.signum() * sq);
            if r != 0.0 {
                out.push(r / qa);
                out.push(qc / r);
            } else {
                out.push(0.0);
            }
        }
    }
    out.retain(|t| *t > 0.0 && *t < 1.0);
    out.sort_by(f64::total_cmp);
    out
}

/// The minimum of `|det A|` on `[a, b]` from `zc` (no sign change at `a`, `zc`, `b`): a
/// sign change met on the way gives two roots, a minimum below `DOUBLE * scale` a double
/// root, otherwise none.
fn tangency(
    ev: &mut Evaluator<'_>,
    a: f64,
    b: f64,
    zc: f64,
    fa: f64,
    scale: f64,
) -> Option<Vec<Root>> {
    const G: f64 = 0.381_966_011_250_105_2;
    let (mut lo, mut hi) = (a, b);
    let mut x = zc;
    let mut fx = ev.value(x);
    for _ in 0..60 {
        if hi - lo <= 1e-12 {
            break;
        }
        let u = if x - lo > hi - x {
            x - G * (x - lo)
        } else {
            x + G * (hi - x)
        };
        let fu = ev.value(u);
        if fu.signum() != fa.signum() {
            // f(a), f(b) share a sign, f(u) has the other: a pair
            let r1 = ev.refine(a, fa, u, 0.5 * (a + u));
            let r2 = ev.refine(u, fu, b, 0.5 * (u + b));
            return Some(vec![
                Root {
                    zeta: r1,
                    double: false,
                },
                Root {
                    zeta: r2,
                    double: false,
                },
            ]);
        }
        if fu.abs() < fx.abs() {
            if u < x {
                hi = x;
            } else {
                lo = x;
            }
            x = u;
            fx = fu;
        } else if u < x {
            lo = u;
        } else {
            hi = u;
        }
    }
    (fx.abs() <= DOUBLE * scale).then(|| {
        vec![Root {
            zeta: x,
            double: true,
        }]
    })
}
