//! `bearing-rotor`: the command line of the bearing-rotor model.
//!
//! One module per command under [`commands`]; each returns `Err(message)`
//! for a runtime failure, printed as one line naming what to fix (exit
//! code 1). Usage errors are clap's (exit code 2, the offending argument
//! named).

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod commands;
mod plot;
mod progress;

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
    Diagnose(commands::diagnose::Args),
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

fn main() -> ExitCode {
    let cli = Cli::parse();
    let name = cli.command.name();
    let result = match cli.command {
        Command::Simulate(args) => commands::simulate::run(args),
        Command::Frequencies(args) => commands::frequencies::run(args),
        Command::Diagnose(args) => commands::diagnose::run(args),
        Command::Paper(args) => commands::paper::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("bearing-rotor {name}: {message}");
            ExitCode::FAILURE
        }
    }
}
