//! Reopens the written `.fmu` and checks what a master will rely on.

use std::fs::File;
use std::io::Read;
use std::path::Path;

use zip::{CompressionMethod, ZipArchive};

use crate::archive::{binary_entry, binary_entry3, DOCUMENTATION_ENTRY, MODEL_DESCRIPTION_ENTRY};
use crate::error::PackError;
use crate::fmus::FmuSpec;

fn read_entry(archive: &mut ZipArchive<File>, name: &str) -> Result<Vec<u8>, PackError> {
    let mut entry = archive
        .by_name(name)
        .map_err(|source| PackError::EntryMissing {
            entry: name.to_string(),
            source,
        })?;
    if entry.compression() != CompressionMethod::Deflated {
        return Err(PackError::EntryNotDeflated {
            entry: name.to_string(),
            method: format!("{:?}", entry.compression()),
        });
    }
    let mut bytes = Vec::new();
    entry
        .read_to_end(&mut bytes)
        .map_err(|source| PackError::EntryRead {
            entry: name.to_string(),
            source,
        })?;
    Ok(bytes)
}

/// Opens the written archive `fmu` and parses its model description.
fn open(fmu: &Path) -> Result<(ZipArchive<File>, String), PackError> {
    let file = File::open(fmu).map_err(PackError::io("reopen", fmu))?;
    let mut archive = ZipArchive::new(file).map_err(|source| PackError::NotAZip {
        archive: fmu.to_path_buf(),
        source,
    })?;
    let xml = read_entry(&mut archive, MODEL_DESCRIPTION_ENTRY)?;
    let xml = String::from_utf8(xml).map_err(|source| PackError::NotUtf8 {
        entry: MODEL_DESCRIPTION_ENTRY,
        source,
    })?;
    Ok((archive, xml))
}

/// What an FMU holds that its model crate did not generate.
fn contents(fmu: &Path, problem: impl Into<String>) -> PackError {
    PackError::FmuContents {
        fmu: fmu.to_path_buf(),
        problem: problem.into(),
    }
}

/// The model description parses, names this FMU and carries the GUID that
/// is compiled into the library, and the documentation is there.
pub fn check_fmu(spec: &FmuSpec, fmu: &Path) -> Result<(), PackError> {
    let (guid, model_identifier) = (spec.guid, spec.model_identifier);
    let (mut archive, xml) = open(fmu)?;
    let document = roxmltree::Document::parse(&xml).map_err(|source| PackError::Xml {
        entry: MODEL_DESCRIPTION_ENTRY,
        source,
    })?;
    let root = document.root_element();
    let attribute = |name: &str| root.attribute(name).unwrap_or("");
    if root.tag_name().name() != "fmiModelDescription" || attribute("fmiVersion") != "2.0" {
        return Err(contents(
            fmu,
            format!("{MODEL_DESCRIPTION_ENTRY} is not an FMI 2.0 model description"),
        ));
    }
    if attribute("guid") != guid {
        return Err(contents(
            fmu,
            format!(
                "{MODEL_DESCRIPTION_ENTRY} has guid {}, the library {guid}",
                attribute("guid")
            ),
        ));
    }
    let co_simulation = root
        .children()
        .find(|n| n.has_tag_name("CoSimulation"))
        .ok_or_else(|| contents(fmu, "no CoSimulation element"))?;
    if co_simulation.attribute("modelIdentifier") != Some(model_identifier) {
        return Err(contents(
            fmu,
            format!("CoSimulation modelIdentifier is not {model_identifier}"),
        ));
    }
    let variables = root
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .count();
    if variables != spec.variable_count {
        return Err(contents(
            fmu,
            format!(
                "{variables} ScalarVariables, the table has {}",
                spec.variable_count
            ),
        ));
    }
    let library = read_entry(&mut archive, &binary_entry(spec))?;
    if !library.windows(guid.len()).any(|w| w == guid.as_bytes()) {
        return Err(contents(
            fmu,
            format!("{} does not contain the GUID {guid}", binary_entry(spec)),
        ));
    }
    let html = read_entry(&mut archive, DOCUMENTATION_ENTRY)?;
    if !String::from_utf8_lossy(&html).contains(guid) {
        return Err(contents(
            fmu,
            format!("{DOCUMENTATION_ENTRY} does not describe this build"),
        ));
    }
    Ok(())
}

