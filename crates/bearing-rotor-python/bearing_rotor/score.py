"""Scoring the envelope diagnosis on a dataset of :mod:`bearing_rotor.sweep`.

::

    python -m bearing_rotor.score DATASET [--signal resonator1.ay] [--workers N] [--scheduler ADDRESS] -o REPORT/

or ``bearing_rotor.score.score("target/diagnosis", "target/diagnosis-report", workers=2)``.

Every done case is diagnosed with :func:`bearing_rotor.diagnose` on the Dask
cluster (a LocalCluster by default, or ``--scheduler``), with the case's
scenario rebuilt from ``dataset.json``'s sweep file and the case's values.
The diagnosis simulates a defect-free baseline of the same machine and
length for every case: scoring costs about one more simulation per case.

The signal: by default the resonator of the defective bearing
(``resonator1.ay`` for bearing 1, ``resonator2.ay`` for bearing 2,
``resonator1.ay`` for no defect or both bearings); ``signal=`` forces one.

Labels against the diagnosis's words: ``defect`` none / outer / inner / ball as
they are (cases labelled ``several`` are diagnosed and listed apart, not
scored); ``load`` weight-dominant or external-load-dominant -> stationary,
unbalance-dominant -> rotating (``unloaded`` cases are not scored for the
load). A case whose diagnosis raises (a record too short, a signal the file
lacks) is scored as ``refused`` with the reason: a wrong answer, not a
dropped case.

Writes ``REPORT/report.md``, ``REPORT/scores.parquet`` (one row per done
case: labels, expected and predicted defect and load, correct or not, the
evidence numbers) and PNG figures: the confusion matrices of defect and
load, and accuracy against speed, defect depth, noise level and slip.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import sys
import time
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import bearing_rotor

from . import dataset as _dataset
from ._sweep import cluster, require, tasks
from ._sweep.cluster import ClusterError

__all__ = ["score", "ScoreSummary", "expected_load", "default_signal", "main", "DEFECTS", "LOADS"]

DEFECTS = ("none", "outer", "inner", "ball")
#: The defect words that name a defect (all but "none").
DEFECT_KINDS = DEFECTS[1:]
LOADS = ("stationary", "rotating")
LOAD_WORDS = {"weight-dominant": "stationary", "external-load-dominant": "stationary", "unbalance-dominant": "rotating"}

#: The evidence numbers of a diagnosis report kept in scores.parquet.
EVIDENCE = (
    ("excess_band_energy_db", ("evidence", "excess_band_energy_db")),
    ("band_kurtosis", ("evidence", "band_kurtosis")),
    ("band_energy_fraction", ("evidence", "band_energy_fraction")),
    ("outer_first_sideband_ratio", ("evidence", "outer", "first_sideband_ratio")),
    ("inner_first_sideband_ratio", ("evidence", "inner", "first_sideband_ratio")),
    ("inner_second_sideband_ratio", ("evidence", "inner", "second_sideband_ratio")),
    ("outer_labelled_total", ("evidence", "outer", "labelled_total")),
    ("inner_labelled_total", ("evidence", "inner", "labelled_total")),
    ("outer_line_excess_db", ("evidence", "outer", "line_excess_db")),
    ("inner_line_excess_db", ("evidence", "inner", "line_excess_db")),
    ("band_low_hz", ("band", "low_hz")),
    ("band_high_hz", ("band", "high_hz")),
    ("skipped_s", ("analysed", "skipped_s")),
    ("analysed_s", ("analysed", "duration_s")),
)

#: Manifest columns copied into scores.parquet.
CONTEXT = ("defect", "bearing", "depth", "load", "unbalance_ratio", "shaft.speed", "noise.acceleration", "bearing.slip")


#: A defect whose signature (the mean square of the record minus its
#: defect-free twin, over the twin's, :func:`bearing_rotor._sweep.tasks.signature_db`)
#: is below this [dB] changed the signal by rounding only: it never met a
#: loaded ball (e.g. an inner defect on the unloaded side of a load zone
#: that turns with it), so no method can see it. On sweeps/diagnosis.json
#: such cases lie at -167 to -94 dB and every other defect at -56 dB or
#: more.
SILENT_DB = -80.0


class ScoreError(RuntimeError):
    """Nothing to score, or the report cannot be written."""


def expected_load(load_label: str) -> Optional[str]:
    """The diagnosis's word for a load label (None: not scored)."""
    return LOAD_WORDS.get(load_label)


