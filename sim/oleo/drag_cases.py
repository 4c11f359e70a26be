"""Spin-up and spring-back landing cases (CS 25.479, 14 CFR 25.479 alike): the drag loads of a level landing.

CS 25.479(a) asks for the level landing at the limit descent velocity with the wheel spin-up and
spring-back loads at forward speeds from VL1 to 1.25·VL2, where VL1 is VS0 (TAS) at the landing
weight in standard sea-level conditions and VL2 VS0 (TAS) at the landing weight and altitudes on a
hot day 41 °F (22.8 K) above standard.  Each case here is a drop test of a gear with drag loads
(:func:`sim.oleo.drop.drop_test` with ``forward_speed``) at the limit sink speed 3.05 m/s, the
design landing mass and lift = weight:

==================  ==============  ==========================================================
case                forward speed   source
==================  ==============  ==========================================================
spin_up_VL1         VL1             CS 25.479(a): the lowest forward speed
spin_up_1.25VL2     1.25·VL2        CS 25.479(a): the highest forward speed
==================  ==============  ==========================================================

By default VL1 = the gear's ``V_fwd`` (45 m/s, its stated source) and VL2 = VL1·√(T_hot/T_std) at sea
level (the same EAS on a day 22.8 K hotter: TAS ∝ √T at equal pressure), i.e. 46.8 m/s.  Each case
reports its drag/vertical combinations — the spin-up peak (aft) and the spring-back peak (forward) with
the vertical load at the same instant — and the static case of CS 25.479(d)(1) is reported beside
them: the limit landing's largest vertical load with a drag component of 25 % of it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError, check_finite
from .spin_up import drag_names, forward_speed_value

#: ISA sea-level temperature [K] and the hot day of CS 25.479(a): 41 °F = 22.78 K above standard
T_STANDARD, HOT_DAY_DELTA = 288.15, 41.0 * 5.0 / 9.0
#: CS 25.479(d)(1): the static drag component, a fraction of the largest vertical load
STATIC_DRAG_FRACTION = 0.25


@dataclass(frozen=True)
class LandingSpeeds:
    """The forward speeds of the spin-up cases: VL1 and VL2 [m/s] (CS 25.479(a)).

    Parameters
    ----------
    vl1 : float, optional
        VS0 (TAS) at landing weight, standard sea level; default the gear's ``V_fwd``.
    vl2 : float, optional
        VS0 (TAS) at landing weight on the hot day; default VL1·√((T_std + 22.8 K)/T_std) (sea level).
    """

    vl1: float | None = None
    vl2: float | None = None

    def resolve(self, default_vl1: float) -> tuple[float, float]:
        """(VL1, VL2) [m/s] with the defaults filled in, checked > 0 and VL2 ≥ VL1."""
        vl1 = forward_speed_value(default_vl1 if self.vl1 is None else self.vl1)
        vl2 = vl1 * math.sqrt((T_STANDARD + HOT_DAY_DELTA) / T_STANDARD) if self.vl2 is None else \
            forward_speed_value(self.vl2)
        if vl2 < vl1:
            raise InputError(f"VL2 must be >= VL1 (the hot day's true airspeed), got VL1 = {vl1!r}, VL2 = {vl2!r} m/s")
        return vl1, vl2


@dataclass(frozen=True)
class SpinUpCase:
    """One spin-up/spring-back case: a forward speed at the limit sink speed and the landing weight.

    Parameters
    ----------
    name : str
    forward_speed : float
        V [m/s].
    sink_speed : float
        [m/s] (default 3.05, the limit descent velocity of CS 25.473).
    regulation : str
    """

    name: str
    forward_speed: float
    sink_speed: float = 3.05
    regulation: str = "CS 25.479(a)"

    def __post_init__(self):
        forward_speed_value(self.forward_speed)
        v = check_finite(f"case {self.name!r} sink_speed", self.sink_speed, "m/s")
        if not v > 0:
            raise InputError(f"case {self.name!r}: sink_speed must be > 0 m/s, got {v!r}")


def spin_up_cases(vl1: float, vl2: float) -> tuple[SpinUpCase, SpinUpCase]:
    """The two cases at VL1 and 1.25·VL2.

    Parameters
    ----------
    vl1, vl2 : float
        VL1 and VL2 [m/s].

    Returns
    -------
    tuple of SpinUpCase
    """
    return (SpinUpCase("spin_up_VL1", vl1, regulation="CS 25.479(a): VL1, the lowest forward speed"),
            SpinUpCase("spin_up_1.25VL2", 1.25 * vl2, regulation="CS 25.479(a): 1.25 VL2, the highest forward speed"))


@dataclass(frozen=True)
class SpinUpResult:
    """One spin-up case run: its drop test and drag/vertical combinations.

    Attributes
    ----------
    case : SpinUpCase
    mass : float
        Mass per gear [kg].
    drop : DropResult
        With ``drop.drag`` (:class:`~sim.oleo.spin_up.DragLoads`).
    """

    case: SpinUpCase
    mass: float
    drop: object

    def combinations(self) -> list[dict]:
        """The drag/vertical combinations: spin-up (aft) and spring-back (forward) with their vertical loads."""
        d = self.drop.drag
        out = [{"condition": "spin-up", "time_s": d.spin_up_drag_time, "drag_n": d.spin_up_drag,
                "vertical_n": d.spin_up_vertical, "drag_over_vertical": d.spin_up_drag / d.spin_up_vertical}]
        if d.spring_back_drag is not None:
            out.append({"condition": "spring-back", "time_s": d.spring_back_time, "drag_n": -d.spring_back_drag,
                        "vertical_n": d.spring_back_vertical,
                        "drag_over_vertical": -d.spring_back_drag / d.spring_back_vertical})
        return out

    def figures(self) -> dict:
        """Every figure of the case (JSON-ready; drag aft positive, so spring-back is negative)."""
        return {"case": self.case.name, "regulation": self.case.regulation, "forward_speed_m_s": self.case.forward_speed,
                "sink_speed_m_s": self.case.sink_speed, "mass_kg": self.mass, **self.drop.drag.figures(),
                "peak_tyre_force_n": self.drop.peak_tyre_force, "combinations": self.combinations()}


def static_drag_case(vertical: float) -> dict:
    """CS 25.479(d)(1): the largest vertical load with a drag component of 25 % of it.

    Parameters
    ----------
    vertical : float
        The largest vertical load [N].

    Returns
    -------
    dict
        ``condition``, ``vertical_n``, ``drag_n`` and ``drag_over_vertical``.
    """
    return {"condition": "CS 25.479(d)(1) static", "vertical_n": vertical, "drag_n": STATIC_DRAG_FRACTION * vertical,
            "drag_over_vertical": STATIC_DRAG_FRACTION}


def run_spin_up_cases(model, base, mass: float, lift_ratio: float, speeds: LandingSpeeds | None, t_end: float,
                      dt: float) -> tuple:
    """The spin-up cases of a gear with drag loads (:class:`SpinUpResult` per case).

    Parameters
    ----------
    model : Model
        A gear with drag loads.
    base : ParameterGroup
        The gear.
    mass : float
        Design landing mass per gear [kg].
    lift_ratio : float
    speeds : LandingSpeeds, optional
        VL1, VL2 (default :class:`LandingSpeeds`: VL1 the gear's forward speed).
    t_end, dt : float
        Each drop test's run length and output interval [s].

    Returns
    -------
    tuple of SpinUpResult
    """
    from .drop import drop_test

    speeds = LandingSpeeds() if speeds is None else speeds
    if not isinstance(speeds, LandingSpeeds):
        raise InputError(f"speeds must be a LandingSpeeds, got {type(speeds).__name__}")
    vl1, vl2 = speeds.resolve(getattr(base, drag_names(model)["speed"]))
    out = []
    for c in spin_up_cases(vl1, vl2):
        r = drop_test(model, base.replace(m1=mass), sink_speed=c.sink_speed, lift_ratio=lift_ratio,
                      forward_speed=c.forward_speed, t_end=t_end, dt=dt)
        out.append(SpinUpResult(c, mass, r))
    return tuple(out)
