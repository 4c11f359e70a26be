"""Responses of multi-gear aircraft runs: passenger accelerations at fuselage stations, gear loads."""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from ..core.static_loads import static_gear_loads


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


def aircraft_figures(result) -> dict[str, float]:
    """The aircraft's own figures of a run, units in the key names.

    CG heave (displacement, acceleration), pitch (and roll) angle and angular acceleration
    peaks and RMS; at every fuselage station the vertical acceleration's peak, RMS and ISO 2631-1
    Wk-weighted RMS; per gear the peak total load (static + dynamic, for the small-motion models),
    the peak dynamic load and the peak stroke.  RMS values are over the whole run.

    Parameters
    ----------
    result : SimulationResult
        A run of an aircraft model.

    Returns
    -------
    dict of str to float
        E.g. ``peak_cg_heave_m``, ``rms_pitch_acceleration_rad_s2``,
        ``station_cockpit_weighted_rms_acceleration_m_s2``, ``gear_main_peak_total_load_n``.
    """
    from ..core import metrics as M
    from ..core.comfort import weighted_rms

    t, s, o = result.t, result.states, result.outputs
    z1 = s["z1"] - s["z1"][0]
    out = {"peak_cg_heave_m": M.peak(z1), "rms_cg_heave_m": M.rms(t, z1),
           "peak_cg_acceleration_m_s2": M.peak(o["body_acceleration"]),
           "rms_cg_acceleration_m_s2": M.rms(t, o["body_acceleration"])}
    for angle, acc in (("pitch", "pitch_acceleration"), ("roll", "roll_acceleration")):
        coord = {"pitch": "theta", "roll": "phi"}[angle]
        if coord in s:
            a = s[coord] - s[coord][0]
            out.update({f"peak_{angle}_rad": M.peak(a), f"rms_{angle}_rad": M.rms(t, a),
                        f"peak_{angle}_acceleration_rad_s2": M.peak(o[acc]),
                        f"rms_{angle}_acceleration_rad_s2": M.rms(t, o[acc])})
    for name, a in station_accelerations(result).items():
        out.update({f"station_{name}_peak_acceleration_m_s2": M.peak(a),
                    f"station_{name}_rms_acceleration_m_s2": M.rms(t, a),
                    f"station_{name}_weighted_rms_acceleration_m_s2": weighted_rms(t, a)})
    oleo = result.model.oleo_aircraft
    total = {g: result.outputs[f"strut_force_{g}"] for g in type(result.params).gear_names()} if oleo else \
        gear_loads(result, include_static=True)
    dynamic = gear_loads(result, include_static=False) if not oleo else \
        {g: v - v[0] for g, v in total.items()}
    for g in type(result.params).gear_names():
        stroke = o[f"stroke_{g}"] - o[f"stroke_{g}"][0]
        out.update({f"gear_{g}_peak_total_load_n": float(np.max(np.abs(total[g]))),
                    f"gear_{g}_peak_dynamic_load_n": M.peak(dynamic[g]),
                    f"gear_{g}_peak_stroke_m": M.peak(stroke)})
    return out
