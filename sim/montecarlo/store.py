"""On-disk chunk store of a Monte Carlo run (layout in :mod:`sim.montecarlo.runner`): the output
folder and its ``montecarlo.json`` manifest, chunk files written as round-trip exact CSV rows, and
the check that lets a rerun reuse complete chunks."""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

from ..atomic import write_text
from ..errors import InputError
from . import sampling
from .config import MonteCarloConfig


def chunk_columns(config: MonteCarloConfig, metric_names) -> list[str]:
    """Column names of the sample table: index, runway seed, uncertain parameters, metrics.

    Parameters
    ----------
    config : MonteCarloConfig
    metric_names : sequence of str

    Returns
    -------
    list of str
    """
    return ["sample", "runway_seed", *config.uncertainty, *metric_names]


def _format_rows(config, start, stop, P, metrics, param_idx) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    for r, i in enumerate(range(start, stop)):
        w.writerow([i, sampling.runway_seed(config.seed, i), *(repr(float(P[r, j])) for j in param_idx),
                    *(repr(float(v)) for v in metrics[r])])
    return buf.getvalue()


def _read_chunk(path: Path, header: str, start: int, stop: int) -> str | None:
    """The chunk's data lines if the file is complete and consistent, else None."""
    try:
        text = path.read_text()
    except OSError:
        return None
    lines = text.splitlines()
    if not lines or lines[0] != header or len(lines) != 1 + stop - start:
        return None
    try:
        if [int(line.split(",", 1)[0]) for line in lines[1:]] != list(range(start, stop)):
            return None
    except ValueError:
        return None
    return "\n".join(lines[1:]) + "\n"


def _json_clean(obj):
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _json_clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_clean(v) for v in obj]
    return obj


def _prepare_out(out: Path, config: dict, digest: str) -> Path:
    """Create/validate the output folder; returns the chunk folder."""
    manifest = {"config": config, "numerics_sha256": digest}
    path = out / "montecarlo.json"
    if path.exists():
        try:
            old = json.loads(path.read_text())
        except (OSError, ValueError):
            raise InputError(f"{path} is not a readable Monte Carlo manifest; use another output folder") from None
        if old != json.loads(json.dumps(manifest)):
            diff = sorted(k for k in set(config) | set(old.get("config", {}))
                          if old.get("config", {}).get(k) != json.loads(json.dumps(config)).get(k))
            raise InputError(f"output folder {out} holds a different Monte Carlo run (differs in: "
                             f"{', '.join(diff) or 'numerics'}); expected the same configuration to resume, "
                             "or use another --out")
    out.mkdir(parents=True, exist_ok=True)
    chunk_dir = out / "chunks"
    chunk_dir.mkdir(exist_ok=True)
    for stale in chunk_dir.glob(".*.tmp"):  # leftovers of a killed writer
        stale.unlink()
    if not path.exists():
        write_text(path, json.dumps(manifest, indent=2) + "\n")
    return chunk_dir
