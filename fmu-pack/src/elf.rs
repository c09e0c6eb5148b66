//! What a 64-bit little-endian ELF shared library needs from the system at
//! load time, read from its section headers: the libraries of its
//! `DT_NEEDED` entries and the symbol versions its undefined dynamic symbols
//! are bound to (`.gnu.version` and `.gnu.version_r`, the "verneed" table).
//! And the check of both against the glibc baseline the FMUs promise.
//!
//! Also compiled into `tests/shared_library_baseline.rs` (by `#[path]`),
//! which runs the check over the libraries inside the packed archives.

#![allow(dead_code)]

/// The oldest glibc the FMUs' libraries load with: every versioned symbol
/// they import must be at most `GLIBC_2.17` (CentOS 7, RHEL 7, Ubuntu 14.04,
/// Debian 8 and everything newer).
pub const GLIBC_BASELINE: [u32; 2] = [2, 17];

/// The only libraries a library may need: glibc's C library, math
/// library, threads, `dlopen` and the dynamic loader itself (up to 2.33
/// glibc kept threads and `dlopen` in libraries of their own).
pub const ALLOWED_LIBRARIES: [&str; 5] = [
    "libc.so.6",
    "libm.so.6",
    "libpthread.so.0",
    "libdl.so.2",
    "ld-linux-x86-64.so.2",
];

/// One version of `.gnu.version_r`: a version `name` of library `file`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NeededVersion {
    pub file: String,
    pub name: String,
    /// `VER_FLG_WEAK`: only weak references use it, so the loader merely
    /// warns when it is missing.
    pub weak: bool,
    /// The index `.gnu.version` uses for it (`vna_other`).
    index: u16,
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
    index: u16,
}

/// What the dynamic loader must find for the library.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Requirements {
    /// `DT_NEEDED`, in the order of the dynamic section.
    pub needed: Vec<String>,
    pub versions: Vec<NeededVersion>,
    pub imports: Vec<Import>,
}

const SHT_DYNAMIC: u32 = 6;
const SHT_DYNSYM: u32 = 11;
const SHT_GNU_VERNEED: u32 = 0x6fff_fffe;
const SHT_GNU_VERSYM: u32 = 0x6fff_ffff;
const DT_NULL: u64 = 0;
const DT_NEEDED: u64 = 1;
const STB_WEAK: u8 = 2;
const VER_FLG_WEAK: u16 = 2;
const ET_DYN: u16 = 3;
const EM_X86_64: u16 = 62;

/// Bounds-checked little-endian reads.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn slice(&self, offset: u64, len: u64) -> Result<&[u8], String> {
        let start = usize::try_from(offset).map_err(|_| "offset out of range")?;
        let len = usize::try_from(len).map_err(|_| "length out of range")?;
        start
            .checked_add(len)
            .and_then(|end| self.0.get(start..end))
            .ok_or_else(|| format!("truncated: {len} bytes at {offset} past the end"))
    }
    fn u8(&self, offset: u64) -> Result<u8, String> {
        Ok(self.slice(offset, 1)?[0])
    }
    fn u16(&self, offset: u64) -> Result<u16, String> {
        Ok(u16::from_le_bytes(
            self.slice(offset, 2)?.try_into().unwrap(),
        ))
    }
    fn u32(&self, offset: u64) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.slice(offset, 4)?.try_into().unwrap(),
        ))
    }
    fn u64(&self, offset: u64) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.slice(offset, 8)?.try_into().unwrap(),
        ))
    }
    /// The NUL-terminated string at `offset` of the string table `table`.
    fn string(&self, table: &Section, offset: u64) -> Result<String, String> {
        let bytes = self.slice(table.offset, table.size)?;
        let rest = usize::try_from(offset)
            .ok()
            .and_then(|o| bytes.get(o..))
            .ok_or_else(|| format!("string {offset} outside its table"))?;
        let end = rest
            .iter()
            .position(|&b| b == 0)
            .ok_or("unterminated string")?;
        Ok(String::from_utf8_lossy(&rest[..end]).into_owned())
    }
}

