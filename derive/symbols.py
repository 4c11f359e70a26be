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


#: classes of a parameter default's source: from the seed thesis chapter, recomputed from
#: surviving seed figures, or chosen here (with the reason)
SOURCE_CLASSES = ("seed", "reconstructed", "assumed")
#: validation rules a parameter may declare (the runtime checks them at construction)
RULES = ("> 0", ">= 0", "finite", "0 <= x < 1", "0 or 1")


@dataclass(frozen=True)
class Parameter(Quantity):
    """A model parameter: a :class:`Quantity` with its default, source and validation rule.

    Parameters
    ----------
    name, unit, description : str
        See :class:`Quantity`.
    default : float
        Default value in SI units (a fixed number: overriding another parameter never changes it).
    source : str
        ``"<class>: <reason>"`` with class one of :data:`SOURCE_CLASSES`, e.g.
        ``"assumed: typical for a 9 t share on one gear"``.
    rule : str
        One of :data:`RULES`.
    table : str, optional
        Name of the 1-D table this entry belongs to (see :func:`table`).
    """

    default: float | None = None
    source: str = ""
    rule: str = "> 0"
    table: str | None = None

    def check(self) -> None:
        """Raise ValueError if the default, source or rule is missing or malformed."""
        if self.default is None:
            raise ValueError(f"parameter {self.name!r} declares no default")
        cls = self.source.split(":", 1)[0].strip()
        if cls not in SOURCE_CLASSES:
            raise ValueError(f"parameter {self.name!r}: source must start with one of {SOURCE_CLASSES} "
                             f"('assumed: reason'), got {self.source!r}")
        if self.rule not in RULES:
            raise ValueError(f"parameter {self.name!r}: rule must be one of {RULES}, got {self.rule!r}")

    def record(self) -> dict:
        """The metadata the exporter writes: name, unit, description, default, source, rule, table."""
        return {"name": self.name, "unit": self.unit, "description": self.description,
                "default": float(self.default), "source": self.source, "rule": self.rule, "table": self.table}


def param(name: str, unit: str, description: str, default: float | None = None, source: str = "",
          rule: str = "> 0") -> Parameter:
    """A model :class:`Parameter`.

    Parameters
    ----------
    name, unit, description : str
        See :class:`Quantity`.
    default : float, optional
        Default [SI]; required before export (a description may set it later with
        :meth:`Parameter.with_default`-style ``dataclasses.replace``).
    source : str
        ``"seed: ..."``, ``"reconstructed: ..."`` or ``"assumed: ..."``.
    rule : str
        Validation rule, one of :data:`RULES`.

    Returns
    -------
    Parameter

    Examples
    --------
    >>> param("k2", "N/m", "tyre stiffness", 1.0e6, "assumed: typical").default
    1000000.0
    """
    return Parameter(name, unit, description, None if default is None else float(default), source, rule)


def table(name: str, unit: str, description: str, defaults, source: str, rule: str = "finite") -> list[Parameter]:
    """A 1-D table parameter: entries ``<name>0 … <name>{N-1}`` that the runtime groups as one
    parameter ``name`` holding a tuple of N values.

    Parameters
    ----------
    name, unit, description : str
        Table name (e.g. ``"pin_s"``), unit of every entry, meaning.
    defaults : sequence of float
        Default entries [SI], N ≥ 2.
    source, rule : str
        As :func:`param`, for every entry.

    Returns
    -------
    list of Parameter
        One scalar symbol per entry, in order (the generated code sees scalars).
    """
    values = [float(v) for v in defaults]
    if len(values) < 2:
        raise ValueError(f"table {name!r} needs at least 2 entries, got {len(values)}")
    return [Parameter(f"{name}{k}", unit, f"{description} [{k}]", v, source, rule, name)
            for k, v in enumerate(values)]
