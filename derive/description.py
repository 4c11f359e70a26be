"""Declarative model descriptions: bodies, elements, blocks and named outputs."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import sympy as sp

from .symbols import Quantity


@dataclass(frozen=True)
class Output:
    """A named model output defined from the assembled symbols.

    Parameters
    ----------
    name : str
        Output name, e.g. ``"body_acceleration"``.
    unit : str
        SI unit.
    description : str
        Meaning.
    expr : callable
        ``expr(symbols) -> sympy.Expr`` where ``symbols`` maps every state, input, parameter,
        acceleration (``<q>_ddot``) and element output name to its expression.
    """

    name: str
    unit: str
    description: str
    expr: Callable[[dict], sp.Expr]


@dataclass(frozen=True)
class ModelDescription:
    """Everything the assembler needs to derive a model.

    Parameters
    ----------
    name : str
        Model (and generated module) name, e.g. ``"quarter_passive"``.
    title : str
        One-line description for docstrings.
    bodies : tuple of Body
        Bodies in coordinate order.
    elements : tuple of Element
        Springs, dampers, tyres, actuators ...
    blocks : tuple
        Signal blocks (controllers) composed with the plant: each has ``states()``,
        ``parameters()``, ``inputs()`` and ``substitutions()`` (input name → expression).
    outputs : tuple of Output
        Named outputs in order.
    integrator : str
        Default integration scheme in the runtime: ``"rk4"`` (fixed step; smooth, non-stiff
        models) or ``"cvodes"`` (adaptive BDF; stiff or switching models).
    """

    name: str
    title: str
    bodies: tuple
    elements: tuple
    blocks: tuple = ()
    outputs: tuple = ()
    integrator: str = "rk4"
    extra: dict = field(default_factory=dict)

    def parameters(self) -> list[Quantity]:
        """All parameters in a fixed order: body masses/inertias, then elements, then blocks."""
        seen: dict[str, Quantity] = {}
        for b in self.bodies:
            for _, inertia in b.coordinates():
                seen.setdefault(inertia.name, inertia)
        for e in (*self.elements, *self.blocks):
            for q in e.parameters():
                seen.setdefault(q.name, q)
        return list(seen.values())
