//! What the command-line tests share: the workspace's scenario files.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use bearing_rotor_scenario::Scenario;

/// The repository root (this crate sits in `crates/`, two levels below it).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("the crate lives in the workspace's crates/ folder")
        .to_path_buf()
}

/// Loads `scenarios/NAME.json`.
pub fn scenario(name: &str) -> Scenario {
    Scenario::load(
        &workspace_root()
            .join("scenarios")
            .join(format!("{name}.json")),
    )
    .unwrap()
}
