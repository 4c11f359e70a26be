"""FMI 2.0 export (`landing-gear export`, :func:`sim.export_fmu`), checked by FMPy (docs/guide/interop.md).

FMPy (a test dependency) validates the model descriptions and runs the FMUs: its
``simulate_fmu`` for Model Exchange (CVode) and Co-Simulation, and its ``FMU2Model`` class driven
here by SciPy's ``solve_ivp`` as a master that sets the runway input at every right-hand-side
call (FMPy's own Model Exchange loop sets inputs only at its communication points and holds them
while CVode steps past them: :func:`test_fmpy_own_me_loop_over_the_bump` measures what that costs).
"""

from __future__ import annotations

import ctypes
import math
import os
import zipfile
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")

from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

import sim  # noqa: E402
from sim.core.metrics import peak, rms  # noqa: E402
from sim.errors import InputError, OutputError  # noqa: E402
from sim.errors import CompilerError  # noqa: E402
from sim.export.fmu import export_fmu, lambda_max, tool_version  # noqa: E402
from sim.core.model import bundled_models  # noqa: E402
from sim.numerics.integrate import rk4_substeps  # noqa: E402
from sim.simulation.simulate import initial_state  # noqa: E402

#: the models the issue names (passive, active servo, nonlinear oleo, pitch); passive in the default suite
ISSUE_MODELS = ["passive", pytest.param("active_servo_pid", marks=pytest.mark.slow),
                pytest.param("nonlinear", marks=pytest.mark.slow), pytest.param("pitch", marks=pytest.mark.slow)]


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    """``fmu(model, kind)`` → the path of its FMU, exported once per module."""
    folder = tmp_path_factory.mktemp("fmus")
    made = {}

    def get(model, kind="me", **overrides):
        key = (str(model), kind, tuple(sorted(overrides.items())))
        if key not in made:
            name = getattr(model, "name", model)
            made[key] = export_fmu(model, folder / f"{name}_{kind}_{len(made)}.fmu", kind=kind, **overrides)
        return made[key]

    return get


def _vr(path) -> dict[str, int]:
    return {v.name: v.valueReference for v in read_model_description(str(path)).modelVariables}


# -- the model description ---------------------------------------------------------------------------------

@pytest.mark.parametrize("kind", ["me", "cs"])
@pytest.mark.parametrize("model", ISSUE_MODELS)
def test_fmpy_finds_no_problem_in_the_issue_models(fmu, model, kind):
    path = fmu(model, kind)
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    m = sim.Model(model)
    assert md.fmiVersion == "2.0" and md.numberOfEventIndicators == 0
    assert md.guid.startswith(m.module.DERIVATION_SHA256)
    assert md.generationTool.startswith(f"landing-gear {tool_version()}")
    iface = md.coSimulation if kind == "cs" else md.modelExchange
    assert iface.modelIdentifier == m.name and iface.providesDirectionalDerivative == (kind == "me")
    assert [f for f in md.buildConfigurations[0].sourceFileSets[0].sourceFiles] == ["fmi2_wrapper.c", "lg_dynamics.c"]
    by = {v.name: v for v in md.modelVariables}
    info = {row["name"]: row for row in m.params_class.info()}
    for name in (n for n, _, _ in m.module.PARAMETERS):
        v = by[name]
        assert (v.causality, v.variability, float(v.start), v.unit) == ("parameter", "fixed", info[name]["default"],
                                                                         m.units[name])
        assert info[name]["description"] in v.description
    assert [v.name for v in md.modelVariables if v.causality == "input"] == list(m.input_names)
    assert [v.name for v in md.modelVariables if v.causality == "output"] == list(m.output_names)
    assert [u.variable.name for u in md.derivatives] == [f"der({s})" for s in m.state_names]
    assert [u.variable.name for u in md.outputs] == list(m.output_names)
    units = {u.name: u for u in md.unitDefinitions}
    assert units["N"].baseUnit.kg == 1 and units["N"].baseUnit.m == 1 and units["N"].baseUnit.s == -2
    with zipfile.ZipFile(path) as zf:
        names = set(zf.namelist())
    assert f"binaries/linux64/{m.name}.so" in names
    assert {"sources/fmi2_wrapper.c", "sources/lg_dynamics.c", "sources/lg_model.h", "sources/fmi2Functions.h"} <= names


