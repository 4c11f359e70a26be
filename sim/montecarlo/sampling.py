"""Reproducible sampling for Monte Carlo: parameter distributions and per-sample seeds.

Every random quantity of sample ``i`` is drawn from a generator seeded by the pair
``(seed, i)`` (through :class:`numpy.random.SeedSequence`), never from a shared stream, so the
value of sample ``i`` does not depend on how the run is chunked, on the number of threads or
workers, or on which samples were already computed before an interruption.

Distribution specification
--------------------------
``uncertainty`` maps a parameter name of the model to one of

* a string ``"KIND:SPREAD"``, e.g. ``"normal:10%"`` or ``"uniform:0.05"`` (a trailing ``%``
  divides by 100; otherwise SPREAD is a fraction of the nominal value);
* a tuple ``(KIND, SPREAD)``, e.g. ``("normal", 0.1)``;
* a :class:`Distribution`.

KIND is

``normal``     value = nominal · (1 + SPREAD · N(0, 1))        (SPREAD = relative std. deviation)
``uniform``    value = nominal · (1 + SPREAD · U(−1, 1))       (SPREAD = relative half-width)
``lognormal``  value = nominal · exp(SPREAD · N(0, 1))         (SPREAD = std. dev. of ln value)

The nominal value is the parameter's value in the base parameter set (model defaults plus
overrides).  Unknown parameter names are :class:`~sim.errors.UnknownParameterError`; a drawn
value that violates the parameter's rule (e.g. a normal draw giving m1 <= 0) is a
:class:`~sim.errors.ParameterError` naming the sample.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..errors import InputError, ParameterError, UnknownParameterError
from ..core.params import MAX_MAGNITUDE, ParameterGroup

KINDS = ("normal", "uniform", "lognormal")

# stream identifiers mixed into the (seed, i) seed sequence
_RUNWAY_STREAM = 0
_PARAMETER_STREAM = 1


@dataclass(frozen=True)
class Distribution:
    """Relative uncertainty of one parameter about its nominal value.

    Parameters
    ----------
    kind : {"normal", "uniform", "lognormal"}
        Shape (see the module docstring).
    spread : float
        Relative spread [-], >= 0 and finite (0.1 means 10 %).
    """

    kind: str
    spread: float

    def __post_init__(self):
        if self.kind not in KINDS:
            raise InputError(f"distribution kind must be one of {', '.join(KINDS)}, got {self.kind!r}")
        s = self.spread
        if isinstance(s, bool) or not isinstance(s, (int, float)) or not (0 <= s < math.inf):
            raise InputError(f"distribution spread must be a finite fraction >= 0, got {s!r}")
        object.__setattr__(self, "spread", float(s))

    def draw(self, nominal: float, z: float) -> float:
        """Value for a standard draw ``z`` (N(0, 1) for normal/lognormal, U(−1, 1) for uniform)."""
        if self.kind == "lognormal":
            return nominal * math.exp(self.spread * z)
        return nominal * (1.0 + self.spread * z)

    def label(self) -> str:
        """``"normal:10%"``-style text."""
        return f"{self.kind}:{100 * self.spread:g}%"


def parse_distribution(spec) -> Distribution:
    """A :class:`Distribution` from ``"normal:10%"``, ``("normal", 0.1)`` or a Distribution.

    Parameters
    ----------
    spec : str, tuple or Distribution

    Returns
    -------
    Distribution

    Raises
    ------
    InputError
        Malformed specification.

    Examples
    --------
    >>> parse_distribution("normal:10%")
    Distribution(kind='normal', spread=0.1)
    >>> parse_distribution(("uniform", 0.05)).label()
    'uniform:5%'
    """
    if isinstance(spec, Distribution):
        return spec
    if isinstance(spec, str):
        kind, sep, spread = spec.partition(":")
        if not sep:
            raise InputError(f"distribution must look like KIND:SPREAD (e.g. normal:10%), got {spec!r}")
        text = spread.strip()
        scale = 1.0
        if text.endswith("%"):
            text, scale = text[:-1], 0.01
        try:
            value = float(text) * scale
        except ValueError:
            raise InputError(f"distribution spread must be a number or percentage, got {spread!r} in {spec!r}") from None
        return Distribution(kind.strip().lower(), value)
    if isinstance(spec, (tuple, list)) and len(spec) == 2:
        return Distribution(str(spec[0]).lower(), spec[1])
    raise InputError(f"distribution must be 'KIND:SPREAD', (KIND, SPREAD) or a Distribution, got {spec!r}")


def parse_uncertainty(uncertainty, parameter_names) -> dict[str, Distribution]:
    """Validate a ``{name: spec}`` mapping against the model's parameter names.

    Parameters
    ----------
    uncertainty : dict or None
        Parameter name → distribution spec (see :func:`parse_distribution`).
    parameter_names : sequence of str
        The model's parameters.

    Returns
    -------
    dict of str to Distribution
        In the model's parameter order.

    Raises
    ------
    UnknownParameterError
        A name the model does not have.
    """
    uncertainty = dict(uncertainty or {})
    unknown = sorted(set(uncertainty) - set(parameter_names))
    if unknown:
        raise UnknownParameterError(f"unknown uncertain parameter(s) {', '.join(map(repr, unknown))}; "
                                    f"valid names: {', '.join(parameter_names)}")
    return {n: parse_distribution(uncertainty[n]) for n in parameter_names if n in uncertainty}


def _check_seed(seed) -> int:
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise InputError(f"seed must be an integer >= 0, got {seed!r}")
    return int(seed)


@lru_cache(maxsize=4096)  # asked twice per sample (its runway, its table row), a few chunks apart
def runway_seed(seed: int, i: int) -> int:
    """Runway seed of sample ``i``: a 63-bit integer derived from ``(seed, i)`` only.

    Parameters
    ----------
    seed : int
        Run seed, >= 0.
    i : int
        Sample index, >= 0.

    Returns
    -------
    int
        Seed for :class:`~sim.runway.RandomRunway`.
    """
    ss = np.random.SeedSequence([_check_seed(seed), _RUNWAY_STREAM, int(i)])
    return int(ss.generate_state(1, np.uint64)[0] >> np.uint64(1))


def _draws(seed: int, indices: np.ndarray, uncertainty: dict[str, Distribution]) -> np.ndarray:
    """Standard draws z, shape (k, m): sample i's from its own ``(seed, i)`` generator, in parameter order.

    The generator of every sample is built and called exactly as one sample at a time (one
    scalar ``uniform(-1, 1)`` or ``standard_normal()`` per uncertain parameter), the only
    per-sample Python step of the parameter sampling (about 20 µs a sample, mostly the
    SeedSequence).
    """
    uniform = [d.kind == "uniform" for d in uncertainty.values()]
    Z = np.empty((indices.size, len(uniform)))
    for row, i in enumerate(indices.tolist()):
        rng = np.random.default_rng(np.random.SeedSequence([seed, _PARAMETER_STREAM, i]))
        Z[row] = [rng.uniform(-1.0, 1.0) if u else rng.standard_normal() for u in uniform]
    return Z


def _values(dist: Distribution, nominal: float, z: np.ndarray) -> np.ndarray:
    """:meth:`Distribution.draw` of a column of draws (the same floating-point operations)."""
    if dist.kind == "lognormal":  # math.exp as draw() uses, not NumPy's own exp (its last bit may differ)
        return nominal * np.array([math.exp(v) for v in (dist.spread * z).tolist()])
    return nominal * (1.0 + dist.spread * z)


_VECTOR_RULES = {"> 0": lambda v: v > 0, ">= 0": lambda v: v >= 0, "finite": lambda v: np.ones(v.shape, bool),
                 "0 <= x < 1": lambda v: (v >= 0) & (v < 1), "0 or 1": lambda v: (v == 0.0) | (v == 1.0),
                 "-1, 0 or 1": lambda v: (v == -1.0) | (v == 0.0) | (v == 1.0)}


def _columns_checkable(cls, names) -> dict | None:
    """Field rule of every name if the set's validity is per scalar field (no tables, no cross checks), else None."""
    if cls.validate is not ParameterGroup.validate:
        return None  # a trait's cross-parameter checks: construct each sample's set
    fields = {f.name: f for f in dataclasses.fields(cls)}
    if any(n not in fields or fields[n].metadata.get("table") for n in names):
        return None
    return {n: fields[n].metadata["rule"] for n in names}


