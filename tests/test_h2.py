"""The H2 ride-comfort objective (sim.active.h2) and the Wk realisation (sim.core.comfort.wk_state_space).

References, each independent of the CasADi path under test:

* the Wk transfer function of :func:`sim.core.comfort.wk_response` (closed-form product of factors);
* :func:`sim.covariance.lyapunov_rms` (its own shaping-filter augmentation, Bartels–Stewart) and
  :func:`sim.covariance.filter_transfer_function_rms` (frequency-domain integral of |H|² × PSD)
  applied to the loop in series with the Wk filter;
* a Monte Carlo simulation of the exactly discretised augmented system;
* central finite differences of the NumPy evaluation for the gradient.

Operating point: the active quarter gear (servo valve + PID on body displacement) with the
optimiser's base parameters and its Ziegler–Nichols start, ISO 8608 class C at 55 m/s.
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from scipy import stats
from scipy.linalg import expm

from sim.active.h2 import closed_loop_matrices, stationary_wk_rms, wk_rms_expression, wk_rms_function
from sim.active.ziegler_nichols import ziegler_nichols
from sim.core.comfort import wk_response, wk_state_space
from sim.covariance import ShapingFilter, filter_transfer_function_rms, lyapunov_rms
from sim.errors import InputError, UnstableError
from sim.core.model import Model
from sim.core.traits import feedback_weights

SPEED = 55.0  # m/s, ground speed
ROUGHNESS = "C"  # ISO 8608 class
#: second gain set, as multiples of the ZN gains (a stable loop, slowest mode Re = -0.39 1/s)
OTHER = np.array([0.5, 2.0, 1.5])


@pytest.fixture(scope="module")
def setup():
    m = Model("active")
    base = m.params().replace(**feedback_weights("body_displacement"))  # as optimise_pid builds it
    zn = ziegler_nichols(m, "body_displacement", base, confirm=False)
    g0 = np.array([zn.kp, zn.ki, zn.kd])
    f = wk_rms_function(m, base, SPEED, ROUGHNESS, reference=g0)
    return m, base, zn, g0, f, ShapingFilter(SPEED, ROUGHNESS)


def _linear(m, base, g):
    return m.linearise(base.replace(Kp=g[0], Ki=g[1], Kd=g[2], require_stable=0.0), outputs=["body_acceleration"])


def _loop_with_wk(lin):
    """Loop in series with the Wk filter: u = [y, ẏ] -> weighted acceleration (states [x, ξ])."""
    Aw, Bw, Cw, _ = wk_state_space()
    n, q = lin.A.shape[0], Aw.shape[0]
    A = np.block([[lin.A, np.zeros((n, q))], [Bw @ lin.C, Aw]])
    B = np.vstack([lin.B[:, :2], Bw @ lin.D[:, :2]])
    C = np.hstack([np.zeros((1, n)), Cw])
    return A, B, C, np.zeros((1, 2))


def test_wk_state_space_equals_the_transfer_function():
    A, B, C, D = wk_state_space()
    assert A.shape == (8, 8) and B.shape == (8, 1) and C.shape == (1, 8) and np.all(D == 0.0)
    f = np.geomspace(0.01, 1000.0, 200)  # Hz
    H = np.array([(C @ np.linalg.solve(2j * np.pi * fi * np.eye(8) - A, B) + D)[0, 0] for fi in f])
    ref = wk_response(f)
    np.testing.assert_allclose(H, ref, rtol=1e-9, atol=0.0)
    assert np.linalg.eigvals(A).real.max() < 0.0


@pytest.mark.parametrize("which", ["zn", "other"])
def test_mx_rms_equals_the_numpy_lyapunov_and_frequency_domain_references(setup, which):
    m, base, _, g0, f, _ = setup
    g = g0 if which == "zn" else g0 * OTHER
    h2 = float(f(g))
    loop = _loop_with_wk(_linear(m, base, g))
    ly = lyapunov_rms(*loop, ["aw"], speed=SPEED, roughness=ROUGHNESS).rms["aw"]
    tf = filter_transfer_function_rms(*loop, ["aw"], speed=SPEED, roughness=ROUGHNESS).rms["aw"]
    assert 0.1 < h2 < 5.0  # m/s²: a ride-comfort magnitude on class C at 55 m/s, not a degenerate value
    assert h2 == pytest.approx(ly, rel=1e-6)
    assert h2 == pytest.approx(tf, rel=1e-6)


def _discretise(A, Q, h, halvings):
    """Exact (Φ, Qd) of dX = A X dt + dW (cov dW = Q dt) over a step h.

    Van Loan's exponential of [[−A, Q], [0, Aᵀ]] δ on δ = h / 2^halvings (small ‖A‖δ: its
    e^{−Aδ} block does not blow up), then exact doubling: Φ₂ = Φ², Qd₂ = Φ Qd Φᵀ + Qd.
    """
    n = A.shape[0]
    d = h / 2**halvings
    F = expm(np.block([[-A, Q], [np.zeros((n, n)), A.T]]) * d)
    Phi = F[n:, n:].T
    Qd = Phi @ F[:n, n:]
    for _ in range(halvings):
        Qd = Phi @ Qd @ Phi.T + Qd
        Phi = Phi @ Phi
    return Phi, 0.5 * (Qd + Qd.T)


def test_monte_carlo_rms_brackets_the_h2_value(setup):
    m, base, _, g0, f, sf = setup
    lin = _linear(m, base, g0)
    Al, Bl, Cl, _ = _loop_with_wk(lin)
    Af, Bf, Cu, _ = sf.state_space()
    nl, k = Al.shape[0], Af.shape[0]
    A = np.block([[Al, Bl @ Cu], [np.zeros((k, nl)), Af]])  # [loop + Wk; shaping filter], white noise w in
    Bn = np.vstack([np.zeros((nl, 1)), Bf])
    C = np.hstack([Cl, np.zeros((1, k))])
    h = 0.01  # s, sample interval (exact discretisation: the sampled process has the continuous covariance)
    Phi, Qd = _discretise(A, Bn @ Bn.T, h, halvings=8)  # δ = 39 µs, max |λ| δ = 0.14
    lam, V = np.linalg.eigh(Qd)
    L = V * np.sqrt(np.clip(lam, 0.0, None))  # Qd = L Lᵀ (Qd is rank-deficient to rounding)
    # R independent runs (columns), zero start, a burn-in much longer than the slowest time constant
    # (1/0.706 s = 1.4 s, the body mode), then a 60 s batch each; the batch mean squares are iid
    runs, burn, batch = 64, int(20.0 / h), int(60.0 / h)
    rng = np.random.default_rng(20240611)
    X = np.zeros((A.shape[0], runs))
    ms = np.zeros(runs)
    for i in range(burn + batch):
        X = Phi @ X + L @ rng.standard_normal((A.shape[0], runs))
        if i >= burn:
            ms += (C @ X)[0] ** 2
    ms /= batch
    # 95 % CI of the mean square from the R batch means (Student t, R − 1 dof), mapped to the RMS by √
    mean, half = ms.mean(), stats.t.ppf(0.975, runs - 1) * ms.std(ddof=1) / math.sqrt(runs)
    lo, hi = math.sqrt(mean - half), math.sqrt(mean + half)
    h2 = float(f(g0))
    assert (hi - lo) / 2 < 0.03 * math.sqrt(mean)
    assert lo < h2 < hi, f"H2 {h2:.5g} m/s² outside the Monte Carlo 95 % CI [{lo:.5g}, {hi:.5g}]"


def test_gradient_equals_central_differences(setup):
    m, base, _, g0, f, sf = setup
    g = ca.MX.sym("g", 3)
    grad = np.array(ca.Function("grad", [g], [ca.gradient(f(g), g)])(g0)).ravel()
    fd = np.zeros(3)
    for i in range(3):
        # relative step 1e-4 of each gain: truncation O(step²) ~ 1e-8 relative, rounding
        # ~1e-12 · f / (step · |∂f/∂g|) ≲ 1e-7 (NumPy Lyapunov accurate to ~1e-12)
        step = 1e-4 * g0[i]
        e = np.eye(3)[i] * step
        fd[i] = (stationary_wk_rms(_linear(m, base, g0 + e), shaping=sf)
                 - stationary_wk_rms(_linear(m, base, g0 - e), shaping=sf)) / (2 * step)
    np.testing.assert_allclose(grad, fd, rtol=1e-5, atol=0.0)
    assert np.all(np.abs(grad * g0) > 1e-3)  # m/s² per unit log-gain: every gain matters (the check is not vacuous)


def test_unstable_gains_are_refused(setup):
    m, base, zn, _, _, sf = setup
    g = np.array([2.0 * zn.ultimate_gain, 0.0, 0.0])  # twice the ultimate gain: a pair at Re ≈ +0.71 1/s
    with pytest.raises(UnstableError, match=r"expected every eigenvalue of A with Re < 0 1/s, found .*1/s"):
        stationary_wk_rms(_linear(m, base, g), shaping=sf)
    with pytest.raises(UnstableError, match="expected every eigenvalue"):
        wk_rms_function(m, base, SPEED, ROUGHNESS, reference=g)


def test_feedthrough_and_shapes_are_refused(setup):
    m, base, _, g0, _, sf = setup
    A, B, c, d = (np.array(M) for M in closed_loop_matrices(m, base, g0))
    with pytest.raises(InputError, match="no feedthrough"):
        stationary_wk_rms(A, B, c, [[0.0, 1.0]], shaping=sf)
    with pytest.raises(InputError, match="no feedthrough"):
        wk_rms_expression(ca.DM(A), ca.DM(B), ca.DM(c), sf, (A, B, c, [[1.0, 0.0]]))
    with pytest.raises(InputError, match=r"B must have shape \(8, 2\)"):
        stationary_wk_rms(A, B[:, :1], c, shaping=sf)


def test_balancing_as_a_problem_parameter_gives_the_same_value(setup):
    m, base, _, g0, f, sf = setup
    registered = {}

    def parameter(name, value):  # what ShootingProblem.parameter does: a symbol with a recorded value
        registered[name] = np.asarray(value, dtype=float)
        return ca.MX.sym(name, registered[name].size)

    ref = tuple(np.array(M) for M in closed_loop_matrices(m, base, g0))
    g = ca.MX.sym("g", 3)
    A, B, c, _ = closed_loop_matrices(m, base, g)
    expr = wk_rms_expression(A, B, c, sf, ref, parameter=parameter)
    assert list(registered) == ["h2_balancing"]
    symbols = [s for s in ca.symvar(expr) if s.name() == "h2_balancing"]
    fp = ca.Function("fp", [g, *symbols], [expr])
    g1 = g0 * OTHER
    assert float(fp(g1, registered["h2_balancing"])) == pytest.approx(float(f(g1)), rel=1e-12)
