//! `bearing-rotor paper` agrees with the paper in every case and writes the
//! report and its figures.

use std::process::Command;

#[test]
fn paper_writes_report_and_figures() {
    let out = std::env::temp_dir().join(format!("bearing-rotor-paper-{}", std::process::id()));
    let output = Command::new(env!("CARGO_BIN_EXE_bearing-rotor"))
        .args(["paper", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(!report.contains("**no**"), "{report}");
    for figure in [
        "fig3a_weight_outer",
        "fig3b_weight_inner",
        "fig4a_unbalance_outer",
        "fig4b_unbalance_inner",
        "fig4a_spindle_outer",
        "fig4b_spindle_inner",
        "healthy",
    ] {
        assert!(report.contains(&format!("({figure}.png)")), "{figure}");
        let png = std::fs::read(out.join(format!("{figure}.png"))).unwrap();
        assert_eq!(&png[1..4], b"PNG", "{figure}");
        let svg = std::fs::read_to_string(out.join(format!("{figure}.svg"))).unwrap();
        assert!(svg.starts_with("<svg"), "{figure}");
    }
    let _ = std::fs::remove_dir_all(&out);
}
