"""Frequency-domain / covariance analysis of linear models under a random runway (docs/theory/runway.md, issue 5)."""

import math

import numpy as np
import pytest

from sim.covariance import (
    ShapingFilter,
    compare_methods,
    filter_transfer_function_rms,
    frequency_response,
    lyapunov_rms,
    solve_lyapunov,
    transfer_function_rms,
)
from sim.errors import InputError, UnstableError
from sim.runway import RandomRunway, iso8608_psd, iso8608_variance

NAMES = ["body_acceleration", "body_displacement", "stroke", "tyre_load"]


def quarter_model(m1=8800.0, m2=260.0, c1=37411.0, k1=324578.6, k2=1.0e6, c2=3711.6):
    """Passive quarter aircraft of docs/theory/gear-models.md, x = [z1, z2, z1', z2'], u = [y, y']."""
    A = np.array(
        [
            [0, 0, 1, 0],
            [0, 0, 0, 1],
            [-k1 / m1, k1 / m1, -c1 / m1, c1 / m1],
            [k1 / m2, -(k1 + k2) / m2, c1 / m2, -(c1 + c2) / m2],
        ]
    )
    B = np.array([[0, 0], [0, 0], [0, 0], [k2 / m2, c2 / m2]])
    C = np.vstack([A[2], [1, 0, 0, 0], [1, -1, 0, 0], [0, -k2, 0, -c2]])  # z1'', z1, z1-z2, Ft
    D = np.array([[0, 0], [0, 0], [0, 0], [k2, c2]])
    return A, B, C, D


@pytest.fixture(scope="module")
def model():
    return quarter_model()


def test_lyapunov_and_transfer_function_agree(model):
    cmp = compare_methods(*model, NAMES, speed=55.0, roughness="C")
    for k in NAMES:
        ly, tf = cmp.lyapunov.rms[k], cmp.tf_filter.rms[k]
        assert math.isfinite(ly) and ly > 0, f"{k}: Lyapunov RMS {ly}"
        assert tf == pytest.approx(ly, rel=5e-3), f"{k}: TF {tf:.6g} vs Lyapunov {ly:.6g} differ > 0.5 %"
    assert cmp.max_relative_difference() < 1e-4, cmp.summary()  # in practice ~1e-7
    # the band-limited ISO result is a different PSD: same order of magnitude, not equal
    for k in NAMES:
        assert 0.7 < cmp.iso_band.rms[k] / cmp.lyapunov.rms[k] < 1.3, cmp.summary()
    assert "lyapunov" in cmp.summary()


def test_solve_lyapunov_matches_scipy(model):
    linalg = pytest.importorskip("scipy.linalg")
    A, B, _, _ = model
    f = ShapingFilter(55.0, "C")
    Af, Bf, Cu, Du = f.state_space()
    Aa = np.block([[A, B @ Cu], [np.zeros((2, 4)), Af]])
    Ba = np.vstack([B @ Du, Bf])
    P = solve_lyapunov(Aa, Ba @ Ba.T)
    Ps = linalg.solve_continuous_lyapunov(Aa, -Ba @ Ba.T)
    np.testing.assert_allclose(P, Ps, rtol=1e-8, atol=1e-10 * np.max(np.abs(Ps)))
    assert np.max(np.abs(Aa @ P + P @ Aa.T + Ba @ Ba.T)) < 1e-9 * np.max(np.abs(Ba @ Ba.T))


def test_time_domain_simulation_matches_iso_band(model):
    """Independent check: lsim of a random realisation vs the TF integral of the ISO band PSD.

    The realisation is periodic (period Lp / V) with exact band power per harmonic, so the RMS
    over one full period after one period of spin-up is a deterministic number.
    """
    signal = pytest.importorskip("scipy.signal")
    A, B, C, D = model
    V = 55.0
    r = RandomRunway("C", speed=V, length=1100.0, seed=7)
    T = r.realisation_length / V
    dt = 2e-4  # 5 kHz: the band reaches 550 Hz at 55 m/s
    t = np.arange(0.0, 2 * T, dt)
    y, yd = r.elevation_on_grid(np.mod(t, T))
    _, z, _ = signal.lsim(signal.StateSpace(A, B, C, D), np.column_stack([y, yd]), t)
    rms_td = np.sqrt(np.mean(z[t >= T] ** 2, axis=0))
    iso = transfer_function_rms(A, B, C, D, NAMES, speed=V, roughness="C")
    for i, k in enumerate(NAMES):
        assert rms_td[i] == pytest.approx(iso.rms[k], rel=0.02), (
            f"{k}: time-domain RMS {rms_td[i]:.5g} vs frequency-domain {iso.rms[k]:.5g}"
        )


