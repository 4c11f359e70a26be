"""Benchmark: the main job ``landing-gear report`` from a cold start and warm, per section.

Cold: an empty compiled-library cache (``LANDING_GEAR_CACHE`` set to a new temporary folder), as
on a fresh clone; warm: the same cache again.  Each run is a fresh ``python -m sim.cli report``
process (imports included, as a user runs it).  The per-section wall and compile times are read
from the run's own report (``_Section computed in ... s; C compilation ... s ..._``).  There is no
SciPy counterpart to a whole report; the issue's target (cold ≤ 90 s on 2 cores) is printed beside.

Usage: ``python benchmarks/bench_report.py [--runs N] [--quick] [--json PATH]``.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGET_COLD_S = 90.0
SECTION = re.compile(r"^## (.+?)\n.*?_Section computed in ([0-9.]+) s[^;_]*(?:; C compilation ([0-9.]+) s for (\d+))?",
                     re.S | re.M)


def one_run(cache: str, quick: bool) -> dict:
    """Wall time of one report process and its per-section figures."""
    env = {**os.environ, "LANDING_GEAR_CACHE": cache, "MPLBACKEND": "Agg"}
    with tempfile.TemporaryDirectory() as out:
        load0, t0 = os.getloadavg()[0], time.perf_counter()
        cmd = [sys.executable, "-m", "sim.cli", "report", "--out", out] + (["--quick"] if quick else [])
        subprocess.run(cmd, env=env, check=True, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        text = Path(out, "README.md").read_text()
    sections = {}
    for block in text.split("\n## ")[1:]:
        m = SECTION.match("## " + block)
        if m:
            sections[m.group(1)] = {"wall_s": float(m.group(2)), "compile_s": float(m.group(3) or 0.0),
                                    "libraries_built": int(m.group(4) or 0)}
    return {"wall_s": wall, "load_before": load0, "load_after": os.getloadavg()[0], "sections": sections}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3, help="cold and warm runs each (median reported; default 3)")
    ap.add_argument("--quick", action="store_true", help="landing-gear report --quick")
    ap.add_argument("--json", help="write the figures to this JSON file")
    args = ap.parse_args(argv)
    cold, warm = [], []
    for i in range(args.runs):
        with tempfile.TemporaryDirectory() as cache:
            cold.append(one_run(cache, args.quick))
            warm.append(one_run(cache, args.quick))
        print(f"run {i + 1}: cold {cold[-1]['wall_s']:.1f} s, warm {warm[-1]['wall_s']:.1f} s "
              f"(load {cold[-1]['load_before']:.2f} -> {warm[-1]['load_after']:.2f})", flush=True)
    med = {k: statistics.median(r["wall_s"] for r in runs) for k, runs in (("cold", cold), ("warm", warm))}
    print(f"\nlanding-gear report{' --quick' if args.quick else ''}, median of {args.runs}: cold {med['cold']:.1f} s "
          f"(target <= {TARGET_COLD_S:g} s: {'met' if med['cold'] <= TARGET_COLD_S else 'NOT met'}), "
          f"warm {med['warm']:.1f} s; {os.cpu_count()} CPUs")
    print(f"{'section':60s} {'cold wall':>9s} {'compile':>8s} {'libs':>4s} {'warm wall':>9s}")
    for name in cold[0]["sections"]:
        c = statistics.median(r["sections"][name]["wall_s"] for r in cold)
        cc = statistics.median(r["sections"][name]["compile_s"] for r in cold)
        n = cold[0]["sections"][name]["libraries_built"]
        w = statistics.median(r["sections"][name]["wall_s"] for r in warm)
        print(f"{name[:60]:60s} {c:8.1f}s {cc:7.1f}s {n:4d} {w:8.1f}s")
    if args.json:
        Path(args.json).write_text(json.dumps({"quick": args.quick, "runs": args.runs, "median_s": med,
                                               "target_cold_s": TARGET_COLD_S, "cold": cold, "warm": warm},
                                              indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
