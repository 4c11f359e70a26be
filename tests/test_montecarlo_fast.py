"""Batched runway synthesis and input sampling equal the one-runway path bit for bit (issue 18, item 3).

References: :class:`~sim.runway.RandomRunway` (one realisation: NumPy FFTs and its spline) and
:meth:`BatchSimulator.input_sequence` of it; :meth:`PeriodicCubicSpline.evaluate` (an independent
evaluation formula) for the plan's values to round-off.
"""

import numpy as np
import pytest

from sim.errors import InputError
from sim.core.model import Model
from sim.montecarlo import BatchSimulator, runway_seed
from sim.montecarlo.engines.substeps import choose_substeps
from sim.runway import RandomRunway
from sim.runway._spline import SplinePlan
from sim.runway.random_batch import RandomRunwayBatch


@pytest.mark.parametrize("settings", [dict(roughness="C", speed=55.0, duration=10.0),
                                      dict(roughness="E", speed=30.0, duration=3.0, zero_start=False),
                                      dict(roughness=1e-4, speed=12.0, length=95.0, waviness=2.5, start=0.2)])
def test_batch_realisations_equal_single_runways(settings):
    seeds = [runway_seed(7, i) for i in range(13)] + [0, 1]
    batch = RandomRunwayBatch(RandomRunway(**settings), seeds)
    phases, profiles, coefs = batch.phases, batch.profiles, batch.coefficients
    assert coefs.shape == (len(seeds), batch.grid_size + 4)
    for r, s in enumerate(seeds):
        one = RandomRunway(**settings, seed=s)
        assert np.array_equal(phases[r], one.harmonics()[2]), r
        assert np.array_equal(profiles[r], one.grid()[1]), r
        assert np.array_equal(coefs[r], one._spline._c), r
        assert batch.runway(r) == one


def test_sub_batches_and_delays_sample_like_single_runways():
    tpl = RandomRunway("D", 40.0, duration=4.0)
    seeds = [runway_seed(3, i) for i in range(9)]
    batch = RandomRunwayBatch(tpl, seeds)
    t = np.linspace(0.0, 3.9, 4001)
    for delay in (0.0, 0.137):
        y, yd = batch.sample(t, delay)
        ys, yds = batch[2:7].sample(t, delay)
        assert np.array_equal(ys, y[2:7]) and np.array_equal(yds, yd[2:7])
        for r in (0, 4, 8):
            one = RandomRunway("D", 40.0, duration=4.0, seed=seeds[r])
            ref = one.delayed(delay).elevation_on_grid(t) if delay else one.elevation_on_grid(t)
            # another evaluation of the same spline (NumPy formula, or CasADi's de Boor when delayed):
            # equal to round-off, 1e-12 of the profile's range (the measured gap is 2e-14 .. 4e-12)
            assert np.allclose(y[r], ref[0], rtol=0, atol=1e-12 * np.abs(ref[0]).max())
            assert np.allclose(yd[r], ref[1], rtol=0, atol=1e-11 * np.abs(ref[1]).max())


def test_batch_input_sequences_equal_the_single_runway_path():
    m = Model("active_force_open_loop")
    p = m.parameter_vector(m.params())
    s = choose_substeps(m, p[None], np.zeros(len(m.state_names)), 1e-3)
    sim = BatchSimulator(m, 1200, 1e-3, s, 0.1, constants={"u": 1500.0})
    seeds = [runway_seed(11, i) for i in range(5)]
    batch = RandomRunwayBatch(RandomRunway("C", 55.0, duration=1.2), seeds)
    U = sim.input_sequences(batch)
    assert U.shape == (5, 1200, 2 * s + 1, len(m.input_names))
    for r in range(5):
        assert np.array_equal(U[r], sim.input_sequence(batch.runway(r))), r
    P = np.tile(p, (5, 1))
    a = sim.evaluate_batch(np.zeros(len(m.state_names)), P, batch, n_threads=2)
    b = sim.evaluate_runways(np.zeros(len(m.state_names)), P, [batch.runway(r) for r in range(5)], 1)
    assert np.array_equal(a, b)


def test_spline_plan_against_the_spline_formula():
    rng = np.random.default_rng(0)
    from sim.runway._spline import PeriodicCubicSpline

    sp = PeriodicCubicSpline(rng.standard_normal(200), 0.05)
    x = np.linspace(-0.5, 10.5, 3001)
    s, ds = SplinePlan(x, sp.h, sp.n, 9.0, rate=2.0)(sp._c)
    ref, dref = sp.evaluate(x)
    assert np.allclose(s, ref, rtol=0, atol=1e-14)
    inside = (x >= 0) & (x <= 9.0)
    assert np.allclose(ds, np.where(inside, 2.0 * dref, 0.0), rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match="needs 204 coefficients per set"):
        SplinePlan(x, sp.h, sp.n, 9.0)(np.zeros(203))


