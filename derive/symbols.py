"""Named, documented symbols: parameters, coordinates, inputs and internal states.

Every symbol is a real SymPy ``Symbol`` created by name, so two descriptions that use the same
name share the same symbol and tests can rebuild them with ``sympy.Symbol(name, real=True)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

from gearunits import MAX_MAGNITUDE


def sym(name: str) -> sp.Symbol:
    """The real SymPy symbol called ``name``.

    Parameters
    ----------
    name : str
        Symbol name, e.g. ``"m1"``.

    Returns
    -------
    sympy.Symbol
        ``sympy.Symbol(name, real=True)``.
    """
    return sp.Symbol(name, real=True)


@dataclass(frozen=True)
class Quantity:
    """A named scalar with a unit and a description (parameter, input, state or output).

    Parameters
    ----------
    name : str
        Identifier used in generated code and in the runtime (e.g. ``"k1"``).
    unit : str
        SI unit, e.g. ``"N/m"``.
    description : str
        Human-readable meaning.
    """

    name: str
    unit: str
    description: str

    @property
    def symbol(self) -> sp.Symbol:
        """The SymPy symbol of this quantity."""
        return sym(self.name)


#: classes of a parameter default's source: from the seed thesis chapter, recomputed from
#: surviving seed figures, or chosen here (with the reason)
SOURCE_CLASSES = ("seed", "reconstructed", "assumed")
#: validation rules a parameter may declare (the runtime checks them at construction)
RULES = ("> 0", ">= 0", "finite", "0 <= x < 1", "0 or 1", "-1, 0 or 1")
#: what each rule requires of a finite value (the runtime, sim.core.params, checks the same)
_RULE_HOLDS = {"> 0": lambda v: v > 0, ">= 0": lambda v: v >= 0, "finite": lambda v: True,
               "0 <= x < 1": lambda v: 0 <= v < 1, "0 or 1": lambda v: v in (0.0, 1.0),
               "-1, 0 or 1": lambda v: v in (-1.0, 0.0, 1.0)}


@dataclass(frozen=True)
class Parameter(Quantity):
    """A model parameter: a :class:`Quantity` with its default, source and validation rule.

    Parameters
    ----------
    name, unit, description : str
        See :class:`Quantity`.
    default : float
        Default value in SI units (a fixed number: overriding another parameter never changes it).
    source : str
        ``"<class>: <reason>"`` with class one of :data:`SOURCE_CLASSES`, e.g.
        ``"assumed: typical for a 9 t share on one gear"``.
    rule : str
        One of :data:`RULES`.
    """

    default: float | None = None
    source: str = ""
    rule: str = "> 0"

    def check(self) -> None:
        """Raise ValueError if the default, source or rule is missing or malformed, or if the default is
        what the runtime refuses: not a finite number, beyond the physical magnitude bound
        :data:`gearunits.MAX_MAGNITUDE` [SI], or breaking its own rule."""
        if self.default is None:
            raise ValueError(f"parameter {self.name!r} declares no default")
        cls = self.source.split(":", 1)[0].strip()
        if cls not in SOURCE_CLASSES:
            raise ValueError(f"parameter {self.name!r}: source must start with one of {SOURCE_CLASSES} "
                             f"('assumed: reason'), got {self.source!r}")
        if self.rule not in RULES:
            raise ValueError(f"parameter {self.name!r}: rule must be one of {RULES}, got {self.rule!r}")
        check_default(self.name, self.default, self.unit, self.rule)

    def record(self) -> dict:
        """The metadata the exporter writes: name, unit, description, default, source, rule."""
        return {"name": self.name, "unit": self.unit, "description": self.description,
                "default": float(self.default), "source": self.source, "rule": self.rule}


def check_declared(q) -> None:
    """Raise ValueError unless ``q`` is a declared parameter or table whose :meth:`Parameter.check` passes.

    Parameters
    ----------
    q : Parameter or Table
        A plain :class:`Quantity` (no default, source and rule) is refused, naming it.
    """
    if not hasattr(q, "check"):
        raise ValueError(f"parameter {q.name!r} is a plain Quantity without default, source and rule (declare it "
                         "with derive.symbols.param)")
    q.check()


def check_default(name: str, value, unit: str, rule: str) -> None:
    """Raise ValueError unless ``value`` is a finite number within :data:`gearunits.MAX_MAGNITUDE` that
    satisfies ``rule`` (one of :data:`RULES`), naming the parameter, the rule and the value.

    Parameters
    ----------
    name, unit, rule : str
        Parameter name, SI unit and validation rule.
    value : float
        Default [SI].
    """
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"parameter {name!r}: default must be a number [{unit}], got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"parameter {name!r}: default {v!r} is not a finite number (rule {rule!r})")
    if abs(v) > MAX_MAGNITUDE:
        raise ValueError(f"parameter {name!r}: default {v!r} {unit} is beyond the physical magnitude bound "
                         f"|{name}| <= {MAX_MAGNITUDE:g} (SI) that the runtime enforces")
    if not _RULE_HOLDS[rule](v):
        raise ValueError(f"parameter {name!r}: default {v!r} {unit} breaks its rule {rule!r}")


def param(name: str, unit: str, description: str, default: float | None = None, source: str = "",
          rule: str = "> 0") -> Parameter:
    """A model :class:`Parameter`.

    Parameters
    ----------
    name, unit, description : str
        See :class:`Quantity`.
    default : float, optional
        Default [SI]; required before export (a description may set it later with
        :meth:`Parameter.with_default`-style ``dataclasses.replace``).
    source : str
        ``"seed: ..."``, ``"reconstructed: ..."`` or ``"assumed: ..."``.
    rule : str
        Validation rule, one of :data:`RULES`.

    Returns
    -------
    Parameter

    Examples
    --------
    >>> param("k2", "N/m", "tyre stiffness", 1.0e6, "assumed: typical").default
    1000000.0
    """
    return Parameter(name, unit, description, None if default is None else float(default), source, rule)


#: how a table is continued beyond its last knot: held at the last value, or along the last segment
EXTRAPOLATIONS = ("constant", "linear")


@dataclass(frozen=True)
class Table:
    """A 1-D table parameter of any length: knots (x_k, y_k), k = 0 … N−1, N ≥ 2, x strictly increasing.

    The knot count is not compiled in: the generated code takes the table as two columns of the
    parameter vector whose length is chosen at run time (``build_dynamics(tables={"pin": N})``),
    and interpolates it piecewise-linearly by the ramp sum of :func:`ramp_sum` — exact, with
    exact derivatives with respect to the argument and every knot.  In SymPy the interpolant is
    the undefined function ``table_<name>(arg)`` (:meth:`lookup`), and its integral from 0 the
    function ``table_<name>_integral(arg)`` (:meth:`integral`); :meth:`expand` writes either as
    the ramp sum over N named knot symbols ``<x><k>``, ``<y><k>``, for exact symbolic checks.

    Parameters
    ----------
    name : str
        Table name (``"pin"``); the runtime's parameter set holds the columns ``x`` and ``y`` as
        tuples of equal length.
    x, y : (str, str, str, str)
        Column ``(name, unit, description, rule)``, e.g. ``("pin_s", "m", "metering-pin table
        stroke", "finite")``.
    defaults : tuple of (float, float)
        Default knots ``(x_k, y_k)`` [SI], N ≥ 2.
    source : str
        ``"<class>: <reason>"`` as for :class:`Parameter`.
    extrapolation : {"constant", "linear"}
        Beyond the last knot: the last value (a metering pin) or the last segment continued (a
        tyre curve).  Below the first knot the value is held at y_0.
    """

    name: str
    x: tuple
    y: tuple
    defaults: tuple
    source: str
    extrapolation: str = "constant"

    def check(self) -> None:
        """Raise ValueError if the defaults, source, rules or extrapolation are malformed."""
        if len(self.defaults) < 2:
            raise ValueError(f"table {self.name!r} needs at least 2 default knots, got {len(self.defaults)}")
        xs = [float(k[0]) for k in self.defaults]
        if any(b <= a for a, b in zip(xs, xs[1:])):
            raise ValueError(f"table {self.name!r}: default x must be strictly increasing, got {xs}")
        if self.extrapolation not in EXTRAPOLATIONS:
            raise ValueError(f"table {self.name!r}: extrapolation must be one of {EXTRAPOLATIONS}, "
                             f"got {self.extrapolation!r}")
        for k, knot in enumerate(self.defaults):
            for col, value in zip((self.x, self.y), knot):
                Parameter(f"{col[0]}{k}", col[1], col[2], value, self.source, col[3]).check()

    @property
    def size(self) -> int:
        """Default knot count N."""
        return len(self.defaults)

    def lookup(self, arg: sp.Expr) -> sp.Expr:
        """The interpolant at ``arg``: the undefined function ``table_<name>(arg)``."""
        return sp.Function(f"table_{self.name}", real=True)(arg)

    def integral(self, arg: sp.Expr) -> sp.Expr:
        """∫₀^arg of the interpolant: the undefined function ``table_<name>_integral(arg)``."""
        return sp.Function(f"table_{self.name}_integral", real=True)(arg)

    def knot_symbols(self, n: int | None = None) -> tuple[list[sp.Symbol], list[sp.Symbol]]:
        """Symbols ``<x>0 … <x>{n−1}`` and ``<y>0 … <y>{n−1}`` of an n-knot table (default N)."""
        n = self.size if n is None else n
        return [sym(f"{self.x[0]}{k}") for k in range(n)], [sym(f"{self.y[0]}{k}") for k in range(n)]

    def expand(self, expr: sp.Expr, n: int | None = None) -> sp.Expr:
        """``expr`` with this table's lookups and integrals written as ramp sums over n knots."""
        xs, ys = self.knot_symbols(n)
        linear = self.extrapolation == "linear"
        value, integral = sp.Function(f"table_{self.name}", real=True), \
            sp.Function(f"table_{self.name}_integral", real=True)
        expr = expr.replace(value, lambda a: ramp_sum(a, xs, ys, linear))
        return expr.replace(integral, lambda a: ramp_sum(a, xs, ys, linear, integral=True))

    def record(self) -> dict:
        """What the exporter writes: columns, default knots, source, extrapolation."""
        return {"x": list(self.x), "y": list(self.y), "defaults": [[float(a), float(b)] for a, b in self.defaults],
                "source": self.source, "extrapolation": self.extrapolation}


def ramp_sum(s: sp.Expr, xs, ys, linear_tail: bool = False, integral: bool = False) -> sp.Expr:
    """Piecewise-linear interpolation of knots (xs, ys) at ``s`` as a sum of ramps, or its integral from 0.

    ``y(s) = y_0 + Σ_k (m_k − m_{k−1})·max(s − x_k, 0)`` with the segment slopes
    m_k = (y_{k+1} − y_k)/(x_{k+1} − x_k), m_{−1} = 0 and m_{N−1} = 0 (held beyond the last knot)
    or m_{N−2} (the last segment continued).  It equals y_k at x_k, y_0 below x_0, and is
    exactly linear in the knot values.  With ``integral`` the result is ∫₀ˢ y(σ) dσ =
    y_0·s + Σ_k (m_k − m_{k−1})·(max(s − x_k, 0)² − max(−x_k, 0)²)/2.

    Parameters
    ----------
    s : sympy.Expr
        Argument.
    xs, ys : sequence of sympy.Expr, length N ≥ 2
        Knot abscissae (strictly increasing: the runtime checks it) and values.
    linear_tail : bool
        Continue the last segment beyond the last knot (else hold the last value).
    integral : bool
        Return the integral from 0 instead of the value.

    Returns
    -------
    sympy.Expr
    """
    n = len(xs)
    if n < 2 or len(ys) != n:
        raise ValueError(f"a table needs N >= 2 abscissae and N values, got {n} abscissae, {len(ys)} values")
    slopes = [(ys[k + 1] - ys[k]) / (xs[k + 1] - xs[k]) for k in range(n - 1)]
    slopes.append(slopes[-1] if linear_tail else sp.Integer(0))
    out = ys[0] * s if integral else ys[0]
    prev = sp.Integer(0)
    for k in range(n):
        if integral:
            out += (slopes[k] - prev) * (sp.Max(s - xs[k], 0) ** 2 - sp.Max(-xs[k], 0) ** 2) / 2
        else:
            out += (slopes[k] - prev) * sp.Max(s - xs[k], 0)
        prev = slopes[k]
    return out
