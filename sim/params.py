"""Parameter sets as validated, frozen dataclasses (SPEC §3.1, §3.3).

Every default is a fixed number; overriding one parameter never recomputes another (e.g. a new
k1 keeps c2 = 3711.6 N·s/m).  Where each default comes from is recorded in the field metadata
(``source``): ``seed`` (the thesis chapter), ``reconstructed`` (recomputed from surviving seed
figures) or ``assumed`` (chosen here, with the reason); :func:`parameter_table` lists them.

Reconstruction of the quarter-aircraft defaults (the seed's Table 3.1 lost its numbers):

- k1 = (c1 / (2 ζ1))² / m1 with c1 = 37 411 N·s/m and ζ1 = 0.35 → 324 578.6 N/m;
- c2 = 2 ζ2 √((k1 + k2) m2) with ζ2 = 0.10, k2 = 1.0e6 N/m → 3 711.6 N·s/m.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from .errors import ParameterError, UnknownParameterError, check_finite


def spec(default: float, unit: str, description: str, source: str, rule: str = "> 0"):
    """A dataclass field with unit, description, source and validation rule metadata.

    Parameters
    ----------
    default : float
        Default value in SI units.
    unit : str
        SI unit.
    description : str
        Meaning.
    source : str
        Where the default comes from (``"seed"``, ``"reconstructed: ..."``, ``"assumed: ..."``).
    rule : str
        ``"> 0"``, ``">= 0"``, ``"finite"`` or ``"0 <= x < 1"``.

    Returns
    -------
    dataclasses.Field
    """
    return field(default=default, metadata={"unit": unit, "description": description, "source": source,
                                            "rule": rule})


_RULES = {
    "> 0": lambda v: v > 0,
    ">= 0": lambda v: v >= 0,
    "finite": lambda v: True,
    "0 <= x < 1": lambda v: 0 <= v < 1,
}


@dataclass(frozen=True)
class ParameterGroup:
    """Base class: validation at construction, ``replace``, ``as_dict`` and field metadata."""

    def __post_init__(self):
        for f in dataclasses.fields(self):
            unit, rule = f.metadata["unit"], f.metadata["rule"]
            v = check_finite(f.name, getattr(self, f.name), unit)
            if not _RULES[rule](v):
                raise ParameterError(f"{f.name} must be {rule.replace('x', f.name)} {unit}, got {v!r}"
                                     if rule != "0 <= x < 1" else f"{f.name} must satisfy 0 <= {f.name} < 1, got {v!r}")
            object.__setattr__(self, f.name, v)
        self.validate()

    def validate(self) -> None:
        """Cross-parameter checks of subclasses (none by default)."""

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """Parameter names of this set, in declaration order."""
        return tuple(f.name for f in dataclasses.fields(cls))

    def replace(self, **changes) -> "ParameterGroup":
        """A copy with some parameters changed (validated; unknown names are errors).

        Parameters
        ----------
        **changes : float
            New values in SI units.

        Returns
        -------
        ParameterGroup
            Same type, other values unchanged.

        Raises
        ------
        UnknownParameterError
            If a name is not a parameter of this set.
        """
        unknown = sorted(set(changes) - set(self.names()))
        if unknown:
            raise UnknownParameterError(f"unknown parameter {', '.join(map(repr, unknown))} for "
                                        f"{type(self).__name__}; valid names: {', '.join(self.names())}")
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict[str, float]:
        """Parameter name → value [SI]."""
        return {n: getattr(self, n) for n in self.names()}

    def vector(self, names) -> list[float]:
        """Values in the order ``names`` (a generated model's parameter order).

        Parameters
        ----------
        names : sequence of str

        Returns
        -------
        list of float

        Raises
        ------
        UnknownParameterError
            If the set lacks one of ``names``.
        """
        missing = [n for n in names if n not in self.names()]
        if missing:
            raise UnknownParameterError(f"{type(self).__name__} lacks parameter(s) {', '.join(missing)} "
                                        "needed by the model")
        return [getattr(self, n) for n in names]

    @classmethod
    def info(cls) -> list[dict]:
        """Metadata rows: name, default, unit, description, source."""
        return [{"name": f.name, "default": f.default, **f.metadata} for f in dataclasses.fields(cls)]


@dataclass(frozen=True)
class QuarterParams(ParameterGroup):
    """Linear quarter-aircraft parameters (SPEC §3.1).

    Parameters
    ----------
    m1 : float
        Sprung mass [kg]. Default 8800 (seed).
    m2 : float
        Unsprung mass [kg]. Default 260 (seed).
    k1 : float
        Strut stiffness [N/m]. Default 324 578.6 (reconstructed from c1, ζ1 = 0.35, m1).
    c1 : float
        Strut damping [N·s/m]. Default 37 411 (seed, surviving figure).
    k2 : float
        Tyre stiffness [N/m]. Default 1.0e6 (assumed).
    c2 : float
        Tyre damping [N·s/m]. Default 3 711.6 (from assumed ζ2 = 0.10).

    Examples
    --------
    >>> QuarterParams().replace(k1=2 * 324578.6).c2
    3711.6
    """

    m1: float = spec(8800.0, "kg", "sprung mass", "seed (Table 3.1)")
    m2: float = spec(260.0, "kg", "unsprung mass", "seed (Table 3.1)")
    k1: float = spec(324578.6, "N/m", "strut stiffness",
                     "reconstructed: k1 = (c1 / (2 zeta1))^2 / m1 with zeta1 = 0.35 (seed)")
    c1: float = spec(37411.0, "N*s/m", "strut damping", "seed (surviving figure, zeta1 = 0.35)")
    k2: float = spec(1.0e6, "N/m", "tyre stiffness", "assumed (typical for a 9 t share on one gear)")
    c2: float = spec(3711.6, "N*s/m", "tyre damping",
                     "reconstructed: c2 = 2 zeta2 sqrt((k1 + k2) m2) with assumed zeta2 = 0.10")


@dataclass(frozen=True)
class ForceActuatorParams(QuarterParams):
    """Quarter aircraft with the ideal parallel force actuator (SPEC §3.3 a).

    Parameters
    ----------
    tau_a : float
        Actuator lag time constant [s]. Default 0.010 (SPEC, assumed).
    Fa_max : float
        Actuator force limit [N]. Default 20 000 (SPEC, assumed).
    """

    tau_a: float = spec(0.010, "s", "force actuator lag", "assumed (SPEC §3.3 a)")
    Fa_max: float = spec(20e3, "N", "force actuator limit", "assumed (SPEC §3.3 a)")


def parameter_table(*groups: type[ParameterGroup]) -> list[dict]:
    """Rows (name, default, unit, description, source) of the given parameter classes, unique by name.

    Parameters
    ----------
    *groups : ParameterGroup subclasses

    Returns
    -------
    list of dict
    """
    rows: dict[str, dict] = {}
    for g in groups:
        for r in g.info():
            rows.setdefault(r["name"], r)
    return list(rows.values())

