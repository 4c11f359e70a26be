"""Operating conditions of a robust gain tuning (docs/guide/active.md, robust gains).

A :class:`Condition` is one case the same gains must serve: a runway (a bump at a height and
speed) with parameter changes (e.g. the sprung mass ±20 %), or a stationary random runway of an
ISO 8608 class at a speed (judged by the stationary Wk-weighted RMS of the linearised loop).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field

from ..errors import InputError, check_finite
from ..runway import Bump, RandomRunway, RunwayInput

#: the robust set's sprung-mass factors [-] (±20 %) and speeds [m/s] (take-off / landing roll range)
MASS_FACTORS = (0.8, 1.2)
SPEEDS = (30.0, 70.0)
#: the robust set's second bump height [m] (the passive study's bump)
LOW_BUMP_HEIGHT = 0.06
#: the robust set's random runway: ISO 8608 class
ROUGHNESS = "C"
#: seed of the robust set's random-runway realisation
RANDOM_SEED = 15
#: damping floor of the robust tuning over the default set [-]: at the design's 0.25 IPOPT finds no
#: common feasible gains for the seven conditions (restoration phase; maximising the common floor
#: reached 0.233 in 100 iterations, unconverged: the heavy aircraft, m1 ×1.2, needs more derivative
#: action for ζ 0.25 than the 70 m/s bump's command headroom allows)
ROBUST_DAMPING_FLOOR = 0.2


@dataclass(frozen=True)
class Condition:
    """One operating condition of a tuning.

    Parameters
    ----------
    name : str
        Label (tables, JSON keys).
    runway : RunwayInput or Mapping, optional
        The time-domain excitation (a bump ...; for an aircraft, ground input → profile as
        :func:`sim.aircraft.gear_runways` makes it); None for a stationary condition.
    factors : Mapping of str to float, optional
        Parameter name → multiplier of its base value (e.g. ``{"m1": 0.8}``), each finite and > 0.
    overrides : Mapping of str to float, optional
        Parameter name → value.
    roughness : str or float, optional
        ISO 8608 class (``"A"`` .. ``"H"``) or Gd(n0) [m³]: a stationary random-runway condition
        (no time simulation), judged by the stationary RMS of the Wk-weighted body acceleration
        of the linearised loop.
    speed : float, optional
        Ground speed [m/s] of a stationary condition (required with ``roughness``).
    settle : bool
        Whether the tuning's settling band (``settle_window``) applies to this run.  Default True;
        the robust set keeps it on the nominal run only: the 10 s run of the 30 m/s bump cannot
        settle with ζ ≥ 0.25 (its slow excitation leaves 5.7 % of the peak in the last 2 s at the
        nominal optimum), and a band on every run would make the set infeasible.
    """

    name: str
    runway: RunwayInput | None = None
    factors: Mapping[str, float] = field(default_factory=dict)
    overrides: Mapping[str, float] = field(default_factory=dict)
    roughness: str | float | None = None
    speed: float | None = None
    settle: bool = True

    def __post_init__(self):
        if (self.runway is None) == (self.roughness is None):
            raise InputError(f"condition {self.name!r} needs either a runway (time domain) or a roughness "
                             f"(stationary), got runway={self.runway!r}, roughness={self.roughness!r}")
        profiles = self.runway.values() if isinstance(self.runway, Mapping) else [self.runway]
        if self.runway is not None and not all(isinstance(r, RunwayInput) for r in profiles):
            raise InputError(f"condition {self.name!r}: runway must be a RunwayInput (or ground input -> RunwayInput), "
                             f"got {self.runway!r}")
        if self.roughness is not None and (self.speed is None or not check_finite("speed", self.speed, "m/s") > 0):
            raise InputError(f"condition {self.name!r}: a stationary condition needs a speed > 0 m/s, got {self.speed!r}")
        for k, v in self.factors.items():
            if not check_finite(f"factor of {k}", v, "-") > 0:
                raise InputError(f"condition {self.name!r}: factor of {k} must be > 0, got {v!r}")

    @property
    def stationary(self) -> bool:
        """True for a stationary random-runway condition."""
        return self.roughness is not None

    def apply(self, params):
        """``params`` with this condition's factors and overrides applied (validated by the group).

        Parameters
        ----------
        params : ParameterGroup

        Returns
        -------
        ParameterGroup
        """
        changes = {k: getattr(params, k) * v for k, v in self.factors.items()}
        changes.update(self.overrides)
        return params.replace(**changes) if changes else params


def robust_conditions(runway: RunwayInput | None = None, *, roughness=ROUGHNESS, duration: float = 10.0,
                      seed: int = RANDOM_SEED) -> tuple[Condition, ...]:
    """The default robust set around a nominal bump: mass ±20 %, 30 and 70 m/s, a 0.06 m bump, a class-C runway.

    The random runway is one seeded realisation run in the time domain like the bumps.  (A
    stationary condition, ``Condition(roughness=...)``, judges the stationary Wk RMS instead; in
    one epigraph with the bump runs it ended in IPOPT's restoration phase in every attempt here,
    so the default set uses the realisation.)

    Parameters
    ----------
    runway : Bump, optional
        The nominal bump (default ``Bump(height=0.10)``, 55 m/s).
    roughness : str or float
        ISO 8608 class of the random runway (at the nominal speed).
    duration : float
        Length of the random runway's run [s] (the tuning's ``t_end``).
    seed : int
        Seed of the realisation.

    Returns
    -------
    tuple of Condition
        nominal, ``m1 ×0.8``, ``m1 ×1.2``, ``30 m/s``, ``70 m/s``, ``0.06 m bump``, ``class C``
        (the settling band on the nominal run only, see :class:`Condition`).

    Raises
    ------
    InputError
        ``runway`` is not a :class:`~sim.runway.Bump` (the set varies its speed and height).
    """
    bump = Bump(height=0.10) if runway is None else runway
    if not isinstance(bump, Bump):
        raise InputError(f"the default robust set varies a bump's speed and height; got a {type(bump).__name__} "
                         "(give conditions= explicitly)")
    out = [Condition("nominal", bump)]
    out += [Condition(f"m1 x{f:g}", bump, factors={"m1": f}, settle=False) for f in MASS_FACTORS]
    out += [Condition(f"{v:g} m/s", dataclasses.replace(bump, speed=v), settle=False) for v in SPEEDS]
    out += [Condition(f"{LOW_BUMP_HEIGHT:g} m bump", dataclasses.replace(bump, height=LOW_BUMP_HEIGHT), settle=False)]
    out += [Condition(f"class {roughness} at {bump.speed:g} m/s",
                      RandomRunway(roughness, bump.speed, duration=duration, seed=seed), settle=False)]
    return tuple(out)


def condition_set(conditions, runway) -> tuple:
    """The conditions of a tuning: the nominal runway alone, the default robust set, or the given ones.

    Parameters
    ----------
    conditions : None, "default" or sequence of Condition
    runway : RunwayInput or Mapping
        The nominal runway.

    Returns
    -------
    tuple of Condition

    Raises
    ------
    InputError
        A string other than "default".
    """
    if conditions is None:
        return (Condition("nominal", runway),)
    if isinstance(conditions, str):
        if conditions != "default":
            raise InputError(f"conditions must be a sequence of Condition or 'default', got {conditions!r}")
        return robust_conditions(runway)
    return tuple(conditions)
