"""ISO 8608 random runway: reproducibility, PSD, spline/time mapping, validation (docs/theory/runway.md)."""

import casadi as ca
import matplotlib

matplotlib.use("Agg")
import numpy as np
import pytest

from sim.errors import InputError
from sim.runway import ISO8608_CLASSES, RandomRunway, iso8608_psd, iso8608_variance, roughness_gd_n0, welch_psd


def test_iso_classes_values():
    expected = dict(zip("ABCDEFGH", [16, 64, 256, 1024, 4096, 16384, 65536, 262144]))
    for k, g in expected.items():
        assert ISO8608_CLASSES[k] == pytest.approx(g * 1e-6, rel=1e-12), f"class {k}"
        assert roughness_gd_n0(k.lower()) == pytest.approx(g * 1e-6)
    n = np.array([0.05, 0.1, 1.0])
    np.testing.assert_allclose(iso8608_psd(n, "C"), 256e-6 * (n / 0.1) ** -2, rtol=1e-12)
    np.testing.assert_allclose(iso8608_psd(n, 1e-4, waviness=2.5), 1e-4 * (n / 0.1) ** -2.5, rtol=1e-12)


def test_reproducible_from_seed_and_distinct_across_seeds():
    a = RandomRunway("C", speed=55.0, duration=2.0, seed=11)
    b = RandomRunway("C", speed=55.0, duration=2.0, seed=11)
    c = RandomRunway("C", speed=55.0, duration=2.0, seed=12)
    assert a == b and hash(a) == hash(b)
    np.testing.assert_array_equal(a.grid()[1], b.grid()[1], err_msg="same seed must give the same runway")
    assert not np.allclose(a.grid()[1], c.grid()[1]), "different seeds must give different runways"


def test_variance_matches_band_integral_exactly():
    r = RandomRunway("D", speed=40.0, length=800.0, seed=3)
    _, y = r.grid()
    assert np.var(y) == pytest.approx(r.target_variance(), rel=1e-9), (
        "harmonic powers are the exact bin integrals, so the realised variance is the band variance"
    )
    assert r.target_variance() == pytest.approx(iso8608_variance("D"), rel=1e-12)


def test_psd_check_long_realisation():
    r = RandomRunway("C", speed=55.0, length=20000.0, seed=5)
    chk = r.psd_check()
    assert chk.mean_abs_error < 0.05, chk.summary()
    assert chk.max_abs_error < 0.10, f"every octave band within 10 %:\n{chk.summary()}"
    assert chk.passed(0.10)
    assert abs(chk.variance_error) < 0.05, chk.summary()


def test_psd_check_user_exponent():
    r = RandomRunway(2e-5, speed=30.0, length=20000.0, seed=2, waviness=2.5)
    chk = r.psd_check()
    assert chk.max_abs_error < 0.15, chk.summary()


def test_welch_matches_scipy():
    scipy_signal = pytest.importorskip("scipy.signal")
    rng = np.random.default_rng(0)
    y = np.cumsum(rng.standard_normal(4096))
    f, G = welch_psd(y, 0.05, segment_length=512 * 0.05)
    fs, Gs = scipy_signal.welch(y, fs=20.0, window="hann", nperseg=512, noverlap=256)
    np.testing.assert_allclose(f, fs, rtol=1e-12)
    np.testing.assert_allclose(G, Gs, rtol=1e-10, err_msg="NumPy Welch must equal scipy.signal.welch")


def test_spline_matches_harmonic_sum_and_rate():
    r = RandomRunway("C", speed=55.0, duration=2.0, seed=1)
    n, amp, ph = r.harmonics()
    t = np.linspace(0.01, 1.99, 400)
    x = 55.0 * t
    exact = (amp * np.cos(2 * np.pi * n * x[:, None] + ph)).sum(axis=1) - (amp * np.cos(ph)).sum()
    exact_rate = 55.0 * (-amp * 2 * np.pi * n * np.sin(2 * np.pi * n * x[:, None] + ph)).sum(axis=1)
    y, yd = r.elevation_on_grid(t)
    sd = np.std(exact)
    assert np.max(np.abs(y - exact)) < 1e-3 * sd, "spline elevation vs harmonic sum"
    assert np.max(np.abs(yd - exact_rate)) < 2e-2 * np.std(exact_rate), "spline rate vs harmonic sum"


