"""Report section random_runway: every quoted number equals monte_carlo()/covariance for the same case."""

import numpy as np
import pytest

import sim.report.random_runway as rr
from sim.covariance import lyapunov_rms, transfer_function_rms
from sim.montecarlo import monte_carlo
from sim.montecarlo.theory import linear_output_system
from sim.report import ReportContext, section_names
from sim.core.model import get_model


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    mp = pytest.MonkeyPatch()
    mp.setattr(rr, "QUICK_SAMPLES", 40)
    try:
        ctx = ReportContext(out, quick=True)
        md = rr.section(ctx)
    finally:
        mp.undo()
    return ctx, md


def test_section_is_registered():
    assert "random_runway" in section_names()


def test_monte_carlo_numbers_equal_monte_carlo_for_the_same_seeded_case(report):
    ctx, md = report
    v = ctx.values["random_runway"]
    assert v["samples"] == 40 and v["seed"] == rr.SEED
    ref = monte_carlo("passive", samples=40, seed=rr.SEED, runway_class="C", speed=55.0, t_end=10.0, dt=1e-3,
                      t_skip=1.0, progress=False)
    st = ref.statistics()
    for key, unit in (("body_acceleration", "m_s2"), ("body_displacement", "m"), ("stroke", "m"),
                      ("tyre_force", "N")):
        got, want = v["monte_carlo"][key], st[f"rms_{key}_{unit}"]
        assert got["mean"] == want["mean"] and got["std"] == want["std"], key
        assert got["ci95"] == list(want["ci95"]), key
        assert f"{want['mean']:.5g}" in md, f"{key} mean not quoted in the Markdown"
    assert v["substeps"] == ref.info["substeps"]


def test_frequency_domain_numbers_equal_covariance(report):
    ctx, _ = report
    fd = ctx.values["random_runway"]["frequency_domain"]
    m = get_model("passive")
    A, B, C, D, names = linear_output_system(m, m.params())
    iso = transfer_function_rms(A, B, C, D, names, speed=55.0, roughness="C", band=(0.01, 10.0))
    ly = lyapunov_rms(A, B, C, D, names, speed=55.0, roughness="C", n_low=0.01, n_high=10.0)
    for key in ("body_acceleration", "body_displacement", "stroke", "tyre_force"):
        assert fd[key]["iso_band"] == pytest.approx(iso.rms[key], rel=1e-12), key
        assert fd[key]["lyapunov"] == pytest.approx(ly.rms[key], rel=1e-12), key
        assert fd[key]["tf_filter"] == pytest.approx(ly.rms[key], rel=5e-3), f"{key}: TF-filter vs Lyapunov > 0.5 %"
    acc = ctx.values["random_runway"]["monte_carlo"]["body_acceleration"]
    assert abs(acc["relative_difference"]) < 0.03, "MC mean body acceleration within 3 % of the TF value"
    # class scaling: RMS ∝ sqrt(Gd(n0)), factor 2 per class for a linear model
    cls = ctx.values["random_runway"]["classes"]
    assert cls["D"]["iso_band"] == pytest.approx(2 * cls["C"]["iso_band"], rel=1e-9)


def test_figures_and_psd_check_written(report):
    ctx, md = report
    for name in ("histograms", "psd", "profile", "classes"):
        assert (ctx.out / f"random_runway_{name}.png").stat().st_size > 10_000, name
    chk = ctx.values["random_runway"]["psd_check"]
    assert chk["long_max_abs_error"] < 0.10, "the 20 km realisation matches the ISO PSD in every octave within 10 %"
    assert np.isfinite(chk["mean_abs_error"]) and f"{100 * chk['mean_abs_error']:.1f} %" in md


def test_histograms_mark_the_frequency_domain_value_of_every_rms_signal():
    res = monte_carlo("passive", samples=6, seed=1, t_end=1.0, t_skip=0.2, progress=False)
    fig = res.plot_histograms()
    for ax in fig.axes:
        labels = [ln.get_label() for ln in ax.get_lines()]
        assert "frequency domain" in labels, f"{ax.get_xlabel()}: no frequency-domain marker"
        assert "[" in ax.get_xlabel(), "axis label needs a unit"
