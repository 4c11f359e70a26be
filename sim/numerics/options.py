"""Option objects: the machinery every optimiser's options share, and the NLP solver's settings.

An option object is a small frozen dataclass (:class:`Options`), validated when it is built (a bad
value is an :class:`~sim.errors.InputError` naming the field, the rule and the value found),
printable (its repr can be pasted back) and reusable across calls.  An optimiser takes its objects
and its flat keywords together (:func:`option_objects`): the keywords fill the objects, and giving
an object and one of its own keywords is an ``InputError`` naming both.  A field left at
:data:`DEFAULT` takes the optimiser's (or the model kind's) own default.

:class:`SolverOptions` (IPOPT: iterations, tolerance, log, C code) serves every optimiser: the
metering pin (:mod:`sim.oleo.pin.options`) and the PID and damping designs
(:mod:`sim.active.options`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..errors import InputError


class _Default:
    """Marker of a setting left to the optimiser's or the model kind's default (one instance, :data:`DEFAULT`)."""

    _instance = None

    def __new__(cls):
        if cls._instance is None:
            cls._instance = super().__new__(cls)
        return cls._instance

    def __repr__(self) -> str:
        return "DEFAULT"

    def __reduce__(self):  # pickled (to worker processes) and copied as the one marker
        return "DEFAULT"


#: a setting left to the optimiser's or the model kind's default
DEFAULT = _Default()


def given(flat: Mapping, unset_none=()) -> dict:
    """The flat keywords a caller gave: those not at :data:`DEFAULT` (nor None, for ``unset_none``).

    Parameters
    ----------
    flat : Mapping of str to object
        Keyword name → value as received.
    unset_none : collection of str
        Keywords whose None means "not given" (their signature default is None).

    Returns
    -------
    dict
    """
    return {k: v for k, v in flat.items() if v is not DEFAULT and not (v is None and k in unset_none)}


def real(name: str, value, rule: str) -> float:
    """``value`` as a float, or an :class:`InputError` naming ``name`` and ``rule`` if it is not a real number.

    Parameters
    ----------
    name : str
        Field name for the message.
    value : object
        Value found.
    rule : str
        The expected range, e.g. ``"> 0 s"``.

    Returns
    -------
    float
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputError(f"{name} must be a real number {rule}, got {value!r} ({type(value).__name__})")
    return float(value)


def whole(name: str, value, lo: int, hi: int | None = None) -> int:
    """``value`` as an int, or an :class:`InputError` unless a whole number in ``[lo, hi]``.

    Parameters
    ----------
    name : str
    value : object
    lo : int
        Smallest value allowed.
    hi : int, optional
        Largest value allowed (None: no bound).

    Returns
    -------
    int
    """
    rule = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) or value < lo \
            or (hi is not None and value > hi):
        raise InputError(f"{name} must be a whole number {rule}, got {value!r}")
    return int(value)


def flag(name: str, value) -> bool:
    """``value`` as a bool, or an :class:`InputError` unless True or False.

    Parameters
    ----------
    name : str
    value : object

    Returns
    -------
    bool
    """
    if not isinstance(value, (bool, np.bool_)):
        raise InputError(f"{name} must be True or False, got {value!r}")
    return bool(value)


class Options:
    """Behaviour shared by the option objects: defaults filled in, and a call's object built from its keywords."""

    def with_defaults(self, **defaults):
        """A copy with every field that is :data:`DEFAULT` set from ``defaults`` (other fields kept).

        Parameters
        ----------
        **defaults
            Field name → the optimiser's default.

        Returns
        -------
        Options
            Of the same class (``self`` when nothing changes).
        """
        change = {k: v for k, v in defaults.items() if getattr(self, k) is DEFAULT}
        return dataclasses.replace(self, **change) if change else self

    @classmethod
    def of_call(cls, given_object, argument: str, flat: Mapping, fields: Mapping | None = None):
        """The option object of a call: ``given_object``, or one built from the flat keywords given.

        Parameters
        ----------
        given_object : Options or None
            What the caller passed as ``argument=`` (None: not given).
        argument : str
            The keyword of the object (``"spec"``, ``"grid"``, ``"solver"``), for the messages.
        flat : Mapping of str to object
            The flat keywords the caller gave (:func:`given`), by keyword name.
        fields : Mapping of str to str, optional
            Keyword name → field name where they differ (e.g. ``{"margin": "stability_margin"}``).

        Returns
        -------
        Options

        Raises
        ------
        InputError
            ``given_object`` is not of this class, or it and a flat keyword of its fields were both given.
        """
        fields = fields or {}
        if given_object is None:
            return cls(**{fields.get(k, k): v for k, v in flat.items()})
        if not isinstance(given_object, cls):
            raise InputError(f"{argument} must be a {cls.__name__}, got {type(given_object).__name__}")
        if flat:
            k = next(iter(flat))
            raise InputError(f"{argument}= and {k}= were both given; expected one of them: set {fields.get(k, k)} "
                             f"in the {cls.__name__} ({argument}={cls.__name__}(..., {fields.get(k, k)}=...)) or "
                             f"leave {argument}= out")
        return given_object


def option_objects(objects, flat: Mapping, fields: Mapping | None = None) -> tuple:
    """A call's option objects from the objects it was given and its flat keywords.

    Parameters
    ----------
    objects : sequence of (type, Options or None, str)
        Per object: its class, what the caller passed (None: not given) and its keyword.
    flat : Mapping of str to object
        The flat keywords the caller gave (:func:`given`); each fills the object with a field of its name.
    fields : Mapping of str to str, optional
        Keyword name → field name where they differ (``{"compile": "jit"}``).

    Returns
    -------
    tuple of Options
        One per entry of ``objects``, in order.

    Raises
    ------
    InputError
        As :meth:`Options.of_call`.
    """
    fields = fields or {}
    out = []
    for cls, obj, argument in objects:
        names = {f.name for f in dataclasses.fields(cls)}
        out.append(cls.of_call(obj, argument, {k: v for k, v in flat.items() if fields.get(k, k) in names}, fields))
    return tuple(out)


@dataclass(frozen=True)
class SolverOptions(Options):
    """IPOPT's settings of an optimisation.

    Parameters
    ----------
    max_iter : int or DEFAULT
        Iteration limit, a whole number >= 1.  :data:`DEFAULT`: the optimiser's own
        (``optimise_pid`` 100, ``optimise_aircraft_pid`` 200, ``optimise_damping`` 100 for a
        strut, ``optimise_pin`` 300).
    tol : float
        IPOPT's convergence tolerance, in (0, 1).  Default 1e-8.
    verbose : bool
        Print IPOPT's log.  Default False.
    jit : bool
        Compile the NLP functions to C (cached on disk by content hash) when a compiler exists;
        False: CasADi's virtual machine.  Default True (``optimise_pin``'s flat keyword: ``compile``).

    Examples
    --------
    >>> SolverOptions(max_iter=50)
    SolverOptions(max_iter=50, tol=1e-08, verbose=False, jit=True)
    """

    max_iter: int | _Default = DEFAULT
    tol: float = 1e-8
    verbose: bool = False
    jit: bool = True

    def __post_init__(self):
        if self.max_iter is not DEFAULT:
            object.__setattr__(self, "max_iter", whole("max_iter", self.max_iter, 1))
        tol = real("tol", self.tol, "in (0, 1)")
        if not 0 < tol < 1:
            raise InputError(f"tol must be in (0, 1), got {self.tol!r}")
        object.__setattr__(self, "tol", tol)
        object.__setattr__(self, "verbose", flag("verbose", self.verbose))
        object.__setattr__(self, "jit", flag("jit", self.jit))
