"""bearing_rotor.simulate gives the CLI's numbers bit for bit: its CSV (every
number printed so that it parses back to the same f64) and its Parquet file."""

import subprocess

import numpy as np

import bearing_rotor
from conftest import bits


def read_cli_csv(path):
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    rows = [[float(x) for x in line.split(",")] for line in lines[1:]]
    table = np.array(rows, dtype=np.float64)
    return header, table


def test_every_column_equals_the_cli_csv_bit_for_bit(cli, weight_outer_short_file, weight_outer_short_result, tmp_path):
    csv = tmp_path / "cli.csv"
    subprocess.run([cli, "simulate", str(weight_outer_short_file), "-o", str(csv)], check=True)
    header, table = read_cli_csv(csv)
    result = weight_outer_short_result
    assert header == ["time", *bearing_rotor.OUTPUTS]
    assert result.outputs == bearing_rotor.OUTPUTS
    assert table.shape == (len(result), len(header))
    assert np.array_equal(bits(table[:, 0]), bits(result.time)), "time"
    for k, name in enumerate(header[1:], start=1):
        assert np.array_equal(bits(table[:, k]), bits(result[name])), name


def test_every_column_equals_the_cli_parquet_bit_for_bit(cli, weight_outer_short_file, weight_outer_short_result, tmp_path):
    import pyarrow.parquet as pq

    out = tmp_path / "cli.parquet"
    run = subprocess.run(
        [cli, "simulate", str(weight_outer_short_file), "-o", str(out)], capture_output=True, text=True
    )
    assert run.returncode == 0, run.stderr
    assert out.read_bytes()[:4] == b"PAR1"  # .parquet: Parquet, not CSV under that name
    table = pq.read_table(out)
    result = weight_outer_short_result
    assert table.column_names == ["time", *result.outputs]
    assert np.array_equal(bits(table.column("time").to_numpy()), bits(result.time))
    for name in result.outputs:
        assert np.array_equal(bits(table.column(name).to_numpy()), bits(result[name])), name
    # Same writer, same metadata: the scenario file's text, the GUID, the version.
    ours = tmp_path / "ours.parquet"
    result.to_parquet(ours)
    assert pq.read_schema(ours).metadata == pq.read_schema(out).metadata
