//! Why packing failed: each case carries the file, archive entry, tool,
//! symbol or variable concerned. `main` prints the `Display` text.

use std::path::PathBuf;
use std::process::ExitStatus;

use fmu_model_types::variables::ValueError;

use crate::elf::ElfError;

/// What a packing run can fail on.
#[derive(Debug, thiserror::Error)]
pub enum PackError {
    /// A file or folder that could not be read, created, written or
    /// removed; `action` is the verb (`read`, `create`, `reopen`, ...).
    #[error("cannot {action} {}: {source}", path.display())]
    Io {
        action: &'static str,
        path: PathBuf,
        source: std::io::Error,
    },
    /// A tool that could not be started.
    #[error("cannot run {}: {source}", program.display())]
    Spawn {
        program: PathBuf,
        source: std::io::Error,
    },
    /// A step of setting up the pinned linker toolchain that could not be
    /// started; `hint` is the command that installs what it needs.
    #[error("{what}: cannot run {command}: {source} (try `{hint}`)")]
    SetupSpawn {
        what: String,
        command: String,
        hint: &'static str,
        source: std::io::Error,
    },
    /// A step of setting up the toolchain that exited with an error.
    #[error("{what} failed ({status}); `{hint}` installs what it needs")]
    SetupFailed {
        what: String,
        status: ExitStatus,
        hint: &'static str,
    },
    /// The cargo-zigbuild run of the libraries failed.
    #[error("cargo-zigbuild {arguments} failed ({status})")]
    BuildFailed {
        arguments: String,
        status: ExitStatus,
    },
    /// The build succeeded without writing a library it should have.
    #[error("the build did not produce {}", library.display())]
    MissingLibrary { library: PathBuf },
    /// A library whose ELF file could not be read.
    #[error("{file}: {source}")]
    Elf { file: String, source: ElfError },
    /// A library that needs more than the glibc baseline offers: one
    /// problem per line.
    #[error("{file} would not load on every glibc >= {}.{}:\n  {}", baseline[0], baseline[1], problems.join("\n  "))]
    Baseline {
        file: String,
        baseline: [u32; 2],
        problems: Vec<String>,
    },
    /// Writing an entry of an archive failed.
    #[error("zip {entry}: {source}")]
    ZipWrite {
        entry: String,
        source: zip::result::ZipError,
    },
    /// Finishing an archive failed.
    #[error("zip: {source}")]
    ZipFinish {
        archive: PathBuf,
        source: zip::result::ZipError,
    },
    /// A written archive that does not open as a zip.
    #[error("{} is not a zip: {source}", archive.display())]
    NotAZip {
        archive: PathBuf,
        source: zip::result::ZipError,
    },
    /// An entry of a written archive that is missing or unreadable.
    #[error("entry {entry}: {source}")]
    EntryMissing {
        entry: String,
        source: zip::result::ZipError,
    },
    /// An entry of a written archive that could not be read to its end.
    #[error("entry {entry}: {source}")]
    EntryRead {
        entry: String,
        source: std::io::Error,
    },
    /// An entry stored without compression.
    #[error("entry {entry} is stored with {method}, not deflate")]
    EntryNotDeflated { entry: String, method: String },
    /// An entry that is not UTF-8 text.
    #[error("{entry} is not UTF-8: {source}")]
    NotUtf8 {
        entry: &'static str,
        source: std::string::FromUtf8Error,
    },
    /// A model description that is not well-formed XML.
    #[error("{entry}: {source}")]
    Xml {
        entry: &'static str,
        source: roxmltree::Error,
    },
    /// A written FMU that does not hold what its model crate generated:
    /// `problem` says what differs (a GUID, a model identifier, a count).
    #[error("{problem}")]
    FmuContents { fmu: PathBuf, problem: String },
    /// A variable the run-up's SSD names that the component's FMU lacks.
    #[error("{component}: no variable {name} in {fmu}")]
    NoVariable {
        component: &'static str,
        name: String,
        fmu: String,
    },
    /// A parameter binding of the SSD on a variable that is no parameter.
    #[error("{component}.{name} is not a parameter")]
    NotAParameter {
        component: &'static str,
        name: &'static str,
    },
    /// A parameter binding of the SSD outside the variable's bounds.
    #[error("{component}.{source}")]
    ParameterValue {
        component: &'static str,
        source: ValueError,
    },
    /// A connection of the SSD that does not go from an output to an input.
    #[error("connection {from} -> {to} must go from an output to an input")]
    ConnectionDirection { from: String, to: String },
    /// A connection of the SSD between variables of different units.
    #[error("{from} is in {from_unit}, {to} in {to_unit}")]
    ConnectionUnits {
        from: String,
        from_unit: &'static str,
        to: String,
        to_unit: &'static str,
    },
}

impl PackError {
    /// The error of writing archive entry `entry` (its header or its
    /// bytes).
    pub fn zip_write<E: Into<zip::result::ZipError>>(
        entry: impl Into<String>,
    ) -> impl FnOnce(E) -> PackError {
        let entry = entry.into();
        move |e| PackError::ZipWrite {
            entry,
            source: e.into(),
        }
    }

    /// The error of a file operation `action` on `path`.
    pub fn io(
        action: &'static str,
        path: impl Into<PathBuf>,
    ) -> impl FnOnce(std::io::Error) -> PackError {
        let path = path.into();
        move |source| PackError::Io {
            action,
            path,
            source,
        }
    }
}