def test_table_parameters_are_scalars_of_the_exported_knot_count(fmu):
    """The metering pin of 6 knots (not its default 10) is pin_s[1] … pin_s[6] and pin_a[1] … pin_a[6]."""
    pin_s = tuple(0.4 * k / 5 for k in range(6))
    pin_a = (0.0, 1e-5, 3e-5, 6e-5, 1e-4, 1.5e-4)
    md = read_model_description(str(fmu("nonlinear", "me", pin_s=pin_s, pin_a=pin_a)))
    by = {v.name: v for v in md.modelVariables}
    assert [float(by[f"pin_s[{k}]"].start) for k in range(1, 7)] == list(pin_s)
    assert [float(by[f"pin_a[{k}]"].start) for k in range(1, 7)] == list(pin_a)
    assert "pin_s[7]" not in by and "pin_s[0]" not in by
    assert by["pin_a[3]"].unit == "m^2" and "knot 3 of table column pin_a" in by["pin_a[3]"].description
    assert [float(by[f"tyre_d[{k}]"].start) for k in (1, 2)] == [0.0, 0.1]
    assert "pin_s[1..6] -> pin_a[1..6]" in md.description


# -- Model Exchange ------------------------------------------------------------------------------------------

class MEMaster:
    """FMPy's FMU2Model of a Model Exchange FMU, driven by SciPy: inputs set at every right-hand-side call."""

    def __init__(self, path, start=None):
        from fmpy import extract
        from fmpy.fmi2 import FMU2Model

        self.md = read_model_description(str(path))
        self.fmu = FMU2Model(guid=self.md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName="master")
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.states = [v.name for v in self.md.modelVariables if v.derivative is None and v.causality == "local"
                       and v.initial == "exact"]
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        for name, value in (start or {}).items():
            self.fmu.setReal([self.vr[name]], [value])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()
        self.nx = len(self.states)
        self.x0 = np.array(self.fmu.getReal([self.vr[s] for s in self.states]))

    def _set(self, t, x, u: dict):
        self.fmu.setTime(t)
        if u:
            self.fmu.setReal([self.vr[n] for n in u], list(u.values()))
        self.fmu.setContinuousStates((ctypes.c_double * self.nx)(*x), self.nx)

    def rhs(self, t, x, inputs):
        self._set(t, x, inputs(t))
        dx = (ctypes.c_double * self.nx)()
        self.fmu.getDerivatives(dx, self.nx)
        return np.array(dx)

    def run(self, t, inputs, edges=(), rtol=1e-11, atol=1e-13):
        """States on ``t`` by DOP853, integrated piecewise between ``edges`` (the input's kinks); outputs there."""
        X = np.zeros((self.nx, t.size))
        x = self.x0
        cuts = [t[0], *[e for e in edges if t[0] < e < t[-1]], t[-1]]
        for a, b in zip(cuts[:-1], cuts[1:]):
            sel = (t >= a - 1e-12) & (t <= b + 1e-12)
            sol = solve_ivp(lambda tt, xx: self.rhs(tt, xx, inputs), (a, b), x, method="DOP853", rtol=rtol, atol=atol,
                            t_eval=t[sel])
            X[:, sel] = sol.y
            x = sol.y[:, -1]
        outputs = [v.name for v in self.md.modelVariables if v.causality == "output"]
        Y = np.zeros((len(outputs), t.size))
        for k, tk in enumerate(t):
            self._set(tk, X[:, k], inputs(tk))
            Y[:, k] = self.fmu.getReal([self.vr[n] for n in outputs])
        return dict(zip(self.states, X)), dict(zip(outputs, Y))

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def _bump_inputs(bump=sim.Bump(), ground="y"):
    """t -> {y, y_dot} of the 1-cosine bump, the formula of :class:`sim.runway.Bump` in NumPy."""
    w = 2 * math.pi * bump.speed / bump.length

    def inputs(t):
        tau = t - bump.start
        on = 0 <= tau <= bump.length / bump.speed
        return {ground: 0.5 * bump.height * (1 - math.cos(w * tau)) if on else 0.0,
                f"{ground}_dot": 0.5 * bump.height * w * math.sin(w * tau) if on else 0.0}

    return inputs, (bump.start, bump.start + bump.length / bump.speed)


