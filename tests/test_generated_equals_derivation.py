"""The generated CasADi modules evaluate to the SymPy derivation they were printed from.

Code-generation test in the style of PyDy's: every bundled model of :data:`derive.catalog.MODELS`
is assembled again (:func:`derive.assemble.assemble`) and its SymPy expressions -- xdot, every
named output, the Jacobians A = ∂xdot/∂x and B = ∂xdot/∂u and, for a mechanically linear model,
M, C, K, F -- are evaluated with ``sympy.lambdify`` (Python ``math``, no common-subexpression
elimination, so the reference shares neither the CasADi printer nor ``sympy.cse`` with the
exporter).  The CasADi functions of ``generated/<name>.py``, loaded through
:func:`sim.core.loader.load_module` (which verifies the manifest hash), must give the same numbers at
12 random points per model.

Points (reproducible: ``numpy.random.default_rng`` seeded by :data:`SEED` and the model name)
    Parameters are the runtime defaults (``sim.Model(name).params()``) times a factor drawn from
    [0.5, 1.5], so every sign is kept.  Parameters whose default is 0 (PID gains, the extra
    feedback weights, lateral/axle offsets) get a drawn value of their physical scale
    (:func:`_fill_zero_defaults`), since a zero would hide every term they multiply; the
    metering-pin table is drawn as a smooth pin profile over jittered knots (:func:`_pin_table`).
    Every set is validated by the runtime's own parameter class (rejection sampling: V0 > Aa·s_max,
    n ≥ 1, increasing pin strokes, net orifice area > 0, CG inside the gear polygon, Pr < Ps),
    plus the jack design relation the defaults are built on (:func:`_jacks_hold_static_load`).
    States and inputs are motions about rest of the scale of their unit (:data:`SCALE`) times an
    amplitude from 1 down to 0.01 (:data:`AMPLITUDES`), so saturated and unsaturated
    actuator/controller branches are both visited; the nonlinear oleo gear is drawn in its own
    geometry (strokes stratified over 0..0.4 m, sink rates up to 3 m/s, the tyre in turn loaded,
    airborne and lifting off; :func:`_oleo_point`).

Tolerance
    Entry-wise |generated − reference| ≤ RTOL · mag with RTOL = 1e-12, where ``mag`` is the
    magnitude of the terms the entry is computed from (:func:`_value_and_magnitude`: the sum of
    the term magnitudes for a sum, first-order propagation through products, powers and functions,
    the selected branch of a Piecewise).  The two sides round differently -- CasADi evaluates the
    CSE-reduced, re-associated graph, the reference the expanded tree, and A of the nonlinear model
    is CasADi AD against SymPy's derivative -- so they may differ by a few ulp *of the terms*,
    which a sum that cancels (forces balancing at rest, Jacobian entries that vanish) turns into
    any relative error of the result: the measured worst |diff|/mag is 1.2e-16, while |diff|/|value|
    reaches 4e-7 (active aircraft), so a plain relative tolerance on the value cannot work.  RTOL
    leaves nearly four orders of magnitude for rounding; a changed coefficient, sign, index or
    symbol changes an entry by far more (a relative change δ of one term is caught once
    δ·|term| > 1e-12·mag: δ = 1e-10 of a dominant term is caught, checked by mutating a scratch
    copy of generated/).  An entry whose terms all vanish (mag = 0) must be exactly 0 on both sides.

Jacobians
    Where the derivation carries no symbolic A, B (the nonlinear oleo model: its module
    differentiates xdot with CasADi AD) the reference is ``Matrix.jacobian`` of the derived xdot,
    0.2 s for its 8 states, so no finite differences are needed; every other model, including the
    16-state active aircraft, carries its symbolic A and B.

Series jacks
    The reference F of the two series-jack models reads the jack rate ``d_dot`` (``d_<gear>_dot``)
    as the derived xdot of the jack extension (:func:`_closed`), as the generated code does (it
    once referenced the rate as an undefined name, which this test found).

Cost (2 shared cores, ~40 s for the file): deriving the nonlinear oleo gear and the active pitch
aircraft takes ~7 s each and lambdifying their expanded expressions another ~5-10 s; every model
is derived and lambdified once per module (:func:`cases`).  No case is marked ``slow``.
"""

