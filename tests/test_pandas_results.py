"""The results as pandas tables (issue 37, docs/guide/interop.md "pandas results"): every ``to_pandas()`` holds
the result's own arrays and figures exactly, with its units in ``attrs["units"]``; the CSV round trip; pandas
is an optional extra that ``import sim`` does not load."""

import csv
import dataclasses
import math
import subprocess
import sys

import numpy as np
import pytest

pd = pytest.importorskip("pandas")

from sim import Bump, Model, drop_test, landing_cases, monte_carlo, optimise_damping, simulate  # noqa: E402
from sim.active.figures import design_figures  # noqa: E402
from sim.active.result import OptimisationResult  # noqa: E402
from sim.errors import InputError  # noqa: E402
from sim.io.frames import EXTRA, suffix_unit, with_units  # noqa: E402


@pytest.fixture(scope="module")
def run():
    return simulate("passive", runway=Bump(height=0.06), t_end=2.0)


@pytest.fixture(scope="module")
def drop():
    return drop_test("nonlinear")


@pytest.fixture(scope="module")
def coulomb():
    return drop_test(forward_speed=45.0, slip_law=1)   # a gear with drag loads and phase-change events


@pytest.fixture(scope="module")
def cases():
    return landing_cases("nonlinear_drag")


@pytest.fixture(scope="module")
def mc():
    return monte_carlo("passive", samples=6, seed=3, t_end=2.0, uncertainty={"k1": "normal:0.1"}, progress=False)


def _same(cell, value):
    """A table cell holds the result's value exactly (None: a missing value)."""
    if value is None:
        return cell is None or (isinstance(cell, float) and math.isnan(cell))
    if isinstance(value, bool):
        return isinstance(cell, (bool, np.bool_)) and bool(cell) == value
    if isinstance(value, float) and math.isnan(value):
        return math.isnan(cell)
    return cell == value


def _read_csv(path):
    """(header, numbers) of a CSV file of numbers, parsed by Python's float (exact for repr-written floats)."""
    with open(path, newline="") as f:
        header, *rows = list(csv.reader(f))
    return header, np.array([[float(v) for v in row] for row in rows])


def _assert_long(df, values: dict):
    assert list(df.index) == list(values)
    for k, v in values.items():
        assert _same(df.loc[k, "value"], v), (k, df.loc[k, "value"], v)
        assert df.attrs["units"][k] == df.loc[k, "unit"]


# -- import cost and the missing extra ------------------------------------------------------------------------

