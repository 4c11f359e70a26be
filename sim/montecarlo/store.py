"""On-disk chunk store of a Monte Carlo run (layout in :mod:`sim.montecarlo.runner`): the output
folder and its ``montecarlo.json`` manifest, chunk files written as round-trip exact CSV rows, and
the check that lets a rerun reuse complete chunks.

Each chunk file ends with a trailer line ``# sha256 <hex>`` of the exact text before it.  On
resume a chunk is reused only if the trailer matches, it has the expected header and rows, every
row's sample index, runway seed and uncertain parameter values are the ones this run draws, and
every metric cell is a number; otherwise a warning names the file and the chunk is recomputed —
an edited or damaged chunk never reaches the summary.
"""

from __future__ import annotations

import hashlib
import json
import math
import warnings
from pathlib import Path

import numpy as np

from ..io.atomic import write_text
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


class ChunkIntegrityWarning(UserWarning):
    """A stored Monte Carlo chunk failed its integrity check and is recomputed."""


TRAILER = "# sha256 "


def _prefix(config, i: int, P_row, param_idx) -> list[str]:
    return [str(i), str(sampling.runway_seed(config.seed, i)), *(repr(float(P_row[j])) for j in param_idx)]


def chunk_rows(config, start, stop, P, metrics, param_idx, seeds=None) -> np.ndarray:
    """The sample-table rows of a chunk as numbers: index, runway seed, uncertain parameters, metrics.

    Equal to parsing :func:`_format_rows`' text (every cell is written round-trip exact).

    Parameters
    ----------
    config : MonteCarloConfig
    start, stop : int
        Sample range.
    P : numpy.ndarray, shape (stop - start, n_par)
        The chunk's parameter vectors.
    metrics : numpy.ndarray, shape (stop - start, m)
    param_idx : sequence of int
        Columns of P that the table stores.
    seeds : sequence of int, optional
        The samples' runway seeds (default: computed, :func:`~sim.montecarlo.sampling.runway_seed`).

    Returns
    -------
    numpy.ndarray, shape (stop - start, 2 + len(param_idx) + m)
    """
    idx = np.arange(start, stop)
    seeds = runway_seeds(config, start, stop) if seeds is None else seeds
    P = np.asarray(P, dtype=float).reshape(len(idx), -1)
    return np.column_stack([idx.astype(float), np.array([float(s) for s in seeds]), P[:, list(param_idx)],
                            np.asarray(metrics, float).reshape(len(idx), -1)])


def runway_seeds(config, start: int, stop: int) -> list[int]:
    """Runway seeds of samples ``start .. stop-1`` of the run ``config``.

    Parameters
    ----------
    config : MonteCarloConfig
    start, stop : int
        Sample range.

    Returns
    -------
    list of int
        :func:`~sim.montecarlo.sampling.runway_seed` of every sample.
    """
    return [sampling.runway_seed(config.seed, i) for i in range(start, stop)]


def _format_rows(config, start, stop, P, metrics, param_idx, seeds=None) -> str:
    """The chunk's CSV data lines (``repr`` of every float: round-trip exact)."""
    seeds = runway_seeds(config, start, stop) if seeds is None else seeds
    lines = []
    for r, i in enumerate(range(start, stop)):
        cells = [str(i), str(seeds[r]), *(repr(float(P[r][j])) for j in param_idx)]
        cells.extend(map(repr, np.asarray(metrics[r], dtype=float).tolist()))
        lines.append(",".join(cells))
    return "\n".join(lines) + "\n" if lines else ""


def chunk_text(header: str, rows: str) -> str:
    """The text of a chunk file: header, rows, and the sha256 trailer of the two.

    Parameters
    ----------
    header : str
    rows : str
        Data lines, each ending in a newline.

    Returns
    -------
    str
    """
    body = header + "\n" + rows
    return body + TRAILER + hashlib.sha256(body.encode()).hexdigest() + "\n"


def _chunk_problem(text: str, header: str, config, start: int, stop: int, P, param_idx) -> str | None:
    """Why the chunk text cannot be reused (None if it can)."""
    body, sep, trailer = text.rpartition(TRAILER)
    if not sep or trailer.strip() != hashlib.sha256(body.encode()).hexdigest():
        return "its sha256 trailer is missing or does not match its content"
    lines = body.splitlines()
    if not lines or lines[0] != header:
        return "its header differs from this run's columns"
    if len(lines) != 1 + stop - start:
        return f"it has {len(lines) - 1} rows, expected {stop - start}"
    n_prefix = 2 + len(param_idx)
    for r, (i, line) in enumerate(zip(range(start, stop), lines[1:])):
        cells = line.split(",")
        if cells[:n_prefix] != _prefix(config, i, P[r], param_idx):
            return f"row {r + 1} does not hold sample {i}'s index, runway seed and parameters"
        if len(cells) != len(header.split(",")):
            return f"row {r + 1} has {len(cells)} cells, expected {len(header.split(','))}"
        for cell in cells[n_prefix:]:
            try:
                float(cell)
            except ValueError:
                return f"row {r + 1} has a non-numeric cell {cell!r}"
    return None


def _read_chunk(path: Path, header: str, start: int, stop: int, config=None, P=None, param_idx=()) -> str | None:
    """The chunk's data lines if the file is complete and intact, else None (with a warning if it exists).

    Parameters
    ----------
    path : pathlib.Path
    header : str
        This run's CSV header.
    start, stop : int
        Sample range of the chunk.
    config : MonteCarloConfig
        The run (its seed gives each row's runway seed).
    P : numpy.ndarray, shape (stop - start, n_par)
        This run's parameter vectors of the chunk's samples.
    param_idx : sequence of int
        Columns of P that the table stores (the uncertain parameters).

    Returns
    -------
    str or None
    """
    try:
        text = path.read_text()
    except FileNotFoundError:
        return None
    except (OSError, UnicodeDecodeError) as exc:
        warnings.warn(f"Monte Carlo chunk {path} is unreadable ({exc}); recomputing it", ChunkIntegrityWarning,
                      stacklevel=3)
        return None
    problem = _chunk_problem(text, header, config, start, stop, P, param_idx)
    if problem is not None:
        warnings.warn(f"Monte Carlo chunk {path} failed its integrity check ({problem}); recomputing it",
                      ChunkIntegrityWarning, stacklevel=3)
        return None
    body = text.rpartition(TRAILER)[0]
    return "\n".join(body.splitlines()[1:]) + "\n"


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
