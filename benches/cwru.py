"""The envelope diagnosis on measured records: the Case Western Reserve
University (CWRU) Bearing Data Center's drive-end records.

    python benches/cwru.py FOLDER [-o docs/results/diagnosis/cwru.md] [--bearing-rotor PATH]

FOLDER holds the data center's MATLAB files as they are distributed
(``12k_Drive_End_IR007_0_105.mat``, ``48k_Drive_End_OR007@6_0_135.mat``,
``normal_0_97.mat``, ...; the name gives the fault, its size in mils, the
load in hp and the record number). Each drive-end signal (``XNNN_DE_time``)
is written to a CSV with a time column and diagnosed by the command line,
as a user would:

    bearing-rotor diagnose RECORD.csv --signal de --time-column t --balls 9
        --ball-diameter 0.00794 --pitch-diameter 0.03904 --speed RAD_S --json

with the drive-end bearing's geometry (SKF 6205-2RS JEM: 9 balls of
0.3126 in on a 1.537 in pitch circle, contact angle 0) and the speed the
file states (``XNNN_RPM``; the load's nominal speed where it states none:
1797, 1772, 1750, 1730 rpm at 0-3 hp). No baseline. The table (record,
label, verdict, load, matched lines and their offsets, time) is written as
Markdown. Needs numpy and scipy (to read the .mat files) and the
``bearing-rotor`` binary (``cargo build --release -p bearing-rotor-cli``).

The 0.028 in records were made with a bearing of another make (NTN), whose
geometry the data center does not give: they are listed but not scored.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import scipy.io

BALLS = 9
BALL_DIAMETER_M = 0.3126 * 0.0254
PITCH_DIAMETER_M = 1.537 * 0.0254
NOMINAL_RPM = {0: 1797.0, 1: 1772.0, 2: 1750.0, 3: 1730.0}
NAME = re.compile(r"(?P<rate>\d+)k_Drive_End_(?P<kind>IR|OR|B)(?P<mils>\d{3})(?P<at>@\d+)?_(?P<hp>\d)_(?P<number>\d+)\.mat$")
NORMAL = re.compile(r"normal_(?P<hp>\d)_(?P<number>\d+)\.mat$")
EXPECTED = {"IR": "inner", "OR": "outer", "B": "ball", "normal": "none"}


def records(folder):
    """(file, label dict) of every drive-end record in `folder`, sorted."""
    out = []
    for path in sorted(Path(folder).glob("*.mat")):
        m = NAME.match(path.name)
        if m:
            out.append((path, {
                "rate_hz": 1000.0 * int(m["rate"]), "kind": m["kind"],
                "size_in": int(m["mils"]) / 1000.0, "at": (m["at"] or "")[1:],
                "hp": int(m["hp"]), "number": int(m["number"]),
            }))
            continue
        m = NORMAL.match(path.name)
        if m:
            # The data center's normal records are sampled at 48 kHz.
            out.append((path, {"rate_hz": 48000.0, "kind": "normal", "size_in": 0.0,
                               "at": "", "hp": int(m["hp"]), "number": int(m["number"])}))
    return out


def drive_end(path, label):
    """The drive-end signal and the speed [rpm] of a .mat file."""
    data = scipy.io.loadmat(path)
    keys = [k for k in data if k.endswith("_DE_time")]
    if not keys:
        raise ValueError(f"{path.name}: no drive-end signal (*_DE_time)")
    # Files holding two records name the one of their number.
    own = [k for k in keys if k.startswith(f"X{label['number']:03d}")]
    key = (own or keys)[0]
    rpm_keys = [k for k in data if k.endswith("RPM") and k.startswith(key[:4])] or \
        [k for k in data if k.endswith("RPM")]
    rpm = float(np.ravel(data[rpm_keys[0]])[0]) if rpm_keys else NOMINAL_RPM[label["hp"]]
    return key, np.ravel(data[key]).astype(np.float64), rpm


def diagnose_raw(example, raw_path, rate_hz, rpm):
    """The same diagnosis through the library's `diagnose_raw` example
    (float32 samples), for when the command line is not built."""
    command = [example, str(raw_path), str(rate_hz), str(rpm), str(BALLS),
               f"{BALL_DIAMETER_M:.6g}", f"{PITCH_DIAMETER_M:.6g}"]
    started = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True)
    seconds = time.perf_counter() - started
    if done.returncode != 0:
        return None, seconds, done.stderr.strip()
    return json.loads(done.stdout), seconds, ""


def diagnose(binary, csv_path, rpm):
    speed = rpm * 2.0 * np.pi / 60.0
    command = [binary, "diagnose", str(csv_path), "--signal", "de", "--time-column", "t",
               "--balls", str(BALLS), "--ball-diameter", f"{BALL_DIAMETER_M:.6g}",
               "--pitch-diameter", f"{PITCH_DIAMETER_M:.6g}", "--speed", f"{speed:.6f}", "--json"]
    started = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True)
    seconds = time.perf_counter() - started
    if done.returncode != 0:
        return None, seconds, done.stderr.strip()
    return json.loads(done.stdout), seconds, ""


def matched(report):
    """The significant comb's fundamental, offset and members, in words."""
    combs = report["evidence"]["combs"]
    parts = []
    for family in combs["families"]:
        if not family["significant"]:
            continue
        parts.append(
            f"{family['fundamental']} {family['observed_hz']:.2f} Hz ({family['offset_percent']:+.2f} %), "
            f"{family['members_used']} lines, log10 p {family['log10_p_value']:.0f}")
    return "; ".join(parts) or "-"


