//! The thread pool of `simulate_many`: `threads` OS threads take the jobs
//! in turn; a job that panics becomes an error for its index, and the
//! others go on.

use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The message of a panic payload.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a Rust panic without a message".to_string()
    }
}

/// Runs `job(0..jobs)` on `threads` threads (at least 1, at most `jobs`);
/// the results in index order, a panic as `Err(its message)`. The calling
/// thread runs `watch` every `POLL_INTERVAL` until the jobs are done (to
/// look for Ctrl-C).
pub fn run_indexed<T: Send>(
    jobs: usize,
    threads: usize,
    job: impl Fn(usize) -> T + Sync,
    watch: impl Fn(),
) -> Vec<Result<T, String>> {
    let next = AtomicUsize::new(0);
    let worker = || {
        let mut done = Vec::new();
        loop {
            let i = next.fetch_add(1, Ordering::Relaxed);
            if i >= jobs {
                return done;
            }
            let result = catch_unwind(AssertUnwindSafe(|| job(i)))
                .map_err(|payload| panic_message(payload.as_ref()));
            done.push((i, result));
        }
    };
    let mut slots: Vec<Option<Result<T, String>>> = (0..jobs).map(|_| None).collect();
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads.clamp(1, jobs.max(1)))
            .map(|_| scope.spawn(worker))
            .collect();
        while !handles.iter().all(|h| h.is_finished()) {
            watch();
            std::thread::sleep(crate::interrupt::POLL_INTERVAL);
        }
        let mut lost = None;
        for handle in handles {
            match handle.join() {
                Ok(done) => {
                    for (i, result) in done {
                        slots[i] = Some(result);
                    }
                }
                Err(payload) => lost = Some(panic_message(payload.as_ref())),
            }
        }
        let lost = lost.unwrap_or_else(|| "the worker thread stopped".to_string());
        slots
            .into_iter()
            .map(|slot| slot.unwrap_or_else(|| Err(format!("worker thread panicked: {lost}"))))
            .collect()
    })
}
