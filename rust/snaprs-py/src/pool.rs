//! Long parallel work that stays interruptible and reports progress: the items run on
//! Rust threads with the GIL released, all at once (no barrier between blocks), while the
//! calling thread checks for Ctrl-C and reports progress every few milliseconds; or in
//! blocks with Ctrl-C checked between them ([`par_blocks`]).

use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::time::Duration;

/// How often the calling thread checks for signals and reports progress.
const POLL: Duration = Duration::from_millis(25);

/// `f` over `items` on `threads` Rust threads (work-stealing, results in order and
/// independent of the thread count). Every [`POLL`] the calling thread re-attaches to
/// Python to check for Ctrl-C (which stops the items not yet started and raises
/// `KeyboardInterrupt`) and to call `progress(done)` with the number of items finished.
pub(crate) fn par_interruptible<T: Sync, R: Send>(
    py: Python<'_>,
    items: &[T],
    threads: Option<i64>,
    progress: Option<Py<PyAny>>,
    f: impl Fn(&T) -> R + Sync,
) -> PyResult<Vec<R>> {
    let t = crate::convert::threads("threads", threads)?;
    let cancel = AtomicBool::new(false);
    let done = AtomicUsize::new(0);
    let mut reported = 0;
    let report = |py: Python<'_>| -> PyResult<()> {
        let n = done.load(Ordering::Relaxed);
        if n != reported {
            if let Some(cb) = &progress {
                cb.bind(py).call1((n,))?;
            }
        }
        reported = n;
        Ok(())
    };
    let results = polled(py, &cancel, report, || {
        snaprs_parallel::with_pool(t, || {
            use snaprs_parallel::rayon_prelude::*;
            items
                .par_iter()
                .map(|it| {
                    if cancel.load(Ordering::Relaxed) {
                        return None;
                    }
                    let r = f(it);
                    done.fetch_add(1, Ordering::Relaxed);
                    Some(r)
                })
                .collect::<Vec<Option<R>>>()
        })
    })?;
    results
        .into_iter()
        .map(|r| r.ok_or_else(|| pyo3::exceptions::PyKeyboardInterrupt::new_err("interrupted")))
        .collect()
}

/// `f(cancel)` on a Rust thread with the GIL released, while the calling thread checks for
/// Ctrl-C every [`POLL`]: on a signal it sets `cancel` (which `f` checks as it goes), waits
/// for `f` to return and raises `KeyboardInterrupt`.
pub(crate) fn interruptible<R: Send>(
    py: Python<'_>,
    f: impl FnOnce(&AtomicBool) -> R + Send,
) -> PyResult<R> {
    let cancel = AtomicBool::new(false);
    polled(py, &cancel, |_| Ok(()), || f(&cancel))
}

/// Items handed to the thread pool at a time by [`par_blocks`]; Ctrl-C is checked between
/// blocks.
const BLOCK: usize = 512;

/// `f` over `items` on Rust threads with the GIL released, one item per task, in blocks of
/// [`BLOCK`] with Ctrl-C checked between them; the results in order, independent of the
/// number of threads.
pub(crate) fn par_blocks<T: Sync, R: Send>(
    py: Python<'_>,
    items: &[T],
    threads: Option<i64>,
    f: impl Fn(&T) -> R + Sync,
) -> PyResult<Vec<R>> {
    let t = crate::convert::threads("threads", threads)?;
    let mut out = Vec::with_capacity(items.len());
    for block in items.chunks(BLOCK) {
        let done: Vec<R> = py.detach(|| {
            snaprs_parallel::with_pool(t, || {
                use snaprs_parallel::rayon_prelude::*;
                block.par_iter().map(&f).collect()
            })
        });
        out.extend(done);
        py.check_signals()?;
    }
    Ok(out)
}

/// [`interruptible`] with progress: `f(cancel, done)` stores the fraction done (`f64` bits)
/// in `done` as it goes, and the calling thread passes it to `progress` whenever it changed
/// at a poll.
pub(crate) fn interruptible_progress<R: Send>(
    py: Python<'_>,
    progress: Option<Py<PyAny>>,
    f: impl FnOnce(&AtomicBool, &AtomicU64) -> R + Send,
) -> PyResult<R> {
    let cancel = AtomicBool::new(false);
    let done = AtomicU64::new(0f64.to_bits());
    let mut reported = u64::MAX;
    let report = |py: Python<'_>| -> PyResult<()> {
        let bits = done.load(Ordering::Relaxed);
        if bits != reported {
            if let Some(cb) = &progress {
                cb.bind(py).call1((f64::from_bits(bits),))?;
            }
        }
        reported = bits;
        Ok(())
    };
    polled(py, &cancel, report, || f(&cancel, &done))
}

/// `work` on a scoped Rust thread with the GIL released, while the calling thread
/// re-attaches every [`POLL`] to check for Ctrl-C and run `report` (progress), once more
/// after `work` finished. A signal or an error of `report` sets `cancel` (which `work`
/// checks as it goes), waits for `work` to return and is raised.
fn polled<R: Send>(
    py: Python<'_>,
    cancel: &AtomicBool,
    mut report: impl FnMut(Python<'_>) -> PyResult<()> + Send,
    work: impl FnOnce() -> R + Send,
) -> PyResult<R> {
    let (result, err) = py.detach(|| {
        std::thread::scope(|scope| {
            let worker = scope.spawn(work);
            let mut err: Option<PyErr> = None;
            loop {
                let finished = worker.is_finished();
                let polled = Python::attach(|py| -> PyResult<()> {
                    py.check_signals()?;
                    report(py)
                });
                if let Err(e) = polled {
                    cancel.store(true, Ordering::Relaxed);
                    err = Some(e);
                    break;
                }
                if finished {
                    break;
                }
                std::thread::sleep(POLL);
            }
            (worker.join(), err)
        })
    });
    if let Some(e) = err {
        return Err(e);
    }
    result.map_err(|_| {
        pyo3::exceptions::PyRuntimeError::new_err("a worker thread panicked (a bug in snaprs)")
    })
}
