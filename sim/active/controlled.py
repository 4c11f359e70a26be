"""A linear dynamic controller in the nonlinear servo-jack gear: closed-loop time simulation.

With Kp = 1, Ki = Kd = 0 and every selection weight ``w_*`` and static gain ``Ks_*`` zero, the PID
block's raw command is u_raw = r: its reference r *is* the spool command, saturated at ±x_v,max by
the valve (derive/controllers.py).  A :class:`LinearController` (e.g. the LQG of
:func:`sim.active.bound.h2_bound`) closes the loop through r on the gear's outputs y(x)::

    xc' = A xc + B y(x),    r = C xc + D y(x).

The loop is composed symbolically from the generated ``f(t, x, u, p)`` (a sensor row that depends on
r, an algebraic loop, is refused), the controller matrices as parameters (one compiled RK4 loop per
model, sensors and order), and run by :func:`sim.numerics.integrate.build_simulator`: RK4 on the
runway sampled at the stage times with h·|λ|max ≤ 0.05 at rest, or CVODES where that needs more than
:data:`~sim.numerics.integrate.MAX_RK4_STEPS_PER_S` steps per second (an LQG's spool pole ~10⁵ 1/s).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from functools import lru_cache

import casadi as ca
import numpy as np

from ..core import metrics as M
from ..core.comfort import weighted
from ..core.model import Model, as_model
from ..errors import InputError, IntegrationError
from ..numerics.integrate import MAX_RK4_STEPS_PER_S, RK4_H_LAMBDA, build_simulator, locate_cvodes_failure, rk4_substeps
from ..runway import Bump, RandomRunway, RunwayInput
from ..simulation.result import SimulationResult
from ..simulation.simulate import grid_steps, initial_state
from ..simulation.validity import warn_outside_limits
from .bound.lqg import CONTROLLER_PARAMETERS, COMMAND
from .bound.stationary import servo_model

__all__ = ["LinearController", "simulate_controlled", "controller_figures", "pass_through_parameters"]

#: the PID settings that make the reference r the raw spool command (u_raw = r); run-time stability check off
PASS_THROUGH = {**{k: 0.0 for k in CONTROLLER_PARAMETERS}, "Kp": 1.0, "require_stable": 0.0}
#: output holding the controller's command r = C xc + D y [m of spool command]
COMMAND_OUTPUT = "controller_command"
#: the figures' bump (the active study's: 0.10 m × 44 m 1-cosine at 55 m/s from 0.5 s) and its run length [s]
BUMP, BUMP_T_END = Bump(height=0.10), 10.0
#: the figures' random runway (sim/active/study.py RANDOM: class C, 55 m/s, 30 s, seed 1) and its run length [s]
RANDOM_RUNWAY, RANDOM_T_END = RandomRunway("C", 55.0, duration=30.0, seed=1), 30.0


@dataclass(frozen=True, eq=False)
class LinearController:
    """A linear controller from model outputs to the spool command: xc' = A xc + B y, r = C xc + D y [SI].

    Parameters
    ----------
    A : array_like, shape (nc, nc)
        [1/s]; nc = 0 (``np.zeros((0, 0))``) is a static gain r = D y.
    B : array_like, shape (nc, ns)
    C : array_like, shape (1, nc)
    D : array_like, shape (1, ns)
        [m of command per unit of each signal].
    sensors : tuple of str
        The ns model outputs read, in B's and D's column order (a name of the model's
        ``EXTRA["sensors"]`` is read from its output: ``jack_displacement`` → ``jack_extension``).
    name : str
        Label of the runs.

    Raises
    ------
    InputError
        Shapes that do not fit each other, non-finite entries, no or repeated sensors.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    sensors: tuple
    name: str = "controller"

    def __post_init__(self):
        sensors = (self.sensors,) if isinstance(self.sensors, str) else tuple(self.sensors)
        if not sensors or not all(isinstance(s, str) and s for s in sensors) or len(set(sensors)) != len(sensors):
            raise InputError(f"LinearController.sensors must be one or more distinct output names, got {self.sensors!r}")
        if not isinstance(self.name, str):
            raise InputError(f"LinearController.name must be a string, got {self.name!r}")
        try:
            mats = {k: np.array(getattr(self, k), dtype=float) for k in "ABCD"}
        except (TypeError, ValueError) as exc:
            raise InputError(f"LinearController {self.name!r}: A, B, C, D must be real arrays ({exc})") from None
        nc = mats["A"].shape[0] if mats["A"].size else 0
        expected = {"A": (nc, nc), "B": (nc, len(sensors)), "C": (1, nc), "D": (1, len(sensors))}
        for k, mat in mats.items():  # empty blocks of a static gain and single rows C, D given flat are reshaped
            if mat.size == 0 == math.prod(expected[k]) or (k in "CD" and mat.ndim == 1 and mat.size == expected[k][1]):
                mats[k] = mat.reshape(expected[k])
        found = {k: mat.shape for k, mat in mats.items()}
        if found != expected:
            raise InputError(f"LinearController {self.name!r}: expected shapes {expected} (nc = {nc} states, "
                             f"ns = {len(sensors)} sensors {sensors}), found {found}")
        for k, mat in mats.items():
            if not np.all(np.isfinite(mat)):
                raise InputError(f"LinearController {self.name!r}: {k} must be finite, found {mat.tolist()}")
            object.__setattr__(self, k, mat)
        object.__setattr__(self, "sensors", sensors)

    @property
    def order(self) -> int:
        """Number of controller states nc."""
        return self.A.shape[0]

    def vector(self) -> np.ndarray:
        """A, B, C, D flattened column-major, the closed loop's extra parameters, shape (nc² + nc·ns + nc + ns,)."""
        return np.concatenate([mat.ravel(order="F") for mat in (self.A, self.B, self.C, self.D)])


