//! `bearing-rotor simulate SCENARIO.json -o OUT.csv|OUT.parquet`.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use bearing_rotor::variables::{self, Variable};
use bearing_rotor_scenario::results::csv_writer::CsvWriter;
use bearing_rotor_scenario::results::parquet_file::ParquetWriter;
use bearing_rotor_scenario::results::sink::Pipelined;
use bearing_rotor_scenario::results::{self, Format, ResultSink};
use bearing_rotor_scenario::Scenario;

use crate::progress::Progress;

/// Simulate a scenario and write every output to a CSV or Parquet file.
///
/// The file has a `time` column and one column per output, one row per
/// output interval. CSV prints every number so that it parses back to the
/// same f64; Parquet stores float64 columns (snappy), with the scenario and
/// the model's GUID in its key-value metadata. A failed run leaves no
/// partial file.
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (JSON: parameters, stop_time, output_interval,
    /// and optionally inputs and gear_mesh).
    pub scenario: PathBuf,
    /// The result file to write: .csv or .parquet.
    #[arg(short = 'o', long = "output", value_name = "OUT.csv|OUT.parquet", value_parser = result_file)]
    pub output: PathBuf,
    /// Draw the progress bar on stderr even when it is not a terminal.
    #[arg(long)]
    pub progress: bool,
}

fn result_file(text: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(text);
    Format::of(&path)
        .map(|_| path)
        .map_err(|e| e.problem.to_string())
}

/// Simulates and writes the result file.
pub fn run(args: Args) -> Result<(), String> {
    let text = std::fs::read_to_string(&args.scenario)
        .map_err(|e| format!("cannot read {}: {e}", args.scenario.display()))?;
    let scenario = Scenario::parse(&text).map_err(|e| e.within(args.scenario.display()))?;
    // Write to a temporary file beside the target, renamed at the end, so a
    // failed run never leaves a truncated file that looks complete.
    let mut partial = args.output.clone().into_os_string();
    partial.push(".partial");
    let partial = PathBuf::from(partial);
    let outputs: Vec<&'static Variable> = variables::outputs().collect();
    let result = create_sink(&partial, &outputs, &text).and_then(|sink| {
        simulate_into(
            &scenario,
            &outputs,
            sink,
            &Progress::new("simulate", args.progress),
        )
    });
    if let Err(e) = result {
        let _ = std::fs::remove_file(&partial);
        return Err(e);
    }
    std::fs::rename(&partial, &args.output)
        .map_err(|e| format!("cannot write {}: {e}", args.output.display()))
}

/// The writer for `path` by its extension, on a thread of its own.
fn create_sink(
    path: &Path,
    outputs: &[&'static Variable],
    scenario_json: &str,
) -> Result<Box<dyn ResultSink>, String> {
    let format = Format::of(path.with_extension("").as_path()).map_err(|e| e.to_string())?;
    let file = File::create(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let out = BufWriter::with_capacity(1 << 20, file);
    let names: Vec<&str> = outputs.iter().map(|v| v.name).collect();
    let sink: Box<dyn ResultSink> = match format {
        Format::Csv => Box::new(CsvWriter::new(out, &names)?),
        Format::Parquet => Box::new(ParquetWriter::new(
            out,
            &names,
            &results::metadata(scenario_json),
        )?),
    };
    Ok(Box::new(Pipelined::new(sink, names.len())?))
}

/// Simulates `scenario` and hands every sample of `outputs` to `sink`.
pub fn simulate_into(
    scenario: &Scenario,
    outputs: &[&'static Variable],
    mut sink: Box<dyn ResultSink>,
    progress: &Progress,
) -> Result<(), String> {
    let mut write_error = None;
    let mut row = vec![0.0; outputs.len()];
    let mut overload_told = false;
    let result = scenario.run(
        |t, sim| {
            if !overload_told {
                if let Some(overload) = sim.first_overload() {
                    progress.suspend(|| eprintln!("warning: {overload}"));
                    overload_told = true;
                }
            }
            if write_error.is_some() {
                return;
            }
            for (slot, v) in row.iter_mut().zip(outputs) {
                *slot = sim.value(v);
            }
            if let Err(e) = sink.push(t, &row) {
                write_error = Some(e);
            }
        },
        |fraction| progress.update(fraction),
    );
    progress.finish();
    if let Some(e) = write_error {
        return Err(e.into());
    }
    result.map_err(|e| e.to_string())?;
    sink.finish().map_err(String::from)
}
