"""The shooting NLP's structure, against second implementations: grouped node bounds are the
node-wise bounds, and the outputs carried in the RK4 loop are the model's outputs at the node states."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from sim import Model
from sim.active.result import group_extremes, node_bounds
from sim.active.shooting import ShootingProblem
from sim.runway import Bump

ACTIVE = Model("active")


@pytest.mark.parametrize("n, group", [(5001, 50), (7, 3), (50, 50), (1, 50), (101, 10)])
def test_group_extremes_equal_numpy_over_uneven_groups(n, group):
    v = np.random.default_rng(n).normal(size=n)
    x = ca.MX.sym("x", n)
    hi, lo = (np.array(a).ravel() for a in ca.Function("f", [x], list(group_extremes(x, group)))(v))
    np.testing.assert_array_equal(hi, [v[i:i + group].max() for i in range(0, n, group)])
    np.testing.assert_array_equal(lo, [v[i:i + group].min() for i in range(0, n, group)])


def test_node_bounds_are_feasible_exactly_when_every_node_is():
    n, rng = 333, np.random.default_rng(7)
    x = ca.MX.sym("x", n)
    g, lb, ub = node_bounds(x, -1.0, 1.0)
    f = ca.Function("g", [x], [g])
    assert g.shape[0] == 2 * 7  # ceil(333 / 50) groups, a max and a min row each
    for trial in range(200):
        v = rng.uniform(-1.0, 1.0, n) * (0.999 if trial % 2 else 1.0)
        v[rng.integers(n)] = rng.uniform(-1.02, 1.02)  # one node near or past a bound
        rows = np.array(f(v)).ravel()
        assert bool(np.all((lb <= rows) & (rows <= ub))) == bool(np.all(np.abs(v) <= 1.0))


def test_outputs_carried_in_the_loop_are_the_model_outputs_at_the_node_states():
    names, scale = ("Kp", "Ki", "Kd"), np.array([0.02, 0.05, 0.01])
    params = ACTIVE.params(require_stable=0)
    bump = Bump(0.10)
    prob = ShootingProblem(ACTIVE, params, names, scale, bump, t_end=1.0)
    X, Y = (np.array(a) for a in prob.function(prob.X, prob.Y)(np.ones(3)))
    mod = ACTIVE.module
    f = mod.build_dynamics()
    p = np.array(params.replace(**dict(zip(names, scale))).vector([n for n, _, _ in mod.PARAMETERS]))
    t = ca.SX.sym("t")
    runway = ca.Function("u", [t], list(bump.expr(t)))
    inputs = [n for n, _, _ in mod.INPUTS]
    nx = len(mod.STATES)
    ref = np.empty_like(Y)
    for k, tk in enumerate(prob.t_nodes):
        y, yd = (float(v) for v in runway(tk))
        u = [{"y": y, "y_dot": yd}.get(n, 0.0) for n in inputs]
        ref[:, k] = np.concatenate([np.array(v).ravel() for v in f(tk, X[:nx, k], u, p)[1:]])
    peak = np.abs(ref).max(axis=1, keepdims=True)
    assert np.all(np.abs(Y - ref) <= 1e-12 * np.maximum(peak, 1e-300)), "outputs at the nodes, relative to their peaks"
