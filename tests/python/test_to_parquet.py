"""scripts/to-parquet: every CSV of an output folder becomes a Parquet file with the same rows and
columns, numbers read back to the same doubles (nan included), text as text, and instances get
their stable count; a folder that is not a run's output is refused with exit 2."""
import csv
import math
import os
import subprocess
import sys

import pyarrow.parquet as pq

import cdpr_dgp

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "to-parquet")
CONFIGS = os.path.join(HERE, "..", "..", "configs")


def same(csv_value, value):
    if value is None:  # an empty number (branches.csv's stays without a link)
        return csv_value == ""
    if isinstance(value, float):
        x = float(csv_value)
        return (math.isnan(x) and math.isnan(value)) or x == value
    if isinstance(value, int):
        return int(csv_value) == value
    return csv_value == value


def test_a_path_with_slack_cables_converts_file_by_file(tmp_path):
    with open(os.path.join(CONFIGS, "example2_path.yaml"), encoding="utf-8") as f:
        text = f.read()
    head, rest = text.split("    path:", 1)
    config = tmp_path / "short.yaml"
    config.write_text(head + "    path: [[7.5, 10.0, 9.5], [7.52, 10.0, 9.5]]\n" + rest[rest.index("search:"):]
                      + "  slack_cables: true\n")
    run = tmp_path / "run"
    cdpr_dgp.solve(cdpr_dgp.load_config(str(config))).save(run)
    r = subprocess.run([sys.executable, SCRIPT, str(run)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    written = sorted(os.listdir(run / "parquet"))
    assert written == ["branches.parquet", "families.parquet", "instances.parquet", "solutions.parquet"]
    for name in written:
        table = pq.read_table(run / "parquet" / name).to_pylist()
        with open(run / name.replace(".parquet", ".csv"), newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        assert len(table) == len(rows) > 0
        for got, want in zip(table, rows):
            for column, csv_value in want.items():
                assert same(csv_value, got[column]), (name, column, csv_value, got[column])
    solutions = pq.read_table(run / "parquet" / "solutions.parquet").to_pylist()
    assert any(math.isnan(s["eig4"]) for s in solutions)  # all-taut solutions have three eigenvalues
    for inst in pq.read_table(run / "parquet" / "instances.parquet").to_pylist():
        assert inst["stable"] == sum(s["instance"] == inst["instance"] and s["stability"] == "stable" for s in solutions)


def test_a_folder_that_is_not_a_run_is_refused(tmp_path):
    r = subprocess.run([sys.executable, SCRIPT, str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stderr.startswith("to-parquet: error: ") and len(r.stderr.strip().splitlines()) == 1
