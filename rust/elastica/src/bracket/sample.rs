//! The residual of eqn `sistPOSnoflex` sampled in batches: the complete integrals `K`,
//! `E`, `D` of many moduli and the incomplete `(F, E, D)` of many amplitudes, four Carlson
//! pairs at a time, and the inflectional end integrals at one `(beta, v)` shared by every
//! family `(m, p)` (`F(omega_l) = +-F(.) + 2 m K`, the same for `E`), from which
//! `(A_m(l), B_m(l))` follow; the same formulas at scattered points of one family
//! ([`residuals`], the cells' splits).

use crate::ends::Ends;
use crate::separatrix::{self, V_SEPARATRIX};
use crate::shape::Family;
use snaprs_elliptic::{reduce_pi, rf_rd_x4, Modulus};

/// `K`, `E` and `D = (K - E)/k^2` of one modulus from one Carlson pair (DLMF 19.25.1);
/// next to the separatrix `K = v + ln 2`, `E = 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Complete {
    pub(super) md: Modulus,
    k: f64,
    e: f64,
    d: f64,
}

/// The complete integrals for each `v`, the Carlson pairs on parallel lanes (each lane
/// bitwise the one-lane value).
pub(super) fn complete_batch(vs: &[f64]) -> Vec<Option<Complete>> {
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
        let (rf, rd) = rf_rd_x4([0.0; LANES], [1.0; LANES], z);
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
pub(super) fn fed_batch(items: &[(&Complete, f64)]) -> Vec<(f64, f64, f64)> {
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
        let (rf, rd) = rf_rd_x4(x, y, [1.0; LANES]);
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

/// `(F, E, cos phi)` at `phi = asin s` (`|s| <= 1`, so `|phi| <= pi/2` and no complete
/// integral enters) for many `(modulus, s)` pairs, four Carlson pairs at a time: `F = s R_F`,
/// `E = F - k^2 s^3 R_D / 3` with `x = cos^2 phi = (1 - s)(1 + s)`, `y = x + k'^2 s^2`,
/// `z = 1` (DLMF 19.25.5).
pub(super) fn fed_from_sines(items: &[(&Complete, f64)]) -> Vec<(f64, f64, f64)> {
    let mut out = Vec::with_capacity(items.len());
    for chunk in items.chunks(LANES) {
        let mut x = [1.0; LANES];
        let mut y = [1.0; LANES];
        for (l, &(cp, s)) in chunk.iter().enumerate() {
            x[l] = ((1.0 - s) * (1.0 + s)).max(0.0);
            y[l] = (cp.md.kc2 * s).mul_add(s, x[l]);
        }
        let (rf, rd) = rf_rd_x4(x, y, [1.0; LANES]);
        for (l, &(cp, s)) in chunk.iter().enumerate() {
            let (f, d) = if s == 0.0 {
                (0.0, 0.0)
            } else {
                (s * rf[l], s * s * s / 3.0 * rd[l])
            };
            out.push((f, (-cp.md.m).mul_add(d, f), x[l].sqrt()));
        }
    }
    out
}

/// The residual at one sample: `[r_0, r_1]` of eqn `sistPOSnoflex`, or `None` where the
/// family has no shape (outside its window).
pub(super) type Sample = Option<[f64; 2]>;

/// The inflectional end integrals at one `(beta, v)`, shared by every `(m, p)`.
pub(super) struct Inflectional {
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
    pub(super) fn column(ends: Ends, beta: f64, vs: &[f64]) -> Vec<Option<Inflectional>> {
        let sc0 = (0.5 * (ends.theta_0 - beta)).sin();
        let scl = (0.5 * (ends.theta_l - beta)).sin();
        Inflectional::with_sines(|_| (sc0, scl), vs)
    }

    /// The samples at `vs`, the `j`-th with `sin chi_0, sin chi_l = sines(j)`: the end
    /// amplitudes enter only through `sin omega = sin chi / eta` (`|omega| <= pi/2`), so
    /// the integrals are taken from it directly ([`fed_from_sines`]) and
    /// `cos omega = sqrt((1 - sin omega)(1 + sin omega))`.
    fn with_sines(sines: impl Fn(usize) -> (f64, f64), vs: &[f64]) -> Vec<Option<Inflectional>> {
        let cps = complete_batch(vs);
        let mut items = Vec::with_capacity(2 * vs.len());
        let mut amps = Vec::with_capacity(vs.len());
        for (j, cp) in cps.iter().enumerate() {
            let (sc0, scl) = sines(j);
            let amp = cp.as_ref().and_then(|cp| {
                let (s0, sl) = (sc0 / cp.md.k, scl / cp.md.k);
                (s0.abs() <= 1.0 && sl.abs() <= 1.0).then_some((s0, sl))
            });
            if let (Some(cp), Some((s0, sl))) = (cp, amp) {
                items.push((cp, s0));
                items.push((cp, sl));
            }
            amps.push(amp);
        }
        let fed = fed_from_sines(&items);
        let mut next = fed.chunks(2);
        cps.iter()
            .zip(amps)
            .map(|(cp, amp)| {
                let cp = cp.as_ref()?;
                amp?;
                let pair = next.next()?;
                Some(Inflectional {
                    k: cp.md.k,
                    cos_w0: pair[0].2,
                    cos_wl: pair[1].2,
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
    /// [`Shape::with_modulus`](crate::shape::Shape::with_modulus)); the residual is
    /// `[A - d cos beta, B - d sin beta]`.
    pub(super) fn ab(&self, m: u32, p: u8) -> Option<[f64; 2]> {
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

/// Below this `v` the samples' sums `2 n K + F` keep `u_l - u_0` to `~1e-14` relative;
/// above it [`residuals`] declines (the separatrix forms of [`Shape`] carry the phases).
pub(super) const BATCH_V: f64 = 40.0;

/// The residual of `family` at the points `(beta, v)` (all `v < BATCH_V`), from the
/// formulas and batched integrals of the frame's samples: the cells' splits (five points
/// a split, on the Carlson lanes). `None` outside the family's window.
pub(super) fn residuals(family: Family, ends: Ends, pts: &[(f64, f64)]) -> Vec<Sample> {
    let rotate = |(beta, _): (f64, f64), ab: Option<[f64; 2]>| {
        let [a, b] = ab?;
        let (sb, cb) = beta.sin_cos();
        let r = [a - ends.d * cb, b - ends.d * sb];
        (r[0].is_finite() && r[1].is_finite()).then_some(r)
    };
    let vs: Vec<f64> = pts.iter().map(|p| p.1).collect();
    let chi = |beta: f64| (0.5 * (ends.theta_0 - beta), 0.5 * (ends.theta_l - beta));
    match family {
        Family::Inflectional { m, p } => {
            let sines = |j: usize| {
                let (c0, cl) = chi(pts[j].0);
                (c0.sin(), cl.sin())
            };
            Inflectional::with_sines(sines, &vs)
                .iter()
                .zip(pts)
                .map(|(s, &pt)| rotate(pt, s.as_ref().and_then(|s| s.ab(m, p))))
                .collect()
        }
        Family::NonInflectional => {
            let cps = complete_batch(&vs);
            let mut items = Vec::with_capacity(2 * pts.len());
            for (cp, pt) in cps.iter().zip(pts) {
                if let Some(cp) = cp {
                    let (c0, cl) = chi(pt.0);
                    items.push((cp, c0));
                    items.push((cp, cl));
                }
            }
            let fed = fed_batch(&items);
            let mut next = fed.chunks(2);
            cps.iter()
                .zip(pts)
                .map(|(cp, &pt)| {
                    let cp = cp.as_ref()?;
                    let pair = next.next()?;
                    let (chi0, chil) = chi(pt.0);
                    rotate(pt, non_ab(cp, &NonTrig::new(chi0, chil), pair[0], pair[1]))
                })
                .collect()
        }
    }
}

/// The end angles' sines and cosines of the non-inflectional residual ([`non_ab`]), shared
/// by a column of samples.
pub(super) struct NonTrig {
    s0: f64,
    c0: f64,
    sl: f64,
    cl: f64,
    /// `sin^2 chi_0 - sin^2 chi_l`
    dsin2: f64,
}

impl NonTrig {
    pub(super) fn new(chi0: f64, chil: f64) -> NonTrig {
        let (s0, c0) = chi0.sin_cos();
        let (sl, cl) = chil.sin_cos();
        let dsin2 = (chi0 - chil).sin() * (chi0 + chil).sin();
        NonTrig {
            s0,
            c0,
            sl,
            cl,
            dsin2,
        }
    }
}

/// `(A, B)` of the non-inflectional family from the end integrals `(F, E, D)` at `chi_0`,
/// `chi_l` (`A = 1 - 2 (D_l - D_0) / len`, `B = 2 (sin^2 chi_0 - sin^2 chi_l) / ((dn_l +
/// dn_0) len)`, as in [`Shape::with_modulus`](crate::shape::Shape::with_modulus)).
pub(super) fn non_ab(
    cp: &Complete,
    t: &NonTrig,
    (f0, _, d0): (f64, f64, f64),
    (fl, _, dl): (f64, f64, f64),
) -> Option<[f64; 2]> {
    let len = fl - f0;
    let dn = |s: f64, c: f64| (cp.md.kc2 * s).mul_add(s, c * c).max(0.0).sqrt();
    let a = 1.0 - 2.0 * (dl - d0) / len;
    let b = 2.0 * t.dsin2 / ((dn(t.sl, t.cl) + dn(t.s0, t.c0)) * len);
    (a.is_finite() && b.is_finite()).then_some([a, b])
}
