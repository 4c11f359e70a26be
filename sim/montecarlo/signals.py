"""What a Monte Carlo run monitors, and which models the fixed-step batch can run.

* :func:`ground_inputs`: a model's runway inputs (``y`` with a ``y_dot`` partner; one per gear
  for a multi-gear aircraft model, :func:`is_aircraft`);
* :func:`monitored_signals`: the signals whose peak and RMS become the per-sample metrics,
  :data:`SIGNALS` of a quarter model or :func:`aircraft_signals`, and
  :func:`signal_expressions`, their CasADi column;
* :func:`check_batchable`: the models :class:`~sim.montecarlo.engines.rk4.BatchSimulator` accepts.
"""

from __future__ import annotations

import casadi as ca

from ..errors import InputError

#: monitored signals of quarter models: (name, kind, source name, unit suffix of the metric keys)
SIGNALS = (
    ("body_acceleration", "output", "body_acceleration", "m_s2"),
    ("body_displacement", "state", "z1", "m"),
    ("stroke", "output", "stroke", "m"),
    ("tyre_force", "output", "tyre_force", "N"),
    ("tyre_deflection", "output", "tyre_deflection", "m"),
)


def ground_inputs(model) -> list[str]:
    """Names of the model's runway inputs (``y`` with a ``y_dot`` partner).

    Parameters
    ----------
    model : sim.core.model.Model

    Returns
    -------
    list of str
    """
    return [n for n in model.input_names if f"{n}_dot" in model.input_names]


def is_aircraft(model) -> bool:
    """True for a multi-gear aircraft model (kind ``"aircraft"``, with declared gears).

    Parameters
    ----------
    model : sim.core.model.Model

    Returns
    -------
    bool
    """
    return getattr(model, "kind", None) == "aircraft" and bool(model.params_class.GEARS)


def aircraft_signals(model) -> list[tuple]:
    """Monitored signals of a multi-gear aircraft model (peak and RMS of each become metrics).

    In order: CG heave acceleration ``body_acceleration`` [m/s²], ``pitch_acceleration``
    [rad/s²] (, ``roll_acceleration``), CG heave ``body_displacement`` [m], ``pitch_angle``
    [rad] (, ``roll_angle``), the vertical acceleration at every declared fuselage station
    (``station_<name>_acceleration`` [m/s²], a_z = z1'' + (x − x_cg) θ'' − (y − y_cg) φ'', the
    quantity of :func:`sim.aircraft.response.station_acceleration`), then per gear g
    ``stroke_<g>`` [m], ``strut_force_<g>`` [N] (the dynamic gear load on the airframe, about the
    static load), ``tyre_force_<g>`` [N] and ``tyre_deflection_<g>`` [m] (dynamic, about
    static equilibrium).

    Parameters
    ----------
    model : sim.core.model.Model
        An aircraft model (:func:`is_aircraft`).

    Returns
    -------
    list of tuple
        ``(name, kind, source, unit suffix)``; kind ``"output"`` / ``"state"`` with the source
        name, or ``"station"`` with the source ``(x, y)`` [m].
    """
    cls = model.params_class
    outs, states = model.output_names, model.state_names
    sig = [("body_acceleration", "output", "body_acceleration", "m_s2"),
           ("pitch_acceleration", "output", "pitch_acceleration", "rad_s2")]
    if "roll_acceleration" in outs:
        sig.append(("roll_acceleration", "output", "roll_acceleration", "rad_s2"))
    sig.append(("body_displacement", "state", "z1", "m"))
    sig.append(("pitch_angle", "state", "theta", "rad"))
    if "phi" in states:
        sig.append(("roll_angle", "state", "phi", "rad"))
    for name, x, y in cls.STATIONS:
        sig.append((f"station_{name}_acceleration", "station", (float(x), float(y)), "m_s2"))
    for g in cls.gear_names():
        for base, unit in (("stroke", "m"), ("strut_force", "N"), ("tyre_force", "N"), ("tyre_deflection", "m")):
            if f"{base}_{g}" in outs:
                sig.append((f"{base}_{g}", "output", f"{base}_{g}", unit))
    return [s for s in sig if s[1] == "station" or s[2] in (outs if s[1] == "output" else states)]


