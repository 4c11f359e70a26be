"""Responses of multi-gear aircraft runs: passenger accelerations at fuselage stations, gear loads."""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from .static import static_gear_loads


def station_acceleration(result, x: float, y: float = 0.0) -> np.ndarray:
    """Vertical acceleration at a fuselage station, a_z = z1'' + (x − x_cg) θ'' − (y − y_cg) φ''.

    Parameters
    ----------
    result : SimulationResult
        A run of an aircraft model.
    x, y : float
        Station position [m] in the aircraft frame (x forward, y to the right).

    Returns
    -------
    numpy.ndarray, shape (n,)
        a_z [m/s²] on the result's time grid.
    """
    prm = result.params
    a = result.outputs["body_acceleration"] + (x - prm.x_cg) * result.outputs["pitch_acceleration"]
    if "roll_acceleration" in result.outputs:
        a = a - (y - prm.y_cg) * result.outputs["roll_acceleration"]
    return a


def station_accelerations(result, stations=None) -> dict[str, np.ndarray]:
    """a_z [m/s²] at the model's fuselage stations (cockpit, CG, aft cabin by default).

    Parameters
    ----------
    result : SimulationResult
    stations : sequence of (name, x, y), optional
        Default: the parameter class's ``STATIONS``.

    Returns
    -------
    dict of str to numpy.ndarray
    """
    stations = type(result.params).STATIONS if stations is None else stations
    if not stations:
        raise InputError(f"model {result.model.alias!r} declares no fuselage stations; pass stations=")
    return {name: station_acceleration(result, x, y) for name, x, y in stations}


def gear_loads(result, include_static: bool = True) -> dict[str, np.ndarray]:
    """Vertical load of every gear on the airframe [N]: the strut force (+ the static load).

    Parameters
    ----------
    result : SimulationResult
        A run of a linear aircraft model (dynamic forces about static equilibrium).
    include_static : bool
        Add the static gear load from the moment balance (total load), else dynamic only.

    Returns
    -------
    dict of str to numpy.ndarray
        Gear name → load [N] on the time grid.
    """
    static = static_gear_loads(result.params) if include_static else {}
    return {g: result.outputs[f"strut_force_{g}"] + static.get(g, 0.0) for g in type(result.params).gear_names()}
