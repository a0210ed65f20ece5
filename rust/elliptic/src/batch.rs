//! Element-wise evaluation over slices, in parallel on a per-call pool
//! ([`snaprs_parallel::fill`]). `k` is either one modulus for all points (its complete
//! integrals are then computed once) or one modulus per point. On a domain error the
//! smallest failing index is returned with the error.

use crate::carlson::{rf_rd_x4, rf_x4};
use crate::error::EllipticError;
use crate::jacobi::{
    assemble, circular, duplicate_lanes, eps_assemble, eps_reciprocal_assemble, from_reciprocal,
    hyperbolic, scaled, Jacobi, Quarter, Reduction, Series,
};
use crate::legendre::{EPlan, FPlan};
use crate::modulus::{complete_k_dd_x4, Modulus};
use snaprs_parallel::{fill, fill_chunks, fill_chunks_multi};
use std::sync::OnceLock;

/// A failed batch: the first failing index and why.
pub type BatchError = (usize, EllipticError);

/// One modulus with its complete integrals computed at most once, on first use, exactly
/// as the per-point functions compute them (so both paths agree bitwise). `rm` is the
/// modulus itself for `k <= 1` and its reciprocal for `k > 1`.
struct Shared {
    md: Modulus,
    rm: Modulus,
    series: Series,
    kdd: OnceLock<(f64, f64)>,
    ke: OnceLock<(f64, f64)>,
    kb: OnceLock<f64>,
}

impl Shared {
    fn new(k: f64) -> Result<Self, EllipticError> {
        let md = Modulus::new(k)?;
        let rm = if md.is_ordinary() {
            md
        } else {
            md.reciprocal()
        };
        Ok(Shared {
            md,
            rm,
            series: Series::new(&rm),
            kdd: OnceLock::new(),
            ke: OnceLock::new(),
            kb: OnceLock::new(),
        })
    }
    /// `(K, E)(k)` (used by `E`)
    fn big_ke(&self) -> (f64, f64) {
        *self.ke.get_or_init(|| self.md.complete_ke())
    }
    /// `K` as a double-double, of `k` or, for `k > 1`, of `1/k` (`F`, Jacobi reduction)
    fn big_kdd(&self) -> (f64, f64) {
        *self.kdd.get_or_init(|| self.rm.complete_k_dd())
    }
    /// `B(1/k)` for `k > 1`
    fn big_b1(&self) -> f64 {
        *self.kb.get_or_init(|| self.rm.complete_b())
    }
}

fn check_len(x: &[f64], k: &[f64], out: usize) -> Result<(), BatchError> {
    if !(k.len() == 1 || k.len() == x.len()) {
        let (expected, got) = (x.len(), k.len());
        return Err((0, EllipticError::Length { expected, got }));
    }
    if out != x.len() {
        let (expected, got) = (x.len(), out);
        return Err((0, EllipticError::Length { expected, got }));
    }
    Ok(())
}

fn finite_at(arg: &'static str, v: f64) -> Result<f64, EllipticError> {
    crate::error::finite(arg, v)
}

/// Points evaluated together on parallel Carlson lanes ([`crate::rf_lanes`]).
const LANES: usize = 4;

/// Plans of one group of `LANES` points (`None`: failed or past the end of the chunk).
type Group<P> = [Option<(P, Modulus)>; LANES];

/// One chunk of a Legendre-integral batch, `LANES` points at a time: `plan(i)` reduces
/// point `i` (or fails), `args` gives its Carlson arguments (`None`: not needed), `carlson`
/// evaluates `LANES` argument triples at once and `finish` assembles the group's values.
/// Lanes are bitwise independent, so every value equals the one-point evaluation.
fn lanes_chunk<P: Copy>(
    start: usize,
    slots: &mut [f64],
    plan: impl Fn(usize) -> Result<(P, Modulus), EllipticError>,
    args: impl Fn(&P) -> Option<(f64, f64, f64)>,
    carlson: impl Fn([f64; LANES], [f64; LANES], [f64; LANES]) -> ([f64; LANES], [f64; LANES]),
    finish: impl Fn(&Group<P>, [f64; LANES], [f64; LANES], &mut [f64]),
) -> Option<BatchError> {
    let mut first = None;
    for (g, group) in slots.chunks_mut(LANES).enumerate() {
        let base = start + g * LANES;
        let mut plans: Group<P> = [None; LANES];
        let (mut x, mut y, mut z) = ([1.0; LANES], [1.0; LANES], [1.0; LANES]);
        for (l, p) in plans.iter_mut().enumerate().take(group.len()) {
            match plan(base + l) {
                Ok((pl, md)) => {
                    if let Some((a, b, c)) = args(&pl) {
                        (x[l], y[l], z[l]) = (a, b, c);
                    }
                    *p = Some((pl, md));
                }
                Err(e) => {
                    if first.is_none() {
                        first = Some((base + l, e));
                    }
                }
            }
        }
        let (f, d) = carlson(x, y, z);
        finish(&plans, f, d, group);
    }
    first
}

