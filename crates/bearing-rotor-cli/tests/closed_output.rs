//! A report written into a pipe whose reader has gone (`| head`, a pager
//! quit early) ends quietly: exit code 0 and no panic on standard error.

use std::process::{Command, Stdio};

#[test]
fn a_closed_pipe_ends_the_report_quietly() {
    let (reader, writer) = std::io::pipe().unwrap();
    // The reader is gone before the command writes a byte: every write
    // meets a closed pipe, whatever the timing.
    drop(reader);
    let output = Command::new(env!("CARGO_BIN_EXE_bearing-rotor"))
        .args(["frequencies", "--balls", "9", "--ball-diameter", "0.00794"])
        .args(["--pitch-diameter", "0.03904", "--rpm", "1797"])
        .stdout(writer)
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(0), "{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
}

#[test]
fn a_full_device_fails_with_a_message() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // not a Linux machine: nothing to check
    };
    let output = Command::new(env!("CARGO_BIN_EXE_bearing-rotor"))
        .args(["frequencies", "--balls", "9", "--ball-diameter", "0.00794"])
        .args(["--pitch-diameter", "0.03904", "--rpm", "1797"])
        .stdout(full)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("cannot write to standard output") && !stderr.contains("panicked"),
        "{stderr}"
    );
}
