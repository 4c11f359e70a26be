"""Deterministic runway inputs: repeated bumps, steps, ramps, superposition (docs/theory/runway.md, docs/reliability.md)."""

import math

import casadi as ca
import matplotlib

matplotlib.use("Agg")
import numpy as np
import pytest

from sim.errors import InputError
from sim.runway import Bump, Delayed, Ramp, RepeatedBumps, RunwayInput, Step, Superposition


def _num_rate(inp, t, h=1e-6):
    yp, _ = inp.sample(t + h)
    ym, _ = inp.sample(t - h)
    return (yp - ym) / (2 * h)


@pytest.mark.parametrize(
    "inp",
    [
        RepeatedBumps(height=0.05, length=30.0, count=3, spacing=45.0, speed=50.0, start=0.2),
        RepeatedBumps(height=0.05, length=30.0, count=2, spacing=30.0, speed=50.0, start=0.0),
        Step(height=-0.04, rise_length=2.0, speed=40.0, start=0.3),
        Step(height=0.04, rise_length=2.0, speed=40.0, start=0.3, shape="linear"),
        Ramp(height=0.2, length=20.0, speed=40.0, start=0.1),
        Superposition((Bump(), Step(start=2.0))),
    ],
    ids=lambda i: type(i).__name__,
)
def test_rate_is_derivative_of_elevation(inp):
    bps = np.asarray(inp.breakpoints())
    t = np.linspace(0.0, 4.0, 801)
    t = t[np.min(np.abs(t[:, None] - bps[None, :]), axis=1) > 1e-4]  # away from kinks
    y, yd = inp.sample(t)
    num = _num_rate(inp, t)
    scale = max(np.max(np.abs(yd)), 1e-9)
    err = np.max(np.abs(num - yd)) / scale
    assert err < 1e-5, f"{inp.label()}: analytic rate differs from d/dt of elevation by {err:.2e} (relative)"
    assert np.all(np.isfinite(y)) and np.all(np.isfinite(yd))


def test_repeated_bumps_shape_and_breakpoints():
    r = RepeatedBumps(height=0.06, length=44.0, count=3, spacing=66.0, speed=55.0, start=0.5)
    tb = np.asarray(r.breakpoints())
    starts = 0.5 + np.arange(3) * 66.0 / 55.0
    expected = np.sort(np.concatenate([starts, starts + 44.0 / 55.0]))
    np.testing.assert_allclose(tb, expected, atol=1e-12, err_msg="bump start/end times")
    y, _ = r.sample(starts + 0.5 * 44.0 / 55.0)
    np.testing.assert_allclose(y, 0.06, atol=1e-12, err_msg="each bump crest equals the height")
    y, yd = r.sample([0.4, starts[0] + 0.9, starts[-1] + 0.81, 10.0])
    np.testing.assert_allclose(y, 0.0, atol=1e-12, err_msg="level runway before/between/after bumps")
    # each bump equals a single Bump shifted in time
    t = np.linspace(0, 5, 2001)
    total = sum(Bump(height=0.06, length=44.0, speed=55.0, start=float(s)).sample(t)[0] for s in starts)
    np.testing.assert_allclose(r.sample(t)[0], total, atol=1e-12, err_msg="sum of single bumps")
    assert r.end_time == pytest.approx(starts[-1] + 0.8)


def test_back_to_back_bumps_have_no_duplicate_breakpoints():
    r = RepeatedBumps(count=3, spacing=44.0, length=44.0, speed=55.0, start=0.0)
    assert len(r.breakpoints()) == 4, r.breakpoints()


def test_step_reaches_height_and_is_smooth():
    s = Step(height=0.05, rise_length=1.1, speed=55.0, start=0.5)
    y, yd = s.sample([0.49, 0.5, 0.51, 0.52, 3.0])
    np.testing.assert_allclose(y, [0.0, 0.0, 0.025, 0.05, 0.05], atol=1e-12)
    assert yd[1] == pytest.approx(0.0, abs=1e-12) and yd[3] == pytest.approx(0.0, abs=1e-12), (
        "1-cosine step must have zero rate at both ends"
    )
    assert max(s.sample(np.linspace(0.5, 0.52, 101))[1]) == pytest.approx(0.5 * 0.05 * math.pi * 55 / 1.1, rel=1e-3)
    assert s.breakpoints() == pytest.approx((0.5, 0.52))


def test_ramp_grade_and_rate():
    r = Ramp(height=-0.1, length=11.0, speed=55.0, start=0.0)
    assert r.grade == pytest.approx(-0.1 / 11.0)
    y, yd = r.sample([0.1, 0.3])
    np.testing.assert_allclose(y, [-0.05, -0.1], atol=1e-12)
    np.testing.assert_allclose(yd, [-0.5, 0.0], atol=1e-12)


def test_inputs_work_on_sx_and_mx():
    for inp in (RepeatedBumps(), Step(), Ramp()):
        for sym in (ca.SX, ca.MX):
            t = sym.sym("t")
            y, yd = inp.expr(t)
            f = ca.Function("f", [t], [y, yd, ca.jacobian(y, t)])
            a, b, c = (float(v) for v in f(0.6))
            assert b == pytest.approx(c, rel=1e-9, abs=1e-12), f"{inp.label()} ({sym.__name__}): yd != dy/dt"


