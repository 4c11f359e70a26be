"""The compile cache checks what it reads back: truncated libraries are rebuilt, an unusable folder
falls back to CasADi's interpreter with one warning."""

from __future__ import annotations

import warnings

import casadi as ca
import numpy as np
import pytest

from sim import compiled, simulate
from sim.compiled import CompiledFunction, CompileCacheWarning, library_intact

pytestmark = pytest.mark.skipif(compiled.compiler() is None, reason="needs a C compiler")


def _function():
    x = ca.SX.sym("x", 3)
    return ca.Function("cache_probe", [x], [ca.sin(x) * 2.0 + x ** 2])


def test_a_truncated_library_is_detected_and_rebuilt(tmp_path, monkeypatch):
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(tmp_path))
    f = CompiledFunction(_function())
    libs = list(tmp_path.glob("*.so"))
    assert len(libs) == 1 and library_intact(libs[0])
    good = libs[0].read_bytes()
    # as a killed copy or a full disk leaves it (a new file: the loaded library's pages stay intact)
    cut = tmp_path / "cut.so"
    cut.write_bytes(good[: len(good) // 3])
    cut.replace(libs[0])
    assert not library_intact(libs[0])
    g = CompiledFunction(_function())
    assert libs[0].read_bytes() == good and library_intact(libs[0])
    x = np.array([0.1, 0.2, 0.3])
    np.testing.assert_array_equal(f(x)[0], g(x)[0])


def test_a_library_without_its_record_is_rebuilt(tmp_path, monkeypatch):
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(tmp_path))
    CompiledFunction(_function())
    lib = next(tmp_path.glob("*.so"))
    lib.with_name(lib.name + ".sha256").unlink()
    CompiledFunction(_function())
    assert library_intact(lib)


def test_an_unusable_cache_folder_falls_back_to_the_interpreter(tmp_path, monkeypatch):
    blocker = tmp_path / "not_a_folder"
    blocker.write_text("a file where the cache folder should be")
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(blocker))
    monkeypatch.setattr(compiled, "_WARNED", set())
    with pytest.warns(CompileCacheWarning, match=r"not_a_folder is unusable.*interpreter") as record:
        r = simulate("passive", t_end=0.5, jit=True)
        simulate("passive", t_end=0.6, jit=True)
    assert len([w for w in record if issubclass(w.category, CompileCacheWarning)]) == 1
    assert r.info["compiled"] is False
    monkeypatch.delenv("LANDING_GEAR_CACHE")
    with warnings.catch_warnings():
        warnings.simplefilter("error", CompileCacheWarning)
        ref = simulate("passive", t_end=0.5, jit=False)
    np.testing.assert_allclose(r.states["z1"], ref.states["z1"], rtol=0, atol=1e-15)
    assert blocker.read_text().startswith("a file")
