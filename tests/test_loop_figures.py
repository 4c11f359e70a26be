"""Loop figures (sim.active.loop): the extracted loop, margins, Ms and poles against independent computations."""

import json
import math

import control
import numpy as np
import pytest

from sim.active.loop import LoopFigures, broken_loop, figures_of, loop_figures
from sim.active.ziegler_nichols import ziegler_nichols
from sim.errors import InputError, UnknownParameterError
from sim.core.model import Model

#: half the quarter ZN gains on both gears: stable (tests/test_aircraft_active.py)
AIRCRAFT_GAINS = {"Kp_nose": 7.4e-3, "Ki_nose": 1.4e-2, "Kd_nose": 9.6e-4,
                  "Kp_main": 7.4e-3, "Ki_main": 1.4e-2, "Kd_main": 9.6e-4}


@pytest.fixture(scope="module", params=["active", "active_force_pid"])
def quarter(request):
    """(model, ZN PID parameters) of a quarter gear."""
    m = Model(request.param)
    zn = ziegler_nichols(m, "body_displacement", confirm=False)
    return m, m.params(Kp=zn.kp, Ki=zn.ki, Kd=zn.kd)


def matched(a, b):
    """Largest relative distance |λa − λb|/|λb| after pairing each λb with its nearest λa (one to one)."""
    a, worst = list(a), 0.0
    for v in b:
        k = int(np.argmin(np.abs(np.array(a) - v)))
        worst = max(worst, abs(a.pop(k) - v) / max(abs(v), 1e-300))
    return worst


