#!/usr/bin/env bash
# Where the integrator's time goes: counts the instructions executed inside
# Simulation::do_step (what fmi2DoStep runs, less the FFI wrapper) with
# callgrind and writes them, function by function, to docs/results/PROFILE.md.
#
#   bash scripts/profile.sh [SCENARIO.json [OUT.md]]
#
# (defaults: scenarios/weight_outer.json, docs/results/PROFILE.md)
#
# Instruction counts do not depend on the machine's load, unlike wall time on
# a shared machine, so they are what to compare between two builds. Needs
# valgrind (apt-get install valgrind); not part of the test run.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=${1:-scenarios/weight_outer.json}
report=${2:-docs/PROFILE.md}
if ! command -v valgrind >/dev/null || ! command -v callgrind_annotate >/dev/null; then
    echo "profile.sh: valgrind is not installed (sudo apt-get install valgrind)" >&2
    exit 2
fi
if [ ! -f "$scenario" ]; then
    echo "profile.sh: no scenario file '$scenario'" >&2
    exit 2
fi
cargo build --release --bin bearing-rotor
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
valgrind --tool=callgrind --toggle-collect='bearing_rotor::sim::Simulation::do_step' \
    --callgrind-out-file="$work/callgrind.out" \
    target/release/bearing-rotor simulate "$scenario" -o "$work/result.csv" 2>"$work/valgrind.log" ||
    { cat "$work/valgrind.log" >&2; exit 1; }
callgrind_annotate --inclusive=yes "$work/callgrind.out" >"$work/inclusive.txt"
callgrind_annotate "$work/callgrind.out" >"$work/self.txt"
callgrind_annotate --tree=caller "$work/callgrind.out" >"$work/callers.txt"

# A function's name without generic arguments, cut to its last two path
# segments (Type::method), or its bare name when it has none (libc, libm).
shorten='s/<[^<>]*>//g; s/<[^<>]*>//g; s/\t.*:([^:]+::[^:]+)$/\t\1/; t; s/\t.*:([^:]+)$/\t\1/'
# "1,234 (5.6%)  file:function [object]" -> "1234<TAB>Type::method".
short_rows() {
    grep -E '^ *[0-9,]+ \( *[0-9.]+%\)  [^<*]' "$1" |
        sed -E 's/^ *([0-9,]+) \( *[0-9.]+%\)  (.*) \[.*$/\1\t\2/' |
        sed -E "$shorten" |
        tr -d ,
}
short_rows "$work/inclusive.txt" >"$work/inclusive.tsv"
short_rows "$work/self.txt" >"$work/self.tsv"
# Calls: the sum of a function's callers' "(N x)" counts in the caller tree.
awk '/^ *[0-9,]+ \( *[0-9.]+%\)  < / { if (match($0, /\(([0-9,]+)x\)/)) { n = substr($0, RSTART + 1, RLENGTH - 3); gsub(",", "", n); calls += n } next }
     /^ *[0-9,]+ \( *[0-9.]+%\)  \* / { line = $0; sub(/^ *[0-9,]+ \( *[0-9.]+%\)  \*  /, "", line); sub(/ \[.*$/, "", line); print calls "\t" line; calls = 0; next }
     { calls = 0 }' "$work/callers.txt" |
    sed -E "$shorten" >"$work/calls.tsv"

total=$(awk -F'\t' '$2 == "Simulation::do_step" { print $1; exit }' "$work/inclusive.tsv")
if [ -z "$total" ]; then
    echo "profile.sh: callgrind recorded no Simulation::do_step (was the binary built without symbols?)" >&2
    exit 1
fi
stop_time=$(sed -nE 's/.*"stop_time": *([0-9.eE+-]+).*/\1/p' "$scenario")
if [ -z "$stop_time" ]; then
    echo "profile.sh: cannot read stop_time from $scenario" >&2
    exit 2
fi
{
    echo "# Profile of Simulation::do_step"
    echo
    echo "Written by \`bash scripts/profile.sh $scenario\`: callgrind counts the instructions"
    echo "executed inside \`Simulation::do_step\` (what \`fmi2DoStep\` runs, without the FFI wrapper)"
    echo "while the command line simulates the scenario (${stop_time} s of simulated time)."
    echo "Inclusive counts contain the functions a function calls; self counts do not."
    echo "Functions the compiler inlined are counted in their caller."
    echo
    awk -v t="$total" -v s="$stop_time" 'BEGIN { printf "Instructions in `Simulation::do_step`: %.1f M, %.0f M per simulated second.\n", t / 1e6, t / s / 1e6 }'
    echo
    echo "What the figures mean for the speed targets: docs/results/PERFORMANCE.md."
    echo
    echo "| function | inclusive instructions | share of do_step | self instructions | calls | inclusive instructions per call |"
    echo "|---|---:|---:|---:|---:|---:|"
    awk -F'\t' -v total="$total" '
        FILENAME == ARGV[1] { self[$2] = $1; next }
        FILENAME == ARGV[2] { calls[$2] = $1; next }
        # Only what runs inside do_step: its callers count as much.
        ($1 < total || $2 == "Simulation::do_step") && $1 >= 0.001 * total && !seen[$2]++ {
            c = calls[$2] + 0
            printf "| `%s` | %d | %.1f %% | %d | %s | %s |\n", $2, $1, 100 * $1 / total, self[$2] + 0,
                (c > 0 ? c : "–"), (c > 0 ? sprintf("%.0f", $1 / c) : "–")
        }' "$work/self.tsv" "$work/calls.tsv" "$work/inclusive.tsv"
} >"$report"
cat "$report"
