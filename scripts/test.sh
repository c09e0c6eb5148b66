#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: installs what the tests
# need (libclang for the fmi crate's bindgen, a Python venv with fmpy and
# maturin), packs the FMU, runs the Rust tests and the fmpy tests, then
# builds the Python package's wheel, installs it into the venv and runs its
# tests (python/tests run on the installed wheel).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-test-env.sh
cargo run --release -p fmu-pack
cargo test --workspace
.venv/bin/python -m pytest -q tests/python
# maturin shares target/ and the release profile with fmu-pack: the
# dependencies are compiled once. Old wheels are removed so that the glob
# names exactly one; -i builds for the test venv's interpreter.
rm -f target/wheels/bearing_rotor-*.whl
.venv/bin/maturin build --release --quiet -i .venv/bin/python -m python/Cargo.toml -o target/wheels
.venv/bin/python -m pip install -q --disable-pip-version-check --force-reinstall --no-deps target/wheels/bearing_rotor-*.whl
.venv/bin/python -m pytest -q python/tests