def _worst_figure_error(r, outputs, names):
    """Largest relative difference of the peaks and RMS values of ``names`` between ``r`` and ``outputs``."""
    worst = 0.0
    for n in names:
        a, b = np.asarray(outputs[n]), r[n]
        worst = max(worst, abs(peak(a) - peak(b)) / peak(b), abs(rms(r.t, a) - rms(r.t, b)) / rms(r.t, b))
    return worst


def test_me_over_the_bump_equals_simulate(fmu):
    """Peaks and RMS of every output over the 0.06 m bump, the FMU's derivatives integrated by DOP853 (rtol 1e-11)."""
    r = sim.simulate("passive")
    master = MEMaster(fmu("passive", "me"))
    inputs, edges = _bump_inputs()
    _, outputs = master.run(r.t, inputs, edges)
    master.close()
    assert _worst_figure_error(r, outputs, r.model.output_names) < 1e-6


def test_fmpy_simulate_fmu_me_free_response_equals_simulate(fmu):
    """FMPy's own loop (CVode, rtol 1e-10, 1 ms output) from a displaced state, no input: peaks and RMS to 1e-6."""
    x0 = {"z1": 0.05, "z2": 0.01, "z1_dot": 0.0, "z2_dot": 0.0}
    r = sim.simulate("passive", runway={}, x0=list(x0.values()))
    res = simulate_fmu(str(fmu("passive", "me")), stop_time=5.0, output_interval=1e-3, relative_tolerance=1e-10,
                       start_values=x0)
    assert res.size == r.t.size
    assert _worst_figure_error(r, {n: res[n] for n in r.model.output_names}, r.model.output_names) < 1e-6


def test_directional_derivative_is_the_models_jacobian(fmu):
    m = sim.Model("passive")
    master = MEMaster(fmu("passive", "me"))
    x, u = np.array([0.01, -0.02, 0.3, -0.1]), {"y": 0.02, "y_dot": 0.4}
    master._set(0.3, x, u)
    lin = m.linearise(x=x, u=list(u.values()))
    vr = master.vr
    unknown = [vr[f"der({s})"] for s in m.state_names] + [vr[o] for o in m.output_names]
    known = [vr[s] for s in m.state_names] + [vr[i] for i in m.input_names]
    J = np.column_stack([master.fmu.getDirectionalDerivative(unknown, known, list(e)) for e in np.eye(len(known))])
    master.close()
    assert np.allclose(J, np.block([[lin.A, lin.B], [lin.C, lin.D]]), rtol=1e-12, atol=1e-9)


# -- Co-Simulation -------------------------------------------------------------------------------------------

#: the Co-Simulation check: a 10 ms communication step over the bump moved to 0.1 s (a 0.9 s run)
H, CS_END, CS_BUMP = 0.01, 0.9, sim.Bump(start=0.1)


def _cs_run(path, **start):
    t = np.arange(0, round(CS_END / 1e-4) + 1) * 1e-4
    y, yd = CS_BUMP.sample(t)
    sig = np.zeros(t.size, dtype=[("time", float), ("y", float), ("y_dot", float)])
    sig["time"], sig["y"], sig["y_dot"] = t, y, yd
    m = sim.Model("passive")
    names = [*m.input_names, *m.state_names, *m.output_names, "rk4_lambda_max"]
    return simulate_fmu(str(path), stop_time=CS_END, output_interval=H, input=sig, start_values=start, output=names)


def _held_reference(res, **overrides):
    """simulate() over each communication interval, fed the inputs the FMU held there (row k + 1 of FMPy's record)."""
    m = sim.Model("passive")
    prm = m.params(**overrides)
    x = np.zeros(len(m.state_names))
    s = rk4_substeps(m, m.parameter_vector(prm), x, H)
    X, Y = [x], [None]
    for k in range(res.size - 1):
        held = {n: float(res[n][k + 1]) for n in m.input_names}
        r = sim.simulate(m, runway={}, inputs=held, x0=x, t_end=2 * H, dt=H, substeps=s, **overrides)
        x = np.array([r[n][1] for n in m.state_names])
        X.append(x)
        Y.append([r[n][1] for n in m.output_names])
    return np.array(X).T, np.array(Y[1:]).T, s


@pytest.fixture(scope="module")
def cs_default(fmu):
    return _cs_run(fmu("passive", "cs"))


def _assert_cs_equals(res, X, Y, m):
    for i, n in enumerate(m.state_names):
        assert np.abs(res[n] - X[i]).max() <= 1e-10 * np.abs(X[i]).max(), n
    for i, n in enumerate(m.output_names):
        assert np.abs(res[n][1:] - Y[i]).max() <= 1e-10 * np.abs(Y[i]).max(), n


