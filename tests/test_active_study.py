"""Report section "active": its table equals what the API returns for the same cases."""

import csv

import numpy as np
import pytest

from sim import Bump, simulate
from sim.active.optimise import optimise_pid
from sim.active.study import ROWS
from sim.active.ziegler_nichols import ziegler_nichols
from sim.report import ReportContext
from sim.report import active as active_section

PS = 20.7e6  # supply pressure [Pa] (docs: theory/gear-models, actuators)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    ctx = ReportContext(tmp_path_factory.mktemp("report"), quick=True)
    text = active_section.section(ctx)
    return ctx, text


def _independent(r):
    """Every table row computed here from the time series (docs/theory/gear-models.md and docs/theory/metrics.md definitions)."""
    z1, acc, q = r.states["z1"], r.outputs["body_acceleration"], r.outputs["jack_flow"]
    T = r.t[-1] - r.t[0]
    return {"peak_body_displacement_m": np.abs(z1).max(),
            "rms_body_displacement_m": np.sqrt(np.trapezoid(z1 ** 2, r.t) / T),
            "peak_body_acceleration_m_s2": np.abs(acc).max(),
            "rms_body_acceleration_m_s2": np.sqrt(np.trapezoid(acc ** 2, r.t) / T),
            "peak_stroke_m": np.abs(r.states["z1"] - r.states["z2"]).max(),
            "peak_actuator_force_N": np.abs(r.outputs["actuator_force"]).max(),
            "supply_energy_J": np.trapezoid(PS * np.clip(q, 0, None), r.t),
            "peak_flow_m3_s": np.abs(q).max(),
            "peak_spool_travel_m": np.abs(r.states["xv"]).max()}


def test_table_matches_api(report):
    ctx, _ = report
    vals = ctx.values["active"]
    zn = ziegler_nichols(confirm=False)
    opt = optimise_pid()
    assert vals["gains"]["zn"] == {"Kp": zn.kp, "Ki": zn.ki, "Kd": zn.kd}
    assert vals["gains"]["optimised"] == {"Kp": opt.kp, "Ki": opt.ki, "Kd": opt.kd}
    assert vals["optimisation"]["objective"] == opt.objective and vals["optimisation"]["status"] == "Solve_Succeeded"
    rows = {r[0]: r[1:] for r in csv.reader(open(ctx.out / "table_active.csv"))}
    assert set(rows) - {"quantity"} == set(ROWS)
    md = (ctx.out / "table_active.md").read_text()
    for i, case in enumerate(("passive", "zn", "optimised")):
        r = simulate("active", runway=Bump(0.10), t_end=10.0, **vals["gains"][case])
        ref = _independent(r)
        for key, want in ref.items():
            assert float(rows[key][i]) == pytest.approx(want, rel=1e-9, abs=1e-15), (case, key)
            assert vals["table"][case][key] == float(rows[key][i]), (case, key, "ctx.values vs CSV")
            assert f"{vals['table'][case][key]:.4g}" in md, (case, key, "Markdown cell")
    # % change vs passive, recomputed
    for i, case in ((3, "zn"), (4, "optimised")):
        for key in ROWS:
            p = vals["table"]["passive"][key]
            cell = rows[key][i]
            if p == 0:
                assert cell == "" and vals["change_percent"][case][key] is None, key
            else:
                assert float(cell) == pytest.approx(100 * (vals["table"][case][key] - p) / p, rel=1e-12), key


def test_passive_column_is_the_passive_gear(report):
    ctx, _ = report
    passive = simulate("passive", runway=Bump(0.10), t_end=10.0)
    t = ctx.values["active"]["table"]["passive"]
    assert t["peak_body_acceleration_m_s2"] == pytest.approx(passive.metrics().peak_body_acceleration_m_s2, rel=1e-8)
    assert t["supply_energy_J"] == 0.0, "valve closed: no energy drawn"


def test_optimised_beats_passive_and_text_quotes_the_values(report):
    ctx, text = report
    v = ctx.values["active"]
    # RMS² · T = ∫ z1''² dt: the table's RMS ratio must follow from the NLP's objective values
    ratio = v["table"]["optimised"]["rms_body_acceleration_m_s2"] / v["table"]["passive"]["rms_body_acceleration_m_s2"]
    want = np.sqrt(v["optimisation"]["objective"] / v["optimisation"]["objective_passive"])
    assert ratio == pytest.approx(want, rel=2e-3), "RMS ratio of the re-simulations vs the NLP's ISE ratio"
    assert ratio < 1, "the optimised PID must lower the RMS body acceleration"
    for stem in ("active_body_acceleration", "active_body_displacement", "active_stroke", "active_actuator_force"):
        assert (ctx.out / f"{stem}.png").stat().st_size > 10_000, stem
        assert f"{stem}.png" in text
    assert f"{v['optimisation']['iterations']} iterations" in text and "How this was computed" in text
    assert f"{v['zn']['ultimate_gain']:.6g}" in text