/// The modulus of point `i`: the shared one, or `k[i]` checked.
fn modulus_at(k: &[f64], shared: &Option<Shared>, i: usize) -> Result<Modulus, EllipticError> {
    match shared {
        Some(sh) => Ok(sh.md),
        None => Modulus::new(k[i]),
    }
}

fn shared_for(x: &[f64], k: &[f64]) -> Result<Option<Shared>, BatchError> {
    if k.len() == 1 && x.len() > 1 {
        Shared::new(k[0]).map(Some).map_err(|e| (0, e))
    } else {
        Ok(None)
    }
}

/// `out[i] = F(phi[i], k[i])` (or `k[0]` for all).
pub fn ellipf_batch(
    phi: &[f64],
    k: &[f64],
    out: &mut [f64],
    threads: usize,
) -> Result<(), BatchError> {
    check_len(phi, k, out.len())?;
    let shared = shared_for(phi, k)?;
    fill_chunks(out, threads, |start, slots| {
        lanes_chunk(
            start,
            slots,
            |i| {
                let p = finite_at("phi", phi[i])?;
                let md = modulus_at(k, &shared, i)?;
                Ok((FPlan::new(p, &md)?, md))
            },
            |pl: &FPlan| pl.needs_carlson().then_some((pl.x, pl.y, 1.0)),
            |x, y, z| (rf_x4(x, y, z), [0.0; LANES]),
            |plans, f, _, out| {
                // K(k) for the lanes past pi/2: shared, or on lanes for per-point moduli
                if let Some(sh) = &shared {
                    if sh.md.kc2 != 0.0 {
                        let kk = sh.big_kdd();
                        for (l, slot) in out.iter_mut().enumerate() {
                            if let Some((pl, _)) = &plans[l] {
                                *slot = pl.finish_known_k(f[l], kk);
                            }
                        }
                        return;
                    }
                }
                let kk = match &shared {
                    Some(sh) => [sh.big_kdd(); LANES],
                    None => complete_k_dd_x4(
                        plans.map(|p| p.filter(|(pl, _)| pl.needs_k()).map(|(_, md)| md)),
                    ),
                };
                for (l, slot) in out.iter_mut().enumerate() {
                    if let Some((pl, _)) = &plans[l] {
                        *slot = pl.finish(f[l], || kk[l]);
                    }
                }
            },
        )
    })
}

/// `out[i] = E(phi[i], k[i])`.
pub fn ellipeinc_batch(
    phi: &[f64],
    k: &[f64],
    out: &mut [f64],
    threads: usize,
) -> Result<(), BatchError> {
    check_len(phi, k, out.len())?;
    let shared = shared_for(phi, k)?;
    fill_chunks(out, threads, |start, slots| {
        lanes_chunk(
            start,
            slots,
            |i| {
                let p = finite_at("phi", phi[i])?;
                let md = modulus_at(k, &shared, i)?;
                Ok((EPlan::new(p, &md)?, md))
            },
            |pl: &EPlan| pl.needs_carlson().then_some((pl.x, pl.y, pl.z)),
            rf_rd_x4,
            |plans, f, d, out| {
                for (l, slot) in out.iter_mut().enumerate() {
                    if let Some((pl, md)) = &plans[l] {
                        *slot = match &shared {
                            Some(sh) => pl.finish(f[l], d[l], || sh.big_ke().1),
                            None => pl.finish(f[l], d[l], || md.complete_ke().1),
                        };
                    }
                }
            },
        )
    })
}

/// `out[i] = K(k[i])`.
pub fn ellipk_batch(k: &[f64], out: &mut [f64], threads: usize) -> Result<(), BatchError> {
    check_len(k, k, out.len())?;
    fill(out, threads, |i| crate::ellipk(k[i]))
}

