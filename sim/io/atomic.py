"""Output that never destroys what is not ours: regular files atomically, streams streamed.

- A regular file (new, or an existing regular file) is written through a temporary file in the
  same folder and ``os.replace``: a reader never sees a half-written file and a failure leaves
  none.  The result gets the usual permissions (``0o666`` less the umask, or the mode of the file
  it replaces), not the ``0o600`` of the temporary file.
- ``"-"``, ``/dev/stdout`` and ``/dev/stderr`` are streamed to the process's stream.
- Anything else that exists at the path — a symbolic link, a device, a FIFO, a directory — and a
  path below a file is refused with :class:`~sim.errors.OutputError` naming the path, and left as
  it was.
"""

from __future__ import annotations

import os
import stat
import sys
import tempfile
from pathlib import Path

from ..errors import OutputError

#: names that mean "the process's standard output / error stream"
STREAMS = {"-": "stdout", "/dev/stdout": "stdout", "/dev/stderr": "stderr"}


def stream_name(path) -> str | None:
    """``"stdout"`` or ``"stderr"`` if ``path`` names a standard stream, else None.

    Parameters
    ----------
    path : path-like

    Returns
    -------
    str or None
    """
    return STREAMS.get(os.fspath(path)) if isinstance(path, (str, os.PathLike)) else None


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def check_target(path) -> Path:
    """Refuse an output path that is not (or cannot become) a regular file we may replace.

    Parameters
    ----------
    path : path-like

    Returns
    -------
    pathlib.Path

    Raises
    ------
    OutputError
        The path is a symbolic link, a directory, a device, a FIFO or a socket, or a parent of
        it is a file.
    """
    path = Path(path)
    for parent in path.parents:
        if os.path.lexists(parent) and not parent.is_dir():
            raise OutputError(f"cannot write {path}: {parent} is not a directory")
    if os.path.islink(path):
        raise OutputError(f"refusing to write {path}: it is a symbolic link (left as it is); write to its target "
                          "or another path")
    if os.path.lexists(path):
        mode = os.lstat(path).st_mode
        if not stat.S_ISREG(mode):
            kind = ("a directory" if stat.S_ISDIR(mode) else "a FIFO" if stat.S_ISFIFO(mode) else
                    "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else "a socket" if stat.S_ISSOCK(mode)
                    else "not a regular file")
            raise OutputError(f"refusing to write {path}: it is {kind} (left as it is); use '-' to stream to "
                              "standard output, or a regular file")
    return path


def write_bytes(path, data: bytes) -> Path | None:
    """Write ``data`` to ``path`` atomically, or to a standard stream (see the module docstring).

    Parameters
    ----------
    path : path-like
        Target file, or ``"-"``, ``/dev/stdout``, ``/dev/stderr``; a missing parent folder is
        created.
    data : bytes

    Returns
    -------
    pathlib.Path or None
        The file written (None for a stream).

    Raises
    ------
    OutputError
        A target that is not a regular file (nothing is changed).
    """
    stream = stream_name(path)
    if stream is not None:
        fh = getattr(sys, stream)
        fh.flush()
        (fh.buffer if hasattr(fh, "buffer") else fh).write(data)
        fh.flush()
        return None
    path = check_target(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    mode = stat.S_IMODE(os.stat(path).st_mode) if path.exists() else 0o666 & ~_umask()
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def write_text(path, text: str) -> Path | None:
    """Write ``text`` (UTF-8, line endings as given) like :func:`write_bytes`.

    Parameters
    ----------
    path : path-like
        Target file, or ``"-"``, ``/dev/stdout``, ``/dev/stderr``.
    text : str

    Returns
    -------
    pathlib.Path or None
    """
    return write_bytes(path, text.encode())
