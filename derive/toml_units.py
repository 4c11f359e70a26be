"""Numbers with units in TOML descriptions: ``8800``, ``"8800 kg"``, ``"0.35 m"``, ``"324.6 kN/m"``.

A numeric field is either a bare number (taken as SI) or a string ``"<number> <unit>"`` whose
unit must have the dimension the field expects.  Units are products and quotients of the
prefixed symbols below with integer powers (``kg*m^2``, ``N·s/m``, ``kN/m``, ``m**3``); the
dimension is a vector of exponents of (mass, length, time).  Angles (``rad``, ``deg``) are
dimensionless.
"""

from __future__ import annotations

import math
import re

#: dimension vectors (M, L, T) of the named dimensions used by descriptions
DIMENSIONS: dict[str, tuple[int, int, int]] = {
    "mass": (1, 0, 0),
    "length": (0, 1, 0),
    "time": (0, 0, 1),
    "inertia": (1, 2, 0),
    "stiffness": (1, 0, -2),
    "damping": (1, 0, -1),
    "force": (1, 1, -2),
    "pressure": (1, -1, -2),
    "area": (0, 2, 0),
    "volume": (0, 3, 0),
    "density": (1, -3, 0),
    "velocity": (0, 1, -1),
    "dimensionless": (0, 0, 0),
}

#: unit symbol -> (factor to SI, dimension)
_BASE: dict[str, tuple[float, tuple[int, int, int]]] = {
    "kg": (1.0, (1, 0, 0)), "g": (1e-3, (1, 0, 0)), "t": (1e3, (1, 0, 0)),
    "m": (1.0, (0, 1, 0)), "mm": (1e-3, (0, 1, 0)), "cm": (1e-2, (0, 1, 0)), "km": (1e3, (0, 1, 0)),
    "s": (1.0, (0, 0, 1)), "ms": (1e-3, (0, 0, 1)),
    "N": (1.0, (1, 1, -2)), "kN": (1e3, (1, 1, -2)), "MN": (1e6, (1, 1, -2)),
    "Pa": (1.0, (1, -1, -2)), "kPa": (1e3, (1, -1, -2)), "MPa": (1e6, (1, -1, -2)),
    "bar": (1e5, (1, -1, -2)),
    "rad": (1.0, (0, 0, 0)), "deg": (math.pi / 180, (0, 0, 0)), "1": (1.0, (0, 0, 0)), "-": (1.0, (0, 0, 0)),
}

_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")
_FACTOR = re.compile(r"^([A-Za-z]+|1|-)(?:(?:\^|\*\*)([-+]?\d+))?$")


class UnitError(ValueError):
    """A quantity whose unit is unknown, malformed or of the wrong dimension."""


def parse_unit(unit: str) -> tuple[float, tuple[int, int, int]]:
    """Factor to SI and dimension of a unit expression.

    Parameters
    ----------
    unit : str
        E.g. ``"kN/m"``, ``"N*s/m"``, ``"kg m^2"``; ``""`` is dimensionless.

    Returns
    -------
    (float, tuple of int)
        SI factor and (M, L, T) exponents.

    Raises
    ------
    UnitError
        On an unknown symbol or a malformed expression.
    """
    factor, dim = 1.0, [0, 0, 0]
    text = unit.replace("·", "*").replace("⋅", "*").strip()
    if not text:
        return 1.0, (0, 0, 0)
    parts = text.split("/")
    for k, part in enumerate(parts):
        sign = 1 if k == 0 else -1
        for token in re.split(r"[*\s]+", part.strip()):
            if not token:
                raise UnitError(f"malformed unit {unit!r}")
            m = _FACTOR.match(token)
            if not m or m.group(1) not in _BASE:
                raise UnitError(f"unknown unit {token!r} in {unit!r}; known: {', '.join(sorted(_BASE))}")
            f, d = _BASE[m.group(1)]
            power = sign * int(m.group(2) or 1)
            factor *= f ** power
            dim = [a + power * b for a, b in zip(dim, d)]
    return factor, tuple(dim)


_SI = {"mass": "kg", "length": "m", "time": "s", "inertia": "kg*m^2", "stiffness": "N/m", "damping": "N*s/m",
       "force": "N", "pressure": "Pa", "area": "m^2", "volume": "m^3", "density": "kg/m^3", "velocity": "m/s",
       "dimensionless": "1"}


def _dimension_name(dim: tuple[int, int, int]) -> str:
    names = [n for n, d in DIMENSIONS.items() if d == dim]
    return f"{names[0]} [{_SI[names[0]]}]" if names else f"[kg^{dim[0]} m^{dim[1]} s^{dim[2]}]"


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
