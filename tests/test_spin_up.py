"""Wheel spin-up and spring-back: the gear with drag loads (derive.drag, sim.oleo.spin_up).

- The classical result (a test configuration derived here as a user model): with the Coulomb sliding
  law, a constant vertical load F_z and a fore-aft rigid axle at constant forward speed V, the wheel
  spins up in t = I_w·V/(μ·F_z·R_e²) and the sliding dissipates ½·I_w·ω² by then.
- Exact symbolic identities of the derivation: the smooth law's peak μmax sits at σp; the Coulomb
  law's rolling force keeps the slip velocity constant (d v_s/dt = 0 identically).
- The full default gear at 45 m/s: the ground drag/vertical ratio never exceeds μmax, the spring-back
  peak is forward, the energy balance (wheel, sliding, fore-aft damping, forward work) closes.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest
import sympy as sp

import sim
from derive import drag as D
from derive.assemble import assemble
from derive.models.nonlinear import drag as drag_description
from sim.errors import InputError
from sim.oleo.drop import drop_test
from sim.oleo.spin_up import coulomb_run

#: the test configuration: a constant tyre load F_z [N] and deflection δ [m] under one wheel
FZ, DELTA = 8.0e4, 0.03

CONFIG = '''
"""Spin-up test configuration: one wheel on a fore-aft rigid axle under a constant vertical load."""
from dataclasses import dataclass

import sympy as sp

from derive.description import ModelDescription, Output
from derive.drag import Iw, LongitudinalFriction, Wheel
from derive.models.nonlinear import DRAG_NAMES
from derive.oleo import EnergyMeter
from derive.symbols import Quantity, param

Fz0 = param("Fz0", "N", "constant vertical tyre load", {fz}, "assumed: test configuration")
d0 = param("d0", "m", "constant tyre deflection", {delta}, "assumed: test configuration")


@dataclass(frozen=True)
class ConstantLoad:
    """A tyre whose load and deflection are constants."""

    name: str

    def force(self, kin):
        return Fz0.symbol

    def compression(self, kin):
        return d0.symbol

    def compression_rate(self, kin):
        return sp.Integer(0)

    def work(self, kin):
        return []

    def states(self):
        return []

    def parameters(self):
        return [Fz0, d0]

    def inputs(self):
        return []

    def outputs(self, kin):
        return {{"tyre_force": (Quantity("tyre_force", "N", "vertical tyre load"), Fz0.symbol)}}


def description():
    tyre = ConstantLoad("tyre")
    friction = LongitudinalFriction("ground_friction", "theta_w", tyre=tyre)
    keys = ("ground_drag_force", "slip_velocity", "lock_force", "rolling_radius", "tyre_force")
    return ModelDescription(
        name="spin_up_rig", title="Wheel spin-up under a constant load (test configuration)",
        bodies=(Wheel("theta_w", Iw),), elements=(tyre, friction),
        blocks=(EnergyMeter((("E_sliding", "sliding", friction.sliding_power),
                             ("E_forward", "forward work", friction.forward_power))),),
        outputs=tuple(Output(k, "N" if k.endswith(("force", "_load")) else "m/s" if k == "slip_velocity" else "m",
                             k, (lambda k: lambda s: s[k])(k)) for k in keys),
        extra={{"drag": DRAG_NAMES}})
'''.format(fz=FZ, delta=DELTA)


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    from derive.user import derive_file

    tmp = tmp_path_factory.mktemp("spin_up_rig")
    (tmp / "rig.py").write_text(textwrap.dedent(CONFIG))
    name = derive_file(tmp / "rig.py", tmp / "models")
    return sim.Model(name, directory=tmp / "models")


@pytest.mark.parametrize("speed", [45.0, 70.0])
def test_coulomb_spin_up_time_and_sliding_energy_are_the_classical_ones(rig, speed):
    prm = rig.params(slip_law=1.0, wheel_phase=1.0, V_fwd=speed)
    p = rig.parameter_vector(prm)
    re = prm.R_w - DELTA / 3
    t_spin = prm.Iw * speed / (prm.mu_c * FZ * re ** 2)          # I_w ω' = μ F_z R_e until ω R_e = V
    dt = 1e-3
    n = int(np.ceil(2 * t_spin / dt))
    X, _, events, phases = coulomb_run(rig, np.zeros(len(rig.state_names)), p, n, dt, 1e-10, 1e-12, 5e-4)
    assert [e.kind for e in events] == ["lock-up"]
    assert events[0].time == pytest.approx(t_spin, rel=1e-6)
    s = dict(zip(rig.state_names, X))
    omega = speed / re
    assert s["theta_w_dot"][-1] == pytest.approx(omega, rel=1e-6)              # rolls on after lock-up
    assert s["E_sliding"][-1] == pytest.approx(0.5 * prm.Iw * omega ** 2, rel=1e-6)
    # the forward work is twice the wheel's energy: half spins the wheel, half is lost in sliding
    assert s["E_forward"][-1] == pytest.approx(prm.Iw * omega ** 2, rel=1e-6)
    assert set(phases[: int(t_spin / dt)]) == {1.0} and phases[-1] == 0.0


# -- the derivation ---------------------------------------------------------------------------
def test_smooth_law_peaks_at_the_stated_slip_and_is_odd():
    s, mu, sp_, c = sp.symbols("sigma mu_max sigma_p C", positive=True)
    f = D.smooth_friction(s, mu, sp_, c)

    def principal(e):   # atan(tan(x)) = x for x = π/(2C) in (0, π/2): C > 1
        return e.replace(lambda a: isinstance(a, sp.atan) and isinstance(a.args[0], sp.tan), lambda a: a.args[0].args[0])

    assert sp.simplify(principal(f.subs(s, sp_)) - mu) == 0            # μ(σp) = μmax exactly
    assert sp.simplify(principal(sp.diff(f, s).subs(s, sp_))) == 0     # a stationary point there
    assert sp.simplify(f.subs(s, -s) + f) == 0                         # odd: the force follows the slip's sign
    # with the defaults the sliding value at full slip is 0.495, which the Coulomb default mu_c = 0.5 rounds
    full = f.subs({s: 1, mu: D.mu_max.default, sp_: D.slip_peak.default, c: D.C_mu.default})
    assert float(full) == pytest.approx(0.495, abs=5e-4) and D.mu_c.default == 0.5


@pytest.fixture(scope="module")
def derived():
    return assemble(drag_description())


def test_rolling_force_keeps_the_slip_velocity_constant(derived):
    """d v_s/dt = ẍ − θ̈·R_e − θ̇·Ṙ_e = 0 in the Coulomb law's rolling phase, for a loaded tyre (exact)."""
    sym = {q.name: q.symbol for q in (*derived.states, *derived.inputs, *derived.parameters)}
    xdot = dict(zip((q.name for q in derived.states), derived.xdot))
    d = sp.Symbol("delta", positive=True)
    loaded = {sym["y"]: sym["z2"] + d}                                  # tyre deflection δ = y − z2 > 0
    rolling = {sym["slip_law"]: 1, sym["wheel_phase"]: 0}
    re = sym["R_w"] - d / 3
    re_dot = -(sym["y_dot"] - sym["z2_dot"]) / 3
    rate = xdot["x2_dot"] - xdot["theta_w_dot"] * re - sym["theta_w_dot"] * re_dot
    assert sp.simplify(rate.subs(rolling).subs(loaded)) == 0


