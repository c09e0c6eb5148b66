"""Result.to_parquet writes what pyarrow reads back exactly, with the
scenario and the GUID in the metadata; Result.to_pandas gives a DataFrame."""

import json
import sys

import numpy as np
import pytest

import bearing_rotor
from conftest import bits


def test_pyarrow_reads_to_parquet_exactly_with_the_metadata(weight_outer_short_result, tmp_path):
    import pyarrow.parquet as pq

    result = weight_outer_short_result
    path = tmp_path / "result.parquet"
    result.to_parquet(path)
    assert not (tmp_path / "result.parquet.partial").exists()
    table = pq.read_table(path)
    assert table.column_names == ["time", *result.outputs]
    assert table.num_rows == len(result)
    assert np.array_equal(bits(table.column("time").to_numpy()), bits(result.time))
    for name in result.outputs:
        assert np.array_equal(bits(table.column(name).to_numpy()), bits(result[name])), name
    metadata = {k.decode(): v.decode() for k, v in pq.read_schema(path).metadata.items()}
    assert metadata["bearing_rotor.guid"] == bearing_rotor.GUID == result.guid
    assert metadata["bearing_rotor.version"] == bearing_rotor.__version__
    assert metadata["bearing_rotor.scenario"] == result.scenario_json
    assert json.loads(metadata["bearing_rotor.scenario"]) == result.scenario


def test_to_parquet_of_chosen_outputs_and_a_path_string(tmp_path):
    import pyarrow.parquet as pq

    scenario = {"stop_time": 0.01, "output_interval": 1e-4}
    result = bearing_rotor.simulate(scenario, outputs=["rotor.y", "resonator1.ay"])
    path = str(tmp_path / "two.parquet")
    result.to_parquet(path)
    assert pq.read_table(path).column_names == ["time", "rotor.y", "resonator1.ay"]
    assert json.loads(pq.read_schema(path).metadata[b"bearing_rotor.scenario"]) == scenario


def test_to_parquet_into_a_missing_folder_is_an_oserror(weight_outer_short_result, tmp_path):
    with pytest.raises(OSError, match="cannot create"):
        weight_outer_short_result.to_parquet(tmp_path / "no" / "such" / "dir.parquet")


def test_to_pandas(weight_outer_short_result):
    result = weight_outer_short_result
    frame = result.to_pandas()
    assert list(frame.columns) == ["time", *result.outputs]
    assert len(frame) == len(result)
    assert np.array_equal(bits(frame["time"].to_numpy()), bits(result.time))
    for name in result.outputs:
        assert np.array_equal(bits(frame[name].to_numpy()), bits(result[name])), name


def test_to_pandas_without_pandas_says_what_to_install(weight_outer_short_result, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # `import pandas` raises ImportError
    with pytest.raises(ImportError, match=r"pip install bearing-rotor\[pandas\]"):
        weight_outer_short_result.to_pandas()
