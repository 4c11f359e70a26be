"""Option objects of :func:`sim.montecarlo.monte_carlo`: the time grid (:class:`TimeGrid`) and the execution
(:class:`Execution`), each built, printed and reused by the user, or filled from the flat keywords.

::

    from sim.montecarlo import Execution, TimeGrid, monte_carlo

    grid = TimeGrid(t_end=4.0, t_skip=0.5)              # dt = 1 ms
    run = Execution(workers=2, chunk_size=16, progress=False)
    a = monte_carlo("passive", samples=32, grid=grid, execution=run)
    b = monte_carlo("passive", samples=32, t_end=4.0, t_skip=0.5, workers=2, chunk_size=16, progress=False)
    # the same table; giving grid= and t_end= together is an InputError naming both

The time grid determines the numbers; the execution never does (chunks, threads and the Dask backend
give the same table bit for bit), but its ``chunk_size`` is part of the run configuration of an output
folder.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..simulation.simulate import grid_steps
from .config import DEFAULT_CHUNK


def _count(name: str, v) -> int:
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v <= 0:
        raise InputError(f"{name} must be an integer > 0, got {v!r}")
    return int(v)


@dataclass(frozen=True)
class TimeGrid:
    """The time grid of a Monte Carlo run.

    Parameters
    ----------
    t_end : float
        Run length [s], > 0, a whole number (>= 2) of ``dt``. Default 10.
    dt : float
        Output interval [s], > 0. Default 1e-3.
    t_skip : float
        RMS metrics cover ``t_skip .. t_end`` [s] (excludes the start from rest), ``0 <= t_skip <
        t_end``. Default 1.

    Raises
    ------
    InputError
        Non-positive or non-finite ``t_end`` or ``dt``, a run that is not a whole number of steps, a
        ``t_skip`` outside ``[0, t_end)``.
    """

    t_end: float = 10.0
    dt: float = 1e-3
    t_skip: float = 1.0

    def __post_init__(self):
        n = grid_steps(self.t_end, self.dt)
        t = self.t_skip
        if isinstance(t, bool) or not isinstance(t, (int, float, np.integer, np.floating)) or not 0 <= t < n * self.dt:
            raise InputError(f"t_skip must satisfy 0 <= t_skip < t_end = {n * self.dt:g} s, got {t!r}")
        for name in ("t_end", "dt", "t_skip"):
            object.__setattr__(self, name, float(getattr(self, name)))

    @property
    def n_steps(self) -> int:
        """Output intervals, ``t_end / dt``."""
        return grid_steps(self.t_end, self.dt)


@dataclass(frozen=True)
class Execution:
    """How a Monte Carlo run is computed (not its numbers).

    Parameters
    ----------
    backend : {"local", "dask"}
        Threads in this process, or Dask distributed. Default ``"local"``; ``"dask"`` when
        ``scheduler`` is given.
    workers : int, optional
        Local threads (default: CPU count) or Dask LocalCluster worker processes (default 2), > 0.
    scheduler : str, optional
        Address of an existing Dask scheduler (``tcp://host:port``); implies ``backend="dask"``.
    chunk_size : int
        Samples per chunk (and chunk file), > 0. Default 64.
    progress : bool
        tqdm progress bar on stderr. Default True.

    Raises
    ------
    InputError
        An unknown backend, a non-positive chunk size or worker count, a progress flag that is not a
        bool.
    """

    backend: str = "local"
    workers: int | None = None
    scheduler: str | None = None
    chunk_size: int = DEFAULT_CHUNK
    progress: bool = True

    def __post_init__(self):
        object.__setattr__(self, "chunk_size", _count("chunk size", self.chunk_size))
        if self.scheduler is not None:
            object.__setattr__(self, "backend", "dask")
        if self.backend not in ("local", "dask"):
            raise InputError(f"backend must be 'local' or 'dask', got {self.backend!r}")
        if self.workers is not None:
            object.__setattr__(self, "workers", _count("workers", self.workers))
        if not isinstance(self.progress, (bool, np.bool_, int, np.integer)) or self.progress not in (0, 1):
            raise InputError(f"progress must be True or False, got {self.progress!r}")
        object.__setattr__(self, "progress", bool(self.progress))


def resolve(cls, given, argument: str, **flat):
    """The option object of a call: ``given``, or ``cls`` filled from the flat keywords that were given.

    Parameters
    ----------
    cls : type
        :class:`TimeGrid` or :class:`Execution`.
    given : cls or None
        The object passed as ``argument``.
    argument : str
        Its keyword (``"grid"``, ``"execution"``), for the messages.
    **flat
        The flat keywords of its fields; None means not given.

    Returns
    -------
    cls

    Raises
    ------
    InputError
        ``given`` is not a ``cls``, or it and one of its flat keywords were both given (naming both).
    """
    named = {k: v for k, v in flat.items() if v is not None}
    if given is None:
        return cls(**named)
    if not isinstance(given, cls):
        raise InputError(f"{argument} must be a {cls.__name__}, got {type(given).__name__} {given!r}")
    if named:
        keys = ", ".join(f"{k}={v!r}" for k, v in named.items())
        raise InputError(f"give the {argument} either as {argument}={given!r} or as its keywords ({keys}), not both")
    return given
