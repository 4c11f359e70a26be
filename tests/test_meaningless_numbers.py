"""Issue 29, class 3: no meaningless number reported as success.

Unit headers of pin and tyre-curve CSV files convert through the one unit handling (gearunits,
as the runway profile reader does); a tyre curve whose load falls or stays is refused; a drop test
with no completed compression stroke (a strut that did not compress, a run that ended before the
maximum stroke) warns and leaves its compression-stroke figures undefined (None / null), and a
landing case with an undefined figure does not pass.
"""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from sim.cli import main
from sim.errors import InputError, ParameterError, ProfileError
from sim.oleo.drop import drop_test
from sim.oleo.drop_result import COMPRESSION_FIGURES, UndefinedFigureWarning
from sim.runway import profile as profile_module

PIN_S, PIN_A = (0.0, 0.2, 0.207), (0.0, 0.0, 2e-4)          # m, m^2


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


# unit headers ---------------------------------------------------------------------------------

def test_pin_csv_in_mm_runs_the_same_gear_as_in_metres(tmp_path, capsys):
    path = tmp_path / "pin.csv"
    path.write_text("stroke [mm], pin area [mm^2]\n0, 0\n200, 0\n207, 200\n")
    got = _json(capsys, ["drop", "--pin", str(path), "--sink-speed", "3.66", "--t-end", "0.5", "--json"])
    np.testing.assert_allclose(got["parameters"]["pin_s"], PIN_S, rtol=1e-15)
    np.testing.assert_allclose(got["parameters"]["pin_a"], PIN_A, rtol=1e-15)
    ref = drop_test(sink_speed=3.66, t_end=0.5, pin_s=PIN_S, pin_a=PIN_A)
    assert got["metrics"]["max_stroke_m"] == pytest.approx(ref.max_stroke, rel=1e-9)


def test_tyre_curve_in_kilonewtons_is_converted(tmp_path, capsys):
    path = tmp_path / "tyre.csv"
    path.write_text("deflection [cm], load [kN]\n0, 0\n2, 15\n5, 50\n9, 110\n")
    got = _json(capsys, ["drop", "--tyre-curve", str(path), "--t-end", "0.8", "--json"])
    np.testing.assert_allclose(got["parameters"]["tyre_d"], [0.0, 0.02, 0.05, 0.09], rtol=1e-15)
    np.testing.assert_allclose(got["parameters"]["tyre_f"], [0.0, 1.5e4, 5.0e4, 1.1e5], rtol=1e-15)


