//! The Markdown report of the benchmark.

use std::fmt::Write;

use crate::cases::{CostRow, Row, RESONATORS};
use crate::front_ends::FrontEnds;
use crate::master::Memory;
use crate::reference::REFERENCE_TOLERANCE;

fn percent(x: f64) -> String {
    format!("{:.3} %", 100.0 * x)
}

fn errors((raw, band): (f64, Option<f64>)) -> String {
    match band {
        Some(b) => format!("{} / {}", percent(raw), percent(b)),
        None => format!("{} / –", percent(raw)),
    }
}

fn count(x: Option<f64>) -> String {
    x.map_or("–".to_string(), |v| format!("{v:.0}"))
}

/// A row's real-time factor, steps and evaluations per second, and its
/// resonator and pedestal errors, as table cells.
fn cost_and_errors(r: &Row) -> String {
    format!(
        "{:.1} | {} | {} | {} | {}",
        r.real_time_factor,
        count(r.steps_per_s),
        count(r.evaluations_per_s),
        errors(r.resonator_error),
        errors(r.pedestal_error)
    )
}

pub fn markdown(rows: &[Row], sweep: &[Row], scaling: &[CostRow], memory: &Memory) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Benchmarks\n");
    let _ = writeln!(
        s,
        "Written by `cargo bench -p bearing-rotor-fmu --bench fmu_speed` (after `cargo run --release -p fmu-pack`) on {} cores, \
         one used. The FMU is driven through its C API by the `fmi` crate's importer; real-time factors are \
         the fastest of five runs (the machine is shared; single runs varied by ±20 %, whole runs of the \
         benchmark by up to ±30 %); errors are the worst \
         relative rms error over the resonator (resp. pedestal) accelerations against the same scenario at \
         Dormand–Prince with solver.tolerance = {REFERENCE_TOLERANCE:e}, raw / after an 8–20 kHz band-pass (– where the sampling \
         rate cannot carry the band), the first 0.05 s left out.\n",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    let _ = writeln!(s, "| case | real-time factor | steps / s | RHS evaluations / s | resonator error | pedestal error | defect entries / exits |");
    let _ = writeln!(s, "|---|---:|---:|---:|---:|---:|---:|");
    for r in rows {
        let passages = r
            .passages
            .map_or("–".to_string(), |(a, b)| format!("{a} / {b}"));
        let _ = writeln!(s, "| {} | {} | {passages} |", r.label, cost_and_errors(r));
    }
    let _ = writeln!(s, "\n## The band error signal by signal\n");
    let _ = writeln!(
        s,
        "The 8–20 kHz rms of each signal in the reference run and the relative rms error of the run \
         above in that band (the table's band errors are the worst of these). Bearing 1 carries the \
         defect; bearing 2 is healthy, and its band holds only what reaches it through the rotor.\n"
    );
    let names: Vec<&str> = crate::master::SIGNALS.iter().map(|(n, _)| *n).collect();
    let _ = writeln!(s, "| case | {} |", names.join(" | "));
    let _ = writeln!(s, "|---|{}", "---:|".repeat(names.len()));
    for r in rows {
        if let Some(signals) = &r.band_by_signal {
            let cells: Vec<String> = signals
                .iter()
                .map(|(rms, error)| format!("{rms:.2e} m/s²: {}", percent(*error)))
                .collect();
            let _ = writeln!(s, "| {} | {} |", r.label, cells.join(" | "));
        }
    }
    if !sweep.is_empty() {
        tolerance_sweep(&mut s, sweep);
    }
    let _ = writeln!(s, "\n## How the cost grows\n");
    let _ = writeln!(
        s,
        "| case | wall time [s] | real-time factor | steps / s | RHS evaluations / s |"
    );
    let _ = writeln!(s, "|---|---:|---:|---:|---:|");
    for r in scaling {
        let _ = writeln!(
            s,
            "| {} | {:.3} | {:.1} | {:.0} | {:.0} |",
            r.label, r.wall_s, r.real_time_factor, r.steps_per_s, r.evaluations_per_s
        );
    }
    let _ = writeln!(s, "\n## Memory\n");
    let _ = writeln!(
        s,
        "One simulation instance is {} bytes (`size_of::<Simulation>()`); 1000 live FMU instances hold \
         {:.0} heap bytes each (malloc's count of bytes in use: the instance, its logger and the \
         importer's wrapper). `fmi2DoStep` allocates nothing (`crates/bearing-rotor-scenario/tests/no_allocation.rs`).",
        memory.simulation_bytes, memory.heap_bytes_per_instance
    );
    s
}

fn tolerance_sweep(s: &mut String, sweep: &[Row]) {
    let _ = writeln!(s, "\n## Cost against accuracy\n");
    let _ = writeln!(
        s,
        "Dormand–Prince (the default integrator) on the weight-dominant outer-race case, 50 kHz output, \
         from the default tolerance to the loosest the FMU accepts, against one converged reference. \
         Errors as in the first table; the last two columns are the resonators' band errors alone \
         (bearing 1 defective, bearing 2 healthy). At the loose end the step count stops falling: the \
         14.8 kHz resonator's stability limit holds it, however loose the tolerance.\n"
    );
    let _ = writeln!(s, "| solver.tolerance | real-time factor | steps / s | RHS evaluations / s | resonator error | pedestal error | resonator1.ay band | resonator2.ay band |");
    let _ = writeln!(s, "|---:|---:|---:|---:|---:|---:|---:|---:|");
    for r in sweep {
        let band = |i: usize| {
            r.band_by_signal
                .as_ref()
                .map_or("–".to_string(), |b| percent(b[RESONATORS[i]].1))
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            r.label,
            cost_and_errors(r),
            band(0),
            band(1)
        );
    }
}

/// The front-end table: what each way in costs against the C API.
pub fn front_ends(f: &FrontEnds) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "\n## Front ends\n");
    let _ = writeln!(
        s,
        "The weight-dominant outer-race case, {} s at {:.0} kHz output, every output, default settings, \
         through each way a user has; the fastest of five runs (fmpy: one), wall time of the call \
         (the command line: the whole process, writing the file included). Targets: the Python package \
         at least 0.9 times the C API's real-time factor, the command line to CSV and to Parquet at \
         least 0.75 times.\n",
        f.stop_time,
        1e-3 / f.interval
    );
    let _ = writeln!(
        s,
        "| front end | wall time [s] | real-time factor | relative to the C API |"
    );
    let _ = writeln!(s, "|---|---:|---:|---:|");
    for r in &f.rows {
        let _ = writeln!(
            s,
            "| {} | {:.3} | {:.1} | {:.2} |",
            r.label, r.wall_s, r.real_time_factor, r.relative
        );
    }
    let t = &f.threads;
    let _ = writeln!(
        s,
        "\n`bearing_rotor.simulate_many` of {} cases of {} s (the GIL released for the whole batch): \
         {:.3} s on one thread, {:.3} s on two, {:.2} times faster.",
        t.cases,
        t.case_s,
        t.one_thread_s,
        t.two_threads_s,
        t.one_thread_s / t.two_threads_s
    );
    s
}
