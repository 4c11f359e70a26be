"""Hostile but realistic input: every class of the robustness review, at its root.

Each test asserts the error type, that the message names the offending input, and (for writes)
that nothing was changed or left behind.  File-system cases use links, FIFOs and files made in a
temporary folder, never the machine's real ``/dev`` entries.
"""

from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from sim import Bump, Model, drop_test, optimise_pid, simulate
from sim.io.atomic import write_text
from sim.errors import GeneratedCodeError, InputError, OutputError, ParameterError, ProfileError
from sim.runway import MeasuredProfile
from sim.runway import profile as profile_module
from sim.simulation.validity import ModelLimitWarning

REPO = Path(__file__).resolve().parent.parent


def _cli(*args, cwd=None, env=None, stdin=None):
    return subprocess.run([sys.executable, "-m", "sim.cli", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=300, env=env, stdin=stdin)


def _listing(folder: Path) -> dict:
    return {p.name: (p.is_symlink(), p.lstat().st_mode) for p in folder.iterdir()}


# -- writes never destroy what is not ours -------------------------------------------------------
def test_existing_symlink_is_refused_and_left(tmp_path):
    target = tmp_path / "target.txt"
    target.write_text("mine")
    link = tmp_path / "link.csv"
    link.symlink_to(target)
    before = _listing(tmp_path)
    with pytest.raises(OutputError, match="link.csv.*symbolic link"):
        write_text(link, "data")
    assert link.is_symlink() and target.read_text() == "mine" and _listing(tmp_path) == before


def test_fifo_directory_and_path_under_a_file_are_refused(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    (tmp_path / "folder").mkdir()
    (tmp_path / "plain").write_text("x")
    before = _listing(tmp_path)
    with pytest.raises(OutputError, match="pipe.*a FIFO"):
        write_text(fifo, "data")
    with pytest.raises(OutputError, match="folder.*a directory"):
        write_text(tmp_path / "folder", "data")
    with pytest.raises(OutputError, match="plain is not a directory"):
        write_text(tmp_path / "plain" / "out.csv", "data")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and _listing(tmp_path) == before


def test_cli_csv_onto_a_symlink_is_an_error_naming_it(tmp_path):
    target = tmp_path / "keep.txt"
    target.write_text("keep")
    (tmp_path / "out.csv").symlink_to(target)
    r = _cli("simulate", "--t-end", "0.5", "--csv", "out.csv", cwd=tmp_path)
    assert r.returncode == 1 and "out.csv" in r.stderr and "symbolic link" in r.stderr
    assert target.read_text() == "keep" and (tmp_path / "out.csv").is_symlink()


def test_regular_files_get_the_usual_permissions(tmp_path):
    old = os.umask(0o022)
    try:
        path = write_text(tmp_path / "new.csv", "a,b\n")
    finally:
        os.umask(old)
    assert stat.S_IMODE(path.stat().st_mode) == 0o644
    path.chmod(0o640)
    write_text(path, "c,d\n")
    assert stat.S_IMODE(path.stat().st_mode) == 0o640 and path.read_text() == "c,d\n"


def test_csv_dash_streams_and_a_closed_pipe_ends_quietly(tmp_path):
    r = _cli("simulate", "--t-end", "0.5", "--csv", "-", cwd=tmp_path)
    assert r.returncode == 0 and r.stdout.startswith("t [s],") and len(r.stdout.splitlines()) > 500
    assert not any(tmp_path.iterdir())
    p = subprocess.Popen(f"{sys.executable} -m sim.cli simulate --t-end 2 --csv - | head -1", shell=True,
                         cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    out, err = p.communicate(timeout=300)
    assert out.startswith("t [s],") and len(out.splitlines()) == 1
    assert "Traceback" not in err and "BrokenPipe" not in err


# -- bounded work -------------------------------------------------------------------------------
@pytest.mark.parametrize("override, shown", [({"m2": 1e-9}, "m2"), ({"k1": 1e15}, "k1")])
def test_too_stiff_for_rk4_is_refused_within_a_second(override, shown):
    Model("passive").params(**override)  # valid parameters: only the fixed-step run is refused
    t0 = time.perf_counter()
    with pytest.raises(InputError, match=r"needs [0-9.e+]+ steps per simulated second.*method='cvodes'"):
        simulate("passive", **override)
    assert time.perf_counter() - t0 < 1.0


def test_arrays_beyond_memory_fail_before_allocating():
    t0 = time.perf_counter()
    with pytest.raises(InputError, match=r"1e\+07 s run.*GiB"):
        simulate("passive", t_end=1e7)
    from sim import monte_carlo

    with pytest.raises(InputError, match=r"10000000000 samples.*GiB"):
        monte_carlo("passive", samples=10 ** 10, progress=False)
    from sim import drop_test, landing_cases

    with pytest.raises(InputError, match=r"1000 s drop test at dt = 1e-07 s.*GiB"):
        drop_test(t_end=1000.0, dt=1e-7)
    with pytest.raises(InputError, match=r"drop test at dt = 1e-08 s.*GiB"):
        landing_cases(dt=1e-8, t_end=100.0)
    assert time.perf_counter() - t0 < 5.0


def test_oversized_profiles_are_refused_naming_the_limit(tmp_path, monkeypatch):
    big = tmp_path / "big.csv"
    big.write_text("0,0\n" * 1000)
    monkeypatch.setattr(profile_module, "MAX_PROFILE_BYTES", 2000)
    with pytest.raises(ProfileError, match="larger than the limit of 2e\\+03 bytes"):
        profile_module.read_profile_csv(big)
    monkeypatch.setattr(profile_module, "MAX_PROFILE_BYTES", 10 ** 9)
    monkeypatch.setattr(profile_module, "MAX_PROFILE_ROWS", 500)
    with pytest.raises(ProfileError, match="1000 lines, more than the limit of 5e\\+02 rows"):
        profile_module.read_profile_csv(big)


def test_an_endless_stream_ends_with_the_size_error(tmp_path, monkeypatch):
    """A FIFO fed with zeros forever (a /dev/zero-like input made here) stops at the byte limit."""
    fifo = tmp_path / "zeros"
    os.mkfifo(fifo)
    feeder = subprocess.Popen([sys.executable, "-c", f"import sys\nf = open({str(fifo)!r}, 'wb')\n"
                               "try:\n    while True: f.write(b'0' * 65536)\nexcept BrokenPipeError: pass"])
    monkeypatch.setattr(profile_module, "MAX_PROFILE_BYTES", 10 ** 6)
    try:
        with pytest.raises(ProfileError, match="larger than the limit"):
            profile_module.read_profile_csv(fifo)
    finally:
        feeder.kill()
        feeder.wait()


def test_a_million_row_profile_loads_in_seconds(tmp_path):
    x = 0.1 * np.arange(10 ** 6)
    path = tmp_path / "long.csv"
    path.write_text("\n".join(f"{a:.1f},{0.01 * np.sin(a):.6f}" for a in x[:: 1]) + "\n")
    t0 = time.perf_counter()
    d, e = profile_module.read_profile_csv(path)
    assert d.size == 10 ** 6 and time.perf_counter() - t0 < 10.0


# -- option semantics ---------------------------------------------------------------------------
@pytest.mark.parametrize("limit", [-1.0, 0.0])
def test_nonsense_optimiser_bound_is_an_input_error(limit):
    with pytest.raises(InputError, match=f"stroke_limit must be > 0 m.*got {limit!r}"):
        optimise_pid("active", stroke_limit=limit)
    r = _cli("optimise", "--stroke-limit", str(limit))
    assert r.returncode == 1 and "stroke_limit must be > 0 m" in r.stderr


@pytest.mark.parametrize("args, both", [
    (["simulate", "--set", "k1=2e5", "--set", "k1=3e5"], ["k1", "2e5", "3e5"]),
    (["drop", "--set", "lam=0.5", "--lift-ratio", "1"], ["lift_ratio", "lam"]),
    (["simulate", "--model", "nonlinear", "--set", "lam=0.5", "--lift-ratio", "1"], ["--lift-ratio", "lam"]),
    (["simulate", "--runway-class", "C", "--bump-height", "0.1"], ["--bump-height", "--runway-class"]),
])
def test_two_settings_of_one_thing_are_an_error_naming_both(args, both):
    r = _cli(*args)
    assert r.returncode == 1, r.stdout
    assert all(b in r.stderr for b in both), r.stderr


def test_profile_with_bump_option_names_both(tmp_path):
    (tmp_path / "p.csv").write_text("0,0\n1000,0.01\n")
    r = _cli("simulate", "--profile", "p.csv", "--bump-start", "1", cwd=tmp_path)
    assert r.returncode == 1 and "--bump-start" in r.stderr and "--profile" in r.stderr


@pytest.mark.parametrize("unit, scale", [("mm", 1e-3), ("cm", 1e-2), ("m", 1.0), ("ft", 0.3048), ("km", 1e3),
                                         ("in", 0.0254)])  # any length unit pint knows
def test_profile_header_units_are_converted_to_metres(tmp_path, unit, scale):
    path = tmp_path / "p.csv"
    path.write_text(f"distance [m],elevation [{unit}]\n0,0\n10,5\n20,0\n")
    d, e = profile_module.read_profile_csv(path)
    np.testing.assert_allclose(e, [0.0, 5 * scale, 0.0], rtol=1e-15)


def test_profile_with_an_unknown_unit_is_refused(tmp_path):
    path = tmp_path / "p.csv"
    path.write_text("distance [m],elevation [blorp]\n0,0\n10,5\n")
    with pytest.raises(ProfileError, match=r"p.csv, line 1: header field 'elevation \[blorp\]': unknown unit 'blorp'"):
        MeasuredProfile.from_csv(path)


def test_empty_profile_says_it_is_empty(tmp_path):
    path = tmp_path / "empty.csv"
    path.write_text("")
    with pytest.raises(ProfileError, match="empty.csv: the file is empty") as exc:
        profile_module.read_profile_csv(path)
    assert "line 0" not in str(exc.value)


def test_small_motion_model_warns_past_its_limits():
    with pytest.warns(ModelLimitWarning) as record:
        simulate("passive", runway=Bump(height=10.0))
    text = " ".join(str(w.message) for w in record)
    assert "tyre would leave the ground" in text and "beyond the static tyre load -88878.6 N" in text
    assert "beyond the strut travel 0.4 m" in text
    with warnings.catch_warnings():
        warnings.simplefilter("error", ModelLimitWarning)
        simulate("passive")  # the study case stays inside the limits


@pytest.mark.parametrize("call, match", [
    (lambda: simulate("passive", runway=Bump(height=1e300)), r"\|height\| <= 1e\+12 m, got 1e\+300"),
    (lambda: simulate("pitch", m1=1e300), r"\|m1\| <= 1e\+15 kg, got 1e\+300"),
    (lambda: drop_test("nonlinear", P0=float("inf")), r"P0 must be finite"),
])
def test_absurd_magnitudes_are_input_errors(call, match):
    with pytest.raises((InputError, ParameterError), match=match):
        call()


def test_aircraft_names_are_checked_at_derive_time(tmp_path):
    text = (REPO / "derive" / "models" / "aircraft" / "pitch.toml").read_text().replace(
        'name = "aircraft_pitch"', 'name = "my plane"')
    (tmp_path / "bad.toml").write_text(text)
    r = subprocess.run([sys.executable, "-m", "derive.user", "bad.toml", "--out", "m"], cwd=tmp_path,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 1 and "'my plane'" in r.stderr
    assert not (tmp_path / "m").exists()


# -- recovery commands work when things are broken -----------------------------------------------
@pytest.fixture
def broken_copy(tmp_path):
    """A copy of the package whose generated/ lost its manifest."""
    for part in ("sim", "derive", "generated"):
        shutil.copytree(REPO / part, tmp_path / part, ignore=shutil.ignore_patterns("__pycache__"))
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}
    return tmp_path, env


@pytest.mark.slow
@pytest.mark.parametrize("damage", ["manifest gone", "module edited", "module missing"])
def test_help_and_regenerate_work_on_a_broken_generated_folder(broken_copy, damage):
    root, env = broken_copy
    gen = root / "generated"
    if damage == "manifest gone":
        (gen / "manifest.json").unlink()
    elif damage == "module edited":
        (gen / "quarter_passive.py").write_text((gen / "quarter_passive.py").read_text() + "\nX = 1\n")
    else:
        (gen / "aircraft_full.py").unlink()
    model = "full" if damage == "module missing" else "passive"  # other models stay usable
    r = _cli("simulate", "--model", model, "--t-end", "0.5", cwd=root, env=env)
    assert r.returncode == 1 and "regenerate" in r.stderr, r.stderr
    for args in (["--help"], ["regenerate", "--help"], ["simulate", "--help"]):
        h = _cli(*args, cwd=root, env=env)
        assert h.returncode == 0 and "usage:" in h.stdout, (args, h.stderr)
    if damage == "manifest gone":  # the repair itself (one case: a regeneration takes ~20 s)
        r = _cli("regenerate", "--out", str(gen), cwd=root, env=env)
        assert r.returncode == 0, r.stderr
        assert _cli("simulate", "--t-end", "0.5", "--json", cwd=root, env=env).returncode == 0


def test_dir_model_errors_name_the_folder_and_the_derive_command(tmp_path):
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "manifest.json").write_text("{not json")
    with pytest.raises(GeneratedCodeError, match=rf"{folder}/manifest.json.*landing-gear derive FILE --out {folder}"):
        Model("x", directory=folder)


def test_a_corrupt_user_manifest_is_an_error_not_replaced(tmp_path):
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "manifest.json").write_text("{broken")
    r = subprocess.run([sys.executable, "-m", "derive.user", str(REPO / "derive/models/aircraft/pitch.toml"),
                        "--out", "out"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert r.returncode == 1 and "manifest.json is not a readable manifest" in r.stderr
    assert (tmp_path / "out" / "manifest.json").read_text() == "{broken"


# -- aircraft runs say what they computed ---------------------------------------------------------
@pytest.mark.parametrize("model, gears", [("pitch", ["nose", "main"]), ("full", ["nose", "left", "right"])])
def test_aircraft_simulate_reports_the_aircraft_figures(model, gears):
    r = _cli("simulate", "--model", model, "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    a = d["aircraft"]
    assert {"peak_cg_heave_m", "rms_cg_heave_m", "peak_pitch_rad", "rms_pitch_acceleration_rad_s2"} <= set(a)
    assert ("peak_roll_rad" in a) == (model == "full")
    for station in ("cockpit", "cg", "aft_cabin"):
        assert a[f"station_{station}_weighted_rms_acceleration_m_s2"] < a[f"station_{station}_rms_acceleration_m_s2"]
    for g in gears:
        assert a[f"gear_{g}_peak_total_load_n"] > a[f"gear_{g}_peak_dynamic_load_n"] > 0
        assert a[f"gear_{g}_peak_stroke_m"] > 0
    assert a["station_cg_peak_acceleration_m_s2"] == pytest.approx(d["metrics"]["peak_body_acceleration_m_s2"],
                                                                     rel=1e-12)
    text = _cli("simulate", "--model", model).stdout
    assert "station_cockpit_weighted_rms_acceleration_m_s2" in text and f"gear_{gears[-1]}_peak_total_load_n" in text


# -- small ones ---------------------------------------------------------------------------------
def test_drop_output_says_none_for_a_time_that_never_came():
    r = _cli("drop")
    line = next(ln for ln in r.stdout.splitlines() if "bottoming_time_s" in ln)
    assert line.split()[-1] == "none" and "settle" not in line
