"""Saving figures: atomic PNG writes with a consistent style."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")


def save(fig, path, dpi: int = 120) -> Path:
    """Write ``fig`` as PNG to ``path`` atomically and close it.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : path-like
    dpi : int

    Returns
    -------
    pathlib.Path
    """
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".png")
    os.close(fd)
    fig.savefig(tmp, dpi=dpi, format="png")
    plt.close(fig)
    os.replace(tmp, path)
    return path
