//! `bearing-rotor`: the command line of the bearing-rotor model.
//!
//! One module per command under [`commands`]; each returns `Err(message)`
//! for a runtime failure, printed as one line naming what to fix (exit
//! code 1). Usage errors are clap's, or a command's [`Failure::Usage`] for
//! options that only fit together (exit code 2, the offending argument
//! named).

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod commands;
mod plot;
mod progress;
mod standard_output;

/// Simulate a rotor on two ball bearings with localized raceway defects,
/// and diagnose its vibration by envelope analysis.
#[derive(Parser)]
#[command(name = "bearing-rotor", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    Simulate(commands::simulate::Args),
    Frequencies(commands::frequencies::Args),
    Diagnose(Box<commands::diagnose::Args>),
    Paper(commands::paper::Args),
}

impl Command {
    fn name(&self) -> &'static str {
        match self {
            Command::Simulate(_) => "simulate",
            Command::Frequencies(_) => "frequencies",
            Command::Diagnose(_) => "diagnose",
            Command::Paper(_) => "paper",
        }
    }
}

/// Why a command did not complete.
pub enum Failure {
    /// The options do not fit together (exit code 2).
    Usage(String),
    /// The command failed (exit code 1).
    Runtime(String),
}

impl From<String> for Failure {
    fn from(message: String) -> Failure {
        Failure::Runtime(message)
    }
}

/// A simulated scenario that could not be diagnosed fails the command; the
/// library's error says which parameter, signal or analysis step.
impl From<bearing_rotor_diagnosis::simulated::SimulatedError> for Failure {
    fn from(e: bearing_rotor_diagnosis::simulated::SimulatedError) -> Failure {
        Failure::Runtime(e.to_string())
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let name = cli.command.name();
    let result = match cli.command {
        Command::Simulate(args) => commands::simulate::run(args).map_err(Failure::from),
        Command::Frequencies(args) => commands::frequencies::run(args),
        Command::Diagnose(args) => commands::diagnose::run(*args),
        Command::Paper(args) => commands::paper::run(args).map_err(Failure::from),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Runtime(message)) => {
            eprintln!("bearing-rotor {name}: {message}");
            ExitCode::FAILURE
        }
        Err(Failure::Usage(message)) => {
            eprintln!(
                "error: {message}\n\nFor more information, try 'bearing-rotor {name} --help'."
            );
            ExitCode::from(2)
        }
    }
}
