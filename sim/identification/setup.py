"""The set-up of a fit: its records, parameters, bounds, step rule and noise levels.

:func:`sim.identification.fit.identify` turns its arguments into one :class:`RecordSetup` per record
(the gear with the test's mass, lift ratio and tables, its parameter vector and the places of the
fitted parameters in it), the start and bounds of the fitted parameters (their rules, the model's
stated limits, the caller's), and the noise levels: the given ones, the others estimated from the
residuals (:func:`estimate_sigma`).  :mod:`sim.identification.solve` runs the fit on them.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .records import Record, read_record

#: IPOPT iterations of one fit (the Gauss-Newton iteration converges in 5-20 on drop tests)
MAX_ITER = 100
#: most fits of the noise-level iteration, and the relative change of every σ that ends it
NOISE_ITERATIONS = 6
NOISE_TOL = 1e-2
#: smallest noise level used, relative to the channel's largest magnitude: a noise-free record's
#: residuals are the chain's own error (1e-11 to 1e-9 of the signal), below which weights mean nothing
NOISE_FLOOR = 1e-9
#: a fitted value this close to a finite bound (relative to its scale) makes the bound active
BOUND_TOL = 1e-6
#: IPOPT statuses accepted as converged (the search direction becomes too small at a minimum that the
#: chain's rounding limits, a noise-free record's)
CONVERGED = ("Solve_Succeeded", "Solved_To_Acceptable_Level", "Search_Direction_Becomes_Too_Small")


class BoundActiveWarning(UserWarning):
    """A fitted parameter sits at a bound: its interval from the covariance is not valid there."""


class IdentifiabilityWarning(UserWarning):
    """The records do not determine some fitted parameters separately (rank, correlation, condition)."""


@dataclass(frozen=True)
class RecordSetup:
    """One record's model, parameters and the fitted entries' places in its parameter vector."""

    record: Record
    model: object
    params: object
    p: np.ndarray
    fit_index: tuple
    channels: tuple


def as_records(records) -> list[Record]:
    """``records`` (a Record, a path or a sequence of them) as a list of Records.

    Parameters
    ----------
    records : Record, path-like or sequence of them
        A path is read with the ``RECORD.json`` beside it (:func:`~sim.identification.records.read_record`).

    Returns
    -------
    list of Record

    Raises
    ------
    RecordError
        A file that cannot be read as a record.
    InputError
        Nothing given, or an object that is neither.
    """
    if isinstance(records, (Record, str, os.PathLike)):
        records = [records]
    out = []
    for r in records:
        if isinstance(r, Record):
            out.append(r)
        elif isinstance(r, (str, os.PathLike)):
            out.append(read_record(r))
        else:
            raise InputError(f"records must be Records or record file paths, got {type(r).__name__}")
    if not out:
        raise InputError("identify() needs at least one record")
    return out


def _names(m, params) -> tuple:
    if isinstance(params, str):
        params = [p.strip() for p in params.split(",") if p.strip()]
    names = tuple(params)
    if not names:
        raise InputError("give the parameters to fit, e.g. params=['Cd', 'n', 'mu']")
    bad = [n for n in names if n not in m.parameter_names]
    if bad:
        raise InputError(f"{m.alias!r} has no scalar parameter {', '.join(map(repr, bad))} to fit; parameters: "
                         f"{', '.join(m.parameter_names)}")
    if len(set(names)) != len(names):
        raise InputError(f"a parameter is listed twice in {list(names)}")
    return names


def _rule_bounds(m, prm, name) -> tuple[float, float]:
    """(lo, hi) of a parameter from its rule and the model's stated limits."""
    from ..core.tables import split_entry

    col, _ = split_entry(name, [c for cols in prm.tables().values() for c in cols])
    rule = next(r["rule"] for r in prm.info() if r["name"] == (col or name))
    if rule == "0 or 1":
        raise InputError(f"{name} is a switch (0 or 1), not a parameter to fit")
    lo, hi = {"> 0": (0.0, math.inf), ">= 0": (0.0, math.inf), "0 <= x < 1": (0.0, 1.0)}.get(rule, (-math.inf, math.inf))
    stated = (m.module.EXTRA.get("limits") or {}).get("parameters", {}).get(name)
    if stated is not None:
        lo, hi = max(lo, stated[0]), min(hi, stated[1])
    return lo, hi


