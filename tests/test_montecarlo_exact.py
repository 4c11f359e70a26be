"""Monte Carlo of the linear models through the exact discretisation (their default integrator since
issue 18) against the RK4 batch they used before: the same seeds give statistically equal tables.

The two integrators differ by the RK4 error alone (≤ 1e-5 of a metric, tests/test_discrete.py), so
per-sample metrics agree closely, every metric's 95 % confidence interval overlaps the other's,
and the mean RMS body acceleration of each is within 1 % of the frequency-domain value.
"""

import numpy as np
import pytest

from sim.errors import InputError
from sim.montecarlo import monte_carlo

KW = dict(samples=400, seed=2024, runway_class="C", speed=55.0, t_end=10.0, t_skip=1.0, progress=False)


@pytest.fixture(scope="module")
def pair():
    return monte_carlo("passive", **KW), monte_carlo("passive", integrator="rk4", **KW)


def test_exact_is_the_default_and_equals_rk4_per_sample_to_its_error(pair):
    exact, rk4 = pair
    assert exact.info["integrator"] == "exact" and rk4.info["integrator"] == "rk4"
    assert exact.columns == rk4.columns
    peaks = np.abs(rk4.table).max(axis=0)
    rel = np.abs(exact.table - rk4.table).max(axis=0) / np.where(peaks > 0, peaks, 1.0)
    assert rel.max() < 1e-4, dict(zip(rk4.columns, rel))


def test_confidence_intervals_overlap_and_the_frequency_domain_value_is_within_one_percent(pair):
    exact, rk4 = pair
    se, sr = exact.statistics(), rk4.statistics()
    for name in exact.metric_names:
        (a, b), (c, d) = se[name]["ci95"], sr[name]["ci95"]
        assert a <= d and c <= b, f"{name}: CI {a:.6g}..{b:.6g} (exact) and {c:.6g}..{d:.6g} (rk4) do not overlap"
    theory = exact.theory["body_acceleration"]
    for st in (se, sr):
        mean = st["rms_body_acceleration_m_s2"]["mean"]
        assert abs(mean / theory - 1) < 0.01, (mean, theory)


def test_exact_refused_for_models_that_are_not_linear():
    kw = dict(samples=1, t_end=0.1, t_skip=0.0, progress=False)
    with pytest.raises(InputError, match="exact discretisation of linear models; model 'active.*' is not linear"):
        monte_carlo("active", integrator="exact", **kw)
    with pytest.raises(InputError, match="model 'nonlinear' is stiff and nonlinear"):
        monte_carlo("nonlinear", integrator="exact", **kw)
