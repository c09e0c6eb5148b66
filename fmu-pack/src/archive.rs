//! Writes the `.fmu`: a deflate zip with the layout of FMI 2.0 section 2.3
//! (FMU distribution), or of FMI 3.0 section 2.5 for the 3.0 FMU (another
//! platform folder), holding the same library.

use std::fs::File;
use std::io::Write;
use std::path::Path;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::error::PackError;
use crate::fmus::FmuSpec;

/// Where the FMI 2.0 standard puts the 64-bit Linux binary (section 2.3).
pub fn binary_entry(spec: &FmuSpec) -> String {
    format!(
        "binaries/linux64/{}{}",
        spec.model_identifier,
        std::env::consts::DLL_SUFFIX
    )
}

/// Where the FMI 3.0 standard puts the x86-64 Linux binary (section 2.5.1.1,
/// platform tuple `x86_64-linux`).
pub fn binary_entry3(spec: &FmuSpec) -> String {
    format!(
        "binaries/x86_64-linux/{}{}",
        spec.model_identifier,
        std::env::consts::DLL_SUFFIX
    )
}

pub const MODEL_DESCRIPTION_ENTRY: &str = "modelDescription.xml";
pub const DOCUMENTATION_ENTRY: &str = "documentation/index.html";

/// Writes the archive next to `fmu` and renames it into place, so that a
/// failed run never leaves a half-written FMU behind.
pub fn write_fmu(spec: &FmuSpec, fmu: &Path, shared_library: &Path) -> Result<(), PackError> {
    write_archive(
        fmu,
        spec.model_description_xml,
        &binary_entry(spec),
        shared_library,
        spec.documentation_html,
    )
}

/// Writes the FMI 3.0 FMU of `spec` (which must have one) like
/// [`write_fmu`].
pub fn write_fmu3(spec: &FmuSpec, fmu: &Path, shared_library: &Path) -> Result<(), PackError> {
    let fmi3 = spec
        .fmi3
        .as_ref()
        .expect("an FMU with an FMI 3.0 description");
    write_archive(
        fmu,
        fmi3.model_description_xml,
        &binary_entry3(spec),
        shared_library,
        spec.documentation_html,
    )
}

fn write_archive(
    fmu: &Path,
    model_description_xml: &str,
    binary: &str,
    shared_library: &Path,
    documentation_html: &str,
) -> Result<(), PackError> {
    let library = std::fs::read(shared_library).map_err(PackError::io("read", shared_library))?;
    let dir = fmu.parent().expect("the FMU path has a directory");
    std::fs::create_dir_all(dir).map_err(PackError::io("create", dir))?;
    let partial = fmu.with_extension("fmu.partial");
    let file = File::create(&partial).map_err(PackError::io("create", &partial))?;
    let mut zip = ZipWriter::new(file);
    let text = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let executable = text.unix_permissions(0o755);
    let entries: [(String, &[u8], SimpleFileOptions); 3] = [
        (
            MODEL_DESCRIPTION_ENTRY.to_string(),
            model_description_xml.as_bytes(),
            text,
        ),
        (binary.to_string(), &library, executable),
        (
            DOCUMENTATION_ENTRY.to_string(),
            documentation_html.as_bytes(),
            text,
        ),
    ];
    for (name, bytes, options) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(PackError::zip_write(&name))?;
        zip.write_all(bytes).map_err(PackError::zip_write(&name))?;
    }
    zip.finish().map_err(|source| PackError::ZipFinish {
        archive: partial.clone(),
        source,
    })?;
    std::fs::rename(&partial, fmu).map_err(PackError::io("write", fmu))
}