from __future__ import annotations

import dataclasses
import math
import re
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.optimize import brentq
import pytest
import sympy as sp

import derive
import sim
from derive.assemble import DerivedModel, assemble
from derive.catalog import MODELS
from sim.errors import InputError, ParameterError
from sim.core.loader import load_module

SEED = 20240617
#: one random point per entry: the amplitude of its states and inputs (the oleo gear: OLEO_TYRE_REGIMES)
AMPLITUDES = (1.0, 1.0, 1.0, 0.5, 0.5, 0.3, 0.3, 0.1, 0.1, 0.03, 0.01, 0.01)
#: tolerance relative to the magnitude of the terms (see the module docstring)
RTOL = 1e-12
#: models whose cases are marked slow: the 16-state pitch aircraft with PID gears (its SymPy
#: reference alone takes ~35 s of the file's ~60 s); pytest -m slow checks it
SLOW: set[str] = {"aircraft_pitch_active"}
#: half-range of a state or input by unit (motions about rest)
SCALE = {
    "m": 0.05,          # heave, wheel and runway displacements
    "m/s": 0.5,         # their rates
    "rad": 0.02,        # pitch / roll angles
    "rad/s": 0.1,
    "N": 3.0e4,         # actuator force and force command (beyond Fa_max: both saturation branches)
    "ym": 0.05,         # PID filtered error and reference (measured-signal unit, m or m/s)
    "ym*s": 0.01,       # PID error integral
    "N*m": 1.0e3,       # external moment on a shimmy fork (a few degrees of torsion against c = 1e5 N*m/rad)
    "J": 1.0e3,         # a shimmy model's energy meters (a period's tyre work on a 10 deg cycle: 1e3 J)
}
#: half-range by state name (regex), before SCALE
NAMED_SCALE = {
    r"xv(_\w+)?": 2.0e-3,   # servo spool, ±xv_max
    r"d(_\w+)?": 0.02,      # series-jack extension
}
#: PID gains by actuator (command unit per measured unit), near the tuned gains of the active tests
GAIN_SCALE = {
    "servo": {"Kp": 0.015, "Ki": 0.03, "Kd": 0.002},   # spool [m] per m (test_active_models.py)
    "force": {"Kp": 1.0e5, "Ki": 2.0e5, "Kd": 1.0e4},  # force [N] per m (test_active_cli.py)
}


