"""optimise_pid's design variables: several feedback signals, passive-run scales, starts, bounds, a spool budget.

References, each independent of the tuning's own assembly:

* the full linearised loop (no structural mode removed): its NumPy eigenvalues, the invariant
  xi + z1 of an integrated body velocity removed here by hand (xi = −z1 substituted, xi dropped),
  and its stationary Wk RMS by the frequency-domain integral (which needs no reduction);
* ``loop_figures_stationary`` (the NumPy Lyapunov path of sim.active.bound.stationary) for the static-gain
  controller and the spool budget;
* an independent passive run (``sim.simulate`` with zero gains) for the scales;
* SymPy: the assembled PID command against the block's equation written out here, with z1'' from
  the body's own equation of motion.

Operating point: the servo-jack gear, 0.10 m bump (the default design runway, 55 m/s), h2 objective on
ISO 8608 class C at the bump's 55 m/s.  IPOPT runs in the default suite: four, shared by fixtures.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
from dataclasses import dataclass

import casadi as ca
import numpy as np
import pytest
import sympy as sp

from derive.assemble import assemble
from derive.controllers import PID, Sensors, sensor
from derive.description import ModelDescription
from derive.elements import Element
from derive.kinematics import Point
from derive.models import active as active_models
from derive.models.quarter import BODY, WHEEL, Fa_max, strut_and_tyre
from derive.symbols import Quantity, sym
from sim import simulate
from sim.active.gains import gain_setup, parse_feedback
from sim.active.h2 import stationary_wk_rms, wk_rms_by_frequency, wk_rms_expression
from sim.active.bound.lqg import loop_figures_stationary
from sim.active.optimise import QUARTER_DESIGN, optimise_pid
from sim.active.options import DesignSpec, GainSpec
from sim.cli import main
from sim.core.model import Model
from sim.covariance import ShapingFilter
from sim.errors import InputError, NoUltimateGainError, ParameterError
from sim.runway import Bump

SPEED, ROUGHNESS = 55.0, "C"       # the h2 objective's runway: the bump's ground speed [m/s], ISO 8608 class
BUMP = Bump(height=0.10)           # the design runway of optimise_pid (its default)
T_END = 10.0                       # the design run [s]
FLOOR = 0.25                       # the quarter design's damping floor [-] (QUARTER_DESIGN)
MARGIN = 0.1                       # the decay margin [1/s] (DesignSpec's default)
ZETA_TOL = 1e-6                    # an active floor ends on it within IPOPT's constraint tolerance [-]
ZERO = 1e-9                        # a structural eigenvalue is exactly 0 [1/s]; the loops' others are >= 0.8 1/s
#: the PID on the body velocity (every other selection weight 0)
BODY_VELOCITY = {"w_bd": 0.0, "w_bv": 1.0}
#: a given start inside the decay margin for the body-velocity PID [m/(m/s), m/m, m/(m/s²)]
GIVEN = {"Kp": 0.008, "Ki": 0.08, "Kd": 0.003}


@pytest.fixture(scope="module")
def model():
    return Model("active")


@pytest.fixture(scope="module")
def xv_max(model):
    return float(model.params().xv_max)


@pytest.fixture(scope="module")
def velocity():
    """The H2-optimal PID on the body velocity (start found on rays of the scales)."""
    return optimise_pid("active", "body_velocity", objective="h2")


@pytest.fixture(scope="module")
def two_signals():
    """``landing-gear optimise --feedback body_velocity,body_displacement --objective h2 --json``, in-process."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(["optimise", "--feedback", "body_velocity,body_displacement", "--objective", "h2", "--json"])
    assert code == 0
    return json.loads(out.getvalue())


@pytest.fixture(scope="module")
def static_gains():
    """A static-gain controller Kp, Kd, Ks_st on body velocity and stroke: Ki = 0 stays 0."""
    return optimise_pid("active", "body_velocity,stroke", objective="h2", gains=GainSpec(gains=("Kp", "Kd", "Ks_st")))


@pytest.fixture(scope="module")
def passive_run(model):
    """The passive run of the scales: zero gains, the body-velocity selection, the design bump, 1 ms."""
    return simulate(model, model.params(**BODY_VELOCITY), runway=BUMP, t_end=T_END, dt=1e-3)


def _rms(v):
    return float(np.sqrt(np.mean(np.asarray(v, float) ** 2)))