def sample_parameters(base, uncertainty: dict[str, Distribution], parameter_names, seed: int,
                      indices) -> np.ndarray:
    """Parameter vectors of samples ``indices``, each drawn from its own ``(seed, i)`` stream.

    Vectorised over the samples: the draws of every sample come from its own generator
    (:func:`_draws`), the values and the per-parameter rules are evaluated on whole columns;
    parameter sets with cross-parameter checks (traits such as the oleo gas volume or an
    aircraft's CG) or uncertain table entries are still built sample by sample.  The numbers are
    those of the one-sample-at-a-time construction bit for bit.

    Parameters
    ----------
    base : ParameterGroup
        Nominal parameter set.
    uncertainty : dict of str to Distribution
        From :func:`parse_uncertainty`.
    parameter_names : sequence of str
        Model parameter order.
    seed : int
        Run seed, >= 0.
    indices : array_like of int, shape (k,)
        Sample indices.

    Returns
    -------
    numpy.ndarray, shape (k, np)
        Parameter values [SI] in the model's parameter order.

    Raises
    ------
    ParameterError
        A drawn value breaks its parameter's rule (names the first such sample and the value).
    """
    seed = _check_seed(seed)
    names = list(parameter_names)
    indices = np.asarray(indices, dtype=np.int64).reshape(-1)
    nominal = base.vector(names)  # scalar names, table entries one by one
    out = np.tile(np.asarray(nominal, dtype=float), (indices.size, 1))
    if not uncertainty or not indices.size:
        return out
    Z = _draws(seed, indices, uncertainty)
    nom = dict(zip(names, nominal))
    drawn = [_values(d, nom[n], Z[:, j]) for j, (n, d) in enumerate(uncertainty.items())]
    rules = _columns_checkable(type(base), list(uncertainty))
    if rules is None:
        for row, i in enumerate(indices.tolist()):
            out[row] = _one_set(base, seed, i, list(uncertainty), [v[row] for v in drawn]).vector(names)
        return out
    bad = np.zeros(indices.size, bool)
    for (name, rule), v in zip(rules.items(), drawn):
        bad |= ~(np.isfinite(v) & (np.abs(v) <= MAX_MAGNITUDE) & _VECTOR_RULES[rule](v))
    if bad.any():  # the message of the first invalid sample, from its parameter set
        row = int(np.argmax(bad))
        _one_set(base, seed, int(indices[row]), list(uncertainty), [v[row] for v in drawn])
        raise ParameterError(f"sample {int(indices[row])} (seed {seed}): drawn parameters are invalid")
    for name, v in zip(uncertainty, drawn):
        out[:, names.index(name)] = v
    return out


def _one_set(base, seed: int, i: int, names: list, values: list):
    """The parameter set of one sample (validated), or ParameterError naming the sample."""
    try:
        return type(base).from_vector(names, [float(v) for v in values], base=base)
    except ParameterError as exc:
        raise ParameterError(f"sample {i} (seed {seed}): drawn parameters are invalid: {exc}") from None
