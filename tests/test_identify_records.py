"""Drop-test records and parameter files (issue 36): units by gearunits, bounded reads, typed errors, nothing written.

Every bad record (empty, one row, NaN, decreasing time, unknown unit, a FIFO, a directory) is a
:class:`~sim.identification.records.RecordError` naming the file, and ``landing-gear fit`` on it exits 1
with that message and writes none of its outputs.  Parameter files round-trip, convert units,
refuse other models and unknown names, and reach ``simulate``, ``drop``, ``cases`` and
``montecarlo`` through ``--param-file`` (``--set`` on top).
"""

from __future__ import annotations

import json
import os
import re

import numpy as np
import pytest

from sim.cli import main
from sim.errors import InputError, ParameterError, UnknownParameterError
from sim.identification.records import Record, RecordError, read_record, read_record_csv, write_record_csv
from sim.io.param_file import read_param_file, write_param_file

GOOD = "time [ms],stroke [mm],tyre_force [kN]\n0,0,0\n1,1.5,12\n2,3.0,20\n"


def _write(folder, name, text, conditions=None):
    path = folder / name
    path.write_text(text)
    if conditions is not None:
        (folder / "RECORD.json").write_text(json.dumps(conditions))
    return path


def test_units_in_the_header_are_converted_by_gearunits(tmp_path):
    path = _write(tmp_path, "r.csv", GOOD + "3,4.5,25\n", {"sink_speed_m_s": "10 ft/s", "lift_ratio": 0.9, "mass_kg": "9 t"})
    r = read_record(path)
    assert np.allclose(r.t, [0, 1e-3, 2e-3, 3e-3])
    assert np.allclose(r.channels["stroke"], [0, 1.5e-3, 3e-3, 4.5e-3])
    assert np.allclose(r.channels["tyre_force"], [0, 12e3, 20e3, 25e3])
    assert r.sink_speed == pytest.approx(3.048) and r.lift_ratio == 0.9 and r.mass == pytest.approx(9000.0)
    assert r.conditions() == {"m1": pytest.approx(9000.0), "lam": 0.9}


def test_accelerations_time_s_and_si_columns(tmp_path):
    path = _write(tmp_path, "r.csv", "time_s;body_acceleration [g_0];wheel_acceleration\n0;1;2\n0.001;0.5;3\n",
                  {"sink_speed_m_s": 3.05})
    t, ch = read_record_csv(path)
    assert np.allclose(t, [0, 1e-3]) and np.allclose(ch["body_acceleration"], [9.80665, 4.903325])
    assert np.allclose(ch["wheel_acceleration"], [2, 3])


def test_conditions_per_file_and_the_pin_table(tmp_path):
    (tmp_path / "pin.csv").write_text("stroke [mm],pin area [mm^2]\n0,0\n400,100\n")
    cond = {"records": {"a.csv": {"sink_speed_m_s": 2.5, "pin": "pin.csv"}, "b.csv": {"sink_speed_m_s": 3.05}}}
    a, b = _write(tmp_path, "a.csv", GOOD, cond), _write(tmp_path, "b.csv", GOOD)
    ra, rb = read_record(a), read_record(b)
    assert (ra.sink_speed, rb.sink_speed) == (2.5, 3.05)
    assert ra.tables["pin_s"] == pytest.approx((0.0, 0.4)) and ra.tables["pin_a"] == pytest.approx((0.0, 1e-4))
    assert rb.tables == {}


@pytest.mark.parametrize("conditions, sink_speed, match", [
    (None, None, "no sink speed"),
    ({"sink_speed_m_s": 3.05}, 3.0, "given twice"),
    ({"sink_speed_m_s": 3.05, "sinkspeed": 1}, None, "unknown key"),
    ({"sink_speed_m_s": "3 kg"}, None, "expected velocity"),
    ({"records": {"other.csv": {"sink_speed_m_s": 3}}}, None, "no conditions for 'r.csv'"),
])
def test_bad_conditions_are_clear_errors(tmp_path, conditions, sink_speed, match):
    path = _write(tmp_path, "r.csv", GOOD, conditions)
    with pytest.raises(RecordError, match=match):
        read_record(path, sink_speed=sink_speed)


