"""Metrics are about a rest point: x = 0 for small-motion models, the initial state otherwise."""

import numpy as np
import pytest

from sim import simulate
from sim.oleo import linearise_at_equilibrium, taxi


def test_small_motion_model_metrics_are_about_zero():
    r = simulate()
    assert not r.about_initial
    assert r.metrics().peak_body_displacement_m == np.abs(r["z1"]).max()


def test_nonlinear_taxi_metrics_are_about_the_solved_equilibrium():
    r = taxi(t_end=3.0)
    assert r.about_initial
    m = r.metrics()
    # peaks of the deviation from the initial state, located between output points (CVODES run): at
    # least the grid maximum, above it by at most ½·max|acceleration|·dt² (a parabola between samples)
    dt = r.t[1] - r.t[0]
    a1 = np.abs(r["body_acceleration"]).max()
    a_rel = np.abs(r["wheel_acceleration"] - r["body_acceleration"]).max()
    grid = np.abs(r["z1"] - r["z1"][0]).max()
    assert grid * (1 - 1e-9) <= m.peak_body_displacement_m <= grid + 0.5 * a1 * dt ** 2
    grid = np.abs(r["stroke"] - r["stroke"][0]).max()
    assert grid * (1 - 1e-9) <= m.peak_stroke_m <= grid + 0.5 * a_rel * dt ** 2
    # body mode of the linearisation at the equilibrium, computed independently from its A matrix
    lin = linearise_at_equilibrium(lift_ratio=0.0)
    lam = np.linalg.eigvals(np.asarray(lin.A))
    body = min((v for v in lam if v.imag > 1e-9), key=abs)
    assert m.body_mode_natural_frequency_rad_s == pytest.approx(abs(body), rel=1e-9)