def default_signal(bearing_label: str) -> str:
    """The signal read for a case: the defective bearing's resonator."""
    return "resonator2.ay" if bearing_label == "2" else "resonator1.ay"


@dataclasses.dataclass
class ScoreSummary:
    """What a scoring did.

    Attributes:
        report: the report folder. cases: done cases diagnosed.
        scored: cases with a scored defect label (none/outer/inner/ball);
        refused: cases the diagnosis refused; several: cases with several
            defects (listed apart).
        defect_accuracy, load_accuracy, accuracy (both right): over the
            scored cases, refused ones counting as wrong.
        confusion_defect, confusion_load: pandas DataFrames (rows: label,
            columns: diagnosis).
        silent: defect cases whose defect never changed the signal beyond
            rounding (``SILENT_DB``): no method can see them.
        false_none_rate: defect cases diagnosed "none", over the defect
            cases; audible_false_none_rate: the same without the silent ones.
        false_defect_rate: defect-free cases diagnosed with a defect, over
            the defect-free cases.
        confusion_defect_audible, audible_defect_accuracy: the defect
            confusion matrix and accuracy without the silent cases.
        wall_time_s: this call's wall time [s].
    """

    report: str
    cases: int
    scored: int
    refused: int
    several: int
    defect_accuracy: float
    load_accuracy: float
    accuracy: float
    confusion_defect: Any
    confusion_load: Any
    wall_time_s: float
    silent: int = 0
    false_none_rate: float = math.nan
    audible_false_none_rate: float = math.nan
    false_defect_rate: float = math.nan
    audible_defect_accuracy: float = math.nan
    confusion_defect_audible: Any = None

    def __str__(self) -> str:
        return (f"{self.cases} cases diagnosed ({self.refused} refused, {self.several} with several defects apart): "
                f"defect {self.defect_accuracy:.1%}, load {self.load_accuracy:.1%}, both {self.accuracy:.1%} right; "
                f"{_rates_line(self)}; "
                f"{self.wall_time_s:.1f} s -> {self.report}")


def _share(x: float, none: str) -> str:
    """A rate as a percentage, or why there is none (no case to count)."""
    return f"n/a ({none})" if x != x else f"{x:.1%}"


def _rate(x: float, none: str) -> str:
    """A rate in bold for the report, or why there is none."""
    return f"n/a ({none})" if x != x else f"**{x:.1%}**"


def _rates_line(s: ScoreSummary) -> str:
    """The false-none and false-defect rates in one line; a rate without
    cases to count (no defect-free case in the sweep, say) is named so, not
    printed as nan%."""
    return (f"false none {_share(s.false_none_rate, 'no defect case')} "
            f"({_share(s.audible_false_none_rate, 'no audible defect case')} without the {s.silent} silent defects), "
            f"false defect {_share(s.false_defect_rate, 'no defect-free case')}")


def _dig(report: Dict[str, Any], path: Tuple[str, ...]) -> float:
    value: Any = report
    for key in path:
        if not isinstance(value, dict) or key not in value:
            return math.nan
        value = value[key]
    return float(value) if isinstance(value, (int, float)) else math.nan


def _score_rows(ds, manifest, results: Dict[str, Dict[str, Any]]) -> List[Dict[str, Any]]:
    rows = []
    for _, m in manifest.iterrows():
        r = results[m["case_id"]]
        row: Dict[str, Any] = {"case_id": m["case_id"]}
        row.update((c, m[c]) for c in CONTEXT)
        row["signal"] = r["signal"]
        exp_defect = m["defect"] if m["defect"] in DEFECTS else None
        exp_load = expected_load(m["load"])
        row["expected_defect"], row["expected_load"] = exp_defect, exp_load
        report: Any = r.get("report")
        if r["status"] == "scored":
            row["predicted_defect"], row["predicted_load"] = report["defect"], report["load"]
            row["grounds"] = report.get("grounds")
        else:
            row["predicted_defect"] = row["predicted_load"] = "refused"
            row["grounds"] = None
        row["status"] = "several" if m["defect"] == "several" else r["status"]
        row["reason"] = r.get("reason")
        row["defect_correct"] = None if exp_defect is None else row["predicted_defect"] == exp_defect
        row["load_correct"] = None if exp_load is None else row["predicted_load"] == exp_load
        row["correct"] = (None if row["defect_correct"] is None or row["load_correct"] is None
                          else bool(row["defect_correct"] and row["load_correct"]))
        for name, path in EVIDENCE:
            row[name] = _dig(report, path) if report else math.nan
        signature = r.get("signature_db")
        row["signature_db"] = math.nan if signature is None else float(signature)
        row["silent"] = bool(exp_defect not in (None, "none") and signature is not None and signature < SILENT_DB)
        row["score_time_s"] = r.get("score_time_s", math.nan)
        rows.append(row)
    return rows


