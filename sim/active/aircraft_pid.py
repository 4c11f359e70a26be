"""Joint PID tuning of every controlled gear of a multi-gear aircraft (IPOPT, exact derivatives).

The 16-state loops use the Lyapunov form of the stability-margin constraint
(:mod:`sim.active.stability`): the Routh array of a degree-16 polynomial with poles from 0.3 to
500 rad/s is numerically unusable.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Mapping

import numpy as np

from ..aircraft.runway import gear_runways
from ..errors import InputError
from ..core.model import Model, as_model, bundled_models
from ..runway import Bump, RunwayInput
from ..core.traits import feedback_weights
from ..simulation.simulate import simulate
from .gains import pid_signal_rms, stabilising_start, tuning_basis, zn_start
from .options import DEFAULT, DesignSpec, SolverOptions, ShootingGrid, call_options, check_settle_window
from .result import OptimisationResult, condition_set, pid_result
from .tuning import GainSetup, tune
from .ziegler_nichols import model_argument


def quarter_pid_model(actuator: str) -> Model:
    """The bundled quarter PID model whose actuator (``EXTRA["actuator"]``) is ``actuator``.

    A look-up in the registry of bundled models (the reference that scales an aircraft's gains),
    called by the entry point :func:`optimise_aircraft_pid`; it never resolves a caller's model.

    Parameters
    ----------
    actuator : {"servo", "force"}

    Returns
    -------
    Model

    Raises
    ------
    InputError
        No bundled quarter PID model with that actuator.
    """
    for m in bundled_models(lambda kind, traits: kind == "quarter" and "pid" in traits):
        if m.module.EXTRA.get("actuator") == actuator:
            return m
    raise InputError(f"no bundled quarter PID model with a {actuator!r} actuator to scale the gains by")


def station_signal(params, station=None) -> dict:
    """Objective signal (output name → weight) of the vertical acceleration at a fuselage station.

    a_z = z1'' + (x − x_cg) θ'' − (y − y_cg) φ'' (small angles), the quantity passengers feel.

    Parameters
    ----------
    params : AircraftParams
    station : str or (float, float), optional
        A station of ``type(params).STATIONS`` by name, or its (x, y) [m] in the aircraft
        frame; None: the CG heave acceleration.

    Returns
    -------
    dict of str to float
        Weights of ``body_acceleration``, ``pitch_acceleration`` [m/rad] (, ``roll_acceleration``).

    Raises
    ------
    InputError
        Unknown station name.
    """
    if station is None:
        return {"body_acceleration": 1.0}
    cls = type(params)
    if isinstance(station, str):
        known = {n: (x, y) for n, x, y in cls.STATIONS}
        if station not in known:
            raise InputError(f"unknown station {station!r}; expected one of {', '.join(known) or '(none declared)'}")
        x, y = known[station]
    else:
        x, y = (float(v) for v in station)
    sig = {"body_acceleration": 1.0, "pitch_acceleration": x - params.x_cg}
    if cls.ROLL:
        sig["roll_acceleration"] = -(y - params.y_cg)
    return sig


def aircraft_setup(model: Model, params, runway, station, overrides=None):
    """(Model, parameters, per-gear runways, objective signal) of a small-motion aircraft model.

    Parameters
    ----------
    model : Model
        Resolved by the caller's entry point.
    params : ParameterGroup or None
    runway : RunwayInput or None
        Default ``Bump(height=0.10)`` under the foremost gear.
    station : str or (float, float) or None
        See :func:`station_signal`.
    overrides : dict, optional
        Parameter overrides.

    Returns
    -------
    (Model, ParameterGroup, dict, dict)

    Raises
    ------
    InputError
        Not a Model, not an aircraft, an aircraft on oleo gears, or a runway that is not a RunwayInput.
    """
    m = model_argument(model, "aircraft_setup")
    if m.kind != "aircraft":
        raise InputError(f"model {m.alias!r} is not a multi-gear aircraft model")
    if m.oleo_aircraft:
        raise InputError(f"model {m.alias!r} has oleo gears; the RK4 shooting problem needs a small-motion model")
    runway = Bump(height=0.10) if runway is None else runway
    if not isinstance(runway, RunwayInput):
        raise InputError(f"runway must be a RunwayInput (e.g. Bump(height=0.10)), got {type(runway).__name__}")
    base = m.params(params, **(overrides or {}))
    return m, base, gear_runways(base, runway), station_signal(base, station)


#: IPOPT's "acceptable level" for the aircraft PID problem: with the limited-memory Hessian its
#: dual infeasibility stalls at 1e-2..1e-1 (the active command constraints move between output
#: nodes) while the objective is already stationary (default case: 2.5907..2.5912 over 130
#: iterations); stop when the objective changes < 1e-4 (relative) over 10 consecutive
#: iterations with constraint violations < 1e-4 of their limits (0.2 µm of a 2 mm spool stroke)
AIRCRAFT_ACCEPTABLE = {"acceptable_tol": 1.0, "acceptable_dual_inf_tol": 1.0, "acceptable_iter": 10,
                       "acceptable_constr_viol_tol": 1e-4, "acceptable_compl_inf_tol": 1e-3,
                       "acceptable_obj_change_tol": 1e-4}


#: an aircraft's design defaults: the seed's tuning (no damping floor, no settling band, a command that
#: never saturates); with the floor the 32-state sector form made the default case run for more than
#: 18 minutes here without converging, so the quarter gear's defaults are opt-in
AIRCRAFT_DESIGN = {"objective": "ise", "damping_floor": None, "settle_window": None, "command_headroom": 1.0}
#: an aircraft's RK4 grid: 0.5 ms steps, constraint nodes every 4 steps (2 ms)
AIRCRAFT_GRID = {"h": 0.5e-3, "block": 4}
#: IPOPT's iteration limit of optimise_aircraft_pid
AIRCRAFT_MAX_ITER = 200


def optimise_aircraft_pid(model="pitch_active", feedback: str = "body_displacement", *, objective=DEFAULT,
                          runway: RunwayInput | None = None, t_end=DEFAULT, stroke_limit=DEFAULT, params=None,
                          start=None, h=DEFAULT, max_iter=DEFAULT, tol=DEFAULT, weight_displacement=DEFAULT,
                          stability_margin=DEFAULT, damping_floor=DEFAULT, roughness=DEFAULT, speed=None,
                          settle_window=DEFAULT, command_headroom=DEFAULT, conditions=None, robust=DEFAULT,
                          block=DEFAULT, jit=DEFAULT, verbose=DEFAULT, station=None, spec: DesignSpec | None = None,
                          grid: ShootingGrid | None = None, solver: SolverOptions | None = None,
                          **overrides) -> OptimisationResult:
    """Tune the PID gains of every controlled gear of an aircraft together (IPOPT, exact derivatives).

    Decision variables ``Kp_<g>``, ``Ki_<g>``, ``Kd_<g>`` ≥ 0 of each gear with a controller,
    each scaled by the gain that gives the gear's command limit at its signal's RMS in the passive
    run on the design runway (as :func:`sim.active.optimise.optimise_pid`: a scale for every
    signal), started from half the quarter gear's Ziegler–Nichols gains for the same actuator and
    feedback where they exist, else from a stabilising start found on rays of the scales.
    Constraints at every output node, per gear: |stroke_<g>| ≤ limit and
    |control_raw_<g>| ≤ the command limit (``xv_max`` or ``Fa_max_<g>``); every eigenvalue of
    the whole linearised closed loop with Re < −``stability_margin``, through the Lyapunov
    equation of the shifted loop (:func:`.stability.lyapunov_margin`: a smooth bound on its
    solution's size, which holds the slowest poles slightly inside the margin, and a
    definiteness guard; the Routh conditions of :func:`optimise_pid` are numerically unusable at
    16 states), and damping ratio ≥ ``damping_floor`` (the same form on the sector matrix,
    :func:`.stability.sector_margin`).  IPOPT stops at the acceptable level :data:`AIRCRAFT_ACCEPTABLE`.  The runway
    (default the 0.10 m 1-cosine bump) is under the foremost gear, delayed by distance / speed for
    the others.

    Parameters
    ----------
    model : str or Model
        Aircraft model with PID gears (default ``"pitch_active"``).
    feedback : str
        Measured signal of every gear's PID (at its attachment point), default body displacement.
    stroke_limit : float or dict
        Bound on |stroke| [m], one for all gears or gear name → bound.  Default 0.15.
    start : dict, optional
        Starting gains by parameter name; default half the quarter's ZN gains on every gear
        (the full ZN gains on both gears of the pitch aircraft are slightly unstable: the loops
        couple through pitch), or, for a signal without an ultimate gain (body velocity), a
        stabilising start found on rays of the scales.
    station : str or (float, float), optional
        Objective acceleration at this fuselage station (:func:`station_signal`); default z1''.
    objective, damping_floor, settle_window, command_headroom
        Default the seed's tuning (:data:`AIRCRAFT_DESIGN`: ``"ise"``, no damping floor, no
        settling band, a command that never saturates): the quarter gear's design defaults
        (``"wk"``, 0.25, 2 s, 2) are accepted, but with the floor the 32-state sector form made the
        default aircraft case run for more than 18 minutes here without converging (see the
        performance issue); opt in explicitly.
    h, block, max_iter
        Default 0.5 ms, 4 steps (:data:`AIRCRAFT_GRID`) and 200 iterations.
    objective, runway, t_end, params, h, max_iter, tol, weight_displacement, stability_margin, damping_floor,
    settle_window, command_headroom
        As in :func:`sim.active.optimise.optimise_pid` (``"h2"`` needs one ground input: not for aircraft).
    conditions, robust, block, jit, verbose
        As in :func:`sim.active.optimise.optimise_pid`.
    roughness, speed
        Unused (the stationary objective is for the quarter gear); accepted for one signature.
    spec, grid, solver : DesignSpec, ShootingGrid, SolverOptions, optional
        The settings as objects (:mod:`sim.active.options`), of which the flat keywords above are
        the other spelling (one or the other); fields left at ``DEFAULT`` take this function's defaults.
    **overrides : float
        Parameter overrides of ``model``.

    Returns
    -------
    OptimisationResult
        ``values`` by parameter name; ``objective_reference`` at ``"start"`` and ``"passive"``
        (zero gains); ``constraints`` with the peak stroke and raw command of every gear.

    Raises
    ------
    InputError
        A model without PID gears, an unknown start gain or station, a bad setting, or an option
        object together with one of its flat keywords.
    OptimisationError
        IPOPT did not converge.
    """
    m = as_model(model)
    spec, grid, solver = call_options(spec, grid, solver, dict(
        objective=objective, t_end=t_end, stroke_limit=stroke_limit, h=h, max_iter=max_iter, tol=tol,
        weight_displacement=weight_displacement, stability_margin=stability_margin, damping_floor=damping_floor,
        roughness=roughness, speed=speed, settle_window=settle_window, command_headroom=command_headroom,
        robust=robust, block=block, jit=jit, verbose=verbose))
    spec, grid = spec.with_defaults(**AIRCRAFT_DESIGN), grid.with_defaults(**AIRCRAFT_GRID)
    solver = solver.with_defaults(max_iter=AIRCRAFT_MAX_ITER)
    check_settle_window(spec, grid)
    t_call = time.perf_counter()
    runway = Bump(height=0.10) if runway is None else runway
    m, base, _, signal = aircraft_setup(m, params, runway, station, overrides)
    setup = _aircraft_gains(m, base, feedback, start, spec, signal, runway, grid.t_end)
    conds = tuple(_gear_condition(c, base) for c in condition_set(conditions, runway))
    tuned = tune(setup, conds, spec=spec, grid=grid, solver=solver, ipopt=AIRCRAFT_ACCEPTABLE,
                 objective_as_variable=False)
    return pid_result(tuned, setup, conds, spec.objective, f"optimise_aircraft_pid({m.alias!r}, {feedback!r}, "
                      f"objective={spec.objective!r})", t_call, zn_reference=False,
                      extra_settings={"signal": signal, "feedback": feedback})


def _aircraft_gains(m: Model, base, feedback: str, start, spec: DesignSpec, signal, runway, t_end) -> GainSetup:
    """The aircraft's :class:`GainSetup`: every PID gear's gains, scaled by the passive run, its start and limits."""
    info = m.module.EXTRA["aircraft"]
    gears = [g["name"] for g in info["gears"] if g.get("controller") == "pid"]
    if not gears:
        raise InputError(f"model {m.alias!r} has no gear with a PID controller")
    kinds = {g["name"]: g["strut"] for g in info["gears"]}
    base = base.replace(**{f"{w}_{g}": v for g in gears for w, v in feedback_weights(feedback).items()})
    actuators = {g: "servo" if kinds[g] == "ServoStrut" else "force" for g in gears}
    names = tuple(f"{k}_{g}" for g in gears for k in ("Kp", "Ki", "Kd"))
    ulims = {g: base.xv_max if actuators[g] == "servo" else getattr(base, f"Fa_max_{g}") for g in gears}
    scale = _passive_scales(m, base, gears, ulims, runway, t_end)
    basis = tuning_basis(m, base, names, scale, outputs=None)  # e.g. xi_g + z_g of an integrated body velocity
    if start is None:  # half the quarter's ZN gains (the full ones couple unstably through pitch), else a search
        zn = {a: zn_start(quarter_pid_model(a), quarter_pid_model(a).params(**feedback_weights(feedback),
                                                                          require_stable=0.0), feedback)
              for a in set(actuators.values())}
        if all(v is not None for v in zn.values()):
            th0 = np.array([0.5 * zn[actuators[g]][k] for g in gears for k in ("Kp", "Ki", "Kd")]) / scale
        else:
            th0 = stabilising_start(m, base, names, scale, basis, spec.stability_margin, np.zeros(len(names)),
                                    np.full(len(names), np.inf))[0]
    else:
        st = dict(start)
        for k, v in st.items():
            if k not in names or not (v >= 0):
                raise InputError(f"start gain {k} must be one of {', '.join(names)} and >= 0, got {v!r}")
        th0 = np.array([st.get(n, float(getattr(base, n))) for n in names]) / scale
    stroke_limit = spec.stroke_limit
    limits = dict(stroke_limit) if isinstance(stroke_limit, Mapping) else \
        {g["name"]: float(stroke_limit) for g in info["gears"]}
    return GainSetup(m, base, names, scale, th0, {f"stroke_{g}": v for g, v in limits.items()},
                     {f"control_raw_{g}": spec.command_headroom * v for g, v in ulims.items()}, "lyapunov", signal,
                     basis=basis)


def _passive_scales(m: Model, base, gears, ulims: dict, runway, t_end: float) -> np.ndarray:
    """Each gear's Kp, Ki, Kd scale: the gain giving its command limit at its signal's RMS in the passive run.

    As the quarter gear's (:func:`sim.active.gains.passive_scales`): the measured signal ym of
    each gear, its integral (the PID's xi) and its filtered rate, in the run of the aircraft with
    zero gains over the design runway (under the foremost gear, delayed for the others).
    """
    zero = {f"{k}_{g}": 0.0 for g in gears for k in ("Kp", "Ki", "Kd")}
    res = simulate(m, base.replace(**zero), gear_runways(base, runway), t_end=t_end)
    out = []
    for g in gears:
        for k, r in pid_signal_rms(res, float(getattr(base, f"tau_f_{g}")), f"_{g}").items():
            if not r > 0:
                raise InputError(f"gear {g}: the signal of {k}_{g} is zero in the passive run; give start= gains")
            out.append(ulims[g] / r)
    return np.array(out)


def _gear_condition(c, params):
    """A condition with its runway under the foremost gear mapped to every gear (delayed)."""
    if c.runway is None or isinstance(c.runway, Mapping):
        return c
    return dataclasses.replace(c, runway=gear_runways(params, c.runway))