class _ClosedLoop:
    """The model closed by a controller of order ``nc`` on ``outputs``: what the simulators need of a model.

    States: the model's, then ``xc_1`` … ``xc_nc``; inputs: the model's but r; parameters: the
    model's, then the controller's :meth:`LinearController.vector`; outputs: the model's, then
    :data:`COMMAND_OUTPUT`.
    """

    def __init__(self, m: Model, nc: int, outputs: tuple):
        self.name = f"{m.name}_lin{nc}_" + "_".join(str(m.output_names.index(o)) for o in outputs)
        self.alias = f"{m.alias} + linear controller"
        self.state_names = (*m.state_names, *(f"xc_{i + 1}" for i in range(nc)))
        self.input_names = tuple(n for n in m.input_names if n != COMMAND)
        self.output_names = (*m.output_names, COMMAND_OUTPUT)
        ns, nx, npm = len(outputs), len(m.state_names), len(m.parameter_names)
        self.parameter_names = (*m.parameter_names, *(f"ctrl_{i}" for i in range(nc * nc + nc * ns + nc + ns)))
        t, x, u = ca.SX.sym("t"), ca.SX.sym("x", nx + nc), ca.SX.sym("u", len(self.input_names))
        p, r = ca.SX.sym("p", len(self.parameter_names)), ca.SX.sym(COMMAND)
        values = dict(zip(self.input_names, ca.vertsplit(u))) if self.input_names else {}
        uf = ca.vertcat(*[r if n == COMMAND else values[n] for n in m.input_names])
        outs = m.dynamics(t, x[:nx], uf, p[:npm])
        y = ca.vertcat(*[outs[1 + m.output_names.index(o)] for o in outputs])
        looped = [o for o, row in zip(outputs, ca.vertsplit(y)) if ca.depends_on(row, r)]
        if looped:
            raise InputError(f"model {m.alias!r}: the sensor output(s) {looped} depend on the command r (an algebraic "
                             "loop); expected outputs of the states and the runway only")
        ends = [int(e) for e in np.cumsum([npm, nc * nc, nc * ns, nc, ns])]  # LinearController.vector blocks
        A, B, C, D = (ca.reshape(p[a:b], *shape) for a, b, shape in
                      zip(ends[:-1], ends[1:], ((nc, nc), (nc, ns), (1, nc), (1, ns))))
        xc = x[nx:]
        cmd = ca.mtimes(C, xc) + ca.mtimes(D, y)
        closed = ca.substitute(list(outs), [r], [cmd])
        xdot = ca.vertcat(closed[0], ca.mtimes(A, xc) + ca.mtimes(B, y))
        self.dynamics = ca.Function(self.name, [t, x, u, p], [xdot, *closed[1:], cmd],
                                    ["t", "x", "u", "p"], ["xdot", *self.output_names])
        self.jacobians = ca.Function(f"{self.name}_jacobians", [x, u, p],
                                     [ca.jacobian(ca.substitute(xdot, t, 0.0), v) for v in (x, u)])


@lru_cache(maxsize=32)
def _closed_loop(m: Model, nc: int, outputs: tuple) -> _ClosedLoop:
    """The (cached, so that its compiled loop is reused) closed loop of ``m`` and a controller's shape."""
    return _ClosedLoop(m, nc, outputs)


def _sensor_outputs(m: Model, sensors: tuple) -> tuple:
    """The model output each sensor name reads (an output itself, or an ``EXTRA["sensors"]`` name)."""
    table = {e["name"]: e["output"] for e in m.module.EXTRA.get("sensors", ())}
    out = tuple(s if s in m.output_names else table.get(s) for s in sensors)
    unknown = [s for s, o in zip(sensors, out) if o is None]
    if unknown:
        raise InputError(f"unknown sensor(s) {unknown} of model {m.alias!r}; expected outputs "
                         f"{', '.join(m.output_names)} or sensor names {', '.join(table)}")
    return out