# -- random points ----------------------------------------------------------------------------
def _fill_zero_defaults(values: dict[str, float], rng: np.random.Generator) -> None:
    """Give every parameter whose default is 0 a drawn value of its physical scale (in place)."""
    actuator = "force" if "Fa_max" in values else "servo"
    for name, v in values.items():
        if name == "wheel_phase":                              # the Coulomb law's phase: -1, 0 or 1
            values[name] = float(rng.integers(-1, 2))
            continue
        if v != 0.0 or re.fullmatch(r"pin_[sa]\d+|tyre_[df]0", name):   # pin table: _pin_table; tyre curve from (0, 0)
            continue
        if name in ("recoil", "tyre_table", "slip_law"):       # switches: either branch
            values[name] = float(rng.integers(0, 2))
            continue
        if name in ("k2q", "k2c"):                             # a stiffening tyre: + up to k2 at 5 cm
            values[name] = values["k2"] * rng.uniform(0.0, 1.0) / 0.05 ** (2 if name == "k2q" else 3) * 0.05
            continue
        if m := re.fullmatch(r"(Kp|Ki|Kd)(_\w+)?", name):
            values[name] = GAIN_SCALE[actuator][m.group(1)] * rng.uniform(0.5, 1.5)
        elif re.fullmatch(r"w_(bv|st|sv|jd)(_\w+)?", name):    # mix all the measured signals
            values[name] = rng.uniform(0.0, 1.0)
        elif re.fullmatch(r"w_ba(_\w+)?", name):               # the body acceleration: m/s² against m
            values[name] = rng.uniform(0.0, 0.01)
        elif m := re.fullmatch(r"Ks_(ba|bv|bd|st|sv|jd)", name):  # signed static gains, per signal unit
            per_unit = {"ba": 0.01, "bv": 0.1, "sv": 0.1}.get(m.group(1), 1.0)  # per m/s², m/s, m
            values[name] = GAIN_SCALE[actuator]["Kp"] * per_unit * rng.uniform(-1.0, 1.0)
        elif re.fullmatch(r"(x|y|xg|yg)_\w+", name):           # CG / axles off the centreline, axle line
            values[name] = rng.uniform(-0.1, 0.1)
        elif name in ("delta_c", "delta_d"):                   # shimmy freeplay: up to 1 deg, both sides
            values[name] = rng.uniform(0.0, 0.0175)
        elif name == "M_f":                                    # shimmy friction moment, a few percent of c psi
            values[name] = rng.uniform(0.0, 50.0)
        elif name == "alpha":                                  # an inclined strut: up to 6 deg, the drop rigs'
            values[name] = rng.uniform(0.0, 0.1)
        elif name == "d_ax":                                   # axle offset, either side of the strut axis
            values[name] = rng.uniform(-0.05, 0.05)
        else:
            raise KeyError(f"no sampling rule for parameter {name!r} with default 0; add one")


def _pin_table(values: dict[str, float], rng: np.random.Generator) -> None:
    """Metering pin (in place): knots over [0, s_max] as the default, inner ones moved by < 30 % of a
    spacing, and a smooth pin profile Ao·(a0 + a1·(s/s_max)^q) from 0.02 to 0.7 Ao (net area > 0).

    Independent random knot areas would make a zig-zag pin whose interpolation cancels heavily.
    """
    knots = sorted((n for n in values if re.fullmatch(r"pin_s\d+", n)), key=lambda n: int(n[5:]))
    if not knots:
        return
    k = np.arange(len(knots), dtype=float)
    k[1:-1] += rng.uniform(-0.3, 0.3, len(knots) - 2)
    strokes = values["s_max"] * k / (len(knots) - 1)
    a0, a1, q = rng.uniform(0.02, 0.1), rng.uniform(0.2, 0.6), rng.uniform(0.5, 2.0)
    values.update(zip(knots, strokes))
    areas = values["Ao"] * (a0 + a1 * (strokes / values["s_max"]) ** q)
    values.update(zip((f"pin_a{i}" for i in range(len(knots))), areas))


def _jacks_hold_static_load(values: dict[str, float]) -> bool:
    """Static jack pressure Pj0 = m g / Aj in the middle 60 % of [Pr, Ps] (default: the middle).

    The runtime does not check this design relation (the defaults satisfy it by construction,
    Aj = m1 g / ((Ps + Pr)/2)), but independent factors on m, g, Aj, Ps, Pr can break it: a jack
    that cannot carry its static load sits on the valve's smoothed max(drop, 0) far below zero,
    where (Δ + √(Δ² + ε²))/2 cancels catastrophically in any evaluation order.
    """
    for name, area in values.items():
        if m := re.fullmatch(r"Aj(_\w+)?", name):
            mass = values["m1"] if m.group(1) is None else values["ms" + m.group(1)]
            pj0, ps, pr = mass * values["g"] / area, values["Ps"], values["Pr"]
            if not pr + 0.2 * (ps - pr) < pj0 < ps - 0.2 * (ps - pr):
                return False
    return True


