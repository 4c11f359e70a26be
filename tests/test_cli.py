"""The `landing-gear` CLI: JSON keys, errors, study and report outputs match the API."""

import csv
import json
import subprocess
import sys

import pytest

from sim import Bump, Model, simulate
from sim.cli import main

QuarterParams = Model("passive").params_class

METRIC_KEYS = {"body_mode_natural_frequency_rad_s", "body_mode_damping_ratio", "settling_time_s",
               "peak_body_displacement_m", "peak_body_acceleration_m_s2", "peak_stroke_m",
               "rms_body_acceleration_m_s2"}


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "sim.cli", *args], capture_output=True, text=True)


def test_simulate_json_has_exactly_the_metric_keys_and_matches_api():
    res = run_cli("simulate", "--json")
    assert res.returncode == 0, res.stderr
    data = json.loads(res.stdout)
    assert set(data["metrics"]) == METRIC_KEYS
    api = simulate().metrics().to_dict()
    for k, v in api.items():
        assert data["metrics"][k] == pytest.approx(v, rel=1e-12), k


def test_simulate_set_and_bump_options(capsys):
    assert main(["simulate", "--json", "--set", "k1=162289.3", "--bump-height", "0.1", "--t-end", "4"]) == 0
    data = json.loads(capsys.readouterr().out)
    want = simulate("passive", QuarterParams(k1=162289.3), Bump(height=0.1), t_end=4.0).metrics()
    assert data["metrics"]["peak_body_displacement_m"] == pytest.approx(want.peak_body_displacement_m, rel=1e-12)
    assert data["parameters"]["k1"] == 162289.3


@pytest.mark.parametrize("args,match", [
    (["--set", "k9=1"], "unknown parameter 'k9'"),
    (["--set", "k1"], "--set expects NAME=VALUE"),
    (["--set", "k1=abc"], "needs a number"),
    (["--set", "m1=-5"], "m1 must be > 0 kg, got -5.0"),
    (["--bump-height", "-1"], "bump height must be > 0 m"),
    (["--t-end", "0"], "t_end must be > 0 s"),
])
def test_simulate_errors_exit_non_zero_with_message(args, match):
    res = run_cli("simulate", *args)
    assert res.returncode == 1
    assert match in res.stderr, res.stderr


def test_simulate_writes_csv_and_plot(tmp_path):
    assert main(["simulate", "--csv", str(tmp_path / "r.csv"), "--plot", str(tmp_path / "r.png")]) == 0
    rows = list(csv.reader(open(tmp_path / "r.csv")))
    assert rows[0][0] == "t [s]" and "body_acceleration [m/s^2]" in rows[0]
    assert len(rows) == 5002
    assert (tmp_path / "r.png").stat().st_size > 10_000


def test_report_writes_tables_and_six_figures_matching_simulate(tmp_path):
    out = tmp_path / "report"
    res = run_cli("report", "--out", str(out), "--only", "parametric")
    assert res.returncode == 0, res.stderr
    for n in ("3_6", "3_7", "3_8", "3_9", "3_10", "3_11"):
        assert (out / f"figure_{n}.png").stat().st_size > 10_000, n
    base = QuarterParams()
    for number, name in (("3_3", "m2"), ("3_4", "k1"), ("3_5", "c1")):
        rows = {r[0]: r[1:] for r in csv.reader(open(out / f"table_{number}.csv"))}
        for i, f in enumerate((0.5, 1.0, 2.0)):
            m = simulate("passive", base.replace(**{name: f * getattr(base, name)})).metrics().to_dict()
            for key in ("body_mode_natural_frequency_rad_s", "peak_body_displacement_m",
                        "peak_body_acceleration_m_s2", "settling_time_s"):
                cell = rows[key][i]
                if m[key] is None:
                    assert cell == "", (number, key, i)
                else:
                    assert float(cell) == m[key], (number, key, i, cell, m[key])
        md = (out / f"table_{number}.md").read_text()
        assert f"Table {number.replace('_', '.')}" in md
    text = (out / "README.md").read_text()
    assert "Table 3.3" in text and "figure_3_11.png" in text


def test_help_for_every_command():
    for cmd in ("simulate", "study", "report", "regenerate"):
        res = run_cli(cmd, "--help")
        assert res.returncode == 0 and "usage: landing-gear" in res.stdout, cmd
