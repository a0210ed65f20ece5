//! # snaprs-parallel
//!
//! Element-wise and tile-parallel loops on a rayon pool **owned by the call** (never the
//! global pool: a forked child would deadlock on it). Work is cut into fixed-size chunks
//! and every element has its own output slot, so results are bitwise identical for any
//! number of threads; an error reports the smallest failing index, also independent of
//! the thread count.

use rayon::prelude::*;

/// rayon's parallel iterators, for callers that run their own loops inside [`with_pool`].
pub mod rayon_prelude {
    pub use rayon::prelude::*;
}

/// Elements per chunk: fixed, so that the work split never depends on the thread count.
pub const CHUNK: usize = 4096;
/// Below this many elements a call stays on the calling thread (a pool costs ~50 us).
pub const PARALLEL_MIN: usize = 32 * 1024;

/// Number of threads to use: `requested`, or all available cores when `None` / 0.
pub fn resolve_threads(requested: Option<usize>) -> usize {
    match requested {
        Some(n) if n > 0 => n,
        _ => std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1),
    }
}

/// Runs `body` on a fresh pool of `threads` threads (at least one): rayon's parallel
/// iterators inside `body` run on it, never on the global pool, also for one thread (a
/// one-thread pool costs a thread spawn, ~50 us).
pub fn with_pool<R: Send>(threads: usize, body: impl FnOnce() -> R + Send) -> R {
    match rayon::ThreadPoolBuilder::new()
        .num_threads(threads.max(1))
        .build()
    {
        Ok(pool) => pool.install(body),
        // no thread could be spawned: the work is still done, on the caller's thread
        Err(_) => body(),
    }
}

/// `out[i] = f(i)` for every index, in parallel when `out` is long enough. On error
/// returns the smallest failing index and its error (all other slots are still written).
pub fn fill<T, E, F>(out: &mut [T], threads: usize, f: F) -> Result<(), (usize, E)>
where
    T: Send,
    E: Send,
    F: Fn(usize) -> Result<T, E> + Sync,
{
    fill_chunks(out, threads, |start, slots| {
        let mut first = None;
        for (j, slot) in slots.iter_mut().enumerate() {
            match f(start + j) {
                Ok(v) => *slot = v,
                Err(e) => {
                    if first.is_none() {
                        first = Some((start + j, e));
                    }
                }
            }
        }
        first
    })
}

/// The chunk-level form of [`fill`]: `chunk(start, slots)` fills `slots`, the outputs of
/// indices `start..start + slots.len()` (at most [`CHUNK`] of them), and returns its
/// first failing index, if any. For kernels that process several elements at once.
pub fn fill_chunks<T, E, F>(out: &mut [T], threads: usize, chunk: F) -> Result<(), (usize, E)>
where
    T: Send,
    E: Send,
    F: Fn(usize, &mut [T]) -> Option<(usize, E)> + Sync,
{
    let run = |(ci, slots): (usize, &mut [T])| chunk(ci * CHUNK, slots);
    let first = if threads <= 1 || out.len() < PARALLEL_MIN {
        out.chunks_mut(CHUNK).enumerate().filter_map(run).next()
    } else {
        with_pool(threads, || {
            out.par_chunks_mut(CHUNK)
                .enumerate()
                .filter_map(run)
                .min_by_key(|(i, _)| *i)
        })
    };
    match first {
        None => Ok(()),
        Some(e) => Err(e),
    }
}

/// Like [`fill`] for `N` output arrays of equal length: `f(i)` returns the `N` values of
/// element `i`, written to `outs[0][i], ..., outs[N-1][i]`.
pub fn fill_multi<const N: usize, E, F>(
    outs: [&mut [f64]; N],
    threads: usize,
    f: F,
) -> Result<(), (usize, E)>
where
    E: Send,
    F: Fn(usize) -> Result<[f64; N], E> + Sync,
{
    fill_chunks_multi(outs, threads, |start, mut slots| {
        let mut first = None;
        let m = slots.first().map_or(0, |s| s.len());
        for j in 0..m {
            match f(start + j) {
                Ok(v) => {
                    for (slot, x) in slots.iter_mut().zip(v) {
                        slot[j] = x;
                    }
                }
                Err(e) => {
                    if first.is_none() {
                        first = Some((start + j, e));
                    }
                }
            }
        }
        first
    })
}