def draw_parameters(runtime: sim.Model, rng: np.random.Generator) -> np.ndarray:
    """Defaults × U(0.5, 1.5), zero defaults and pin table drawn, validated by the runtime's class."""
    base = runtime.params()
    extra = {"require_stable": 0.0} if "require_stable" in base.names() else {}  # any gains, stable or not
    for _ in range(1000):
        values = {n: base.scalar(n) * rng.uniform(0.5, 1.5) for n in runtime.parameter_names}
        _fill_zero_defaults(values, rng)
        _pin_table(values, rng)
        if not _jacks_hold_static_load(values):
            continue
        try:
            drawn = type(base).from_vector(list(values), list(values.values()), base=base.replace(**extra))
            return runtime.parameter_vector(drawn)
        except (ParameterError, InputError):
            continue                                           # inadmissible set: draw again
    raise RuntimeError(f"{runtime.name}: no admissible parameter set in 1000 draws")


def _scale(q) -> float:
    for pattern, s in NAMED_SCALE.items():
        if re.fullmatch(pattern, q.name):
            return s
    return SCALE[q.unit]


#: tyre regimes of the oleo points, in turn: in contact and pushing, airborne, lifting off (in
#: contact, but the wheel rises so fast that k2 δ + c2 δ' < 0 and the force is clipped to 0)
OLEO_TYRE_REGIMES = ("loaded", "airborne", "lift-off")


def _oleo_point(rng: np.random.Generator, pv: dict[str, float], k: int) -> dict[str, float]:
    """The k-th touchdown state of the oleo gear: the stroke in the k-th of len(AMPLITUDES) equal
    strata of 0..0.4 m (so the first pin segments are visited too), the tyre regime in turn."""
    travel = min(0.4, 0.95 * pv["V0"] / pv["Aa"])                # the gas volume stays > 0
    s = travel * (k + rng.uniform(0.0, 1.0)) / len(AMPLITUDES)
    regime = OLEO_TYRE_REGIMES[k % len(OLEO_TYRE_REGIMES)]
    z1 = rng.uniform(-0.2, 0.2)
    z2 = z1 + s                                                  # stroke s = z2 − z1
    z1_dot, z2_dot, y_dot = rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), rng.uniform(-0.5, 0.5)
    if regime == "lift-off":
        z2_dot = y_dot + rng.uniform(1.0, 3.0)                   # δ' = y' − z2' in (−3, −1) m/s
        delta = rng.uniform(0.1, 0.5) * pv["c2"] * (z2_dot - y_dot) / pv["k2"]
    else:                                                        # tyre deflection δ = y − z2
        delta = rng.uniform(0.0, 0.05) if regime == "loaded" else rng.uniform(-0.02, 0.0)
    # a gear with drag loads: the axle's fore-aft deflection, the wheel from rest to 20 % over rolling speed
    rolling = pv.get("V_fwd", 0.0) / pv.get("R_w", 1.0)
    drag = {"x2": rng.uniform(-0.05, 0.05), "x2_dot": rng.uniform(-1.0, 1.0), "theta_w": rng.uniform(-10.0, 10.0),
            "theta_w_dot": rng.uniform(0.0, 1.2) * rolling}
    return {"z1": z1, "z2": z2, "z1_dot": z1_dot, "z2_dot": z2_dot, "y": z2 + delta, "y_dot": y_dot, **drag,
            **{n: rng.uniform(0.0, 1e4) for n in ("E_orifice", "E_recoil", "E_friction", "E_tyre_damping",
                                                  "E_stop_damping", "E_bearing", "E_sliding", "E_drag_damping",
                                                  "E_forward")}}


def draw_point(model: DerivedModel, pvec: np.ndarray, rng: np.random.Generator, k: int):
    """States and inputs (x, u) of the k-th random point."""
    if model.description.kind == "oleo":
        values = _oleo_point(rng, dict(zip((q.name for q in model.parameters), pvec)), k)
        return (np.array([values[q.name] for q in model.states]),
                np.array([values[q.name] for q in model.inputs]))

    def draw(quantities):
        return np.array([AMPLITUDES[k] * _scale(q) * rng.uniform(-1.0, 1.0) for q in quantities])

    return draw(model.states), draw(model.inputs)


