"""A runway profile shifted in time (the same runway reaching a later gear)."""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError
from .base import RunwayInput


@dataclass(frozen=True)
class Delayed(RunwayInput):
    """``inner`` seen ``delay`` seconds later: y(t) = inner.y(t − delay).

    Parameters
    ----------
    inner : RunwayInput
        The undelayed profile.
    delay : float
        Delay [s], >= 0.
    """

    inner: RunwayInput
    delay: float

    def __post_init__(self):
        if not (self.delay >= 0.0 and self.delay < float("inf")):
            raise InputError(f"delay must be >= 0 s and finite, got {self.delay!r}")

    def expr(self, t):
        return self.inner.expr(t - self.delay)

    def breakpoints(self):
        return tuple(b + self.delay for b in self.inner.breakpoints())

    def check_covers(self, t_end: float) -> None:
        """Check that the undelayed profile reaches ``t_end − delay`` [s]."""
        self.inner.check_covers(t_end - self.delay)

    def label(self) -> str:
        return f"{self.inner.label()} delayed {self.delay:.3f} s"