def test_fore_aft_mass_matrix_and_friction_work(derived):
    names = [q.name for q in derived.coordinates]
    assert names == ["z1", "z2", "x2", "theta_w"]
    m2, iw = sp.Symbol("m2", real=True), sp.Symbol("Iw", real=True)
    assert derived.inertia[2, 2] == m2 and derived.inertia[3, 3] == iw and derived.inertia.is_diagonal()


def test_a_fore_aft_coordinate_needs_its_mass():
    with pytest.raises(ValueError, match="fore-aft coordinate needs its mass"):
        D.Wheel("theta_w", D.Iw, fore_aft="x2")


# -- the default gear -------------------------------------------------------------------------
@pytest.fixture(scope="module", params=["smooth", "coulomb"])
def landing(request):
    law = {"smooth": 0.0, "coulomb": 1.0}[request.param]
    return request.param, drop_test(forward_speed=45.0, slip_law=law)


def test_default_gear_drag_figures(landing):
    law, r = landing
    d, o, prm = r.drag, r.outputs, r.params
    mu = prm.mu_max if law == "smooth" else prm.mu_c
    loaded = o["tyre_force"] > 1e3
    assert np.all(o["ground_drag_force"][loaded] <= mu * o["tyre_force"][loaded] * (1 + 1e-9))
    assert d.max_drag_ratio <= mu * (1 + 1e-9)
    assert 0.03 < d.spin_up_time < 0.15                                  # NACA Rep. 1248: tens of ms
    # the spin-up peak is aft, the spring-back peak after it forward
    assert d.spin_up_drag > 0 and d.spring_back_drag > 0 and d.spring_back_time > d.spin_up_drag_time
    k = int(round(d.spring_back_time / r.info["dt"]))
    assert o["strut_drag_load"][k] < 0
    assert d.drag_overshoot == pytest.approx(d.spin_up_drag / d.peak_ground_drag)
    assert d.spin_up_vertical == pytest.approx(np.interp(d.spin_up_drag_time, r.t, o["tyre_force"]), rel=2e-2)
    assert r.energy.relative_residual < 1e-6
    e = r.energy.final()
    assert e["forward_work_j"] > e["sliding_j"] > 0 and e["drag_damping_j"] > 0
    if law == "coulomb":
        assert d.events[0].kind == "lock-up" and d.events[0].time == d.spin_up_time