def _two_stage_x(s, P0, V0, Aa, n, P0_2, V0_2, n_2):
    """ln(p/P0_2) of the two-stage spring's common pressure by ``brentq`` on the volume balance (not the
    generated Newton steps): V0 (P0/p)^(1/n) + V0_2 (P0_2/p)^(1/n_2) = V0 + V0_2 - Aa s."""
    def h(x):
        return V0 * (P0 / P0_2) ** (1 / n) * math.exp(-x / n) + V0_2 * math.exp(-x / n_2) - (V0 + V0_2 - Aa * s)
    lo, hi = -1.0, 1.0
    while h(lo) < 0:
        lo -= 1.0
    while h(hi) > 0:
        hi += 1.0
    return brentq(h, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps)


# -- magnitude of the terms -----------------------------------------------------------------
_FUNCTIONS = {  # SymPy function -> (value, derivative)
    sp.tanh: (math.tanh, lambda a: 1.0 - math.tanh(a) ** 2),
    sp.exp: (math.exp, math.exp),
    sp.log: (math.log, lambda a: 1.0 / a),
    sp.sin: (math.sin, math.cos),
    sp.cos: (math.cos, lambda a: -math.sin(a)),
    sp.atan: (math.atan, lambda a: 1.0 / (1.0 + a * a)),
    sp.tan: (math.tan, lambda a: 1.0 + math.tan(a) ** 2),
}
_RELATIONS = {sp.StrictLessThan: lambda a, b: a < b, sp.LessThan: lambda a, b: a <= b,
              sp.StrictGreaterThan: lambda a, b: a > b, sp.GreaterThan: lambda a, b: a >= b,
              sp.Equality: lambda a, b: a == b, sp.Unequality: lambda a, b: a != b}