@pytest.mark.parametrize(
    "factory, match",
    [
        (lambda: RepeatedBumps(height=-1.0), r"bump height must be > 0 m, got -1\.0"),
        (lambda: RepeatedBumps(length=0.0), r"bump length must be > 0 m, got 0\.0"),
        (lambda: RepeatedBumps(count=0), r"count must be an integer >= 1, got 0"),
        (lambda: RepeatedBumps(count=2.5), r"count must be an integer >= 1"),
        (lambda: RepeatedBumps(length=44.0, spacing=40.0), r"spacing must be >= bump length 44 m"),
        (lambda: RepeatedBumps(speed=float("nan")), r"bump speed must be finite \(m/s\)"),
        (lambda: RepeatedBumps(start=-0.1), r"bump start must be >= 0 s, got -0\.1"),
        (lambda: Step(height=0.0), r"step height must be != 0 m, got 0\.0"),
        (lambda: Step(rise_length=-2.0), r"step rise_length must be > 0 m, got -2\.0"),
        (lambda: Step(shape="square"), r"step shape must be one of"),
        (lambda: Step(speed="fast"), r"step speed must be a real number in m/s"),
        (lambda: Ramp(length=float("inf")), r"ramp length must be finite \(m\)"),
        (lambda: Ramp(speed=0.0), r"ramp speed must be > 0 m/s, got 0\.0"),
        (lambda: Superposition(()), r"superposition needs one or more RunwayInput"),
        (lambda: Delayed(Bump(), -1.0), r"delay must be >= 0 s"),
    ],
)
def test_validation_messages(factory, match):
    with pytest.raises(InputError, match=match):
        factory()


def test_value_objects_are_frozen_and_comparable():
    a, b = Step(height=0.03), Step(height=0.03)
    assert a == b and hash(a) == hash(b)
    with pytest.raises(Exception):
        a.height = 0.1  # frozen dataclass


def test_check_covers_default_and_delayed():
    assert Bump().check_covers(100.0) is None
    assert isinstance(Bump().delayed(0.2), RunwayInput)
    assert Superposition((Bump(), Ramp())).check_covers(50.0) is None


def test_plots_draw():
    import matplotlib.pyplot as plt

    for inp in (RepeatedBumps(), Step(), Ramp(), Superposition((Bump(), Step()))):
        ax = inp.plot(t_end=3.0, dt=0.01)
        assert ax.get_lines(), f"{inp.label()} drew nothing"
        assert inp.label() in ax.get_title()
        plt.close(ax.figure)


def test_a_delayed_profile_samples_through_its_inner_numpy_path():
    """Delayed.elevation_on_grid is the inner profile's at t − delay: the same values as the expression's."""
    from sim.runway import RandomRunway

    t = np.linspace(0.0, 3.0, 3001)
    for inner in (Bump(), RandomRunway("C", 55.0, duration=4.0, seed=4)):
        d = Delayed(inner, 0.177)
        y, yd = d.elevation_on_grid(t)
        ys, yds = d.sample(t)  # the CasADi expression, mapped
        # as undelayed: the random runway's NumPy spline and CasADi's differ by ~1e-15 m, 3e-12 m/s
        assert np.allclose(y, ys, rtol=0, atol=1e-13) and np.allclose(yd, yds, rtol=0, atol=1e-10)
        assert np.array_equal(y, inner.elevation_on_grid(t - 0.177)[0])


# -- the NumPy sampling path of the closed-form profiles (one formula, two operation sets) ------
CLOSED_FORMS = [Bump(), Bump(height=0.1, length=20.0, speed=40.0, start=0.0), RepeatedBumps(count=3),
                Step(), Step(shape="linear", height=-0.03), Ramp(), Ramp(height=-0.1, start=0.0),
                Superposition((Bump(), Step(start=2.0))), Bump().delayed(0.37)]


@pytest.mark.parametrize("inp", CLOSED_FORMS, ids=lambda i: type(i).__name__)
def test_numpy_samples_equal_the_casadi_expression(inp):
    """``sample`` (NumPy, nothing built per call) against the CasADi expression mapped over the same times:
    the same formula, so equal up to the last bits of each library's cos/sin (1e-15 of the height)."""
    t = np.concatenate([np.linspace(-0.5, 6.0, 6501), [0.5, 0.5 + 44.0 / 55.0]])   # breakpoints included
    ts = ca.SX.sym("t")
    ref = ca.Function("ref", [ts], list(inp.expr(ts))).map(t.size)(t[None, :])
    y, yd = inp.sample(t)
    ry, ryd = (np.asarray(r).ravel() for r in ref)
    assert np.max(np.abs(y - ry)) <= 1e-15 * np.max(np.abs(ry))
    assert np.max(np.abs(yd - ryd)) <= 1e-15 * np.max(np.abs(ryd))
    assert y.shape == yd.shape == t.shape and y.flags.writeable


def test_simulate_is_unchanged_by_the_numpy_sampling(monkeypatch):
    """The passive bump run with the NumPy samples against the CasADi-sampled run: states to 1e-12 of their peaks."""
    from sim import simulate
    from sim.runway import base

    new = simulate("passive")
    monkeypatch.setattr(base.RunwayInput, "_closed_form", property(lambda self: False))
    old = simulate("passive")
    for k, v in new.states.items():
        assert np.max(np.abs(v - old.states[k])) <= 1e-12 * np.max(np.abs(old.states[k])), k
