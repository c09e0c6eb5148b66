"""Scoring the diagnosis on a small dataset (a real LocalCluster): the
labels against the diagnosis, the signal of the defective bearing, refused
and several-defect cases, the report and its figures, the command line."""

import subprocess
import sys

import pytest

from bearing_rotor import score, sweep

LOAD_ZONE = 4.812388980384689
#: 0.7 s at 50 kHz: at 300 rad/s the diagnosis needs 0.5 s + 4/f_s = 0.58 s;
#: the 20 rad/s case (0.5 s + 1.26 s) is too short and refused.
SPEC = {
    "base": {"parameters": {"unbalance.mass": 0, "bearing1.outer.depth": 0, "bearing2.outer.angle": LOAD_ZONE},
             "stop_time": 0.7, "output_interval": 2e-5},
    "grid": [
        {"shaft.speed": [300], "bearing1.outer.depth": [1e-3]},
        {"shaft.speed": [300], "bearing1.inner.depth": [1e-3]},
        {"shaft.speed": [300], "bearing2.outer.depth": [1e-3]},
        {"shaft.speed": [300, 20], "bearing1.outer.depth": [0]},
        {"shaft.speed": [300], "bearing1.outer.depth": [1e-3], "bearing2.inner.depth": [1e-3]},
        # An inner defect 137 degrees from the centre of a load zone that
        # turns with it (unbalance 14 x the static load): never loaded.
        {"shaft.speed": [300], "bearing1.inner.depth": [1e-4], "bearing1.inner.angle": [3.8910206117157093],
         "unbalance.mass": [0.01962], "unbalance.eccentricity": [0.5], "load.Fy": [-33.240196126763465]},
    ],
    "outputs": ["resonator1.ay", "resonator2.ay"],
}


@pytest.fixture(scope="module")
def dataset(cluster, tmp_path_factory):
    folder = tmp_path_factory.mktemp("score") / "ds"
    summary = sweep.run(SPEC, folder, scheduler=cluster.scheduler_address, progress=False)
    assert summary.done == 7
    return folder


@pytest.fixture(scope="module")
def scored(cluster, dataset, tmp_path_factory):
    report = tmp_path_factory.mktemp("report")
    return report, score.score(dataset, report, scheduler=cluster, progress=False)


def test_the_scores(scored):
    import pandas as pd

    report, summary = scored
    frame = pd.read_parquet(report / "scores.parquet")
    rows = frame.set_index("case_id")
    assert list(rows.index) == [f"c00000{i}" for i in range(7)]
    # c000000 outer b1, c000001 inner b1, c000002 outer b2, c000003 none 300 rad/s, c000004 none 20 rad/s,
    # c000005 several, c000006 a silent inner defect under a rotating load
    assert list(rows["signal"]) == ["resonator1.ay", "resonator1.ay", "resonator2.ay"] + ["resonator1.ay"] * 4
    assert list(rows["expected_defect"][:5]) == ["outer", "inner", "outer", "none", "none"]
    assert list(rows["predicted_defect"][:4]) == ["outer", "inner", "outer", "none"]
    assert set(rows["expected_load"].iloc[:6]) == {"stationary"} and list(rows["predicted_load"][:4]) == ["stationary"] * 4
    assert list(rows["status"]) == ["scored"] * 4 + ["refused", "several", "scored"]
    silent = rows.loc["c000006"]
    assert silent["expected_defect"] == "inner" and silent["expected_load"] == "rotating"
    assert silent["predicted_defect"] == "none" and silent["silent"] and silent["signature_db"] < score.SILENT_DB
    assert (rows["signature_db"].iloc[:3] > -60).all() and rows["signature_db"].iloc[3:5].isna().all()
    assert not rows["silent"].iloc[:6].any()
    assert list(rows["grounds"].iloc[:3]) == ["band energy and family lines"] * 3 and pd.isna(rows["grounds"].iloc[3])
    refused = rows.loc["c000004"]
    assert refused["predicted_defect"] == "refused" and not refused["defect_correct"]
    assert "simulate or measure longer" in refused["reason"]
    assert rows.loc["c000000", "excess_band_energy_db"] > 10 and rows.loc["c000003", "excess_band_energy_db"] < 10
    assert 8000 <= rows.loc["c000000", "band_low_hz"] < rows.loc["c000000", "band_high_hz"] <= 25000
    assert rows.loc["c000005", "predicted_defect"] in ("outer", "inner", "none")  # diagnosed, not scored
    assert (summary.cases, summary.scored, summary.refused, summary.several, summary.silent) == (7, 6, 1, 1, 1)
    assert summary.defect_accuracy == pytest.approx(4 / 6) and summary.audible_defect_accuracy == pytest.approx(4 / 5)
    # Four defect cases, the silent one called none; two defect-free, neither called a defect.
    assert summary.false_none_rate == pytest.approx(1 / 4) and summary.audible_false_none_rate == 0.0
    assert summary.false_defect_rate == 0.0
    defect = summary.confusion_defect
    assert list(defect.columns) == ["none", "outer", "inner", "ball", "refused"]
    assert list(defect.index) == ["none", "outer", "inner", "ball"]
    assert defect.loc["none"].tolist() == [1, 0, 0, 0, 1] and defect.loc["outer", "outer"] == 2
    assert defect.loc["inner"].tolist() == [1, 0, 1, 0, 0] and defect.loc["ball"].tolist() == [0, 0, 0, 0, 0]
    assert summary.confusion_defect_audible.loc["inner"].tolist() == [0, 0, 1, 0, 0]
    assert summary.confusion_load.loc["stationary"].tolist() == [4, 0, 1]


