//! fmu-pack as a library: building the FMUs' shared libraries for the
//! glibc baseline, packing and checking the `.fmu` archives and the
//! run-up's SSP package. The binary (`main.rs`) runs them in order; the
//! tests use the same modules.

pub mod archive;
pub mod build_env;
pub mod elf;
pub mod fmus;
pub mod glibc_baseline;
pub mod library;
pub mod repository_file;
pub mod ssp;
pub mod verify;