def _confusion(frame, label: str, predicted: str, labels: Sequence[str]):
    import pandas as pd

    columns = [*labels, "refused"]
    table = pd.DataFrame(0, index=list(labels), columns=columns)
    for a, b in zip(frame[label], frame[predicted]):
        if a in table.index:
            table.loc[a, b if b in columns else "refused"] += 1
    table.index.name = "label \\ diagnosis"
    return table


def _markdown(table) -> str:
    head = "| " + " | ".join([table.index.name or "", *map(str, table.columns)]) + " |"
    rule = "|---|" + "---:|" * len(table.columns)
    body = ["| " + " | ".join([str(i), *(str(v) for v in row)]) + " |" for i, row in zip(table.index, table.values)]
    return "\n".join([head, rule, *body])


def _bins(values, log_ok: bool = True):
    """Group labels for a factor: its values if few, else about 6 bins."""
    import numpy as np
    import pandas as pd

    x = pd.Series(values, dtype="float64")
    unique = np.unique(x.dropna())
    if len(unique) <= 8:
        return x.map(lambda v: f"{v:g}"), [f"{v:g}" for v in unique]
    zero = x == 0
    positive = x[x > 0]
    if log_ok and len(positive) and positive.max() / positive.min() > 20:
        edges = np.geomspace(positive.min(), positive.max(), 7)
    else:
        lo = positive.min() if zero.any() and len(positive) else x.min()
        edges = np.linspace(lo, x.max(), 7)
    edges[-1] = np.nextafter(edges[-1], np.inf)
    names = [f"{edges[k]:.2g}-{edges[k + 1]:.2g}" for k in range(len(edges) - 1)]
    index = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, len(names) - 1)
    labels = pd.Series([names[k] for k in index], index=x.index)
    order = list(names)
    if zero.any():
        labels[zero] = "0"
        order = ["0", *order]
    return labels, [o for o in order if (labels == o).any()]


def _accuracy_table(frame, factor: str, title: str) -> Tuple[Any, List[str]]:
    import pandas as pd

    groups, order = _bins(frame[factor])
    rows = []
    for g in order:
        part = frame[groups == g]
        d = part["defect_correct"].dropna()
        lo = part["load_correct"].dropna()
        rows.append({title: g, "cases": len(part), "defect": d.mean() if len(d) else math.nan,
                     "load": lo.mean() if len(lo) else math.nan})
    return pd.DataFrame(rows), order