/// The FMI 3.0 FMU: its model description parses, is 3.0, names this FMU
/// in both interfaces and carries the instantiation token compiled into
/// the library; one variable element per table row, plus `time` and the
/// event-indicator array.
pub fn check_fmu3(spec: &FmuSpec, fmu: &Path) -> Result<(), PackError> {
    let fmi3 = spec
        .fmi3
        .as_ref()
        .ok_or_else(|| contents(fmu, "no FMI 3.0 description"))?;
    let token = fmi3.instantiation_token;
    let (mut archive, xml) = open(fmu)?;
    let document = roxmltree::Document::parse(&xml).map_err(|source| PackError::Xml {
        entry: MODEL_DESCRIPTION_ENTRY,
        source,
    })?;
    let root = document.root_element();
    let attribute = |name: &str| root.attribute(name).unwrap_or("");
    if root.tag_name().name() != "fmiModelDescription" || attribute("fmiVersion") != "3.0" {
        return Err(contents(
            fmu,
            format!(
                "{MODEL_DESCRIPTION_ENTRY} of {} is not an FMI 3.0 model description",
                fmu.display()
            ),
        ));
    }
    if attribute("instantiationToken") != token {
        return Err(contents(
            fmu,
            format!(
                "{MODEL_DESCRIPTION_ENTRY} has instantiationToken {}, the library {token}",
                attribute("instantiationToken")
            ),
        ));
    }
    for interface in ["CoSimulation", "ModelExchange"] {
        if let Some(element) = root.children().find(|n| n.has_tag_name(interface)) {
            if element.attribute("modelIdentifier") != Some(spec.model_identifier) {
                return Err(contents(
                    fmu,
                    format!(
                        "{interface} modelIdentifier is not {}",
                        spec.model_identifier
                    ),
                ));
            }
        }
    }
    let variables = root
        .children()
        .find(|n| n.has_tag_name("ModelVariables"))
        .ok_or_else(|| contents(fmu, "no ModelVariables element"))?
        .children()
        .filter(|n| n.is_element())
        .count();
    let has_indicators = xml.contains("<EventIndicator ");
    let expected = spec.variable_count + 1 + usize::from(has_indicators);
    if variables != expected {
        return Err(contents(
            fmu,
            format!(
            "{variables} variables in the 3.0 description, expected {expected} (the table, time{})",
            if has_indicators {
                ", eventIndicators"
            } else {
                ""
            }
        ),
        ));
    }
    let library = read_entry(&mut archive, &binary_entry3(spec))?;
    if !library.windows(token.len()).any(|w| w == token.as_bytes()) {
        return Err(contents(
            fmu,
            format!(
                "{} does not contain the instantiation token {token}",
                binary_entry3(spec)
            ),
        ));
    }
    read_entry(&mut archive, DOCUMENTATION_ENTRY)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::archive::write_fmu;
    use crate::fmus::{BEARING_ROTOR, DRIVETRAIN};

    const GUID: &str = BEARING_ROTOR.guid;

    /// A scratch directory in the system temp directory, removed at the end.
    struct Scratch(std::path::PathBuf);

    impl Scratch {
        fn new(name: &str) -> Scratch {
            let dir =
                std::env::temp_dir().join(format!("fmu-pack-test-{name}-{}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            Scratch(dir)
        }
    }

    impl Drop for Scratch {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    #[test]
    fn an_archive_with_the_guid_in_its_library_passes() {
        let scratch = Scratch::new("good");
        let library = scratch.0.join("lib.so");
        std::fs::write(&library, format!("\x7fELF...{GUID}...")).unwrap();
        let fmu = scratch.0.join("Good.fmu");
        write_fmu(&BEARING_ROTOR, &fmu, &library).unwrap();
        check_fmu(&BEARING_ROTOR, &fmu).unwrap();
    }

    #[test]
    fn a_library_of_another_build_is_caught() {
        let scratch = Scratch::new("stale");
        let library = scratch.0.join("lib.so");
        std::fs::write(
            &library,
            "\x7fELF...{00000000-0000-0000-0000-000000000000}...",
        )
        .unwrap();
        let fmu = scratch.0.join("Stale.fmu");
        write_fmu(&BEARING_ROTOR, &fmu, &library).unwrap();
        let e = check_fmu(&BEARING_ROTOR, &fmu).unwrap_err();
        assert!(
            matches!(&e, PackError::FmuContents { fmu: path, .. } if *path == fmu),
            "{e:?}"
        );
        assert!(e.to_string().contains("does not contain the GUID"), "{e}");
    }

    #[test]
    fn an_fmu_checked_as_another_is_caught() {
        let scratch = Scratch::new("other");
        let library = scratch.0.join("lib.so");
        std::fs::write(&library, format!("\x7fELF...{GUID}...")).unwrap();
        let fmu = scratch.0.join("BearingRotor.fmu");
        write_fmu(&BEARING_ROTOR, &fmu, &library).unwrap();
        let e = check_fmu(&DRIVETRAIN, &fmu).unwrap_err().to_string();
        assert!(e.contains("has guid"), "{e}");
    }

    #[test]
    fn a_file_that_is_no_zip_is_caught() {
        let scratch = Scratch::new("nozip");
        let fmu = scratch.0.join("Broken.fmu");
        std::fs::write(&fmu, "not a zip").unwrap();
        let e = check_fmu(&BEARING_ROTOR, &fmu).unwrap_err();
        assert!(matches!(e, PackError::NotAZip { .. }), "{e:?}");
        assert!(e.to_string().contains("is not a zip"), "{e}");
    }
}
