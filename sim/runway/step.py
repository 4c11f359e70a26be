"""Steps and ramps of given rise length (docs/theory/runway.md).

A mathematically sharp step cannot be integrated (ẏ would be a Dirac impulse), so every step
here rises over a given length ``Lr`` [m], crossed at speed V in ``Lr / V`` seconds:

* :class:`Step` — 1-cosine rise, y = (h/2)(1 − cos(π ξ)), ξ = V (t − t0) / Lr ∈ [0, 1]; y and ẏ
  are continuous (ẏ = 0 at both ends), so adaptive integrators take it without restarts.
  ``shape="linear"`` gives a linear rise instead (ẏ jumps at both ends; breakpoints listed).
* :class:`Ramp` — a linear rise of height h over a given length (a graded section), then level;
  ẏ = h V / L on the ramp and 0 elsewhere (ẏ jumps at the breakpoints).

Heights may be negative (a step or ramp down); they must be non-zero and finite.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


from ..errors import InputError
from . import _validate as v
from .base import RunwayInput

_SHAPES = ("cosine", "linear")


def _rise(t, h, length, speed, start, shape, ops):
    xi = speed * (t - start) / length
    rate = speed / length
    inside = ops.logical_and(xi >= 0, xi <= 1)
    if shape == "cosine":
        y_in = 0.5 * h * (1 - ops.cos(math.pi * xi))
        yd_in = 0.5 * h * math.pi * rate * ops.sin(math.pi * xi)
    else:
        y_in = h * xi
        yd_in = h * rate
    y = ops.where(xi < 0, 0, ops.where(xi > 1, h, y_in))
    yd = ops.where(inside, yd_in, 0)
    return y, yd


@dataclass(frozen=True)
class Step(RunwayInput):
    """A step of height h reached over a rise length Lr (1-cosine rise by default).

    Parameters
    ----------
    height : float
        Step height h [m], non-zero (negative: step down). Default 0.05 m.
    rise_length : float
        Distance Lr [m] over which the step rises, > 0. Default 1 m.
    speed : float
        Ground speed V [m/s], > 0. Default 55 m/s.
    start : float
        Time t0 [s] the tyre reaches the foot of the step, >= 0. Default 0.5 s.
    shape : {"cosine", "linear"}
        Rise shape. ``"cosine"`` (default) keeps ẏ continuous.

    Examples
    --------
    >>> s = Step(height=0.05, rise_length=1.1, speed=55.0, start=0.5)
    >>> y, yd = s.sample([0.0, 0.51, 1.0])
    >>> [round(float(a), 4) for a in y]
    [0.0, 0.025, 0.05]
    """

    height: float = 0.05
    rise_length: float = 1.0
    speed: float = 55.0
    start: float = 0.5
    shape: str = "cosine"

    def __post_init__(self):
        v.nonzero("step", "height", self.height, "m")
        v.positive("step", "rise_length", self.rise_length, "m")
        v.positive("step", "speed", self.speed, "m/s")
        v.nonnegative("step", "start", self.start, "s")
        if self.shape not in _SHAPES:
            raise InputError(f"step shape must be one of {_SHAPES}, got {self.shape!r}")

    @property
    def rise_time(self) -> float:
        """Time [s] to cross the rise, Lr / V."""
        return self.rise_length / self.speed

    def profile(self, t, ops):
        return _rise(t, self.height, self.rise_length, self.speed, self.start, self.shape, ops)

    def breakpoints(self):
        return (float(self.start), float(self.start + self.rise_time))

    def label(self) -> str:
        return f"{self.height:g} m step over {self.rise_length:g} m ({self.shape}) at {self.speed:g} m/s"


@dataclass(frozen=True)
class Ramp(RunwayInput):
    """A linear ramp: the elevation changes by h over a length L, then stays level.

    Parameters
    ----------
    height : float
        Elevation change h [m] over the ramp, non-zero (negative: downhill). Default 0.05 m.
    length : float
        Ramp length L [m], > 0 (grade = h / L). Default 10 m.
    speed : float
        Ground speed V [m/s], > 0. Default 55 m/s.
    start : float
        Time t0 [s] the tyre reaches the foot of the ramp, >= 0. Default 0.5 s.

    Examples
    --------
    >>> r = Ramp(height=0.1, length=11.0, speed=55.0, start=0.0)
    >>> y, yd = r.sample([0.1])
    >>> round(float(y[0]), 4), round(float(yd[0]), 4)
    (0.05, 0.5)
    """

    height: float = 0.05
    length: float = 10.0
    speed: float = 55.0
    start: float = 0.5

    def __post_init__(self):
        v.nonzero("ramp", "height", self.height, "m")
        v.positive("ramp", "length", self.length, "m")
        v.positive("ramp", "speed", self.speed, "m/s")
        v.nonnegative("ramp", "start", self.start, "s")

    @property
    def grade(self) -> float:
        """Slope h / L [m/m]."""
        return self.height / self.length

    @property
    def duration(self) -> float:
        """Time [s] on the ramp, L / V."""
        return self.length / self.speed

    def profile(self, t, ops):
        return _rise(t, self.height, self.length, self.speed, self.start, "linear", ops)

    def breakpoints(self):
        return (float(self.start), float(self.start + self.duration))

    def label(self) -> str:
        return f"{self.height:g} m ramp over {self.length:g} m at {self.speed:g} m/s"
