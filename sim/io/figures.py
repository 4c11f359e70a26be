"""Saving figures: atomic writes in the format the file name's suffix names, with a consistent style."""

from __future__ import annotations

import io
import os
from pathlib import Path

from .atomic import check_target, stream_name, write_bytes
from ..errors import OutputError

# the backend is matplotlib's choice (Agg without a display; the inline backend in notebooks)


def supported_formats() -> list[str]:
    """The figure formats matplotlib can write here (file suffixes without the dot), sorted."""
    from matplotlib.backend_bases import FigureCanvasBase

    return sorted(FigureCanvasBase.get_supported_filetypes())


def figure_format(path) -> str:
    """The format a figure written to ``path`` gets: its suffix, PNG for a stream or no suffix.

    Parameters
    ----------
    path : path-like

    Returns
    -------
    str
        A matplotlib format name (``"png"``, ``"pdf"``, ``"svg"``, ...).

    Raises
    ------
    OutputError
        A suffix that names no format matplotlib writes (the message lists the supported ones).
    """
    if stream_name(path) is not None:
        return "png"
    suffix = Path(os.fspath(path)).suffix.lower().lstrip(".")
    if not suffix:
        return "png"
    formats = supported_formats()
    if suffix not in formats:
        raise OutputError(f"cannot write a figure to {os.fspath(path)}: '.{suffix}' is not a figure format; "
                          f"supported: {', '.join(formats)} (or no suffix for PNG)")
    return suffix


def save(fig, path, dpi: int = 120) -> Path | None:
    """Write ``fig`` to ``path`` atomically (or as PNG to a stream, ``"-"``) and close it.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : path-like
        Target file; its suffix names the format (:func:`figure_format`: ``.png``, ``.pdf``,
        ``.svg``, ...; PNG without a suffix).  Links, devices, FIFOs and directories are refused
        (:mod:`sim.io.atomic`).
    dpi : int

    Returns
    -------
    pathlib.Path or None
        The file written (None for a stream).

    Raises
    ------
    OutputError
        A target that is not a regular file, or an unknown figure format.
    """
    import matplotlib.pyplot as plt

    try:
        fmt = figure_format(path)
        if stream_name(path) is None:
            check_target(path)  # before the (slow) rendering
        buf = io.BytesIO()
        fig.savefig(buf, dpi=dpi, format=fmt)
    finally:
        plt.close(fig)
    return write_bytes(path, buf.getvalue())
