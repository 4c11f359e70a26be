"""The exception hierarchy of the landing-gear runtime.

Every error a user can provoke is a subclass of :class:`LandingGearError` and also of the
built-in exception a Python user would expect (``ValueError``, ``KeyError``, ``TypeError``,
``RuntimeError``), so ``except ValueError`` keeps working.  Messages name the offending
quantity, the value found, the rule and the unit, e.g. ``"m1 must be > 0 kg, got -5.0"``.
"""

from __future__ import annotations

import math


class LandingGearError(Exception):
    """Base class of every error raised by this package."""


class ParameterError(LandingGearError, ValueError):
    """A parameter value is out of range, non-finite or of the wrong kind."""


class UnknownParameterError(ParameterError):
    """A parameter or keyword name that the model does not have."""


class InputError(LandingGearError, ValueError):
    """A runway input, time grid or other simulation argument is invalid."""


class ProfileError(InputError):
    """A measured runway profile file is malformed (reports the line number)."""


class GeneratedCodeError(LandingGearError, RuntimeError):
    """A generated model module is missing, stale or was edited by hand."""


class OutputError(LandingGearError, OSError):
    """An output path that must not be replaced (link, device, FIFO, directory) or cannot be written."""


class IntegrationError(LandingGearError, RuntimeError):
    """The integrator failed, or produced non-finite values (reports time and state)."""


class SchedulerError(LandingGearError, ConnectionError):
    """A distributed scheduler could not be reached or lost its workers (Monte Carlo, Dask)."""


class UnstableError(LandingGearError, RuntimeError):
    """A closed loop is unstable where a stable one is required."""


class NoUltimateGainError(LandingGearError, ValueError):
    """A proportional-only loop has no finite ultimate gain (no pole pair ever crosses the axis)."""


class CompilerError(LandingGearError, RuntimeError):
    """No usable C compiler, or the compilation of an FMU's sources failed (:mod:`sim.export`)."""


class OptimisationError(LandingGearError, RuntimeError):
    """An NLP solver did not converge; carries the solver status and the best point."""

    def __init__(self, message: str, *, status: str = "", best=None):
        super().__init__(message)
        self.status = status
        self.best = best


def check_positive(name: str, value, unit: str) -> float:
    """Return ``value`` as float, raising :class:`ParameterError` unless finite and > 0.

    Parameters
    ----------
    name : str
        Parameter name used in the message.
    value : float
        Value to check.
    unit : str
        SI unit shown in the message, e.g. ``"kg"``.

    Returns
    -------
    float
        The value as a Python float.

    Examples
    --------
    >>> check_positive("m1", 8800, "kg")
    8800.0
    """
    v = check_finite(name, value, unit)
    if not v > 0:
        raise ParameterError(f"{name} must be > 0 {unit}, got {v!r}")
    return v


def check_nonnegative(name: str, value, unit: str) -> float:
    """Return ``value`` as float, raising :class:`ParameterError` unless finite and >= 0.

    Parameters
    ----------
    name : str
        Parameter name used in the message.
    value : float
        Value to check.
    unit : str
        SI unit shown in the message.

    Returns
    -------
    float
        The value as a Python float.
    """
    v = check_finite(name, value, unit)
    if not v >= 0:
        raise ParameterError(f"{name} must be >= 0 {unit}, got {v!r}")
    return v


def check_finite(name: str, value, unit: str) -> float:
    """Return ``value`` as float, raising :class:`ParameterError` if it is not a finite real.

    Parameters
    ----------
    name : str
        Parameter name used in the message.
    value : float
        Value to check.
    unit : str
        SI unit shown in the message.

    Returns
    -------
    float
        The value as a Python float.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float)) and not hasattr(value, "__float__"):
        raise ParameterError(f"{name} must be a real number in {unit}, got {value!r} ({type(value).__name__})")
    v = float(value)
    if v != v or v in (float("inf"), float("-inf")):
        raise ParameterError(f"{name} must be finite ({unit}), got {v!r}")
    return v


def positive_setting(name: str, value, unit: str) -> float:
    """Return ``value`` as float, raising :class:`InputError` unless it is a finite real > 0.

    Parameters
    ----------
    name : str
        Setting name used in the message.
    value : float
        Value to check (a bool is refused).
    unit : str
        SI unit shown in the message.

    Returns
    -------
    float
    """
    if isinstance(value, bool) or not isinstance(value, (int, float)) and not hasattr(value, "__float__"):
        raise InputError(f"{name} must be a real number in {unit}, got {value!r}")
    v = float(value)
    if not (math.isfinite(v) and v > 0):
        raise InputError(f"{name} must be > 0 {unit} and finite, got {v!r}")
    return v


class LoopStructureError(LandingGearError, ValueError):
    """A controller's gains do not enter the linearised loop through a single (rank-one) command channel."""