def problem_bounds(m, prm, names, start, bounds) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Start, lower and upper bounds [SI] of the fitted parameters.

    Parameters
    ----------
    m : sim.core.model.Model
    prm : ParameterGroup
        The base gear (the default start).
    names : sequence of str
        Fitted parameters.
    start : dict of str to float or None
        Starting values [SI].
    bounds : dict of str to (float, float) or None
        Bounds [SI], intersected with each parameter's rule and the model's stated limits.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray), each shape (p,)

    Raises
    ------
    InputError
        A bound outside the parameter's rule, lo >= hi, or a start outside the bounds.
    """
    bounds, start = dict(bounds or {}), dict(start or {})
    unknown = sorted((set(bounds) | set(start)) - set(names))
    if unknown:
        raise InputError(f"bounds/start name parameter(s) {', '.join(unknown)} that are not fitted ({', '.join(names)})")
    x0, lo, hi = [], [], []
    for n in names:
        rlo, rhi = _rule_bounds(m, prm, n)
        blo, bhi = bounds.get(n, (rlo, rhi))
        blo, bhi = max(float(blo), rlo), min(float(bhi), rhi)
        if not blo < bhi:
            raise InputError(f"bounds of {n} are empty: [{blo:g}, {bhi:g}] {m.units.get(n, '')} within its rule")
        v = float(start.get(n, prm.scalar(n)))
        if not blo <= v <= bhi:
            raise InputError(f"the start {n} = {v:g} is outside its bounds [{blo:g}, {bhi:g}]")
        x0.append(v)
        lo.append(blo)
        hi.append(bhi)
    return np.array(x0), np.array(lo), np.array(hi)


def record_setups(m, base, records, names) -> list[RecordSetup]:
    """Per record: the gear with the test's conditions (mass, lift, tables) and its parameter vector.

    Parameters
    ----------
    m : sim.core.model.Model
    base : ParameterGroup
    records : sequence of Record
    names : sequence of str
        Fitted parameters.

    Returns
    -------
    list of RecordSetup
    """
    out = []
    for r in records:
        prm = m.params(base, **r.conditions())
        mr = m.fit(prm)
        out.append(RecordSetup(r, mr, prm, mr.parameter_vector(prm), tuple(mr.parameter_names.index(n) for n in names),
                               tuple(r.channels)))
    return out


def rule_substeps(setups, theta=None) -> int:
    """RK4 steps per ms of the oleo step rule (:func:`sim.oleo.fixed_step.oleo_substeps`) over the records.

    Parameters
    ----------
    setups : sequence of RecordSetup
    theta : numpy.ndarray, optional
        Values of the fitted parameters (default the records' own vectors).

    Returns
    -------
    int
        The most any record needs, at stroke rates up to 1.5 times the largest sink speed.
    """
    from ..oleo.fixed_step import oleo_substeps

    v0 = max(s.record.sink_speed for s in setups)
    need = 1
    for s in setups:
        p = s.p.copy()
        if theta is not None:
            p[list(s.fit_index)] = theta
        need = max(need, oleo_substeps(s.model, p, 1e-3, stroke_rate=1.5 * v0))
    return need


def chain_step(step) -> float | None:
    """The caller's RK4 step, checked.

    Parameters
    ----------
    step : float or None
        [s], in (0, 1 ms]; None: the fit chooses it (:func:`sim.identification.solve.run_fit`).

    Returns
    -------
    float or None

    Raises
    ------
    InputError
        A step that is not a number in (0, 1 ms].
    """
    if step is None:
        return None
    if isinstance(step, bool) or not isinstance(step, (int, float)) or not 0 < step <= 1e-3:
        raise InputError(f"step must be > 0 s and at most 1 ms, got {step!r}")
    return float(step)


def _initial_sigma(setups, noise) -> tuple[list, bool]:
    """Per record the σ of each channel: the given ones, and for the others a start (their RMS / 100)."""
    noise = dict(noise or {})
    unknown = sorted(set(noise) - {c for s in setups for c in s.channels})
    if unknown:
        raise InputError(f"noise levels given for channel(s) {', '.join(unknown)} that no record holds")
    for c, v in noise.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 < v < math.inf:
            raise InputError(f"the noise level of {c} must be > 0 and finite [SI], got {v!r}")
    sig = [np.array([float(noise[c]) if c in noise else
                     max(float(np.sqrt(np.mean(s.record.channels[c] ** 2))), 1e-300) / 100 for c in s.channels])
           for s in setups]
    return sig, all(c in noise for s in setups for c in s.channels)


def estimate_sigma(setups, fitted, sigma, noise, p: int) -> list:
    """Noise levels from the residuals: σ² = Σr²/(N_rc − p·N_rc/N) per record and channel (given ones kept).

    Parameters
    ----------
    setups : sequence of RecordSetup
    fitted : sequence of dict of str to numpy.ndarray
        Per record the model's channels at the estimate [SI].
    sigma : sequence of numpy.ndarray
        Per record the current levels [SI] (kept for the given channels).
    noise : dict or None
        The given levels by channel.
    p : int
        Number of fitted parameters.

    Returns
    -------
    list of numpy.ndarray
        Per record, at least :data:`NOISE_FLOOR` times the channel's largest magnitude.
    """
    N = sum(s.record.t.size * len(s.channels) for s in setups)
    out = []
    for s, Y, sig in zip(setups, fitted, sigma):
        new = []
        for k, c in enumerate(s.channels):
            if c in (noise or {}):
                new.append(sig[k])
                continue
            r = Y[c] - s.record.channels[c]
            n = r.size
            floor = NOISE_FLOOR * max(float(np.max(np.abs(s.record.channels[c]))), 1e-300)
            new.append(max(math.sqrt(float(r @ r) / (n - p * n / N)), floor))
        out.append(np.array(new))
    return out
