"""The hand-written routines replaced by well-kept libraries give the old results (or say by how much not).

Each test carries the project's previous implementation as the reference and runs it beside its
replacement on the existing cases: the Student-t quantile (``scipy.stats.t.ppf`` instead of a
table + Cornish–Fisher expansion), Welch's PSD (``scipy.signal.welch``), the trapezoidal rule
(``numpy.trapezoid``), the numeric Lyapunov solve (``scipy.linalg.solve_continuous_lyapunov``
instead of a Kronecker-sum LU solve) and the TOML unit parser (pint).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from gearunits import UnitError, quantity
from sim.covariance import balance_scaling, solve_lyapunov
from sim.core.model import Model
from sim.montecarlo import monte_carlo, t975
from sim.runway import RandomRunway
from sim.runway.psd import welch_psd


# -- previous implementations (references) -------------------------------------------------
def old_t975(df: int) -> float:
    small = {1: 12.7062, 2: 4.3027, 3: 3.1824, 4: 2.7764}
    if df in small:
        return small[df]
    z = 1.959963984540054
    g1 = (z**3 + z) / 4
    g2 = (5 * z**5 + 16 * z**3 + 3 * z) / 96
    g3 = (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / 384
    g4 = (79 * z**9 + 776 * z**7 + 1482 * z**5 - 1920 * z**3 - 945 * z) / 92160
    return z + g1 / df + g2 / df**2 + g3 / df**3 + g4 / df**4


def old_welch(y, dx, segment_length=None, overlap=0.5):
    y = np.asarray(y, float).ravel()
    m = int(2 * y.size / 9) if segment_length is None else int(round(segment_length / dx))
    step = max(1, int(round(m * (1.0 - overlap))))
    starts = np.arange(0, y.size - m + 1, step)
    win = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(m) / m)
    scale = 1.0 / (np.sum(win**2) / dx)
    acc = np.zeros(m // 2 + 1)
    for s in starts:
        seg = y[s:s + m]
        acc += np.abs(np.fft.rfft((seg - seg.mean()) * win)) ** 2
    G = acc * scale / starts.size
    G[1:] *= 2.0
    if m % 2 == 0:
        G[-1] /= 2.0
    return np.fft.rfftfreq(m, dx), G


def old_trapz(y, x):
    y, x = np.asarray(y, float), np.asarray(x, float)
    return float(np.sum(np.diff(x) * (y[1:] + y[:-1]) * 0.5))


def old_solve_lyapunov(A, Q):
    A, Q = np.atleast_2d(np.asarray(A, float)), np.atleast_2d(np.asarray(Q, float))
    n = A.shape[0]
    t = balance_scaling(A)
    Ab, Qb = A / t[:, None] * t[None, :], Q / t[:, None] / t[None, :]
    K = np.kron(np.eye(n), Ab) + np.kron(Ab, np.eye(n))
    Pb = np.linalg.solve(K, -Qb.reshape(-1, order="F")).reshape(n, n, order="F")
    P = Pb * t[:, None] * t[None, :]
    return 0.5 * (P + P.T)


OLD_UNITS = {"kg": (1.0, (1, 0, 0)), "g": (1e-3, (1, 0, 0)), "t": (1e3, (1, 0, 0)), "m": (1.0, (0, 1, 0)),
             "mm": (1e-3, (0, 1, 0)), "cm": (1e-2, (0, 1, 0)), "km": (1e3, (0, 1, 0)), "s": (1.0, (0, 0, 1)),
             "ms": (1e-3, (0, 0, 1)), "N": (1.0, (1, 1, -2)), "kN": (1e3, (1, 1, -2)), "MN": (1e6, (1, 1, -2)),
             "Pa": (1.0, (1, -1, -2)), "kPa": (1e3, (1, -1, -2)), "MPa": (1e6, (1, -1, -2)),
             "bar": (1e5, (1, -1, -2)), "rad": (1.0, (0, 0, 0)), "deg": (math.pi / 180, (0, 0, 0))}


def old_parse(unit: str) -> float:
    factor = 1.0
    for k, part in enumerate(unit.replace("·", "*").split("/")):
        for token in re.split(r"[*\s]+", part.strip()):
            m = re.match(r"^([A-Za-z]+)(?:(?:\^|\*\*)([-+]?\d+))?$", token)
            factor *= OLD_UNITS[m.group(1)][0] ** ((1 if k == 0 else -1) * int(m.group(2) or 1))
    return factor


# -- tests ----------------------------------------------------------------------------------
def test_t_quantile_is_exact_and_moves_by_at_most_the_old_error():
    from scipy import stats

    for df in (1, 2, 3, 4, 5, 9, 30, 99, 199, 5000):
        new, old = t975(df), old_t975(df)
        assert new == stats.t.ppf(0.975, df)
        assert abs(new - old) < (5e-5 if df <= 4 else 3e-4), (df, new - old)


def test_monte_carlo_confidence_bounds_move_by_at_most_the_old_quantile_error():
    r = monte_carlo("passive", samples=40, seed=5, t_end=2.0, t_skip=0.5, progress=False)
    for name, col in zip(r.metric_names, r.table[:, 2:].T):
        s = r.summary()
        mean, (lo, hi) = s[f"{name}_mean"], s[f"{name}_ci95"]
        se = float(np.std(col, ddof=1)) / math.sqrt(col.size)
        half_old = old_t975(col.size - 1) * se
        assert abs((hi - mean) - half_old) <= 3e-4 * se + 1e-15 * abs(mean), name
        assert abs((mean - lo) - half_old) <= 3e-4 * se + 1e-15 * abs(mean), name


@pytest.mark.parametrize("segment, overlap", [(None, 0.5), (512 * 0.05, 0.5), (300 * 0.05, 0.25), (257 * 0.05, 0.0)])
def test_welch_equals_the_previous_implementation(segment, overlap):
    y = RandomRunway("C", 55.0, duration=20.0, seed=3).sample(np.arange(0.0, 20.0, 0.05 / 55.0))[0]
    f_new, g_new = welch_psd(y, 0.05, segment_length=segment, overlap=overlap)
    f_old, g_old = old_welch(y, 0.05, segment, overlap)
    np.testing.assert_allclose(f_new, f_old, rtol=1e-15)
    np.testing.assert_allclose(g_new, g_old, rtol=1e-10, atol=1e-12 * g_old.max())


def test_trapezoid_equals_the_previous_rule():
    x = np.sort(np.random.default_rng(0).uniform(0.01, 10.0, 500))
    y = x ** -2.0
    assert float(np.trapezoid(y, x)) == pytest.approx(old_trapz(y, x), rel=1e-14)


@pytest.mark.parametrize("name", ["passive", "active_force_open_loop", "pitch", "full"])
def test_lyapunov_solve_equals_the_kronecker_solve(name):
    lin = Model(name).linearise(outputs=())
    A = lin.A
    Q = lin.B @ lin.B.T + 1e-3 * np.eye(A.shape[0])
    if np.max(np.linalg.eigvals(A).real) >= 0:  # the force actuator's open loop: shift to make it stable
        A = A - (np.max(np.linalg.eigvals(A).real) + 1.0) * np.eye(A.shape[0])
    new, old = solve_lyapunov(A, Q), old_solve_lyapunov(A, Q)
    np.testing.assert_allclose(new, old, rtol=1e-8, atol=1e-10 * np.abs(old).max())
    residual = A @ new + new @ A.T + Q
    assert np.abs(residual).max() <= 1e-9 * np.abs(Q).max() * max(1.0, np.abs(A).max() * np.abs(new).max() /
                                                                    np.abs(Q).max())


@pytest.mark.parametrize("text, dimension", [
    ("324.6 kN/m", "stiffness"), ("8800 kg", "mass"), ("19.8 t", "mass"), ("4.1e5 kg*m^2", "inertia"),
    ("4.1e5 kg m^2", "inertia"), ("9352.75 N*s/m", "damping"), ("1446.4 N·s/m", "damping"), ("2.5 MPa", "pressure"),
    ("3 bar", "pressure"), ("0.002 s", "time"), ("2 ms", "time"), ("2.051025e-3 m^2", "area"), ("5.655e-3 m^3", "volume"),
    ("120 mm", "length"), ("850 kg/m^3", "density"), ("55 m/s", "velocity"), ("90 deg", "dimensionless"),
])
def test_units_convert_as_before(text, dimension):
    number, unit = text.split(" ", 1)
    assert quantity(text, dimension, "e") == pytest.approx(float(number) * old_parse(unit), rel=1e-15)


def test_python_power_syntax_now_parses():
    """``m**3`` was documented but refused by the old parser (it split at ``*``); pint reads it."""
    assert quantity("5.655e-3 m**3", "volume", "e") == pytest.approx(5.655e-3, rel=1e-15)


@pytest.mark.parametrize("text, dimension, match", [
    ("19800 m", "mass", r"e: inconsistent unit in '19800 m': expected mass \[kg\], found length \[m\]"),
    ("1.0e6 N*s/m", "stiffness", r"expected stiffness \[N/m\], found damping \[N\*s/m\]"),
    ("9.72 blorp", "length", r"e: unknown unit 'blorp'"),
    ("abc", "length", r"e: cannot read 'abc'"),
    ("__import__('os') m", "length", r"e: cannot read"),
    ("1 m; import os", "length", r"e: malformed unit"),
])
def test_unit_errors_keep_naming_the_entry_and_the_dimension(text, dimension, match):
    with pytest.raises(UnitError, match=match):
        quantity(text, dimension, "e")
