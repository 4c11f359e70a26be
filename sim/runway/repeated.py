"""Repeated 1-cosine bumps (docs/theory/runway.md): ``count`` identical bumps at a fixed pitch."""

from __future__ import annotations

import math
from dataclasses import dataclass


from ..errors import InputError
from . import _validate as v
from .base import RunwayInput


@dataclass(frozen=True)
class RepeatedBumps(RunwayInput):
    """``count`` 1-cosine bumps of height h and length L, one every ``spacing`` metres.

    Bump i (i = 0 .. count−1) starts at t_i = t0 + i·spacing/V and is
    y = (h/2)(1 − cos(2πV(t − t_i)/L)) for t_i ≤ t ≤ t_i + L/V; the runway is level between
    bumps.  ``spacing == length`` gives a continuous wave of ``count`` periods.  y and ẏ are
    continuous everywhere (ẏ = 0 at each bump's ends).

    Parameters
    ----------
    height : float
        Bump height h [m], > 0. Default 0.06 m.
    length : float
        Bump length L [m], > 0. Default 44 m.
    count : int
        Number of bumps, >= 1. Default 3.
    spacing : float, optional
        Distance [m] from the start of one bump to the start of the next, >= length.
        Default: ``2 × length`` (one bump length of level runway between bumps).
    speed : float
        Ground speed V [m/s], > 0. Default 55 m/s.
    start : float
        Time t0 [s] the tyre reaches the first bump, >= 0. Default 0.5 s.

    Examples
    --------
    >>> r = RepeatedBumps(height=0.06, length=44.0, count=2, spacing=88.0, speed=55.0, start=0.5)
    >>> y, _ = r.sample([0.9, 1.7, 2.5])   # crest of bump 1, level, crest of bump 2
    >>> [round(float(a), 4) for a in y]
    [0.06, 0.0, 0.06]
    """

    height: float = 0.06
    length: float = 44.0
    count: int = 3
    spacing: float | None = None
    speed: float = 55.0
    start: float = 0.5

    def __post_init__(self):
        v.positive("bump", "height", self.height, "m")
        v.positive("bump", "length", self.length, "m")
        v.count("repeated bumps", "count", self.count)
        v.positive("bump", "speed", self.speed, "m/s")
        v.nonnegative("bump", "start", self.start, "s")
        if self.spacing is not None:
            s = v.positive("bump", "spacing", self.spacing, "m")
            if s < self.length:
                raise InputError(
                    f"bump spacing must be >= bump length {self.length:g} m (start to start), got {s!r}"
                )

    @property
    def pitch(self) -> float:
        """Start-to-start distance [m] of successive bumps."""
        return float(self.spacing) if self.spacing is not None else 2.0 * float(self.length)

    @property
    def end_time(self) -> float:
        """Time [s] the tyre leaves the last bump."""
        return self.start + ((self.count - 1) * self.pitch + self.length) / self.speed

    def profile(self, t, ops):
        h, V = self.height, self.speed
        omega = 2.0 * math.pi * V / self.length
        period = self.pitch / V
        tau = t - self.start
        k = ops.floor(tau / period)
        loc = tau - k * period
        on = ops.logical_and(ops.logical_and(tau >= 0, k <= self.count - 1), loc <= self.length / V)
        y = ops.where(on, 0.5 * h * (1 - ops.cos(omega * loc)), 0)
        yd = ops.where(on, 0.5 * h * omega * ops.sin(omega * loc), 0)
        return y, yd

    def breakpoints(self):
        out = []
        for i in range(self.count):
            t0 = self.start + i * self.pitch / self.speed
            for b in (t0, t0 + self.length / self.speed):
                if not out or abs(b - out[-1]) > 1e-12:
                    out.append(float(b))
        return tuple(out)

    def label(self) -> str:
        return (
            f"{self.count} x {self.height:g} m x {self.length:g} m bumps every {self.pitch:g} m "
            f"at {self.speed:g} m/s"
        )
