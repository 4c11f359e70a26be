"""Report section "drop" (issue 4): its numbers are those of drop_test()/optimise_pin()/equilibrium."""

import numpy as np
import pytest

from sim.oleo.drop import drop_test
from sim.oleo.equilibrium import linearise_at_equilibrium
from sim.oleo.pin import optimise_pin
from sim.report import ReportContext, section_names
from sim.report import drop as drop_report

#: linear passive quarter defaults, written out independently of sim.core.params
LINEAR_K1, LINEAR_C1 = 324578.6, 37411.0


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    ctx = ReportContext(tmp_path_factory.mktemp("drop_report"))
    md = drop_report.section(ctx)
    return ctx, md


def test_section_is_registered_after_the_existing_sections():
    names = section_names()
    assert "drop" in names and names.index("drop") > names.index("parametric"), names


def test_drop_figures_equal_an_independent_drop_test(report):
    ctx, md = report
    v = ctx.values["drop"]
    ref = drop_test(sink_speed=3.05)
    assert v["sink_speed_m_s"] == 3.05 and v["lift_ratio"] == 1.0
    for key in ("peak_strut_force_n", "peak_tyre_force_n", "load_factor", "max_stroke_m", "strut_efficiency",
                "energy_balance_residual"):
        assert v["drop_test"][key] == pytest.approx(ref.figures()[key], rel=1e-12), key
    fin = ref.energy.final()
    for key in ("orifice_j", "friction_j", "tyre_damping_j", "gas_j", "residual_j"):
        assert v["energy"]["end_of_run"][key] == pytest.approx(fin[key], rel=1e-12, abs=1e-9), key
    k = ref.compression_end
    assert v["energy"]["compression_end"]["gas_j"] == pytest.approx(ref.energy.gas[k], rel=1e-12)
    # the quoted text carries those numbers
    assert f"| {ref.peak_strut_force / 1e3:.2f} |" in md
    assert f"| {ref.strut_efficiency:.4f} |" in md
    assert f"{ref.energy.relative_residual:.2e} of E_in" in md


def test_pin_numbers_equal_an_independent_optimise_pin(report):
    ctx, md = report
    v = ctx.values["drop"]["pin"]
    ref = optimise_pin(sink_speed=3.05)
    assert v["status"] == ref.status == "Solve_Succeeded"
    assert v["iterations"] == ref.iterations
    np.testing.assert_allclose(v["profile_orifice_area_m2"], ref.areas, rtol=1e-9)
    for key in ("peak_strut_force_n", "max_stroke_m", "strut_efficiency", "load_factor"):
        assert v["optimised"][key] == pytest.approx(ref.optimised.figures()[key], rel=1e-9), key
        assert v["baseline"][key] == pytest.approx(ref.baseline.figures()[key], rel=1e-12), key
    assert v["baseline"]["strut_efficiency"] < 0.85 < v["optimised"]["strut_efficiency"]
    assert v["optimised"]["max_stroke_m"] <= 0.95 * 0.40
    assert (f"Strut efficiency {ref.baseline.strut_efficiency:.4f} → {ref.optimised.strut_efficiency:.4f}" in md)
    assert f"status {ref.status} after {ref.iterations} iterations" in md


def test_equilibrium_and_linear_equivalents(report):
    ctx, md = report
    v = ctx.values["drop"]
    assert v["linear_defaults"]["k1_n_m"] == LINEAR_K1 and v["linear_defaults"]["c1_n_s_m"] == LINEAR_C1
    for lam in drop_report.EQUILIBRIUM_LIFT:
        L = linearise_at_equilibrium(lift_ratio=lam)
        e = v["equilibrium"][f"lambda_{lam:g}"]
        assert e["stroke_m"] == pytest.approx(L.equilibrium.stroke, rel=1e-12)
        assert e["k1_n_m"] == pytest.approx(L.k1, rel=1e-12) and e["c1_n_s_m"] == pytest.approx(L.c1, rel=1e-12)
        assert e["max_residual_force_n"] < 1e-6
        assert f"{L.k1:.6g}" in md and f"{L.c1:.6g}" in md


def test_figures_are_written(report):
    ctx, md = report
    for name in ("drop_force_stroke.png", "drop_time_histories.png", "drop_pin_profile.png"):
        assert (ctx.out / name).stat().st_size > 10_000, name
        assert f"]({name})" in md, name
