#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: installs what the build
# and the tests need (Python venv support for fmu-pack's pinned zig, libclang
# for the fmi crate's bindgen, a Python venv with fmpy and maturin), packs
# the FMUs, builds the Python package's wheel and installs it into the venv,
# then runs the Rust tests, the fmpy tests and the Python package's tests
# (on the installed wheel), with the Python package's ruff and mypy checks.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-build-env.sh
bash scripts/setup-test-env.sh
# The FMUs for the fmpy tests (cargo's FMU tests would pack them too).
cargo run --release -p fmu-pack
# The wheel, linked like the FMUs for glibc 2.17 (maturin finds zig as the
# venv's ziglang, so the venv comes first on PATH). Old wheels are removed
# so that the glob names exactly one; -i builds for the test venv's
# interpreter.
rm -f target/wheels/bearing_rotor-*.whl
PATH="$PWD/.venv/bin:$PATH" .venv/bin/maturin build --release --quiet --zig --compatibility manylinux2014 \
    -i .venv/bin/python -m crates/bearing-rotor-python/Cargo.toml -o target/wheels
.venv/bin/python -m pip install -q --disable-pip-version-check --force-reinstall --no-deps target/wheels/bearing_rotor-*.whl
cargo test --workspace
# The wheel just built, checked against the glibc 2.17 baseline (ignored by
# a plain `cargo test`, which has no wheel to check).
cargo test -p fmu-pack --test shared_library_baseline -- --ignored the_python_wheel_needs_at_most_glibc_2_17
# The Python tests compare with the command line that `cargo test` just
# built (the test profile is optimized); a second, release build of it
# would cost minutes on a fresh clone.
export BEARING_ROTOR_CLI="$PWD/target/debug/bearing-rotor"
# The Python package's lint and type check (its pyproject.toml configures
# both), then the tests. Two pytest runs: each folder has a conftest.py of
# its own.
(cd crates/bearing-rotor-python && ../../.venv/bin/ruff check . && ../../.venv/bin/mypy)
.venv/bin/python -m pytest -q tests/python
.venv/bin/python -m pytest -q crates/bearing-rotor-python/tests
