"""Measured runway profile from CSV: safe parsing, line-numbered errors, interpolant (docs/theory/runway.md, docs/reliability.md)."""

import casadi as ca
import matplotlib

matplotlib.use("Agg")
import numpy as np
import pytest

from sim.errors import InputError, ProfileError
from sim.runway import MeasuredProfile, read_profile_csv


def _write(tmp_path, text, name="profile.csv"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_reads_header_comments_and_blank_lines(tmp_path):
    p = _write(tmp_path, "\ufeffdistance_m,elevation_m\n# measured 2026\n0,0\n\n1.5, 0.002\n3,-0.001\n")
    d, e = read_profile_csv(p)
    np.testing.assert_array_equal(d, [0.0, 1.5, 3.0])
    np.testing.assert_array_equal(e, [0.0, 0.002, -0.001])


@pytest.mark.parametrize("sep", [";", "\t"])
def test_other_separators(tmp_path, sep):
    p = _write(tmp_path, f"0{sep}0\n1{sep}0.01\n")
    d, e = read_profile_csv(p)
    np.testing.assert_array_equal(e, [0.0, 0.01])


@pytest.mark.parametrize(
    "text, match",
    [
        ("x,y\n0,0\n1,abc\n2,0\n", r"line 3: elevation must be a number in m, got 'abc'"),
        ("0,0\n1,0\n__import__('os'),0\n", r"line 3: distance must be a number in m"),
        ("0,0\n1,nan\n2,0\n", r"line 2: elevation must be finite \(m\), got nan"),
        ("0,0\n1,0\ninf,0\n", r"line 3: distance must be finite \(m\), got inf"),
        ("0,0\n2,0\n2,0.1\n", r"line 3: distance must be strictly increasing \(m\), got 2\.0 after 2\.0"),
        ("# c\n0,0\n5,0\n4,0.1\n", r"line 4: distance must be strictly increasing"),
        ("0,0\n1,0,7\n", r"line 2: expected 2 fields \(distance m, elevation m\), got 3"),
        ("0,0\n1\n", r"line 2: expected 2 fields"),
        ("distance,elevation\n0,0\n", r"needs at least 2 data rows .* got 1"),
        ("", r"needs at least 2 data rows .* got 0"),
    ],
)
def test_malformed_files_name_the_line(tmp_path, text, match):
    p = _write(tmp_path, text)
    with pytest.raises(ProfileError, match=match):
        MeasuredProfile.from_csv(p, speed=10.0)


def test_missing_file_is_input_error(tmp_path):
    with pytest.raises(InputError, match="cannot read runway profile"):
        read_profile_csv(tmp_path / "nope.csv")


def test_from_arrays_validation():
    with pytest.raises(ProfileError, match=r"row 2: distance must be strictly increasing"):
        MeasuredProfile([0.0, 1.0, 0.5], [0, 0, 0])
    with pytest.raises(ProfileError, match=r"same length, got 3 and 2"):
        MeasuredProfile([0.0, 1.0, 2.0], [0, 0])
    with pytest.raises(ProfileError, match=r"at least 2 rows"):
        MeasuredProfile([0.0], [0.0])
    with pytest.raises(InputError, match=r"profile speed must be > 0 m/s, got -1\.0"):
        MeasuredProfile([0.0, 1.0], [0.0, 0.0], speed=-1.0)
    with pytest.raises(InputError, match=r"interpolation must be one of"):
        MeasuredProfile([0.0, 1.0], [0.0, 0.0], interpolation="cubic")


def test_time_mapping_interpolation_and_rate(tmp_path):
    x = np.linspace(10.0, 210.0, 401)
    z = 0.01 * np.sin(2 * np.pi * x / 25.0)
    p = _write(tmp_path, "distance,elevation\n" + "\n".join(f"{a:.17g},{b:.17g}" for a, b in zip(x, z)))
    prof = MeasuredProfile.from_csv(p, speed=20.0, start=0.5)
    assert prof.profile_length == pytest.approx(200.0)
    t = np.linspace(0.6, 10.4, 300)
    y, yd = prof.sample(t)
    xt = 10.0 + 20.0 * (t - 0.5)
    np.testing.assert_allclose(y, 0.01 * np.sin(2 * np.pi * xt / 25.0), atol=2e-6, err_msg="elevation at V t")
    np.testing.assert_allclose(
        yd, 20.0 * 0.01 * 2 * np.pi / 25.0 * np.cos(2 * np.pi * xt / 25.0), atol=2e-4, err_msg="rate = V dy/dx"
    )
    y0, yd0 = prof.sample([0.0, 0.4])
    np.testing.assert_allclose(y0, z[0], atol=1e-12)
    np.testing.assert_allclose(yd0, 0.0, atol=1e-12, err_msg="held before the profile starts")
    # differentiable through CasADi (usable inside an NLP): d y / d speed-scaled time
    for sym in (ca.SX, ca.MX):
        ts = sym.sym("t")
        ye, yde = prof.expr(ts)
        f = ca.Function("f", [ts], [yde - ca.jacobian(ye, ts), ca.jacobian(yde, ts)])
        r, acc = f(3.3)
        assert abs(float(r)) < 1e-9 and np.isfinite(float(acc))


def test_short_profile_falls_back_to_linear():
    prof = MeasuredProfile([0.0, 10.0], [0.0, 0.1], speed=10.0)
    assert prof.effective_interpolation == "linear"
    y, yd = prof.sample([0.5])
    assert float(y[0]) == pytest.approx(0.05) and float(yd[0]) == pytest.approx(0.1)


def test_linear_interpolation_breakpoints():
    prof = MeasuredProfile([0.0, 10.0, 20.0], [0.0, 0.1, 0.0], speed=10.0, interpolation="linear")
    assert prof.breakpoints() == pytest.approx((0.0, 1.0, 2.0))
    y, yd = prof.sample([0.5, 1.5])
    np.testing.assert_allclose(y, [0.05, 0.05])
    np.testing.assert_allclose(yd, [0.1, -0.1])


def test_check_covers_names_distances(tmp_path):
    p = _write(tmp_path, "0,0\n100,0.01\n")
    prof = MeasuredProfile.from_csv(p, speed=55.0, start=0.5)
    prof.check_covers(2.3)
    with pytest.raises(InputError, match=r"too short: a run to t_end = 10 s at 55 m/s .* needs 522\.500 m .* available 100\.000 m"):
        prof.check_covers(10.0)


def test_value_semantics_and_plots():
    import matplotlib.pyplot as plt

    a = MeasuredProfile([0.0, 1.0, 2.0], [0.0, 0.01, 0.0], speed=5.0)
    b = MeasuredProfile(np.array([0.0, 1.0, 2.0]), (0.0, 0.01, 0.0), speed=5.0)
    assert a == b and hash(a) == hash(b)
    assert a != MeasuredProfile([0.0, 1.0, 2.0], [0.0, 0.02, 0.0], speed=5.0)
    with pytest.raises(ValueError):
        a.distance[0] = 5.0  # read-only arrays
    for ax in (a.plot(t_end=0.4, dt=0.01), a.plot_distance()):
        assert ax.get_lines()
        plt.close(ax.figure)


def test_pickle_round_trip():
    import pickle

    a = MeasuredProfile([0.0, 1.0, 2.0, 3.0], [0.0, 0.01, 0.0, 0.02], speed=5.0, source="x.csv")
    a.sample([0.1])
    b = pickle.loads(pickle.dumps(a))
    assert a == b and b.source == "x.csv"
    np.testing.assert_allclose(b.sample([0.3])[0], a.sample([0.3])[0])
    with pytest.raises(ValueError):
        b.elevation[0] = 1.0
