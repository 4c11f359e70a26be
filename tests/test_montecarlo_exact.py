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


def test_samples_that_share_parameters_share_their_matrices_bit_for_bit():
    """A sample's metrics do not depend on whether its batch-mates have its parameters (whose matrices
    the compiled spline path then computes once) or others."""
    from sim.core.model import Model
    from sim.montecarlo.engines.exact import DiscreteBatch
    from sim.runway import RandomRunway
    from sim.runway.random_batch import RandomRunwayBatch

    m = Model("passive")
    sim = DiscreteBatch(m, 2000, 1e-3, t_skip=0.2)
    runways = RandomRunwayBatch(RandomRunway("C", 55.0, duration=2.0), range(16), exact=False).runways()
    same = np.tile(m.parameter_vector(m.params()), (16, 1))
    mixed = same.copy()
    mixed[1:, m.parameter_names.index("k1")] *= np.linspace(0.81, 1.2, 15)  # none of them 1
    a, b = (sim.evaluate_runways(np.zeros(len(m.state_names)), P, runways) for P in (same, mixed))
    assert sim.compiled
    np.testing.assert_array_equal(a[0], b[0])
    assert np.all(np.abs(a[1:] - b[1:]).max(axis=1) > 0), "the other samples' parameters do differ"
