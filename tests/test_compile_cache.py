"""The compile cache checks what it reads back: truncated libraries are rebuilt, an unusable folder
falls back to CasADi's interpreter with one warning."""

from __future__ import annotations

import re
from pathlib import Path
import warnings

import casadi as ca
import numpy as np
import pytest

from sim import simulate
from sim.numerics import compiled
from sim.numerics.compiled import CompiledFunction, CompileCacheWarning, library_intact
from sim.numerics.integrate import build_simulator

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
    build_simulator.cache_clear()  # no compiled simulator of an earlier test in this process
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


_BUILDER = """
import sys
from sim.numerics import compiled
from test_compile_cache import _function
print("ready", flush=True)
compiled.CompiledFunction(_function())
print(len(compiled.COMPILATIONS), flush=True)
"""


def test_a_library_another_process_is_building_is_waited_for_not_compiled_twice(tmp_path, monkeypatch):
    import os
    import subprocess
    import sys
    import time
    from pathlib import Path

    first, second = tmp_path / "first", tmp_path / "second"
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(first))
    built = Path(CompiledFunction(_function())._lib._name)
    lib = second / built.name
    with compiled.build_lock(lib):  # this process is "building" it
        env = {**os.environ, "LANDING_GEAR_CACHE": str(second),
               "PYTHONPATH": os.pathsep.join([str(Path(__file__).parent), os.environ.get("PYTHONPATH", "")])}
        proc = subprocess.Popen([sys.executable, "-c", _BUILDER], env=env, stdout=subprocess.PIPE, text=True)
        assert proc.stdout.readline().strip() == "ready"
        time.sleep(1.5)  # a tiny library compiles in ~0.3 s: unlocked, it would be there by now
        assert proc.poll() is None and not lib.exists(), "the second process must wait for the build"
        tmp = second / "ours.so"
        tmp.write_bytes(built.read_bytes())
        compiled.record_library(tmp, lib)
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 0 and out.strip() == "0", "it loads the library built meanwhile, compiling nothing"


def test_a_link_in_place_of_the_lock_file_is_not_followed(tmp_path, monkeypatch):
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(tmp_path / "cache"))
    f = CompiledFunction(_function())
    lib = tmp_path / "cache" / ("x" + f._lib._name.rsplit("/", 1)[1])  # a library not built yet
    theirs = tmp_path / "not_ours.txt"
    theirs.write_text("someone else's file")
    lib.with_name(lib.name + ".lock").symlink_to(theirs)
    with compiled.build_lock(lib):  # unlocked (the link is refused), and the target untouched
        pass
    assert theirs.read_text() == "someone else's file" and lib.with_name(lib.name + ".lock").is_symlink()


def test_nlp_library_marks_exactly_the_functions_ipopt_calls_and_solves_as_the_interpreter(tmp_path, monkeypatch):
    from sim.numerics.nlpsol_cache import compiled_nlpsol, mark_cold

    monkeypatch.setenv("LANDING_GEAR_CACHE", str(tmp_path))
    x, p = ca.MX.sym("x", 2), ca.MX.sym("p")
    nlp = {"x": x, "p": p, "f": (1 - x[0]) ** 2 + p * (x[1] - x[0] ** 2) ** 2, "g": x[0] ** 2 + x[1] ** 2}
    opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-12}
    args = dict(x0=[-1.0, 1.5], p=100.0, lbg=0.0, ubg=1.5)
    lib_solver, info = compiled_nlpsol("cold_probe", nlp, opts)
    vm_solver, _ = compiled_nlpsol("cold_probe", nlp, opts, compile=False)
    assert info["cache"] == "miss"
    np.testing.assert_allclose(np.array(lib_solver(**args)["x"]), np.array(vm_solver(**args)["x"]), rtol=0, atol=1e-12)
    # the marking itself: one LG_COLD per named function defined in the source, none elsewhere
    oracle = ca.Function("nlp", [x, p], [nlp["f"], nlp["g"]])
    cg = ca.CodeGenerator("probe.c", {"with_header": False})
    cg.add(oracle)
    cg.add(ca.Function("other", [x], [ca.sin(x)]))
    src = (tmp_path / cg.generate(str(tmp_path) + "/")).read_text()
    marked = mark_cold(src, {"nlp"})
    assert marked.count("LG_COLD static int casadi_f") == 1 and "LG_COLD" not in src