/// The chunk-level form of [`fill_multi`] (see [`fill_chunks`]): `chunk(start, slots)`
/// fills the same range of every output.
pub fn fill_chunks_multi<const N: usize, E, F>(
    outs: [&mut [f64]; N],
    threads: usize,
    chunk: F,
) -> Result<(), (usize, E)>
where
    E: Send,
    F: Fn(usize, [&mut [f64]; N]) -> Option<(usize, E)> + Sync,
{
    let len = outs.first().map_or(0, |o| o.len());
    assert!(
        outs.iter().all(|o| o.len() == len),
        "outputs of unequal length"
    );
    // transpose: one entry per chunk, holding that chunk of every output
    let mut per_array = outs.map(|o| o.chunks_mut(CHUNK));
    let chunks: Vec<(usize, [&mut [f64]; N])> = (0..len.div_ceil(CHUNK))
        .map(|ci| {
            let slots = std::array::from_fn(|a| per_array[a].next().unwrap_or_default());
            (ci, slots)
        })
        .collect();
    let run = |(ci, slots): (usize, [&mut [f64]; N])| chunk(ci * CHUNK, slots);
    let first = if threads <= 1 || len < PARALLEL_MIN {
        chunks.into_iter().filter_map(run).next()
    } else {
        with_pool(threads, || {
            chunks
                .into_par_iter()
                .filter_map(run)
                .min_by_key(|(i, _)| *i)
        })
    };
    match first {
        None => Ok(()),
        Some(e) => Err(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pool_has_the_threads_asked_for_also_one() {
        for t in [1, 2, 3] {
            assert_eq!(with_pool(t, rayon::current_num_threads), t);
        }
        // parallel iterators inside run on the call's pool, not the global one
        let on: Vec<usize> = with_pool(1, || {
            (0..64)
                .into_par_iter()
                .map(|_| rayon::current_num_threads())
                .collect()
        });
        assert!(on.iter().all(|&n| n == 1));
    }

    #[test]
    fn multi_output_matches_single() {
        let n = PARALLEL_MIN + 5;
        let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
        fill_multi([&mut a[..], &mut b[..]], 2, |i| -> Result<[f64; 2], ()> {
            Ok([i as f64, -(i as f64)])
        })
        .unwrap();
        assert!((0..n).all(|i| a[i] == i as f64 && b[i] == -(i as f64)));
    }

    #[test]
    fn same_result_for_any_thread_count() {
        let n = 3 * PARALLEL_MIN + 17;
        let f = |i: usize| -> Result<f64, ()> { Ok((i as f64).sqrt().sin()) };
        let mut a = vec![0.0; n];
        let mut b = vec![0.0; n];
        fill(&mut a, 1, f).unwrap();
        fill(&mut b, 2, f).unwrap();
        assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
    }

    #[test]
    fn reports_the_smallest_failing_index() {
        let n = 2 * PARALLEL_MIN;
        let f = |i: usize| -> Result<f64, usize> {
            if i % 10_007 == 10_006 {
                Err(i)
            } else {
                Ok(1.0)
            }
        };
        for threads in [1, 2, 3] {
            let mut out = vec![0.0; n];
            assert_eq!(fill(&mut out, threads, f), Err((10_006, 10_006)));
        }
    }

    #[test]
    fn resolves_thread_counts() {
        assert_eq!(resolve_threads(Some(3)), 3);
        assert!(resolve_threads(None) >= 1);
        assert!(resolve_threads(Some(0)) >= 1);
    }
}
