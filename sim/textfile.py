"""Reading a small text input file safely: a bounded read, UTF-8, no NUL bytes.

A device or FIFO that never ends stops at the byte limit instead of exhausting memory; the
messages name the file and what it was meant to be.
"""

from __future__ import annotations

import os

from .errors import InputError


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
