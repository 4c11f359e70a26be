"""Issue 29, classes 1 and 6: the command line checks its outputs before the work, refuses options it
would ignore or overwrite, survives a full standard output, an unusable compile cache and a FIFO
without a writer, and writes figures in the format their suffix names."""

from __future__ import annotations

import errno
import os
import sys
import threading
import time

import pytest

from sim.io import textfile
from sim.numerics import compiled
from sim.cli import main
from sim.numerics.compiled import CompileCacheWarning

PROFILE = "x [m], elevation [m]\n0, 0\n10, 0.01\n20, 0\n200, 0\n"


def _err(capsys) -> str:
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return err


@pytest.mark.parametrize("command", [["montecarlo", "--samples", "2", "--t-end", "0.5"], ["study"]])
@pytest.mark.parametrize("where", ["onto", "under"])
def test_a_folder_output_onto_or_under_a_file_is_refused_before_the_work(tmp_path, capsys, monkeypatch, command,
                                                                         where):
    import sim.montecarlo
    import sim.study

    started = []
    monkeypatch.setattr(sim.study, "parametric_study", lambda *a, **k: started.append(1))
    monkeypatch.setattr(sim.montecarlo, "monte_carlo", lambda *a, **k: started.append(1))
    blocker = tmp_path / "results.txt"
    blocker.write_text("not ours")
    out = blocker if where == "onto" else blocker / "run"
    t0 = time.perf_counter()
    assert main([*command, "--out", str(out)]) == 1
    err = _err(capsys)
    assert f"cannot write into --out {out}" in err and "a file, not a folder (left as it is)" in err
    assert err.count("\n") == 1 and not started and time.perf_counter() - t0 < 5.0
    assert blocker.read_text() == "not ours"


class _FullDevice:
    """A standard output whose device is full (as ``ENOSPC`` from a write or a flush); a plain
    object, not an ``io`` stream, so that garbage collection flushes nothing."""

    def write(self, text):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    def flush(self):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))


def test_a_full_standard_output_is_one_error_line(capsys, monkeypatch):
    monkeypatch.setattr(sys, "stdout", _FullDevice())
    assert main(["simulate", "--t-end", "0.5", "--json"]) == 1
    err = capsys.readouterr().err
    assert err == "landing-gear simulate: error: cannot write standard output: No space left on device\n"


@pytest.mark.parametrize("model", ["passive", "pitch"])  # the default paths: the matrix exponential batch
def test_montecarlo_falls_back_to_the_interpreter_on_an_unusable_cache(tmp_path, capsys, monkeypatch, model):
    import json

    blocker = tmp_path / "not_a_folder"
    blocker.write_text("a file where the cache folder should be")
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(blocker))
    monkeypatch.setattr(compiled, "_WARNED", set())
    args = ["montecarlo", "--model", model, "--samples", "3", "--t-end", "2", "--t-skip", "0.5", "--no-progress", "--json"]
    with pytest.warns(CompileCacheWarning, match="not_a_folder is unusable"):
        assert main(args) == 0
    fallback = json.loads(capsys.readouterr().out)
    monkeypatch.delenv("LANDING_GEAR_CACHE")
    assert main(args) == 0
    ref = json.loads(capsys.readouterr().out)
    assert blocker.read_text().startswith("a file")
    assert fallback.keys() == ref.keys() and fallback["samples"] == 3
    means = [k for k in ref if k.endswith("_mean")]
    assert means
    # the interpreter and the C library: the same run to 1e-6 (measured 4e-9 on the pitch batch), far
    # below a physical change (0.1 % more k1 moves these metrics by about 1e-4)
    for name in means:
        assert fallback[name] == pytest.approx(ref[name], rel=1e-6), name