def _loop(model, values):
    """(A, B of [y, ẏ], C of [z1'', xv], state names) of the full loop of the body-velocity PID at ``values``."""
    lin = model.linearise(model.params(**BODY_VELOCITY, **values), outputs=["body_acceleration", "spool"])
    cols = [lin.input_names.index("y"), lin.input_names.index("y_dot")]
    return lin.A, lin.B[:, cols], lin.C, list(lin.state_names)


def _without_set_point(A, B, C, names):
    """The loop without the invariant xi + z1 (xi' = −z1'): xi = −z1 substituted, xi dropped (written out here)."""
    i, z1 = names.index("xi"), names.index("z1")
    A, C = A.copy(), C.copy()
    A[:, z1] -= A[:, i]
    C[:, z1] -= C[:, i]
    keep = [k for k in range(len(names)) if k != i]
    return A[np.ix_(keep, keep)], B[keep], C[:, keep]


def _match(found, expected, rel):
    """Every expected eigenvalue has its own found one within ``rel`` of the largest modulus."""
    left, scale = list(found), max(abs(np.asarray(expected)))
    for lam in expected:
        k = int(np.argmin([abs(f - lam) for f in left]))
        assert abs(left.pop(k) - lam) <= rel * scale, (lam, found)


def _must_show(model, values, objective, reported_zeta):
    A, B, C, names = _loop(model, values)
    full = np.linalg.eigvals(A)
    zeros = full[np.abs(full) < ZERO]
    assert zeros.size == 1, f"expected one structural zero mode, found {np.sort_complex(full)}"
    Ar, Br, Cr = _without_set_point(A, B, C, names)
    lam = np.linalg.eigvals(Ar)
    _match(full[np.abs(full) >= ZERO], lam, 1e-9)            # the removed mode is the exact zero
    zeta = -lam.real / np.abs(lam)
    assert zeta.min() >= FLOOR - ZETA_TOL and lam.real.max() < -MARGIN, np.sort_complex(lam)
    assert zeta.min() == pytest.approx(reported_zeta, abs=1e-9)
    wk = wk_rms_by_frequency(A, B, C[:1], shaping=ShapingFilter(SPEED, ROUGHNESS))
    assert objective == pytest.approx(wk, rel=1e-6)
    return zeta.min()


def test_body_velocity_h2_is_damped_and_its_figure_is_the_full_loops(model, velocity):
    assert velocity.status == "Solve_Succeeded" and velocity.settings["structural_modes_removed"] == 1
    _must_show(model, velocity.values, velocity.objective, velocity.conditions["nominal"]["min_damping_ratio"])
    assert velocity.settings["start"].startswith("found: ")
    # the figure docs/guide/active.md quotes, below the passive gear's 0.6724 m/s²
    assert velocity.objective == pytest.approx(0.41638, rel=1e-4) and velocity.objective < velocity.objective_passive


def test_two_signals_from_the_cli_name_every_gain_and_are_damped(model, two_signals):
    d = two_signals
    names = d["settings"]["gains"]
    assert names == ["Kp", "Ki", "Kd", "Ks_bd"] and {"kp", "ki", "kd", "ks_bd"} <= set(d)
    assert d["status"] == "Solve_Succeeded" and d["settings"]["feedback"] == "body_velocity,body_displacement"
    values = {n: d[n.lower()] for n in names}
    _must_show(model, values, d["objective"], d["conditions"]["nominal"]["min_damping_ratio"])
    assert d["objective"] == pytest.approx(0.37501, rel=1e-4)


def test_a_start_that_leaves_the_jack_drifting_is_refused_and_a_given_start_is_used(model):
    # pure velocity feedback (Ki = Kd = 0) leaves the jack's drift at s = 0: once NoUltimateGainError
    with pytest.raises(InputError, match=r"margin.*< -0\.1 1/s") as err:
        optimise_pid("active", feedback="body_velocity", objective="h2", start={"Kp": 0.01, "Ki": 0.0, "Kd": 0.0})
    assert not isinstance(err.value, NoUltimateGainError)
    spec = DesignSpec().with_defaults(**QUARTER_DESIGN)
    setup, how, _ = gain_setup(model, model.params(**BODY_VELOCITY, require_stable=0.0), "body_velocity",
                               GainSpec(start=GIVEN), spec, BUMP, T_END)
    assert how == "given" and dict(zip(setup.names, setup.theta0 * setup.scale)) == pytest.approx(GIVEN, rel=1e-12)


