"""Reading a small text input file safely: a bounded read, UTF-8, no NUL bytes.

A device or FIFO that never ends stops at the byte limit instead of exhausting memory; a FIFO
that no writer opens, or whose writer goes quiet, is given up after :data:`FIFO_WAIT_S` instead
of blocking forever; the messages name the file and what it was meant to be.
"""

from __future__ import annotations

import os
import select
import stat

from ..errors import InputError

#: longest wait for a FIFO's writer to open it or to send more [s]
FIFO_WAIT_S = 10.0


def _read_fifo(name: str, limit: int, what: str) -> bytes:
    """Up to ``limit`` bytes of the FIFO ``name``, waiting at most :data:`FIFO_WAIT_S` for each part."""
    fd = os.open(name, os.O_RDONLY | os.O_NONBLOCK)  # does not wait for a writer
    try:
        chunks, size = [], 0
        poller = select.poll()
        poller.register(fd, select.POLLIN | select.POLLHUP)
        while size < limit:
            if not poller.poll(FIFO_WAIT_S * 1000):
                raise InputError(f"cannot read {what} {name!r}: it is a FIFO and nothing was written to it for "
                                 f"{FIFO_WAIT_S:g} s (no writer?)")
            data = os.read(fd, min(65536, limit - size))
            if not data:  # the writer closed it
                break
            chunks.append(data)
            size += len(data)
        return b"".join(chunks)
    finally:
        os.close(fd)


def read_bounded_text(path, what: str, max_bytes: int, error=InputError) -> str:
    """The text of ``path``, read at most ``max_bytes`` + 1 bytes.

    Parameters
    ----------
    path : path-like
    what : str
        What the file holds, for messages (``"runway profile"``).
    max_bytes : int
        Largest accepted size [bytes].
    error : type
        Exception class for a file that is read but refused (too large, not UTF-8, NUL bytes);
        a file that cannot be read raises :class:`~sim.errors.InputError`.

    Returns
    -------
    str
        The decoded text (a UTF-8 byte-order mark is dropped).
    """
    name = os.fspath(path)
    try:
        if stat.S_ISFIFO(os.stat(name).st_mode) and hasattr(select, "poll"):
            data = _read_fifo(name, max_bytes + 1, what)
        else:
            with open(name, "rb") as fh:
                data = fh.read(max_bytes + 1)  # a device that never ends stops here
    except OSError as exc:
        raise InputError(f"cannot read {what} {name!r}: {exc.strerror or exc}") from None
    if len(data) > max_bytes:
        raise error(f"{name}: {what} is larger than the limit of {max_bytes:.0e} bytes")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(f"{name}: {what} is not UTF-8 text ({exc.reason})") from None
    if "\0" in text:
        raise error(f"{name}: {what} is not text (it holds NUL bytes)")
    return text