@pytest.mark.parametrize("args, needle", [
    (["optimise", "--sink-speed", "3.0"], "--sink-speed applies only with --drop"),
    (["optimise", "--pin-knots", "6"], "--pin-knots applies only with --drop"),
    (["optimise", "--drop", "--objective", "h2"], "--objective belongs to the PID optimisation, not to --drop"),
    (["optimise", "--drop", "--stroke-limit", "0.2"], "--stroke-limit belongs to the PID optimisation"),
    (["montecarlo", "--uncertain", "k1=normal:10%", "--uncertain", "k1=uniform:5%"],
     "--uncertain k1 is given twice (normal:10% and uniform:5%)"),
])
def test_an_option_that_would_be_ignored_or_overwritten_is_refused(capsys, args, needle):
    assert main(args) == 1
    err = _err(capsys)
    assert needle in err and err.count("\n") == 1


@pytest.mark.parametrize("option, content, override, named", [
    ("--pin", "stroke [m], pin area [m^2]\n0, 1e-4\n0.4, 2e-4\n", "pin_s=0,0.2", "pin_s"),
    ("--tyre-curve", "deflection [m], load [N]\n0, 0\n0.1, 1e5\n", "tyre_table=0", "tyre_table"),
])
def test_a_table_file_with_a_set_of_what_it_sets_is_refused(tmp_path, capsys, option, content, override, named):
    table = tmp_path / "table.csv"
    table.write_text(content)
    assert main(["drop", option, str(table), "--set", override]) == 1
    err = _err(capsys)
    assert f"{option} sets " in err and f"do not --set {named} too" in err and err.count("\n") == 1


@pytest.mark.parametrize("alias", ["same path", "a link to it"])
def test_an_output_onto_an_input_is_refused_and_the_input_kept(tmp_path, capsys, alias):
    profile = tmp_path / "profile.csv"
    profile.write_text(PROFILE)
    out = profile
    if alias == "a link to it":
        out = tmp_path / "same.csv"
        out.symlink_to(profile)
    assert main(["simulate", "--profile", str(profile), "--csv", str(out)]) == 1
    err = _err(capsys)
    assert f"--csv {out} is also the --profile input; it would be overwritten" in err
    assert profile.read_text() == PROFILE


def test_two_outputs_onto_one_file_are_refused(tmp_path, capsys):
    target = tmp_path / "run.out"
    assert main(["simulate", "--csv", str(target), "--plot", str(target)]) == 1
    err = _err(capsys)
    assert f"--csv and --plot are the same file {target}" in err and not target.exists()


@pytest.mark.parametrize("suffix, magic", [(".pdf", b"%PDF"), (".svg", b"<?xml"), (".png", b"\x89PNG")])
def test_plot_writes_the_format_its_suffix_names(tmp_path, suffix, magic):
    out = tmp_path / f"run{suffix}"
    assert main(["simulate", "--t-end", "0.5", "--plot", str(out)]) == 0
    assert out.read_bytes().startswith(magic)


def test_plot_with_a_suffix_that_is_no_figure_format_is_refused_before_the_run(tmp_path, capsys):
    out = tmp_path / "run.xyz"
    assert main(["simulate", "--t-end", "0.5", "--plot", str(out)]) == 1
    err = _err(capsys)
    assert "'.xyz' is not a figure format; supported:" in err and "pdf" in err and not out.exists()


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="FIFOs are POSIX")
def test_a_fifo_without_a_writer_is_given_up_after_the_bounded_wait(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(textfile, "FIFO_WAIT_S", 0.5)
    fifo = tmp_path / "profile.fifo"
    os.mkfifo(fifo)
    t0 = time.perf_counter()
    assert main(["simulate", "--profile", str(fifo), "--t-end", "0.5"]) == 1
    assert time.perf_counter() - t0 < 10.0
    err = _err(capsys)
    assert "it is a FIFO and nothing was written to it for 0.5 s (no writer?)" in err


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="FIFOs are POSIX")
def test_a_fifo_with_a_writer_is_read(tmp_path, capsys):
    fifo = tmp_path / "profile.fifo"
    os.mkfifo(fifo)

    def write():
        with open(fifo, "w") as fh:
            fh.write(PROFILE)

    writer = threading.Thread(target=write)
    writer.start()
    try:
        assert main(["simulate", "--profile", str(fifo), "--t-end", "0.5", "--json"]) == 0
    finally:
        writer.join(timeout=10)
    assert '"metrics"' in capsys.readouterr().out
