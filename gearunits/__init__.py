"""The one unit handling of the project (pint): descriptions, TOML files, CSV headers, records.

Both ``derive`` (descriptions, TOML, the dimension check of derived equations) and ``sim`` (runway
profiles, pin and tyre tables, records) read units through this package; it imports pint and
nothing of the project, so either layer may use it.

A numeric field is either a bare number (taken as SI) or a string ``"<number> <unit>"``
(``8800``, ``"8800 kg"``, ``"0.35 m"``, ``"324.6 kN/m"``) whose unit must have the dimension the
field expects; :func:`header_scale` reads the unit of a CSV header field (``"stroke [mm]"``).
Units are parsed by pint (its own unit grammar: products, quotients and powers of prefixed units,
``kg*m^2``, ``N·s/m``, ``kN/m``, ``m**3``; it does not evaluate the text); the number is read
separately and never evaluated.  Angles (``rad``, ``deg``) are dimensionless.
"""

from __future__ import annotations

import re
from fractions import Fraction
from functools import lru_cache

import pint

#: dimension (pint dimensionality of base dimensions) of the named dimensions used by descriptions
DIMENSIONS: dict[str, dict[str, int]] = {
    "mass": {"[mass]": 1},
    "length": {"[length]": 1},
    "time": {"[time]": 1},
    "inertia": {"[mass]": 1, "[length]": 2},
    "stiffness": {"[mass]": 1, "[time]": -2},
    "stiffness/length": {"[mass]": 1, "[length]": -1, "[time]": -2},
    "stiffness/area": {"[mass]": 1, "[length]": -2, "[time]": -2},
    "damping": {"[mass]": 1, "[time]": -1},
    "force": {"[mass]": 1, "[length]": 1, "[time]": -2},
    "pressure": {"[mass]": 1, "[length]": -1, "[time]": -2},
    "area": {"[length]": 2},
    "volume": {"[length]": 3},
    "density": {"[mass]": 1, "[length]": -3},
    "velocity": {"[length]": 1, "[time]": -1},
    "dimensionless": {},
}

#: largest magnitude of any physical quantity in SI units that a description or a run may hold (the
#: largest bundled default is 1e8): beyond it the value is no physical gear (a 1e300 kg aircraft) and
#: the arithmetic overflows.  ``derive`` refuses such defaults, ``sim`` such parameter values.
MAX_MAGNITUDE = 1e15

_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")
_UNIT_TEXT = re.compile(r"^[A-Za-z0-9_*/^ .()+-]*$")
_TOKEN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


@lru_cache(maxsize=1)
def _registry() -> pint.UnitRegistry:
    return pint.UnitRegistry()


@lru_cache(maxsize=1)
def _abstract_registry() -> pint.UnitRegistry:
    """A registry of its own for the abstract units :func:`dimension` defines (the shared one stays pint's)."""
    return pint.UnitRegistry()


class UnitError(ValueError):
    """A quantity whose unit is unknown, malformed or of the wrong dimension."""


def parse_unit(unit: str) -> tuple[float, dict[str, int]]:
    """Factor to SI and dimension of a unit expression.

    Parameters
    ----------
    unit : str
        E.g. ``"kN/m"``, ``"N*s/m"``, ``"kg m^2"``; ``""``, ``"1"`` and ``"-"`` are dimensionless.

    Returns
    -------
    (float, dict)
        SI factor and the dimension as {base dimension: exponent} (``{"[mass]": 1, ...}``).

    Raises
    ------
    UnitError
        On an unknown unit or a malformed expression.
    """
    q = _base_quantity(unit)
    if q is None:
        return 1.0, {}
    return float(q.magnitude), {k: int(v) for k, v in q.dimensionality.items()}


def _base_quantity(unit: str, abstract=()):
    """One ``unit`` in SI base units (a pint Quantity), or None for a dimensionless ``""``, ``"1"``, ``"-"``.

    ``abstract`` names units that are a base dimension of their own (see :func:`dimension`).
    """
    text = unit.replace("·", "*").replace("⋅", "*").strip()
    if text in ("", "1", "-"):
        return None
    if not _UNIT_TEXT.match(text):
        raise UnitError(f"malformed unit {unit!r}")
    used = sorted({t for t in _TOKEN.findall(text) if t in set(abstract)})
    ureg = _abstract_registry() if used else _registry()
    for name in used:
        if f"abstract_{name}" not in ureg:
            ureg.define(f"abstract_{name} = [{name}]")
    if used:
        text = _TOKEN.sub(lambda m: f"abstract_{m.group(0)}" if m.group(0) in used else m.group(0), text)
    try:
        units = ureg.parse_units(text)
    except pint.UndefinedUnitError as exc:
        names = exc.unit_names if isinstance(exc.unit_names, str) else exc.unit_names[0]
        raise UnitError(f"unknown unit {names!r} in {unit!r}") from None
    except Exception as exc:  # pint's parser raises several types for malformed text
        raise UnitError(f"malformed unit {unit!r} ({exc})") from None
    return ureg.Quantity(1.0, units).to_base_units()


_SI = {"mass": "kg", "length": "m", "time": "s", "inertia": "kg*m^2", "stiffness": "N/m", "damping": "N*s/m",
       "stiffness/length": "N/m^2", "stiffness/area": "N/m^3",
       "force": "N", "pressure": "Pa", "area": "m^2", "volume": "m^3", "density": "kg/m^3", "velocity": "m/s",
       "dimensionless": "1"}


