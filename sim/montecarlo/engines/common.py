"""What the sample-batch engines share: their argument checks, metric names, the per-sample runways of a
chunk, and the model of a spec (:mod:`sim.montecarlo.engines`)."""

from __future__ import annotations

import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ...errors import InputError
from ...runway.random_batch import RandomRunwayBatch
from ..signals import ground_inputs


def check_window(t_skip, n_steps: int, dt: float) -> float:
    """``t_skip`` as float, or :class:`InputError` unless ``0 <= t_skip < t_end = n_steps · dt``.

    Parameters
    ----------
    t_skip : float
        Start of the RMS window [s].
    n_steps : int
        Output intervals.
    dt : float
        Output interval [s].

    Returns
    -------
    float
    """
    t_skip_f = float(t_skip)
    if not 0 <= t_skip_f < n_steps * dt:
        raise InputError(f"t_skip must satisfy 0 <= t_skip < t_end = {n_steps * dt:g} s, got {t_skip!r}")
    return t_skip_f


def check_constants(model, constants: dict | None) -> dict:
    """The constant non-runway inputs as ``{name: float}``, or :class:`InputError` naming the model's inputs.

    Parameters
    ----------
    model : sim.core.model.Model
    constants : dict or None
        Input name → value [SI].

    Returns
    -------
    dict
    """
    out = {k: float(v) for k, v in (constants or {}).items()}
    if set(out) - set(model.input_names) or set(out) & set(ground_inputs(model)):
        raise InputError(f"constant inputs {sorted(out)} are not non-runway inputs of {model.alias!r}; "
                         f"inputs: {model.input_names}")
    return out


def metric_names(signals) -> tuple[str, ...]:
    """``peak_<signal>_<unit>`` of every monitored signal, then ``rms_<signal>_<unit>``.

    Parameters
    ----------
    signals : sequence of (name, kind, source, unit)
        :func:`~sim.montecarlo.signals.monitored_signals`.

    Returns
    -------
    tuple of str
    """
    return tuple([f"peak_{s[0]}_{s[3]}" for s in signals] + [f"rms_{s[0]}_{s[3]}" for s in signals])


def check_rows(P, runways) -> np.ndarray:
    """``P`` as a float (k, np) array, or :class:`InputError` unless there is one runway per row.

    Parameters
    ----------
    P : array_like, shape (k, np)
        Parameter vectors [SI].
    runways : RandomRunwayBatch or sequence
        The samples' runways.

    Returns
    -------
    numpy.ndarray, shape (k, np)
    """
    P = np.atleast_2d(np.asarray(P, float))
    if len(runways) != P.shape[0]:
        raise InputError(f"expected one parameter vector per runway ({len(runways)}), got {P.shape[0]}")
    return P


def map_items(fn, items, n_threads: int = 1) -> list:
    """``[fn(item) for item in items]``, over a pool of ``n_threads`` threads unless one thread or one item.

    Parameters
    ----------
    fn : callable
        Evaluated once per item (the engines' compiled calls and NumPy work release the GIL).
    items : sequence
    n_threads : int

    Returns
    -------
    list
        In the order of ``items``.
    """
    if n_threads <= 1 or len(items) == 1:
        return [fn(item) for item in items]
    with ThreadPoolExecutor(max_workers=int(n_threads)) as pool:
        return list(pool.map(fn, items))


#: synthesis thread pools of runway_list, by size (kept: their threads keep their work arrays)
_POOLS: dict = {}
_POOLS_LOCK = threading.Lock()


def runway_list(runways, n_threads: int = 1) -> list:
    """One runway object per sample: a batch's realisations synthesised over ``n_threads`` threads.

    Parameters
    ----------
    runways : RandomRunwayBatch or sequence
        A chunk's runways; a sequence (of runways or of per-gear mappings) is returned as a list.
    n_threads : int
        Threads of the synthesis (the FFTs release the GIL).

    Returns
    -------
    list
        ``runways.runways()`` for a batch (the same realisations, bit for bit, as one thread gives).
    """
    if not isinstance(runways, RandomRunwayBatch):
        return list(runways)
    k, n = len(runways), max(1, int(n_threads))
    if n == 1 or k < 2 * n:
        return runways.runways()
    with _POOLS_LOCK:
        pool = _POOLS.get(n)
        if pool is None:
            pool = _POOLS[n] = ThreadPoolExecutor(max_workers=n, thread_name_prefix="lg-mc-synth")
    g = -(-k // n)
    parts = pool.map(lambda a: runways[a:a + g].runways(), range(0, k, g))
    return [rw for part in parts for rw in part]


def freeze(spec: dict) -> tuple:
    """A hashable form of a spec (dict values as sorted item tuples), the key of the ``from_spec`` caches.

    Parameters
    ----------
    spec : dict
        An engine's plain-data spec.

    Returns
    -------
    tuple
    """
    return tuple(sorted((k, tuple(sorted(v.items())) if isinstance(v, dict) else v) for k, v in spec.items()))


def spec_model(spec: dict):
    """The :class:`~sim.core.model.Model` a spec names, with its tables' knot counts.

    Parameters
    ----------
    spec : dict
        An engine's spec: ``model``, ``directory`` and ``tables`` entries.

    Returns
    -------
    sim.core.model.Model
    """
    from ...core.model import Model

    return Model(spec["model"], directory=spec.get("directory")).with_tables(dict(spec.get("tables") or {}))


def model_spec(model) -> dict:
    """The ``model``, ``directory`` and ``tables`` entries of an engine's spec (inverse of :func:`spec_model`).

    Parameters
    ----------
    model : sim.core.model.Model

    Returns
    -------
    dict
    """
    directory = None if model.directory is None else str(model.directory)
    return {"model": model.name, "directory": directory, "tables": dict(model.table_sizes)}