/// `out[i] = E(k[i])`.
pub fn ellipe_batch(k: &[f64], out: &mut [f64], threads: usize) -> Result<(), BatchError> {
    check_len(k, k, out.len())?;
    fill(out, threads, |i| crate::ellipe(k[i]))
}

/// One point of a Jacobi batch after its checks: the argument `v` (`= k u` for `k > 1`,
/// with the rounding of the product in `v_lo`) and the modulus `wm` the duplication uses
/// (`k`, or `1/k` for `k > 1`).
#[derive(Debug, Clone, Copy)]
struct JLane {
    u: f64,
    v: f64,
    v_lo: f64,
    md: Modulus,
    wm: Modulus,
}

impl JLane {
    fn new(
        u: &[f64],
        k: &[f64],
        shared: &Option<Shared>,
        i: usize,
    ) -> Result<JLane, EllipticError> {
        let ui = finite_at("u", u[i])?;
        let md = modulus_at(k, shared, i)?;
        if md.is_ordinary() {
            return Ok(JLane {
                u: ui,
                v: ui,
                v_lo: 0.0,
                md,
                wm: md,
            });
        }
        let (v, v_lo) = scaled(ui, md.k)?;
        let wm = shared.as_ref().map_or_else(|| md.reciprocal(), |sh| sh.rm);
        Ok(JLane {
            u: ui,
            v,
            v_lo,
            md,
            wm,
        })
    }

    /// Whether the functions come from the duplication rather than the closed forms at
    /// `k = 0` and `k = 1`, exactly as the one-point functions decide: the Jacobi epsilon
    /// for `k > 1` always duplicates (`for_epsilon`).
    fn elliptic(&self, for_epsilon: bool) -> bool {
        (for_epsilon && !self.md.is_ordinary()) || (self.wm.m != 0.0 && self.wm.kc2 != 0.0)
    }
}

/// Evaluates one chunk of a Jacobi batch `LANES` points at a time: the reductions, then the
/// duplications of a group side by side ([`duplicate_lanes`]), then `emit(j, lane, q)` for
/// each point (`q`: the functions at the reduced point, `None` for the closed forms).
fn jacobi_chunk(
    u: &[f64],
    k: &[f64],
    shared: &Option<Shared>,
    for_epsilon: bool,
    start: usize,
    len: usize,
    mut emit: impl FnMut(usize, &JLane, Option<&Quarter>),
) -> Option<BatchError> {
    let mut first = None;
    let dummy = Series::new(&Modulus::new(0.0).unwrap_or_else(|_| unreachable!()));
    for g0 in (0..len).step_by(LANES) {
        let m = (len - g0).min(LANES);
        let mut lanes: [Option<JLane>; LANES] = [None; LANES];
        for (l, lane) in lanes.iter_mut().enumerate().take(m) {
            let i = start + g0 + l;
            match JLane::new(u, k, shared, i) {
                Ok(x) => *lane = Some(x),
                Err(e) => {
                    if first.is_none() {
                        first = Some((i, e));
                    }
                }
            }
        }
        let ell = lanes.map(|l| l.filter(|x| x.elliptic(for_epsilon)));
        let needs_k = ell.map(|l| l.filter(|x| Reduction::needs_k(x.v)));
        let kk = match shared {
            Some(sh) => needs_k.map(|l| l.map_or((f64::INFINITY, 0.0), |_| sh.big_kdd())),
            None => complete_k_dd_x4(needs_k.map(|l| l.map(|x| x.wm))),
        };
        let per_point: [Option<Series>; LANES] = match shared {
            Some(_) => [None; LANES],
            None => ell.map(|l| l.map(|x| Series::new(&x.wm))),
        };
        let reds: [Reduction; LANES] = std::array::from_fn(|l| match ell[l] {
            Some(x) => Reduction::new(x.v, x.v_lo, kk[l]),
            None => Reduction::new(0.0, 0.0, (f64::INFINITY, 0.0)),
        });
        let sers: [&Series; LANES] = std::array::from_fn(|l| match (shared, &per_point[l]) {
            (Some(sh), _) if ell[l].is_some() => &sh.series,
            (_, Some(ser)) => ser,
            _ => &dummy,
        });
        let dups = duplicate_lanes(reds.map(|r| r.t), sers);
        for l in 0..m {
            if let Some(lane) = &lanes[l] {
                let q = ell[l].map(|x| reds[l].quarter(&x.wm, dups[l]));
                emit(g0 + l, lane, q.as_ref());
            }
        }
    }
    first
}