#[derive(Debug, Clone, Copy)]
struct Section {
    kind: u32,
    offset: u64,
    size: u64,
    link: u32,
    info: u32,
    entry_size: u64,
}

/// Reads the requirements of the x86-64 ELF shared library `bytes`.
pub fn read(bytes: &[u8]) -> Result<Requirements, String> {
    let file = Bytes(bytes);
    if file.slice(0, 4)? != b"\x7fELF" {
        return Err("not an ELF file".into());
    }
    if file.u8(4)? != 2 || file.u8(5)? != 1 {
        return Err("not a 64-bit little-endian ELF file".into());
    }
    let (kind, machine) = (file.u16(16)?, file.u16(18)?);
    if kind != ET_DYN || machine != EM_X86_64 {
        return Err(format!(
            "not an x86-64 shared object (e_type {kind}, e_machine {machine})"
        ));
    }
    let section_offset = file.u64(0x28)?;
    let section_size = u64::from(file.u16(0x3a)?);
    let section_count = u64::from(file.u16(0x3c)?);
    if section_size < 64 {
        return Err(format!("section headers of {section_size} bytes"));
    }
    let sections = (0..section_count)
        .map(|i| {
            let at = section_offset + i * section_size;
            Ok(Section {
                kind: file.u32(at + 4)?,
                offset: file.u64(at + 24)?,
                size: file.u64(at + 32)?,
                link: file.u32(at + 40)?,
                info: file.u32(at + 44)?,
                entry_size: file.u64(at + 56)?,
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    let find = |kind: u32| sections.iter().find(|s| s.kind == kind);
    let linked = |s: &Section| {
        sections
            .get(s.link as usize)
            .copied()
            .ok_or_else(|| format!("section link {} out of range", s.link))
    };
    let mut requirements = Requirements::default();

    let dynamic = find(SHT_DYNAMIC).ok_or("no dynamic section")?;
    let strings = linked(dynamic)?;
    for k in 0..dynamic.size / 16 {
        let at = dynamic.offset + 16 * k;
        match file.u64(at)? {
            DT_NULL => break,
            DT_NEEDED => requirements
                .needed
                .push(file.string(&strings, file.u64(at + 8)?)?),
            _ => {}
        }
    }

    if let Some(verneed) = find(SHT_GNU_VERNEED) {
        let strings = linked(verneed)?;
        let mut at = verneed.offset;
        for _ in 0..verneed.info {
            let count = file.u16(at + 2)?;
            let library = file.string(&strings, u64::from(file.u32(at + 4)?))?;
            let mut aux = at + u64::from(file.u32(at + 8)?);
            for _ in 0..count {
                requirements.versions.push(NeededVersion {
                    file: library.clone(),
                    weak: file.u16(aux + 4)? & VER_FLG_WEAK != 0,
                    index: file.u16(aux + 6)?,
                    name: file.string(&strings, u64::from(file.u32(aux + 8)?))?,
                });
                aux += u64::from(file.u32(aux + 12)?);
            }
            let next = file.u32(at + 12)?;
            if next == 0 {
                break;
            }
            at += u64::from(next);
        }
    }

    let symbols = find(SHT_DYNSYM).ok_or("no dynamic symbol table")?;
    if symbols.entry_size != 24 {
        return Err(format!("dynamic symbols of {} bytes", symbols.entry_size));
    }
    let strings = linked(symbols)?;
    let versym = find(SHT_GNU_VERSYM);
    // Entry 0 is the null symbol.
    for k in 1..symbols.size / 24 {
        let at = symbols.offset + 24 * k;
        if file.u16(at + 6)? != 0 {
            continue; // defined here (st_shndx is not SHN_UNDEF)
        }
        let name = file.string(&strings, u64::from(file.u32(at)?))?;
        // 0 local, 1 global: unversioned; the high bit marks a hidden version.
        let index = match versym {
            Some(v) => file.u16(v.offset + 2 * k)? & 0x7fff,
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
                    .ok_or_else(|| format!("{name} has version index {i}, which is not needed"))?,
            ),
        };
        requirements.imports.push(Import {
            name,
            version,
            weak: file.u8(at + 4)? >> 4 == STB_WEAK,
            index,
        });
    }
    Ok(requirements)
}

/// `GLIBC_2.2.5` -> `[2, 2, 5]`; `None` for other names (`GLIBC_PRIVATE`).
fn glibc_version(name: &str) -> Option<Vec<u32>> {
    name.strip_prefix("GLIBC_")?
        .split('.')
        .map(|n| n.parse().ok())
        .collect()
}

/// The highest `GLIBC_x.y` version the library needs, as written.
pub fn highest_glibc(requirements: &Requirements) -> Option<&str> {
    requirements
        .versions
        .iter()
        .filter_map(|v| Some((glibc_version(&v.name)?, v.name.as_str())))
        .max()
        .map(|(_, name)| name)
}

/// Every way the library fails the baseline, one line each: a needed
/// library outside glibc, a symbol version above `GLIBC_2.17` (with the
/// symbols bound to it) or of no glibc release, a strong import without a
/// version (the linker found it in none of glibc 2.17's libraries).
pub fn baseline_violations(requirements: &Requirements) -> Vec<String> {
    let baseline = format!("GLIBC_{}.{}", GLIBC_BASELINE[0], GLIBC_BASELINE[1]);
    let mut problems = Vec::new();
    for library in &requirements.needed {
        if !ALLOWED_LIBRARIES.contains(&library.as_str()) {
            problems.push(format!(
                "needs {library}, which is not part of glibc (allowed: {})",
                ALLOWED_LIBRARIES.join(", ")
            ));
        }
    }
    for version in &requirements.versions {
        let too_new = match glibc_version(&version.name) {
            Some(v) => v.as_slice() > GLIBC_BASELINE.as_slice(),
            None => true,
        };
        if too_new {
            let symbols: Vec<&str> = requirements
                .imports
                .iter()
                .filter(|i| i.index == version.index)
                .map(|i| i.name.as_str())
                .collect();
            problems.push(format!(
                "needs {} of {} (above the baseline {baseline}){} for {}",
                version.name,
                version.file,
                if version.weak { ", weakly," } else { "" },
                symbols.join(", ")
            ));
        }
    }
    for import in &requirements.imports {
        if import.version.is_none() && !import.weak {
            problems.push(format!(
                "imports {} without a symbol version (no glibc {}.{} library defines it)",
                import.name, GLIBC_BASELINE[0], GLIBC_BASELINE[1]
            ));
        }
    }
    problems
}

/// [`baseline_violations`] of the library `bytes` as one error naming
/// `what`.
pub fn check_baseline(what: &str, bytes: &[u8]) -> Result<Requirements, String> {
    check(what, bytes, |_| false)
}

/// [`check_baseline`] for a Python extension module: the interpreter that
/// loads it defines Python's C API (`Py…`, `_Py…`), unversioned and
/// without a library to name, so those imports are expected; everything
/// else is held to the baseline. (Used by `tests/shared_library_baseline.rs`,
/// which includes this module, for the Python wheel.)
#[allow(dead_code)]
pub fn check_extension_module_baseline(what: &str, bytes: &[u8]) -> Result<Requirements, String> {
    check(what, bytes, |name| {
        name.starts_with("Py") || name.starts_with("_Py")
    })
}

fn check(
    what: &str,
    bytes: &[u8],
    from_the_host: impl Fn(&str) -> bool,
) -> Result<Requirements, String> {
    let mut requirements = read(bytes).map_err(|e| format!("{what}: {e}"))?;
    requirements
        .imports
        .retain(|i| !(i.version.is_none() && from_the_host(&i.name)));
    let problems = baseline_violations(&requirements);
    if problems.is_empty() {
        Ok(requirements)
    } else {
        Err(format!(
            "{what} would not load on every glibc >= {}.{}:\n  {}",
            GLIBC_BASELINE[0],
            GLIBC_BASELINE[1],
            problems.join("\n  ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn version(file: &str, name: &str, index: u16) -> NeededVersion {
        NeededVersion {
            file: file.into(),
            name: name.into(),
            weak: false,
            index,
        }
    }

    fn import(name: &str, version: Option<(&str, u16)>, weak: bool) -> Import {
        Import {
            name: name.into(),
            version: version.map(|(name, _)| name.into()),
            weak,
            index: version.map_or(1, |(_, index)| index),
        }
    }

    /// What the libraries built against glibc 2.35+ needed.
    fn too_new() -> Requirements {
        Requirements {
            needed: vec!["libm.so.6".into(), "libc.so.6".into()],
            versions: vec![
                version("libm.so.6", "GLIBC_2.2.5", 2),
                version("libm.so.6", "GLIBC_2.35", 3),
                version("libc.so.6", "GLIBC_2.17", 4),
                version("libc.so.6", "GLIBC_2.35", 5),
            ],
            imports: vec![
                import("sin", Some(("GLIBC_2.2.5", 2)), false),
                import("hypot", Some(("GLIBC_2.35", 3)), false),
                import("clock_gettime", Some(("GLIBC_2.17", 4)), false),
                import("_dl_find_object", Some(("GLIBC_2.35", 5)), false),
                import("gettid", None, true),
            ],
        }
    }

    #[test]
    fn a_version_above_the_baseline_is_named_with_its_symbols() {
        let problems = baseline_violations(&too_new());
        assert_eq!(
            problems,
            [
                "needs GLIBC_2.35 of libm.so.6 (above the baseline GLIBC_2.17) for hypot",
                "needs GLIBC_2.35 of libc.so.6 (above the baseline GLIBC_2.17) for _dl_find_object"
            ]
        );
        assert_eq!(highest_glibc(&too_new()), Some("GLIBC_2.35"));
    }

    #[test]
    fn the_baseline_itself_and_weak_unversioned_imports_pass() {
        let mut requirements = too_new();
        requirements.versions.retain(|v| v.name != "GLIBC_2.35");
        requirements
            .imports
            .retain(|i| i.version.as_deref() != Some("GLIBC_2.35"));
        assert_eq!(baseline_violations(&requirements), Vec::<String>::new());
        assert_eq!(highest_glibc(&requirements), Some("GLIBC_2.17"));
    }

    #[test]
    fn a_library_outside_glibc_and_an_unversioned_strong_import_fail() {
        let mut requirements = too_new();
        requirements.versions.retain(|v| v.name != "GLIBC_2.35");
        requirements
            .imports
            .retain(|i| i.version.as_deref() != Some("GLIBC_2.35"));
        requirements.needed.push("libgcc_s.so.1".into());
        requirements
            .versions
            .push(version("libc.so.6", "GLIBC_PRIVATE", 6));
        requirements
            .imports
            .push(import("_dl_find_object", None, false));
        let problems = baseline_violations(&requirements);
        assert_eq!(problems.len(), 3, "{problems:?}");
        assert!(
            problems[0].starts_with("needs libgcc_s.so.1,"),
            "{problems:?}"
        );
        assert!(
            problems[1].starts_with("needs GLIBC_PRIVATE"),
            "{problems:?}"
        );
        assert!(
            problems[2].contains("_dl_find_object without"),
            "{problems:?}"
        );
    }

    #[test]
    fn versions_compare_as_numbers() {
        assert!(glibc_version("GLIBC_2.2.5").unwrap() < glibc_version("GLIBC_2.17").unwrap());
        assert!(glibc_version("GLIBC_2.17").unwrap() < glibc_version("GLIBC_2.17.1").unwrap());
        assert!(glibc_version("GLIBC_2.3.4").unwrap() < glibc_version("GLIBC_2.14").unwrap());
        assert_eq!(glibc_version("GLIBC_PRIVATE"), None);
    }

    #[test]
    fn what_is_no_shared_library_is_refused() {
        assert_eq!(read(b"not an ELF").unwrap_err(), "not an ELF file");
        let mut header = vec![0u8; 64];
        header[..6].copy_from_slice(b"\x7fELF\x02\x01");
        header[16] = 2; // ET_EXEC
        header[18] = 62;
        assert!(read(&header).unwrap_err().contains("e_type 2"));
        header[16] = 3;
        assert!(read(&header[..40]).unwrap_err().starts_with("truncated"));
    }
}
