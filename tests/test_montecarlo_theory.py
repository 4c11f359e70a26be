"""Monte Carlo mean RMS body acceleration vs the frequency-domain (transfer-function) value."""

import numpy as np
import pytest

from sim.core.model import Model
from sim.montecarlo import frequency_domain_rms, monte_carlo


def _check(res, tol):
    st = res.statistics()["rms_body_acceleration_m_s2"]
    theory = res.theory["body_acceleration"]
    lo, hi = st["ci95"]
    rel = st["mean"] / theory - 1
    assert lo <= theory <= hi, f"theory {theory:.5f} m/s^2 outside MC 95% CI [{lo:.5f}, {hi:.5f}]"
    assert abs(rel) < tol, f"MC mean {st['mean']:.5f} vs theory {theory:.5f} m/s^2: {100 * rel:+.2f} %"
    # the CI must be tight enough for the comparison to mean something
    assert (hi - lo) / 2 / theory < 0.01, f"CI half-width {(hi - lo) / 2 / theory:.2%} too wide"


def test_mc_mean_rms_body_acceleration_matches_frequency_domain_class_c_55():
    """Passive model, class C, 55 m/s: 200 runways of 10 s (RMS over 1..10 s) vs ISO-band TF integral."""
    res = monte_carlo("passive", samples=200, seed=2024, runway_class="C", speed=55.0, t_end=10.0,
                      t_skip=1.0, progress=False)
    _check(res, 0.03)


@pytest.mark.slow
def test_mc_vs_theory_long_run_tighter():
    res = monte_carlo("passive", samples=2000, seed=7, runway_class="C", speed=55.0, t_end=20.0,
                      t_skip=2.0, progress=False)
    _check(res, 0.01)


def test_frequency_domain_value_against_direct_mck_integral():
    """Independent reference: |H(jω)|² from the M, C, K matrices of docs/theory/gear-models.md times the ISO PSD,
    integrated by the trapezoidal rule on a dense log grid over the band 0.01..10 cycle/m."""
    m = Model("passive")
    prm = m.params()
    V, gd0 = 55.0, 256e-6
    Mm = np.diag([prm.m1, prm.m2])
    Cm = np.array([[prm.c1, -prm.c1], [-prm.c1, prm.c1 + prm.c2]])
    Km = np.array([[prm.k1, -prm.k1], [-prm.k1, prm.k1 + prm.k2]])
    f = np.geomspace(0.01 * V, 10 * V, 200001)
    w = 2 * np.pi * f
    acc = np.empty(f.size)
    for i, wi in enumerate(w):
        q = np.linalg.solve(-wi**2 * Mm + 1j * wi * Cm + Km, [0.0, prm.k2 + 1j * wi * prm.c2])
        acc[i] = abs(wi**2 * q[0]) ** 2
    G = gd0 * (f / V / 0.1) ** -2 / V
    ref = np.sqrt(np.trapezoid(acc * G, f))
    got = frequency_domain_rms(m, prm, "C", V)["body_acceleration"]
    assert got == pytest.approx(ref, rel=1e-4), (got, ref)
    assert frequency_domain_rms(m, prm, "D", V)["body_acceleration"] == pytest.approx(2 * got, rel=1e-12)
