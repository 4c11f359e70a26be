"""Option objects of the gain and damping optimisers (docs/guide/active.md, "Options").

:func:`~sim.active.optimise.optimise_pid`, :func:`~sim.active.aircraft_pid.optimise_aircraft_pid`,
:func:`~sim.active.tuning.tune` and :func:`~sim.active.damping.optimise_damping` take three small
frozen objects, each validated when it is built, printable and reusable:

- :class:`DesignSpec`: what the design must achieve (objective, stroke and command limits,
  decay margin, damping floor, settling band, the objective's own settings);
- :class:`ShootingGrid`: the RK4 shooting grid of the NLP (run length, step, constraint nodes);
- :class:`~sim.numerics.options.SolverOptions`: IPOPT's settings (iterations, tolerance, log, C code).

::

    spec = DesignSpec(damping_floor=0.2, settle_window=None)
    optimise_pid("active", spec=spec, solver=SolverOptions(max_iter=200))
    optimise_pid("active", damping_floor=0.2, settle_window=None, max_iter=200)   # the same call

The flat keywords fill the objects; an object and one of its flat keywords together are an
``InputError`` naming both.  A field left at :data:`DEFAULT` takes the optimiser's default or that
of the model kind (the quarter gear's :data:`~sim.active.optimise.QUARTER_DESIGN` and
:data:`~sim.active.optimise.QUARTER_GRID`, the aircraft's :data:`~sim.active.aircraft_pid.AIRCRAFT_DESIGN`
and :data:`~sim.active.aircraft_pid.AIRCRAFT_GRID`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from ..errors import InputError, check_finite
from ..numerics.options import DEFAULT, Options, SolverOptions, _Default, given, option_objects, real, whole
from ..runway.psd import roughness_gd_n0
from .shooting import OBJECTIVES

__all__ = ["DEFAULT", "DesignSpec", "GainSpec", "GearLimits", "SolverOptions", "ShootingGrid", "PID_OBJECTIVES", "ROBUST",
           "call_options", "check_settle_window"]

#: objectives of the gain tuning: the shooting problem's, the stationary random-runway RMS, the damping floor
PID_OBJECTIVES = OBJECTIVES + ("h2", "damping")
#: objective name -> unit of its value
OBJECTIVE_UNITS = {"ise": "(m/s²)²·s", "rms": "m/s²", "peak": "m/s²", "weighted": "(m/s²)²·s", "wk": "m/s²",
                   "settling": "m²·s²", "h2": "m/s²", "damping": "- (minus the floor ζ)"}
#: combinations of several conditions' objectives
ROBUST = ("worst", "mean")


class GearLimits(Mapping):
    """A read-only gear name → bound mapping [m] (hashable and picklable, unlike a dict in a frozen object).

    Parameters
    ----------
    limits : Mapping of str to float
    """

    def __init__(self, limits):
        self._limits = {str(k): float(v) for k, v in limits.items()}

    def __getitem__(self, key):
        return self._limits[key]

    def __iter__(self):
        return iter(self._limits)

    def __len__(self) -> int:
        return len(self._limits)

    def __hash__(self) -> int:
        return hash(frozenset(self._limits.items()))

    def __repr__(self) -> str:
        return repr(self._limits)


def _stroke_limit(value):
    """A bound on |stroke| [m] (> 0), or a read-only gear name → bound mapping (:class:`GearLimits`)."""
    items = value.items() if isinstance(value, Mapping) else [("", value)]
    for gear, v in items:
        name = f"stroke_limit[{gear!r}]" if gear else "stroke_limit"
        if not check_finite(name, v, "m") > 0:
            raise InputError(f"{name} must be > 0 m (a bound on |stroke|), got {v!r}")
    if isinstance(value, Mapping):
        if not value:
            raise InputError("stroke_limit must be a bound [m] or a non-empty gear name -> bound mapping, got {}")
        return GearLimits(value)
    return float(value)


@dataclass(frozen=True)
class DesignSpec(Options):
    """What a tuned (or damped) gear must achieve, and how its objective is measured.

    Parameters
    ----------
    objective : str or DEFAULT
        One of :data:`PID_OBJECTIVES` (``"wk"``, ``"ise"``, ``"rms"``, ``"peak"``, ``"weighted"``,
        ``"settling"``, ``"h2"``, ``"damping"``; docs/guide/active.md).  :data:`DEFAULT` (or
        None): the model kind's (quarter gear ``"wk"``, aircraft and damping ``"ise"``).
    stroke_limit : float or Mapping of str to float
        Bound on |stroke| [m], > 0; for an aircraft one for every gear or gear name → bound.
        Default 0.15.
    stability_margin : float
        Decay-rate margin σ [1/s], >= 0: every eigenvalue of the linearised loop with Re <= −σ.
        Default 0.1.
    damping_floor : float, None or DEFAULT
        ζmin [-], 0 <= ζmin < 1: every closed-loop eigenvalue with damping ratio >= ζmin; None: no
        floor.  :data:`DEFAULT`: the model kind's (quarter 0.25, aircraft None).
    settle_window : float, None or DEFAULT
        Terminal band [s], > 0 (and < the run length): |z1| within 2 % of its peak over the last
        ``settle_window`` seconds; None: no band.  :data:`DEFAULT`: quarter 2 s, aircraft None.
    command_headroom : float or DEFAULT
        Bound on the unsaturated command relative to its limit, >= 1.  :data:`DEFAULT` (or None):
        quarter 2, aircraft 1.
    weight_displacement : float
        w_d >= 0 of the ``"weighted"`` objective [-].  Default 1.
    robust : {"worst", "mean"}
        Combination of several conditions' objectives.  Default ``"worst"``.
    roughness : str or float
        ISO 8608 class (``"A"`` .. ``"H"``) or Gd(n0) [m³] of the ``"h2"`` objective.  Default ``"C"``.
    speed : float, optional
        Ground speed [m/s], > 0, of the ``"h2"`` objective; None: the runway's.
    rms_spool : float, optional
        Spool budget [m], > 0: the stationary RMS of the spool position xv of the ``"h2"``
        objective's loop must be ≤ it (e.g. x_v,max / 3, the default budget of
        :func:`sim.active.bound.h2_bound`).  None (default): no budget.

    Examples
    --------
    >>> DesignSpec(damping_floor=0.2)
    DesignSpec(objective=DEFAULT, stroke_limit=0.15, stability_margin=0.1, damping_floor=0.2, settle_window=DEFAULT, \
command_headroom=DEFAULT, weight_displacement=1.0, robust='worst', roughness='C', speed=None, \
rms_spool=None)
    """

    objective: str | _Default = DEFAULT
    stroke_limit: float | Mapping = 0.15
    stability_margin: float = 0.1
    damping_floor: float | None | _Default = DEFAULT
    settle_window: float | None | _Default = DEFAULT
    command_headroom: float | _Default = DEFAULT
    weight_displacement: float = 1.0
    robust: str = "worst"
    roughness: str | float = "C"
    speed: float | None = None
    rms_spool: float | None = None

    def __post_init__(self):
        for name in ("objective", "command_headroom"):  # None: the model kind's default, as the flat keywords
            if getattr(self, name) is None:
                object.__setattr__(self, name, DEFAULT)
        if self.objective is not DEFAULT and self.objective not in PID_OBJECTIVES:
            raise InputError(f"unknown objective {self.objective!r}; expected one of {', '.join(PID_OBJECTIVES)}")
        object.__setattr__(self, "stroke_limit", _stroke_limit(self.stroke_limit))
        if not check_finite("stability_margin", self.stability_margin, "1/s") >= 0:
            raise InputError(f"stability_margin must be >= 0 1/s, got {self.stability_margin!r}")
        object.__setattr__(self, "stability_margin", float(self.stability_margin))
        z = self.damping_floor
        if z is not DEFAULT and z is not None and (isinstance(z, bool) or not isinstance(z, (int, float))
                                                   or not 0.0 <= z < 1.0):
            raise InputError(f"damping_floor must satisfy 0 <= damping_floor < 1 (or None: no floor), got {z!r}")
        w = self.settle_window
        if w is not DEFAULT and w is not None and not (real("settle_window", w, "> 0 s") > 0 and math.isfinite(w)):
            raise InputError(f"settle_window must be > 0 s and finite (or None: no band), got {w!r}")
        c = self.command_headroom
        if c is not DEFAULT and not check_finite("command_headroom", c, "-") >= 1:
            raise InputError(f"command_headroom must be >= 1 (a multiple of the command limit), got {c!r}")
        if not check_finite("weight_displacement", self.weight_displacement, "-") >= 0:
            raise InputError(f"weight_displacement must be >= 0, got {self.weight_displacement!r}")
        if self.robust not in ROBUST:
            raise InputError(f"robust must be one of {', '.join(ROBUST)}, got {self.robust!r}")
        roughness_gd_n0(self.roughness)
        if self.speed is not None and not (real("speed", self.speed, "> 0 m/s") > 0 and math.isfinite(self.speed)):
            raise InputError(f"speed must be > 0 m/s and finite (or None: the runway's), got {self.speed!r}")
        if self.rms_spool is not None and not check_finite("rms_spool", self.rms_spool, "m") > 0:
            raise InputError(f"rms_spool must be > 0 m (a spool budget), or None, got {self.rms_spool!r}")
        if self.rms_spool is not None and self.objective is not DEFAULT and self.objective != "h2":
            raise InputError(f"rms_spool (a stationary spool budget) applies to objective='h2', got {self.objective!r}")


#: scale choices of :class:`GainSpec` (besides a mapping of gain name → scale)
SCALES = ("passive", "ziegler_nichols")
#: start choices of :class:`GainSpec` (besides a mapping of gain name → value)
STARTS = ("auto", "ziegler_nichols", "search")


def _gain_map(name: str, value, rule) -> tuple:
    """A gain name → value mapping as a sorted tuple of pairs (hashable), each value checked by ``rule``."""
    if not isinstance(value, Mapping) or not value:
        raise InputError(f"{name} must be a non-empty mapping of gain name -> value, got {value!r}")
    out = []
    for k, v in value.items():
        rule(f"{name}[{k!r}]", v)
        out.append((str(k), v if isinstance(v, tuple) else float(v)))
    return tuple(sorted(out))


def _finite(name, v):
    check_finite(name, v, "model units")


def _positive(name, v):
    if not check_finite(name, v, "model units") > 0:
        raise InputError(f"{name} must be > 0 (a gain's scale), got {v!r}")


def _bound_pair(name, v):
    if not (isinstance(v, tuple) and len(v) == 2):
        raise InputError(f"{name} must be a (lower, upper) pair in model units (±inf for none), got {v!r}")
    lo, hi = (real(name, b, "a bound") for b in v)
    if not lo < hi or math.isnan(lo) or math.isnan(hi):
        raise InputError(f"{name} must satisfy lower < upper, got {v!r}")


@dataclass(frozen=True)
class GainSpec(Options):
    """Which gains a tuning moves, how they are scaled, where it starts and their bounds.

    Parameters
    ----------
    gains : tuple of str, optional
        The tuned gains; default Kp, Ki, Kd on the PID's signal and ``Ks_<key>`` on every further
        signal of the feedback (``("Kp", "Ks_st")``: a static gain vector; the others stay at their
        values, e.g. Ki = 0: no integral action).
    scales : {"passive", "ziegler_nichols"} or Mapping of str to float
        θ = K / scale.  ``"passive"`` (default): the gain that gives a command of the command limit at
        its signal's RMS in the passive run on the design runway (:mod:`sim.active.gains`);
        ``"ziegler_nichols"``: the Ziegler–Nichols gains (Kp, Ki, Kd only); a mapping gives some or
        all scales [model units] (the rest ``"passive"``).
    start : {"auto", "ziegler_nichols", "search"} or Mapping of str to float
        ``"auto"`` (default): the Ziegler–Nichols gains where the loop has an ultimate gain, else a
        stabilising start found on rays of the scales; a mapping gives the starting gains [model
        units] (the others at their values in the parameters, normally 0).
    bounds : Mapping of str to (float, float), optional
        Gain name → (lower, upper) [model units], ±inf for none.  Default: Kp, Ki, Kd ≥ 0, static
        gains of either sign.
    signed : bool
        Kp, Ki, Kd of either sign too (bounds ±inf unless ``bounds`` says otherwise).  Default False.

    Examples
    --------
    >>> GainSpec(gains=("Kp", "Kd"), signed=True)
    GainSpec(gains=('Kp', 'Kd'), scales='passive', start='auto', bounds=None, signed=True)
    """

    gains: tuple | None = None
    scales: str | Mapping = "passive"
    start: str | Mapping = "auto"
    bounds: Mapping | None = None
    signed: bool = False

    def __post_init__(self):
        if self.gains is not None:
            if isinstance(self.gains, str) or not all(isinstance(g, str) for g in self.gains) or not self.gains:
                raise InputError(f"gains must be a non-empty tuple of gain names, got {self.gains!r}")
            object.__setattr__(self, "gains", tuple(self.gains))
        if isinstance(self.scales, str):
            if self.scales not in SCALES:
                raise InputError(f"scales must be one of {', '.join(SCALES)} or a mapping, got {self.scales!r}")
        else:
            object.__setattr__(self, "scales", _gain_map("scales", self.scales, _positive))
        if isinstance(self.start, str):
            if self.start not in STARTS:
                raise InputError(f"start must be one of {', '.join(STARTS)} or a mapping, got {self.start!r}")
        else:
            object.__setattr__(self, "start", _gain_map("start", self.start, _finite))
        if self.bounds is not None:
            object.__setattr__(self, "bounds", _gain_map(
                "bounds", {k: tuple(v) if isinstance(v, (list, tuple)) else v for k, v in dict(self.bounds).items()},
                _bound_pair))
        if not isinstance(self.signed, bool):
            raise InputError(f"signed must be True or False, got {self.signed!r}")


@dataclass(frozen=True)
class ShootingGrid(Options):
    """The RK4 single-shooting grid of an optimisation's runs.

    Parameters
    ----------
    t_end : float
        Run length [s], > 0.  Default 10.
    h : float or DEFAULT
        RK4 step [s], > 0.  :data:`DEFAULT`: 1 ms for the quarter gear's PID, 0.5 ms for an
        aircraft and for the damping.
    block : int or DEFAULT
        RK4 steps between constraint nodes, a whole number >= 1.  :data:`DEFAULT`: 2 for the
        quarter gear's PID (nodes every 2 ms), 4 for an aircraft and for the damping.

    Examples
    --------
    >>> ShootingGrid(t_end=5.0, h=1e-3)
    ShootingGrid(t_end=5.0, h=0.001, block=DEFAULT)
    """

    t_end: float = 10.0
    h: float | _Default = DEFAULT
    block: int | _Default = DEFAULT

    def __post_init__(self):
        for name in ("t_end", "h"):
            v = getattr(self, name)
            if v is not DEFAULT:
                if not check_finite(name, v, "s") > 0:
                    raise InputError(f"{name} must be > 0 s, got {v!r}")
                object.__setattr__(self, name, float(v))
        if self.block is not DEFAULT:
            object.__setattr__(self, "block", whole("block", self.block, 1))


def check_settle_window(spec: DesignSpec, grid: ShootingGrid) -> None:
    """Refuse a settling band that does not fit in the run.

    Parameters
    ----------
    spec : DesignSpec
    grid : ShootingGrid

    Raises
    ------
    InputError
        ``0 < settle_window < t_end`` does not hold.
    """
    w = spec.settle_window
    if w is not DEFAULT and w is not None and not 0 < w < grid.t_end:
        raise InputError(f"settle_window must be > 0 s and < t_end = {grid.t_end:g} s, got {w!r}")


#: flat keywords of the optimisers whose None means "not given" (their signature default is None)
UNSET_NONE = ("objective", "command_headroom", "speed", "rms_spool")


def call_options(spec, grid, solver, flat: Mapping, fields: Mapping | None = None) -> tuple:
    """The (DesignSpec, ShootingGrid, SolverOptions) of an optimiser call from its objects and flat keywords.

    Parameters
    ----------
    spec, grid, solver : DesignSpec, ShootingGrid, SolverOptions or None
        The objects the caller passed (None: not given).
    flat : Mapping of str to object
        Every flat keyword of the call as received (:data:`DEFAULT`, or None for
        :data:`UNSET_NONE`, where not given).
    fields : Mapping of str to str, optional
        Keyword name → field name where they differ (``{"margin": "stability_margin"}``).

    Returns
    -------
    (DesignSpec, ShootingGrid, SolverOptions)

    Raises
    ------
    InputError
        An object of the wrong class, a bad value, or an object and one of its flat keywords together.
    """
    return option_objects(((DesignSpec, spec, "spec"), (ShootingGrid, grid, "grid"), (SolverOptions, solver, "solver")),
                          given(flat, UNSET_NONE), fields)
