"""Work and memory bounds checked before a run starts (a request that cannot fit fails at once)."""

from __future__ import annotations

import os

from ..errors import InputError

#: fraction of the currently available memory one request may plan to use
MEMORY_FRACTION = 0.8


def available_memory() -> int:
    """Bytes of memory available to new allocations now (``MemAvailable`` of /proc/meminfo,
    else physical memory from ``sysconf``)."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return 2 ** 62


def check_memory(n_bytes: float, what: str, advice: str) -> None:
    """Refuse a request whose arrays would not fit in the available memory.

    Parameters
    ----------
    n_bytes : float
        Planned allocation [bytes].
    what : str
        The request, for the message (e.g. ``"a 1e9 s run at dt = 0.001 s"``).
    advice : str
        What to change.

    Raises
    ------
    InputError
        If ``n_bytes`` exceeds :data:`MEMORY_FRACTION` of :func:`available_memory`.
    """
    avail = available_memory()
    if n_bytes > MEMORY_FRACTION * avail:
        raise InputError(f"{what} needs about {n_bytes / 2 ** 30:.3g} GiB of arrays, more than the "
                         f"{MEMORY_FRACTION * avail / 2 ** 30:.3g} GiB this machine can give now; {advice}")
