"""Integrity of the Monte Carlo chunk store: a tampered chunk is detected, recomputed and named.

Each case edits one stored chunk the way a damaged disk, an interrupted copy or a hand edit
would, reruns the same study, and requires a warning naming the file, the chunk to be recomputed
and the final ``samples.csv`` byte-identical to an untampered run's.
"""

from __future__ import annotations

import re

import pytest

from sim import monte_carlo
from sim.montecarlo.store import ChunkIntegrityWarning

KW = dict(samples=12, seed=3, t_end=1.0, t_skip=0.2, chunk_size=4, progress=False,
          uncertainty={"k1": "normal:10%"})


def _edit_value(text):      # one metric digit changed
    lines = text.splitlines(keepends=True)
    cells = lines[2].split(",")
    v = cells[-1].rstrip("\n")
    cells[-1] = v[:-1] + str((int(v[-1]) + 1) % 10) + "\n"  # the last digit, whatever the value
    lines[2] = ",".join(cells)
    return "".join(lines)


def _edit_seed(text):       # the runway seed of a row
    lines = text.splitlines(keepends=True)
    cells = lines[1].split(",")
    cells[1] = str(int(cells[1]) + 1)
    lines[1] = ",".join(cells)
    return "".join(lines)


def _nan(text):
    lines = text.splitlines(keepends=True)
    cells = lines[3].split(",")
    cells[5] = "nan"
    lines[3] = ",".join(cells)
    return "".join(lines)


def _non_numeric(text):
    lines = text.splitlines(keepends=True)
    cells = lines[1].split(",")
    cells[-2] = "abc"
    lines[1] = ",".join(cells)
    return "".join(lines)


def _truncated_row(text):
    lines = text.splitlines(keepends=True)
    return "".join(lines[:-2]) + lines[-1]  # drop the last data row, keep the trailer


def _no_trailer(text):
    return "".join(text.splitlines(keepends=True)[:-1])


TAMPER = {"edited value": _edit_value, "edited runway seed": _edit_seed, "nan": _nan,
          "non-numeric cell": _non_numeric, "truncated row": _truncated_row, "trailer removed": _no_trailer}


@pytest.fixture(scope="module")
def clean(tmp_path_factory):
    out = tmp_path_factory.mktemp("clean")
    monte_carlo("passive", out=out, **KW)
    return (out / "samples.csv").read_bytes(), (out / "chunks" / "chunk_000001.csv").read_text()


def test_chunks_carry_a_sha256_trailer(clean):
    _, chunk = clean
    assert re.fullmatch(r"# sha256 [0-9a-f]{64}", chunk.splitlines()[-1])


@pytest.mark.parametrize("case", list(TAMPER))
def test_tampered_chunk_is_recomputed_with_a_warning(case, clean, tmp_path):
    samples, _ = clean
    monte_carlo("passive", out=tmp_path, **KW)
    chunk = tmp_path / "chunks" / "chunk_000001.csv"
    tampered = TAMPER[case](chunk.read_text())
    assert tampered != chunk.read_text()
    chunk.write_text(tampered)
    with pytest.warns(ChunkIntegrityWarning, match=re.escape(str(chunk))):
        again = monte_carlo("passive", out=tmp_path, **KW)
    assert again.info["chunks_computed"] == 1 and again.info["chunks_reused"] == 2
    assert (tmp_path / "samples.csv").read_bytes() == samples
    assert chunk.read_text() == clean[1]
