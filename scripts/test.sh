#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: installs what the build
# and the tests need (Python venv support for fmu-pack's pinned zig, libclang
# for the fmi crate's bindgen, a Python venv with fmpy), packs the FMU, runs
# the Rust tests and the fmpy tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-build-env.sh
bash scripts/setup-test-env.sh
cargo run --release -p fmu-pack
cargo test --release --workspace
.venv/bin/python -m pytest -q tests/python
