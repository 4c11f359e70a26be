"""Numbers with units in TOML descriptions: ``8800``, ``"8800 kg"``, ``"0.35 m"``, ``"324.6 kN/m"``.

A numeric field is either a bare number (taken as SI) or a string ``"<number> <unit>"`` whose
unit must have the dimension the field expects.  Units are parsed by pint (its own unit grammar:
products, quotients and powers of prefixed units, ``kg*m^2``, ``N·s/m``, ``kN/m``, ``m**3``; it
does not evaluate the text); the number is read separately and never evaluated.  Angles
(``rad``, ``deg``) are dimensionless.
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
