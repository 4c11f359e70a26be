"""Issue 16: drop test with the recoil orifice and a nonlinear tyre curve against an independent SciPy solution.

The reference (:func:`scipy_drop`) integrates the drop-test ODE of derive/oleo.py and
derive/models/nonlinear.py written out here in plain NumPy/math (no sim model functions, no CasADi,
no generated code; only the parameter *values* are read from the parameter set):

    m1 z1'' = Fs − m1 g + λ m1 g,   m2 z2'' = −Fs + Ft − m2 g,   Fs = Fair + Fh + Ff + Fstop,  s = z2 − z1
    Fh = ρ Ah³ s'|s'|/2 · [Gc + r (1 − w)(Gr − Gc)],  Gc = 1/(Cd Ao(s))²,  Gr = 1/(Cdr Ar)²,
    w = (1 + tanh(s'/vε))/2,  Ft = max(k2 δ + k2q δ² + k2c δ³ + c2 δ', 0) for δ = −z2 > 0, else 0.

The gear under test has the recoil orifice on (r = 1, Ar = 0.5 Ao, Cdr = Cd) and the quadratic tyre
k2q = 2·10⁷ N/m² on the default k2 = 10⁶ N/m: at the peak tyre deflection of this drop (≈ 60 mm)
the quadratic term 2·10⁷ δ² ≈ 72 kN exceeds the linear 10⁶ δ ≈ 60 kN, i.e. the secant stiffness is
more than twice the initial one (checked in the test, not just claimed).
"""

import math

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from sim.core.model import Model
from sim.oleo.drop import drop_test

MODEL = Model("nonlinear")
DEFAULTS = MODEL.params()
K2Q = 2.0e7  # N/m², quadratic tyre coefficient (see the module docstring)
RECOIL_GEAR = dict(recoil=1, Ar=0.5 * DEFAULTS.Ao, Cdr=DEFAULTS.Cd, k2q=K2Q)
T_END = 1.5  # s, drop_test's default run length