def _fifo(tmp_path):
    path = tmp_path / "fifo.csv"
    os.mkfifo(path)
    return path


BAD = {
    "empty": (lambda d: _write(d, "r.csv", ""), "empty"),
    "one row": (lambda d: _write(d, "r.csv", "time [s],stroke [m]\n0,0\n"), "at least 2 samples, got 1"),
    "NaN": (lambda d: _write(d, "r.csv", "time [s],stroke [m]\n0,0\n0.001,nan\n"), "line 3: stroke is nan"),
    "missing sample": (lambda d: _write(d, "r.csv", "time [s],stroke [m]\n0,0\n0.001,\n"), "line 3: stroke is missing"),
    "decreasing time": (lambda d: _write(d, "r.csv", "time [s],stroke [m]\n0,0\n0.002,1\n0.001,2\n"),
                        "line 4: time must increase strictly"),
    "unknown unit": (lambda d: _write(d, "r.csv", "time [s],stroke [zorks]\n0,0\n1,1\n"), "unknown unit 'zorks'"),
    "wrong dimension": (lambda d: _write(d, "r.csv", "time [s],stroke [kN]\n0,0\n1,1\n"), "expected length"),
    "unknown column": (lambda d: _write(d, "r.csv", "time [s],strok [m]\n0,0\n1,1\n"), "unknown column 'strok \\[m\\]'"),
    "before touchdown": (lambda d: _write(d, "r.csv", "time [s],stroke [m]\n-0.001,0\n0,1\n"), "at or after touchdown"),
    "FIFO": (_fifo, "it is a FIFO"),
    "directory": (lambda d: (d / "dir.csv").mkdir() or d / "dir.csv", "it is a directory"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_records_are_typed_errors(tmp_path, case):
    make, match = BAD[case]
    path = make(tmp_path)
    with pytest.raises(RecordError, match=match):
        read_record(path, sink_speed=3.05)


@pytest.mark.parametrize("case", sorted(BAD))
def test_fit_refuses_a_bad_record_and_writes_nothing(tmp_path, capsys, case):
    make, match = BAD[case]
    path = make(tmp_path)
    outs = [tmp_path / "out.toml", tmp_path / "fit.png"]
    status = main(["fit", str(path), "--params", "Cd,n,mu", "--sink-speed", "3.05", "--json",
                   "--param-out", str(outs[0]), "--plot", str(outs[1])])
    err = capsys.readouterr()
    assert status == 1 and "landing-gear fit: error:" in err.err and err.out == ""
    assert re.search(match, err.err), err.err
    assert not any(p.exists() for p in outs)


def test_record_arrays_are_checked():
    t = np.arange(3) * 1e-3
    with pytest.raises(RecordError, match="unknown channel"):
        Record(t, {"strok": t}, 3.0)
    with pytest.raises(RecordError, match="sink_speed must be"):
        Record(t, {"stroke": t}, -1.0)
    with pytest.raises(RecordError, match="2 samples, the time has 3"):
        Record(t, {"stroke": t[:2]}, 3.0)


def test_a_record_written_reads_back(tmp_path):
    t = np.linspace(0, 0.01, 11)
    r = Record(t, {"stroke": np.sin(t), "strut_force": 1e5 * t}, 3.05, name="x")
    write_record_csv(tmp_path / "x.csv", r, {"time": ("ms", 1e-3), "strut_force": ("kN", 1e3)})
    t2, ch = read_record_csv(tmp_path / "x.csv")
    assert np.allclose(t2, t, rtol=1e-15) and np.allclose(ch["strut_force"], 1e5 * t, rtol=1e-15)


# parameter files ----------------------------------------------------------------------------------

def test_parameter_file_round_trip_with_provenance(tmp_path):
    path = tmp_path / "p.toml"
    write_param_file(path, "quarter_nonlinear", {"Cd": 0.61, "pin_s": (0.0, 0.4), "pin_a": (0.0, 1e-4)},
                     {"written_by": "test", "records": ["a.csv"], "estimates": {"Cd": {"value": 0.61, "ci95": [0.6, 0.62]}}},
                     {"Cd": "1"}, {"Cd": "orifice discharge coefficient"})
    pf = read_param_file(path)
    assert pf.model == "quarter_nonlinear" and pf.values == {"Cd": 0.61, "pin_s": (0.0, 0.4), "pin_a": (0.0, 1e-4)}
    assert pf.provenance["estimates"]["Cd"]["ci95"] == [0.6, 0.62]


def test_parameter_file_units_are_converted_and_checked(tmp_path):
    from sim import Model

    units = Model("nonlinear").units
    path = tmp_path / "p.toml"
    path.write_text('[parameter_file]\nmodel = "nonlinear"\n[parameters]\nAo = "4 cm^2"\nk2 = "1000 kN/m"\n')
    assert read_param_file(path, units).values == {"Ao": pytest.approx(4e-4), "k2": pytest.approx(1e6)}
    path.write_text('[parameter_file]\nmodel = "nonlinear"\n[parameters]\nAo = "4 kg"\n')
    with pytest.raises(InputError, match="Ao = '4 kg': expected area"):
        read_param_file(path, units)
    path.write_text('[parameter_file]\nmodel = "nonlinear"\n[parameters]\nAo = [1, "x"]\n')
    with pytest.raises(InputError, match="Ao"):
        read_param_file(path, units)
    path.write_text("not = toml = at all")
    with pytest.raises(InputError, match="not a TOML parameter file"):
        read_param_file(path)


def _capture(monkeypatch, module, name):
    """Replace ``module.name`` by a function that stops the command and keeps its keywords."""
    import importlib

    got = {}

    class Stop(Exception):
        pass

    def fake(*args, **kwargs):
        got.update(kwargs)
        raise Stop

    monkeypatch.setattr(importlib.import_module(module), name, fake)
    return got, Stop


@pytest.mark.parametrize("command, module, name", [
    (["drop"], "sim.oleo.drop", "drop_test"),
    (["cases"], "sim.oleo.cases", "landing_cases"),
    (["simulate", "--model", "nonlinear", "--start", "touchdown"], "sim.cli.simulate", "simulate"),
    (["montecarlo", "--model", "nonlinear", "--samples", "2"], "sim.montecarlo", "monte_carlo"),
])
def test_param_file_reaches_each_command_with_set_on_top(tmp_path, monkeypatch, command, module, name):
    path = tmp_path / "p.toml"
    write_param_file(path, "quarter_nonlinear", {"Cd": 0.61, "n": 1.2, "mu": 0.07})
    got, Stop = _capture(monkeypatch, module, name)
    with pytest.raises(Stop):
        main([*command, "--param-file", str(path), "--set", "mu=0.02"])
    assert (got["Cd"], got["n"], got["mu"]) == (0.61, 1.2, 0.02)


def test_param_file_of_another_model_or_with_unknown_names_is_refused(tmp_path, capsys):
    path = tmp_path / "p.toml"
    write_param_file(path, "quarter_nonlinear", {"Cd": 0.61})
    assert main(["simulate", "--model", "passive", "--param-file", str(path)]) == 1
    assert "holds parameters of model 'quarter_nonlinear', not of --model passive" in capsys.readouterr().err
    write_param_file(path, "quarter_nonlinear", {"Cdx": 0.61})
    assert main(["drop", "--param-file", str(path)]) == 1
    assert "'Cdx'" in capsys.readouterr().err
    write_param_file(path, "quarter_nonlinear", {"Cd": -1.0})
    assert main(["drop", "--param-file", str(path)]) == 1
    assert "Cd must be > 0" in capsys.readouterr().err
    with pytest.raises((UnknownParameterError, ParameterError)):
        from sim import Model

        Model("nonlinear").params(**read_param_file(path).values)
