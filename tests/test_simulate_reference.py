"""simulate() against an independent SciPy implementation of docs/theory (gear models, runway, metrics), and expm."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from conftest import PASSIVE_DEFAULTS, bump, quarter_rhs, spec_matrices
from sim import Model, simulate

QuarterParams = Model("passive").params_class

DT = 1e-3
T = np.arange(0, 5.0 + DT / 2, DT)


def reference_metrics(p):
    """Metrics (docs/theory/metrics.md) computed here from a tight solve_ivp run and the matrices of docs/theory/gear-models.md."""
    # integrate piecewise so the solver cannot step over the bump edges
    rhs = quarter_rhs(p)
    sol = solve_ivp(rhs, (0, 5.0), [0, 0, 0, 0], t_eval=T, method="DOP853", rtol=1e-11, atol=1e-13, max_step=5e-3)
    z1 = sol.y[0]
    acc = np.array([rhs(t, x)[2] for t, x in zip(sol.t, sol.y.T)])
    stroke = sol.y[0] - sol.y[1]
    lam = np.linalg.eigvals(spec_matrices(p))
    osc = sorted([l for l in lam if l.imag > 0], key=abs)
    body = osc[0]
    zmax = np.abs(z1).max()
    last = np.nonzero(np.abs(z1) > 0.02 * zmax)[0][-1]
    settle = None if last == len(z1) - 1 else T[last] - 0.5
    return {
        "body_mode_natural_frequency_rad_s": abs(body),
        "body_mode_damping_ratio": -body.real / abs(body),
        "settling_time_s": settle,
        "peak_body_displacement_m": zmax,
        "peak_body_acceleration_m_s2": np.abs(acc).max(),
        "peak_stroke_m": np.abs(stroke).max(),
        "rms_body_acceleration_m_s2": np.sqrt(np.trapezoid(acc**2, T) / 5.0),
    }


CASES = [("baseline", {})] + [(f"{n}x{f}", {n: f * PASSIVE_DEFAULTS[n]}) for n in ("m2", "k1", "c1") for f in (0.5, 2.0)]


@pytest.mark.parametrize("name,change", CASES, ids=[c[0] for c in CASES])
def test_metrics_match_scipy_reference(name, change):
    p = {**PASSIVE_DEFAULTS, **change}
    ref = reference_metrics(p)
    got = simulate("passive", QuarterParams(**p)).metrics().to_dict()
    assert set(got) == set(ref)
    for key, want in ref.items():
        if key == "settling_time_s":
            if want is None:
                assert got[key] is None, f"{name}: reference did not settle, got {got[key]}"
            else:
                assert got[key] is not None and abs(got[key] - want) <= DT + 1e-12, (
                    f"{name}: settling time {got[key]} vs {want} (must agree within one output step {DT} s)")
        else:
            assert got[key] == pytest.approx(want, rel=1e-4), f"{name}: {key} {got[key]} vs reference {want}"


@pytest.mark.parametrize("method,tol", [("rk4", {}), ("cvodes", {"rtol": 1e-10, "atol": 1e-12})])
def test_free_response_matches_matrix_exponential(method, tol):
    """From z1 = 0.05 m at rest, no runway input: x(t) = expm(A t) x0 to 1e-8 (m, m/s).

    The default RK4 meets it as is; CVODES at the default tolerances (1e-8/1e-10) reaches about
    2e-8 here, so it is checked at 1e-10/1e-12.
    """
    A = spec_matrices(PASSIVE_DEFAULTS)
    x0 = np.array([0.05, 0.0, 0.0, 0.0])
    from sim.runway import Bump

    far = Bump(start=100.0)  # input identically zero during the run
    r = simulate("passive", runway=far, x0=x0, t_end=3.0, method=method, **tol)
    ref = np.array([expm(A * t) @ x0 for t in r.t])  # every output point, the fast start included
    got = np.column_stack([r.states[n] for n in ("z1", "z2", "z1_dot", "z2_dot")])
    err = np.abs(got - ref).max()
    assert err < 1e-8, f"{method}: max state error {err:.3g} vs expm (m, m/s)"


def test_rk4_and_cvodes_agree_on_the_bump():
    a = simulate("passive", method="rk4")
    b = simulate("passive", method="cvodes")
    for name in ("z1", "z2"):
        assert np.abs(a[name] - b[name]).max() < 1e-7, name
    assert np.abs(a["body_acceleration"] - b["body_acceleration"]).max() < 1e-5


def test_outputs_are_consistent_with_states():
    r = simulate()
    y, yd = bump(r.t)
    assert np.allclose(r["y"], y, atol=1e-15) and np.allclose(r["y_dot"], yd, atol=1e-12)
    assert np.allclose(r["stroke"], r["z1"] - r["z2"], atol=1e-15)
    # acceleration output against a central difference of the velocity state (interior points)
    fd = np.gradient(r["z1_dot"], r.t)
    assert np.abs(fd[10:-10] - r["body_acceleration"][10:-10]).max() < 2e-3 * np.abs(fd).max()


def test_interpreted_and_compiled_simulators_agree():
    a = simulate("passive", jit=True)
    b = simulate("passive", jit=False)
    assert np.array_equal(a.t, b.t)
    assert np.abs(a["z1"] - b["z1"]).max() < 1e-14


@pytest.mark.parametrize("case", ["bump", "random"])
def test_sampled_rk4_equals_the_graph_with_the_runway_as_an_expression(case):
    """simulate()'s RK4 (inputs sampled in NumPy, a compiled loop in chunks) against the same rule as one CasADi graph.

    The graph (``symbolic_simulator``) evaluates the runway inside the RK4 stages as a CasADi
    expression of time; the two agree to round-off (1e-12 of each state's peak; the random
    runway's NumPy spline and CasADi's differ by ~1e-15 m).  The run length (2 345 intervals) is
    not a multiple of the loop's chunk, so the padded last call is covered too.
    """
    from sim.numerics.integrate import RK4_CHUNK, symbolic_simulator
    from sim.core.model import as_model
    from sim.runway import Bump, RandomRunway

    runway = Bump(height=0.10) if case == "bump" else RandomRunway("C", 55.0, duration=3.0, seed=3)
    m = as_model("active")
    n = 2345
    assert n % RK4_CHUNK
    r = simulate(m, runway=runway, t_end=n * DT, dt=DT, Kp=0.0153, Ki=0.0502, Kd=0.0104)
    p = m.parameter_vector(r.params)
    graph = symbolic_simulator(m, ((("y", runway),), ()), n, DT, "rk4", r.info["substeps"])
    X, Y, U = (np.array(v) for v in graph(np.zeros(len(m.state_names)), p))
    for i, s in enumerate(m.state_names):
        assert np.abs(r.states[s] - X[i]).max() <= 1e-12 * np.abs(X[i]).max() + 1e-300, s
    for i, o in enumerate(m.output_names):
        assert np.abs(r.outputs[o] - Y[i]).max() <= 1e-11 * np.abs(Y[i]).max() + 1e-300, o
    for i, u in enumerate(m.input_names):  # the spline's rate by two formulas: 2e-12 m/s of 1.2 m/s
        assert np.abs(r.inputs[u] - U[i]).max() <= 1e-11 * np.abs(U[i]).max() + 1e-300, u


def test_one_compiled_rk4_loop_serves_every_runway_and_run_length(tmp_path, monkeypatch):
    """The fixed-step loop is compiled once per model and step count, not per runway or length."""
    from sim.numerics import compiled
    from sim.runway import Bump, RandomRunway

    monkeypatch.setenv("LANDING_GEAR_CACHE", str(tmp_path))
    before = len(compiled.COMPILATIONS)
    a = simulate("passive", runway=Bump(height=0.05), t_end=2.0, substeps=4)
    b = simulate("passive", runway=RandomRunway("B", 30.0, duration=4.0, seed=2), t_end=3.7, substeps=4)
    assert a.info["compiled"] and b.info["compiled"]
    assert len(compiled.COMPILATIONS) - before == 1, compiled.COMPILATIONS[before:]
    c = simulate("passive", runway=Bump(height=0.05), t_end=2.0, substeps=4, jit=False)
    assert not c.info["compiled"] and np.array_equal(a["z1"], c["z1"])  # the interpreter: the same arithmetic


def test_a_simulator_keeps_its_input_samples_and_reruns_bit_for_bit(monkeypatch):
    """A parameter sweep samples the runway once: the kept samples give the fresh run's numbers exactly."""
    from sim.numerics import integrate

    first = simulate("passive", k1=3.0e5)
    calls = []
    real = integrate.input_samples
    monkeypatch.setattr(integrate, "input_samples", lambda *a: calls.append(1) or real(*a))
    again = simulate("passive", k1=3.0e5)
    other = simulate("passive", k1=3.5e5)
    assert not calls                                        # both reused the kept samples
    for k in first.states:
        assert np.array_equal(first.states[k], again.states[k]), k
    assert not np.array_equal(first.states["z1"], other.states["z1"])
    integrate.build_simulator.cache_clear()                 # a fresh simulator samples again, the same numbers
    fresh = simulate("passive", k1=3.5e5)
    assert calls and all(np.array_equal(fresh.states[k], other.states[k]) for k in fresh.states)
    assert np.array_equal(fresh.inputs["y"], other.inputs["y"]) and fresh.inputs["y"] is not other.inputs["y"]