/// `(sn, cn, dn, am)` at four arguments of one modulus `md` (`|k| <= 1`) with its
/// [`Series`] and `K(k)` as a double-double known, the four duplications side by side
/// ([`duplicate_lanes`]): each lane bitwise equal to [`crate::ellipj_with`] at the same
/// `u` (the caller of a sampled field, `snaprs_stability::Profile`, computes `K` once
/// instead of once a point).
pub fn ellipj_with_x4(u: [f64; 4], md: &Modulus, ser: &Series, kdd: (f64, f64)) -> [Jacobi; 4] {
    if md.m == 0.0 {
        return u.map(circular);
    }
    if md.kc2 == 0.0 {
        return u.map(hyperbolic);
    }
    let reds = u.map(|ui| {
        let kk = if Reduction::needs_k(ui) {
            kdd
        } else {
            (f64::INFINITY, 0.0)
        };
        Reduction::new(ui, 0.0, kk)
    });
    let dups = duplicate_lanes(reds.map(|r| r.t), [ser; 4]);
    std::array::from_fn(|l| assemble(u[l], &reds[l].quarter(md, dups[l])))
}

/// `(sn, cn, dn, am)(u[i], k[i])` into four output slices `[sn, cn, dn, am]`.
pub fn ellipj_batch(
    u: &[f64],
    k: &[f64],
    outs: [&mut [f64]; 4],
    threads: usize,
) -> Result<(), BatchError> {
    check_len(u, k, outs[0].len())?;
    let shared = shared_for(u, k)?;
    fill_chunks_multi(outs, threads, |start, [sn, cn, dn, am]| {
        jacobi_chunk(u, k, &shared, false, start, sn.len(), |j, lane, q| {
            let r = match q {
                Some(q) => assemble(lane.v, q),
                None if lane.wm.m == 0.0 => circular(lane.v),
                None => hyperbolic(lane.v),
            };
            let r = if lane.md.is_ordinary() {
                r
            } else {
                from_reciprocal(lane.md.k, r)
            };
            (sn[j], cn[j], dn[j], am[j]) = (r.sn, r.cn, r.dn, r.am);
        })
    })
}