def _value_and_magnitude(e, env: dict, memo: dict):
    """Float value of ``e`` and the magnitude of the terms it is computed from.

    The magnitude scales what rounding in *any* evaluation order can do to the value, to first
    order: |v| for numbers and symbols, the sum of the term magnitudes for a sum,
    Σ_i mag(f_i)·Π_{j≠i}|f_j| for a product, |f| + |f'|·mag(arg) for a power or function
    (+ |f·ln b|·mag(exponent) for a symbolic exponent), the selected branch of a Piecewise (or ITE), the
    larger of Max/Min.  A SymPy node it does not know is an error (extend it rather than guess).
    """
    if e in memo:
        return memo[e]
    if e is sp.true or e is sp.false:
        out = (bool(e), None)
    elif isinstance(e, sp.Symbol):
        v = env[e]
        out = (v, abs(v))
    elif isinstance(e, (sp.Number, sp.NumberSymbol)):   # NumberSymbol: pi in the saturating tyre's sine
        v = float(e)
        out = (v, abs(v))
    elif isinstance(e, sp.Add):
        parts = [_value_and_magnitude(a, env, memo) for a in e.args]
        out = (math.fsum(v for v, _ in parts), sum(m for _, m in parts))
    elif isinstance(e, sp.Mul):
        parts = [_value_and_magnitude(a, env, memo) for a in e.args]
        vals = [abs(v) for v, _ in parts]
        out = (math.prod(v for v, _ in parts),
               sum(m * math.prod(vals[:i] + vals[i + 1:]) for i, (_, m) in enumerate(parts)))
    elif isinstance(e, sp.Pow):
        (b, mb), (x, mx) = (_value_and_magnitude(a, env, memo) for a in e.args)
        v = b ** x
        m = abs(v) + abs(x * b ** (x - 1)) * mb
        if not e.exp.is_Number:
            m += abs(v * math.log(abs(b))) * mx
        out = (v, m)
    elif isinstance(e, sp.Piecewise):
        out = (math.nan, math.nan)
        for expr, cond in e.args:
            if _value_and_magnitude(cond, env, memo)[0]:
                out = _value_and_magnitude(expr, env, memo)
                break
    elif isinstance(e, sp.logic.boolalg.ITE):  # a relational of a Piecewise (the clamp of a measured z1'')
        c, a, b = e.args
        out = _value_and_magnitude(a if _value_and_magnitude(c, env, memo)[0] else b, env, memo)
    elif isinstance(e, (sp.Max, sp.Min)):
        parts = [_value_and_magnitude(a, env, memo) for a in e.args]
        pick = max if isinstance(e, sp.Max) else min
        out = (pick(v for v, _ in parts), max(m for _, m in parts))
    elif isinstance(e, sp.Abs):
        v, m = _value_and_magnitude(e.args[0], env, memo)
        out = (abs(v), m)
    elif isinstance(e, (sp.sign, sp.Heaviside)):
        a = _value_and_magnitude(e.args[0], env, memo)[0]
        h0 = float(e.args[1]) if isinstance(e, sp.Heaviside) and len(e.args) > 1 else 0.5
        v = float(np.sign(a)) if isinstance(e, sp.sign) else 1.0 if a > 0 else 0.0 if a < 0 else h0
        out = (v, abs(v))
    elif e.func in _FUNCTIONS:
        f, df = _FUNCTIONS[e.func]
        a, m = _value_and_magnitude(e.args[0], env, memo)
        out = (f(a), abs(f(a)) + abs(df(a)) * m)
    elif type(e).__name__ == "two_stage_x":   # the helper's value; the rounding of its inputs, scaled by x's O(1)
        args = [_value_and_magnitude(a, env, memo)[0] for a in e.args]
        v = _two_stage_x(*args)
        out = (v, 10.0 * (1.0 + abs(v)))
    elif type(e) in _RELATIONS:
        a, b = (_value_and_magnitude(x, env, memo)[0] for x in e.args)
        out = (_RELATIONS[type(e)](a, b), None)
    elif isinstance(e, (sp.And, sp.Or)):
        vals = [_value_and_magnitude(a, env, memo)[0] for a in e.args]
        out = (all(vals) if isinstance(e, sp.And) else any(vals), None)
    elif isinstance(e, sp.Not):
        out = (not _value_and_magnitude(e.args[0], env, memo)[0], None)
    else:
        raise TypeError(f"magnitude of {type(e).__name__} not implemented: {e}")
    memo[e] = out
    return out


# -- cases ------------------------------------------------------------------------------------
def _closed(model: DerivedModel, matrix):
    """``matrix`` with the rate symbols of internal states (``<w>_dot``) replaced by their xdot.

    M, C, K, F are functions of (x, u, p) in the generated signature; a jack rate ``d_dot`` that
    the mechanical extraction leaves in F can only mean the derived xdot of state ``d``.
    """
    known = {q.symbol for q in (*model.states, *model.inputs, *model.parameters)}
    rates = {sp.Symbol(f"{s.name}_dot", real=True): model.xdot[i] for i, s in enumerate(model.states)}
    stray = set().union(*(e.free_symbols for e in matrix)) - known
    unknown = stray - set(rates)
    assert not unknown, f"{model.name}: symbols {sorted(map(str, unknown))} are not states, inputs or parameters"
    return matrix.xreplace({s: rates[s] for s in stray})



def _heaviside(x, h0=0.5):
    """SymPy's Heaviside(x, h0) in floats."""
    return 1.0 if x > 0 else 0.0 if x < 0 else float(h0)


