//! The command-line front end: `bearing-rotor <command> ...`.
//!
//! Each command lives in its own module and returns the process exit code;
//! errors are printed to stderr as one line naming what to fix.

pub mod diagnose;
pub mod diagnose_orders;
pub mod frequencies;
pub mod paper;
pub mod plot_file;
mod progress;
pub mod simulate;

const USAGE: &str = "\
usage: bearing-rotor <command> [arguments]

commands:
  simulate SCENARIO.json -o OUT.csv   simulate a scenario, write every output to CSV
  frequencies SCENARIO.json [--json]  shaft, cage, BPFO, BPFI and ball spin frequencies
  diagnose SCENARIO.json RESULT.csv --signal NAME [--json] [--plot FILE.svg|.png]
           [--band LOW:HIGH] [--baseline BASELINE.csv] [--orders]
                                      envelope diagnosis: defect (outer/inner/none) and load;
                                      --orders: order tracking with shaft.angle (run-ups)
  paper [--out DIR]                   the paper's Figs. 3-4 scenarios diagnosed: report and
                                      figures in DIR (default target/paper/)
  help                                this text
";

/// Runs the command line `args` (without the program name); returns the exit code.
pub fn run(args: &[String]) -> i32 {
    let Some(command) = args.first() else {
        eprint!("{USAGE}");
        return 2;
    };
    let rest = &args[1..];
    let result = match command.as_str() {
        "simulate" => simulate::run(rest),
        "frequencies" => frequencies::run(rest),
        "diagnose" => diagnose::run(rest),
        "paper" => paper::run(rest),
        "help" | "--help" | "-h" => {
            print!("{USAGE}");
            Ok(())
        }
        other => Err(format!("unknown command '{other}'\n{USAGE}")),
    };
    match result {
        Ok(()) => 0,
        Err(message) => {
            eprintln!("bearing-rotor {command}: {message}");
            1
        }
    }
}
