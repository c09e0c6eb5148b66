"""The envelope diagnosis on measured records: the Case Western Reserve
University (CWRU) Bearing Data Center's drive-end and fan-end records.

    python benches/cwru.py FOLDER [-o docs/results/diagnosis/cwru.md] [--bearing-rotor PATH]

FOLDER holds the data center's MATLAB files as they are distributed
(``12k_Drive_End_IR007_0_105.mat``, ``48k_Drive_End_OR007@6_0_135.mat``,
``12k_Fan_End_OR014@3_0_310.mat``, ``normal_0_97.mat``, ...; the name gives
the bearing, the fault, its size in mils, the load in hp and the record
number). The faulty bearing's signal (``XNNN_DE_time`` for a drive-end
fault, ``XNNN_FE_time`` for a fan-end one; both, each with its bearing, for
a normal record) is written to a CSV with a time column and diagnosed by
the command line, as a user would:

    bearing-rotor diagnose RECORD.csv --signal x --time-column t --balls 9
        --ball-diameter 0.00794 --pitch-diameter 0.03904 --speed RAD_S --json

with that bearing's geometry, contact angle 0:

* drive end, SKF 6205-2RS JEM: 9 balls of 0.3126 in on a 1.537 in pitch
  circle;
* fan end, SKF 6203-2RS JEM: 8 balls of 0.2656 in on a 1.122 in pitch
  circle (the data center's fan-end defect frequencies, 3.0530 and 4.9469
  times the shaft's, follow from these with 8 balls);

and the speed the file states (``XNNN_RPM``; the load's nominal speed where
it states none: 1797, 1772, 1750, 1730 rpm at 0-3 hp). No baseline. The
bearings differ in size and ball count, so the fan-end records also check
that nothing in the diagnosis fits the drive-end bearing alone. The table
(record, label, verdict, load, matched lines and their offsets, time) is
written as Markdown, one section per bearing. A file whose samples another
file already holds is listed and not scored again. Needs numpy and scipy
(to read the .mat files) and the ``bearing-rotor`` binary (``cargo build
--release -p bearing-rotor-cli``).

The 0.028 in records were made with a bearing of another make (NTN), whose
geometry the data center does not give: they are listed but not scored.
"""

import argparse
import hashlib
import json
import re
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.io


@dataclass(frozen=True)
class Bearing:
    end: str
    name: str
    channel: str
    balls: int
    ball_diameter_m: float
    pitch_diameter_m: float


BEARINGS = {
    "Drive": Bearing("drive-end", "SKF 6205-2RS JEM", "_DE_time", 9, 0.3126 * 0.0254, 1.537 * 0.0254),
    "Fan": Bearing("fan-end", "SKF 6203-2RS JEM", "_FE_time", 8, 0.2656 * 0.0254, 1.122 * 0.0254),
}
NOMINAL_RPM = {0: 1797.0, 1: 1772.0, 2: 1750.0, 3: 1730.0}
NAME = re.compile(r"(?P<rate>\d+)k_(?P<end>Drive|Fan)_End_(?P<kind>IR|OR|B)(?P<mils>\d{3})(?P<at>@\d+)?"
                  r"_(?P<hp>\d)_(?P<number>\d+)\.mat$")
NORMAL = re.compile(r"normal_(?P<hp>\d)_(?P<number>\d+)\.mat$")
EXPECTED = {"IR": "inner", "OR": "outer", "B": "ball", "normal": "none"}


def records(folder):
    """(file, label dict) of every record in `folder`, sorted; a normal
    record once per bearing."""
    out = []
    for path in sorted(Path(folder).glob("*.mat")):
        m = NAME.match(path.name)
        if m:
            out.append((path, {
                "rate_hz": 1000.0 * int(m["rate"]), "kind": m["kind"], "bearing": BEARINGS[m["end"]],
                "size_in": int(m["mils"]) / 1000.0, "at": (m["at"] or "")[1:],
                "hp": int(m["hp"]), "number": int(m["number"]),
            }))
            continue
        m = NORMAL.match(path.name)
        if m:
            # The data center's normal records are sampled at 48 kHz.
            for bearing in BEARINGS.values():
                out.append((path, {"rate_hz": 48000.0, "kind": "normal", "bearing": bearing,
                                   "size_in": 0.0, "at": "", "hp": int(m["hp"]),
                                   "number": int(m["number"])}))
    return out


