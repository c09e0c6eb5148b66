//! Ctrl-C during a long run: the runs check, a few times a second, whether
//! Python has a signal pending (a KeyboardInterrupt), and stop if so. The
//! check needs the GIL and only Python's main thread sees signals, so the
//! thread that waits in Python polls and the workers read a flag.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use pyo3::prelude::*;

/// How often the waiting thread looks for a pending signal.
pub const POLL_INTERVAL: Duration = Duration::from_millis(50);

/// A pending interrupt, shared by the runs of one call.
#[derive(Default)]
pub struct Interrupt {
    raised: AtomicBool,
    error: Mutex<Option<PyErr>>,
}

impl Interrupt {
    /// Whether a run should stop.
    pub fn raised(&self) -> bool {
        self.raised.load(Ordering::Relaxed)
    }

    /// On the thread that entered Python (the main thread for a script):
    /// takes the GIL briefly and runs Python's signal handlers; an
    /// exception (KeyboardInterrupt) raises the flag.
    pub fn check_signals(&self) -> bool {
        if self.raised() {
            return true;
        }
        if let Err(e) = Python::attach(|py| py.check_signals()) {
            *self.error.lock().unwrap_or_else(|p| p.into_inner()) = Some(e);
            self.raised.store(true, Ordering::Relaxed);
        }
        self.raised()
    }

    /// The exception the signal handler raised, once the runs stopped.
    pub fn take_error(&self) -> Option<PyErr> {
        self.error.lock().unwrap_or_else(|p| p.into_inner()).take()
    }
}

/// Rate-limits [`Interrupt::check_signals`] for a run on the thread that
/// entered Python.
pub struct Poller<'a> {
    interrupt: &'a Interrupt,
    last: Instant,
}

impl<'a> Poller<'a> {
    pub fn new(interrupt: &'a Interrupt) -> Poller<'a> {
        Poller {
            interrupt,
            last: Instant::now(),
        }
    }

    /// Whether to stop; looks for a signal at most every [`POLL_INTERVAL`].
    pub fn should_stop(&mut self) -> bool {
        if self.last.elapsed() >= POLL_INTERVAL {
            self.last = Instant::now();
            return self.interrupt.check_signals();
        }
        self.interrupt.raised()
    }
}