def solved_transfer(loop, w):
    """L(jω) = −cᵀ (jωI − A0)⁻¹ b by batched complex solves, written here (not the module's evaluation)."""
    n = len(loop.b)
    out = []
    for chunk in np.array_split(w, max(1, len(w) // 10_000)):
        M = 1j * chunk[:, None, None] * np.eye(n)[None] - loop.A0[None]
        out.append(-np.einsum("i,ki->k", loop.c, np.linalg.solve(M, np.tile(loop.b, (len(chunk), 1))[..., None])[..., 0]))
    return np.concatenate(out)


def test_command_enters_rank_one_along_the_actuator_row(quarter):
    m, p = quarter
    loop = broken_loop(m, p)
    assert loop.rank_ratio < 1e-12
    state = "xv" if m.alias.startswith("active_servo") else "Fa"
    assert loop.command_state == state
    k = m.state_names.index(state)
    others = np.delete(loop.b, k)
    assert np.max(np.abs(others)) <= 1e-12 * abs(loop.b[k]), "b must point along the actuator equation only"
    # the actuator lag x' = (u − x)/τ: the xi column of b cᵀ is Ki/τ (τ = tau_v or tau_a)
    tau = p.tau_v if state == "xv" else p.tau_a
    assert loop.b[k] * loop.c[m.state_names.index("xi")] == pytest.approx(p.Ki / tau, rel=1e-12)


def test_closing_the_extracted_loop_reproduces_the_closed_loop_poles(quarter):
    m, p = quarter
    loop = broken_loop(m, p)
    lam = np.linalg.eigvals(m.linearise(p, outputs=()).A)
    assert matched(np.linalg.eigvals(loop.A0 + np.outer(loop.b, loop.c)), lam) < 1e-9
    # and the loop really is open: A0 keeps the free integrators, PID xi (and the servo jack's d' = Q/Aj)
    assert np.sum(np.abs(np.linalg.eigvals(loop.A0)) < 1e-6) == (2 if "xv" in m.state_names else 1)


def test_gain_and_phase_margins_are_where_the_loop_says(quarter):
    m, p = quarter
    loop = broken_loop(m, p)
    f = figures_of(loop)
    assert f.stable and f.gain_margin > 1 and f.phase_margin_deg > 0
    # the gain margin puts a closed-loop pole on the imaginary axis at the phase crossover
    lam = np.linalg.eigvals(loop.A0 + f.gain_margin * np.outer(loop.b, loop.c))
    v = lam[np.argmin(np.abs(lam - 1j * f.phase_crossover_rad_s))]
    assert abs(v.real) < 1e-6 * abs(v)
    assert v.imag == pytest.approx(f.phase_crossover_rad_s, rel=1e-6)
    # |L| = 1 and ∠L = −180° + PM at the gain crossover (python-control's evaluation of the state space)
    L = complex(loop.to_control()(1j * f.gain_crossover_rad_s))
    assert abs(L) == pytest.approx(1.0, rel=1e-6)
    assert np.remainder(np.angle(L, deg=True) - (-180.0 + f.phase_margin_deg) + 180.0, 360.0) - 180.0 == \
        pytest.approx(0.0, abs=1e-6)
    assert f.gain_margin_db == pytest.approx(20 * math.log10(f.gain_margin), rel=1e-12)
    assert f.delay_margin_s == pytest.approx(math.radians(f.phase_margin_deg) / f.gain_crossover_rad_s, rel=1e-12)


def test_margins_agree_with_python_control_polynomial_method():
    m = Model("active")
    zn = ziegler_nichols(m, "body_displacement", confirm=False)
    loop = broken_loop(m, Kp=zn.kp, Ki=zn.ki, Kd=zn.kd)
    f = figures_of(loop)
    gm, pm, sm, wpc, wgc, wms = control.stability_margins(loop.to_control())
    assert (f.gain_margin, f.phase_crossover_rad_s) == pytest.approx((gm, wpc), rel=1e-8)
    assert (f.phase_margin_deg, f.gain_crossover_rad_s) == pytest.approx((pm, wgc), rel=1e-8)
    assert f.sensitivity_peak == pytest.approx(1 / sm, rel=1e-8)


def test_sensitivity_peak_bounds_a_brute_force_scan(quarter):
    m, p = quarter
    loop = broken_loop(m, p)
    f = figures_of(loop)
    w = np.logspace(-3, 4, 200_000)  # rad/s: 1e-3 below the slowest and past the fastest pole (500 rad/s)
    S = np.abs(1.0 / (1.0 + solved_transfer(loop, w)))
    assert f.sensitivity_peak >= S.max() * (1 - 1e-12)
    assert f.sensitivity_peak <= S.max() * (1 + 1e-4)
    assert f.sensitivity_peak_rad_s == pytest.approx(w[np.argmax(S)], rel=1e-4)


def test_loop_transfer_against_the_reference_to_command_transfer(quarter):
    """r → u_raw of the closed loop is C/(1 + L), with C(s) = Kp + Ki/s + Kd s/(τf s + 1) from the parameters."""
    m, p = quarter
    loop = broken_loop(m, p)
    lin = m.linearise(p, outputs=["control_raw"]).select(inputs=["r"])
    w = np.array([0.3, 1.0, 2.3, 6.0, 30.0, 440.0])  # rad/s: below, at and above the crossovers
    s = 1j * w
    T = np.array([(lin.C @ np.linalg.solve(si * np.eye(len(lin.A)) - lin.A, lin.B))[0, 0] + lin.D[0, 0] for si in s])
    C = p.Kp + p.Ki / s + p.Kd * s / (p.tau_f * s + 1)
    L_ref = C / T - 1.0
    # relative to the return difference 1 + L = C/T: C/T − 1 cancels where |L| << 1 (440 rad/s)
    assert np.max(np.abs(loop.transfer(w) - L_ref) / np.abs(1.0 + L_ref)) < 1e-8


def test_aircraft_loop_at_a_time():
    m = Model("pitch_active")
    p = m.params(**AIRCRAFT_GAINS)
    res = loop_figures(m, p)
    assert [lp.gear for lp in res.loops] == ["nose", "main"]
    lam = np.linalg.eigvals(m.linearise(p, outputs=()).A)
    A_open = m.linearise(p.replace(**{k: 0.0 for k in AIRCRAFT_GAINS}), outputs=()).A
    for g, f in zip(("nose", "main"), res.loops):
        loop = broken_loop(m, p, gear=g)
        assert loop.command_state == f"xv_{g}"
        assert matched(np.linalg.eigvals(loop.closed), lam) < 1e-9, g
        other = "main" if g == "nose" else "nose"
        k = m.state_names.index(f"xv_{other}")
        assert np.max(np.abs(loop.A0[k] - A_open[k])) > 0, f"{other}'s loop must stay closed while {g}'s is broken"
        # the other gear closed: r_g → control_raw_g is C_g/(1 + L_g) as on the quarter gear
        lin = m.linearise(p, outputs=[f"control_raw_{g}"]).select(inputs=[f"r_{g}"])
        w = np.array([0.5, f.gain_crossover_rad_s, 5.0, 50.0])
        T = np.array([(lin.C @ np.linalg.solve(1j * x * np.eye(16) - lin.A, lin.B))[0, 0] + lin.D[0, 0] for x in w])
        kp, ki, kd, tf = (getattr(p, f"{n}_{g}") for n in ("Kp", "Ki", "Kd", "tau_f"))
        C = kp + ki / (1j * w) + kd * 1j * w / (tf * 1j * w + 1)
        assert np.max(np.abs(loop.transfer(w) - (C / T - 1.0)) / np.abs(C / T)) < 1e-8, g
        lam_gm = np.linalg.eigvals(loop.A0 + f.gain_margin * np.outer(loop.b, loop.c))
        v = lam_gm[np.argmin(np.abs(lam_gm - 1j * f.phase_crossover_rad_s))]
        assert abs(v.real) < 1e-6 * abs(v) and v.imag == pytest.approx(f.phase_crossover_rad_s, rel=1e-6), g
        assert f.stable and f.gain_margin > 1 and f.phase_margin_deg > 0
    json.dumps(res.to_dict(), allow_nan=False)


def test_closed_loop_poles_table(quarter):
    m, p = quarter
    res = loop_figures(m, p)
    lam = np.linalg.eigvals(m.linearise(p, outputs=()).A)
    poles = res.poles
    n_pairs = int(np.sum(lam.imag > 0))
    assert len(poles.eigenvalues) == len(lam) - n_pairs, "one row per conjugate pair"
    assert np.all(np.diff(poles.natural_frequency_rad_s) >= 0)
    assert poles.min_damping == pytest.approx(float(np.min(-lam.real / np.abs(lam))), rel=1e-12)
    # the derivative filter's pole (≈ −1/τf, 500 rad/s) is the fastest and lives in the filter state
    assert poles.dominant_state[-1] == "ef"
    assert poles.natural_frequency_rad_s[-1] == pytest.approx(1 / p.tau_f, rel=0.05)
    rows = poles.rows()
    assert rows[0].keys() >= {"real_1_s", "imag_rad_s", "damping_ratio", "natural_frequency_rad_s", "dominant_state"}
    json.dumps(res.to_dict(), allow_nan=False)
    assert "quarter gear: GM" in res.summary()


def test_infinite_margins_are_null_in_json():
    f = LoopFigures(None, math.inf, math.inf, math.nan, math.inf, math.nan, 1.0, 0.0, math.inf, True)
    d = f.to_dict()
    assert d["gain_margin"] is None and d["phase_crossover_rad_s"] is None and d["phase_margin_deg"] is None
    assert d["sensitivity_peak"] == 1.0 and d["stable"] is True
    assert "GM inf" in f.summary() and "PM inf" in f.summary()


@pytest.mark.parametrize("model, message", [
    ("passive", "is not a quarter gear with a PID controller; expected one of active_servo_pid, active_force_pid"),
    ("pitch", "has no gear with a PID controller; expected an aircraft with PID gears (pitch_active)"),
])
def test_models_without_a_pid_block_are_refused(model, message):
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        loop_figures(model)


def test_bad_gains_and_parameters_are_refused():
    with pytest.raises(InputError, match="its loop is open"):
        loop_figures("active")  # default gains are all 0
    with pytest.raises(UnknownParameterError):
        loop_figures("active", Kq=1.0)
    with pytest.raises(InputError, match="no PID loop for gear 'tail'"):
        broken_loop("pitch_active", gear="tail", **AIRCRAFT_GAINS)