def test_hot_loop_functions_keep_the_optimiser_and_solve_as_the_interpreter(tmp_path, monkeypatch):
    """``hot=``: a loop step, its derivatives and its mapaccum levels keep -O1; all else is cold."""
    from sim.numerics.nlpsol_cache import cold_names, compiled_nlpsol

    monkeypatch.setenv("LANDING_GEAR_CACHE", str(tmp_path))
    xs, ps = ca.SX.sym("x"), ca.SX.sym("p")
    step = ca.Function("step", [xs, ps], [xs + 0.01 * (ps - xs ** 3)])
    loop = step.mapaccum("loop", 300)  # base-10 levels: step_acc10, step_acc10_acc10
    p = ca.MX.sym("p", 2)
    X = loop(0.0, ca.repmat(p[0], 1, 300))
    nlp = {"x": p, "p": ca.MX.sym("q"), "f": ca.sumsqr(X - 0.5) + 1e-3 * ca.sumsqr(p), "g": p[0] + p[1]}
    opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-12}
    args = dict(x0=[0.1, 0.1], p=0.0, lbg=-10.0, ubg=10.0)
    lib_solver, info = compiled_nlpsol("hot_probe", nlp, opts, hot={"step", "loop"})
    vm_solver, _ = compiled_nlpsol("hot_probe", nlp, opts, compile=False)
    assert info["cache"] == "miss"
    np.testing.assert_allclose(np.array(lib_solver(**args)["x"]), np.array(vm_solver(**args)["x"]), rtol=0, atol=1e-10)
    # a different hot set is a different library
    assert compiled_nlpsol("hot_probe", nlp, opts, hot={"step"})[1]["cache"] == "miss"
    # the selection on the generated source of the oracle and its derivatives
    oracle = ca.Function("nlp", [nlp["x"], nlp["p"]], [nlp["f"], nlp["g"]])
    cg = ca.CodeGenerator("probe.c", {"with_header": False})
    cg.add(oracle)
    cg.add(oracle.forward(2))
    cg.add(oracle.reverse(1))
    src = (tmp_path / cg.generate(str(tmp_path) + "/")).read_text()
    names = set(re.findall(r"^/\* ([A-Za-z_][A-Za-z0-9_]*):\(", src, re.M))
    cold = cold_names(src, {"step", "loop"})
    hot = names - cold
    assert {"step", "fwd2_step", "adj1_step", "step_acc10", "fwd2_step_acc10_acc10", "loop", "fwd2_loop"} <= hot, \
        sorted(hot)
    assert all(re.fullmatch(r"((fwd|adj)\d+_)?(step|loop)(_acc\d+)*", n) for n in hot), sorted(hot)
    assert {"nlp", "fwd2_nlp", "adj1_nlp"} <= cold


def test_the_pid_design_library_is_the_same_for_every_start(tmp_path, monkeypatch):
    """The settling band's peak node enters as a parameter: another start reuses the compiled NLP."""
    from sim.active.optimise import optimise_pid
    from sim.errors import OptimisationError

    monkeypatch.setenv("LANDING_GEAR_CACHE", str(tmp_path))
    for start in (None, {"Kp": 0.0158, "Ki": 0.0493, "Kd": 0.0103}):  # ZN and the damping optimum: other peaks
        with pytest.raises(OptimisationError, match="Maximum_Iterations_Exceeded"):
            optimise_pid("active", max_iter=1, start=start)
    libs = sorted(p.name for p in tmp_path.glob("nlp_pid_*.so"))
    assert len(libs) == 1, libs


def test_a_cached_library_that_is_another_functions_is_rebuilt(tmp_path, monkeypatch):
    """Its record matches its bytes (both copied in), but it does not export the function's symbol."""
    built, cache = tmp_path / "built", tmp_path / "cache"
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(built))
    f = CompiledFunction(_function())
    mine = next(built.glob("*.so"))
    y = ca.SX.sym("y", 3)
    CompiledFunction(ca.Function("other_probe", [y], [y * 3.0]))
    other = next(p for p in built.glob("*.so") if p != mine)
    # a fresh cache (a path this process has not loaded) holding the other function's library and
    # record under this function's name
    cache.mkdir()
    swapped = cache / mine.name
    swapped.write_bytes(other.read_bytes())
    swapped.with_name(swapped.name + ".sha256").write_text(other.with_name(other.name + ".sha256").read_text())
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(cache))
    assert library_intact(swapped)
    g = CompiledFunction(_function())
    assert swapped.read_bytes() == mine.read_bytes() and library_intact(swapped)
    x = np.array([0.1, 0.2, 0.3])
    np.testing.assert_allclose(g(x)[0].ravel(), np.sin(x) * 2.0 + x ** 2, rtol=1e-15)
    np.testing.assert_array_equal(f(x)[0], g(x)[0])


def test_a_cached_nlp_library_of_another_problem_is_rebuilt(tmp_path, monkeypatch):
    """Another problem's NLP library with its record, under this problem's name: rebuilt, not used."""
    from sim.numerics.nlpsol_cache import compiled_nlpsol

    opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-12}
    x, p = ca.MX.sym("x", 2), ca.MX.sym("p")
    mine = {"x": x, "p": p, "f": (1 - x[0]) ** 2 + p * (x[1] - x[0] ** 2) ** 2, "g": x[0] ** 2 + x[1] ** 2}
    y, q = ca.MX.sym("y", 3), ca.MX.sym("q")
    theirs = {"x": y, "p": q, "f": ca.sumsqr(y - q), "g": y[0]}
    built, cache = tmp_path / "built", tmp_path / "cache"
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(built))
    _, a = compiled_nlpsol("swap_probe", mine, opts)
    _, b = compiled_nlpsol("swap_probe", theirs, opts)
    cache.mkdir()
    target = cache / Path(a["library"]).name
    target.write_bytes(Path(b["library"]).read_bytes())
    Path(str(target) + ".sha256").write_text(Path(b["library"] + ".sha256").read_text())
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(cache))
    assert library_intact(target)
    solver, info = compiled_nlpsol("swap_probe", mine, opts)
    assert info["cache"] == "miss" and target.read_bytes() == Path(a["library"]).read_bytes()
    vm, _ = compiled_nlpsol("swap_probe", mine, opts, compile=False)
    args = dict(x0=[-1.0, 1.5], p=100.0, lbg=0.0, ubg=1.5)
    np.testing.assert_allclose(np.array(solver(**args)["x"]), np.array(vm(**args)["x"]), rtol=0, atol=1e-12)
