"""False alarms of the diagnosis without a baseline on noise records.

    python benches/false_alarms.py N [--example target/debug/examples/diagnose_raw]

Diagnoses N records of 2 s at 12 kHz made of Gaussian noise (every second
one coloured by a 3 kHz resonance and carrying a shaft line 5 times the
noise's rms at 1797 rpm) with the SKF 6205 geometry at 1797 rpm, through
the library's `diagnose_raw` example (`cargo build -p
bearing-rotor-diagnosis --example diagnose_raw`), and counts the records
called faulty. Needs numpy.
"""

import argparse
import json
import subprocess
import tempfile
from pathlib import Path

import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("n", type=int)
    parser.add_argument("--example", default="target/debug/examples/diagnose_raw")
    args = parser.parse_args()
    rng = np.random.default_rng(12345)
    fs = 12000.0
    alarms = []
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "noise.f32"
        for i in range(args.n):
            x = rng.standard_normal(int(2 * fs))
            if i % 2:
                k = np.arange(200)
                ring = np.exp(-k / 30.0) * np.sin(2 * np.pi * 3000.0 * k / fs)
                t = np.arange(len(x)) / fs
                x = np.convolve(x, ring, "same") + 5.0 * np.cos(2 * np.pi * 29.95 * t)
            x.astype("<f4").tofile(path)
            done = subprocess.run([args.example, str(path), str(fs), "1797", "9", "0.00794", "0.03904"],
                                  capture_output=True, text=True, check=True)
            report = json.loads(done.stdout)
            if report["defect"] != "none":
                alarms.append((i, report["defect"]))
    print(f"{len(alarms)} records called faulty of {args.n} noise records: {alarms}")


if __name__ == "__main__":
    main()