def test_cs_equals_simulate_fed_the_held_inputs(cs_default):
    m = sim.Model("passive")
    X, Y, s = _held_reference(cs_default)
    lam = float(cs_default["rk4_lambda_max"][0])
    assert abs(lam - lambda_max(m, m.parameter_vector(m.params()), np.zeros(4))) <= 1e-9 * lam
    assert math.ceil(H * lam / 0.05) == s == 25  # the accuracy rule of simulate(): h·|λ|max ≤ 0.05
    _assert_cs_equals(cs_default, X, Y, m)


def test_a_start_value_moves_the_fmu_as_simulate(fmu, cs_default):
    """k1 × 2 as a start value: the FMU's result moves as simulate(k1=…) does, its RK4 rule recomputed."""
    m = sim.Model("passive")
    k1 = 2 * m.params().k1
    res = _cs_run(fmu("passive", "cs"), k1=k1)
    X, Y, s = _held_reference(res, k1=k1)
    _assert_cs_equals(res, X, Y, m)
    lam = float(res["rk4_lambda_max"][0])
    assert abs(lam - lambda_max(m, m.parameter_vector(m.params(k1=k1)), np.zeros(4))) <= 1e-9 * lam
    assert abs(lam / float(cs_default["rk4_lambda_max"][0]) - 1) > 0.01
    moved = peak(res["z1"]) / peak(cs_default["z1"]) - 1
    assert abs(moved) > 0.01  # a real change, the same as simulate's (above, to 1e-10)


