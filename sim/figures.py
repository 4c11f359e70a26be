"""Saving figures: atomic PNG writes with a consistent style."""

from __future__ import annotations

import io
from pathlib import Path

from .atomic import check_target, stream_name, write_bytes

# the backend is matplotlib's choice (Agg without a display; the inline backend in notebooks)


def save(fig, path, dpi: int = 120) -> Path | None:
    """Write ``fig`` as PNG to ``path`` atomically (or to a stream, ``"-"``) and close it.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : path-like
        Target file; links, devices, FIFOs and directories are refused (:mod:`sim.atomic`).
    dpi : int

    Returns
    -------
    pathlib.Path or None
        The file written (None for a stream).

    Raises
    ------
    OutputError
        A target that is not a regular file.
    """
    import matplotlib.pyplot as plt

    if stream_name(path) is None:
        check_target(path)  # before the (slow) rendering
    buf = io.BytesIO()
    try:
        fig.savefig(buf, dpi=dpi, format="png")
    finally:
        plt.close(fig)
    return write_bytes(path, buf.getvalue())
