"""Report section "cases": its numbers are those of landing_cases()/optimise_pin(cases=...)/design_gear().

The section runs about 27 s (three pin optimisations and a sizing), so it is marked slow; each of its
computations is checked in the default suite by tests/test_landing_cases.py and tests/test_sizing.py.
"""

import pytest

from sim.oleo.cases import landing_cases
from sim.report import ReportContext, section_names
from sim.report import cases as cases_report


def test_section_is_registered_after_the_drop_section():
    names = section_names()
    assert names.index("cases") == names.index("drop") + 1, names


@pytest.mark.slow
def test_case_tables_equal_independent_runs(tmp_path):
    ctx = ReportContext(tmp_path)
    md = cases_report.section(ctx)
    v = ctx.values["cases"]
    ref = landing_cases()
    for got, want in zip(v["default"]["cases"], ref.to_dict()["cases"]):
        for key in ("load_factor", "max_stroke_m", "stroke_margin_m", "effective_mass_kg", "strut_efficiency"):
            assert got[key] == pytest.approx(want[key], rel=1e-12), key
        assert f"| {want['case']} | {want['sink_speed_m_s']:g} | {want['mass_kg']:.0f} | {want['load_factor']:.3f} |" in md
    w = v["worst_load_factor"]
    assert w["multi_case_pin"] < w["single_case_pin"] < w["constant_orifice"]
    assert v["designed"]["passed"] and (tmp_path / "cases_force_stroke.png").stat().st_size > 10_000


def test_the_default_pin_is_optimised_once_per_report(tmp_path, monkeypatch):
    """The drop and cases sections share one `optimise_pin(sink_speed=3.05)` through the context."""
    from sim.report import drop as drop_report

    calls = []

    def fake_optimise_pin(**kwargs):
        calls.append(kwargs)
        return object()

    monkeypatch.setattr(drop_report, "optimise_pin", fake_optimise_pin)
    ctx = ReportContext(tmp_path)
    first = drop_report.default_pin(ctx)
    assert drop_report.default_pin(ctx) is first and calls == [{"sink_speed": drop_report.SINK_SPEED}]
    # another report computes its own
    assert drop_report.default_pin(ReportContext(tmp_path)) is not first and len(calls) == 2