def best(report):
    """The most regular comb's family and p-value (significant or not)."""
    families = report["evidence"]["combs"]["families"]
    if not families:
        return "-"
    b = min(families, key=lambda f: f["log10_p_value"])
    return f"{b['family']} {b['log10_p_value']:.1f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder")
    parser.add_argument("-o", "--output", default="docs/results/diagnosis/cwru.md")
    parser.add_argument("--bearing-rotor", default="target/release/bearing-rotor")
    parser.add_argument("--example", help="run the library's diagnose_raw example binary instead of the command line")
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for path, label in records(args.folder):
            key, x, rpm = drive_end(path, label)
            if args.example:
                raw_path = Path(tmp) / "record.f32"
                x.astype("<f4").tofile(raw_path)
                report, seconds, error = diagnose_raw(args.example, raw_path, label["rate_hz"], rpm)
            else:
                csv_path = Path(tmp) / "record.csv"
                t = np.arange(len(x)) / label["rate_hz"]
                np.savetxt(csv_path, np.column_stack([t, x]), delimiter=",", header="t,de",
                           comments="", fmt=["%.9g", "%.9g"])
                report, seconds, error = diagnose(args.bearing_rotor, csv_path, rpm)
            expected = EXPECTED[label["kind"]]
            row = {"file": path.name, "signal": key, "label": label, "rpm": rpm,
                   "expected": expected, "seconds": seconds, "duration_s": len(x) / label["rate_hz"]}
            if report is None:
                row.update(defect="error", load="-", grounds=error, matched="-", best="-")
            else:
                row.update(defect=report["defect"], load=report["load"] or "-",
                           grounds=report["grounds"] or "-", matched=matched(report), best=best(report))
            rows.append(row)
            print(f"{path.name:40s} {expected:6s} -> {row['defect']:6s} {row['load']:10s} "
                  f"{row['matched']}  ({seconds:.2f} s)", flush=True)
    runner = "the library's diagnose_raw example" if args.example else "the command line"
    write_table(rows, args.output, runner)


def scored(row):
    return row["label"]["size_in"] != 0.028


def write_table(rows, output, runner):
    def rate(select, right):
        chosen = [r for r in rows if select(r) and scored(r)]
        return sum(1 for r in chosen if right(r)), len(chosen)

    races = lambda r: r["label"]["kind"] == "IR" or (r["label"]["kind"] == "OR" and r["label"]["at"] == "6")
    lines = [
        "# The diagnosis on the CWRU drive-end records",
        "",
        "Written by `python benches/cwru.py FOLDER` (see the script for the command each",
        "record is diagnosed with): the Case Western Reserve University Bearing Data",
        "Center's drive-end records, the SKF 6205-2RS geometry, the speed each file",
        "states, no baseline, the default false-alarm probability. `expected` is the",
        "file's fault; `verdict` the diagnosis; `matched` the significant comb's observed",
        "fundamental, its offset from the nominal and how many of its members the",
        "significance rests on; `best comb` the most regular family and its p-value",
        "(log10 of p after the search's correction) whether significant or not; `time` is",
        f"the whole run of {runner} (reading the record included).",
        "",
        "Smith & Randall's grade (Mech. Syst. Signal Process. 64-65, 2015) is not given",
        "beside the records: their per-record tables were not available to us, and",
        "grades are not invented here.",
        "",
    ]
    summary = [
        ("inner race and outer race @6:00, 0.007-0.021 in, named by their race",
         rate(races, lambda r: r["defect"] == r["expected"])),
        ("outer race @3:00 and @12:00 named outer",
         rate(lambda r: r["label"]["kind"] == "OR" and r["label"]["at"] != "6",
              lambda r: r["defect"] == "outer")),
        ("ball records not called a race fault",
         rate(lambda r: r["label"]["kind"] == "B", lambda r: r["defect"] in ("ball", "none"))),
        ("ball records named ball",
         rate(lambda r: r["label"]["kind"] == "B", lambda r: r["defect"] == "ball")),
        ("normal records none", rate(lambda r: r["label"]["kind"] == "normal", lambda r: r["defect"] == "none")),
        ("fixed load zone: stationary, of the records named by their race",
         rate(lambda r: r["defect"] in ("inner", "outer") and r["defect"] == r["expected"],
              lambda r: r["load"] == "stationary")),
    ]
    lines += ["| | records |", "|---|---|"]
    for text, (right, total) in summary:
        lines.append(f"| {text} | {right} of {total} |")
    times = sorted(r["seconds"] for r in rows)
    lines += ["", f"Command time per record: median {times[len(times) // 2]:.2f} s, "
              f"longest {times[-1]:.2f} s.", ""]
    lines += ["| record | rate | load hp | rpm | expected | verdict | load | matched | best comb | time [s] |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        l = r["label"]
        name = r["file"][:-4] + ("" if scored(r) else " (not scored)")
        lines.append(f"| {name} | {l['rate_hz'] / 1000:.0f} kHz | {l['hp']} | {r['rpm']:.0f} | {r['expected']} "
                     f"| {r['defect']} | {r['load']} | {r['matched']} | {r['best']} | {r['seconds']:.2f} |")
    Path(output).parent.mkdir(parents=True, exist_ok=True)
    Path(output).write_text("\n".join(lines) + "\n")
    print(f"wrote {output}")


if __name__ == "__main__":
    sys.exit(main())
