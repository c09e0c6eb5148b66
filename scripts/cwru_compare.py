"""The CWRU drive-end preset against the measured records (docs/results/CWRU_RIG.md).

    .venv/bin/python scripts/cwru_compare.py --data DIR [--cli target/release/bearing-rotor] [-o docs/results/cwru]

DIR holds the Case Western Reserve University bearing data set's .mat files
(not in the repository): records 105 (inner race, 0.007 in), 130 (outer race
at 6 o'clock, 0.007 in), 118 (ball, 0.007 in) at 12 kHz, and the healthy
record 97 at 48 kHz (decimated to 12 kHz here). Each preset
``scenarios/cwru_6205_{inner,outer,ball,normal}.json`` is simulated with the
command line; both records are band-passed in the same band, enveloped and
their envelope spectra drawn side by side with the fault families marked
(``OUT/cwru_<kind>.png``). ``OUT/lines.md`` gets the table of the
families' line heights relative to each family's first line, simulated
against measured, and the frequencies the measured lines sit at;
``OUT/diagnosis.md`` what ``bearing-rotor diagnose`` says on each record:
the simulated one with its scenario (against its defect-free twin), the
measured file whole, at its own rate, with the bearing's geometry and the
file's rpm (as ``benches/cwru.py`` runs it).
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
from scipy.io import loadmat
from scipy.signal import butter, decimate, hilbert, sosfiltfilt

ROOT = pathlib.Path(__file__).resolve().parents[1]
FS = 12_000.0
#: The band both records are enveloped in [Hz]: where the kurtogram puts
#: the measured records' resonance (and the preset its resonator).
BAND = (2000.0, 4000.0)
#: Seconds analysed of each record (the measured ones hold about 10 s).
SECONDS = 4.0
#: (kind, file, variable prefix, sample rate of the file).
RECORDS = (
    ("inner", "12k_Drive_End_IR007_0_105.mat", "X105", 12_000),
    ("outer", "12k_Drive_End_OR007@6_0_130.mat", "X130", 12_000),
    ("ball", "12k_Drive_End_B007_0_118.mat", "X118", 12_000),
    ("normal", "normal_0_97.mat", "X097", 48_000),
)
GEOMETRY = {"balls": 9, "ball_diameter": 0.00794, "pitch_diameter": 0.03904}


def measured(data: pathlib.Path, name: str, prefix: str, rate: int):
    m = loadmat(data / name)
    x = np.asarray(m[f"{prefix}_DE_time"], dtype=float).ravel()
    rpm_key = f"{prefix}RPM"
    rpm = float(np.asarray(m[rpm_key]).ravel()[0]) if rpm_key in m else 1797.0
    if rate != FS:
        x = decimate(x, int(rate // FS), ftype="fir", zero_phase=True)
    return x, rpm


def frequencies(speed_rad_s: float, contact_angle: float = 0.0, lag: float = 0.0):
    """FTF, BPFO, BPFI, BSF [Hz] (docs/design/MODEL.md#cage-lag-and-contact-angle)."""
    fs = speed_rad_s / (2 * math.pi)
    diameters = GEOMETRY["ball_diameter"] / GEOMETRY["pitch_diameter"]
    r = diameters * math.cos(contact_angle)
    cage = (1 - lag) * fs * (1 - r) / 2
    n = GEOMETRY["balls"]
    return {"fs": fs, "ftf": cage, "bpfo": n * cage, "bpfi": n * (fs - cage),
            "bsf": (1 - lag) * fs * (1 - r * r) / (2 * diameters)}


def envelope_spectrum(x: np.ndarray, max_hz: float = 600.0):
    sos = butter(4, BAND, btype="bandpass", fs=FS, output="sos")
    e = np.abs(hilbert(sosfiltfilt(sos, x)))
    e = e - e.mean()
    w = np.hanning(len(e))
    n = 4 * (1 << int(math.ceil(math.log2(len(e)))))
    spectrum = np.abs(np.fft.rfft(e * w, n)) * 2 / w.sum()
    f = np.fft.rfftfreq(n, 1 / FS)
    keep = f <= max_hz
    return f[keep], spectrum[keep]


def peak(f, a, hz: float, tolerance_hz: float):
    """The largest line within tolerance of hz: (frequency, height)."""
    window = (f > hz - tolerance_hz) & (f < hz + tolerance_hz)
    k = np.argmax(np.where(window, a, -1.0))
    return float(f[k]), float(a[k])


def families(kind: str, fr):
    """(label, frequency) of the lines of a kind's family; the first is
    the reference line of the relative heights."""
    if kind == "inner":
        return [("BPFI", fr["bpfi"]), ("BPFI - f_s", fr["bpfi"] - fr["fs"]), ("BPFI + f_s", fr["bpfi"] + fr["fs"]),
                ("2 BPFI", 2 * fr["bpfi"]), ("f_s", fr["fs"])]
    if kind == "outer":
        return [("BPFO", fr["bpfo"]), ("2 BPFO", 2 * fr["bpfo"]), ("3 BPFO", 3 * fr["bpfo"]), ("f_s", fr["fs"])]
    if kind == "ball":
        return [("2 BSF", 2 * fr["bsf"]), ("2 BSF - FTF", 2 * fr["bsf"] - fr["ftf"]),
                ("2 BSF + FTF", 2 * fr["bsf"] + fr["ftf"]), ("BSF", fr["bsf"]), ("FTF", fr["ftf"]),
                ("4 BSF", 4 * fr["bsf"])]
    return [("f_s", fr["fs"]), ("2 f_s", 2 * fr["fs"]), ("BPFO", fr["bpfo"]), ("BPFI", fr["bpfi"])]


def simulate(cli: pathlib.Path, kind: str, tmp: pathlib.Path):
    scenario = json.loads((ROOT / "scenarios" / f"cwru_6205_{kind}.json").read_text())
    path = ROOT / "scenarios" / f"cwru_6205_{kind}.json"
    out = tmp / f"{kind}.csv"
    subprocess.run([str(cli), "simulate", str(path), "-o", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    table = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    t, x = table["time"], table["resonator1.ay"]
    keep = t >= scenario["stop_time"] - SECONDS
    p = scenario["parameters"]
    fr = frequencies(p["shaft.speed"], p.get("bearing.contactAngle", 0.0), p.get("bearing.cageLag", 0.0))
    return x[keep], fr, path, out


def diagnose(cli: pathlib.Path, files, extra) -> str:
    run = subprocess.run([str(cli), "diagnose", *map(str, files), "--signal", extra.pop("signal"), "--json",
                          *[a for k, v in extra.items() for a in (f"--{k}", str(v))]],
                         capture_output=True, text=True)
    if run.returncode != 0:
        return "refused: " + run.stderr.strip().splitlines()[-1]
    report = json.loads(run.stdout)
    return f"{report.get('defect')} / {report.get('load')} (band {report['band']['low_hz']:.0f}-{report['band']['high_hz']:.0f} Hz)"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", required=True, type=pathlib.Path, help="the folder of the CWRU .mat files")
    parser.add_argument("--cli", type=pathlib.Path, default=ROOT / "target" / "release" / "bearing-rotor")
    parser.add_argument("-o", "--output", type=pathlib.Path, default=ROOT / "docs" / "results" / "cwru")
    args = parser.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    args.output.mkdir(parents=True, exist_ok=True)
    rows, departures, verdicts = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        for kind, name, prefix, rate in RECORDS:
            x_meas, rpm = measured(args.data, name, prefix, rate)
            x_meas = x_meas[: int(SECONDS * FS)]
            fr_meas = frequencies(rpm * 2 * math.pi / 60)
            x_sim, fr_sim, scenario, record = simulate(args.cli, kind, tmp)
            f_m, a_m = envelope_spectrum(x_meas)
            f_s, a_s = envelope_spectrum(x_sim)
            tolerance = 0.012
            fig, axes = plt.subplots(1, 2, figsize=(11, 3.6), dpi=100, sharex=True)
            for ax, f, a, fr, title in ((axes[0], f_s, a_s, fr_sim, "simulated (preset)"),
                                        (axes[1], f_m, a_m, fr_meas, f"measured ({prefix[1:]}, {rpm:.0f} rpm)")):
                ax.plot(f, a / a.max(), lw=0.7, color="0.2")
                for k, (label, hz) in enumerate(families(kind, fr)):
                    where, _ = peak(f, a, hz, tolerance * hz + 0.5)
                    ax.axvline(where, color=f"C{k}", lw=0.8, ls="--", alpha=0.8, label=label)
                ax.set_title(f"{kind}: {title}")
                ax.set_xlabel("envelope frequency [Hz]")
                ax.set_xlim(0, 600)
                ax.grid(alpha=0.3)
            axes[0].set_ylabel(f"envelope spectrum ({BAND[0]:.0f}-{BAND[1]:.0f} Hz band), / max")
            axes[1].legend(fontsize=7, loc="upper right")
            fig.tight_layout()
            fig.savefig(args.output / f"cwru_{kind}.png")
            plt.close(fig)
            lines_s = families(kind, fr_sim)
            lines_m = families(kind, fr_meas)
            ref_s = peak(f_s, a_s, lines_s[0][1], tolerance * lines_s[0][1] + 0.5)[1]
            ref_m = peak(f_m, a_m, lines_m[0][1], tolerance * lines_m[0][1] + 0.5)[1]
            for (label, hz_s), (_, hz_m) in zip(lines_s, lines_m):
                at_s, h_s = peak(f_s, a_s, hz_s, tolerance * hz_s + 0.5)
                at_m, h_m = peak(f_m, a_m, hz_m, tolerance * hz_m + 0.5)
                rows.append((kind, label, at_s, h_s / ref_s, at_m, h_m / ref_m))
            if kind in ("inner", "outer"):
                key = "bpfi" if kind == "inner" else "bpfo"
                at_m, _ = peak(f_m, a_m, fr_meas[key], tolerance * fr_meas[key])
                departures.append((kind, key.upper(), at_m / fr_meas["fs"], fr_meas[key] / fr_meas["fs"],
                                   fr_sim[key] / fr_sim["fs"]))
            sim_verdict = diagnose(args.cli, [scenario, record], {"signal": "resonator1.ay"})
            # The whole measured file at its own rate, as benches/cwru.py
            # diagnoses it (its table in docs/results/diagnosis/cwru.md).
            meas_verdict = diagnose(args.cli, [args.data / name], {"signal": f"{prefix}_DE_time",
                                                                   "sample-rate": rate,
                                                                   "balls": GEOMETRY["balls"],
                                                                   "ball-diameter": GEOMETRY["ball_diameter"],
                                                                   "pitch-diameter": GEOMETRY["pitch_diameter"],
                                                                   "speed": rpm * 2 * math.pi / 60})
            verdicts.append((kind, sim_verdict, meas_verdict))
            print(f"{kind}: done", file=sys.stderr)
    text = ["| record | line | simulated [Hz] | simulated height | measured [Hz] | measured height |",
            "|---|---|---:|---:|---:|---:|"]
    text += [f"| {k} | {label} | {fs:.2f} | {hs:.2f} | {fm:.2f} | {hm:.2f} |" for k, label, fs, hs, fm, hm in rows]
    text += ["", "| record | line | measured / f_s | nominal / f_s (0°, no lag) | preset / f_s |", "|---|---|---:|---:|---:|"]
    text += [f"| {k} | {line} | {m:.4f} | {n:.4f} | {p:.4f} |" for k, line, m, n, p in departures]
    (args.output / "lines.md").write_text("\n".join(text) + "\n")
    diag = ["| record | simulated preset | measured record |", "|---|---|---|"]
    diag += [f"| {k} | {s} | {m} |" for k, s, m in verdicts]
    (args.output / "diagnosis.md").write_text("\n".join(diag) + "\n")
    print("\n".join(text + [""] + diag))
    return 0


if __name__ == "__main__":
    sys.exit(main())