def monitored_signals(model) -> list[tuple]:
    """The signals whose peak and RMS a Monte Carlo run records for ``model``.

    Parameters
    ----------
    model : sim.core.model.Model

    Returns
    -------
    list of tuple
        ``(name, kind, source, unit suffix)``: :data:`SIGNALS` that a quarter model has, or
        :func:`aircraft_signals` for an aircraft model.
    """
    if is_aircraft(model):
        return aircraft_signals(model)
    return [s for s in SIGNALS if (s[2] in model.output_names if s[1] == "output" else s[2] in model.state_names)]


def signal_expressions(model, signals, x, outs, p):
    """The monitored signals as one CasADi column from a state, the dynamics outputs and parameters.

    Parameters
    ----------
    model : sim.core.model.Model
    signals : sequence of tuple
        From :func:`monitored_signals`.
    x : casadi.SX or casadi.MX, shape (nx,)
        State.
    outs : sequence
        ``model.dynamics(t, x, u, p)`` (``xdot`` first, then the outputs in model order).
    p : casadi.SX, casadi.MX or casadi.DM, shape (np,)
        Parameters (station accelerations use ``x_cg`` (, ``y_cg``)).

    Returns
    -------
    casadi.SX or casadi.MX, shape (len(signals),)
    """
    vals = []
    for _, kind, src, _ in signals:
        if kind == "state":
            vals.append(x[model.state_names.index(src)])
        elif kind == "station":  # a_z = z1'' + (x - x_cg) theta'' - (y - y_cg) phi''
            xs, ys = src
            a = (outs[1 + model.output_names.index("body_acceleration")]
                 + (xs - p[model.parameter_names.index("x_cg")]) * outs[1 + model.output_names.index("pitch_acceleration")])
            if "roll_acceleration" in model.output_names:
                a = a - (ys - p[model.parameter_names.index("y_cg")]) * outs[1 + model.output_names.index("roll_acceleration")]
            vals.append(a)
        else:
            vals.append(outs[1 + model.output_names.index(src)])
    return ca.vertcat(*vals)


def check_batchable(model) -> None:
    """Raise :class:`InputError` unless ``model`` can run through the fixed-step batch path.

    Parameters
    ----------
    model : sim.core.model.Model
    """
    if model.default_integrator != "rk4":
        extra = (" (an aircraft model with oleo gears: per-gear delayed runways are implemented in the "
                 "fixed-step RK4 batch only, the per-sample CVODES path handles one tyre)"
                 if len(ground_inputs(model)) > 1 else "")
        raise InputError(
            f"model {model.alias!r} declares the {model.default_integrator!r} integrator (stiff or "
            "switching dynamics); the Monte Carlo batch path integrates with fixed-step RK4 only, "
            f"expected a model whose default integrator is 'rk4'{extra}")
    ground = ground_inputs(model)
    if not ground:
        raise InputError(f"Monte Carlo batch needs a model with a tyre input (y with y_dot), model "
                         f"{model.alias!r} has inputs {list(model.input_names)}")
    if len(ground) > 1:
        if not is_aircraft(model):
            raise InputError(f"Monte Carlo batch of a model with {len(ground)} tyre inputs {ground} needs the "
                             f"gear positions of an aircraft model (kind 'aircraft'), model "
                             f"{model.alias!r} has {getattr(model.params_class, '__name__', model.params_class)}")
        expected = [f"y_{g}" for g in model.params_class.gear_names()]
        if sorted(ground) != sorted(expected):
            raise InputError(f"aircraft model {model.alias!r}: expected tyre inputs {expected} (one per gear), "
                             f"found {ground}")