def test_batch_errors():
    tpl = RandomRunway("C", 55.0, duration=1.0)
    with pytest.raises(InputError, match="seeds must be integers >= 0"):
        RandomRunwayBatch(tpl, [1, -2])
    with pytest.raises(InputError, match="needs a RandomRunway template"):
        RandomRunwayBatch("C", [1])
    with pytest.raises(InputError, match=r"is 100\.000 m long but times to 2 s at 55 m/s need 110\.000 m"):
        RandomRunwayBatch(tpl, [1]).sample([0.0, 2.0])
    m = Model("passive")
    sim = BatchSimulator(m, 2000, 1e-3, 1)
    with pytest.raises(InputError, match="needs 110.000 m"):
        sim.input_sequences(RandomRunwayBatch(tpl, [1]))


def _one_at_a_time(base, dists, names, seed, indices):
    """The parameter sampling written one sample at a time (the definition in sim.montecarlo.sampling)."""
    out = []
    for i in indices:
        rng = np.random.default_rng(np.random.SeedSequence([seed, 1, int(i)]))
        drawn = {n: d.draw(getattr(base, n), rng.uniform(-1.0, 1.0) if d.kind == "uniform" else rng.standard_normal())
                 for n, d in dists.items()}
        out.append(type(base).from_vector(list(drawn), list(drawn.values()), base=base).vector(names))
    return np.array(out)


@pytest.mark.parametrize("model, uncertainty", [
    ("passive", {"k1": "normal:10%", "c1": "uniform:5%", "m1": "lognormal:30%", "m2": "normal:5%"}),
    ("passive", {}),
    ("pitch", {"xg_nose": "uniform:5%", "x_cg": "uniform:10%"}),  # cross-checked set: built per sample
])
def test_vectorised_parameter_sampling_equals_one_sample_at_a_time(model, uncertainty):
    from sim.montecarlo import parse_uncertainty, sample_parameters

    m = Model(model)
    base = m.params()
    d = parse_uncertainty(uncertainty, m.parameter_names)
    idx = [0, 1, 2, 17, 401, 402, 9999]
    P = sample_parameters(base, d, m.parameter_names, 8, idx)
    assert np.array_equal(P, _one_at_a_time(base, d, m.parameter_names, 8, idx))
    assert np.array_equal(sample_parameters(base, d, m.parameter_names, 8, range(5)), P[:3].tolist()
                          + sample_parameters(base, d, m.parameter_names, 8, [3, 4]).tolist())


def test_vectorised_sampling_names_the_first_invalid_sample():
    from sim.errors import ParameterError
    from sim.montecarlo import parse_uncertainty, sample_parameters

    m = Model("passive")
    d = parse_uncertainty({"c1": "normal:1%", "k1": "normal:60%"}, m.parameter_names)
    first = None
    for i in range(200):  # the first sample whose k1 draw is negative, by the one-sample definition
        try:
            _one_at_a_time(m.params(), d, m.parameter_names, 2, [i])
        except ParameterError:
            first = i
            break
    assert first is not None
    with pytest.raises(ParameterError, match=rf"sample {first} \(seed 2\): drawn parameters are invalid: k1 must be > 0"):
        sample_parameters(m.params(), d, m.parameter_names, 2, range(200))


def test_vectorised_substeps_equal_the_per_sample_bound():
    from sim.numerics.integrate import rk4_substeps
    from sim.montecarlo import parse_uncertainty, sample_parameters

    m = Model("passive")
    d = parse_uncertainty({"k2": "lognormal:40%", "m2": "uniform:50%"}, m.parameter_names)
    P = sample_parameters(m.params(), d, m.parameter_names, 4, range(300))
    x0 = np.zeros(4)
    for dt in (1e-3, 4e-3):
        assert choose_substeps(m, P, x0, dt) == max(rk4_substeps(m, p, x0, dt) for p in P)
    bad = P.copy()
    bad[123, m.parameter_names.index("m2")] = 1e-9  # |λ| beyond the RK4 limit
    with pytest.raises(InputError, match="too stiff for the fixed-step RK4"):
        choose_substeps(m, bad, x0, 1e-3)