def test_first_order_filter_has_infinite_tyre_load(model):
    ly = lyapunov_rms(*model, NAMES, speed=55.0, roughness="C", n_high=None)
    tf = filter_transfer_function_rms(*model, NAMES, speed=55.0, roughness="C", n_high=None)
    assert ly.infinite == ("tyre_load",) and tf.infinite == ("tyre_load",)
    assert math.isinf(ly["tyre_load"]) and math.isinf(tf["tyre_load"])
    for k in NAMES[:3]:
        assert tf[k] == pytest.approx(ly[k], rel=5e-3), f"{k} first-order filter: TF vs Lyapunov"


def test_pure_input_outputs_against_closed_forms():
    """z = y and z = y' for a trivially stable system: checks the PSD scaling of all methods."""
    V, gd0 = 40.0, 1024e-6
    A = np.array([[-1.0]])
    B = np.zeros((1, 2))
    C = np.zeros((2, 1))
    D = np.array([[1.0, 0.0], [0.0, 1.0]])
    names = ["y", "yd"]
    iso = transfer_function_rms(A, B, C, D, names, speed=V, roughness="D")
    assert iso.variance["y"] == pytest.approx(iso8608_variance("D"), rel=1e-6)
    assert iso.variance["yd"] == pytest.approx(4 * math.pi**2 * V**2 * gd0 * 0.1**2 * (10 - 0.01), rel=1e-6)
    f = ShapingFilter(V, "D")
    ly = lyapunov_rms(A, B, C, D, names, speed=V, roughness="D")
    assert ly.variance["y"] == pytest.approx(f.variance(), rel=1e-9)
    tf = filter_transfer_function_rms(A, B, C, D, names, speed=V, roughness="D")
    assert tf.variance["y"] == pytest.approx(f.variance(), rel=1e-5)
    assert tf.variance["yd"] == pytest.approx(ly.variance["yd"], rel=1e-5)


def test_filter_psd_follows_iso_law_mid_band():
    f = ShapingFilter(55.0, "C")
    n = np.geomspace(0.2, 0.5, 5)
    ratio = f.spatial_psd(n) / iso8608_psd(n, "C")
    np.testing.assert_allclose(ratio, 1.0, rtol=3e-3, err_msg="filter PSD must follow (n/n0)^-2 in mid band")
    assert f.spatial_psd(0.01) / iso8608_psd(0.01, "C") == pytest.approx(0.5, rel=1e-3)  # corner: -3 dB


def test_frequency_response_static_gain(model):
    A, B, C, D = model
    H = frequency_response(A, B, C, D, [1e-6])
    # at DC the aircraft follows the runway: z1 = y, stroke = 0, tyre load = 0
    np.testing.assert_allclose(np.abs(H[0, 1:]), [1.0, 0.0, 0.0], atol=1e-6)


def test_result_object(model):
    r = lyapunov_rms(*model, NAMES, speed=55.0, roughness="C")
    d = r.to_dict()
    assert d["method"] == "lyapunov" and d["speed_m_s"] == 55.0 and d["gd_n0_m3"] == pytest.approx(256e-6)
    assert set(d["rms"]) == set(NAMES) and r["stroke"] == d["rms"]["stroke"]


def test_errors(model):
    A, B, C, D = model
    with pytest.raises(UnstableError, match="stable A"):
        lyapunov_rms(-A, B, C, D, NAMES, speed=55.0)
    with pytest.raises(InputError, match=r"B must have shape \(n, 2\)"):
        transfer_function_rms(A, B[:, :1], C, D, NAMES, speed=55.0)
    with pytest.raises(InputError, match="need 4 distinct output names"):
        transfer_function_rms(A, B, C, D, NAMES[:3], speed=55.0)
    with pytest.raises(InputError, match=r"speed must be > 0 m/s"):
        transfer_function_rms(A, B, C, D, NAMES, speed=0.0)
    with pytest.raises(InputError, match="roughness class must be one of"):
        lyapunov_rms(A, B, C, D, NAMES, speed=55.0, roughness="K")
    with pytest.raises(InputError, match="n_high must be > n_low"):
        ShapingFilter(55.0, n_low=1.0, n_high=0.5)
