"""Lyapunov stability-margin constraint (sim/active/stability.py) against SciPy and eigenvalues."""

import casadi as ca
import numpy as np
import pytest
from scipy import linalg

from sim.active.stability import OMEGA0, TRACE_RATIO, ldl_pivots, lyapunov_margin, lyapunov_solution
from sim.covariance import balance_scaling
from sim.errors import InputError

SIGMA = 0.1  # stability margin [1/s]


def _rotation(alpha, omega):
    """2x2 block with eigenvalues alpha +- j omega [1/s]."""
    return np.array([[alpha, omega], [-omega, alpha]])


def _path_constraint(A0, A1):
    """c0(s) for A(s) = (1 - s) A0 + s A1, with the problem parameters at their values."""
    syms, vals = [], []

    def parameter(name, value):
        v = np.atleast_1d(np.asarray(value, float)).ravel()
        syms.append(ca.MX.sym(name, v.size))
        vals.append(v)
        return syms[-1]

    s = ca.MX.sym("s")
    c = lyapunov_margin((1 - s) * ca.DM(A0) + s * ca.DM(A1), SIGMA, A0, SIGMA, parameter)
    f = ca.Function("c", [s, *syms], [c, ca.gradient(c, s)])
    return lambda v: [float(x) for x in f(v, *vals)]


def _reference(A, A0):
    """c0 from SciPy's Lyapunov solver, written here from the definition in the module docstring."""
    n = len(A)
    t = balance_scaling(A0 + SIGMA * np.eye(n))

    def trace(M):
        at = (M + SIGMA * np.eye(n)) / t[:, None] * t[None, :] / OMEGA0
        return np.trace(linalg.solve_continuous_lyapunov(at.T, -np.eye(n)))

    return (TRACE_RATIO * trace(A0) / trace(A) - 1) / (TRACE_RATIO - 1)


def test_ldl_pivots_are_ratios_of_leading_minors_and_the_solution_solves_lyapunov():
    rng = np.random.default_rng(3)
    M = rng.normal(size=(6, 6))
    P = M @ M.T + 0.1 * np.eye(6)
    d = np.array(ldl_pivots(6)(P)).ravel()
    minors = [np.linalg.det(P[:k, :k]) for k in range(7)]
    np.testing.assert_allclose(d, [minors[k + 1] / minors[k] for k in range(6)], rtol=1e-10)
    A = rng.normal(size=(6, 6)) - 4 * np.eye(6)
    X = np.array(lyapunov_solution(ca.DM(A)))
    np.testing.assert_allclose(X, linalg.solve_continuous_lyapunov(A.T, -np.eye(6)), rtol=1e-10, atol=1e-14)


def test_constraint_equals_the_scipy_reference_and_crosses_zero_just_inside_the_margin():
    rng = np.random.default_rng(7)
    n = 8
    Q, _ = np.linalg.qr(rng.normal(size=(n, n)))
    T = Q @ np.diag(10.0 ** rng.uniform(-1, 1, n))            # mixed units, as in a gear model
    blocks = [(-0.6, 1.2), (-2.0, 5.0), (-30.0, 40.0), (-150.0, 3.0)]
    A0 = T @ linalg.block_diag(*[_rotation(a, w) for a, w in blocks]) @ np.linalg.inv(T)
    # the slow pair moves from -0.6 to +0.2 1/s (through the -0.1 1/s margin), the rest stays
    A1 = T @ linalg.block_diag(_rotation(0.2, 1.2), *[_rotation(a, w) for a, w in blocks[1:]]) @ np.linalg.inv(T)
    c = _path_constraint(A0, A1)
    assert c(0.0)[0] == pytest.approx(1.0, rel=1e-7)  # the start solve (numpy) vs the QR solve in the graph
    for s in np.linspace(0, 0.6, 13):  # the slow pair at -0.6 ... -0.12 1/s
        A = (1 - s) * A0 + s * A1
        assert c(s)[0] == pytest.approx(_reference(A, A0), rel=1e-7, abs=1e-10), s
    # central finite difference of the exact derivative (implicit differentiation of the solve)
    for s in (0.1, 0.4, 0.6):
        fd = (c(s + 1e-4)[0] - c(s - 1e-4)[0]) / 2e-4   # c is accurate to ~1e-9: FD noise ~1e-5
        assert c(s)[1] == pytest.approx(fd, rel=1e-4, abs=1e-5), s
    # the feasible set {c0 > 0} ends just inside the margin (NaN beyond it; on it the Lyapunov
    # operator is singular and the interpreted solve fails)

    def feasible(s):
        try:
            return c(s)[0] > 0
        except RuntimeError:
            return False

    lo, hi = 0.5, 0.7
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if feasible(mid) else (lo, mid)
    re = np.linalg.eigvals((1 - lo) * A0 + lo * A1).real.max()
    assert -SIGMA - 0.05 < re < -SIGMA, f"feasible up to max Re = {re} 1/s; expected just inside -{SIGMA}"
    for s in (0.63, 0.65, 0.7, 0.9):  # the pair at -0.096 ... +0.12 1/s: past the margin
        with np.errstate(invalid="ignore"):
            assert not feasible(s), s


def test_indefinite_lyapunov_solution_is_rejected_even_when_its_trace_is_small():
    # one pair 0.07 1/s past the margin, another 0.02 1/s inside it: trace P > 0 and within the
    # size bound, but P is indefinite — the constraint must be NaN there (IPOPT cuts the step back)
    A0 = linalg.block_diag(_rotation(-0.3, 1.0), _rotation(-0.3, 2.0))
    A1 = linalg.block_diag(_rotation(-0.03, 1.0), _rotation(-0.12, 2.0))
    at = (A1 + SIGMA * np.eye(4)) / OMEGA0
    P = linalg.solve_continuous_lyapunov(at.T, -np.eye(4))
    assert np.trace(P) > 0 and np.linalg.eigvalsh(P).min() < 0
    assert 0 < _reference(A1, A0), "the trace measure alone would accept this point"
    assert np.isnan(_path_constraint(A0, A1)(1.0)[0])


def test_unstable_start_is_refused():
    with pytest.raises(InputError, match=r"max Re\(eigenvalue\) must be < -0.1 1/s, got -0.05"):
        lyapunov_margin(ca.DM(_rotation(-0.05, 1.0)), SIGMA, _rotation(-0.05, 1.0), SIGMA,
                        lambda name, v: ca.MX.sym(name, np.size(v)))


def test_balance_scaling_equalises_row_and_column_norms():
    rng = np.random.default_rng(11)
    d = 10.0 ** rng.uniform(-4, 4, 6)
    A = np.diag(d) @ rng.normal(size=(6, 6)) @ np.diag(1 / d)
    t = balance_scaling(A)
    B = np.abs(A / t[:, None] * t[None, :])
    np.fill_diagonal(B, 0)
    ratio = np.linalg.norm(B, axis=1) / np.linalg.norm(B, axis=0)
    assert np.all((ratio > 0.25) & (ratio < 4)), ratio  # powers of 2: within a factor 2 per side
    assert np.linalg.cond(A / t[:, None] * t[None, :]) < 1e-3 * np.linalg.cond(A)
