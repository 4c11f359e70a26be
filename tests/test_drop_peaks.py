"""Drop-test peaks and efficiency are the system's, not the output grid's (issue 16).

A metering pin that halves the net orifice area within 7 mm of stroke (0.200 → 0.207 m) makes a
strut-force spike of a few ms at the 3.66 m/s reserve-energy sink speed; on the 1 ms grid the
sampled maximum misses its top by 1.4 %.
"""

from __future__ import annotations

import numpy as np
import pytest

from sim.oleo.drop import drop_test
from sim.numerics.peaks import candidates

#: zero pin area up to 0.200 m, 2e-4 m² (half the 4e-4 m² orifice) from 0.207 m (held beyond): a
#: three-knot table, which the generated model takes as it is (any knot count)
PIN_S = (0.0, 0.200, 0.207)
PIN_A = (0.0, 0.0, 2e-4)
#: grid independence asked of the refined figures
REL = 1e-3


def spike(dt):
    return drop_test("nonlinear", sink_speed=3.66, t_end=0.4, dt=dt, pin_s=PIN_S, pin_a=PIN_A)


@pytest.fixture(scope="module")
def coarse():
    return spike(1e-3)


@pytest.fixture(scope="module")
def fine():
    return spike(1e-5)


def grid_efficiency(r):
    """The former definition: trapezoid ∫Fs ds over the output samples, sampled maxima."""
    k = int(np.argmax(r.outputs["stroke"])) + 1
    s, F = r.outputs["stroke"][:k], r.outputs["strut_force"][:k]
    return float(np.sum(0.5 * (F[1:] + F[:-1]) * np.diff(s))) / (float(F.max()) * float(s[-1]))


def test_peak_force_and_efficiency_do_not_depend_on_the_output_grid(coarse, fine):
    assert not coarse.bottomed_out and not fine.bottomed_out
    assert coarse.peak_strut_force == pytest.approx(fine.peak_strut_force, rel=REL)
    assert coarse.strut_efficiency == pytest.approx(fine.strut_efficiency, rel=REL)
    assert coarse.max_stroke == pytest.approx(fine.max_stroke, rel=REL)
    assert coarse.peak_tyre_force == pytest.approx(fine.peak_tyre_force, rel=REL)
    assert coarse.time_of_peak_strut_force_s == pytest.approx(fine.time_of_peak_strut_force_s, abs=1e-6)
    assert coarse.time_of_max_stroke_s == pytest.approx(fine.time_of_max_stroke_s, abs=1e-5)


def test_the_grid_maximum_misses_the_spike(coarse, fine):
    # the former figures (grid max, trapezoid efficiency) at 1 ms are off by more than the tolerance
    grid_peak = float(np.max(coarse.outputs["strut_force"]))
    assert grid_peak < fine.peak_strut_force * (1 - REL), f"grid max {grid_peak:.0f} N"
    assert abs(grid_efficiency(coarse) / fine.strut_efficiency - 1) > REL


def test_refined_peaks_against_independent_references(coarse):
    # the refined peak is at least every grid sample (to the integrator's tolerance, rtol 1e-8)
    for name in ("strut_force", "tyre_force", "stroke"):
        assert coarse.peaks[name].value >= np.max(coarse.outputs[name]) * (1 - 1e-8), name
    for name in ("body_acceleration", "wheel_acceleration"):
        assert coarse.peaks[name].value >= np.max(np.abs(coarse.outputs[name])) * (1 - 1e-8), name
    # at max stroke the stroke rate is zero: 1e-4 m/s moves the strut 0.1 µm in a ms
    assert abs(coarse.peaks["stroke"].at["stroke_rate"]) < 1e-4
    # the force peaks at the pin knot where the area stops shrinking (0.207 m), to 1 µm
    assert coarse.peaks["strut_force"].at["stroke"] == pytest.approx(0.207, abs=1e-6)
    # the absorbed energy W = ∫Fs·ṡ dt peaks at max stroke (dW/dt = Fs·ṡ = 0, then the strut extends):
    # at least every grid sample to 1 mJ (rtol 1e-8 of 49 kJ), above them by less than 1 J
    w_grid = float(np.max(coarse.strut_work))
    assert w_grid - 1e-3 <= coarse.compression_strut_work <= w_grid + 1.0
    f = coarse.figures()
    for key in ("time_of_peak_strut_force_s", "time_of_peak_tyre_force_s", "time_of_max_stroke_s",
                "time_of_peak_body_acceleration_s", "time_of_peak_wheel_acceleration_s"):
        assert 0 <= f[key] <= 0.4, key


def test_quadrature_is_the_work_of_the_strut_force(coarse, fine):
    # ∫Fs·ṡ dt by the integrator equals the trapezoid ∫Fs ds on the 10 µs grid (a smooth stretch)
    k = int(np.argmax(fine.outputs["stroke"]))
    s, F = fine.outputs["stroke"][:k + 1], fine.outputs["strut_force"][:k + 1]
    trap = float(np.sum(0.5 * (F[1:] + F[:-1]) * np.diff(s)))
    assert fine.strut_work[k] == pytest.approx(trap, rel=1e-5)
    assert coarse.compression_strut_work == pytest.approx(fine.compression_strut_work, rel=1e-6)


def test_default_drop_figures_on_a_smooth_run():
    r = drop_test(t_end=0.4)
    # smooth force peak: the grid reads it to 1e-5, the refined value is above it
    grid = float(np.max(r.outputs["strut_force"]))
    assert grid <= r.peak_strut_force <= grid * (1 + 1e-5)
    assert abs(r.peaks["stroke"].at["stroke_rate"]) < 1e-4


def test_candidates():
    y = np.array([0.0, 1.0, 0.2, 0.4, 0.3, 0.9, 0.1])
    assert candidates(y) == [0, 1, 5, 6]          # 0.4 < 50 % of the max 1.0 is not a candidate
    assert candidates(y, fraction=0.3) == [0, 1, 3, 5, 6]
