"""Report section "active": its table equals what the API returns for the same cases."""

import csv
import os

import numpy as np
import pytest

from sim import Bump, simulate
from sim.active.optimise import optimise_pid
from sim.active.study import ROWS
from sim.active.ziegler_nichols import ziegler_nichols
from sim.report import ReportContext
from sim.report import active as active_section

#: the quick active section with three optimisations (about 3 min from an empty compile cache): pytest -m slow
pytestmark = pytest.mark.slow

PS = 20.7e6  # supply pressure [Pa] (docs: theory/gear-models, actuators)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """The quick active section, its optimisations in two worker processes (sim.numerics.jobs)."""
    ctx = ReportContext(tmp_path_factory.mktemp("report"), quick=True)
    before = os.environ.get("LANDING_GEAR_WORKERS")
    os.environ["LANDING_GEAR_WORKERS"] = "2"
    try:
        text = active_section.section(ctx)
    finally:
        os.environ["LANDING_GEAR_WORKERS"] = before if before is not None else "1"
    return ctx, text


def _independent(r):
    """The bump rows computed here from the time series (docs/theory/gear-models.md and docs/theory/metrics.md definitions)."""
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
    o = vals["optimisation"]["optimised"]
    assert o["objective"] == opt.objective and o["status"] == "Solve_Succeeded"
    rows = {r[0]: r[1:] for r in csv.reader(open(ctx.out / "table_active.csv"))}
    assert set(rows) - {"quantity"} == set(ROWS)
    cases = list(vals["table"])
    assert cases == ["passive", "zn", "seed", "optimised", "h2"], "quick mode: every case but the robust one"
    md = (ctx.out / "table_active.md").read_text()
    for i, case in enumerate(cases):
        r = simulate("active", runway=Bump(0.10), t_end=10.0, **vals["gains"][case])
        ref = _independent(r)
        for key, want in ref.items():
            assert float(rows[key][i]) == pytest.approx(want, rel=1e-9, abs=1e-15), (case, key)
            assert vals["table"][case][key] == float(rows[key][i]), (case, key, "ctx.values vs CSV")
            assert f"{vals['table'][case][key]:.4g}" in md, (case, key, "Markdown cell")
    # % change vs passive, recomputed
    for i, case in enumerate(cases[1:]):
        for key in ROWS:
            p, v = vals["table"]["passive"][key], vals["table"][case][key]
            cell = rows[key][len(cases) + i]
            if not p or v is None:
                assert cell == "" and vals["change_percent"][case][key] is None, key
            else:
                assert float(cell) == pytest.approx(100 * (v - p) / p, rel=1e-12), key


def test_passive_column_is_the_passive_gear(report):
    ctx, _ = report
    passive = simulate("passive", runway=Bump(0.10), t_end=10.0)
    t = ctx.values["active"]["table"]["passive"]
    assert t["peak_body_acceleration_m_s2"] == pytest.approx(passive.metrics().peak_body_acceleration_m_s2, rel=1e-8)
    assert t["supply_energy_J"] == 0.0, "valve closed: no energy drawn"


def test_optimised_beats_passive_and_text_quotes_the_values(report):
    ctx, text = report
    v = ctx.values["active"]
    # the table's Wk RMS (FFT weighting of the re-simulation) is the NLP's objective (Wk filter states)
    o = v["optimisation"]["optimised"]
    t = v["table"]
    assert t["optimised"]["rms_weighted_body_acceleration_m_s2"] == pytest.approx(o["objective"], rel=1e-3)
    assert t["passive"]["rms_weighted_body_acceleration_m_s2"] == pytest.approx(o["objective_reference"]["passive"],
                                                                                rel=1e-3)
    assert t["optimised"]["rms_weighted_body_acceleration_m_s2"] < t["passive"]["rms_weighted_body_acceleration_m_s2"]
    assert t["optimised"]["settling_time_s"] is not None and t["seed"]["settling_time_s"] is None, \
        "the default design settles within the run, the seed objective's optimum does not"
    assert t["optimised"]["min_damping_ratio"] >= 0.25 - 1e-6 > t["seed"]["min_damping_ratio"]
    # the stationary value of the H2 case is its NLP objective
    assert t["h2"]["stationary_wk_rms_m_s2"] == pytest.approx(v["optimisation"]["h2"]["objective"], rel=1e-8)
    for stem in ("active_body_acceleration", "active_body_displacement", "active_stroke", "active_actuator_force"):
        assert (ctx.out / f"{stem}.png").stat().st_size > 10_000, stem
        assert f"{stem}.png" in text
    assert f"{o['iterations']} iterations" in text and "How this was computed" in text
    assert f"{v['zn']['ultimate_gain']:.6g}" in text
