"""The conditions of :func:`sim.active.tuning.tune`: each one's problem and objective, and the runs at the start.

The start is checked (within the decay margin, enough damping for the sector form), each condition
gets its shooting problem (or, stationary, its linearised loop) and objective expression, and the
runs at the start and with zero gains give the objectives' reference values; the NLP is assembled
from these by :mod:`sim.active.tuning.nlp`.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from ...covariance import ShapingFilter
from ...errors import InputError
from ...core.metrics import SETTLING_BAND
from ..h2 import closed_loop_matrices, wk_rms_by_frequency, wk_rms_expression
from ..shooting import GainProblem, ShootingProblem
from ..stability import damping_ratios
from ..structure import reduce

#: how far inside the start's least damping ratio ζv starts [-] (the sector form needs a strict start)
START_INSIDE = 0.005


def state_matrix(m, params, setup, th) -> np.ndarray:
    """Numeric closed-loop A at gains θ·scale [1/s], shape (r, r) (without the setup's structural zero modes).

    Parameters
    ----------
    m : Model
    params : ParameterGroup
        The condition's parameters.
    setup : GainSetup
    th : array_like, shape (nθ,)
    """
    values = dict(zip(setup.names, (np.asarray(th) * setup.scale).tolist()))
    return reduce(setup.basis, m.linearise(params.replace(**values), outputs=()).A)[0]


def start_checks(setup, params: dict, margin: float, damping_floor) -> tuple[dict, float | None]:
    """The start's loop matrices, checked to be within the decay margin, and the start ζv of the damping floor.

    Parameters
    ----------
    setup : GainSetup
    params : dict
        Condition name → its parameters.
    margin : float
        Decay-rate margin σ [1/s].
    damping_floor : float or None
        ζmin [-].

    Returns
    -------
    A0 : dict
        Condition name → closed-loop A at the start [1/s].
    zv0 : float or None
        min(ζmin, the start's least ζ − :data:`START_INSIDE`); None without a floor.

    Raises
    ------
    InputError
        A start outside the margin, or too little damping for the sector form.
    """
    th0 = np.asarray(setup.theta0, float)
    A0 = {k: state_matrix(setup.model, p, setup, th0) for k, p in params.items()}
    for k, A in A0.items():
        worst = float(np.linalg.eigvals(A).real.max())
        if not worst < -margin:
            raise InputError(f"the starting gains must be stable with the margin in condition {k!r}: max "
                             f"Re(eigenvalue) must be < {-margin:g} 1/s, got {worst:.6g} 1/s")
    zeta0 = min(float(damping_ratios(A).min()) for A in A0.values())
    zv0 = None if damping_floor is None else min(damping_floor, zeta0 - START_INSIDE)
    if zv0 is not None and zv0 < 0:
        raise InputError(f"the start's least damped closed-loop mode has zeta = {zeta0:.4g}; the damping-sector "
                         f"form needs a start with zeta > {START_INSIDE:g}")
    return A0, zv0


def condition_problems(setup, conditions, params: dict, theta, spec, grid) -> tuple[list, dict]:
    """Every condition's problem and its objective's expression.

    Parameters
    ----------
    setup : GainSetup
    conditions : sequence of Condition
    params : dict
        Condition name → its parameters.
    theta : casadi.MX, shape (nθ, 1)
        The gains' decision variable.
    spec : DesignSpec
        Objective, margin, roughness and speed (resolved: no DEFAULT).
    grid : ShootingGrid
        Resolved.

    Returns
    -------
    probs : list of GainProblem
    costs : dict
        Condition name → objective expression.
    spools : dict
        Stationary condition name → the spool's stationary RMS [m] (with ``spec.rms_spool`` only).
    """
    th0 = np.asarray(setup.theta0, float)
    probs, costs, spools = [], {}, {}
    for c in conditions:
        prob = problem(setup, c, params[c.name], spec.objective, theta, spec.stability_margin, grid,
                       spec.weight_displacement)
        probs.append(prob)
        if c.stationary or spec.objective == "h2":
            spd = c.speed if c.stationary else (spec.speed if spec.speed is not None else getattr(c.runway, "speed", None))
            both = h2_cost(prob, th0, c.roughness if c.stationary else spec.roughness, spd,
                           spool=spec.rms_spool is not None)
            costs[c.name] = both[0]
            if spec.rms_spool is not None:
                spools[c.name] = both[1]
        else:
            costs[c.name] = ca.mmax(ca.fabs(prob.acc)) if spec.objective == "peak" else prob.cost()
    return probs, costs, spools


def problem(setup, c, params, objective, theta, margin, grid, weight_displacement):
    """The condition's problem: a shooting problem on its runway, or the linearised loop alone.

    Parameters
    ----------
    setup : GainSetup
    c : Condition
    params : ParameterGroup
    objective : str
    theta : casadi.MX
    margin : float
        σ [1/s].
    grid : ShootingGrid
        Resolved.
    weight_displacement : float

    Returns
    -------
    GainProblem or ShootingProblem
    """
    if c.stationary:
        return GainProblem(setup.model, params, setup.names, setup.scale, theta=theta, margin=margin,
                           basis=setup.basis)
    obj = "ise" if objective in ("h2", "damping") else objective
    carried = [*setup.strokes, *setup.commands, *(["body_acceleration"] if objective == "peak" else [])]
    return ShootingProblem(setup.model, params, setup.names, setup.scale, c.runway, t_end=grid.t_end, h=grid.h,
                           block=grid.block, objective=obj, weight_displacement=weight_displacement, margin=margin,
                           signal=setup.signal, theta=theta, outputs=carried, basis=setup.basis)


def h2_cost(prob, th0, roughness, speed, *, spool: bool = False):
    """Stationary Wk-weighted RMS of z1'' [m/s²] of the condition's linearised loop on an ISO 8608 runway
    (shape (1, 1); with ``spool``, (2, 1): then the spool position's stationary RMS [m]).

    Parameters
    ----------
    prob : GainProblem
    th0 : numpy.ndarray
        The start (fixes the balancing).
    roughness : str or float
    speed : float or None
        [m/s]; None is refused.
    """
    inputs = [n for n, _, _ in prob.mod.INPUTS]
    if not {"y", "y_dot"} <= set(inputs):
        raise InputError(f"the stationary (h2) objective needs a model with one ground input y, y_dot; "
                         f"{prob.model.alias!r} has inputs {', '.join(inputs)}")
    if speed is None:
        raise InputError("the h2 objective needs a speed [m/s] (speed= or a runway with a speed)")
    iy = [inputs.index("y"), inputs.index("y_dot")]
    A, B = prob.state_matrix(), prob.input_matrix()[:, iy]
    c, d = prob.output_rows("body_acceleration")
    ref = prob.function(A, B, c, d[:, iy], name="h2_reference")(th0)
    if spool and "spool" not in prob.outputs:
        raise InputError(f"rms_spool= needs a model with a spool output (a servo jack); {prob.model.alias!r} has none")
    also = [prob.output_rows("spool")[0]] if spool else []
    return wk_rms_expression(A, B, c, ShapingFilter(speed, roughness), tuple(np.array(v) for v in ref),
                             parameter=prob.parameter, also=also)


def start_runs(probs, conditions, costs: dict, theta, th0, objective: str, settle_window) -> tuple:
    """The runs at the start and with zero gains, side by side on two threads.

    Parameters
    ----------
    probs : list of GainProblem
    conditions : sequence of Condition
    costs : dict
        Condition name → objective expression.
    theta : casadi.MX
    th0 : numpy.ndarray, shape (nθ,)
    objective : str
    settle_window : float or None

    Returns
    -------
    J_start : numpy.ndarray, shape (n_conditions,)
        Every condition's objective at the start.
    J_zero : dict
        Time-domain condition name → its objective with zero gains.
    z_start : iterator of numpy.ndarray
        z1 at the nodes of the start's run [m], one per banded condition.
    banded : list of bool
        Whether each condition carries the settling band.
    """
    n_th = len(th0)
    banded = [settle_window is not None and c.settle and not c.stationary for c in conditions]
    z_rows = [prob.X[[n for n, _, _ in prob.mod.STATES].index("z1"), :].T for prob, b in zip(probs, banded) if b]
    td = [not (c.stationary or objective == "h2") for c in conditions]
    runs = [costs[c.name] for c, t in zip(conditions, td) if t]
    both = np.array(functions(probs, theta, [*runs, *z_rows] or [ca.DM(0)]).map(2, "thread", 2)(
        np.column_stack([th0, np.zeros(n_th)])))
    others = np.array(functions(probs, theta, [costs[c.name] for c, t in zip(conditions, td) if not t] or [ca.DM(0)])(
        th0)).ravel()
    it_run, it_other = iter(both[:len(runs), 0]), iter(others)
    J_start = np.array([float(next(it_run) if t else next(it_other)) for t in td])
    J_zero = dict(zip([c.name for c, t in zip(conditions, td) if t], both[:len(runs), 1].tolist()))
    z_start = iter(np.split(both[len(runs):, 0], len(z_rows)) if z_rows else ())
    return J_start, J_zero, z_start, banded


def functions(probs, theta, exprs) -> ca.Function:
    """θ → exprs with every problem's parameters at their values.

    Parameters
    ----------
    probs : list of GainProblem
    theta : casadi.MX
    exprs : list of casadi.MX
    """
    p_all = [prob.parameters() for prob in probs]
    p = ca.vertcat(*[s for s, _ in p_all])
    pval = ca.DM(np.concatenate([v for _, v in p_all]))
    full = ca.Function("f_p", [theta, p], [ca.vertcat(*exprs)])
    th = ca.MX.sym("theta", theta.shape[0])
    return ca.Function("f", [th], [full(th, pval)])


def passive_objectives(runs, conditions, setup, params, roughness, speed) -> np.ndarray:
    """Each condition's objective with zero gains (the passive gear), shape (n_conditions,).

    Time-domain objectives are ``runs`` (condition name → the graph's value at θ = 0);
    stationary ones by the frequency-domain integral (:func:`.h2.wk_rms_by_frequency`: the
    zero-gain loop's jack and integral modes sit at s = 0, where the Lyapunov form is singular).

    Parameters
    ----------
    runs : dict
        Condition name → objective at zero gains (time-domain conditions).
    conditions : sequence of Condition
    setup : GainSetup
    params : dict
        Condition name → its parameters.
    roughness, speed
        Of the ``"h2"`` objective (speed None: the runway's).
    """
    out = []
    for c in conditions:
        if c.name in runs:
            out.append(float(runs[c.name]))
            continue
        A, B, cr, _ = (np.array(v) for v in closed_loop_matrices(setup.model, params[c.name], np.zeros(3)))
        spd = c.speed if c.stationary else (speed if speed is not None else getattr(c.runway, "speed", None))
        out.append(wk_rms_by_frequency(A, B, cr, shaping=ShapingFilter(spd, c.roughness if c.stationary else roughness)))
    return np.array(out)


def settling_band(prob, z_start, window):
    """z1(t_k) / (β |z1(t_p)|) at the nodes of the last ``window`` seconds (must lie in [−1, 1]).

    ``z_start`` (shape (n_nodes + 1,)) is z1 at the nodes of the start's run [m].  The peak
    node t_p is the start's; it enters as a problem parameter (its sign at that node, zeros
    elsewhere), so that the graph, and the compiled NLP, are the same for every start.

    Parameters
    ----------
    prob : ShootingProblem
    z_start : numpy.ndarray
    window : float
        [s].
    """
    z = prob.X[[n for n, _, _ in prob.mod.STATES].index("z1"), :]
    k = int(np.argmax(np.abs(z_start)))
    pick = np.zeros(z.shape[1])
    pick[k] = np.sign(z_start[k])
    tail = [int(i) for i in np.nonzero(prob.t_nodes >= prob.t_end - window - 1e-12)[0]]
    return z[tail].T / (SETTLING_BAND * ca.mtimes(z, prob.parameter("settle_peak", pick)))
