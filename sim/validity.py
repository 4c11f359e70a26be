"""Validity limits of the small-motion (linear) models, checked after a run.

The linear quarter and aircraft models hold for small motions about the static equilibrium with
the tyre in contact.  A run that leaves those limits still returns, with a
:class:`ModelLimitWarning` naming the limit and the value:

- the dynamic tyre load would pull the tyre: its force below minus the static tyre load (a real
  tyre would leave the ground, which these models cannot represent);
- the stroke exceeds the strut travel the description states (``EXTRA["limits"]["stroke_m"]``).
"""

from __future__ import annotations

import warnings

import numpy as np

from .aircraft.static import G, static_gear_loads  # G: standard gravity [m/s²] of the static loads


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
    result : sim.result.SimulationResult
        Runs of models whose description states no limits (``EXTRA["limits"]``) are not checked.
    """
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
