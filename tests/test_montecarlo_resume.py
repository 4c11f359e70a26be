"""A Monte Carlo run killed part-way and resumed equals an uninterrupted run, byte for byte."""

import signal
import subprocess
import sys
import time

import pytest

from sim.errors import InputError
from sim.montecarlo import monte_carlo
from sim.montecarlo.store import ChunkIntegrityWarning

ARGS = ["--samples", "320", "--seed", "9", "--t-end", "4", "--t-skip", "0.5", "--chunk-size", "16", "--workers", "1",
        "--uncertain", "k1=normal:10%", "--no-progress"]
KW = dict(samples=320, seed=9, t_end=4.0, t_skip=0.5, chunk_size=16, workers=1, uncertainty={"k1": "normal:10%"},
          progress=False)


def _cli(out):
    return [sys.executable, "-m", "sim.cli", "montecarlo", *ARGS, "--out", str(out), "--json"]


def test_killed_run_resumes_to_identical_table(tmp_path):
    ref = tmp_path / "ref"
    monte_carlo(out=ref, **KW)
    run = tmp_path / "run"
    proc = subprocess.Popen(_cli(run), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    chunks = run / "chunks"
    deadline = time.time() + 120
    while time.time() < deadline and not (chunks.is_dir() and list(chunks.glob("chunk_*.csv"))):
        time.sleep(0.01)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    n_before = len(list(chunks.glob("chunk_*.csv")))
    assert 1 <= n_before < 20, f"kill must land part-way: {n_before} of 20 chunks were on disk"
    assert not (run / "samples.csv").exists()
    res = subprocess.run(_cli(run), capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert f'"chunks_reused": {n_before}' in res.stdout, "only the missing chunks should be computed"
    assert (run / "samples.csv").read_bytes() == (ref / "samples.csv").read_bytes()
    lines = (run / "samples.csv").read_text().splitlines()
    assert [int(x.split(",")[0]) for x in lines[1:]] == list(range(320)), "every sample exactly once"


def test_interrupt_in_process_then_resume(tmp_path, monkeypatch):
    """Ctrl-C (KeyboardInterrupt) after two chunks, then a rerun: identical to a clean run."""
    import sim.montecarlo.runner as runner

    kw = dict(samples=40, seed=3, t_end=1.0, t_skip=0.2, chunk_size=8, progress=False)
    clean = monte_carlo(out=tmp_path / "clean", **kw)
    real, calls = runner.evaluate_chunk, []

    def interrupted(*a, **k):
        if len(calls) == 2:
            raise KeyboardInterrupt
        calls.append(1)
        return real(*a, **k)

    monkeypatch.setattr(runner, "evaluate_chunk", interrupted)
    with pytest.raises(KeyboardInterrupt):
        monte_carlo(out=tmp_path / "run", **kw)
    assert len(list((tmp_path / "run" / "chunks").glob("chunk_*.csv"))) == 2
    monkeypatch.setattr(runner, "evaluate_chunk", real)
    again = monte_carlo(out=tmp_path / "run", **kw)
    assert again.info["chunks_reused"] == 2 and again.info["chunks_computed"] == 3
    assert (tmp_path / "run" / "samples.csv").read_bytes() == (tmp_path / "clean" / "samples.csv").read_bytes()
    assert (again.table == clean.table).all()


def test_corrupt_chunk_is_recomputed_and_other_run_refused(tmp_path):
    kw = dict(samples=20, seed=1, t_end=1.0, t_skip=0.2, chunk_size=8, progress=False)
    monte_carlo(out=tmp_path, **kw)
    good = (tmp_path / "samples.csv").read_bytes()
    chunk = tmp_path / "chunks" / "chunk_000001.csv"
    chunk.write_text(chunk.read_text()[:40])  # truncated, as by a non-atomic writer
    with pytest.warns(ChunkIntegrityWarning, match="chunk_000001.csv failed its integrity check"):
        again = monte_carlo(out=tmp_path, **kw)
    assert again.info["chunks_computed"] == 1
    assert (tmp_path / "samples.csv").read_bytes() == good
    with pytest.raises(InputError, match=r"holds a different Monte Carlo run \(differs in: seed\)"):
        monte_carlo(out=tmp_path, **{**kw, "seed": 2})