def test_casadi_expr_equals_numpy_grid_and_is_differentiable():
    r = RandomRunway("B", speed=30.0, duration=3.0, seed=4, start=0.2)
    t = np.linspace(0.0, 3.2, 321)
    y_np, yd_np = r.elevation_on_grid(t)
    y_ca, yd_ca = r.sample(t)
    np.testing.assert_allclose(y_ca, y_np, atol=1e-12, err_msg="CasADi and NumPy splines differ")
    np.testing.assert_allclose(yd_ca, yd_np, atol=1e-9)
    assert np.all(np.abs(y_np[t < 0.2]) < 1e-15) and np.all(yd_np[t < 0.2] == 0.0), "level before start"
    for sym in (ca.SX, ca.MX):
        ts = sym.sym("t")
        y, yd = r.expr(ts)
        f = ca.Function("f", [ts], [yd - ca.jacobian(y, ts)])
        assert abs(float(f(1.234))) < 1e-9, f"yd is dy/dt ({sym.__name__})"


def test_inside_integrator():
    r = RandomRunway("C", speed=55.0, duration=1.0, seed=0)
    t = ca.MX.sym("t")
    x = ca.MX.sym("x")
    y, _ = r.expr(t)
    # first-order follower x' = 50 (y - x): exercised through CVODES over the profile
    F = ca.integrator("F", "cvodes", {"x": x, "t": t, "ode": 50.0 * (y - x)}, 0.0, [0.5, 1.0])
    out = np.asarray(F(x0=0.0)["xf"]).ravel()
    assert np.all(np.isfinite(out)) and np.max(np.abs(out)) < 0.2


def test_length_and_check_covers():
    r = RandomRunway("C", speed=50.0, duration=4.0, seed=0, start=0.5)
    assert r.covered_length == pytest.approx(200.0)
    assert r.realisation_length >= 200.0
    r.check_covers(4.5)
    with pytest.raises(InputError, match=r"random runway is .* m long but a run to t_end = 20 s .* needs 975\.000 m"):
        r.check_covers(20.0)
    assert r.delayed(0.3).label().endswith("delayed 0.300 s")
    with pytest.raises(InputError, match="needs"):
        r.delayed(0.3).check_covers(25.0)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(roughness="Z", duration=1.0), r"roughness class must be one of A, B, C, D, E, F, G, H"),
        (dict(roughness=-1e-6, duration=1.0), r"Gd\(n0\) must be > 0 m\^3"),
        (dict(speed=0.0, duration=1.0), r"speed must be > 0 m/s and finite, got 0\.0"),
        (dict(speed=-5.0, duration=1.0), r"speed must be > 0 m/s"),
        (dict(), r"needs exactly one of length \[m\] or duration \[s\]"),
        (dict(length=100.0, duration=1.0), r"needs exactly one of length"),
        (dict(length=-100.0), r"length must be > 0 m"),
        (dict(duration=1.0, seed=-1), r"seed must be an integer >= 0"),
        (dict(duration=1.0, seed=1.5), r"seed must be an integer >= 0"),
        (dict(duration=1.0, n_min=10.0, n_max=1.0), r"n_max must be > n_min"),
        (dict(duration=1.0, dx=0.06), r"dx must be < 1/\(2 n_max\) = 0\.05 m, got 0\.06"),
        (dict(duration=1.0, waviness=0.0), r"waviness w must be > 0"),
    ],
)
def test_validation(kwargs, match):
    with pytest.raises(InputError, match=match):
        RandomRunway(**kwargs)


def test_plots():
    import matplotlib.pyplot as plt

    r = RandomRunway("C", speed=55.0, length=1200.0, seed=0)
    for ax in (r.plot(t_end=2.0, dt=0.01), r.plot_distance(max_length=100.0), r.plot_psd()):
        assert ax.get_lines()
        plt.close(ax.figure)


def test_pickle_round_trip_is_small_and_identical():
    import pickle

    r = RandomRunway("C", speed=55.0, duration=10.0, seed=9)
    t = np.linspace(0.0, 9.0, 50)
    y, yd = r.elevation_on_grid(t)
    r.sample(t)  # populate the CasADi cache
    blob = pickle.dumps(r)
    assert len(blob) < 2000, f"pickled runway should carry parameters only, got {len(blob)} bytes"
    r2 = pickle.loads(blob)
    assert r2 == r
    np.testing.assert_array_equal(r2.elevation_on_grid(t)[0], y)
    np.testing.assert_allclose(r2.sample(t)[1], yd, atol=1e-9)
