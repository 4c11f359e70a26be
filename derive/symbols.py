"""Named, documented symbols: parameters, coordinates, inputs and internal states.

Every symbol is a real SymPy ``Symbol`` created by name, so two descriptions that use the same
name share the same symbol and tests can rebuild them with ``sympy.Symbol(name, real=True)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


def sym(name: str) -> sp.Symbol:
    """The real SymPy symbol called ``name``.

    Parameters
    ----------
    name : str
        Symbol name, e.g. ``"m1"``.

    Returns
    -------
    sympy.Symbol
        ``sympy.Symbol(name, real=True)``.
    """
    return sp.Symbol(name, real=True)


@dataclass(frozen=True)
class Quantity:
    """A named scalar with a unit and a description (parameter, input, state or output).

    Parameters
    ----------
    name : str
        Identifier used in generated code and in the runtime (e.g. ``"k1"``).
    unit : str
        SI unit, e.g. ``"N/m"``.
    description : str
        Human-readable meaning.
    """

    name: str
    unit: str
    description: str

    @property
    def symbol(self) -> sp.Symbol:
        """The SymPy symbol of this quantity."""
        return sym(self.name)


def param(name: str, unit: str, description: str) -> Quantity:
    """Shorthand for a parameter :class:`Quantity`.

    Parameters
    ----------
    name, unit, description : str
        See :class:`Quantity`.

    Returns
    -------
    Quantity
    """
    return Quantity(name, unit, description)