@dataclass
class Case:
    """One bundled model: derivation, generated module, random points; lambdified on demand."""

    name: str
    model: DerivedModel
    module: object
    points: list = field(default_factory=list)      # (x, u, p) triples
    _refs: dict = field(default_factory=dict)
    _jacobians: tuple | None = None

    @property
    def symbols(self):
        return ([q.symbol for q in self.model.states], [q.symbol for q in self.model.inputs],
                [q.symbol for q in self.model.parameters])

    def reference(self, group: str, exprs: list):
        """``lambdify((x, u, p), exprs)`` with Python math, cached per group.

        Heaviside (the derivative of a saturation) is a function of its own here: the printer's
        default rewrites it as a Piecewise and folds the Piecewise of its argument into it, which
        grows exponentially with the valve branches inside a measured body acceleration.
        """
        if group not in self._refs:
            self._refs[group] = sp.lambdify(list(self.symbols), exprs,
                                            modules=[{"Heaviside": _heaviside, "two_stage_x": _two_stage_x}, "math"],
                                            cse=False)
        return self._refs[group]

    def jacobians(self):
        """Symbolic A, B: the derivation's, else ``Matrix.jacobian`` of its xdot."""
        if self._jacobians is None:
            m = self.model
            x, u, _ = self.symbols
            self._jacobians = (m.A, m.B) if m.A is not None else (m.xdot.jacobian(x), m.xdot.jacobian(u))
        return self._jacobians


def expanded(model: DerivedModel) -> DerivedModel:
    """``model`` with its tables' knots appended to the parameters (their order in p) and every
    table lookup written as its ramp sum over them (:meth:`DerivedModel.expand_tables`)."""
    if not model.tables:
        return model
    return dataclasses.replace(model, parameters=[*model.parameters, *model.table_entries()],
                               xdot=model.expand_tables(model.xdot),
                               outputs=[(q, model.expand_tables(e)) for q, e in model.outputs], tables=[])


def _build_case(name: str) -> Case:
    model = expanded(assemble(MODELS[name]()))
    case = Case(name, model, load_module(name))
    runtime = sim.Model(name)
    rng = np.random.default_rng([SEED, zlib.crc32(name.encode())])
    for k in range(len(AMPLITUDES)):
        p = draw_parameters(runtime, rng)
        x, u = draw_point(model, p, rng, k)
        case.points.append((x, u, p))
    return case


@pytest.fixture(scope="module")
def cases():
    """name -> Case; each model is derived once per module."""
    cache: dict[str, Case] = {}

    def get(name: str) -> Case:
        if name not in cache:
            cache[name] = _build_case(name)
        return cache[name]

    return get


def assert_matches(case: Case, group: str, labels: list[str], exprs: list, generated) -> None:
    """``generated(x, u, p)`` (flat array) equals ``exprs`` at every point of ``case``."""
    assert len(labels) == len(exprs)
    ref = case.reference(group, exprs)
    x_s, u_s, p_s = case.symbols
    failures = []
    for k, (x, u, p) in enumerate(case.points):
        r = np.asarray(ref(x, u, p), dtype=float).ravel()
        g = np.asarray(generated(x, u, p), dtype=float).ravel()
        assert g.shape == r.shape, f"{case.name} {group}: generated shape {g.shape} != derived {r.shape}"
        assert np.all(np.isfinite(r)), f"{case.name} {group}: non-finite reference at point {k}"
        env = dict(zip([*x_s, *u_s, *p_s], map(float, [*x, *u, *p])))
        memo: dict = {}
        vm = [_value_and_magnitude(e, env, memo) for e in exprs]
        value, mag = np.array([v for v, _ in vm], float), np.array([m for _, m in vm], float)
        # the magnitude belongs to the value the reference computed (same branches)
        assert np.all(np.abs(value - r) <= RTOL * mag), f"{case.name} {group}: reference evaluators disagree"
        err = np.abs(g - r)
        for i in np.flatnonzero(~(err <= RTOL * mag)):
            failures.append(f"  point {k}: {labels[i]}: generated {float(g[i])!r}, derived {float(r[i])!r}, "
                            f"|diff| {err[i]:.3g}, terms {mag[i]:.3g}")
    assert not failures, (f"{case.name}: {len(failures)} {group} entries differ from the derivation "
                          f"(beyond {RTOL:g} of the term magnitude):\n" + "\n".join(failures[:20]))