def test_vertical_response_is_the_nonlinear_gear_s():
    """The drag plane does not feed back into the vertical motion (stated): the vertical figures are the
    nonlinear gear's to the integrator's tolerance."""
    a, b = drop_test(forward_speed=45.0), drop_test("nonlinear", lift_ratio=None)
    assert a.max_stroke == pytest.approx(b.max_stroke, rel=1e-6)
    assert a.peak_tyre_force == pytest.approx(b.peak_tyre_force, rel=1e-6)


def test_forward_speed_refusals():
    with pytest.raises(InputError, match="no wheel rotation"):
        drop_test("nonlinear", forward_speed=45.0)
    with pytest.raises(InputError, match="forward_speed must be > 0"):
        drop_test(forward_speed=0.0)
    with pytest.raises(InputError, match="give the forward speed once"):
        drop_test(forward_speed=45.0, V_fwd=50.0)


def test_cli_json_equals_the_api(tmp_path):
    r = subprocess.run([sys.executable, "-m", "sim.cli", "drop", "--forward-speed", "50", "--slip-law", "coulomb",
                        "--json"], capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    api = drop_test(forward_speed=50.0, slip_law=1.0).figures()
    assert got["model"] == "nonlinear_drag"
    for k, v in api.items():
        if isinstance(v, float):
            assert got["metrics"][k] == pytest.approx(v, rel=1e-12, abs=1e-12), k
        elif k == "phase_events":
            assert [e["time_s"] for e in got["metrics"][k]] == pytest.approx([e["time_s"] for e in v], rel=1e-12)
        else:
            assert got["metrics"][k] == v, k


# -- the landing case and the report ------------------------------------------------------------
@pytest.fixture(scope="module")
def cases():
    from sim.oleo.cases import landing_cases

    return landing_cases("nonlinear_drag")


def test_spin_up_cases_at_vl1_and_1_25_vl2(cases):
    from sim.oleo.drag_cases import HOT_DAY_DELTA, T_STANDARD

    vl1 = D.V_fwd.default
    vl2 = vl1 * np.sqrt((T_STANDARD + 41.0 * 5 / 9) / T_STANDARD)        # TAS at equal EAS on the hot day
    assert HOT_DAY_DELTA == pytest.approx(22.7778, abs=1e-4)
    assert [r.case.forward_speed for r in cases.spin_up] == pytest.approx([vl1, 1.25 * vl2], rel=1e-15)
    for r in cases.spin_up:
        up, back = r.combinations()
        assert up["drag_n"] > 0 > back["drag_n"] and up["time_s"] < back["time_s"]
        k = int(round(up["time_s"] / r.drop.info["dt"]))
        assert up["vertical_n"] == pytest.approx(r.drop.outputs["tyre_force"][k], rel=3e-2)
        assert r.drop.energy.relative_residual < 1e-6
    d = cases.to_dict()
    static = d["static_drag_case"]
    assert static["drag_n"] == pytest.approx(0.25 * max(c["peak_tyre_force_n"] for c in d["cases"] if c["kind"] == "limit"))
    # a faster touchdown needs longer to spin the wheel up: t ~ V at the same friction
    assert cases.spin_up[1].drop.drag.spin_up_time > cases.spin_up[0].drop.drag.spin_up_time


def test_energy_cases_of_the_drag_gear_are_the_vertical_gear_s(cases):
    from sim.oleo.cases import landing_cases

    ref = landing_cases("nonlinear")
    assert not ref.spin_up and "spin_up_cases" not in ref.to_dict()
    for a, b in zip(cases.results, ref.results):
        assert a.load_factor == pytest.approx(b.load_factor, rel=1e-6)


def test_spin_up_case_refusals():
    from sim.oleo.cases import landing_cases
    from sim import LandingSpeeds

    with pytest.raises(InputError, match="no wheel rotation"):
        landing_cases("nonlinear", speeds=LandingSpeeds(45.0))
    with pytest.raises(InputError, match="VL2 must be >= VL1"):
        LandingSpeeds(50.0, 40.0).resolve(45.0)
    with pytest.raises(InputError, match="forward_speed must be > 0"):
        LandingSpeeds(-1.0).resolve(45.0)


def test_cases_cli_json_equals_the_api(cases, tmp_path):
    r = subprocess.run([sys.executable, "-m", "sim.cli", "cases", "--vl1", "45", "--json"], capture_output=True,
                       text=True, timeout=600, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    assert got["model"] == "nonlinear_drag"
    for g, w in zip(got["spin_up_cases"], cases.to_dict()["spin_up_cases"]):
        for key in ("forward_speed_m_s", "spin_up_time_s", "spin_up_drag_n", "spring_back_drag_n", "drag_overshoot"):
            assert g[key] == pytest.approx(w[key], rel=1e-12), key


def test_report_part_quotes_the_cases(cases, tmp_path):
    from sim.report import ReportContext
    from sim.report import spin_up as report

    ctx = ReportContext(tmp_path)
    md = "\n".join(report.part(ctx))
    v = ctx.values["cases"]["spin_up"]
    for got, r in zip(v["cases"], cases.spin_up):
        d = r.drop.drag
        assert got["spin_up_drag_n"] == pytest.approx(d.spin_up_drag, rel=1e-12)
        assert f"| {r.case.name} | {r.case.forward_speed:.1f} | {d.spin_up_time * 1e3:.1f} | " in md
    assert v["energy_balance_residual"] < 1e-6
    assert (tmp_path / "cases_spin_up.png").stat().st_size > 10_000


def test_equilibrium_runs_are_refused_naming_the_drop_test():
    from sim.oleo.equilibrium import static_equilibrium, taxi

    for run in (static_equilibrium, taxi):
        with pytest.raises(InputError, match="runs start at touchdown"):
            run("nonlinear_drag")