def _plot_confusion(table, title: str, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    values = table.values.astype(float)
    fig, ax = plt.subplots(figsize=(1.3 * len(table.columns) + 1.8, 1.1 * len(table.index) + 1.4), dpi=110)
    shares = values / values.sum(axis=1, keepdims=True).clip(min=1)
    ax.imshow(shares, cmap="Blues", vmin=0, vmax=1)
    for (i, j), v in np.ndenumerate(values):
        ax.text(j, i, f"{int(v)}", ha="center", va="center", color="white" if shares[i, j] > 0.6 else "black")
    ax.set_xticks(range(len(table.columns)), table.columns)
    ax.set_yticks(range(len(table.index)), table.index)
    ax.set_xlabel("diagnosis")
    ax.set_ylabel("label")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _plot_accuracy(table, factor_title: str, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(max(5.0, 0.9 * len(table) + 2), 3.4), dpi=110)
    x = range(len(table))
    ax.plot(x, table["defect"], "o-", label="defect")
    ax.plot(x, table["load"], "s--", label="load")
    for k, n in enumerate(table["cases"]):
        ax.annotate(f"n={n}", (k, 0.02), ha="center", fontsize=8, color="0.4")
    ax.set_xticks(list(x), table[factor_title], rotation=20 if len(table) > 5 else 0)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("accuracy")
    ax.set_xlabel(factor_title)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


FACTORS = (
    ("shaft.speed", "speed [rad/s]", "accuracy_speed.png"),
    ("depth", "defect depth [m]", "accuracy_depth.png"),
    ("noise.acceleration", "noise rms [m/s^2]", "accuracy_noise.png"),
    ("bearing.slip", "cage slip", "accuracy_slip.png"),
)


def _report(ds, frame, report_dir: str, summary: ScoreSummary, signal: Optional[str], where: str) -> str:
    """Writes report.md and the figures; returns the report's text."""
    scored = frame[frame["status"] != "several"]
    lines = [
        "# Diagnosis scored on a sweep",
        "",
        f"Dataset `{_shown_path(ds.path)}` (sweep sha256 `{ds.sha256[:16]}`, {len(ds.manifest)} cases, bearing_rotor {ds.version}, "
        f"model GUID `{ds.guid}`), diagnosed with `bearing_rotor.diagnose` on {where}, "
        f"signal: {('`' + signal + '` for every case') if signal else 'the resonator of the defective bearing (resonator1.ay for none)'}. "
        "Each diagnosis simulates a defect-free baseline of the case (one more simulation per case).",
        "",
        f"* cases diagnosed: {summary.cases} (done in the dataset; {len(ds.manifest) - summary.cases} not done are left out)",
        f"* scored: {len(scored)}; refused by the diagnosis: {summary.refused} (counted wrong); several defects (apart): {summary.several}",
        f"* defect right: **{summary.defect_accuracy:.1%}**, load right: **{summary.load_accuracy:.1%}**, both: **{summary.accuracy:.1%}**",
        f"* false \"none\" (a defect called none): {_rate(summary.false_none_rate, 'no defect case')} of the defect cases; "
        f"{_rate(summary.audible_false_none_rate, 'no audible defect case')} without the {summary.silent} silent ones",
        f"* false defect (a defect-free case called outer, inner or ball): {_rate(summary.false_defect_rate, 'no defect-free case')}",
        f"* defect right without the silent cases: **{summary.audible_defect_accuracy:.1%}**",
        f"* scoring wall time: {summary.wall_time_s:.0f} s",
        "",
        "Labels: defect none / outer / inner / ball from the depths; load weight- or external-load-dominant = stationary, "
        "unbalance-dominant (m_u e_u w^2 above the static load |m_s g + F_ext|) = rotating.",
        "",
        "## Defect",
        "",
        _markdown(summary.confusion_defect),
        "",
        "![defect confusion](confusion_defect.png)",
        "",
        "A defect is *silent* when it changed the signal by rounding only: the record minus its defect-free "
        f"twin has a mean square below {SILENT_DB:g} dB of the twin's (`signature_db` in scores.parquet). It never "
        "met a loaded ball, e.g. an inner defect on the unloaded side of a load zone that turns with it (an "
        "unbalance-dominant load), and no method can see it. Without the silent cases:",
        "",
        _markdown(summary.confusion_defect_audible),
        "",
        "## Load",
        "",
        _markdown(summary.confusion_load),
        "",
        "![load confusion](confusion_load.png)",
        "",
    ]
    for factor, title, png in FACTORS:
        if factor not in scored or scored[factor].isna().all():
            continue
        table, _ = _accuracy_table(scored, factor, title)
        _plot_accuracy(table, title, os.path.join(report_dir, png))
        lines += [f"## Accuracy against {title}", "", "| " + title + " | cases | defect | load |", "|---|---:|---:|---:|"]
        lines += [f"| {r[title]} | {r['cases']} | {_pct(r['defect'])} | {_pct(r['load'])} |" for _, r in table.iterrows()]
        lines += ["", f"![accuracy against {title}]({png})", ""]
    wrong = scored[(scored["correct"] == False) | (scored["status"] == "refused")]  # noqa: E712 -- nullable column
    if len(wrong):
        lines += ["## Wrong or refused cases", "",
                  "| case | defect | bearing | depth [m] | load | speed [rad/s] | noise [m/s^2] | slip | diagnosis | excess [dB] | signature [dB] | reason |",
                  "|---|---|---|---:|---|---:|---:|---:|---|---:|---:|---|"]
        for _, r in wrong.head(60).iterrows():
            diag = f"{r['predicted_defect']} / {r['predicted_load']}"
            lines.append(f"| {r['case_id']} | {r['defect']} | {r['bearing']} | {r['depth']:.3g} | {r['load']} | "
                         f"{r['shaft.speed']:g} | {r['noise.acceleration']:.3g} | {r['bearing.slip']:.3g} | {diag} | "
                         f"{r['excess_band_energy_db']:.1f} | {r['signature_db']:.0f}{' (silent)' if r['silent'] else ''} | "
                         f"{r['reason'] or ''} |")
        if len(wrong) > 60:
            lines.append(f"\n... and {len(wrong) - 60} more (scores.parquet).")
        lines.append("")
    several = frame[frame["status"] == "several"]
    if len(several):
        lines += ["## Several defects (not scored)", "", "| case | bearing | diagnosis |", "|---|---|---|"]
        lines += [f"| {r['case_id']} | {r['bearing']} | {r['predicted_defect']} / {r['predicted_load']} |" for _, r in several.iterrows()]
        lines.append("")
    text = "\n".join(lines)
    with open(os.path.join(report_dir, "report.md"), "w", encoding="utf-8") as f:
        f.write(text)
    return text


def _shown_path(path: str) -> str:
    """``path`` relative to the working directory when it lies below it."""
    relative = os.path.relpath(path)
    return path if relative.startswith("..") else relative


def _pct(x: float) -> str:
    return "–" if x != x else f"{x:.0%}"


def score(
    dataset_dir: Union[str, os.PathLike[str]],
    report_dir: Optional[Union[str, os.PathLike[str]]] = None,
    signal: Optional[str] = None,
    workers: Optional[int] = None,
    scheduler: Any = None,
    progress: bool = True,
) -> ScoreSummary:
    """Diagnoses every done case of a dataset and writes the report.

    Arguments:
        dataset_dir: a dataset folder of :mod:`bearing_rotor.sweep`.
        report_dir: where report.md, scores.parquet and the figures go
            (created; default ``DATASET/report``).
        signal: the output to diagnose in every case (default: the
            defective bearing's resonator, ``resonator1.ay`` /
            ``resonator2.ay``).
        workers, scheduler: the Dask cluster, as for
            :func:`bearing_rotor.sweep.run`.
        progress: a progress bar on stderr (on a terminal).

    Returns:
        A :class:`ScoreSummary` (accuracies, confusion matrices).

    Raises:
        FileNotFoundError: not a dataset. KeyError: ``signal`` is not an
        output of the dataset. ScoreError: no case is done, or the report
        cannot be written. ClusterError: the cluster cannot be reached.
    """
    require("distributed", "pandas", "pyarrow", "tqdm", "matplotlib")
    import pandas as pd
    from tqdm.auto import tqdm

    started = time.perf_counter()
    ds = _dataset.open(dataset_dir)
    outputs = ds.info.get("outputs") or list(bearing_rotor.OUTPUTS)
    if signal is not None and signal not in outputs:
        raise KeyError(f"{signal} is not an output of this dataset (its outputs: {', '.join(outputs)})")
    workers = cluster.check_workers(workers)
    report_dir = os.path.abspath(os.fspath(report_dir) if report_dir is not None else os.path.join(ds.path, "report"))
    done = ds.manifest[ds.manifest["status"] == "done"].reset_index(drop=True)
    if not len(done):
        raise ScoreError(f"nothing to score: no case of {ds.path} is done")
    try:
        os.makedirs(report_dir, exist_ok=True)
    except OSError as e:
        raise ScoreError(f"cannot create the report folder {report_dir}: {e.strerror or e}") from None
    jobs = []
    for _, m in done.iterrows():
        case_id = m["case_id"]
        scenario = ds.scenario(case_id)
        name = signal or default_signal(m["bearing"])
        jobs.append((case_id, (case_id, ds.case_path(case_id), name, 1.0 / float(scenario["output_interval"]), scenario,
                               m["defect"] != "none")))
    results: Dict[str, Dict[str, Any]] = {}
    names = {case_id: args[2] for case_id, args in jobs}
    with cluster.client_for(workers, scheduler) as (client, where):
        bar = tqdm(total=len(jobs), unit="case", file=sys.stderr, disable=None if progress else True,
                   dynamic_ncols=True, desc="score")

        def on_result(case_id: str, value: Any) -> bool:
            if isinstance(value, BaseException):
                value = {"case_id": case_id, "signal": names[case_id], "status": "refused",
                         "reason": f"the task raised {type(value).__name__}: {value}", "report": None}
            results[case_id] = value
            bar.update(1)
            return True

        try:
            cluster.run_tasks(client, tasks.score_case, jobs, on_result, prefix="score")
        finally:
            bar.close()
    frame = pd.DataFrame(_score_rows(ds, done, results))
    scored = frame[frame["status"] != "several"]
    defect_ok = scored["defect_correct"].dropna()
    load_ok = scored["load_correct"].dropna()
    both = scored["correct"].dropna()
    summary = ScoreSummary(
        report=report_dir, cases=len(frame), scored=len(defect_ok), refused=int((frame["status"] == "refused").sum()),
        several=int((frame["status"] == "several").sum()),
        defect_accuracy=float(defect_ok.mean()) if len(defect_ok) else math.nan,
        load_accuracy=float(load_ok.mean()) if len(load_ok) else math.nan,
        accuracy=float(both.mean()) if len(both) else math.nan,
        confusion_defect=_confusion(scored, "expected_defect", "predicted_defect", DEFECTS),
        confusion_load=_confusion(scored, "expected_load", "predicted_load", LOADS),
        wall_time_s=0.0,
    )
    _rates(summary, scored)
    try:
        for column in ("defect_correct", "load_correct", "correct"):
            frame[column] = frame[column].astype("boolean")
        frame.to_parquet(os.path.join(report_dir, "scores.parquet"), index=False)
        _plot_confusion(summary.confusion_defect, "defect", os.path.join(report_dir, "confusion_defect.png"))
        _plot_confusion(summary.confusion_load, "load", os.path.join(report_dir, "confusion_load.png"))
        summary.wall_time_s = time.perf_counter() - started
        _report(ds, frame, report_dir, summary, signal, where)
    except OSError as e:
        raise ScoreError(f"cannot write the report in {report_dir}: {e.strerror or e}") from None
    return summary


def _rates(summary: ScoreSummary, scored) -> None:
    """Fills the false-"none" and false-defect rates and the figures without
    the silent cases."""
    defects = scored[scored["expected_defect"].isin(DEFECT_KINDS)]
    healthy = scored[scored["expected_defect"] == "none"]
    audible = scored[~scored["silent"]]
    audible_defects = defects[~defects["silent"]]
    summary.silent = int(defects["silent"].sum())
    share = lambda part, whole: float(len(part)) / len(whole) if len(whole) else math.nan  # noqa: E731
    summary.false_none_rate = share(defects[defects["predicted_defect"] == "none"], defects)
    summary.audible_false_none_rate = share(audible_defects[audible_defects["predicted_defect"] == "none"], audible_defects)
    summary.false_defect_rate = share(healthy[healthy["predicted_defect"].isin(DEFECT_KINDS)], healthy)
    ok = audible["defect_correct"].dropna()
    summary.audible_defect_accuracy = float(ok.mean()) if len(ok) else math.nan
    summary.confusion_defect_audible = _confusion(audible, "expected_defect", "predicted_defect", DEFECTS)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m bearing_rotor.score",
        description="Diagnoses every done case of a sweep's dataset with bearing_rotor.diagnose (on a Dask "
                    "cluster; each diagnosis simulates a defect-free baseline: one more simulation per case) and "
                    "scores it against the labels: REPORT/report.md, REPORT/scores.parquet and PNG figures "
                    "(confusion matrices of defect and load, accuracy against speed, depth, noise and slip).",
        epilog="Exit status: 0 done, 1 runtime failure (nothing to score, unwritable report, unreachable "
               "cluster), 2 bad usage (no such dataset, unknown signal).",
    )
    parser.add_argument("dataset", metavar="DATASET", help="a dataset folder made by python -m bearing_rotor.sweep")
    parser.add_argument("-o", "--output", metavar="REPORT", help="the report folder (default: DATASET/report)")
    parser.add_argument("--signal", metavar="NAME",
                        help="the output to diagnose in every case (default: resonator1.ay for bearing 1 or no "
                             "defect, resonator2.ay for a defect on bearing 2)")
    cluster.add_arguments(parser, "DATASET")
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    """The command line; returns the exit status."""
    parser = _parser()
    args = parser.parse_args(argv)
    prog = "bearing_rotor.score"
    cluster.check_arguments(parser, args)
    if args.signal is not None and args.signal not in bearing_rotor.OUTPUTS:
        parser.error(f"--signal {args.signal}: not an output (the outputs are {', '.join(bearing_rotor.OUTPUTS)})")
    try:
        summary = score(args.dataset, args.output, signal=args.signal, workers=args.workers,
                        scheduler=args.scheduler, progress=not args.no_progress)
    except (FileNotFoundError, KeyError) as e:
        print(f"{prog}: error: {e.args[0] if isinstance(e, KeyError) and e.args else e}", file=sys.stderr)
        return 2
    except (ScoreError, ClusterError, ImportError) as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    print(f"{prog}: {summary}")
    print("defect (rows: label, columns: diagnosis):")
    print(summary.confusion_defect.to_string())
    print(_rates_line(summary))
    print("load:")
    print(summary.confusion_load.to_string())
    return 0


if __name__ == "__main__":
    sys.exit(main())
