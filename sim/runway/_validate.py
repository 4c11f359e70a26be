"""Validation helpers for runway inputs (messages name quantity, value, rule and unit)."""

from __future__ import annotations

import math
import numbers

from ..errors import InputError

#: largest magnitude of a runway quantity [SI]: beyond it the numbers are no runway (1e300 m bumps)
MAX_MAGNITUDE = 1e12


def _real(what: str, name: str, value, unit: str) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InputError(f"{what} {name} must be a real number in {unit}, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise InputError(f"{what} {name} must be finite ({unit}), got {v!r}")
    if abs(v) > MAX_MAGNITUDE:
        raise InputError(f"{what} {name} must be a physical magnitude, |{name}| <= {MAX_MAGNITUDE:g} {unit}, "
                         f"got {v!r}")
    return v


def positive(what: str, name: str, value, unit: str) -> float:
    """``value`` as float; :class:`InputError` unless finite and > 0."""
    v = _real(what, name, value, unit)
    if not v > 0:
        raise InputError(f"{what} {name} must be > 0 {unit}, got {v!r}")
    return v


def nonnegative(what: str, name: str, value, unit: str) -> float:
    """``value`` as float; :class:`InputError` unless finite and >= 0."""
    v = _real(what, name, value, unit)
    if not v >= 0:
        raise InputError(f"{what} {name} must be >= 0 {unit}, got {v!r}")
    return v


def nonzero(what: str, name: str, value, unit: str) -> float:
    """``value`` as float; :class:`InputError` unless finite and != 0."""
    v = _real(what, name, value, unit)
    if v == 0:
        raise InputError(f"{what} {name} must be != 0 {unit}, got {v!r}")
    return v


def count(what: str, name: str, value) -> int:
    """``value`` as int; :class:`InputError` unless an integer >= 1."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < 1:
        raise InputError(f"{what} {name} must be an integer >= 1, got {value!r}")
    return int(value)