def test_cs_with_input_derivatives_interpolates_linearly(fmu, cs_default):
    """Input derivatives set by the master (fmi2SetRealInputDerivatives): linear inputs over a step, nearer the
    continuous bump than the held ones (a master loop of FMPy's FMU2Slave: simulate_fmu's set_input_derivatives
    sizes its buffer for nine inputs)."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    path = fmu("passive", "cs")
    md = read_model_description(str(path))
    vr = _vr(path)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="linear")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    n = round(CS_END / H)
    z1 = [0.0]
    u_vr = [vr["y"], vr["y_dot"]]
    for k in range(n):
        y, yd = (float(v[0]) for v in CS_BUMP.sample([k * H]))
        y1, yd1 = (float(v[0]) for v in CS_BUMP.sample([(k + 1) * H]))
        slave.setReal(u_vr, [y, yd])
        slave.setRealInputDerivatives(u_vr, [1, 1], [(y1 - y) / H, (yd1 - yd) / H])
        slave.doStep(k * H, H)
        z1.append(slave.getReal([vr["z1"]])[0])
    slave.terminate()
    slave.freeInstance()
    exact = sim.simulate("passive", runway=CS_BUMP, t_end=CS_END, dt=H)["z1"]
    assert np.abs(np.array(z1) - exact).max() < 0.1 * np.abs(cs_default["z1"] - exact).max()


def test_the_same_export_gives_the_same_bytes(fmu, tmp_path):
    assert export_fmu("passive", tmp_path / "again.fmu").read_bytes() == fmu("passive", "me").read_bytes()


# -- refusals ------------------------------------------------------------------------------------------------

def _listing(folder: Path):
    return sorted((p.name, p.is_symlink(), p.stat().st_size if p.is_file() and not p.is_symlink() else None)
                  for p in folder.iterdir())


@pytest.mark.parametrize("model, kind, error, match", [
    ("no_such_model", "me", InputError, "unknown model 'no_such_model'"),
    ("passive", "fmi3", InputError, "kind must be one of me, cs"),
])
def test_bad_model_or_kind_is_refused(tmp_path, model, kind, error, match):
    with pytest.raises(error, match=match):
        export_fmu(model, tmp_path / "x.fmu", kind=kind)
    assert _listing(tmp_path) == []


@pytest.mark.parametrize("target", ["symlink", "fifo", "directory"])
def test_a_target_that_is_no_regular_file_is_refused(tmp_path, target):
    path = tmp_path / "gear.fmu"
    (tmp_path / "kept.txt").write_text("not ours")
    if target == "symlink":
        path.symlink_to(tmp_path / "kept.txt")
    elif target == "fifo":
        os.mkfifo(path)
    else:
        path.mkdir()
    before = _listing(tmp_path)
    with pytest.raises(OutputError, match=f"refusing to write {path}"):
        export_fmu("passive", path)
    assert _listing(tmp_path) == before and (tmp_path / "kept.txt").read_text() == "not ours"


def test_no_c_compiler_is_a_clear_error_and_writes_nothing(tmp_path, monkeypatch):
    old = tmp_path / "old.fmu"
    old.write_bytes(b"an earlier FMU")
    monkeypatch.setenv("CC", str(tmp_path / "no-such-cc"))
    with pytest.raises(CompilerError, match="the C compiler CC=.*no-such-cc' was not found"):
        export_fmu("passive", old)
    monkeypatch.delenv("CC")
    monkeypatch.setenv("PATH", str(tmp_path / "empty-bin"))
    with pytest.raises(CompilerError, match="no C compiler found"):
        export_fmu("passive", tmp_path / "new.fmu")
    assert _listing(tmp_path) == [("old.fmu", False, 14)] and old.read_bytes() == b"an earlier FMU"


def test_a_failing_compiler_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    old = tmp_path / "gear.fmu"
    old.write_bytes(b"an earlier FMU")
    monkeypatch.setenv("CC", "false")  # a program that exits 1
    with pytest.raises(CompilerError, match="compiling the FMU with .*false failed"):
        export_fmu("passive", old)
    assert _listing(tmp_path) == [("gear.fmu", False, 14)]


def test_the_fmu_refuses_a_parameter_against_its_rule(fmu):
    with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
        simulate_fmu(str(fmu("passive", "me")), stop_time=0.01, start_values={"k1": -1.0})


def test_the_command_line_exports_and_refuses(tmp_path, capsys):
    from sim.cli import main

    out = tmp_path / "passive_cs.fmu"
    assert main(["export", "passive", "--fmu", str(out), "--kind", "cs", "--set", "k1=4e5"]) == 0
    assert "Co-Simulation FMU of 'passive'" in capsys.readouterr().out
    assert validate_fmu(str(out)) == []
    assert float({v.name: v for v in read_model_description(str(out)).modelVariables}["k1"].start) == 4e5
    assert main(["export", "nope", "--fmu", str(tmp_path / "n.fmu")]) == 1
    assert "landing-gear export: error: unknown model 'nope'" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["passive_cs.fmu"]


# -- slow: every model, the drop test, FMPy's own ME loop, sources/, a user model ---------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("model", [m.name for m in bundled_models()])
def test_every_bundled_model_exports_validates_and_runs(fmu, model):
    m = sim.Model(model)
    p = m.parameter_vector(m.params())
    x0 = initial_state(m, m.params())
    for kind in ("me", "cs"):
        path = fmu(model, kind)
        assert validate_fmu(str(path)) == []
        res = simulate_fmu(str(path), stop_time=0.05, output_interval=1e-3)
        assert res.size == 51 and all(np.all(np.isfinite(res[n])) for n in res.dtype.names)
        if kind == "cs":
            lam = float(simulate_fmu(str(path), stop_time=1e-3, output=["rk4_lambda_max"])["rk4_lambda_max"][0])
            assert abs(lam - lambda_max(m, p, x0)) <= 1e-9 * lam


@pytest.mark.slow
def test_nonlinear_me_drop_matches_drop_test(fmu):
    """The oleo gear's drop from the project's drop set-up: FMPy's CVode (rtol 1e-10, 0.1 ms output), peaks to 1e-4."""
    from sim.numerics.peaks import parabola_vertex
    from sim.oleo.drop import drop_initial_state, drop_test

    m = sim.Model("nonlinear")
    d = drop_test(m).figures()
    x0 = drop_initial_state(m.params(), 3.05)
    res = simulate_fmu(str(fmu("nonlinear", "me")), stop_time=1.5, output_interval=1e-4, relative_tolerance=1e-10,
                       start_values=dict(zip(m.state_names, x0)))

    def refined(s):
        k = int(np.argmax(s))
        return float(parabola_vertex(s[k - 1], s[k], s[k + 1])[1])

    for figure, output, absolute in (("peak_strut_force_n", "strut_force", False), ("peak_tyre_force_n", "tyre_force", False),
                                     ("max_stroke_m", "stroke", False),
                                     ("peak_body_acceleration_m_s2", "body_acceleration", True),
                                     ("peak_wheel_acceleration_m_s2", "wheel_acceleration", True)):
        s = np.abs(res[output]) if absolute else res[output]
        assert abs(refined(s) - d[figure]) <= 1e-4 * abs(d[figure]), figure


