//! `bearing-rotor simulate SCENARIO.json -o OUT.csv`.

use std::io::{BufWriter, Write};
use std::path::PathBuf;

use bearing_rotor::variables;
use bearing_rotor_scenario::Scenario;

use crate::progress::Progress;

/// Simulate a scenario and write every output to a CSV file.
///
/// The CSV has a `time` column and one column per output, one row per
/// output interval, every number printed so that it parses back to the
/// same f64. A failed run leaves no partial file.
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (JSON: parameters, stop_time, output_interval,
    /// and optionally inputs and gear_mesh).
    pub scenario: PathBuf,
    /// The CSV file to write.
    #[arg(short = 'o', long = "output", value_name = "OUT.csv")]
    pub output: PathBuf,
    /// Draw the progress bar on stderr even when it is not a terminal.
    #[arg(long)]
    pub progress: bool,
}

/// Simulates and writes the CSV.
pub fn run(args: Args) -> Result<(), String> {
    let scenario = Scenario::load(&args.scenario)?;
    // Write to a temporary file beside the target, renamed at the end, so a
    // failed run never leaves a truncated CSV that looks complete.
    let partial = args.output.with_extension("csv.partial");
    let file = std::fs::File::create(&partial)
        .map_err(|e| format!("cannot create {}: {e}", partial.display()))?;
    let mut out = BufWriter::new(file);
    write_csv(
        &scenario,
        &mut out,
        &Progress::new("simulate", args.progress),
    )
    .inspect_err(|_| {
        let _ = std::fs::remove_file(&partial);
    })?;
    drop(out);
    std::fs::rename(&partial, &args.output)
        .map_err(|e| format!("cannot write {}: {e}", args.output.display()))?;
    Ok(())
}

/// Simulates `scenario` and writes the CSV (header `time` + every output).
pub fn write_csv(
    scenario: &Scenario,
    out: &mut impl Write,
    progress: &Progress,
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
                    progress.suspend(|| eprintln!("warning: {overload}"));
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
