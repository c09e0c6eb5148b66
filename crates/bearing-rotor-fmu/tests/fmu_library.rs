//! The FMU's shared library, as packed: it needs nothing beyond glibc and
//! exports exactly the functions of FMI 2.0 and FMI 3.0 (it serves both
//! FMUs).

mod fmu_support;

use std::process::Command;

fn tool_output(tool: &str, args: &[&str]) -> String {
    let output = Command::new(tool)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {tool}: {e}"));
    assert!(
        output.status.success(),
        "{tool} {args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).unwrap()
}

/// The libraries of glibc (the C library, its math library and the
/// dynamic loader) and the kernel's vDSO.
fn is_glibc(library: &str) -> bool {
    library.starts_with("linux-vdso.so")
        || library.starts_with("libc.so.")
        || library.starts_with("libm.so.")
        || library.starts_with("libdl.so.")
        || library.starts_with("libpthread.so.")
        || library.starts_with("librt.so.")
        || library.contains("ld-linux")
}

#[test]
fn depends_on_glibc_only() {
    let import = fmu_support::import();
    let library = fmu_support::shared_library(&import);
    let ldd = tool_output("ldd", &[library.to_str().unwrap()]);
    let needed: Vec<&str> = ldd
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(needed.iter().any(|l| l.starts_with("libc.so.")), "{ldd}");
    for library in &needed {
        assert!(is_glibc(library), "the FMU needs {library}:\n{ldd}");
    }
}

#[test]
fn exports_exactly_the_fmi_functions() {
    let import = fmu_support::import();
    let library = fmu_support::shared_library(&import);
    let nm = tool_output("nm", &["-D", "--defined-only", library.to_str().unwrap()]);
    let mut exported: Vec<&str> = nm
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .collect();
    exported.sort_unstable();
    let mut expected = fmu_support::FMI2_CO_SIMULATION_FUNCTIONS.to_vec();
    expected.extend(fmu_support::FMI2_MODEL_EXCHANGE_FUNCTIONS);
    expected.extend(fmu_support::FMI3_FUNCTIONS);
    expected.sort_unstable();
    assert_eq!(exported, expected);
}