def scipy_drop(p, v0: float, t_end: float = T_END) -> dict:
    """Independent solution of the drop test for parameters ``p`` (a ParameterGroup, values only).

    LSODA at rtol 1e-10, atol 1e-12, max step 0.2 ms (< the 0.5 ms that drop_test uses, so no stop
    engagement or contact change is stepped over), with events for the lift-off (δ = −z2 falling
    through 0) and for the stroke maxima (s' falling through 0).  An extra state integrates the
    strut work ∫Fs ds = ∫Fs s' dt, so the efficiency's numerator is exact to the tolerance.
    Peaks are taken on the dense output at 10 µs spacing (a peak of curvature ω² sampled at h is
    low by at most (ω h)²/8 of its value: 1e-8 for the ~30 rad/s force humps, 5e-6 even for the
    620 rad/s wheel-on-stop mode, √(kstop/m2), of a bottoming spike).
    """
    pin_s, pin_a = np.asarray(p.pin_s, float), np.asarray(p.pin_a, float)
    gr = 1.0 / (p.Cdr * p.Ar) ** 2

    def strut_tyre(z1, z2, v1, v2):
        """(Fs, Ft, Fh) [N]; scalar or NumPy arrays."""
        s, sd = z2 - z1, v2 - v1
        fair = p.P0 * p.Aa * (p.V0 / (p.V0 - p.Aa * s)) ** p.n
        gc = 1.0 / (p.Cd * (p.Ao - np.interp(s, pin_s, pin_a))) ** 2
        w = 0.5 * (1.0 + np.tanh(sd / p.v_eps))
        fh = p.rho * p.Ah ** 3 * sd * np.abs(sd) / 2 * (gc + p.recoil * (1.0 - w) * (gr - gc))
        ff = p.mu * fair * np.tanh(sd / p.v_eps)
        stop = np.where(s < 0, p.kstop * s + p.cstop * sd,
                        np.where(s > p.s_max, p.kstop * (s - p.s_max) + p.cstop * sd, 0.0))
        d, dd = -z2, -v2
        fc = p.k2 * d + p.k2q * d ** 2 + p.k2c * d ** 3
        ft = np.where(d > 0, np.maximum(fc + p.c2 * dd, 0.0), 0.0)
        return fair + fh + ff + stop, ft, fh

    def rhs(t, x):
        z1, z2, v1, v2, _ = x
        fs, ft, _ = strut_tyre(z1, z2, v1, v2)
        fs, ft = float(fs), float(ft)
        return [v1, v2, (fs - p.m1 * p.g + p.lam * p.m1 * p.g) / p.m1, (-fs + ft - p.m2 * p.g) / p.m2,
                fs * (v2 - v1)]

    def liftoff(t, x):
        return -x[1]

    def stroke_max(t, x):
        return x[3] - x[2]

    liftoff.direction = -1
    stroke_max.direction = -1
    x0 = [p.P0 * p.Aa / p.kstop, 0.0, -v0, -v0, 0.0]  # preloaded top-out, tyre touching, both at −v0
    sol = solve_ivp(rhs, (0.0, t_end), x0, method="LSODA", rtol=1e-10, atol=1e-12, max_step=2e-4,
                    dense_output=True, events=(liftoff, stroke_max))
    assert sol.success, sol.message
    t = np.linspace(0.0, t_end, round(t_end / 1e-5) + 1)
    z1, z2, v1, v2, _ = sol.sol(t)
    fs, ft, _ = strut_tyre(z1, z2, v1, v2)
    s = z2 - z1
    # the end of the compression stroke: the s' = 0 crossing with the largest stroke
    te = sol.t_events[1]
    xe = sol.y_events[1]
    k = int(np.argmax(xe[:, 1] - xe[:, 0]))
    t_c, s_c, work = te[k], xe[k, 1] - xe[k, 0], xe[k, 4]
    comp = t <= t_c
    t_lo, x_lo = sol.t_events[0][0], sol.y_events[0][0]
    return {
        "peak_strut_force_n": float(fs.max()),
        "peak_tyre_force_n": float(ft.max()),
        "max_stroke_m": float(max(s.max(), s_c)),
        "strut_efficiency": float(work / (fs[comp].max() * s_c)),
        "liftoff_time_s": float(t_lo),
        "rebound_speed_m_s": float((p.m1 * x_lo[2] + p.m2 * x_lo[3]) / (p.m1 + p.m2)),
        "max_tyre_deflection_m": float(np.max(-z2)),
    }


@pytest.fixture(scope="module", params=[3.05, 3.66], ids=["v0=3.05", "v0=3.66"])
def recoil_pair(request):
    """(drop_test result, SciPy reference figures) of the recoil gear with the quadratic tyre."""
    v0 = request.param
    return drop_test(sink_speed=v0, **RECOIL_GEAR), scipy_drop(MODEL.params(**RECOIL_GEAR), v0)


#: relative tolerance of the peak figures.  drop_test locates its peaks between output points
#: (re-integration around each candidate) and integrates the strut work as a quadrature, and the
#: reference takes its peaks on a 10 µs dense output: both are exact to ~1e-7 (measured worst
#: 1.2e-7, the efficiency at 3.66 m/s, where the run bottoms and the 53 kN stop share of the 229 kN
#: peak is a 620 rad/s spike; on the 1 ms grid alone that spike read 8e-4 low).  1e-5 leaves two
#: orders of magnitude for the integrators' tolerances and is far below what a wrong force law does
#: (dropping the k2q term moves these figures by 2-7 %); the issue's acceptance bound is 0.5 %.
PEAK_REL = 1e-5


