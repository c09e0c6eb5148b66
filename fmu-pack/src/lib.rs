//! fmu-pack as a library: building the FMUs' shared libraries for the
//! glibc baseline, packing and checking the `.fmu` archives and the
//! run-up's SSP package. [`pack::pack_all`] runs them in order, for the
//! binary (`main.rs`) and for the tests that load the FMUs, which pack
//! what they load.

pub mod archive;
pub mod build_env;
pub mod elf;
pub mod error;
pub mod fmus;
pub mod glibc_baseline;
pub mod library;
pub mod pack;
pub mod repository_file;
pub mod ssp;
pub mod verify;
