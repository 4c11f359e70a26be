"""The variables of an exported FMU: names, value references, causality, start values, units.

Every variable is a ``Real``; the value references follow the order of the model's vectors:
the parameters (``p``: the scalars, then per table its x column then its y column, an entry
``pin_s<k>`` of the runtime named ``pin_s[k+1]``, as FMI 2.0 has no arrays), the inputs ``u``,
the states ``x``, their derivatives ``der(x)``, the named outputs, and for Co-Simulation the
calculated parameter ``rk4_lambda_max`` (the accuracy rule of the RK4 inside).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from gearunits import MAX_MAGNITUDE

from ..core.tables import split_entry
from ..errors import InputError

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
#: the calculated parameter of a Co-Simulation FMU: the spectral radius its RK4 step count comes from
LAMBDA_NAME = "rk4_lambda_max"


@dataclass(frozen=True)
class Rule:
    """A parameter rule of the description as bounds or a set of values, for the wrapper's check.

    Attributes
    ----------
    lo, hi : float or None
        Bounds (None: unbounded on that side).
    lo_open, hi_open : bool
        The bound itself is excluded.
    values : tuple of float
        The allowed values (a switch), empty for an interval.
    checked : bool
        False for a rule this exporter cannot read (the FMU then checks only that the value is finite).
    """

    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    hi_open: bool = False
    values: tuple = ()
    checked: bool = True


def parse_rule(rule: str) -> Rule:
    """The rule text of a parameter (``"> 0"``, ``">= 0"``, ``"finite"``, ``"0 <= x < 1"``, ``"-1, 0 or 1"``) as a :class:`Rule`.

    Parameters
    ----------
    rule : str

    Returns
    -------
    Rule
        ``checked=False`` for a text of none of these forms.
    """
    r = rule.strip()
    if r == "finite":
        return Rule()
    m = re.fullmatch(rf"(>=?)\s*({_NUM})", r)
    if m:
        return Rule(lo=float(m.group(2)), lo_open=m.group(1) == ">")
    m = re.fullmatch(rf"({_NUM})\s*(<=?)\s*x\s*(<=?)\s*({_NUM})", r)
    if m:
        return Rule(lo=float(m.group(1)), hi=float(m.group(4)), lo_open=m.group(2) == "<", hi_open=m.group(3) == "<")
    m = re.fullmatch(rf"((?:{_NUM}\s*,\s*)*{_NUM})\s+or\s+({_NUM})", r)
    if m:
        return Rule(values=(*(float(v) for v in m.group(1).split(",")), float(m.group(2))))
    return Rule(checked=False)


@dataclass(frozen=True)
class Variable:
    """One ``ScalarVariable`` of the model description.

    Attributes
    ----------
    name : str
    vr : int
        Value reference (index 1 + vr in ``ModelVariables``).
    causality, variability : str
    initial : str or None
    start : float or None
        Start value [SI] (None where ``initial="calculated"``).
    unit : str
    description : str
    rule : str
        The description's validation rule of a parameter (``"> 0"``, …), else ``""``.
    derivative : int or None
        For ``der(x)``: the 1-based index of its state variable.
    """

    name: str
    vr: int
    causality: str
    variability: str
    initial: str | None
    start: float | None
    unit: str
    description: str
    rule: str = ""
    derivative: int | None = None

    @property
    def index(self) -> int:
        """1-based position in ``ModelVariables``."""
        return self.vr + 1


def derivative_unit(unit: str) -> str:
    """The unit of the time derivative of a quantity in ``unit`` (``"m"`` → ``"m/s"``, ``"m/s"`` → ``"m/s^2"``).

    Parameters
    ----------
    unit : str
        A state's unit (``"m"``, ``"rad/s"``, ``"ym*s"``, ``"1"``).

    Returns
    -------
    str
    """
    if unit in ("", "1", "-"):
        return "1/s"
    if unit.endswith("*s"):
        return unit[:-2]
    power = re.fullmatch(r"(.*)/s(?:\^(\d+))?", unit)
    if power and "/" not in power.group(1):
        return f"{power.group(1)}/s^{int(power.group(2) or 1) + 1}"
    return f"{unit}/s" if "/" not in unit else f"({unit})/s"


class Layout:
    """Every variable of the FMU of ``model`` with start values ``p`` and ``x0``.

    Parameters
    ----------
    model : sim.core.model.Model
        Built for the knot counts of the exported tables.
    p : array_like, shape (np,)
        Parameter start values [SI] in ``model.parameter_names`` order.
    x0 : array_like, shape (nx,)
        State start values [SI].
    cs : bool
        Co-Simulation (adds :data:`LAMBDA_NAME`; describes the held inputs).

    Raises
    ------
    InputError
        Two variables of the model would have one name.
    """

    def __init__(self, model, p, x0, cs: bool):
        mod = model.module
        info = {row["name"]: row for row in model.params_class.info()}
        columns = [c for t in getattr(mod, "TABLES", {}).values() for c in (t["x"][0], t["y"][0])]
        units = model.units
        self.parameters = []
        for vr, (name, value) in enumerate(zip(model.parameter_names, p)):
            col, k = split_entry(name, columns)
            row = info[col or name]
            checked = "" if parse_rule(row["rule"]).checked else ", not checked by the FMU"
            what = f"{row['description']} ({'knot ' + str(k + 1) + ' of table column ' + col + '; ' if col else ''}" \
                   f"rule {row['rule']}{checked}; source: {row['source']})"
            self.parameters.append(Variable(f"{col}[{k + 1}]" if col else name, vr, "parameter", "fixed", "exact",
                                            float(value), units[col or name], what, row["rule"]))
        base = len(self.parameters)
        held = (" (held over a communication step; linear in time over it where the master sets its first "
                "derivative, fmi2SetRealInputDerivatives)") if cs else ""
        self.inputs = [Variable(n, base + i, "input", "continuous", None, 0.0, u, d + held)
                       for i, (n, u, d) in enumerate(mod.INPUTS)]
        base += len(self.inputs)
        self.states = [Variable(n, base + i, "local", "continuous", "exact", float(v), u, d)
                       for i, ((n, u, d), v) in enumerate(zip(mod.STATES, x0))]
        base += len(self.states)
        self.derivatives = [Variable(f"der({s.name})", base + i, "local", "continuous", "calculated", None,
                                     derivative_unit(s.unit), f"time derivative of {s.name}", derivative=s.index)
                            for i, s in enumerate(self.states)]
        base += len(self.derivatives)
        self.outputs = [Variable(n, base + i, "output", "continuous", "calculated", None, u, d)
                        for i, (n, u, d) in enumerate(mod.OUTPUTS)]
        base += len(self.outputs)
        self.calculated = [Variable(LAMBDA_NAME, base, "calculatedParameter", "fixed", "calculated", None, "1/s",
                                    "spectral radius |lambda|max of the Jacobian A at the initial state (inputs 0), "
                                    "computed at initialisation: the RK4 takes ceil(H |lambda|max / 0.05) steps per "
                                    "communication step H (the runtime's accuracy rule)")] if cs else []
        names = [v.name for v in self.variables]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise InputError(f"model {model.alias!r} cannot be exported: the variable name(s) {dup} are used twice")
        #: (x column, index of its first entry in p, knot count) per table
        self.table_x_ranges = [(t["x"][0], model.parameter_names.index(f"{t['x'][0]}0"), model.table_sizes[name])
                               for name, t in getattr(mod, "TABLES", {}).items()]
        self.max_magnitude = MAX_MAGNITUDE

    @property
    def variables(self) -> list[Variable]:
        """Every variable, in value-reference order."""
        return [*self.parameters, *self.inputs, *self.states, *self.derivatives, *self.outputs, *self.calculated]

    nx = property(lambda self: len(self.states), doc="Number of states.")
    nu = property(lambda self: len(self.inputs), doc="Number of inputs.")
    np = property(lambda self: len(self.parameters), doc="Number of scalar parameters.")
    ny = property(lambda self: len(self.outputs), doc="Number of outputs.")
    vr_u = property(lambda self: self.np, doc="First input's value reference.")
    vr_x = property(lambda self: self.np + self.nu, doc="First state's value reference.")
    vr_dx = property(lambda self: self.vr_x + self.nx, doc="First derivative's value reference.")
    vr_y = property(lambda self: self.vr_dx + self.nx, doc="First output's value reference.")
    vr_end = property(lambda self: self.vr_y + self.ny, doc="One past the last output's value reference.")
