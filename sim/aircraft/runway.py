"""The runway under every tyre: the same profile reaching each gear with its own delay (docs/guide/aircraft.md).

The profile given is the one under the foremost gear; gear g meets it
``delay_g = (x_front − x_g) / V`` later (V the ground speed).  For a model with roll, the
left and right tracks can be the same profile (``tracks="same"``) or independent seeded
realisations of a random runway (``tracks="independent"``): every distinct lateral gear position
gets its own realisation with seed ``seed + k`` (k = 0, 1, ... in gear order), so a nose gear on
the centreline rides a third track.  No lateral correlation between tracks is modelled.
"""

from __future__ import annotations

import dataclasses

from ..errors import InputError
from ..runway import RandomRunway, RunwayInput


class GearRunways(dict):
    """Ground-input name (``y_<gear>``) → :class:`~sim.runway.RunwayInput`, with a legend label."""

    def __init__(self, mapping, label: str):
        super().__init__(mapping)
        self._label = label

    def label(self) -> str:
        """Short description for legends and report titles."""
        return self._label


def _speed(runway, speed):
    if speed is None:
        speed = getattr(runway, "speed", None)
    if isinstance(speed, bool) or not isinstance(speed, (int, float)) or not (0 < speed < float("inf")):
        raise InputError(f"the ground speed must be > 0 m/s and finite (needed for the gear delays), got {speed!r}; "
                         "pass speed= for a runway without one")
    return float(speed)


def gear_delays(params, speed: float) -> dict[str, float]:
    """Delay [s] with which each gear meets a runway feature after the foremost gear.

    Parameters
    ----------
    params : AircraftParams
    speed : float
        Ground speed V [m/s].

    Returns
    -------
    dict of str to float
        Gear name → (x_front − x_g) / V, in gear order.
    """
    speed = _speed(None, speed)
    xs = {n: getattr(params, f"xg_{n}") for n in type(params).gear_names()}
    front = max(xs.values())
    return {n: (front - x) / speed for n, x in xs.items()}


def gear_runways(params, runway: RunwayInput, *, speed: float | None = None, tracks: str = "same") -> GearRunways:
    """The ``runway=`` mapping of :func:`sim.simulate` for an aircraft model.

    Parameters
    ----------
    params : AircraftParams
        The aircraft's parameters (gear positions).
    runway : RunwayInput
        Profile under the foremost gear (bump, random runway, measured profile ...).
    speed : float, optional
        Ground speed [m/s]; default ``runway.speed``.
    tracks : {"same", "independent"}
        Left/right tracks: the same profile, or independent seeded realisations (needs a
        :class:`~sim.runway.RandomRunway`; one per distinct lateral gear position).

    Returns
    -------
    GearRunways
        ``{"y_<gear>": profile delayed by the gear's delay}``.

    Raises
    ------
    InputError
        Unknown ``tracks``, independent tracks of a non-random runway, or no speed.
    """
    if not isinstance(runway, RunwayInput):
        raise InputError(f"runway must be a RunwayInput, got {type(runway).__name__}")
    if tracks not in ("same", "independent"):
        raise InputError(f"tracks must be 'same' or 'independent', got {tracks!r}")
    cls = type(params)
    delays = gear_delays(params, _speed(runway, speed))
    profiles = {n: runway for n in delays}
    if tracks == "independent":
        if not isinstance(runway, RandomRunway):
            raise InputError(f"independent tracks need a RandomRunway (one seeded realisation per track), got "
                             f"{type(runway).__name__}")
        if cls.ROLL:
            lateral = []
            for n in delays:
                y = round(getattr(params, f"yg_{n}"), 9)
                if y not in lateral:
                    lateral.append(y)
                profiles[n] = dataclasses.replace(runway, seed=runway.seed + lateral.index(y))
    out = {f"y_{n}": (profiles[n] if delays[n] == 0 else profiles[n].delayed(delays[n])) for n in delays}
    span = max(delays.values())
    return GearRunways(out, f"{runway.label()}, {tracks} tracks, gears delayed up to {span:.3f} s")