def test_recoil_quadratic_tyre_drop_matches_independent_scipy(recoil_pair):
    r, ref = recoil_pair
    got = r.figures()
    # precondition: the tyre curve is clearly nonlinear over this drop (quadratic term > linear term)
    d = ref["max_tyre_deflection_m"]
    assert K2Q * d ** 2 > DEFAULTS.k2 * d, f"tyre deflection {d * 1e3:.1f} mm: the k2q term is not dominant"
    # 3.05 m/s stays 31 mm short of s_max; 3.66 m/s bottoms by 0.4 mm, so the stop's peak is compared too
    assert got["bottomed_out"] == (ref["max_stroke_m"] > DEFAULTS.s_max)
    for key in ("peak_strut_force_n", "peak_tyre_force_n", "max_stroke_m", "strut_efficiency"):
        assert got[key] == pytest.approx(ref[key], rel=PEAK_REL), f"{key}: drop_test {got[key]} vs SciPy {ref[key]}"
    # lift-off: drop_test interpolates the δ = 0 crossing linearly in a 1 ms interval; the error of
    # that is ≲ δ''·dt²/(8|δ'|) ~ 10 µs, so 1 ms (one output step) bounds any grid effect, while the
    # recoil orifice moves the lift-off by 104 ms (and a 10 % change of Ar by 10 ms)
    assert abs(got["liftoff_time_s"] - ref["liftoff_time_s"]) < 1e-3, (
        f"lift-off {got['liftoff_time_s']} s vs SciPy {ref['liftoff_time_s']} s")
    # rebound: the centre-of-mass speed changes at only (Ft − m2 g)/M → −m2 g/M = −0.28 m/s² at
    # lift-off (Ft → 0), so linear interpolation over 1 ms is exact to ~1e-6 m/s; 0.5 % (~7 mm/s) is
    # far below the 21 % the recoil orifice changes it by (and the 3 % of a 10 % change of Ar)
    assert got["rebound_speed_m_s"] == pytest.approx(ref["rebound_speed_m_s"], rel=5e-3), (
        f"rebound {got['rebound_speed_m_s']} m/s vs SciPy {ref['rebound_speed_m_s']} m/s")


@pytest.fixture(scope="module")
def on_off():
    """The recoil gear at 3.05 m/s with the recoil orifice on and off (same Ar, Cdr, tyre)."""
    return drop_test(**RECOIL_GEAR), drop_test(**{**RECOIL_GEAR, "recoil": 0})


def test_recoil_orifice_lowers_the_rebound_and_keeps_the_energy_balance(on_off):
    on, off = on_off
    fon, foff = on.figures(), off.figures()
    # the recoil orifice (half the area: 4x the extension damping) dissipates the rebound energy the
    # compression orifice would return; measured 1.385 vs 1.755 m/s
    assert fon["rebound_speed_m_s"] < foff["rebound_speed_m_s"], (
        f"rebound with recoil {fon['rebound_speed_m_s']} m/s, without {foff['rebound_speed_m_s']} m/s")
    # the balance closes to the integrator's tolerance (rtol 1e-8; measured ~5e-9): 1e-6 is the
    # bound that an unmetered or double-counted recoil power (~30 % of the input) would break
    for r in (on, off):
        assert r.energy.relative_residual < 1e-6, f"energy residual {r.energy.relative_residual:.2e}"
    assert on.energy.recoil[-1] > 0.0
    # with r = 0 the recoil power is multiplied by exactly zero: not "small", zero
    assert off.energy.recoil[-1] == 0.0 and np.all(off.energy.recoil == 0.0)


def test_recoil_off_is_the_compression_orifice_both_ways(on_off):
    """recoil = 0: the same run as the gear without recoil terms, whatever Ar and Cdr are.

    The defaults are Ar = 0.5 Ao and Cdr = Cd, so the recoil-off gear of the previous test has the
    default parameters; to make the check able to fail, a third run sets other values (Ar = 0.1 Ao,
    Cdr = 0.3).  r = 0 multiplies the recoil terms by exactly 0, so the right-hand sides, hence the
    CVODES runs, are bit-identical: the comparison is exact.
    """
    _, off = on_off
    default = drop_test(k2q=K2Q)
    odd = drop_test(**{**RECOIL_GEAR, "recoil": 0, "Ar": 0.1 * DEFAULTS.Ao, "Cdr": 0.3})
    assert odd.figures() == default.figures() == off.figures()
    for name, x in default.states.items():
        assert np.array_equal(odd.states[name], x), name


