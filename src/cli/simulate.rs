//! `bearing-rotor simulate SCENARIO.json -o OUT.csv`.

use std::io::{BufWriter, Write};
use std::path::PathBuf;

use super::progress::Progress;
use crate::scenario::Scenario;
use crate::variables;

/// Parses the arguments, simulates, writes the CSV.
pub fn run(args: &[String]) -> Result<(), String> {
    let mut scenario_path = None;
    let mut output_path = None;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "-o" | "--output" => {
                output_path = Some(PathBuf::from(it.next().ok_or("-o needs a file name")?))
            }
            other if other.starts_with('-') => return Err(format!("unknown option '{other}'")),
            other if scenario_path.is_none() => scenario_path = Some(PathBuf::from(other)),
            other => return Err(format!("unexpected argument '{other}'")),
        }
    }
    let scenario_path =
        scenario_path.ok_or("usage: bearing-rotor simulate SCENARIO.json -o OUT.csv")?;
    let output_path = output_path.ok_or("missing -o OUT.csv")?;
    let scenario = Scenario::load(&scenario_path)?;
    // Write to a temporary file beside the target, renamed at the end, so a
    // failed run never leaves a truncated CSV that looks complete.
    let partial = output_path.with_extension("csv.partial");
    let file = std::fs::File::create(&partial)
        .map_err(|e| format!("cannot create {}: {e}", partial.display()))?;
    let mut out = BufWriter::new(file);
    write_csv(&scenario, &mut out, Progress::new("simulate")).inspect_err(|_| {
        let _ = std::fs::remove_file(&partial);
    })?;
    drop(out);
    std::fs::rename(&partial, &output_path)
        .map_err(|e| format!("cannot write {}: {e}", output_path.display()))?;
    Ok(())
}

/// Simulates `scenario` and writes the CSV (header `time` + every output).
pub fn write_csv(
    scenario: &Scenario,
    out: &mut impl Write,
    mut progress: Progress,
) -> Result<(), String> {
    let outputs: Vec<_> = variables::outputs().collect();
    let mut header = String::from("time");
    for v in &outputs {
        header.push(',');
        header.push_str(v.name);
    }
    writeln!(out, "{header}").map_err(|e| e.to_string())?;
    let mut io_error = None;
    let mut line = String::new();
    let mut overload_told = false;
    let result = scenario.run(
        |t, sim| {
            if !overload_told {
                if let Some(overload) = sim.first_overload() {
                    eprintln!("warning: {overload}");
                    overload_told = true;
                }
            }
            if io_error.is_some() {
                return;
            }
            use std::fmt::Write as _;
            line.clear();
            let _ = write!(line, "{t}");
            for v in &outputs {
                // `{:e}` prints the shortest text that parses back to the same f64.
                let _ = write!(
                    line,
                    ",{:e}",
                    sim.get_real(v.value_reference)
                        .expect("outputs are readable")
                );
            }
            line.push('\n');
            if let Err(e) = out.write_all(line.as_bytes()) {
                io_error = Some(e);
            }
        },
        |fraction| progress.update(fraction),
    );
    progress.finish();
    if let Some(e) = io_error {
        return Err(format!("write failed: {e}"));
    }
    result.map_err(|e| e.to_string())?;
    out.flush().map_err(|e| e.to_string())
}
