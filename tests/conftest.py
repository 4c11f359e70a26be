"""Shared fixtures: the passive quarter defaults (docs/theory/gear-models.md) and an independent SciPy reference of the quarter model."""

import os

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
# the suite itself runs on every CPU (pytest-xdist): studies run their jobs in the test's process
# unless a test asks for worker processes (sim.numerics.jobs)
os.environ.setdefault("LANDING_GEAR_WORKERS", "1")

#: passive quarter defaults (docs/theory/gear-models.md), written out independently of sim.core.params
PASSIVE_DEFAULTS = dict(m1=8800.0, m2=260.0, k1=324578.6, c1=37411.0, k2=1.0e6, c2=3711.6)


def bump(t, h=0.06, L=44.0, V=55.0, t0=0.5):
    """1-cosine bump (docs/theory/runway.md) and its rate, numpy."""
    t = np.asarray(t, float)
    w = 2 * np.pi * V / L
    on = (t >= t0) & (t <= t0 + L / V)
    return np.where(on, h / 2 * (1 - np.cos(w * (t - t0))), 0.0), np.where(on, h / 2 * w * np.sin(w * (t - t0)), 0.0)


def quarter_rhs(p):
    """Equations of motion of docs/theory/gear-models.md (linear passive quarter gear), written directly from the text."""
    m1, m2, k1, c1, k2, c2 = (p[k] for k in ("m1", "m2", "k1", "c1", "k2", "c2"))

    def rhs(t, x):
        z1, z2, v1, v2 = x
        y, yd = bump(t)
        a1 = -(c1 * (v1 - v2) + k1 * (z1 - z2)) / m1
        a2 = (c1 * (v1 - v2) + k1 * (z1 - z2) - c2 * (v2 - yd) - k2 * (z2 - y)) / m2
        return [v1, v2, a1, a2]

    return rhs


def spec_matrices(p):
    """A (4x4) and the body-acceleration row from docs/theory/gear-models.md."""
    m1, m2, k1, c1, k2, c2 = (p[k] for k in ("m1", "m2", "k1", "c1", "k2", "c2"))
    M = np.diag([m1, m2])
    C = np.array([[c1, -c1], [-c1, c1 + c2]])
    K = np.array([[k1, -k1], [-k1, k1 + k2]])
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Mi @ K, -Mi @ C]])
    return A


@pytest.fixture
def spec_defaults():
    return dict(PASSIVE_DEFAULTS)
