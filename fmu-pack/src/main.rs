//! `cargo run --release -p fmu-pack [-- --write-docs]`: builds the release
//! cdylibs for glibc 2.17 (with the pinned cargo-zigbuild and zig, which it
//! installs into `target/build-env` when missing; see `library`), checks
//! what each needs from the system (`glibc_baseline`), packs
//! `target/fmu/BearingRotor.fmu` and `target/fmu/Drivetrain.fmu` (FMI 2.0)
//! and `target/fmu/fmi3/BearingRotor.fmu`, `target/fmu/fmi3/Drivetrain.fmu`
//! (FMI 3.0, the same libraries), reopens and checks them, writes the run-up
//! example's `examples/runup/SystemStructure.ssd` and packs it with both
//! FMUs into `target/fmu/RunUp.ssp`, and prints the paths. With `--write-docs` it also refreshes `docs/reference/VARIABLES.md` and
//! `crates/drivetrain/VARIABLES.md` from the variable tables.
//!
//! Everything an archive holds besides the library comes from the model
//! crate's `generated` module, i.e. from its build script (`fmu-build`).

use std::process::ExitCode;

use fmu_pack::pack;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let write_docs = match args.as_slice() {
        [] => false,
        [flag] if flag == "--write-docs" => true,
        _ => {
            eprintln!("usage: cargo run --release -p fmu-pack [-- --write-docs]");
            return ExitCode::from(2);
        }
    };
    match pack::pack_all(write_docs) {
        Ok(paths) => {
            for path in paths {
                println!("{}", path.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-pack: {e}");
            ExitCode::FAILURE
        }
    }
}
