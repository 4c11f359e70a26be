"""Superposition of runway inputs (e.g. a bump on a random runway)."""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError
from .base import RunwayInput


@dataclass(frozen=True)
class Superposition(RunwayInput):
    """The sum of several runway inputs: y = Σ y_i, ẏ = Σ ẏ_i.

    Parameters
    ----------
    inputs : tuple of RunwayInput
        At least one input.

    Examples
    --------
    >>> from sim.runway import Bump, Step
    >>> s = Superposition((Bump(), Step(start=3.0)))
    >>> len(s.breakpoints())
    4
    """

    inputs: tuple

    def __post_init__(self):
        items = tuple(self.inputs)
        if not items or not all(isinstance(i, RunwayInput) for i in items):
            raise InputError(f"superposition needs one or more RunwayInput objects, got {self.inputs!r}")
        object.__setattr__(self, "inputs", items)

    def expr(self, t):
        return _total(i.expr(t) for i in self.inputs)

    def elevation_on_grid(self, t):
        """The sum of the components' NumPy paths (see :meth:`RunwayInput.elevation_on_grid`)."""
        return _total(i.elevation_on_grid(t) for i in self.inputs)

    def sample(self, t):
        """The sum of the components' samples (see :meth:`RunwayInput.sample`)."""
        return _total(i.sample(t) for i in self.inputs)

    def breakpoints(self):
        return tuple(sorted({b for i in self.inputs for b in i.breakpoints()}))

    def check_covers(self, t_end: float) -> None:
        """Check every component (see :meth:`RunwayInput.check_covers`)."""
        for i in self.inputs:
            i.check_covers(t_end)

    def label(self) -> str:
        return " + ".join(i.label() for i in self.inputs)


def _total(pairs):
    """The sum of (elevation, rate) pairs, in the order given (CasADi expressions or arrays)."""
    pairs = iter(pairs)
    y, yd = next(pairs)
    for a, b in pairs:
        y, yd = y + a, yd + b
    return y, yd
