"""damping_tradeoff(): the damping floor against the Wk RMS, every point from the damping optimum."""

import numpy as np
import pytest

from sim import Model
from sim.active.optimise import optimise_pid
from sim.active.tradeoff import BELOW_MAX, LOWEST_FLOOR, damping_tradeoff
from sim.numerics.jobs import JobPool
from sim.core.traits import feedback_weights

pytestmark = pytest.mark.slow  # four IPOPT solves of the default design, ~20 s warm


def least_damping(gains: dict) -> float:
    """Least damping ratio of the loop linearised at rest, from NumPy's eigenvalues (not the NLP's Lyapunov form)."""
    m = Model("active")
    p = m.parameter_vector(m.params(**feedback_weights("body_displacement"), **gains))
    A = np.array(m.jacobians(np.zeros(len(m.state_names)), np.zeros(len(m.input_names)), p)[0])
    lam = np.linalg.eigvals(A)
    lam = lam[np.abs(lam) > 1e-9]  # the integrator's pole at the origin is not a mode of the motion
    return float((-lam.real / np.abs(lam)).min())


@pytest.fixture(scope="module")
def curve():
    with JobPool(workers=1) as pool:
        return damping_tradeoff("active", points=3, pool=pool)


def test_every_point_converges_within_its_floor(curve):
    assert curve.floors[0] == LOWEST_FLOOR and curve.floors[-1] == pytest.approx(curve.zeta_max - BELOW_MAX, abs=1e-12)
    assert not np.isnan(curve.objective).any(), [str(r) for r in curve.results]
    for z, r in zip(curve.floors, curve.results):
        assert r.success, (z, r.status)
        # NumPy's eigenvalues of the optimum's loop meet the floor (IPOPT's constraint tolerance 1e-8)
        assert least_damping(r.values) >= z - 1e-6, (z, least_damping(r.values))
        assert r.constraints["min_damping_ratio"] == pytest.approx(least_damping(r.values), abs=1e-6)
        assert r.objective < curve.passive


def test_the_curve_rises_only_where_the_floor_binds(curve):
    J, zeta = curve.objective, curve.min_damping
    assert np.all(np.diff(J) >= -1e-7 * J[0]), J  # a higher floor never gives a lower optimum here
    assert zeta[-1] == pytest.approx(curve.floors[-1], abs=1e-5)  # binding at the top point (IPOPT acceptable level)
    free = zeta > curve.floors + 1e-3  # floors below the unconstrained optimum's damping: one optimum
    assert free[0] and np.allclose(J[free], J[0], rtol=1e-6), (J, zeta)
    assert J[-1] > J[0] * (1 + 1e-4)  # the binding floor costs comfort
    assert curve.zeta_max > curve.floors[-1] > max(zeta[free])


def test_a_floor_the_lowest_optimum_meets_is_not_solved_again_and_would_give_that_optimum(curve):
    """The middle floor (0.156) is below the lowest floor's optimum damping (0.2512): reused, and a solve agrees."""
    assert curve.min_damping[0] > curve.floors[1] and curve.results[1] is curve.results[0]
    again = optimise_pid("active", damping_floor=float(curve.floors[1]), start=curve.damping_optimum.values)
    assert again.objective == pytest.approx(curve.objective[0], rel=1e-9)
    for k in ("Kp", "Ki", "Kd"):
        assert again.values[k] == pytest.approx(curve.results[0].values[k], rel=1e-6)
    assert curve.to_dict()["damping_optimum_gains"] == curve.damping_optimum.values