def test_import_sim_and_a_run_do_not_import_pandas():
    code = ("import sys, sim; r = sim.simulate(); r.metrics(); sim.drop_test('nonlinear').figures(); "
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'pandas'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "[]", f"import sim loaded {out}"


def test_missing_pandas_is_an_input_error_naming_the_extra(run, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)   # `import pandas` now raises ImportError
    with pytest.raises(InputError, match=r"to_pandas\(\) needs pandas, an optional extra: pip install 'landing-gear\[pandas\]'"):
        run.to_pandas()
    assert EXTRA == "pip install 'landing-gear[pandas]'"


def test_unknown_kind_lists_the_kinds(drop):
    with pytest.raises(InputError, match="unknown table kind 'bogus'; kinds: 'series', 'figures', 'energy', 'events'"):
        drop.to_pandas("bogus")


# -- one simulation -------------------------------------------------------------------------------------------

def test_simulation_table_holds_every_series_exactly(run):
    df = run.to_pandas()
    assert df.index.name == "t" and np.array_equal(df.index.to_numpy(), run.t)
    assert list(df.columns) == [*run.inputs, *run.states, *run.outputs]
    for name in df.columns:
        assert np.array_equal(df[name].to_numpy(), run[name]), name
    assert df.attrs["units"] == {"t": "s", **{k: run.model.units[k] for k in df.columns}}
    assert df.attrs["units"]["body_acceleration"] == "m/s^2" and df.attrs["units"]["z1"] == "m"


def test_simulation_csv_round_trip(run, tmp_path):
    """The result's to_csv and DataFrame.to_csv hold the same numbers (and, at its 12 digits, the same bytes)."""
    df = run.to_pandas()
    own = run.to_csv(tmp_path / "own.csv")
    labelled = with_units(df)
    assert [labelled.index.name, *labelled.columns] == list(run.columns())   # "t [s]", "y [m]", ...
    labelled.to_csv(tmp_path / "pandas12.csv", float_format="%.12g", lineterminator="\r\n")
    assert (tmp_path / "pandas12.csv").read_bytes() == own.read_bytes()
    labelled.to_csv(tmp_path / "full.csv")                     # pandas' own float format: the shortest repr
    (h1, back), (h2, full) = _read_csv(own), _read_csv(tmp_path / "full.csv")
    assert h1 == h2
    np.testing.assert_allclose(back, full, rtol=1e-11, atol=0)   # to_csv writes 12 significant digits
    assert np.array_equal(full[:, 1:], df.to_numpy()) and np.array_equal(full[:, 0], run.t)


# -- drop tests and landing cases -----------------------------------------------------------------------------

def test_drop_series_are_the_csv_columns(drop, tmp_path):
    df = drop.to_pandas()
    header, own = _read_csv(drop.to_csv(tmp_path / "drop.csv"))
    assert header == ["t", *df.columns]
    assert np.array_equal(own[:, 0], df.index.to_numpy())
    assert np.array_equal(own[:, 1:], df.to_numpy())          # the drop CSV writes repr floats: exact
    df.to_csv(tmp_path / "pandas.csv")
    assert _read_csv(tmp_path / "pandas.csv")[0] == header
    assert np.array_equal(_read_csv(tmp_path / "pandas.csv")[1], own)
    units = df.attrs["units"]
    assert (units["t"], units["stroke"], units["strut_force"], units["z1_dot"]) == ("s", "m", "N", "m/s")
    assert units["energy_residual"] == units["strut_work"] == units["E_orifice"] == "J"
    assert np.array_equal(df["energy_residual"].to_numpy(), drop.energy.residual)


def test_drop_figures_and_energy_tables(drop):
    _assert_long(drop.to_pandas("figures"), drop.figures())
    figures = drop.to_pandas("figures")
    assert figures.index.name == "figure"
    assert figures.loc["peak_strut_force_n", "unit"] == "N" and figures.loc["load_factor", "unit"] == "1"
    assert figures.loc["bottomed_out", "unit"] == "" and figures.loc["peak_body_acceleration_m_s2", "unit"] == "m/s^2"
    energy = drop.to_pandas("energy")
    _assert_long(energy, drop.energy.final())
    assert energy.index.name == "term" and energy.loc["orifice_j", "unit"] == "J"
    assert energy.loc["relative_residual", "unit"] == "1"
    with pytest.raises(InputError, match="drag loads"):
        drop.to_pandas("events")


def test_drag_figures_and_events(coulomb):
    figures = coulomb.to_pandas("figures")
    drag = {k: v for k, v in coulomb.drag.figures().items() if k != "phase_events"}
    assert set(drag) <= set(figures.index)
    assert all(_same(figures.loc[k, "value"], v) for k, v in drag.items())
    assert figures.loc["spin_up_drag_n", "unit"] == "N" and figures.loc["forward_speed_m_s", "unit"] == "m/s"
    events = coulomb.to_pandas("events")
    assert len(events) == len(coulomb.drag.events) > 0
    for (_, row), e in zip(events.iterrows(), coulomb.drag.events):
        assert (row.time_s, row.kind, row.phase_before, row.phase_after) == (e.time, e.kind, e.before, e.after)
        assert (row.slip_velocity_m_s, row.lock_force_n, row.tyre_force_n) == (e.slip_velocity, e.lock_force, e.tyre_force)
    assert events.attrs["units"]["time_s"] == "s" and events.attrs["units"]["kind"] == ""


def test_landing_cases_tables(cases):
    table = cases.to_pandas()
    assert list(table.index) == [r.case.name for r in cases.results]
    for r in cases.results:
        for k, v in r.figures().items():
            if k not in ("case", "checks"):
                assert _same(table.loc[r.case.name, k], v), (r.case.name, k)
    assert table.attrs["units"]["peak_tyre_force_n"] == "N" and table.attrs["units"]["mass_kg"] == "kg"
    checks = cases.to_pandas("checks")
    for r in cases.results:
        for k, (v, lim, ok) in r.checks.items():
            assert (checks.loc[(r.case.name, k), "value"], checks.loc[(r.case.name, k), "limit"]) == (v, lim)
            assert checks.loc[(r.case.name, k), "passed"] == ok
    assert checks.loc[("limit_landing", "stroke_margin_m"), "unit"] == "m"


def test_spin_up_tables(cases):
    spin = cases.to_pandas("spin_up")
    assert list(spin.index) == [r.case.name for r in cases.spin_up]
    for r in cases.spin_up:
        for k, v in r.figures().items():
            if k not in ("case", "combinations", "phase_events"):
                assert _same(spin.loc[r.case.name, k], v), (r.case.name, k)
    comb = cases.to_pandas("combinations")
    rows = [(r.case.name, c) for r in cases.spin_up for c in r.combinations()]
    assert list(comb.index) == [(n, c["condition"]) for n, c in rows] + [("static", "CS 25.479(d)(1) static")]
    for n, c in rows:
        assert all(comb.loc[(n, c["condition"]), k] == v for k, v in c.items() if k != "condition")
    static = cases.static_drag_case()
    assert comb.loc[("static", static["condition"]), "drag_n"] == static["drag_n"]
    assert comb.attrs["units"]["drag_n"] == "N"
    with pytest.raises(InputError, match="no spin-up cases"):
        dataclasses.replace(cases, spin_up=()).to_pandas("spin_up")


# -- Monte Carlo ----------------------------------------------------------------------------------------------

def test_monte_carlo_samples_and_csv_round_trip(mc, tmp_path):
    df = mc.to_pandas()
    assert df.index.name == "sample" and list(df.index) == list(range(6))
    assert [df.index.name, *df.columns] == mc.columns
    assert np.array_equal(df.drop(columns="runway_seed").to_numpy(), mc.table[:, 2:])
    own = (tmp_path / "own.csv")
    mc.to_csv(own)
    df.to_csv(tmp_path / "pandas.csv", lineterminator="\n")
    assert (tmp_path / "pandas.csv").read_text() == own.read_text()   # exact seeds and repr floats alike
    assert df.attrs["units"]["k1"] == "N/m" and df.attrs["units"]["rms_body_acceleration_m_s2"] == "m/s^2"
    assert df.attrs["units"]["peak_tyre_force_N"] == "N"


def test_monte_carlo_summary(mc):
    df = mc.to_pandas("summary")
    stats = mc.statistics()
    assert list(df.index) == list(stats)
    for m, st in stats.items():
        assert [df.loc[m, k] for k in ("mean", "std", "min", "p05", "median", "p95", "max")] == \
            [st[k] for k in ("mean", "std", "min", "p05", "median", "p95", "max")]
        assert [df.loc[m, "ci95_low"], df.loc[m, "ci95_high"]] == st["ci95"]
        assert df.loc[m, "unit"] == df.attrs["units"][m] == suffix_unit(m)
    assert df.loc["rms_stroke_m", "frequency_domain"] == mc.theory["stroke"]
    assert math.isnan(df.loc["peak_stroke_m", "frequency_domain"])


# -- optimisation results -------------------------------------------------------------------------------------

def test_damping_result_tables():
    res = optimise_damping("passive", t_end=2.0, jit=False)
    gains = res.to_pandas()
    assert list(gains.index) == ["c1"] and gains.loc["c1", "value"] == res.values["c1"]
    assert gains.loc["c1", "start"] == res.start["c1"] and gains.loc["c1", "unit"] == "N*s/m"
    figures = res.to_pandas("figures")
    expected = {"objective": res.objective, **{f"objective_{k}": v for k, v in res.objective_reference.items()},
                **res.constraints, "status": res.status, "success": res.success, "iterations": res.iterations,
                "wall_time_s": res.wall_time_s}
    _assert_long(figures, expected)
    assert figures.loc["objective", "unit"] == "(m/s²)²·s" and figures.loc["peak_stroke_m", "unit"] == "m"
    with pytest.raises(InputError, match="no loop figures"):
        res.to_pandas("loop")


@pytest.fixture(scope="module")
def tuned():
    """A gain tuning's result with the real design figures of its gains (optimise_pid's own take ~10 s)."""
    m = Model("active")
    values = {"Kp": 0.0153, "Ki": 0.0502, "Kd": 0.0104}
    loop = design_figures(m, m.params(**values), Bump(height=0.10), t_end=3.0)
    conditions = {"nominal": {"objective": 0.27, "objective_start": 0.48, "objective_passive": 0.34, "peak_stroke": 0.06,
                              "peak_control_raw": 0.004, "min_damping_ratio": 0.26, "max_real_eigenvalue_1_s": -0.43}}
    return OptimisationResult(values, 0.27, {"start": 0.48, "passive": 0.34}, {"stroke_limit_m": {"stroke": 0.15}},
                              "Solve_Succeeded", True, 22, 8.5, "wk", start={"Kp": 0.0147, "Ki": 0.0282, "Kd": 0.0019},
                              conditions=conditions, loop=loop, units=m.units)


def test_tuning_result_tables(tuned):
    gains = tuned.to_pandas("gains")
    assert [gains.loc[k, "value"] for k in "Kp Ki Kd".split()] == list(tuned.values.values())
    assert gains.loc["Kd", "unit"] == Model("active").units["Kd"]
    design = tuned.to_pandas("design")
    _assert_long(design, {k: v for k, v in tuned.loop.items() if k != "loop"})
    assert design.loc["supply_energy_J", "unit"] == "J" and design.loc["peak_flow_m3_s", "unit"] == "m^3/s"
    figures = tuned.to_pandas("figures")
    assert figures.loc["stroke_limit_m[stroke]", "value"] == 0.15 and figures.loc["objective", "unit"] == "m/s²"
    loops = tuned.to_pandas("loop")
    (lp,) = tuned.loop["loop"]["loops"]
    assert list(loops.index) == ["quarter"]
    infinite = {"gain_margin", "gain_margin_db", "phase_margin_deg", "delay_margin_s"}   # None in the JSON: no crossing
    for k, v in lp.items():
        if k != "gear" and not isinstance(v, list):
            assert _same(loops.loc["quarter", k], math.inf if v is None and k in infinite else v), k
    assert loops.attrs["units"]["phase_margin_deg"] == "deg" and loops.attrs["units"]["gain_crossover_rad_s"] == "rad/s"
    poles = tuned.to_pandas("poles")
    assert poles.to_dict("records") == tuned.loop["loop"]["poles"]["poles"]
    conditions = tuned.to_pandas("conditions")
    assert conditions.loc["nominal"].to_dict() == tuned.conditions["nominal"]
    assert conditions.attrs["units"]["peak_stroke"] == "m" and conditions.attrs["units"]["objective"] == "m/s²"


def test_pin_optimum_tables(drop, coulomb):
    from sim.oleo.pin import PinOptimum

    base = drop.params
    strokes = np.array(base.pin_s)
    areas = base.Ao - np.array(base.pin_a) + np.linspace(0.0, 1e-5, strokes.size)
    pin = PinOptimum(base, strokes, areas, drop, coulomb, "Solve_Succeeded", 12, 3.0, 1.2e5)
    profile = pin.to_pandas()
    assert profile.index.name == "knot" and list(profile.index) == list(range(strokes.size))
    assert np.array_equal(profile["stroke_m"].to_numpy(), strokes) and np.array_equal(profile["orifice_area_m2"].to_numpy(), areas)
    assert np.array_equal(profile["relative_area"].to_numpy(), pin.relative_areas)
    assert profile.attrs["units"]["orifice_area_m2"] == "m^2" and profile.attrs["units"]["relative_area"] == "1"
    figures = pin.to_pandas("figures")
    for k, v in drop.figures().items():
        assert _same(figures.loc[k, "baseline"], v), k
    for k, v in coulomb.figures().items():
        if k != "phase_events":
            assert _same(figures.loc[k, "optimised"], v), k
    assert figures.loc["peak_strut_force_n", "unit"] == figures.attrs["units"]["peak_strut_force_n"] == "N"
    assert figures.loc["spin_up_drag_n", "unit"] == "N" and math.isnan(figures.loc["spin_up_drag_n", "baseline"])


# -- parameter tables -----------------------------------------------------------------------------------------

def test_parameter_tables():
    cls = Model("nonlinear").params_class
    info = cls.info_frame()
    rows = cls.info()
    assert list(info.index) == [r["name"] for r in rows]
    for r in rows:
        assert all(_same(info.loc[r["name"], k], v) for k, v in r.items() if k != "name"), r["name"]
    assert info.attrs["units"]["P0"] == "Pa" and info.attrs["units"]["pin_a"] == "m^2"
    pin = Model("nonlinear").params().to_pandas()
    assert pin.loc["pin_s", "value"] == pin.loc["pin_s", "default"] == Model("nonlinear").params().pin_s
    assert isinstance(pin.loc["pin_s", "value"], tuple) and pin.loc["m1", "value"] == 8800.0
    p = Model("passive").params(k1=4e5)
    table = p.to_pandas()
    assert list(table.columns[:3]) == ["value", "default", "unit"]
    assert table.loc["k1", "value"] == 4e5 and table.loc["k1", "default"] == Model("passive").params().k1
    assert table.loc["c1", "unit"] == "N*s/m"
    assert with_units(table).index.name == "name"


def test_suffix_units():
    assert [suffix_unit(n) for n in ("peak_strut_force_n", "rms_body_acceleration_m_s2", "peak_flow_m3_s", "time_s",
                                     "gain_crossover_rad_s", "max_real_eigenvalue_1_s", "peak_stroke_m[nose]",
                                     "load_factor", "supply_energy_J", "stroke_margin_percent")] == \
        ["N", "m/s^2", "m^3/s", "s", "rad/s", "1/s", "m", "1", "J", "%"]
    assert suffix_unit("status", "Solve_Succeeded") == "" and suffix_unit("bottomed_out", True) == ""