@pytest.mark.parametrize("option, header, message", [
    ("--pin", "stroke [kg], pin area [m^2]", r"header field 'stroke \[kg\]': expected length \[m\], found mass \[kg\]"),
    ("--pin", "stroke [m], pin area [mm]", r"header field 'pin area \[mm\]': expected area \[m\^2\], found length \[m\]"),
    ("--tyre-curve", "deflection [m], load [kg]", r"header field 'load \[kg\]': expected force \[N\], found mass \[kg\]"),
    ("--tyre-curve", "deflection [m], load [blorp]", r"header field 'load \[blorp\]': unknown unit 'blorp'"),
])
def test_a_table_header_unit_of_the_wrong_dimension_is_refused(tmp_path, capsys, option, header, message):
    path, out = tmp_path / "t.csv", tmp_path / "out.csv"
    path.write_text(f"{header}\n0, 0\n0.1, 1e-4\n0.2, 2e-4\n")
    assert main(["drop", option, str(path), "--csv", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"landing-gear drop: error: {path}, line 1: ") and "\n" not in err, err
    assert re.search(message, err), err
    assert not out.exists()


def test_profile_header_of_the_wrong_dimension_names_field_and_dimensions(tmp_path):
    path = tmp_path / "p.csv"
    path.write_text("distance [m],elevation [kg]\n0,0\n10,5\n")
    with pytest.raises(ProfileError, match=r"p.csv, line 1: header field 'elevation \[kg\]': expected length \[m\], "
                                           r"found mass \[kg\]"):
        profile_module.read_profile_csv(path)


# the tyre curve must rise -----------------------------------------------------------------------

@pytest.mark.parametrize("loads, knot", [((0.0, 1e4, 5e3), 2), ((0.0, 0.0, 5e3), 1), ((0.0, 1e4, 1e4), 2)])
def test_a_tyre_curve_whose_load_falls_or_stays_is_refused(tmp_path, capsys, loads, knot):
    with pytest.raises(ParameterError, match=rf"tyre curve load must increase strictly .*tyre_f\[{knot}\] = "):
        drop_test(tyre_table=1.0, tyre_d=(0.0, 0.05, 0.1), tyre_f=loads)
    path, out = tmp_path / "tyre.csv", tmp_path / "out.csv"
    path.write_text("".join(f"{d},{f}\n" for d, f in zip((0.0, 0.05, 0.1), loads)))
    assert main(["drop", "--tyre-curve", str(path), "--csv", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith("landing-gear drop: error: ") and f"tyre_f[{knot}]" in err and "\n" not in err, err
    assert not out.exists()


# undefined drop-test figures ---------------------------------------------------------------------

def test_a_run_that_ends_before_the_maximum_stroke_has_no_efficiency(capsys):
    with pytest.warns(UndefinedFigureWarning, match="before the maximum stroke was reached"):
        r = drop_test(t_end=0.01)
    assert r.outputs["stroke"][-1] == np.max(r.outputs["stroke"])      # the stroke is still rising
    assert r.strut_efficiency is None and r.compression_strut_work is None and r.time_of_max_stroke_s is None
    with pytest.warns(UndefinedFigureWarning):
        got = _json(capsys, ["drop", "--t-end", "0.01", "--json"])
    assert all(got["metrics"][k] is None for k in COMPRESSION_FIGURES), got["metrics"]
    with pytest.warns(UndefinedFigureWarning):
        assert main(["drop", "--t-end", "0.01"]) == 0
    text = capsys.readouterr().out
    assert "strut_efficiency                   undefined" in text and "3.1" not in text.split("strut_efficiency")[1][:40]


@pytest.mark.parametrize("override, cause", [
    ({"m1": 100.0}, "the gas preload P0\\*Aa = 28275 N exceeds the load it carried"),
    ({"P0": 1e12}, "the gas preload P0\\*Aa = 1.131e\\+10 N exceeds the load it carried"),
    ({"Ao": 1e-9}, "the orifice damping or friction held it"),
])
def test_a_strut_that_does_not_compress_says_so_and_reports_no_stroke_or_efficiency(override, cause):
    with pytest.warns(UndefinedFigureWarning, match="the strut did not compress .*" + cause):
        r = drop_test(**override)
    assert np.max(r.outputs["stroke"]) <= 0.0                       # independent: the sampled strokes
    f = r.figures()
    assert all(f[k] is None for k in COMPRESSION_FIGURES), f
    assert r.strut_efficiency is None


def test_a_landing_case_with_an_undefined_figure_does_not_pass(capsys):
    with pytest.warns(UndefinedFigureWarning, match="did not compress"):
        status = main(["cases", "--set", "P0=1e12", "--json"])
    got = json.loads(capsys.readouterr().out)
    assert status == 3 and got["passed"] is False
    for case in got["cases"]:
        assert case["passed"] is False and case["max_stroke_m"] is None and case["strut_efficiency"] is None
        assert case["stroke_margin_m"] is None and "did not compress" in case["undefined"]


def test_read_table_csv_converts_with_declared_dimensions(tmp_path):
    from sim.core.tables import read_table_csv

    path = tmp_path / "t.csv"
    path.write_text("stroke (cm), area (cm^2)\n0, 1\n10, 2\n")
    x, y = read_table_csv(path, ("stroke m", "area m^2"), ("length", "area"))
    np.testing.assert_allclose(x, [0.0, 0.1], rtol=1e-15)
    np.testing.assert_allclose(y, [1e-4, 2e-4], rtol=1e-15)
    with pytest.raises(InputError, match=r"'area \(cm\^2\)': expected length \[m\], found area \[m\^2\]"):
        read_table_csv(path, ("stroke m", "area m^2"), ("length", "length"))
