"""Dask distributed path: LocalCluster of 2 worker processes equals the local path; scheduler errors."""

import json
import socket
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("distributed")

from sim.errors import SchedulerError  # noqa: E402
from sim.montecarlo import monte_carlo  # noqa: E402


def test_dask_local_cluster_two_workers_identical_to_local(tmp_path):
    kw = dict(samples=24, seed=4, t_end=2.0, t_skip=0.5, chunk_size=5, uncertainty={"c1": "normal:10%"},
              progress=False)
    local = monte_carlo(**kw)
    dist = monte_carlo(backend="dask", workers=2, out=tmp_path, **kw)
    assert dist.info["backend"] == "dask"
    assert np.array_equal(local.table, dist.table), "Dask and local results must be bit-identical"
    assert (tmp_path / "samples.csv").is_file()


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_unreachable_scheduler_clear_error_nothing_written(tmp_path, monkeypatch):
    import sim.montecarlo.dask_backend as db

    monkeypatch.setattr(db, "CONNECT_TIMEOUT_S", 2.0)
    out = tmp_path / "out"
    addr = f"tcp://127.0.0.1:{_free_port()}"
    with pytest.raises(SchedulerError, match=r"cannot reach the Dask scheduler at tcp://127\.0\.0\.1:\d+"):
        monte_carlo(samples=4, t_end=0.5, t_skip=0.1, scheduler=addr, out=out, progress=False)
    assert not out.exists(), "nothing may be written when the scheduler is unreachable"


@pytest.mark.slow
def test_cli_unreachable_scheduler_exit_code(tmp_path):
    out = tmp_path / "o"
    addr = f"tcp://127.0.0.1:{_free_port()}"
    r = subprocess.run([sys.executable, "-m", "sim.cli", "montecarlo", "--samples", "2", "--t-end", "0.5",
                        "--t-skip", "0.1", "--scheduler", addr, "--out", str(out)], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 1 and "cannot reach the Dask scheduler" in r.stderr, r.stderr
    assert not out.exists()


def test_cli_json_summary_keys(tmp_path):
    r = subprocess.run([sys.executable, "-m", "sim.cli", "montecarlo", "--samples", "6", "--t-end", "1",
                        "--t-skip", "0.2", "--json", "--no-progress", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["samples"] == 6
    lo, hi = d["rms_body_acceleration_m_s2_ci95"]
    assert lo <= d["rms_body_acceleration_m_s2_mean"] <= hi
    assert (tmp_path / "histograms.png").is_file() and (tmp_path / "summary.json").is_file()
    for args, msg in ((["--runway-class", "Q"], "runway roughness class must be one of"),
                      (["--speed", "0"], "speed must be > 0 m/s"), (["--samples", "0"], "sample count")):
        r = subprocess.run([sys.executable, "-m", "sim.cli", "montecarlo", *args], capture_output=True, text=True,
                           timeout=120)
        assert r.returncode == 1 and msg in r.stderr, (args, r.stderr)


def test_simulate_random_runway_and_profile_options(tmp_path):
    r = subprocess.run([sys.executable, "-m", "sim.cli", "simulate", "--runway-class", "C", "--seed", "3",
                        "--t-end", "2", "--json"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["metrics"]["rms_body_acceleration_m_s2"] > 0
    prof = tmp_path / "p.csv"
    prof.write_text("distance,elevation\n" + "".join(f"{x},{0.01 * np.sin(x / 5)}\n" for x in range(0, 60, 2)))
    r = subprocess.run([sys.executable, "-m", "sim.cli", "simulate", "--profile", str(prof), "--speed", "20",
                        "--t-end", "2", "--json"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([sys.executable, "-m", "sim.cli", "simulate", "--profile", str(prof), "--speed", "20",
                        "--t-end", "5"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 1 and "needs" in r.stderr, r.stderr


@pytest.mark.slow
def test_worker_killed_part_way_run_completes_identically(tmp_path):
    """SIGKILL one of 2 worker processes after the first chunk is on disk: Dask reschedules its
    chunks, and the table holds every sample exactly once, identical to the local run."""
    import os
    import signal
    import threading
    import time

    import distributed

    kw = dict(samples=400, seed=12, t_end=4.0, t_skip=0.5, chunk_size=20, uncertainty={"k1": "normal:10%"},
              progress=False)
    local = monte_carlo(**kw)
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                       silence_logs=50)
    chunks, killed = tmp_path / "chunks", {}

    def kill_after_first_chunk():
        deadline = time.time() + 60
        while time.time() < deadline and not (chunks.is_dir() and list(chunks.glob("chunk_*.csv"))):
            time.sleep(0.005)
        nanny = next(iter(cluster.workers.values()))
        killed["pid"] = nanny.process.process.pid
        killed["chunks_on_disk"] = len(list(chunks.glob("chunk_*.csv")))
        os.kill(killed["pid"], signal.SIGKILL)

    try:
        watcher = threading.Thread(target=kill_after_first_chunk)
        watcher.start()
        dist = monte_carlo(scheduler=cluster.scheduler_address, out=tmp_path, **kw)
        watcher.join()
    finally:
        cluster.close()
    assert "pid" in killed, "the worker was not killed"
    assert 1 <= killed["chunks_on_disk"] < 20, f"kill must land part-way: {killed['chunks_on_disk']} of 20 chunks"
    lines = (tmp_path / "samples.csv").read_text().splitlines()
    assert [int(x.split(",")[0]) for x in lines[1:]] == list(range(400)), "every sample exactly once"
    assert np.array_equal(dist.table, local.table), "result after a killed worker must equal the local run"
