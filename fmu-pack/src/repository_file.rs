//! Files that packing keeps in the repository (the run-up's SSD, the
//! variable references): written only when their text changes, so that a
//! build leaves the work tree and the files' modification times alone.

use std::path::Path;

use crate::error::PackError;

/// Whether [`write_if_changed`] wrote the file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Written {
    Changed,
    Unchanged,
}

/// Writes `text` to `path` unless the file already holds exactly that
/// text; creates the parent folder if needed.
pub fn write_if_changed(path: &Path, text: &str) -> Result<Written, PackError> {
    if std::fs::read(path).is_ok_and(|old| old == text.as_bytes()) {
        return Ok(Written::Unchanged);
    }
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(PackError::io("create", dir))?;
    }
    std::fs::write(path, text).map_err(PackError::io("write", path))?;
    Ok(Written::Changed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_text_is_not_written_again() {
        let dir = std::env::temp_dir().join(format!("fmu-pack-write-{}", std::process::id()));
        let path = dir.join("sub").join("file.txt");
        assert_eq!(write_if_changed(&path, "one").unwrap(), Written::Changed);
        let modified = std::fs::metadata(&path).unwrap().modified().unwrap();
        std::thread::sleep(std::time::Duration::from_millis(20));
        assert_eq!(write_if_changed(&path, "one").unwrap(), Written::Unchanged);
        assert_eq!(
            std::fs::metadata(&path).unwrap().modified().unwrap(),
            modified
        );
        assert_eq!(write_if_changed(&path, "two").unwrap(), Written::Changed);
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "two");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
