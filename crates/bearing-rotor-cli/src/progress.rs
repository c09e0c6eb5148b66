//! The progress bar of long commands (indicatif), on stderr: drawn when
//! stderr is a terminal, or always with `--progress`; never mixed into
//! output a program reads (stdout).

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// Redraws per second.
const REFRESH_HZ: u8 = 10;
/// Steps of the bar: the fraction done is reported in thousandths.
const STEPS: u64 = 1000;

/// A bar over the fraction (0 to 1) of a run.
pub struct Progress {
    bar: ProgressBar,
}

impl Progress {
    /// A bar labelled `label`; `forced` draws it even when stderr is not a
    /// terminal (a CI log, a file).
    pub fn new(label: &'static str, forced: bool) -> Self {
        let target = if forced {
            ProgressDrawTarget::term_like_with_hz(Box::new(console::Term::stderr()), REFRESH_HZ)
        } else if std::io::stderr().is_terminal() {
            ProgressDrawTarget::stderr_with_hz(REFRESH_HZ)
        } else {
            ProgressDrawTarget::hidden()
        };
        let bar = ProgressBar::with_draw_target(Some(STEPS), target);
        bar.set_style(
            ProgressStyle::with_template(
                "{prefix} [{bar:40}] {percent:>3}%  {elapsed_precise}, {eta} left",
            )
            .expect("the template is valid")
            .progress_chars("#>."),
        );
        bar.set_prefix(label);
        Progress { bar }
    }

    /// Reports that `fraction` (0..=1) of the work is done.
    pub fn update(&self, fraction: f64) {
        self.bar
            .set_position((fraction.clamp(0.0, 1.0) * STEPS as f64) as u64);
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl Progress {
    /// Runs `f` (which prints to stderr) with the bar hidden meanwhile.
    pub fn suspend<R>(&self, f: impl FnOnce() -> R) -> R {
        self.bar.suspend(f)
    }
}