def dimension_name(dim: dict) -> str:
    """Readable name of a dimension: ``"force [N]"``, or its base exponents ``"[kg m^4 s^-2]"``.

    Parameters
    ----------
    dim : dict
        {base dimension: exponent} (int, Fraction or any printable exponent), as :func:`dimension`.

    Returns
    -------
    str
    """
    dim = {k: v for k, v in dim.items() if v != 0}
    names = [n for n, d in DIMENSIONS.items() if d == dim]
    if names:
        return f"{names[0]} [{_SI[names[0]]}]"
    si = {"[mass]": "kg", "[length]": "m", "[time]": "s"}
    order = {"[mass]": 0, "[length]": 1, "[time]": 2}
    terms = [si.get(k, k.strip("[]")) + ("" if v == 1 else f"^{v}")
             for k, v in sorted(dim.items(), key=lambda kv: (order.get(kv[0], 3), kv[0]))]
    return "[" + " ".join(terms) + "]"


def dimension(unit: str, abstract=()) -> dict[str, Fraction]:
    """Dimension of a unit expression, with exact (rational) exponents.

    Parameters
    ----------
    unit : str
        E.g. ``"N*s/m"``, ``"m^3/(s*Pa^0.5)"``; ``""``, ``"1"`` and ``"-"`` are dimensionless.
    abstract : sequence of str
        Unit names that stand for a dimension of their own (a placeholder such as a controller's
        measured-signal unit ``"ym"``), instead of what pint would read them as (``ym`` is the
        yoctometre to pint).

    Returns
    -------
    dict of str to Fraction
        {base dimension: exponent}, e.g. ``{"[mass]": 1, "[time]": -1}``; an abstract name ``ym``
        is the base dimension ``"[ym]"``.

    Raises
    ------
    UnitError
        On an unknown unit or a malformed expression.
    """
    q = _base_quantity(unit, abstract)
    if q is None:
        return {}
    return {k: Fraction(v).limit_denominator(1000) for k, v in q.dimensionality.items() if v != 0}


def quantity(value, dimension: str, entry: str) -> float:
    """The SI value of a TOML field.

    Parameters
    ----------
    value : int, float or str
        A bare number (SI) or ``"<number> <unit>"``.
    dimension : str
        Expected dimension, a key of :data:`DIMENSIONS` (e.g. ``"stiffness"``).
    entry : str
        Dotted name of the field for messages (``"gear.nose.strut.k"``).

    Returns
    -------
    float
        Value in SI units.

    Raises
    ------
    UnitError
        Non-numeric value, unknown unit, or a unit of another dimension (the message names
        ``entry``, the expected and the found dimension).
    """
    expected = DIMENSIONS[dimension]
    if isinstance(value, bool):
        raise UnitError(f"{entry}: expected a number or a '<number> <unit>' string of {dimension}, got {value!r}")
    if isinstance(value, (int, float)):
        return float(value)
    if not isinstance(value, str):
        raise UnitError(f"{entry}: expected a number or a '<number> <unit>' string of {dimension}, "
                        f"got {type(value).__name__}")
    m = _NUMBER.match(value)
    if not m:
        raise UnitError(f"{entry}: cannot read {value!r} as '<number> <unit>'")
    try:
        factor, dim = parse_unit(m.group(2))
    except UnitError as exc:
        raise UnitError(f"{entry}: {exc}") from None
    if dim != expected:
        raise UnitError(f"{entry}: inconsistent unit in {value!r}: expected {dimension_name(expected)}, "
                        f"found {dimension_name(dim)}")
    return float(m.group(1)) * factor


def _unit_of_header(field: str) -> str | None:
    """The unit in brackets or parentheses at the end of a header field, or None."""
    f = field.strip()
    for open_, close in (("[", "]"), ("(", ")")):
        if f.endswith(close) and open_ in f:
            return f[f.rindex(open_) + 1:-1].strip()
    return None


def header_scale(field: str, dimension: str | None, entry: str) -> float:
    """Factor to SI of the unit a CSV header field declares (``"load [kN]"`` → 1000.0 for a force).

    Parameters
    ----------
    field : str
        The header field, e.g. ``"stroke [mm]"`` or ``"pin area (cm^2)"``; without a unit in
        brackets or parentheses it is taken as SI (factor 1).
    dimension : str or None
        Expected dimension, a key of :data:`DIMENSIONS`; None: any (the unit is only converted).
    entry : str
        Where the field is, for messages (``"pin.csv, line 1"``).

    Returns
    -------
    float
        The factor that converts the column's values to SI.

    Raises
    ------
    UnitError
        An unknown or malformed unit, or one of another dimension (naming ``entry``, the field,
        the expected and the found dimension).

    Examples
    --------
    >>> header_scale("stroke [mm]", "length", "pin.csv")
    0.001
    >>> header_scale("load [kN]", "force", "tyre.csv")
    1000.0
    """
    unit = _unit_of_header(field)
    if unit is None:
        return 1.0
    try:
        factor, dim = parse_unit(unit)
    except UnitError as exc:
        raise UnitError(f"{entry}: header field {field.strip()!r}: {exc}") from None
    if dimension is not None and dim != DIMENSIONS[dimension]:
        raise UnitError(f"{entry}: header field {field.strip()!r}: expected {dimension_name(DIMENSIONS[dimension])}, "
                        f"found {dimension_name(dim)}")
    return factor