/// `out[i] = eps(u[i], k[i])`.
pub fn jacobi_epsilon_batch(
    u: &[f64],
    k: &[f64],
    out: &mut [f64],
    threads: usize,
) -> Result<(), BatchError> {
    check_len(u, k, out.len())?;
    let shared = shared_for(u, k)?;
    fill_chunks(out, threads, |start, slots| {
        let len = slots.len();
        jacobi_chunk(u, k, &shared, true, start, len, |j, lane, q| {
            slots[j] = match (q, lane.md.is_ordinary()) {
                (None, _) if lane.md.m == 0.0 => lane.u,
                (None, _) => lane.u.tanh(),
                (Some(q), true) => {
                    let ee = match (&shared, q.n != 0.0) {
                        (_, false) => f64::NAN,
                        (Some(sh), true) => sh.big_ke().1,
                        (None, true) => lane.md.complete_ke().1,
                    };
                    eps_assemble(lane.u, q, &lane.md, ee)
                }
                (Some(q), false) => {
                    let bb = match (&shared, q.n != 0.0) {
                        (_, false) => f64::NAN,
                        (Some(sh), true) => sh.big_b1(),
                        (None, true) => lane.wm.complete_b(),
                    };
                    eps_reciprocal_assemble(lane.v, q, &lane.wm, bb, lane.md.k)
                }
            };
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_and_per_point_paths_agree_bitwise() {
        let n = 50_000;
        let u: Vec<f64> = (0..n).map(|i| (i as f64 - 25_000.0) * 0.013).collect();
        for kv in [0.3, 0.999_999, 1.0, 2.5] {
            let ks = vec![kv; n];
            let mut a = vec![0.0; n];
            let mut b = vec![0.0; n];
            jacobi_epsilon_batch(&u, &[kv], &mut a, 2).unwrap();
            jacobi_epsilon_batch(&u, &ks, &mut b, 1).unwrap();
            assert!(
                a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()),
                "k={kv}"
            );
        }
    }

    #[test]
    fn every_batch_path_equals_the_one_point_functions_bitwise() {
        // moduli hitting every branch: circular, hyperbolic, k > 1 (also huge), near 1
        let special = [
            0.0,
            1e-300,
            0.3,
            0.999_999,
            1.0 - 1e-15,
            1.0,
            1.0 + 1e-12,
            2.5,
            1e200,
        ];
        let n = 5000;
        let mut u = Vec::with_capacity(n);
        let mut k = Vec::with_capacity(n);
        for i in 0..n {
            let x = ((i as f64) * 0.618_033_988_749_894_8).fract();
            u.push((x - 0.5) * [1e-8, 1.0, 30.0, 3e4][i % 4]);
            k.push(special[i % special.len()]);
        }
        let mut outs = [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let [a, b, c, d] = &mut outs;
        ellipj_batch(&u, &k, [a, b, c, d], 1).unwrap();
        let mut eps = vec![0.0; n];
        jacobi_epsilon_batch(&u, &k, &mut eps, 1).unwrap();
        for i in 0..n {
            let j = crate::ellipj(u[i], k[i]).unwrap();
            let got = [outs[0][i], outs[1][i], outs[2][i], outs[3][i]];
            assert_eq!(
                got.map(f64::to_bits),
                [j.sn, j.cn, j.dn, j.am].map(f64::to_bits),
                "{i}"
            );
            let e = crate::jacobi_epsilon(u[i], k[i]).unwrap();
            assert_eq!(
                eps[i].to_bits(),
                e.to_bits(),
                "eps {i}: u={} k={}",
                u[i],
                k[i]
            );
        }
        // the Legendre integrals, on their domains
        let phi: Vec<f64> = u
            .iter()
            .zip(&k)
            .map(|(p, kk)| {
                if *kk > 1.0 {
                    p.clamp(-0.3, 0.3) * 1e-3
                } else {
                    *p
                }
            })
            .collect();
        let mut f = vec![0.0; n];
        let mut e = vec![0.0; n];
        let kf: Vec<f64> = k
            .iter()
            .map(|kk| if *kk == 1.0 { 0.5 } else { *kk })
            .collect();
        ellipf_batch(&phi, &kf, &mut f, 1).unwrap();
        ellipeinc_batch(&phi, &k, &mut e, 1).unwrap();
        for i in 0..n {
            assert_eq!(
                f[i].to_bits(),
                crate::ellipf(phi[i], kf[i]).unwrap().to_bits(),
                "F {i}"
            );
            assert_eq!(
                e[i].to_bits(),
                crate::ellipeinc(phi[i], k[i]).unwrap().to_bits(),
                "E {i}"
            );
        }
    }

    #[test]
    fn reports_first_bad_index() {
        let phi = [0.1, 0.2, 1.4, 1.5];
        let mut out = [0.0; 4];
        let err = ellipf_batch(&phi, &[1.5], &mut out, 1).unwrap_err();
        assert_eq!(err.0, 2);
        assert!(matches!(err.1, EllipticError::Amplitude { .. }));
        let err = ellipf_batch(&[0.1, f64::NAN], &[0.5, 0.5], &mut [0.0; 2], 1).unwrap_err();
        assert_eq!(err.0, 1);
        assert_eq!(err.1.arg(), "phi");
    }

    #[test]
    fn four_lanes_of_one_modulus_equal_ellipj_with_bitwise() {
        for k in [0.0, 0.3, 0.8, 0.999_999, 1.0] {
            let md = Modulus::new(k).unwrap();
            let ser = Series::new(&md);
            let kdd = if md.kc2 > 0.0 {
                md.complete_k_dd()
            } else {
                (f64::INFINITY, 0.0)
            };
            for g in 0..200 {
                let u = [0, 1, 2, 3].map(|l| (4 * g + l) as f64 * 0.037 - 14.0);
                let four = ellipj_with_x4(u, &md, &ser, kdd);
                for l in 0..4 {
                    let one = crate::ellipj_with(u[l], &md, &ser, || md.complete_k_dd());
                    let bits = |j: Jacobi| [j.sn, j.cn, j.dn, j.am].map(f64::to_bits);
                    assert_eq!(bits(four[l]), bits(one), "k={k} u={}", u[l]);
                }
            }
        }
    }
}
