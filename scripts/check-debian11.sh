#!/usr/bin/env bash
# Loads the packed FMUs on an older Linux than the build machine's: a Debian
# 11 (bullseye, glibc 2.31, Python 3.9) root made with debootstrap under the
# target directory (kept and reused: target/debian11), entered with chroot.
# Inside it, that system's own Python runs scripts/fmi2_ctypes_master.py
# (ctypes and the standard library only) over BearingRotor.fmu (unbalance.mass
# = 0, fmi2DoStep 2e-5 s to 0.05 s, resonator1.ay and pedestal1.ay) and
# Drivetrain.fmu (1e-3 s to 1 s, all four outputs); the same master runs on
# the host, and the outputs must be bit-identical.
#
#   cargo run --release -p fmu-pack && bash scripts/check-debian11.sh
#
# Needs root (debootstrap, chroot; sudo otherwise) and Debian's package
# mirror; about 2 minutes the first time, seconds once the root exists. Not
# part of scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
target=${CARGO_TARGET_DIR:-target}
rootfs="$target/debian11"
if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi

for fmu in BearingRotor Drivetrain; do
    if [ ! -f "$target/fmu/$fmu.fmu" ]; then
        echo "check-debian11.sh: $target/fmu/$fmu.fmu is missing: run cargo run --release -p fmu-pack first" >&2
        exit 2
    fi
done

if [ ! -f "$rootfs/.complete" ]; then
    if ! command -v debootstrap >/dev/null; then
        $SUDO apt-get update -qq
        DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq debootstrap >/dev/null
    fi
    echo "check-debian11.sh: building a Debian 11 root in $rootfs (debootstrap, minbase + python3)"
    $SUDO rm -rf "$rootfs.partial"
    $SUDO debootstrap --variant=minbase --include=python3 bullseye "$rootfs.partial" \
        >"$target/debian11.log" 2>&1 ||
        { tail -20 "$target/debian11.log" >&2; exit 1; }
    $SUDO rm -rf "$rootfs"
    $SUDO mv "$rootfs.partial" "$rootfs"
    $SUDO touch "$rootfs/.complete"
fi
echo "check-debian11.sh: inside: $($SUDO chroot "$rootfs" /bin/sh -c '. /etc/os-release; echo "$PRETTY_NAME, $(ldd --version | head -1), $(python3 --version)"')"

$SUDO rm -rf "$rootfs/check"
$SUDO mkdir -p "$rootfs/check"
$SUDO cp "$target/fmu/BearingRotor.fmu" "$target/fmu/Drivetrain.fmu" scripts/fmi2_ctypes_master.py "$rootfs/check/"
host=$(mktemp -d)
trap 'rm -rf "$host"' EXIT

# name, then the master's arguments after FMU and OUT.
runs=(
    "BearingRotor --stop 0.05 --step 2e-5 --set unbalance.mass=0 --read resonator1.ay,pedestal1.ay"
    "Drivetrain --stop 1 --step 1e-3 --read shaft.speed,shaft.angle,mesh.Fx,mesh.Fy"
)
failed=0
for run in "${runs[@]}"; do
    read -r name args <<<"$run"
    # shellcheck disable=SC2086 # the arguments are split on purpose
    {
        echo "== $name.fmu in Debian 11"
        $SUDO chroot "$rootfs" /usr/bin/python3 /check/fmi2_ctypes_master.py \
            "/check/$name.fmu" "/check/$name.txt" $args
        echo "== $name.fmu on the host"
        python3 scripts/fmi2_ctypes_master.py "$target/fmu/$name.fmu" "$host/$name.txt" $args
    }
    if cmp -s "$rootfs/check/$name.txt" "$host/$name.txt"; then
        echo "== $name: bit-identical ($(($(wc -l <"$host/$name.txt") - 1)) rows)"
    else
        echo "== $name: the outputs DIFFER" >&2
        diff "$rootfs/check/$name.txt" "$host/$name.txt" | head -5 >&2
        failed=1
    fi
done
echo "check-debian11.sh: $([ $failed = 0 ] && echo passed || echo FAILED) in $((SECONDS - start)) s"
exit $failed
