"""sim/ never imports sympy or derive (docs/index.md), and refuses edited generated code."""

import re
import shutil
import subprocess
import sys

import pytest

from sim.errors import GeneratedCodeError
from sim.core.loader import verify_module


def test_simulation_does_not_import_sympy_or_derive():
    code = ("import sys; from sim import simulate; r = simulate(); r.metrics(); "
            "bad = sorted(m for m in sys.modules if m.split('.')[0] in ('sympy', 'derive')); "
            "print(','.join(bad))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "", f"sim imported {out}"


def test_loader_accepts_committed_modules():
    assert b"generated, do not edit" in verify_module("quarter_passive")


def test_hand_edited_module_is_refused_with_regenerate_hint(tmp_path):
    import generated

    src = __import__("pathlib").Path(generated.__file__).parent
    dst = tmp_path / "generated"
    shutil.copytree(src, dst)
    path = dst / "quarter_passive.py"
    path.write_text(path.read_text().replace("k1 = _p[2]", "k1 = 2 * _p[2]"))
    # a folder other than the bundled generated/ is rebuilt with `landing-gear derive ... --out DIR`
    with pytest.raises(GeneratedCodeError, match=r"quarter_passive.py does not match its manifest entry .*edited by "
                                                 r"hand or is stale; derive the model again with `landing-gear "
                                                 rf"derive FILE --out {re.escape(str(dst))}`"):
        verify_module("quarter_passive", dst)


def test_missing_module_is_refused(tmp_path):
    import generated

    src = __import__("pathlib").Path(generated.__file__).parent
    dst = tmp_path / "generated"
    shutil.copytree(src, dst)
    (dst / "quarter_passive.py").unlink()
    with pytest.raises(GeneratedCodeError, match="missing"):
        verify_module("quarter_passive", dst)


@pytest.mark.slow
def test_regenerate_check_passes_on_committed_files():
    """A fresh derivation reproduces every committed generated file byte for byte."""
    res = subprocess.run([sys.executable, "-m", "sim.cli", "regenerate", "--check"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr


@pytest.mark.slow
def test_regenerate_check_fails_on_stale_folder(tmp_path):
    import generated

    src = __import__("pathlib").Path(generated.__file__).parent
    shutil.copytree(src, tmp_path / "g")
    (tmp_path / "g" / "quarter_passive.py").write_text("# stale\n")
    res = subprocess.run([sys.executable, "-m", "derive", "--check", "--out", str(tmp_path / "g")],
                         capture_output=True, text=True)
    assert res.returncode == 1 and "quarter_passive.py" in res.stderr