@pytest.mark.parametrize("zero_start", [True, False])
def test_one_fft_synthesis_equals_the_exact_one_to_round_off(zero_start):
    """exact=False (one FFT, for simulators whose numbers change anyway) is the same spline to round-off:
    measured 3e-15 of the coefficients' range and 5e-14 of the rate's; bound here 1e-13 and 1e-12."""
    tpl = RandomRunway("C", 55.0, duration=10.0, zero_start=zero_start)
    seeds = [runway_seed(5, i) for i in range(6)]
    a, b = RandomRunwayBatch(tpl, seeds), RandomRunwayBatch(tpl, seeds, exact=False)
    assert np.abs(b.coefficients - a.coefficients).max() <= 1e-13 * np.abs(a.coefficients).max()
    t = np.arange(0, 60001) * (1e-3 / 6)
    (ya, yda), (yb, ydb) = a.sample(t), b[0:6].sample(t)
    assert b[0:6].exact is False, "sub-batches keep the synthesis form"
    assert np.abs(yb - ya).max() <= 1e-13 * np.abs(ya).max()
    assert np.abs(ydb - yda).max() <= 1e-12 * np.abs(yda).max()
    assert not np.array_equal(b.coefficients, a.coefficients), "the one-FFT form is a different computation"


@pytest.mark.parametrize("exact", [True, False])
def test_a_realisation_does_not_depend_on_the_batch_it_is_made_in(exact):
    """Sample i's spline depends only on its seed, bit for bit, whatever the chunk (1, 5 or 12 rows)."""
    tpl = RandomRunway("C", 55.0, duration=2.0)
    seeds = [runway_seed(5, i) for i in range(12)]
    whole = RandomRunwayBatch(tpl, seeds, exact=exact).coefficients
    for rows in (slice(0, 1), slice(0, 5), slice(3, 12), slice(7, 8)):
        np.testing.assert_array_equal(RandomRunwayBatch(tpl, seeds[rows], exact=exact).coefficients, whole[rows])


def test_batch_runway_objects_carry_the_batch_spline():
    """RandomRunwayBatch.runways(): per-sample RandomRunway objects for evaluate_runways consumers (discrete,
    CVODES, oleo, aircraft paths) whose spline is the batch's row, equal to the one-runway synthesis."""
    tpl = RandomRunway("C", 55.0, duration=3.0)
    seeds = [runway_seed(9, i) for i in range(4)]
    batch = RandomRunwayBatch(tpl, seeds)
    t = np.linspace(0.0, 3.0, 997)
    for r, rw in enumerate(batch.runways()):
        one = RandomRunway("C", 55.0, duration=3.0, seed=seeds[r])
        assert rw == one and rw.realisation_length == one.realisation_length
        assert "_grid" not in rw.__dict__, "no second synthesis"
        assert np.array_equal(rw._spline._c, one._spline._c) and rw._spline.period == one._spline.period
        assert all(np.array_equal(a, b) for a, b in zip(rw.elevation_on_grid(t), one.elevation_on_grid(t)))
        assert np.array_equal(rw.grid()[1], one.grid()[1])  # computed on demand, the same realisation


def test_batch_runways_share_the_seed_independent_layout():
    """The realisations of a batch carry the template's layout (grid, harmonics, amplitudes): it is not
    recomputed per sample, and it equals the one each realisation would compute."""
    tpl = RandomRunway("C", 55.0, duration=2.0)
    rws = RandomRunwayBatch(tpl, [1, 2, 3]).runways()
    assert all(rw.__dict__["_layout"] is tpl._layout for rw in rws)
    own = RandomRunway("C", 55.0, duration=2.0, seed=2)._layout
    assert own.keys() == tpl._layout.keys()
    assert all(np.array_equal(own[k], tpl._layout[k]) for k in own)


def test_runway_caches_do_not_serialise_threads():
    """Two threads compute the cached properties of two runways at once (Python 3.11's
    functools.cached_property holds one lock per property for every instance: this would wait forever)."""
    import threading

    from sim.runway._scratch import cached_property

    inside = threading.Barrier(2, timeout=10.0)

    class Slow:
        calls = 0

        @cached_property
        def value(self):
            Slow.calls += 1
            inside.wait()  # both threads must be inside the computation together
            return id(self)

    a, b = Slow(), Slow()
    out = {}
    threads = [threading.Thread(target=lambda o=o: out.__setitem__(id(o), o.value)) for o in (a, b)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(20.0)
    assert not inside.broken and out == {id(a): id(a), id(b): id(b)}
    assert a.value == id(a) and Slow.calls == 2  # computed once per instance, then cached
    assert isinstance(RandomRunwayBatch.__dict__["coefficients"], cached_property)
    assert isinstance(RandomRunway.__dict__["_layout"], cached_property)
