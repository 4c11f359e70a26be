"""Option objects of the metering-pin optimisation: its specification and its grid.

:class:`PinSpec` (sink speed, stroke limit, area bounds, smoothness, curvature weight, knots) and
:class:`PinGrid` (horizon, step), small frozen dataclasses validated when built (the machinery and
the solver's :class:`~sim.numerics.options.SolverOptions` are :mod:`sim.numerics.options`)::

    from sim.oleo.pin.options import PinGrid, PinSpec
    from sim.numerics.options import SolverOptions
    spec = PinSpec(sink_speed=3.66, stroke_limit=0.9, knots=12)
    optimise_pin("nonlinear", spec=spec, grid=PinGrid(horizon=0.5), solver=SolverOptions(max_iter=500))

The optimiser also takes every field as a flat keyword (``optimise_pin(sink_speed=3.66, ...)``),
which fills the object; giving an object and one of its flat keywords is an ``InputError``
naming both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ...errors import InputError
from ...numerics.options import DEFAULT, Options, SolverOptions, real, whole  # noqa: F401  (SolverOptions: re-exported)

#: most knots the pin optimiser takes: the NLP grows with the knots (one decision variable each)
MAX_KNOTS = 200


@dataclass(frozen=True)
class PinSpec(Options):
    """What a metering pin must do, and the shape it may take (:func:`sim.oleo.pin.optimise_pin`).

    Parameters
    ----------
    sink_speed : float, optional
        Single drop test: v0 [m/s], > 0; None: 3.05 (not with landing cases).
    stroke_limit : float, optional
        Single drop test: allowed max stroke as a fraction of s_max, in (0, 1]; None: 0.95 (not
        with landing cases, whose limits are their ``CaseLimits``).
    area_bounds : (float, float)
        Bounds (lo, hi), 0 < lo < hi, on the net orifice area relative to the baseline Ao [-].
        Default (0.05, 3.0).
    smoothness : float
        Bound > 0 on |second difference| of the net area between knots, relative to Ao [-].  Default 0.25.
    curvature_weight : float
        Weight w >= 0 of the curvature penalty Σ(Δ²a/Ao)² [-].  Default 0.1.
    knots : int, optional
        Number of pin-table knots, a whole number in [3, :data:`MAX_KNOTS`], uniform over
        [0, s_max]; None: the base gear's own table.

    Examples
    --------
    >>> PinSpec(stroke_limit=0.9, knots=12)
    PinSpec(sink_speed=None, stroke_limit=0.9, area_bounds=(0.05, 3.0), smoothness=0.25, curvature_weight=0.1, knots=12)
    """

    sink_speed: float | None = None
    stroke_limit: float | None = None
    area_bounds: tuple = (0.05, 3.0)
    smoothness: float = 0.25
    curvature_weight: float = 0.1
    knots: int | None = None

    def __post_init__(self):
        if self.sink_speed is not None:
            v = real("sink_speed", self.sink_speed, "> 0 m/s")
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"sink_speed must be > 0 m/s and finite, got {self.sink_speed!r}")
            object.__setattr__(self, "sink_speed", v)
        if self.stroke_limit is not None:
            lim = real("stroke_limit", self.stroke_limit, "in (0, 1] (fraction of s_max)")
            if not 0 < lim <= 1:
                raise InputError(f"stroke_limit must be in (0, 1] (fraction of s_max), got {self.stroke_limit!r}")
            object.__setattr__(self, "stroke_limit", lim)
        rule = "0 < lo < hi (fractions of Ao)"
        b = self.area_bounds
        if isinstance(b, (str, bytes)) or not hasattr(b, "__len__") or len(b) != 2:
            raise InputError(f"area_bounds must be a pair (lo, hi) with {rule}, got {b!r}")
        lo, hi = (real("area_bounds", v, rule) for v in b)
        if not 0 < lo < hi:
            raise InputError(f"area_bounds must satisfy {rule}, got {b!r}")
        object.__setattr__(self, "area_bounds", (lo, hi))
        if not real("smoothness", self.smoothness, "> 0 (fraction of Ao)") > 0:
            raise InputError(f"smoothness must be > 0 (fraction of Ao), got {self.smoothness!r}")
        w = real("curvature_weight", self.curvature_weight, ">= 0")
        if not (w >= 0 and math.isfinite(w)):
            raise InputError(f"curvature_weight must be >= 0 and finite, got {self.curvature_weight!r}")
        object.__setattr__(self, "smoothness", float(self.smoothness))
        object.__setattr__(self, "curvature_weight", w)
        if self.knots is not None:
            object.__setattr__(self, "knots", whole("knots", self.knots, 3, MAX_KNOTS))


@dataclass(frozen=True)
class PinGrid(Options):
    """The RK4 discretisation of the drop test inside the pin NLP.

    Parameters
    ----------
    horizon : float
        Shooting horizon [s], > 0 and a whole number of steps; it must cover the compression
        stroke (checked on the optimum).  Default 0.4.
    step : float
        RK4 step [s], 0 < step < horizon.  Default 5e-4.

    Examples
    --------
    >>> PinGrid(horizon=0.5).n_steps
    1000
    """

    horizon: float = 0.4
    step: float = 5e-4

    def __post_init__(self):
        horizon = real("horizon", self.horizon, "> 0 s")
        step = real("step", self.step, "> 0 s")
        if not (0 < step < horizon) or not math.isfinite(horizon):
            raise InputError(f"need 0 < step < horizon [s], got step = {self.step!r} s, horizon = {self.horizon!r} s")
        n = int(round(horizon / step))
        if abs(n * step - horizon) > 1e-9 * horizon:
            raise InputError(f"horizon must be a whole number of RK4 steps, got {self.horizon!r} s / {self.step!r} s")
        object.__setattr__(self, "horizon", horizon)
        object.__setattr__(self, "step", step)

    @property
    def n_steps(self) -> int:
        """RK4 steps over the horizon."""
        return int(round(self.horizon / self.step))
