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

_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")
_UNIT_TEXT = re.compile(r"^[A-Za-z0-9_*/^ .()+-]*$")


@lru_cache(maxsize=1)
def _registry() -> pint.UnitRegistry:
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
    text = unit.replace("·", "*").replace("⋅", "*").strip()
    if text in ("", "1", "-"):
        return 1.0, {}
    if not _UNIT_TEXT.match(text):
        raise UnitError(f"malformed unit {unit!r}")
    ureg = _registry()
    try:
        units = ureg.parse_units(text)
    except pint.UndefinedUnitError as exc:
        raise UnitError(f"unknown unit {exc.unit_names if isinstance(exc.unit_names, str) else exc.unit_names[0]!r} "
                        f"in {unit!r}") from None
    except Exception as exc:  # pint's parser raises several types for malformed text
        raise UnitError(f"malformed unit {unit!r} ({exc})") from None
    q = ureg.Quantity(1.0, units).to_base_units()
    return float(q.magnitude), {k: int(v) for k, v in q.dimensionality.items()}


_SI = {"mass": "kg", "length": "m", "time": "s", "inertia": "kg*m^2", "stiffness": "N/m", "damping": "N*s/m",
       "stiffness/length": "N/m^2", "stiffness/area": "N/m^3",
       "force": "N", "pressure": "Pa", "area": "m^2", "volume": "m^3", "density": "kg/m^3", "velocity": "m/s",
       "dimensionless": "1"}


def _dimension_name(dim: dict[str, int]) -> str:
    names = [n for n, d in DIMENSIONS.items() if d == dim]
    if names:
        return f"{names[0]} [{_SI[names[0]]}]"
    si = {"[mass]": "kg", "[length]": "m", "[time]": "s"}
    return "[" + " ".join(f"{si.get(k, k)}^{v}" for k, v in sorted(dim.items())) + "]"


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
        raise UnitError(f"{entry}: inconsistent unit in {value!r}: expected {_dimension_name(expected)}, "
                        f"found {_dimension_name(dim)}")
    return float(m.group(1)) * factor


def _unit_of_header(field: str) -> str | None:
    """The unit in brackets or parentheses at the end of a header field, or None."""
    f = field.strip()
    for open_, close in (("[", "]"), ("(", ")")):
        if f.endswith(close) and open_ in f:
            return f[f.rindex(open_) + 1:-1].strip()
    return None


def header_scale(field: str, dimension: str, entry: str) -> float:
    """Factor to SI of the unit a CSV header field declares (``"load [kN]"`` → 1000.0 for a force).

    Parameters
    ----------
    field : str
        The header field, e.g. ``"stroke [mm]"`` or ``"pin area (cm^2)"``; without a unit in
        brackets or parentheses it is taken as SI (factor 1).
    dimension : str
        Expected dimension, a key of :data:`DIMENSIONS`.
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
    if dim != DIMENSIONS[dimension]:
        raise UnitError(f"{entry}: header field {field.strip()!r}: expected {_dimension_name(DIMENSIONS[dimension])}, "
                        f"found {_dimension_name(dim)}")
    return factor