def test_passive_scales_give_a_full_command_at_the_signals_rms(model, xv_max, velocity, two_signals, passive_run):
    r = passive_run
    v, ef, xi = (np.asarray(r.states[k]) for k in ("z1_dot", "ef", "xi"))
    tau_f = float(model.params().tau_f)
    signal = {"Kp": _rms(v), "Ki": _rms(xi), "Kd": _rms((-v - ef) / tau_f)}   # e = −z1'; ∫e; (e − ef)/τf
    for k, s in velocity.settings["scales"].items():
        assert s * signal[k] == pytest.approx(xv_max, rel=1e-9), k
    assert two_signals["settings"]["scales"]["Ks_bd"] * _rms(r.outputs["body_displacement"]) == pytest.approx(
        xv_max, rel=1e-9)
    assert velocity.settings["scale_rule"] == "passive"


def test_a_given_scale_is_used_and_the_held_jack_takes_a_signal_of_its_unit(model, xv_max, velocity, passive_run):
    spec, base = DesignSpec().with_defaults(**QUARTER_DESIGN), model.params(**BODY_VELOCITY, require_stable=0.0)
    setup, _, _ = gain_setup(model, base, "body_velocity", GainSpec(scales={"Kp": 0.02}, start=GIVEN), spec, BUMP,
                             T_END)
    passive = velocity.settings["scales"]
    assert setup.scale.tolist() == pytest.approx([0.02, passive["Ki"], passive["Kd"]], rel=1e-12)
    # the jack is held in the passive run (xv = 0, so d = 0): its scale is the largest RMS of the
    # signals of its unit [m] (sim.active.gains.passive_scales)
    r = passive_run
    assert not np.any(np.asarray(r.outputs["jack_extension"]))
    setup, _, _ = gain_setup(model, base, "body_velocity,jack_displacement", GainSpec(start=GIVEN), spec, BUMP, T_END)
    largest = max(_rms(r.outputs[k]) for k in ("body_displacement", "stroke"))
    assert setup.names[-1] == "Ks_jd" and setup.scale[-1] * largest == pytest.approx(xv_max, rel=1e-9)


def test_the_static_gain_controller_evaluates_at_ki_zero(model, static_gains):
    r = static_gains
    assert r.status == "Solve_Succeeded" and "Ki" not in r.values and r.settings["structural_modes_removed"] == 1
    values = {**r.values, "Ki": 0.0}
    wk, _, _ = loop_figures_stationary(model, model.params(**BODY_VELOCITY, **values), ROUGHNESS, SPEED)
    assert r.objective == pytest.approx(wk, rel=1e-8) and r.objective == pytest.approx(0.29903, rel=1e-4)
    A, B, C, names = _loop(model, values)
    shaping = ShapingFilter(SPEED, ROUGHNESS)
    # the full loop at Ki = 0 (xi a pure integrator nothing reads: once an UnstableError) is evaluated without it
    assert stationary_wk_rms(A, B, C[:1], shaping=shaping) == pytest.approx(wk, rel=1e-8)
    keep = [k for k, s in enumerate(names) if s != "xi"]  # nothing reads xi at Ki = 0: drop it
    Ar, Br, cr = A[np.ix_(keep, keep)], B[keep], C[:1, keep]
    graph = wk_rms_expression(ca.DM(Ar), ca.DM(Br), ca.DM(cr), shaping, (Ar, Br, cr, np.zeros((1, 2))))
    assert float(ca.Function("h2", [], [graph])()["o0"]) == pytest.approx(wk, rel=1e-8)
    assert stationary_wk_rms(Ar, Br, cr, shaping=shaping) == pytest.approx(wk, rel=1e-8)
    assert wk_rms_by_frequency(A, B, C[:1], shaping=shaping) == pytest.approx(wk, rel=1e-6)


