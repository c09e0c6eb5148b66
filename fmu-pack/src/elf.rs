//! What an x86-64 ELF shared library needs from the system at load time,
//! read with the `object` crate: the libraries of its `DT_NEEDED` entries
//! and the symbol versions its undefined dynamic symbols are bound to
//! (`.gnu.version` and `.gnu.version_r`, the "verneed" table). What the
//! FMUs may need is [`crate::glibc_baseline`]'s business.

use object::elf::{self, FileHeader64};
use object::read::elf::{FileHeader, Sym};
use object::Endianness;

/// Why an ELF file could not be read as an x86-64 shared library.
#[derive(Debug, thiserror::Error)]
pub enum ElfError {
    #[error("not an ELF file")]
    NotElf,
    #[error("not a 64-bit ELF file: {0}")]
    Not64Bit(object::read::Error),
    #[error("not an x86-64 shared object (e_type {e_type}, e_machine {e_machine})")]
    NotX86SharedObject { e_type: u16, e_machine: u16 },
    #[error("malformed ELF file: {0}")]
    Malformed(object::read::Error),
    #[error("no dynamic section")]
    NoDynamicSection,
    #[error("no dynamic symbol table")]
    NoDynamicSymbols,
    /// An undefined symbol without its `.gnu.version` entry.
    #[error("{symbol} has no .gnu.version entry")]
    NoVersionEntry { symbol: String },
    /// An undefined symbol bound to a version the verneed table lacks.
    #[error("{symbol} has version index {index}, which is not needed")]
    UnneededVersion { symbol: String, index: u16 },
}

/// One version of `.gnu.version_r`: a version `name` of library `file`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NeededVersion {
    pub file: String,
    pub name: String,
    /// `VER_FLG_WEAK`: only weak references use it, so the loader merely
    /// warns when it is missing.
    pub weak: bool,
    /// The index `.gnu.version` uses for it (`vna_other`).
    pub index: u16,
}

/// One undefined symbol of `.dynsym`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Import {
    pub name: String,
    /// The version it is bound to, `None` for an unversioned symbol.
    pub version: Option<String>,
    /// `STB_WEAK`: the library loads even where the symbol is missing.
    pub weak: bool,
    /// Its `.gnu.version` index (0 or 1 when unversioned).
    pub index: u16,
}

/// What the dynamic loader must find for the library.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Requirements {
    /// `DT_NEEDED`, in the order of the dynamic section.
    pub needed: Vec<String>,
    pub versions: Vec<NeededVersion>,
    pub imports: Vec<Import>,
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn malformed(e: object::read::Error) -> ElfError {
    ElfError::Malformed(e)
}

/// Reads the requirements of the x86-64 ELF shared library `bytes`.
pub fn read(bytes: &[u8]) -> Result<Requirements, ElfError> {
    if !bytes.starts_with(&elf::ELFMAG) {
        return Err(ElfError::NotElf);
    }
    let header = FileHeader64::<Endianness>::parse(bytes).map_err(ElfError::Not64Bit)?;
    let endian = header.endian().map_err(malformed)?;
    let (kind, machine) = (header.e_type(endian), header.e_machine(endian));
    if kind != elf::ET_DYN || machine != elf::EM_X86_64 {
        return Err(ElfError::NotX86SharedObject {
            e_type: kind.0,
            e_machine: machine.0,
        });
    }
    let sections = header.sections(endian, bytes).map_err(malformed)?;
    let mut requirements = Requirements::default();

    let dynamic = sections.dynamic_table(endian, bytes).map_err(malformed)?;
    if dynamic.is_empty() {
        return Err(ElfError::NoDynamicSection);
    }
    for entry in dynamic.iter() {
        if entry.tag == elf::DT_NEEDED {
            let library = entry.string(dynamic.strings()).map_err(malformed)?;
            requirements.needed.push(text(library));
        }
    }

    // The section index that comes with the table is its string table's.
    if let Some((mut needs, strings)) = sections.gnu_verneed(endian, bytes).map_err(malformed)? {
        let strings = sections
            .strings(endian, bytes, strings)
            .map_err(malformed)?;
        while let Some((need, mut versions)) = needs.next().map_err(malformed)? {
            let file = text(need.file(endian, strings).map_err(malformed)?);
            while let Some(version) = versions.next().map_err(malformed)? {
                requirements.versions.push(NeededVersion {
                    file: file.clone(),
                    name: text(version.name(endian, strings).map_err(malformed)?),
                    weak: version.vna_flags.get(endian).0 & elf::VER_FLG_WEAK.0 != 0,
                    index: version.vna_other.get(endian).0,
                });
            }
        }
    }

    let symbols = sections
        .symbols(endian, bytes, elf::SHT_DYNSYM)
        .map_err(malformed)?;
    if symbols.is_empty() {
        return Err(ElfError::NoDynamicSymbols);
    }
    let versym = sections.gnu_versym(endian, bytes).map_err(malformed)?;
    // Entry 0 is the null symbol.
    for (k, symbol) in symbols.iter().enumerate().skip(1) {
        if symbol.st_shndx(endian) != elf::SHN_UNDEF {
            continue; // defined here
        }
        let name = text(symbol.name(endian, symbols.strings()).map_err(malformed)?);
        // 0 local, 1 global: unversioned; the hidden bit does not matter here.
        let index = match versym {
            Some((versions, _)) => {
                versions
                    .get(k)
                    .ok_or_else(|| ElfError::NoVersionEntry {
                        symbol: name.clone(),
                    })?
                    .0
                    .get(endian)
                    .index()
                    .0
            }
            None => 1,
        };
        let version = match index {
            0 | 1 => None,
            i => Some(
                requirements
                    .versions
                    .iter()
                    .find(|v| v.index == i)
                    .map(|v| v.name.clone())
                    .ok_or_else(|| ElfError::UnneededVersion {
                        symbol: name.clone(),
                        index: i,
                    })?,
            ),
        };
        requirements.imports.push(Import {
            name,
            version,
            weak: symbol.st_bind() == elf::STB_WEAK,
            index,
        });
    }
    Ok(requirements)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn what_is_no_shared_library_is_refused() {
        assert!(matches!(read(b"not an ELF"), Err(ElfError::NotElf)));
        assert_eq!(
            read(b"not an ELF").unwrap_err().to_string(),
            "not an ELF file"
        );
        let mut header = vec![0u8; 64];
        header[..7].copy_from_slice(b"\x7fELF\x02\x01\x01");
        header[16] = 2; // ET_EXEC
        header[18] = 62;
        assert!(matches!(
            read(&header),
            Err(ElfError::NotX86SharedObject {
                e_type: 2,
                e_machine: 62
            })
        ));
        header[16] = 3;
        assert!(
            read(&header[..40])
                .unwrap_err()
                .to_string()
                .starts_with("not a 64-bit ELF"),
            "{:?}",
            read(&header[..40])
        );
    }
}
