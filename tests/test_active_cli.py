"""`landing-gear simulate --model active`: gains, feedback, actuator, errors and hydraulic cost in JSON."""

import json
import re

import numpy as np
import pytest

from sim import Bump, simulate
from sim.cli import main

METRIC_KEYS = {"body_mode_natural_frequency_rad_s", "body_mode_damping_ratio", "settling_time_s",
               "peak_body_displacement_m", "peak_body_acceleration_m_s2", "peak_stroke_m",
               "rms_body_acceleration_m_s2"}
GAINS = dict(Kp=0.0028, Ki=0.0265, Kd=0.0057)   # near the optimised gains: the spool saturates
PS = 20.7e6                                      # supply pressure [Pa] (docs: theory/gear-models, actuators)


def _json(capsys, *args):
    assert main(["simulate", "--json", *args]) == 0
    return json.loads(capsys.readouterr().out)


def test_active_run_matches_api_and_reports_hydraulics(capsys):
    d = _json(capsys, "--model", "active", "--kp", "0.0028", "--ki", "0.0265", "--kd", "0.0057",
              "--bump-height", "0.1", "--t-end", "10")
    assert set(d["metrics"]) == METRIC_KEYS, "the metrics key keeps exactly the seven names of docs/theory/metrics.md"
    r = simulate("active", runway=Bump(0.10), t_end=10.0, **GAINS)
    for k, v in r.metrics().to_dict().items():
        # settling time is None ("did not settle") for this lightly damped closed loop in 10 s
        assert d["metrics"][k] == (None if v is None else pytest.approx(v, rel=1e-12)), k
    assert d["parameters"]["Kp"] == 0.0028 and d["parameters"]["w_bd"] == 1.0
    q, xv = r.outputs["jack_flow"], r.outputs["spool"]
    h = d["hydraulics"]
    # independent: energy drawn from the supply = ∫ Ps max(Q, 0) dt (trapezoid on the 1 ms grid)
    assert h["supply_energy_J"] == pytest.approx(np.trapezoid(PS * np.clip(q, 0, None), r.t), rel=1e-12)
    assert h["supply_energy_J"] > 1e3, "an active run on the 0.10 m bump draws kJ from the supply"
    assert h["peak_flow_m3_s"] == pytest.approx(np.abs(q).max(), rel=1e-12)
    assert h["peak_spool_travel_m"] == pytest.approx(np.abs(xv).max(), rel=1e-12)
    assert h["peak_spool_travel_m"] <= 2e-3 + 1e-12, "spool travel beyond xv_max = 2 mm"


def test_feedback_and_force_actuator_options(capsys):
    d = _json(capsys, "--model", "active_force_pid", "--feedback", "stroke", "--kp", "1e5",
              "--t-end", "2")
    assert d["model"] == "active_force_pid" and d["parameters"]["w_st"] == 1.0 and d["parameters"]["w_bd"] == 0.0
    r = simulate("active_force_pid", t_end=2.0, Kp=1e5, w_bd=0.0, w_st=1.0)
    assert d["metrics"]["peak_stroke_m"] == pytest.approx(r.metrics().peak_stroke_m, rel=1e-12)
    assert d["hydraulics"] is None, "the ideal force actuator has no hydraulic supply"


def test_zero_gains_draw_no_energy(capsys):
    d = _json(capsys, "--model", "active", "--bump-height", "0.1", "--t-end", "3")
    assert d["hydraulics"]["supply_energy_J"] == 0.0 and d["hydraulics"]["peak_flow_m3_s"] == 0.0


def test_passive_json_unchanged(capsys):
    assert "hydraulics" not in _json(capsys, "--t-end", "1")


@pytest.mark.parametrize("args,match", [
    (["--kp", "-0.001"], r"--kp \(PID gain Kp\) must be >= 0 and finite, got -0.001"),
    (["--kd", "nan"], r"--kd \(PID gain Kd\) must be >= 0 and finite, got nan"),
    (["--kp", "0.001", "--feedback", "accel"], "unknown feedback signal 'accel'; expected one of body_displacement"),
    (["--model", "pneumatic"], r"unknown model 'pneumatic'; expected one of .*active, .*active_force_pid"),
    (["--kp", "1.0"], r"linearised closed loop at rest is unstable for Kp = 1.*Re > 0"),
])
def test_errors_exit_non_zero_with_message(args, match, capsys):
    assert main(["simulate", "--model", "active", "--t-end", "1", *args]) == 1
    err = capsys.readouterr().err
    assert re.search(match, err), err


def test_gains_need_an_active_model(capsys):
    assert main(["simulate", "--model", "passive", "--kp", "0.001"]) == 1
    assert ("need a model with a PID (--model active or active_force_pid), got --model passive"
            in capsys.readouterr().err)