def test_the_report_and_figures(scored):
    report, summary = scored
    text = (report / "report.md").read_text()
    assert "| label \\ diagnosis | none | outer | inner | ball | refused |" in text
    assert "| none | 1 | 0 | 0 | 0 | 1 |" in text and "## Several defects (not scored)" in text
    assert "false \"none\"" in text and "silent" in text and "(silent)" in text
    assert "one more simulation per case" in text and "c000004" in text
    for png in ("confusion_defect", "confusion_load", "accuracy_speed", "accuracy_depth", "accuracy_noise", "accuracy_slip"):
        assert (report / f"{png}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", png
        assert f"({png}.png)" in text


def test_a_forced_signal(cluster, dataset, tmp_path):
    summary = score.score(dataset, tmp_path, signal="resonator1.ay", scheduler=cluster.scheduler_address, progress=False)
    import pandas as pd

    frame = pd.read_parquet(tmp_path / "scores.parquet")
    assert set(frame["signal"]) == {"resonator1.ay"} and summary.cases == 7
    with pytest.raises(KeyError, match="rotor.x is not an output of this dataset"):
        score.score(dataset, tmp_path, signal="rotor.x", progress=False)


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "bearing_rotor.score", *map(str, args)],
                          capture_output=True, text=True, timeout=300)


def test_the_command_line(cluster, dataset, tmp_path):
    run = run_cli(dataset, "-o", tmp_path / "r", "--scheduler", cluster.scheduler_address)
    assert run.returncode == 0, run.stderr
    assert "7 cases diagnosed (1 refused, 1 with several defects apart)" in run.stdout
    assert "false none 25.0% (0.0% without the 1 silent defects), false defect 0.0%" in run.stdout
    assert (tmp_path / "r" / "report.md").exists()
    missing = run_cli(tmp_path / "nothing", "-o", tmp_path / "r2")
    assert missing.returncode == 2 and missing.stderr.strip() == f"bearing_rotor.score: error: {tmp_path / 'nothing'}: no such dataset folder"
    bad = run_cli(dataset, "--signal", "resonator3.ay")
    assert bad.returncode == 2 and "not an output" in bad.stderr and "Traceback" not in bad.stderr
    help_text = run_cli("--help").stdout
    for option in ("DATASET", "-o REPORT", "--signal NAME", "--workers N", "--scheduler ADDRESS", "--no-progress", "baseline"):
        assert option in help_text, option
    assert score.score.__doc__ and "Arguments:" in score.score.__doc__


def test_rates_without_cases_to_count_say_so():
    """A sweep without defect-free cases has no false-defect rate: the
    line names why instead of printing nan%."""
    import math

    summary = score.ScoreSummary(report="r", cases=1, scored=1, refused=0, several=0, defect_accuracy=1.0,
                                 load_accuracy=1.0, accuracy=1.0, confusion_defect=None, confusion_load=None,
                                 wall_time_s=0.0, false_none_rate=0.0, audible_false_none_rate=0.0)
    assert math.isnan(summary.false_defect_rate)
    line = score._rates_line(summary)
    assert "nan" not in line and "false defect n/a (no defect-free case)" in line
    assert "nan" not in str(summary)


def test_a_ball_verdict_is_scored_in_the_ball_column():
    """The diagnosis's ``ball`` verdict (once it gives one) lands in its own
    row and column of the 4 x 4 matrix."""
    import pandas as pd

    frame = pd.DataFrame({"expected_defect": ["ball", "ball", "none", "outer"],
                          "predicted_defect": ["ball", "outer", "ball", "outer"]})
    table = score._confusion(frame, "expected_defect", "predicted_defect", score.DEFECTS)
    assert table.loc["ball"].tolist() == [0, 1, 0, 1, 0]
    assert table.loc["none"].tolist() == [0, 0, 0, 1, 0]
    assert table.loc["outer", "outer"] == 1