def pass_through_parameters(m: Model, params=None):
    """``params`` with the PID set so that the reference r is the raw spool command (:data:`PASS_THROUGH`).

    Parameters
    ----------
    m : Model
        A quarter gear with a servo jack and a PID block.
    params : ParameterGroup, optional
        Its parameters (default the model's); PID gains, weights and static gains must be at the
        model's defaults or at the pass-through values.

    Returns
    -------
    ParameterGroup

    Raises
    ------
    InputError
        ``params`` sets a controller parameter to anything else (the controller replaces the PID).
    """
    if not isinstance(m, Model):
        raise InputError(f"expected a sim.Model (a quarter gear with a servo jack and a PID), got {type(m).__name__}")
    m = servo_model(m)
    prm, default = m.params(params), m.params()
    names = [k for k in PASS_THROUGH if k in m.params_class.names()]
    bad = {k: getattr(prm, k) for k in names if k != "require_stable"
           and getattr(prm, k) not in (getattr(default, k), PASS_THROUGH[k])}
    if bad:
        raise InputError(f"params set the PID parameters {bad}; the linear controller replaces the PID, which runs "
                         f"with {({k: PASS_THROUGH[k] for k in bad})}: expected the model's defaults or those values")
    return m.params(prm, **{k: PASS_THROUGH[k] for k in names})


def simulate_controlled(model, controller: LinearController, runway: RunwayInput, *, t_end: float, dt: float = 1e-3,
                        params=None, method: str | None = None, substeps: int | None = None, rtol: float = 1e-8,
                        atol: float = 1e-10, jit: bool = True) -> SimulationResult:
    """Simulate the nonlinear servo gear closed by a linear controller through its spool command.

    Parameters
    ----------
    model : str or Model
        A quarter gear with a servo jack and a PID block (``"active"``).
    controller : LinearController
    runway : RunwayInput
        Profile under the tyre.
    t_end : float
        Run length [s]; a whole number (≥ 2) of ``dt``.
    dt : float
        Output interval [s]. Default 1e-3.
    params : ParameterGroup, optional
        The gear's parameters (default the model's), with :func:`pass_through_parameters` applied.
    method : {"rk4", "cvodes"}, optional
        Default RK4 (h·|λ|max ≤ 0.05 of the closed loop at rest), or CVODES when that needs more
        than :data:`~sim.numerics.integrate.MAX_RK4_STEPS_PER_S` steps per simulated second.
    substeps : int, optional
        RK4 steps per output interval (default from the rule above).
    rtol, atol : float
        CVODES tolerances.
    jit : bool
        Compile the RK4 loop to C.

    Returns
    -------
    SimulationResult
        ``states``: the gear's (the controller's in ``outputs["xc_i"]``); ``outputs``: the model's
        (``control_raw`` = r, ``control`` = sat(r)) and ``controller_command`` r [m]; ``inputs``:
        ``y``, ``y_dot`` and ``r``; ``info``: method, substeps, ``closed_loop_max_real_eig`` [1/s] at
        rest.  Its ``metrics()`` modes are those of the gear without the controller.

    Raises
    ------
    InputError
        A model without a servo jack and PID, an unknown or looped sensor, bad grid or params.
    IntegrationError
        The integrator failed or produced non-finite values.
    """
    m = servo_model(as_model(model))
    if not isinstance(controller, LinearController):
        raise InputError(f"controller must be a sim.active.controlled.LinearController, got {type(controller).__name__}")
    if not isinstance(runway, RunwayInput):
        raise InputError(f"runway must be a RunwayInput (sim.runway), got {type(runway).__name__}")
    if method not in (None, "rk4", "cvodes"):
        raise InputError(f"method must be 'rk4' or 'cvodes' (or None: chosen by stiffness), got {method!r}")
    if substeps is not None and (isinstance(substeps, bool) or not isinstance(substeps, int) or substeps < 1):
        raise InputError(f"substeps must be a whole number >= 1, got {substeps!r}")
    if not all(isinstance(v, float) and 0 < v < 1 for v in (rtol, atol)):
        raise InputError(f"rtol and atol must be floats in (0, 1), got {rtol!r}, {atol!r}")
    n = grid_steps(t_end, dt)
    prm = pass_through_parameters(m, params)
    m = m.fit(prm)
    cl = _closed_loop(m, controller.order, _sensor_outputs(m, controller.sensors))
    p = np.concatenate([m.parameter_vector(prm), controller.vector()])
    ground = [g for g in cl.input_names if f"{g}_dot" in cl.input_names]
    x0 = np.concatenate([initial_state(m, prm, {ground[0]: runway}), np.zeros(controller.order)])
    lam = np.linalg.eigvals(np.array(cl.jacobians(x0, np.zeros(len(cl.input_names)), p)[0]))
    if method is None:
        method = "rk4" if np.abs(lam).max() / RK4_H_LAMBDA <= MAX_RK4_STEPS_PER_S else "cvodes"
    if method == "rk4" and substeps is None:
        substeps = rk4_substeps(cl, p, x0, dt)
    key = (((ground[0], runway),), ())
    sim = build_simulator(cl, key, n, float(dt), method, substeps or 1, rtol, atol, min(1e-2, 10 * dt), jit)
    t0 = time.perf_counter()
    try:
        X, Y, U = sim(x0, p)
    except RuntimeError as exc:
        if method != "cvodes":
            raise IntegrationError(f"{method} run of {m.alias!r} with controller {controller.name!r} failed: {exc}") from exc
        ta, tb, xa = locate_cvodes_failure(cl, key, n, float(dt), x0, p, rtol, atol, min(1e-2, 10 * dt))
        state = ", ".join(f"{s}={v:.4g}" for s, v in zip(cl.state_names, xa))
        raise IntegrationError(f"{method} run of {m.alias!r} with controller {controller.name!r} failed between "
                               f"t = {ta:.6g} s and {tb:.6g} s; state at t = {ta:.6g} s: {state}") from exc
    wall = time.perf_counter() - t0
    tgrid = dt * np.arange(n + 1)
    if not (np.all(np.isfinite(X)) and np.all(np.isfinite(Y))):
        k = int(np.argmax(~(np.all(np.isfinite(X), axis=0) & np.all(np.isfinite(Y), axis=0))))
        raise IntegrationError(f"{method} run of {m.alias!r} with controller {controller.name!r} produced non-finite "
                               f"values at t = {tgrid[k]:.6g} s; check the controller (is the loop stable?)")
    nx = len(m.state_names)
    outputs = {**dict(zip(cl.output_names, Y)), **dict(zip(cl.state_names[nx:], X[nx:]))}
    result = SimulationResult(
        model=m, params=prm, t=tgrid, states=dict(zip(m.state_names, X[:nx])), outputs=outputs,
        inputs={**dict(zip(cl.input_names, U)), COMMAND: Y[cl.output_names.index(COMMAND_OUTPUT)]},
        excitation_start=min(runway.breakpoints(), default=0.0), about_initial=not m.rests_at_zero(prm),
        info={"method": method, "substeps": substeps if method == "rk4" else 1, "dt": dt, "rtol": rtol, "atol": atol,
              "wall_time_s": wall, "compiled": bool(getattr(sim, "compiled", False)), "controller": controller.name,
              "closed_loop_max_real_eig": float(lam.real.max())},
        label=controller.name)
    warn_outside_limits(result)
    return result


