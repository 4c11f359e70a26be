"""The 1-cosine runway bump (docs/theory/runway.md, seed Eq. 3.21)."""

from __future__ import annotations

import math
from dataclasses import dataclass


from . import _validate as v
from .base import RunwayInput


@dataclass(frozen=True)
class Bump(RunwayInput):
    """A single 1-cosine bump crossed at constant speed.

    y(t) = (h/2)(1 − cos(2πV(t − t0)/L)) for t0 ≤ t ≤ t0 + L/V, else 0; ẏ analytic.

    Parameters
    ----------
    height : float
        Bump height h [m], > 0. Default 0.06 m (passive study; the active study uses 0.10 m).
    length : float
        Bump length L [m], > 0. Default 44 m.
    speed : float
        Ground speed V [m/s], > 0. Default 55 m/s.
    start : float
        Time t0 [s] at which the tyre reaches the bump, >= 0. Default 0.5 s.

    Examples
    --------
    >>> b = Bump()
    >>> y, yd = b.sample([0.0, 0.9, 1.3])
    >>> round(float(y[1]), 6)
    0.06
    """

    height: float = 0.06
    length: float = 44.0
    speed: float = 55.0
    start: float = 0.5

    def __post_init__(self):
        for name, unit in (("height", "m"), ("length", "m"), ("speed", "m/s")):
            object.__setattr__(self, name, v.positive("bump", name, getattr(self, name), unit))
        object.__setattr__(self, "start", v.nonnegative("bump", "start", self.start, "s"))

    @property
    def duration(self) -> float:
        """Time [s] the tyre spends on the bump, L / V."""
        return self.length / self.speed

    def profile(self, t, ops):
        h, length, speed, t0 = self.height, self.length, self.speed, self.start
        omega = 2.0 * math.pi * speed / length
        tau = t - t0
        on = ops.logical_and(tau >= 0, tau <= length / speed)
        y = ops.where(on, 0.5 * h * (1 - ops.cos(omega * tau)), 0)
        yd = ops.where(on, 0.5 * h * omega * ops.sin(omega * tau), 0)
        return y, yd

    def breakpoints(self):
        return (self.start, self.start + self.duration)

    def label(self) -> str:
        return f"{self.height:g} m x {self.length:g} m bump at {self.speed:g} m/s"