def _orifice_force_rate_derivative():
    """CasADi AD of the orifice output and of xdot by the state, as a Function of (x, p)."""
    f = MODEL.dynamics
    x = ca.SX.sym("x", f.size1_in(1))
    p = ca.SX.sym("p", f.size1_in(3))
    out = f(0, x, ca.DM.zeros(f.size1_in(2)), p)
    fh = out[1 + MODEL.output_names.index("orifice_force")]
    return ca.Function("dfh", [x, p], [fh, ca.jacobian(fh, x), ca.jacobian(out[0], x)])


@pytest.mark.parametrize("rate", [-1e-3, 0.0, 1e-3])
def test_blended_orifice_force_is_differentiable_through_zero_rate(rate):
    """dFh/ds' by CasADi AD near s' = 0 (recoil on): finite, and equal to the derivative of the blend.

    Analytic: Fh = K s'|s'| G, K = ρ Ah³/2, G = Gc + r(1 − w)(Gr − Gc), so
    dFh/ds' = K (2|s'| G − s'|s'| r w' (Gr − Gc)), w' = (1 − tanh²(s'/vε))/(2 vε).  A hard switch
    (G = Gr for s' < 0, Gc otherwise) would differ by about half at |s'| = 1 mm/s (w = 0.45 / 0.55
    there with vε = 10 mm/s; measured +47 % / −56 %), and a |s'| written as sqrt(s'²) would give NaN at 0.  The tolerance is
    round-off (1e-9 relative to K·2·1 mm/s·Gr, the derivative's size at 1 mm/s).
    """
    prm = MODEL.params(**RECOIL_GEAR)
    pv = MODEL.parameter_vector(prm)
    names = MODEL.state_names
    x = np.zeros(len(names))
    # mid-stroke (s = 0.2 m, off both stops), tyre deflected 0.1 m, s' = z2' − z1' = rate
    x[names.index("z1")], x[names.index("z2")] = -0.3, -0.1
    x[names.index("z1_dot")], x[names.index("z2_dot")] = -1.0, -1.0 + rate
    fh, dfh, dxdot = (np.array(v) for v in _orifice_force_rate_derivative()(x, pv))
    assert np.all(np.isfinite(dfh)) and np.all(np.isfinite(dxdot)), f"non-finite Jacobian at s' = {rate}"
    d_rate = dfh[0, names.index("z2_dot")]
    assert dfh[0, names.index("z1_dot")] == -d_rate  # Fh depends on the rate s' = z2' − z1' only

    K = prm.rho * prm.Ah ** 3 / 2
    gc, gr = 1 / (prm.Cd * prm.Ao) ** 2, 1 / (prm.Cdr * prm.Ar) ** 2
    th = math.tanh(rate / prm.v_eps)
    w, dw = (1 + th) / 2, (1 - th ** 2) / (2 * prm.v_eps)
    G = gc + prm.recoil * (1 - w) * (gr - gc)
    expected = K * (2 * abs(rate) * G - rate * abs(rate) * prm.recoil * dw * (gr - gc))
    scale = K * 2 * 1e-3 * gr
    assert fh.item() == pytest.approx(K * rate * abs(rate) * G, rel=1e-9, abs=1e-9 * scale * 1e-3)
    assert d_rate == pytest.approx(expected, rel=1e-9, abs=1e-9 * scale), (
        f"dFh/ds' at s' = {rate}: AD {d_rate} vs blend {expected}")