def controller_figures(model, controller: LinearController, *, params=None, method: str | None = None) -> dict:
    """A controller's figures on the 0.10 m bump (10 s) and the 30 s class-C runway at 55 m/s (seed 1).

    Parameters
    ----------
    model : str or Model
        A quarter gear with a servo jack and a PID block.
    controller : LinearController
    params : ParameterGroup, optional
        As for :func:`simulate_controlled`.
    method : {"rk4", "cvodes"}, optional
        As for :func:`simulate_controlled`.

    Returns
    -------
    dict of str to float
        ``bump_wk_rms_m_s2`` and ``random_wk_rms_m_s2`` (RMS of :func:`sim.core.comfort.weighted` body
        acceleration over the run [m/s²], as ``case_values`` of :mod:`sim.active.study`),
        ``bump_peak_stroke_m``, ``bump_peak_spool_m``, ``random_rms_spool_m`` [m] and
        ``random_saturated_fraction`` (share of output samples with |u_raw| ≥ x_v,max [-]).
    """
    runs = {key: simulate_controlled(model, controller, rw, t_end=te, params=params, method=method)
            for key, rw, te in (("bump", BUMP, BUMP_T_END), ("random", RANDOM_RUNWAY, RANDOM_T_END))}
    wk = {k: math.sqrt(float(np.mean(weighted(r.t, r.outputs["body_acceleration"]) ** 2))) for k, r in runs.items()}
    bump, rnd = runs["bump"], runs["random"]
    xv_max = float(getattr(rnd.params, rnd.model.module.EXTRA.get("limit", "xv_max")))
    return {"bump_wk_rms_m_s2": wk["bump"], "random_wk_rms_m_s2": wk["random"],
            "bump_peak_stroke_m": M.peak(bump.outputs["stroke"]), "bump_peak_spool_m": M.peak(bump.outputs["spool"]),
            "random_rms_spool_m": M.rms(rnd.t, rnd.outputs["spool"]),
            "random_saturated_fraction": float(np.mean(np.abs(rnd.outputs["control_raw"]) >= xv_max))}