@pytest.mark.slow
def test_fmpy_own_me_loop_over_the_bump(fmu):
    """FMPy's simulate_fmu over the bump, the table at 0.1 ms as steps (each sample held over ±0.05 ms, its edges
    input events at which FMPy restarts CVode, rtol 1e-10, 1 ms output): what FMPy's holding of the inputs costs."""
    r = sim.simulate("passive")
    dt, bump = 1e-4, sim.Bump()
    k = np.arange(int(bump.start / dt), int(math.ceil((bump.start + bump.duration) / dt)) + 1)
    y, yd = bump.sample(k * dt)
    edges = k * dt + dt / 2
    rows = [(0.0, 0.0, 0.0), (edges[0] - dt, 0.0, 0.0)]
    for i in range(k.size):
        rows += ([(edges[i] - dt, y[i], yd[i])] if i else []) + [(edges[i], y[i], yd[i])]
    rows += [(edges[-1], 0.0, 0.0), (5.0, 0.0, 0.0)]
    sig = np.array(rows, dtype=[("time", float), ("y", float), ("y_dot", float)])
    res = simulate_fmu(str(fmu("passive", "me")), stop_time=5.0, output_interval=1e-3, relative_tolerance=1e-10,
                       input=sig, record_events=False, output=[*r.model.state_names, *r.model.output_names])
    assert res.size == r.t.size
    states = {n: res[n] for n in r.model.state_names[:2]}
    assert _worst_figure_error(r, states, ["z1", "z2"]) < 5e-5
    assert _worst_figure_error(r, {n: res[n] for n in r.model.output_names}, r.model.output_names) < 1e-2


@pytest.mark.slow
def test_the_sources_build_the_same_fmu(fmu, tmp_path):
    """sources/ alone (FMPy's CMake build, binaries removed) gives an FMU with the same results."""
    from fmpy import extract
    from fmpy.build import build_platform_binary

    path = fmu("passive", "cs")
    unzipped = Path(extract(str(path), unzipdir=str(tmp_path / "unzipped")))
    for lib in (unzipped / "binaries").rglob("*.so"):
        lib.unlink()
    (tmp_path / "build").mkdir()
    build_platform_binary(unzipped, build_dir=tmp_path / "build")
    assert (unzipped / "binaries" / "linux64" / "quarter_passive.so").is_file()
    a = simulate_fmu(str(path), stop_time=1.0, start_values={"z1": 0.01}, output=["z1", "tyre_force"])
    b = simulate_fmu(str(unzipped), stop_time=1.0, start_values={"z1": 0.01}, output=["z1", "tyre_force"])
    assert np.array_equal(a["z1"], b["z1"]) and np.array_equal(a["tyre_force"], b["tyre_force"])


@pytest.mark.slow
def test_a_user_derived_model_exports_validates_and_follows_simulate(tmp_path):
    """The progressive-tyre example of the guide (docs/guide/new-model.md), derived into a folder, through --dir."""
    import subprocess
    import sys

    from sim.cli import main
    from test_user_python_model import DESCRIPTION

    (tmp_path / "my_gear.py").write_text(DESCRIPTION)
    r = subprocess.run([sys.executable, "-m", "sim.cli", "derive", "my_gear.py", "--out", "my_models"], cwd=tmp_path,
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    m = sim.Model("progressive_quarter", directory=tmp_path / "my_models")
    for kind in ("me", "cs"):
        path = tmp_path / f"progressive_{kind}.fmu"
        assert main(["export", "progressive_quarter", "--dir", str(tmp_path / "my_models"), "--fmu", str(path),
                     "--kind", kind]) == 0
        assert validate_fmu(str(path)) == []
    md = read_model_description(str(tmp_path / "progressive_me.fmu"))
    assert md.guid.startswith(m.module.DERIVATION_SHA256)
    assert float({v.name: v for v in md.modelVariables}["k3"].start) == 5.0e10
    ref = sim.simulate(m)
    master = MEMaster(tmp_path / "progressive_me.fmu")
    inputs, edges = _bump_inputs()
    _, outputs = master.run(ref.t, inputs, edges)
    master.close()
    assert _worst_figure_error(ref, outputs, m.output_names) < 1e-6
