//! Writing a diagnosis figure to `FILE.svg` or `FILE.png`.

use std::path::Path;

use bearing_rotor_diagnosis::Analysis;

use super::{diagnosis_figure, png::svg_to_png};

/// Refuses a plot file name that is neither `.svg` nor `.png`.
pub fn check_extension(path: &Path) -> Result<(), String> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") | Some("png") => Ok(()),
        _ => Err(format!(
            "--plot {}: the file name must end in .svg or .png",
            path.display()
        )),
    }
}

/// Draws `analysis` (of a signal in `unit`) and writes it as SVG or PNG by
/// the extension of `path`.
pub fn write(path: &Path, analysis: &Analysis, title: &str, unit: &str) -> Result<(), String> {
    check_extension(path)?;
    let svg = diagnosis_figure(analysis, title, unit);
    let bytes = if path.extension().and_then(|e| e.to_str()) == Some("png") {
        svg_to_png(&svg, 1.5)?
    } else {
        svg.into_bytes()
    };
    std::fs::write(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
}
