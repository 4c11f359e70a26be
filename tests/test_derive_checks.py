"""`landing-gear derive` / `regenerate` refuse, with one typed line and nothing written, what would end in
a traceback or in a module the runtime refuses (issue 29, items 1 and 2 on the derive side).

The derive child's entry point :func:`derive.user.main` is run in-process (it is what
``landing-gear derive`` runs in its child interpreter); the interrupt is checked through both
processes.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest

from derive import user
from derive.__main__ import main as regenerate_main

#: a small valid description: the linear quarter gear of the bundled models, under another name
BASE = '''
from derive.description import ModelDescription
from derive.models.quarter import BODY, WHEEL, quarter_outputs, strut_and_tyre
from derive.symbols import param
{head}

def description():
{body}
    return ModelDescription(name={name!r}, title="user quarter gear", bodies=(BODY, WHEEL),
                            elements=strut_and_tyre(), outputs=quarter_outputs(){extra})
'''


def _write(tmp_path, name="my_quarter", head="", body="    pass", extra="", file="my_gear.py"):
    path = tmp_path / file
    path.write_text(BASE.format(name=name, head=head, body=body, extra=extra))
    return path


def _derive(capsys, path, out):
    rc = user.main([str(path), "--out", str(out)])
    err = capsys.readouterr().err
    return rc, err


def _refused(rc, err, out, *needles):
    assert rc == 1, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("landing-gear derive: error: "), err
    assert "Traceback" not in err
    for n in needles:
        assert n in err, (n, err)
    assert not out.exists() or not any(out.iterdir()), "something was written"


# -- model names -------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["__init__", "quärter", "_quarter", "quarter__gear", "quarter_", "class", "9q"])
def test_a_model_name_casadi_or_python_cannot_carry_is_refused(tmp_path, capsys, name):
    out = tmp_path / "models"
    rc, err = _derive(capsys, _write(tmp_path, name=name), out)
    _refused(rc, err, out, "my_gear.py", f"model name {name!r} is not valid", "starts with an ASCII letter")


# -- output folder -----------------------------------------------------------------------------
@pytest.mark.parametrize("sub", ["", "inner"])
def test_out_onto_a_file_or_under_a_file_is_refused_before_any_work(tmp_path, capsys, sub):
    target = tmp_path / "afile"
    target.write_text("keep me\n")
    out = target / sub if sub else target
    rc, err = _derive(capsys, _write(tmp_path, body="    raise RuntimeError('must not run')"), out)
    assert rc == 1 and "must not run" not in err
    assert f"--out {out}" in err and "expected a folder" in err and "Traceback" not in err
    assert target.read_text() == "keep me\n" and sorted(p.name for p in tmp_path.iterdir()) == ["afile", "my_gear.py"]


def test_regenerate_out_under_a_file_is_refused_before_deriving(tmp_path, capsys):
    target = tmp_path / "afile"
    target.write_text("keep me\n")
    for args in ([], ["--check"]):
        assert regenerate_main([*args, "--out", str(target / "gen")]) == 1
        err = capsys.readouterr().err
        assert err.startswith("landing-gear regenerate: error: --out ") and "lies under" in err, err
        assert len(err.strip().splitlines()) == 1
    assert target.read_text() == "keep me\n"


# -- the description file ----------------------------------------------------------------------
@pytest.mark.parametrize("suffix", [".py", ".toml"])
def test_a_binary_file_or_a_folder_as_description_is_refused(tmp_path, capsys, suffix):
    out = tmp_path / "models"
    binary = tmp_path / f"blob{suffix}"
    binary.write_bytes(b"\x7fELF\x02\x01\x01\x00\xd0\xff\xfe" * 20)
    rc, err = _derive(capsys, binary, out)
    _refused(rc, err, out, f"blob{suffix}", "not a text description")
    folder = tmp_path / f"dir{suffix}"
    folder.mkdir()
    rc, err = _derive(capsys, folder, out)
    _refused(rc, err, out, f"dir{suffix} is a folder")


def test_an_exception_in_description_shows_the_users_frames_only(tmp_path, capsys):
    head = "\n\ndef helper(x):\n    return x / 0\n"
    path = _write(tmp_path, head=head, body="    k = helper(1.0)")
    out = tmp_path / "models"
    rc, err = _derive(capsys, path, out)
    # the file: line 7 "def helper", line 8 "return x / 0", line 11 "def description():", line 12 the call
    _refused(rc, err, out, f"{path}, line 8, in helper: ZeroDivisionError: float division by zero",
             "called from line 12, in description")
    assert "derive/user.py" not in err and "runpy" not in err


def test_a_description_that_exits_is_an_error_not_a_silent_success(tmp_path, capsys):
    out = tmp_path / "models"
    for body, code in (("    import sys\n    sys.exit(0)", "0"), ("    raise SystemExit(3)", "3")):
        rc, err = _derive(capsys, _write(tmp_path, body=body), out)
        _refused(rc, err, out, "my_gear.py", f"the description exited (sys.exit({code}))",
                 "before returning a model")
    path = tmp_path / "top.py"
    path.write_text("import sys\nsys.exit(0)\n")
    rc, err = _derive(capsys, path, out)
    _refused(rc, err, out, "top.py", "the description exited (sys.exit(0)) while running the description")


def test_an_interrupt_in_the_derive_child_is_a_clean_130(tmp_path):
    # Ctrl-C while the child runs the description: KeyboardInterrupt in the user's code
    _write(tmp_path, body="    raise KeyboardInterrupt")
    r = subprocess.run([sys.executable, "-m", "sim.cli", "derive", "my_gear.py", "--out", "models"],
                       cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert r.returncode == 130, r.stderr
    assert r.stderr.strip() == "landing-gear derive: interrupted", r.stderr
    assert not (tmp_path / "models").exists()


# -- defaults the runtime refuses ----------------------------------------------------------------
K3 = 'k3 = param("k3", "N/m^3", "cubic tyre stiffness", {value}, "assumed: progressive tyre"{rule})'


@pytest.mark.parametrize("value, rule, needle", [
    ("-5e10", "", "parameter 'k3': default -50000000000.0 N/m^3 breaks its rule '> 0'"),
    ("float('nan')", ', rule="finite"', "parameter 'k3': default nan is not a finite number"),
    ("float('inf')", "", "parameter 'k3': default inf is not a finite number"),
    ("1e300", ', rule="finite"', "parameter 'k3': default 1e+300 N/m^3 is beyond the physical magnitude bound "
                                 "|k3| <= 1e+15 (SI)"),
])
def test_a_default_the_runtime_refuses_is_refused_at_derive_time(tmp_path, capsys, value, rule, needle):
    head = K3.format(value=value, rule=rule) + textwrap.dedent('''
        from derive.elements import Spring
        from derive.kinematics import Point
        ''')
    extra = ",\n        parameter_overrides={}"
    body = '    extra = Spring("extra_spring", Point("z1"), Point("z2"), k=k3)'
    path = _write(tmp_path, head=head, body=body, extra=extra)
    # the extra spring joins the elements
    path.write_text(path.read_text().replace("elements=strut_and_tyre()", "elements=(*strut_and_tyre(), extra)"))
    out = tmp_path / "models"
    rc, err = _derive(capsys, path, out)
    # (k3 in N/m^3 for a linear spring would also fail the dimension check: the default is checked first)
    _refused(rc, err, out, "my_gear.py", needle)


def test_a_mass_beyond_the_bound_is_refused_by_an_override(tmp_path, capsys):
    path = _write(tmp_path, extra=',\n        parameter_overrides={"m1": {"default": 1e300}}')
    out = tmp_path / "models"
    rc, err = _derive(capsys, path, out)
    _refused(rc, err, out, "parameter 'm1': default 1e+300 kg is beyond the physical magnitude bound")


def test_derive_and_sim_share_one_magnitude_bound():
    import gearunits
    import sim.core.params

    assert sim.core.params.MAX_MAGNITUDE is gearunits.MAX_MAGNITUDE == 1e15
