"""Parameter sets of the multi-gear aircraft models (SPEC §3.6).

The bundled ``pitch`` (heave + pitch, nose gear + lumped mains) and ``full`` (heave + pitch +
roll, nose + left + right mains) models describe a Fokker 50-class twin turboprop; every value
is *assumed* (documented in ``derive/models/aircraft/{pitch,full}.toml``, which the generated
modules record and a test compares with these defaults).  They are chosen so that each main gear
carries the quarter model's sprung mass statically (8800 kg; :func:`~sim.aircraft.static.static_gear_loads`):
m1 = 19 800 kg, wheelbase 9.72 m, CG 1.08 m ahead of the main axles → nose 2200 kg, mains
2 × 8800 kg.  Positions are in the aircraft frame, x forward from the main axles, y to the right.

Parameter names: ``m1``, ``I_pitch`` (, ``I_roll``), ``x_cg`` (, ``y_cg``); per gear g: strut
``k1_g``, ``c1_g``, unsprung mass ``m2_g``, tyre ``k2_g``, ``c2_g``, position ``xg_g`` (, ``yg_g``).
A model derived from a user TOML gets a parameter class built from its recorded defaults
(:func:`params_class_for`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import ClassVar

from ..errors import ParameterError
from ..params import ParameterGroup, spec
from .static import static_gear_loads

_FOKKER = "assumed: Fokker 50 class (derive/models/aircraft/*.toml)"
_QUARTER = "SPEC §3.1 quarter-model default (each main gear is the quarter gear)"
_LUMPED = "SPEC §3.1 quarter-model default x 2 (two main gears lumped)"
_NOSE = "assumed: quarter strut scaled to the 2200 kg nose share (same frequency, zeta1 = 0.35)"


@dataclass(frozen=True)
class AircraftParams(ParameterGroup):
    """Base of aircraft parameter sets: lists the gears and checks that they carry the aircraft.

    Class attributes ``GEARS`` ((name, strut kind) pairs), ``ROLL`` (model has roll),
    ``STATIONS`` ((name, x, y) fuselage stations [m]) and ``REFERENCE_GEAR``.
    """

    GEARS: ClassVar[tuple] = ()
    ROLL: ClassVar[bool] = False
    STATIONS: ClassVar[tuple] = ()
    REFERENCE_GEAR: ClassVar[str] = ""

    def validate(self) -> None:
        """Every static gear load must be positive (CG inside the gear polygon)."""
        for name, load in static_gear_loads(self).items():
            if not load > 0:
                pos = f"x_cg = {self.x_cg:g} m" + (f", y_cg = {self.y_cg:g} m" if self.ROLL else "")
                raise ParameterError(f"gear {name!r} would carry a static load of {load:.6g} N (must be > 0 N): "
                                     f"the CG ({pos}) is outside the gear polygon")

    @classmethod
    def gear_names(cls) -> tuple[str, ...]:
        """Gear names in model order."""
        return tuple(n for n, _ in cls.GEARS)


@dataclass(frozen=True)
class PitchParams(AircraftParams):
    """Pitch-plane aircraft (4 DOF: z1, theta, z2_nose, z2_main), Fokker 50 class (assumed).

    Parameters
    ----------
    m1 [kg], I_pitch [kg·m²], x_cg [m]
        Body mass 19 800, pitch inertia 4.1e5, CG 1.08 m ahead of the main axles.
    m2_nose, k1_nose, c1_nose, k2_nose, c2_nose, xg_nose
        Nose gear: 90 kg, 81 144.65 N/m, 9352.75 N·s/m, 5e5 N/m, 1446.4 N·s/m, at 9.72 m.
    m2_main, k1_main, c1_main, k2_main, c2_main, xg_main
        Lumped main gears (two quarter gears): 520 kg, 649 157.2 N/m, 74 822 N·s/m, 2e6 N/m,
        7423.2 N·s/m, at 0 m.
    """

    GEARS: ClassVar[tuple] = (("nose", "LinearStrut"), ("main", "LinearStrut"))
    STATIONS: ClassVar[tuple] = (("cockpit", 11.5, 0.0), ("cg", 1.08, 0.0), ("aft_cabin", -6.0, 0.0))
    REFERENCE_GEAR: ClassVar[str] = "main"

    m1: float = spec(19800.0, "kg", "sprung mass (aircraft body)", _FOKKER + ", about the maximum landing weight")
    I_pitch: float = spec(4.1e5, "kg*m^2", "pitch inertia about the CG", _FOKKER + ", Roskam R_y = 0.36")
    x_cg: float = spec(1.08, "m", "CG position, forward of the main axles", _FOKKER + ", nose share 1/9",
                       rule="finite")
    m2_nose: float = spec(90.0, "kg", "nose unsprung mass", "assumed")
    k1_nose: float = spec(81144.65, "N/m", "nose strut stiffness", _NOSE)
    c1_nose: float = spec(9352.75, "N*s/m", "nose strut damping", _NOSE)
    k2_nose: float = spec(5.0e5, "N/m", "nose tyre stiffness", "assumed")
    c2_nose: float = spec(1446.4, "N*s/m", "nose tyre damping", "assumed: zeta2 = 0.10 as SPEC §3.1")
    xg_nose: float = spec(9.72, "m", "nose axle position", _FOKKER + ", wheelbase 9.70 m rounded", rule="finite")
    m2_main: float = spec(520.0, "kg", "lumped main unsprung mass", _LUMPED)
    k1_main: float = spec(649157.2, "N/m", "lumped main strut stiffness", _LUMPED)
    c1_main: float = spec(74822.0, "N*s/m", "lumped main strut damping", _LUMPED)
    k2_main: float = spec(2.0e6, "N/m", "lumped main tyre stiffness", _LUMPED)
    c2_main: float = spec(7423.2, "N*s/m", "lumped main tyre damping", _LUMPED)
    xg_main: float = spec(0.0, "m", "main axle position (frame origin)", _FOKKER, rule="finite")


@dataclass(frozen=True)
class FullParams(AircraftParams):
    """Full aircraft (6 DOF: z1, theta, phi, z2_nose, z2_left, z2_right), Fokker 50 class (assumed).

    Parameters
    ----------
    m1 [kg], I_pitch, I_roll [kg·m²], x_cg, y_cg [m]
        19 800, 4.1e5, 2.4e5, CG 1.08 m ahead of the main axles on the centreline.
    nose gear
        As :class:`PitchParams`, at (9.72, 0) m.
    left, right gears
        The quarter gear of SPEC §3.1 each (260 kg, 324 578.6 N/m, 37 411 N·s/m, 1e6 N/m,
        3711.6 N·s/m) at (0, ∓3.6) m (track 7.20 m).
    """

    GEARS: ClassVar[tuple] = (("nose", "LinearStrut"), ("left", "LinearStrut"), ("right", "LinearStrut"))
    ROLL: ClassVar[bool] = True
    STATIONS: ClassVar[tuple] = PitchParams.STATIONS
    REFERENCE_GEAR: ClassVar[str] = "left"

    m1: float = spec(19800.0, "kg", "sprung mass (aircraft body)", _FOKKER + ", about the maximum landing weight")
    I_pitch: float = spec(4.1e5, "kg*m^2", "pitch inertia about the CG", _FOKKER + ", Roskam R_y = 0.36")
    I_roll: float = spec(2.4e5, "kg*m^2", "roll inertia about the CG", _FOKKER + ", Roskam R_x = 0.24")
    x_cg: float = spec(1.08, "m", "CG position, forward of the main axles", _FOKKER + ", nose share 1/9",
                       rule="finite")
    y_cg: float = spec(0.0, "m", "CG position, to the right", _FOKKER + ", centreline", rule="finite")
    m2_nose: float = spec(90.0, "kg", "nose unsprung mass", "assumed")
    k1_nose: float = spec(81144.65, "N/m", "nose strut stiffness", _NOSE)
    c1_nose: float = spec(9352.75, "N*s/m", "nose strut damping", _NOSE)
    k2_nose: float = spec(5.0e5, "N/m", "nose tyre stiffness", "assumed")
    c2_nose: float = spec(1446.4, "N*s/m", "nose tyre damping", "assumed: zeta2 = 0.10 as SPEC §3.1")
    xg_nose: float = spec(9.72, "m", "nose axle position", _FOKKER + ", wheelbase 9.70 m rounded", rule="finite")
    yg_nose: float = spec(0.0, "m", "nose axle lateral position", _FOKKER, rule="finite")
    m2_left: float = spec(260.0, "kg", "left main unsprung mass", _QUARTER)
    k1_left: float = spec(324578.6, "N/m", "left main strut stiffness", _QUARTER)
    c1_left: float = spec(37411.0, "N*s/m", "left main strut damping", _QUARTER)
    k2_left: float = spec(1.0e6, "N/m", "left main tyre stiffness", _QUARTER)
    c2_left: float = spec(3711.6, "N*s/m", "left main tyre damping", _QUARTER)
    xg_left: float = spec(0.0, "m", "left main axle position (frame origin)", _FOKKER, rule="finite")
    yg_left: float = spec(-3.6, "m", "left main axle lateral position", _FOKKER + ", track 7.20 m", rule="finite")
    m2_right: float = spec(260.0, "kg", "right main unsprung mass", _QUARTER)
    k1_right: float = spec(324578.6, "N/m", "right main strut stiffness", _QUARTER)
    c1_right: float = spec(37411.0, "N*s/m", "right main strut damping", _QUARTER)
    k2_right: float = spec(1.0e6, "N/m", "right main tyre stiffness", _QUARTER)
    c2_right: float = spec(3711.6, "N*s/m", "right main tyre damping", _QUARTER)
    xg_right: float = spec(0.0, "m", "right main axle position (frame origin)", _FOKKER, rule="finite")
    yg_right: float = spec(3.6, "m", "right main axle lateral position", _FOKKER + ", track 7.20 m",
                           rule="finite")


def _rule(name: str) -> str:
    if name.startswith(("x_", "y_", "xg_", "yg_", "w_bd_", "w_bv_", "w_st_", "w_sv_")):
        return "finite"
    if name.startswith(("Kp_", "Ki_", "Kd_")) or name == "lam":  # lam = 0: no wing lift (taxi)
        return ">= 0"
    return "> 0"


def params_class_for(module) -> type[AircraftParams]:
    """A parameter class for a generated aircraft module, from the defaults its description recorded.

    Parameters
    ----------
    module : module
        Generated module whose ``EXTRA["aircraft"]`` holds ``defaults``, ``gears``, ``roll``,
        ``stations`` and ``reference_gear``.

    Returns
    -------
    type
        An :class:`AircraftParams` subclass with one validated field per model parameter.

    Raises
    ------
    ParameterError
        If the module is not an aircraft model.
    """
    info = getattr(module, "EXTRA", {}).get("aircraft")
    if info is None:
        raise ParameterError(f"model {module.NAME!r} records no aircraft defaults; pass params_class=")
    units = {n: (u, d) for n, u, d in module.PARAMETERS}
    cls_fields = [(n, float, spec(info["defaults"][n], units[n][0], units[n][1], f"description of {module.NAME}",
                                  rule=_rule(n)))
                  for n, _, _ in module.PARAMETERS]
    cls = dataclasses.make_dataclass(f"{module.NAME}_params", cls_fields, bases=(AircraftParams,), frozen=True)
    cls.GEARS = tuple((g["name"], g["strut"]) for g in info["gears"])
    cls.ROLL = bool(info["roll"])
    cls.STATIONS = tuple((s["name"], s["x"], s["y"]) for s in info["stations"])
    cls.REFERENCE_GEAR = info["reference_gear"]
    cls.__doc__ = f"Parameters of {module.NAME} (defaults from its description)."
    return cls


def _bundled_class(generated: str, doc: str) -> type[AircraftParams]:
    from ..loader import load_module

    cls = params_class_for(load_module(generated))
    cls.__doc__ = doc
    return cls


#: active pitch-plane aircraft (derive/models/aircraft/pitch_active.toml): the pitch aircraft with a
#: servo-hydraulic series jack and a PID per gear (gains Kp_<g>, Ki_<g>, Kd_<g>, default 0 = passive)
PitchActiveParams = _bundled_class(
    "aircraft_pitch_active",
    """Active pitch-plane aircraft: :class:`PitchParams` + a servo jack and PID per gear (defaults from
    ``derive/models/aircraft/pitch_active.toml``; jack area Aj_<g> and valve width w_v_<g> scaled from the
    quarter gear by the gear's static load, ms_<g> the static mass share, shared hydraulic supply of SPEC
    §3.3; gains Kp_<g>, Ki_<g>, Kd_<g> default 0, i.e. the passive aircraft; feedback weights w_bd_<g> ...
    select each gear's measured signal at its attachment point).""")