def test_the_spool_budget_holds_at_the_optimum(model, xv_max, velocity):
    budget = xv_max / 3     # 3σ(xv) = x_v,max, the budget of the H2 bound; the velocity PID needs 2.6 × it unbudgeted
    r = optimise_pid("active", "body_velocity", objective="h2", rms_spool=budget, start=GIVEN)
    assert r.status == "Solve_Succeeded" and r.settings["start"] == "given" and r.start == pytest.approx(GIVEN)
    s_xv = r.conditions["nominal"]["stationary_rms_spool_m"]
    wk, ref, _ = loop_figures_stationary(model, model.params(**BODY_VELOCITY, **r.values), ROUGHNESS, SPEED)
    assert s_xv <= budget * (1 + 1e-6) and s_xv == pytest.approx(ref, rel=1e-8)
    assert r.objective == pytest.approx(wk, rel=1e-8)
    _, s_free, _ = loop_figures_stationary(model, model.params(**BODY_VELOCITY, **velocity.values), ROUGHNESS, SPEED)
    assert s_free > 2 * budget and s_xv == pytest.approx(budget, rel=1e-6) and r.objective > velocity.objective
    with pytest.raises(InputError, match="rms_spool must be > 0"):
        DesignSpec(rms_spool=-1.0)
    for objective in ("wk", None):                                       # None: the quarter gear's default, "wk"
        with pytest.raises(InputError, match="applies to objective='h2'"):
            optimise_pid("active", objective=objective, rms_spool=budget)


@pytest.mark.parametrize("kwargs, match", [
    ({"scales": "zn"}, "scales must be one of passive, ziegler_nichols"),
    ({"scales": {"Kp": -1.0}}, r"scales\['Kp'\] must be > 0"),
    ({"start": "best"}, "start must be one of auto, ziegler_nichols, search"),
    ({"bounds": {"Kp": (0.02, 0.01)}}, "lower < upper"),
    ({"bounds": {"Kp": 0.01}}, r"\(lower, upper\) pair"),
    ({"gains": "Kp"}, "non-empty tuple of gain names"),
    ({"gains": ()}, "non-empty tuple of gain names"),
    ({"signed": 1}, "signed must be True or False"),
])
def test_gain_spec_refuses_nonsense(kwargs, match):
    with pytest.raises(InputError, match=match):
        GainSpec(**kwargs)


def test_a_non_finite_start_is_refused():
    with pytest.raises(ParameterError, match=r"start\['Kp'\] must be finite"):   # sim.errors.check_finite's error
        GainSpec(start={"Kp": math.nan})


@pytest.mark.parametrize("feedback, gains, match", [
    ("body_velocity", GainSpec(gains=("Kp", "Kx")), "unknown gain 'Kx'"),
    ("body_velocity", GainSpec(bounds={"Ks_st": (0.0, 1.0)}, start=GIVEN), "bounds name gain 'Ks_st', which is not tuned"),
    ("body_velocity", GainSpec(start={"Ks_st": 0.1}), "start gain 'Ks_st' is not tuned"),
    ("body_velocity", GainSpec(start={**GIVEN, "Kp": -0.001}), "outside the gain bounds"),
    ("body_velocity", GainSpec(start=GIVEN, scales="ziegler_nichols"), "ultimate gain"),
])
def test_gain_settings_are_checked_before_ipopt(model, feedback, gains, match):
    exc = NoUltimateGainError if match == "ultimate gain" else InputError
    with pytest.raises(exc, match=match):
        optimise_pid("active", feedback, objective="h2", gains=gains)


def test_signed_gains_open_the_pid_bounds(model):
    spec, base = DesignSpec().with_defaults(**QUARTER_DESIGN), model.params(**BODY_VELOCITY, require_stable=0.0)
    start = {**GIVEN, "Kp": -0.001}
    setup, how, _ = gain_setup(model, base, "body_velocity,stroke", GainSpec(signed=True, start=start), spec, BUMP, T_END)
    assert how == "given" and np.all(np.isneginf(setup.lower)) and np.all(np.isposinf(setup.upper))
    setup, _, _ = gain_setup(model, base, "body_velocity,stroke", GainSpec(start=GIVEN), spec, BUMP, T_END)
    assert setup.lower.tolist() == [0.0, 0.0, 0.0, -math.inf]           # a static gain takes either sign


@pytest.mark.parametrize("feedback, match", [
    ("body_velocity,gyro", "unknown feedback signal 'gyro'"),
    ("stroke,stroke", "feedback names a signal twice"),
    ("body_velocity,", "feedback must name one or more signals"),
])
def test_feedback_parse_errors_are_typed_and_reach_the_cli(model, feedback, match, capsys):
    with pytest.raises(InputError, match=match):
        parse_feedback(model, feedback)
    assert main(["optimise", "--feedback", feedback, "--objective", "h2"]) == 1
    assert match in capsys.readouterr().err
    assert parse_feedback(model, "body_velocity,stroke,jack_displacement") == (
        "body_velocity", ("stroke", "jack_displacement"))


