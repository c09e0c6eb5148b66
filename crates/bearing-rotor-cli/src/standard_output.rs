//! Writing a command's report to standard output.
//!
//! A report piped into `head`, or into a pager that is quit early, finds
//! the pipe closed. That is the reader's choice, not a failure of the
//! command: the rest of the report is dropped quietly and the command
//! succeeds, where `println!` would panic with a backtrace.

use std::io::{ErrorKind, Write};

/// Writes `text` and a newline to standard output. A closed pipe ends the
/// output quietly; any other write error fails the command with a message.
pub fn print_line(text: &str) -> Result<(), String> {
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|()| out.flush()) {
        Err(e) if e.kind() != ErrorKind::BrokenPipe => {
            Err(format!("cannot write to standard output: {e}"))
        }
        _ => Ok(()),
    }
}
