"""Validity limits of the small-motion (linear) models, checked after a run.

The linear quarter and aircraft models hold for small motions about the static equilibrium with
the tyre in contact.  A run that leaves those limits still returns, with a
:class:`ModelLimitWarning` naming the limit and the value:

- the dynamic tyre load would pull the tyre: its force below minus the static tyre load (a real
  tyre would leave the ground, which these models cannot represent);
- the stroke exceeds the strut travel the description states (``EXTRA["limits"]["stroke_m"]``);
- before the run, a parameter outside the range the description states for it
  (``EXTRA["limits"]["parameters"]``: the quarter gears' sprung mass m1 is one aircraft gear's
  share, 100 kg to 2e5 kg), :func:`warn_parameters_outside_limits`.

Any model with a bottoming stroke ``s_max`` (the oleo gears; ``s_max_<g>`` per aircraft gear) warns
when its stroke exceeds it (:func:`bottoming`): the strut bottomed out on its end stop, as the
drop test reports.
"""

from __future__ import annotations

import warnings

import numpy as np

from ..core.static_loads import G, static_gear_loads  # G: standard gravity [m/s²] of the static loads


class ModelLimitWarning(UserWarning):
    """A run left the stated validity limits of its model (the result is outside the model's scope)."""


def _static_tyre_loads(result) -> dict[str, float]:
    """Static tyre load [N] under each tyre output suffix ('' for a quarter gear)."""
    m, p = result.model, result.params
    if m.kind == "aircraft":
        return {f"_{g}": load + p.scalar(f"m2_{g}") * G for g, load in static_gear_loads(p).items()}
    return {"": (p.m1 + p.m2) * G}


def warn_outside_limits(result) -> None:
    """Warn (:class:`ModelLimitWarning`) if a small-motion run left its model's validity limits.

    Parameters
    ----------
    result : sim.simulation.result.SimulationResult
        Runs of models whose description states no limits (``EXTRA["limits"]``) are not checked.
    """
    for suffix, (time, peak, s_max) in bottoming(result).items():
        if time is None:
            continue
        warnings.warn(f"{result.model.alias}: the strut{suffix.replace('_', ' of gear ')} bottomed out: its stroke "
                      f"reaches {peak:.6g} m, beyond s_max = {s_max:g} m, first at t = {time:.4g} s", ModelLimitWarning,
                      stacklevel=3)
    limits = result.model.module.EXTRA.get("limits")
    if not limits:
        return
    for suffix, static in _static_tyre_loads(result).items():
        force = result.outputs.get(f"tyre_force{suffix}")
        if force is not None and np.min(force) < -static:
            k = int(np.argmin(force))
            warnings.warn(f"{result.model.alias}: the dynamic tyre load{suffix.replace('_', ' of gear ')} reaches "
                          f"{force[k]:.6g} N at t = {result.t[k]:.4g} s, beyond the static tyre load -{static:.6g} N: a real "
                          "tyre would leave the ground, which this small-motion model cannot represent (use the "
                          "nonlinear model)", ModelLimitWarning, stacklevel=3)
        stroke = result.outputs.get(f"stroke{suffix}")
        limit = limits.get("stroke_m")
        if stroke is not None and limit is not None and np.max(np.abs(stroke)) > limit:
            k = int(np.argmax(np.abs(stroke)))
            warnings.warn(f"{result.model.alias}: the stroke{suffix.replace('_', ' of gear ')} reaches "
                          f"{abs(stroke[k]):.6g} m at t = {result.t[k]:.4g} s, beyond the strut travel {limit:g} m the "
                          "model states", ModelLimitWarning, stacklevel=3)


def warn_parameters_outside_limits(model, params) -> None:
    """Warn (:class:`ModelLimitWarning`) for each parameter outside the range its description states.

    Parameters
    ----------
    model : sim.core.model.Model
        Its ``EXTRA["limits"]["parameters"]``: ``{name: (low, high, source)}`` [SI]; a model that
        states none is not checked.
    params : parameter set of ``model``
    """
    stated = (model.module.EXTRA.get("limits") or {}).get("parameters", {})
    for name, (low, high, source) in stated.items():
        value = getattr(params, name)
        if not low <= value <= high:
            unit = model.units[name]
            warnings.warn(f"{model.alias}: {name} = {value:.6g} {unit} is far outside the model's range, "
                          f"{low:g} to {high:g} {unit} ({source})", ModelLimitWarning, stacklevel=3)


def bottoming(result) -> dict[str, tuple[float, float, float]]:
    """Struts whose stroke exceeded their bottoming stroke ``s_max`` in a run.

    Parameters
    ----------
    result : sim.simulation.result.SimulationResult

    Returns
    -------
    dict
        ``{suffix: (first time [s] or None, largest stroke [m], s_max [m])}`` per output
        ``stroke<suffix>`` with a parameter ``s_max<suffix>`` ('' for a quarter gear); the time is
        None for a strut that did not bottom out.  Empty for a model without a bottoming stroke.
    """
    out = {}
    for name, stroke in result.outputs.items():
        if not name.startswith("stroke"):
            continue
        suffix = name[len("stroke"):]
        if suffix and not suffix.startswith("_"):
            continue
        s_max = getattr(result.params, f"s_max{suffix}", None)
        if not isinstance(s_max, (int, float)) or isinstance(s_max, bool):
            continue
        over = np.flatnonzero(stroke > s_max)
        out[suffix] = (float(result.t[over[0]]) if over.size else None, float(np.max(stroke)), float(s_max))
    return out


def bottoming_report(result) -> dict | None:
    """The bottoming flag of a run for ``--json`` (None for a model without a bottoming stroke).

    Parameters
    ----------
    result : sim.simulation.result.SimulationResult

    Returns
    -------
    dict or None
        ``bottomed_out`` (bool), ``bottoming_time_s`` (first time over s_max, or None) and per strut
        (``""`` for a quarter gear, ``"_<g>"`` per aircraft gear) its largest stroke and s_max [m].
    """
    struts = bottoming(result)
    if not struts:
        return None
    times = [t for t, _, _ in struts.values() if t is not None]
    return {"bottomed_out": bool(times), "bottoming_time_s": min(times) if times else None,
            "struts": {k or "strut": {"bottoming_time_s": t, "max_stroke_m": peak, "s_max_m": s_max}
                       for k, (t, peak, s_max) in struts.items()}}