@pytest.mark.slow
def test_a_binding_bound_holds_the_optimum_on_it(velocity):
    cap = 0.01   # Kp [m/(m/s)], below the unbounded optimum's 0.0119
    r = optimise_pid("active", "body_velocity", objective="h2", gains=GainSpec(bounds={"Kp": (0.0, cap)}))
    assert r.status == "Solve_Succeeded" and velocity.values["Kp"] > cap
    assert r.values["Kp"] == pytest.approx(cap, rel=1e-9) and r.objective > velocity.objective
    assert r.constraints["min_damping_ratio"] >= FLOOR - ZETA_TOL


# ---- derive: the PID block's command with its static gains, and the algebraic loop -------------------------

def _raw_command_identity(desc, parallel: bool):
    d = assemble(desc)
    out = {q.name: e for q, e in d.outputs}
    raw, z1, z2, v1, v2 = out["control_raw"], sym("z1"), sym("z2"), sym("z1_dot"), sym("z2_dot")
    # the body's equation of motion written here: m1 z1'' = strut force (+ the parallel actuator's)
    acc = (out["strut_force"] + (out["actuator_force"] if parallel else 0)) / sym("m1")
    assert sp.simplify(sp.expand(out["body_acceleration"] - acc)) == 0
    signals = {"ba": acc, "bv": v1, "bd": z1, "st": z1 - z2, "sv": v1 - v2, "jd": sym("d")}
    present = [k for k in signals if sym(f"Ks_{k}") in raw.free_symbols]
    assert present == (["ba", "bv", "bd", "st", "sv"] + ([] if parallel else ["jd"]))
    e = sym("r") - sum(sym(f"w_{k}") * signals[k] for k in signals if sym(f"w_{k}") in raw.free_symbols)
    expected = (sym("Kp") * e + sym("Ki") * sym("xi") + sym("Kd") * (e - sym("ef")) / sym("tau_f")
                - sum(sym(f"Ks_{k}") * signals[k] for k in present))
    assert sym("z1_ddot") not in raw.free_symbols
    assert sp.simplify(sp.expand(raw - expected)) == 0
    return d


@pytest.mark.parametrize("build, parallel", [
    (active_models.force_pid, True),
    pytest.param(active_models.servo_pid, False, marks=pytest.mark.slow),   # its SymPy assembly takes ~15 s
])
def test_the_pid_command_is_the_block_equation_with_the_body_acceleration(build, parallel):
    d = _raw_command_identity(build(), parallel)
    if parallel:   # the clamp acts on the integral term's push Ki·e, so a negative Ki is clamped the right way
        xi_dot = d.xdot[[s.name for s in d.states].index("xi")]
        F = Fa_max.default   # the force limit [N]
        rest = {s.symbol: 0.0 for s in d.states if s.name != "xi"} | {sym("y"): 0.0, sym("y_dot"): 0.0}
        for ki, r, held in ((2 * F, 1.0, True), (2 * F, -1.0, False), (-2 * F, 1.0, True), (-2 * F, -1.0, False)):
            vals = {**rest, sym("xi"): 1.0, sym("Ki"): ki, sym("Kp"): 0.0, sym("Kd"): 0.0, sym("r"): r,
                    sym("Fa_max"): F, sym("tau_f"): 0.002}
            assert float(xi_dot.subs(vals)) == (0.0 if held else r), (ki, r)


@dataclass(frozen=True)
class _DirectForce(Element):
    """A parallel force actuator without a lag: its force is the command itself (test only)."""

    command: str = "u"

    def force(self, kin):
        return sym(self.command)

    def inputs(self):
        return [Quantity(self.command, "N", "force command")]


def test_a_measured_acceleration_the_command_enters_directly_is_an_algebraic_loop():
    sensors = Sensors((sensor("body_acceleration"),))
    pid = PID(Point("z1"), Point("z2"), limit=Fa_max, output="u", sensors=sensors)
    desc = ModelDescription(name="quarter_direct_force_pid", title="direct force, PID on z1''", bodies=(BODY, WHEEL),
                            elements=(*strut_and_tyre(), _DirectForce("actuator", Point("z1"), Point("z2"))),
                            blocks=(pid, sensors))
    with pytest.raises(ValueError, match=r"acceleration \(z1_ddot.*algebraic loop"):
        assemble(desc)
