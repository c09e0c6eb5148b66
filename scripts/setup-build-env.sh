#!/usr/bin/env bash
# Installs what `cargo run --release -p fmu-pack` needs besides cargo: a C
# compiler (cargo links the host build with it) and Python 3 with venv.
# fmu-pack itself then installs the pinned linker toolchain it builds the
# FMUs' libraries with (fmu-pack/build-requirements.txt: ziglang and
# cargo-zigbuild from PyPI) into target/build-env, the first time it runs.
set -euo pipefail
cd "$(dirname "$0")/.."
missing=()
command -v cc >/dev/null || missing+=(gcc libc6-dev)
command -v python3 >/dev/null || missing+=(python3)
# Debian splits venv (with ensurepip) out of python3.
if ! command -v python3 >/dev/null || ! python3 -c 'import ensurepip, venv' 2>/dev/null; then
    missing+=(python3-venv)
fi
if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