def _matrix_labels(name: str, rows, cols) -> list[str]:
    return [f"{name}[{r}, {c}]" for r in rows for c in cols]


def _flat(*matrices) -> np.ndarray:
    return np.concatenate([np.asarray(m, dtype=float).ravel() for m in matrices])


def _params(extra_marks=None):
    out = []
    for n in MODELS:
        marks = [pytest.mark.slow] if n in SLOW else []
        marks += (extra_marks or {}).get(n, [])
        out.append(pytest.param(n, marks=marks))
    return out


MODEL_NAMES = _params()
MCK_MODEL_NAMES = _params()


# -- tests ------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", MODEL_NAMES)
def test_interface_matches_derivation(name, cases):
    """Same state, input, parameter and output names and order; generated/ from this tree."""
    case = cases(name)
    m, mod = case.model, case.module
    assert Path(mod.__file__).resolve().parent.parent == Path(derive.__file__).resolve().parent.parent, \
        "generated/ and derive/ are imported from different trees (check PYTHONPATH)"
    scalars = m.parameters[:len(mod.PARAMETERS)]   # then the table knots (expanded)
    for table, quantities in ((mod.STATES, m.states), (mod.INPUTS, m.inputs),
                              (mod.PARAMETERS, scalars), (mod.OUTPUTS, [q for q, _ in m.outputs])):
        assert [(r[0], r[1]) for r in table] == [(q.name, q.unit) for q in quantities]
    assert list(sim.Model(name).parameter_names) == [q.name for q in m.parameters]
    assert mod.LINEAR == m.linear
    f = mod.build_dynamics()
    assert f.name_in() == ["t", "x", "u", "p"]
    assert f.name_out() == ["xdot", *(q.name for q, _ in m.outputs)]
    assert mod.build_jacobians().name_out() == ["A", "B"]
    assert hasattr(mod, "build_mck") == (m.M is not None)


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_dynamics_equal_derivation(name, cases):
    """xdot and every named output of build_dynamics() equal the lambdified derivation."""
    case = cases(name)
    m = case.model
    f = case.module.build_dynamics()
    labels = [f"xdot[{q.name}]" for q in m.states] + [q.name for q, _ in m.outputs]
    exprs = list(m.xdot) + [e for _, e in m.outputs]
    assert_matches(case, "dynamics", labels, exprs, lambda x, u, p: _flat(*f(0.37, x, u, p)))


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_jacobians_equal_derivation(name, cases):
    """A and B of build_jacobians() equal the symbolic Jacobians of the derived xdot."""
    case = cases(name)
    m = case.model
    A, B = case.jacobians()
    x_names, u_names = [q.name for q in m.states], [q.name for q in m.inputs]
    labels = _matrix_labels("A", x_names, x_names) + _matrix_labels("B", x_names, u_names)
    jac = case.module.build_jacobians()
    assert_matches(case, "jacobians", labels, [*A, *B], lambda x, u, p: _flat(*jac(x, u, p)))


@pytest.mark.parametrize("name", MCK_MODEL_NAMES)
def test_mck_equal_derivation(name, cases):
    """M, C, K, F of build_mck() equal the derived mechanical matrices (linear mechanisms)."""
    case = cases(name)
    m = case.model
    if m.M is None:
        assert not hasattr(case.module, "build_mck")
        pytest.skip(f"{name}: nonlinear mechanism, no M, C, K, F")
    q = [c.name for c in m.coordinates]
    mats = [_closed(m, getattr(m, k)) for k in ("M", "C", "K", "F")]
    labels = [lab for k in ("M", "C", "K") for lab in _matrix_labels(k, q, q)] + [f"F[{n}]" for n in q]
    mck = case.module.build_mck()
    assert_matches(case, "mck", labels, [e for mat in mats for e in mat], lambda x, u, p: _flat(*mck(x, u, p)))
