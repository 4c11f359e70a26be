"""optimise_pid with the seed's objective (∫ z1''² dt, decay margin only, never-saturating command):
exact gradient, convergence, constraints by independent re-simulation, optimality.

The default design (Wk objective, damping floor, settling band) is tested in test_pid_design.py.
"""

import numpy as np
import pytest

from sim import Model, simulate
from sim.active.optimise import optimise_pid
from sim.active.shooting import ShootingProblem
from sim.active.ziegler_nichols import ziegler_nichols
from sim.runway import Bump
import casadi as ca

ACTIVE = Model("active")  # the servo-jack PID gear (quarter_active_servo_pid)
#: the seed's tuning: ∫ z1''² dt, decay margin 0.1 1/s only, |raw command| <= xv_max
LEGACY = dict(objective="ise", damping_floor=None, settle_window=None, command_headroom=1.0)


@pytest.fixture(scope="module")
def result():
    return optimise_pid(**LEGACY)


@pytest.mark.slow
def test_gradient_matches_central_differences():
    zn = ziegler_nichols(confirm=False)
    scale = np.array([zn.kp, zn.ki, zn.kd])
    prob = ShootingProblem(ACTIVE, ACTIVE.params(require_stable=0),
                           ("Kp", "Ki", "Kd"), scale, Bump(0.10))
    J = prob.cost()
    fg = prob.function(J, ca.gradient(J, prob.theta))
    # points where the PID command stays inside the spool limit: where it reaches the limit the
    # saturation and anti-windup switches make the discrete objective non-smooth (ZN itself touches it)
    for th in ([0.5, 0.5, 0.5], [0.3, 0.6, 1.0], [0.2, 0.8, 2.0]):
        th = np.array(th)
        _, g = fg(th)
        g = np.array(g).ravel()
        for i in range(3):
            e = np.zeros(3)
            step = 1e-4 * th[i]
            e[i] = step
            fd = (float(fg(th + e)[0]) - float(fg(th - e)[0])) / (2 * step)
            assert g[i] == pytest.approx(fd, rel=1e-5), f"dJ/dtheta{i} at {th}: AD {g[i]} vs FD {fd}"


def test_converges_fast_and_beats_zn(result):
    assert result.success and result.status == "Solve_Succeeded"
    # the whole call: ZN, graph, compilation (or cached library) and the IPOPT solve; its duration
    # (target <= 30 s from an empty cache) is measured in benchmarks/bench_optimise_pid.py, not here
    t = result.timings
    assert t["setup_s"] + t["compile_s"] + t["solve_s"] + t["evaluate_s"] <= result.wall_time_s
    assert result.objective <= 0.8 * result.objective_zn, \
        f"optimised {result.objective:.4g} vs ZN {result.objective_zn:.4g}: less than 20 % better"


def test_constraints_hold_in_independent_resimulation(result):
    r = simulate("active", runway=Bump(0.10), t_end=10.0, Kp=result.kp, Ki=result.ki, Kd=result.kd)
    assert np.abs(r.outputs["stroke"]).max() <= 0.15
    assert np.abs(r.outputs["control_raw"]).max() <= 2e-3 * 1.01, "spool command beyond xv_max (1 % node tolerance)"
    lam = np.linalg.eigvals(r.model.linearise(r.params).A)
    # IPOPT meets the Routh constraints to its constraint tolerance: 1e-4 1/s on the 0.1 1/s margin
    assert lam.real.max() < -0.1 + 1e-4, f"linearised loop margin violated: {lam.real.max()}"
    ise = np.trapezoid(r.outputs["body_acceleration"] ** 2, r.t)
    assert ise == pytest.approx(result.objective, rel=2e-3), "objective of the NLP vs 1 ms re-simulation"


def test_local_optimum(result):
    zn = ziegler_nichols(confirm=False)
    scale = np.array([zn.kp, zn.ki, zn.kd])
    prob = ShootingProblem(ACTIVE, ACTIVE.params(require_stable=0),
                           ("Kp", "Ki", "Kd"), scale, Bump(0.10))
    f = prob.function(prob.cost(), ca.mmax(ca.fabs(prob.output("control_raw"))), ca.mmin(prob.routh(0.1)))
    th = np.array([result.kp, result.ki, result.kd]) / scale
    for i in range(3):
        for s in (-0.01, 0.01):
            tp = th.copy()
            tp[i] *= 1 + s
            J, umax, rmin = (float(v) for v in f(tp))
            feasible = umax <= 2e-3 * (1 + 1e-9) and rmin >= -1e-9
            assert J >= result.objective * (1 - 1e-7) or not feasible, \
                f"gain {i} x{1 + s}: objective {J} < optimum {result.objective} at a feasible point"


@pytest.mark.slow
def test_cached_library_gives_the_same_optimum(result):
    again = optimise_pid(**LEGACY)
    assert again.timings["cache"] == "hit" or again.timings["cache"] == "off", again.timings
    assert again.values == result.values and again.objective == result.objective, "same NLP, same IPOPT path"


def test_reported_stability_matches_eigenvalues(result):
    from sim.core.traits import closed_loop_eigenvalues

    lam = closed_loop_eigenvalues(ACTIVE.params(Kp=result.kp, Ki=result.ki, Kd=result.kd))
    assert result.constraints["max_real_eigenvalue_1_s"] == pytest.approx(lam.real.max(), abs=1e-9)


def test_infeasible_constraints_are_reported_not_presented_as_success():
    """A stroke limit no gain can meet: IPOPT fails and the error carries its status and best point."""
    from sim.errors import OptimisationError

    with pytest.raises(OptimisationError, match="IPOPT did not converge") as info:
        optimise_pid(stroke_limit=0.001, max_iter=15, **LEGACY)
    err = info.value
    assert err.status and err.status != "Solve_Succeeded", err.status
    assert err.best is not None, "the best point must be reported"
