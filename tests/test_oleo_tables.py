"""Table parameters of any length (issue 16): the metering pin and the tyre curve.

The generated model takes a table's knot count at build time (``Model.fit``), so a pin of 3 or
50 knots runs without a new derivation.  Checked against independent references: the ramp sum
equals every knot value in exact rational arithmetic (SymPy), the generated interpolant equals
``numpy.interp`` (held beyond the ends) at random strokes for 2 … 50 knots, its derivative with
respect to a knot area is the hat-function weight of that knot (the exact derivative of linear
interpolation), the tyre table's stored energy is the trapezoid integral of its load, and a
stiffening tyre table keeps the drop-test energy balance closed.  CSV tables round-trip and
hostile files are refused; the CLI's ``--pin`` and ``optimise --drop --pin-out`` round-trip.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import casadi as ca
import numpy as np
import pytest
import sympy as sp

from derive.symbols import ramp_sum
from sim.cli import main
from sim.errors import InputError, OutputError, ParameterError
from sim.core.model import Model
from sim.oleo.drop import drop_test, evaluate_outputs
from sim.core.tables import read_table_csv, write_table_csv

M = Model("nonlinear")
P = M.params()


def _state(s, sd=0.0):
    x = np.zeros(len(M.state_names))
    x[0], x[1], x[2], x[3] = -0.01 - s, -0.01, -sd, 0.0      # z1, z2 (tyre 1 cm deflected), z1', z2'
    return x


@pytest.mark.parametrize("n", [2, 3])
def test_ramp_sum_equals_the_knots_exactly(n):
    rng = np.random.default_rng(n)
    xs = np.cumsum([sp.Rational(int(v), 97) for v in rng.integers(1, 50, n)])
    ys = [sp.Rational(int(v), 89) for v in rng.integers(-40, 40, n)]
    for tail in (False, True):
        for k in range(n):
            assert ramp_sum(xs[k], xs, ys, tail) == ys[k]
        beyond = xs[-1] + 1
        last = ys[-1] + ((ys[-1] - ys[-2]) / (xs[-1] - xs[-2]) if tail else 0)
        assert ramp_sum(beyond, xs, ys, tail) == last
        assert ramp_sum(xs[0] - 1, xs, ys, tail) == ys[0]


@pytest.mark.parametrize("n", [2, 3, 7, 50])
def test_generated_pin_interpolant_equals_numpy_interp(n):
    rng = np.random.default_rng(100 + n)
    strokes = np.sort(rng.uniform(0.0, 0.4, n))
    areas = rng.uniform(0.0, 3.5e-4, n)
    prm = P.with_pin(strokes, areas)
    m = M.fit(prm)
    assert m.table_sizes["pin"] == n and (n == 10) == (m is M)
    s = np.concatenate([rng.uniform(-0.05, 0.45, 40), strokes])
    X = np.stack([_state(v) for v in s], axis=1)
    got = evaluate_outputs(m, X, m.parameter_vector(prm))["orifice_area"]
    ref = prm.Ao - np.interp(s, strokes, areas)
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-15)  # m^2: rounding of a few 1e-4 sums


def test_pin_derivatives_are_the_hat_weights():
    """∂(Ao − Ap(s))/∂pin_a_k = −(weight of knot k in the linear interpolation at s), exactly."""
    strokes = np.array([0.0, 0.1, 0.25, 0.4])
    prm = P.with_pin(strokes, [0.0, 1e-4, 2e-4, 1e-4])
    m = M.fit(prm)
    x, p = ca.SX.sym("x", len(m.state_names)), ca.SX.sym("p", len(m.parameter_names))
    area = m.dynamics(0, x, ca.DM.zeros(2), p)[1 + m.output_names.index("orifice_area")]
    jac = ca.Function("j", [x, p], [ca.jacobian(area, p)])
    names = list(m.parameter_names)
    for s in (0.03, 0.17, 0.33):
        J = np.array(jac(_state(s), m.parameter_vector(prm))).ravel()
        k = int(np.searchsorted(strokes, s)) - 1
        t = (s - strokes[k]) / (strokes[k + 1] - strokes[k])
        want = np.zeros(len(strokes))
        want[k], want[k + 1] = -(1 - t), -t
        got = J[[names.index(f"pin_a{i}") for i in range(len(strokes))]]
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-15)


def test_fit_caches_one_model_per_size_and_the_vector_checks_it():
    p6 = P.with_pin(np.linspace(0, 0.4, 6), np.zeros(6))
    assert M.fit(p6) is M.fit(p6) and M.fit(P) is M
    assert len(M.fit(p6).parameter_names) == len(M.parameter_names) - 8
    with pytest.raises(ParameterError, match=r"use model.fit\(params\)"):
        M.parameter_vector(p6)


def test_tyre_table_energy_is_the_integral_of_its_load_and_the_drop_balance_closes():
    d = (0.0, 0.02, 0.05, 0.09)
    f = (0.0, 1.5e4, 5.0e4, 1.1e5)           # a stiffening tyre, N
    prm = P.replace(tyre_table=1.0, tyre_d=d, tyre_f=f)
    m = M.fit(prm)
    defl = np.linspace(0.001, 0.12, 37)
    X = np.stack([np.r_[0.0, -v, np.zeros(len(m.state_names) - 2)] for v in defl], axis=1)
    out = evaluate_outputs(m, X, m.parameter_vector(prm))
    load = np.interp(defl, d, f, right=np.nan)
    beyond = defl > d[-1]
    load[beyond] = f[-1] + (f[-1] - f[-2]) / (d[-1] - d[-2]) * (defl[beyond] - d[-1])
    np.testing.assert_allclose(out["tyre_force"], load, rtol=1e-12)   # at rest: no damping force
    # stored energy: the exact integral of a piecewise-linear load is the trapezoid rule through the
    # knots below the deflection and the deflection itself
    for v, e, fv in zip(defl, out["tyre_energy"], load):
        pts = [k for k in range(len(d)) if d[k] < v]
        xs, ys = [d[k] for k in pts] + [v], [f[k] for k in pts] + [fv]
        assert e == pytest.approx(np.trapezoid(ys, xs), rel=1e-12), v
    r = drop_test("nonlinear", prm, t_end=0.8)
    assert r.energy.relative_residual < 1e-6
    assert r.peak_tyre_force > drop_test(t_end=0.8).peak_tyre_force  # stiffer than 1e6 N/m beyond 5 cm


def test_csv_tables_round_trip_and_hostile_files_are_refused(tmp_path):
    path = tmp_path / "pin.csv"
    s, a = np.array([0.0, 0.2, 0.207]), np.array([0.0, 0.0, 2e-4])
    write_table_csv(path, s, a, ("stroke [m]", "pin area [m^2]"))
    x, y = read_table_csv(path)
    assert np.array_equal(x, s) and np.array_equal(y, a)      # repr floats: exact
    bad = {"one.csv": "0,0\n", "dec.csv": "0,0\n0.2,1\n0.1,2\n", "nan.csv": "0,0\n0.1,nan\n",
           "three.csv": "0,0,0\n0.1,1,1\n", "text.csv": "0,0\n0.1,abc\n"}
    for name, text in bad.items():
        (tmp_path / name).write_text(text)
        with pytest.raises(InputError, match=name):
            read_table_csv(tmp_path / name)
    with pytest.raises(InputError, match="cannot read table"):
        read_table_csv(tmp_path / "missing.csv")
    link = tmp_path / "link.csv"
    os.symlink(path, link)
    with pytest.raises(OutputError):
        write_table_csv(link, s, a)
    assert os.path.islink(link) and read_table_csv(path)[0].size == 3


def test_an_endless_table_stream_stops_at_the_size_limit(tmp_path):
    fifo = tmp_path / "zeros"
    os.mkfifo(fifo)
    feeder = subprocess.Popen([sys.executable, "-c", f"import sys\nf = open({str(fifo)!r}, 'wb')\n"
                               "try:\n    while True: f.write(b'0' * 65536)\nexcept BrokenPipeError: pass"])
    try:
        with pytest.raises(InputError, match=r"table is larger than the limit of 1e\+06 bytes"):
            read_table_csv(fifo)
    finally:
        feeder.kill()
        feeder.wait()


def test_cli_pin_file_runs_the_same_gear(tmp_path, capsys):
    path = tmp_path / "pin.csv"
    path.write_text("stroke [m], pin area [m^2]\n0, 0\n0.2, 0\n0.207, 2e-4\n")
    assert main(["drop", "--pin", str(path), "--sink-speed", "3.66", "--t-end", "0.5", "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    ref = drop_test(sink_speed=3.66, t_end=0.5, pin_s=(0.0, 0.2, 0.207), pin_a=(0.0, 0.0, 2e-4))
    assert got["metrics"]["peak_strut_force_n"] == pytest.approx(ref.peak_strut_force, rel=1e-12)
    assert got["parameters"]["pin_s"] == [0.0, 0.2, 0.207]
    for key in ("recoil_j", "orifice_j", "friction_j", "tyre_damping_j", "stop_damping_j", "gas_j", "tyre_j"):
        assert key in got["energy"], key
    for key in ("time_of_max_stroke_s", "time_of_peak_strut_force_s", "time_of_peak_tyre_force_s"):
        assert got["metrics"][key] > 0, key


def test_cli_optimised_pin_file_reproduces_the_optimum(tmp_path, capsys):
    out = tmp_path / "pin6.csv"
    assert main(["optimise", "--drop", "--pin-knots", "6", "--pin-out", str(out), "--json"]) == 0
    opt = json.loads(capsys.readouterr().out)
    assert len(opt["profile_stroke_m"]) == 6
    args = ["drop", "--pin", str(out), "--json", "--set", f"Ao={opt['orifice_area_without_pin_m2']!r}"]
    assert main(args) == 0
    again = json.loads(capsys.readouterr().out)["metrics"]
    for key in ("peak_strut_force_n", "strut_efficiency", "max_stroke_m"):
        assert again[key] == pytest.approx(opt["optimised"][key], rel=1e-9), key


def test_monte_carlo_runs_the_knot_count_of_its_parameter_set():
    """A 3-knot pin and the same pin written with 5 knots (two extra knots on its segments) give the
    same Monte Carlo rows: the knot count is carried to the simulator (and its spec), not truncated."""
    from sim.montecarlo import monte_carlo

    kw = dict(samples=2, seed=16, runway_class="C", speed=55.0, t_end=0.3, t_skip=0.1, progress=False,
              uncertainty={"Ao": "normal:5%"}, integrator="cvodes")
    three = P.with_pin([0.0, 0.2, 0.35], [0.0, 1e-4, 2e-4])
    five = P.with_pin([0.0, 0.1, 0.2, 0.3, 0.35], [0.0, 5e-5, 1e-4, 1e-4 + 1e-4 * 0.1 / 0.15, 2e-4])
    a, b = monte_carlo("nonlinear", params=three, **kw), monte_carlo("nonlinear", params=five, **kw)
    assert a.info["integrator"] == "cvodes"
    for name in a.metric_names:
        # two CVODES step sequences (the extra knots are kinks of nothing) agree to ~1e-7; the default
        # pin (none) moves these metrics by 2-16 %, so a truncated or lost table cannot pass
        np.testing.assert_allclose(a[name], b[name], rtol=1e-5, err_msg=name)
