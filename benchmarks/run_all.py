"""Run every benchmark in one go, one after the other, and merge their JSON figures into one file.

Each script runs as its own process (they must not share the 2 cores), prints its figures (medians
of several runs, the 1-minute load average, SciPy beside) and writes its JSON; this driver keeps
their output and writes ``{script: figures}`` to ``--json``.  ``--quick`` passes smaller sizes for
a look in a few minutes (not the issue's figures).

Usage: ``python benchmarks/run_all.py [--quick] [--only NAME ...] [--json PATH]``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).parent
#: script -> (full arguments, quick arguments)
SCRIPTS = {
    "bench_discrete": ([], ["--variants", "2000", "--rk4-variants", "500", "--samples", "64"]),
    "bench_montecarlo": ([], ["--samples", "256", "--runs", "3", "--no-dask"]),
    "bench_oleo_batch": ([], ["--samples", "4", "--t-end", "2", "--no-scipy"]),
    "bench_optimisers": ([], ["--runs", "1", "--cold-runs", "1", "--only", "optimise_pid default", "--no-peer"]),
    "bench_report": (["--runs", "1"], ["--runs", "1", "--quick"]),
    "bench_identify": ([], []),
}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller sizes (a look, not the issue's figures)")
    ap.add_argument("--only", nargs="+", choices=list(SCRIPTS), help="run only these scripts")
    ap.add_argument("--json", help="write the merged figures to this JSON file")
    args = ap.parse_args(argv)
    merged = {"cpus": os.cpu_count(), "quick": args.quick, "results": {}}
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.only or SCRIPTS:
            full, quick = SCRIPTS[name]
            out = Path(tmp) / f"{name}.json"
            cmd = [sys.executable, str(HERE / f"{name}.py"), *(quick if args.quick else full), "--json", str(out)]
            print(f"\n=== {name} ({' '.join(cmd[2:-2]) or 'defaults'}); load {os.getloadavg()[0]:.2f}", flush=True)
            t0 = time.perf_counter()
            res = subprocess.run(cmd, env={**os.environ, "MPLBACKEND": "Agg"})
            entry = {"returncode": res.returncode, "wall_s": time.perf_counter() - t0}
            if out.exists():
                entry["figures"] = json.loads(out.read_text())
            merged["results"][name] = entry
    if args.json:
        Path(args.json).write_text(json.dumps(merged, indent=2))
    failed = [n for n, e in merged["results"].items() if e["returncode"] != 0]
    if failed:
        print(f"\nfailed: {', '.join(failed)}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