def signal(path, label):
    """The bearing's signal and the speed [rpm] of a .mat file."""
    data = scipy.io.loadmat(path)
    channel = label["bearing"].channel
    keys = [k for k in data if k.endswith(channel)]
    if not keys:
        raise ValueError(f"{path.name}: no {label['bearing'].end} signal (*{channel})")
    # Files holding two records name the one of their number.
    own = [k for k in keys if k.startswith(f"X{label['number']:03d}")]
    key = (own or keys)[0]
    rpm_keys = [k for k in data if k.endswith("RPM") and k.startswith(key[:4])] or \
        [k for k in data if k.endswith("RPM")]
    rpm = float(np.ravel(data[rpm_keys[0]])[0]) if rpm_keys else NOMINAL_RPM[label["hp"]]
    return key, np.ravel(data[key]).astype(np.float64), rpm


def geometry_args(bearing):
    return ["--balls", str(bearing.balls), "--ball-diameter", f"{bearing.ball_diameter_m:.6g}",
            "--pitch-diameter", f"{bearing.pitch_diameter_m:.6g}"]


def run(command):
    started = time.perf_counter()
    done = subprocess.run(command, check=False, capture_output=True, text=True)
    seconds = time.perf_counter() - started
    if done.returncode != 0:
        return None, seconds, done.stderr.strip()
    return json.loads(done.stdout), seconds, ""


def diagnose_raw(example, raw_path, rate_hz, rpm, bearing):
    """The same diagnosis through the library's `diagnose_raw` example
    (float32 samples), for when the command line is not built."""
    return run([example, str(raw_path), str(rate_hz), str(rpm), str(bearing.balls),
                f"{bearing.ball_diameter_m:.6g}", f"{bearing.pitch_diameter_m:.6g}"])


def diagnose(binary, csv_path, rpm, bearing):
    speed = rpm * 2.0 * np.pi / 60.0
    return run([binary, "diagnose", str(csv_path), "--signal", "x", "--time-column", "t",
                *geometry_args(bearing), "--speed", f"{speed:.6f}", "--json"])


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
    seen = {}
    with tempfile.TemporaryDirectory() as tmp:
        for path, label in records(args.folder):
            key, x, rpm = signal(path, label)
            row = {"file": path.name, "signal": key, "label": label, "rpm": rpm,
                   "expected": EXPECTED[label["kind"]], "duration_s": len(x) / label["rate_hz"]}
            digest = hashlib.sha256(x.tobytes()).hexdigest()
            if digest in seen:
                row.update(duplicate_of=seen[digest], defect="-", load="-", grounds="-", matched="-",
                           best="-", seconds=0.0)
                rows.append(row)
                print(f"{path.name:40s} the samples of {seen[digest]}: not diagnosed again", flush=True)
                continue
            seen[digest] = path.name[:-4]
            if args.example:
                raw_path = Path(tmp) / "record.f32"
                x.astype("<f4").tofile(raw_path)
                report, seconds, error = diagnose_raw(args.example, raw_path, label["rate_hz"], rpm,
                                                      label["bearing"])
            else:
                csv_path = Path(tmp) / "record.csv"
                t = np.arange(len(x)) / label["rate_hz"]
                np.savetxt(csv_path, np.column_stack([t, x]), delimiter=",", header="t,x",
                           comments="", fmt=["%.9g", "%.9g"])
                report, seconds, error = diagnose(args.bearing_rotor, csv_path, rpm, label["bearing"])
            row["seconds"] = seconds
            if report is None:
                row.update(defect="error", load="-", grounds=error, matched="-", best="-")
            else:
                row.update(defect=report["defect"], load=report["load"] or "-",
                           grounds=report["grounds"] or "-", matched=matched(report), best=best(report))
            rows.append(row)
            print(f"{path.name:40s} {label['bearing'].end:9s} {row['expected']:6s} -> {row['defect']:6s} "
                  f"{row['load']:10s} {row['matched']}  ({seconds:.2f} s)", flush=True)
    runner = "the library's diagnose_raw example" if args.example else "the command line"
    write_table(rows, args.output, runner)


