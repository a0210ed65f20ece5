//! Element-wise evaluation over slices, in parallel on a per-call pool
//! ([`snaprs_parallel::fill`]). `k` is either one modulus for all points (its complete
//! integrals are then computed once) or one modulus per point. On a domain error the
//! smallest failing index is returned with the error.

use crate::carlson::{rf_lanes, rf_rd_lanes};
use crate::error::EllipticError;
use crate::jacobi::{
    ellipj_reciprocal, ellipj_with, epsilon_reciprocal, epsilon_with, Jacobi, Series,
};
use crate::legendre::{EPlan, FPlan};
use crate::modulus::{ordinary, Modulus};
use snaprs_parallel::{fill, fill_chunks, fill_multi};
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

/// Applies `per_point(x, k)` or, for a single modulus, `shared(x, &Shared)`.
fn run<T: Send>(
    x: &[f64],
    k: &[f64],
    out: &mut [T],
    threads: usize,
    arg: &'static str,
    per_point: impl Fn(f64, f64) -> Result<T, EllipticError> + Sync,
    shared: impl Fn(f64, &Shared) -> Result<T, EllipticError> + Sync,
) -> Result<(), BatchError> {
    check_len(x, k, out.len())?;
    if k.len() == 1 && x.len() > 1 {
        let sh = Shared::new(k[0]).map_err(|e| (0, e))?;
        fill(out, threads, |i| shared(finite_at(arg, x[i])?, &sh))
    } else {
        fill(out, threads, |i| per_point(x[i], k[i]))
    }
}

/// Points evaluated together on parallel Carlson lanes ([`crate::rf_lanes`]).
const LANES: usize = 4;

/// One chunk of a Legendre-integral batch, `LANES` points at a time: `plan(i)` reduces
/// point `i` (or fails), `args` gives its Carlson arguments (`None`: not needed), `carlson`
/// evaluates `LANES` argument triples at once and `finish` assembles each value. Lanes are
/// bitwise independent, so every value equals the one-point evaluation.
fn lanes_chunk<P: Copy>(
    start: usize,
    slots: &mut [f64],
    plan: impl Fn(usize) -> Result<(P, Modulus), EllipticError>,
    args: impl Fn(&P) -> Option<(f64, f64, f64)>,
    carlson: impl Fn([f64; LANES], [f64; LANES], [f64; LANES]) -> ([f64; LANES], [f64; LANES]),
    finish: impl Fn(&P, &Modulus, f64, f64) -> f64,
) -> Option<BatchError> {
    let mut first = None;
    for (g, group) in slots.chunks_mut(LANES).enumerate() {
        let base = start + g * LANES;
        let mut plans = [None; LANES];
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
        for (l, slot) in group.iter_mut().enumerate() {
            if let Some((pl, md)) = &plans[l] {
                *slot = finish(pl, md, f[l], d[l]);
            }
        }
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
            |x, y, z| (rf_lanes(x, y, z), [0.0; LANES]),
            |pl, md, f, _| match &shared {
                Some(sh) => pl.finish(f, || sh.big_kdd()),
                None => pl.finish(f, || md.complete_k_dd()),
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
            rf_rd_lanes,
            |pl, md, f, d| match &shared {
                Some(sh) => pl.finish(f, d, || sh.big_ke().1),
                None => pl.finish(f, d, || md.complete_ke().1),
            },
        )
    })
}

/// `out[i] = K(k[i])`.
pub fn ellipk_batch(k: &[f64], out: &mut [f64], threads: usize) -> Result<(), BatchError> {
    run(
        k,
        k,
        out,
        threads,
        "k",
        |_, k| crate::ellipk(k),
        |_, sh| {
            ordinary(sh.md.k).map(|_| {
                if sh.md.kc2 == 0.0 {
                    f64::INFINITY
                } else {
                    sh.big_kdd().0
                }
            })
        },
    )
}

/// `out[i] = E(k[i])`.
pub fn ellipe_batch(k: &[f64], out: &mut [f64], threads: usize) -> Result<(), BatchError> {
    run(
        k,
        k,
        out,
        threads,
        "k",
        |_, k| crate::ellipe(k),
        |_, sh| ordinary(sh.md.k).map(|_| sh.big_ke().1),
    )
}

/// `(sn, cn, dn, am)(u[i], k[i])` into four output slices `[sn, cn, dn, am]`.
pub fn ellipj_batch(
    u: &[f64],
    k: &[f64],
    outs: [&mut [f64]; 4],
    threads: usize,
) -> Result<(), BatchError> {
    check_len(u, k, outs[0].len())?;
    let four = |j: Jacobi| [j.sn, j.cn, j.dn, j.am];
    if k.len() == 1 && u.len() > 1 {
        let sh = Shared::new(k[0]).map_err(|e| (0, e))?;
        fill_multi(outs, threads, |i| {
            let u = finite_at("u", u[i])?;
            if sh.md.is_ordinary() {
                Ok(four(ellipj_with(u, &sh.md, &sh.series, || sh.big_kdd())))
            } else {
                ellipj_reciprocal(u, &sh.md, &sh.rm, &sh.series, || sh.big_kdd()).map(four)
            }
        })
    } else {
        fill_multi(outs, threads, |i| crate::ellipj(u[i], k[i]).map(four))
    }
}

/// `out[i] = eps(u[i], k[i])`.
pub fn jacobi_epsilon_batch(
    u: &[f64],
    k: &[f64],
    out: &mut [f64],
    threads: usize,
) -> Result<(), BatchError> {
    run(u, k, out, threads, "u", crate::jacobi_epsilon, |u, sh| {
        if sh.md.is_ordinary() {
            Ok(epsilon_with(u, &sh.md, &sh.series, || {
                (sh.big_kdd(), sh.big_ke().1)
            }))
        } else {
            epsilon_reciprocal(u, &sh.md, &sh.rm, &sh.series, || {
                (sh.big_kdd(), sh.big_b1())
            })
        }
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
}