def scored(row):
    return row["label"]["size_in"] != 0.028 and "duplicate_of" not in row


def summary(rows):
    """(text, right, total) of the scores over `rows`."""
    def rate(select, right):
        chosen = [r for r in rows if select(r) and scored(r)]
        return sum(1 for r in chosen if right(r)), len(chosen)

    kind = lambda r: r["label"]["kind"]
    races = lambda r: kind(r) == "IR" or (kind(r) == "OR" and r["label"]["at"] == "6")
    return [
        ("inner race and outer race @6:00, 0.007-0.021 in, named by their race",
         rate(races, lambda r: r["defect"] == r["expected"])),
        ("outer race @3:00 and @12:00 named outer",
         rate(lambda r: kind(r) == "OR" and r["label"]["at"] != "6", lambda r: r["defect"] == "outer")),
        ("ball records not called a race fault",
         rate(lambda r: kind(r) == "B", lambda r: r["defect"] in ("ball", "none"))),
        ("ball records named ball", rate(lambda r: kind(r) == "B", lambda r: r["defect"] == "ball")),
        ("normal records none", rate(lambda r: kind(r) == "normal", lambda r: r["defect"] == "none")),
        ("fixed load zone: stationary, of the records named by their race",
         rate(lambda r: r["defect"] in ("inner", "outer") and r["defect"] == r["expected"],
              lambda r: r["load"] == "stationary")),
    ]


def write_table(rows, output, runner):
    lines = [
        "# The diagnosis on the CWRU records",
        "",
        "Written by `python benches/cwru.py FOLDER` (see the script for the command each",
        "record is diagnosed with): the Case Western Reserve University Bearing Data",
        "Center's drive-end and fan-end records, each with its bearing's geometry (drive",
        "end SKF 6205-2RS, fan end SKF 6203-2RS), the speed each file states, no",
        "baseline, the default false-alarm probability. `expected` is the file's fault;",
        "`verdict` the diagnosis; `matched` the significant comb's observed fundamental,",
        "its offset from the nominal and how many of its members the significance rests",
        "on; `best comb` the most regular family and its p-value (log10 of p after the",
        "search's correction) whether significant or not; `time` is the whole run of",
        f"{runner} (reading the record included).",
        "",
        "Smith & Randall's grade (Mech. Syst. Signal Process. 64-65, 2015) is not given",
        "beside the records: their per-record tables were not available to us, and",
        "grades are not invented here.",
        "",
    ]
    for bearing in BEARINGS.values():
        own = [r for r in rows if r["label"]["bearing"] == bearing]
        if not own:
            continue
        lines += [f"## The {bearing.end} bearing ({bearing.name}, {bearing.balls} balls)", "",
                  "| | records |", "|---|---|"]
        for text, (right, total) in summary(own):
            if total:
                lines.append(f"| {text} | {right} of {total} |")
        times = sorted(r["seconds"] for r in own if "duplicate_of" not in r)
        timing = f"Command time per record: median {times[len(times) // 2]:.2f} s, longest {times[-1]:.2f} s."
        lines += ["", timing, ""]
        lines += ["| record | rate | load hp | rpm | expected | verdict | load | matched | best comb | time [s] |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r in own:
            label = r["label"]
            name = r["file"][:-4]
            if "duplicate_of" in r:
                name += f" (the samples of {r['duplicate_of']}: not scored)"
            elif not scored(r):
                name += " (not scored)"
            lines.append(f"| {name} | {label['rate_hz'] / 1000:.0f} kHz | {label['hp']} | {r['rpm']:.0f} "
                         f"| {r['expected']} | {r['defect']} | {r['load']} | {r['matched']} | {r['best']} "
                         f"| {r['seconds']:.2f} |")
        lines.append("")
    Path(output).parent.mkdir(parents=True, exist_ok=True)
    Path(output).write_text("\n".join(lines))
    print(f"wrote {output}")


if __name__ == "__main__":
    sys.exit(main())
