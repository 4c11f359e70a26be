"""Metering-pin optimisation (SPEC §6 `optimise_damping()`, orifice part): minimise the peak strut
force of the drop test subject to a stroke limit.

Decision variables: the net orifice area ``a_k = Ao − Ap(s_k)`` at the :data:`PIN_KNOTS` table
strokes (default uniform over [0, s_max]), scaled by the baseline orifice Ao, plus the epigraph
variable F for the peak force.  The drop test (SPEC §3.5 initial state) is discretised by
classical RK4 with a fixed step (default 0.25 ms over 0.5 s, which covers the compression
stroke; the tests show it agrees with CVODES) and single shooting; IPOPT gets exact first
derivatives of every constraint by CasADi's algorithmic differentiation through the whole
shooting chain (limited-memory Hessian).  The NLP is

    min F   s.t.   Fs(t_k) ≤ F,  s(t_k) ≤ stroke_limit·s_max    for every RK4 step k,
                   lo ≤ a_k/Ao ≤ hi,  |a_{k+1} − 2 a_k + a_{k−1}| ≤ smoothness·Ao.

The optimum is then re-simulated with the CVODES :func:`~sim.oleo.drop.drop_test` (the figures
reported are those of that independent check, not of the RK4 discretisation).  The model's Ao
becomes ``hi·Ao`` so that the pin areas ``hi·Ao − a_k`` stay ≥ 0.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..errors import InputError, OptimisationError
from .drop import DropResult, drop_initial_state, drop_test, nonlinear_model
from .params import PIN_KNOTS, OleoParams


@dataclass(frozen=True)
class PinOptimum:
    """Result of :func:`optimise_pin`.

    Attributes
    ----------
    params : OleoParams
        Optimised parameter set (Ao and the pin table).
    strokes : numpy.ndarray, shape (PIN_KNOTS,)
        Table strokes [m].
    areas : numpy.ndarray, shape (PIN_KNOTS,)
        Optimised net orifice areas [m²] at ``strokes``.
    baseline, optimised : DropResult
        CVODES drop tests of the constant orifice and of the optimised profile.
    status : str
        IPOPT return status.
    iterations : int
    wall_time_s : float
    nlp_peak_force : float
        Peak strut force of the RK4 discretisation at the optimum [N].
    """

    params: OleoParams
    strokes: np.ndarray
    areas: np.ndarray
    baseline: DropResult
    optimised: DropResult
    status: str
    iterations: int
    wall_time_s: float
    nlp_peak_force: float

    def summary(self) -> dict:
        """Baseline and optimised figures, the profile and solver data (JSON-ready)."""
        return {
            "baseline": self.baseline.figures(),
            "optimised": self.optimised.figures(),
            "profile_stroke_m": self.strokes.tolist(),
            "profile_orifice_area_m2": self.areas.tolist(),
            "solver_status": self.status,
            "iterations": self.iterations,
            "wall_time_s": self.wall_time_s,
        }


def rk4_drop(params: OleoParams, sink_speed: float, horizon: float, step: float):
    """CasADi Function ``(p) -> (Fs, s)`` [N], [m] at every RK4 step of a drop test, each (1, N).

    Parameters
    ----------
    params : OleoParams
        Supplies the initial state (preload, masses).
    sink_speed : float
        v0 [m/s].
    horizon, step : float
        Simulated time [s] and RK4 step [s].

    Returns
    -------
    casadi.Function
    """
    m = nonlinear_model()
    f = m.dynamics
    nx, npar = len(m.state_names), len(m.parameter_names)
    x, p = ca.SX.sym("x", nx), ca.SX.sym("p", npar)
    u = ca.DM.zeros(len(m.input_names))
    i_fs, i_s = m.output_names.index("strut_force"), m.output_names.index("stroke")

    def rhs(xx):
        return f(0.0, xx, u, p)[0]

    h = step
    k1 = rhs(x)
    k2 = rhs(x + h / 2 * k1)
    k3 = rhs(x + h / 2 * k2)
    k4 = rhs(x + h * k3)
    xn = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    outs = f(0.0, xn, u, p)
    y = ca.vertcat(outs[1 + i_fs], outs[1 + i_s])
    F = ca.Function("rk4_drop_step", [x, p], [xn, y])
    n = int(round(horizon / step))
    acc = F.mapaccum("rk4_drop", n)
    P = ca.MX.sym("p", npar)
    X0 = ca.DM(drop_initial_state(params, sink_speed))
    _, Y = acc(X0, ca.repmat(P, 1, n))
    return ca.Function("rk4_drop_forces", [P], [Y[0, :], Y[1, :]], ["p"], ["Fs", "s"])


def optimise_pin(params: OleoParams | None = None, *, sink_speed: float = 3.05, stroke_limit: float = 0.95,
                 area_bounds: tuple[float, float] = (0.05, 3.0), smoothness: float = 0.5,
                 horizon: float = 0.5, step: float = 2.5e-4, max_iter: int = 300, verbose: bool = False,
                 **overrides) -> PinOptimum:
    """Metering-pin profile minimising the drop-test peak strut force with stroke ≤ limit.

    Parameters
    ----------
    params : OleoParams, optional
        Base gear (default SPEC §3.5); its pin table strokes are the knot positions and its Ao
        the area scale and the baseline.
    sink_speed : float
        v0 [m/s], default 3.05.
    stroke_limit : float
        Allowed max stroke as a fraction of s_max (default 0.95).
    area_bounds : (float, float)
        Bounds on the net orifice area relative to the baseline Ao (default 0.05 … 3).
    smoothness : float
        Bound on |second difference| of the net area between knots, relative to Ao (default 0.5).
    horizon, step : float
        RK4 shooting horizon [s] (must cover the compression stroke) and step [s].
    max_iter : int
        IPOPT iteration limit.
    verbose : bool
        Print IPOPT output.
    **overrides : float
        Parameter overrides for the base gear.

    Returns
    -------
    PinOptimum

    Raises
    ------
    InputError
        Bad limits or bounds.
    OptimisationError
        IPOPT failed (status and best point attached), or the CVODES check of the optimum
        violates the stroke limit.
    """
    base = nonlinear_model().params(params, **overrides)
    if not 0 < stroke_limit <= 1:
        raise InputError(f"stroke_limit must be in (0, 1] (fraction of s_max), got {stroke_limit!r}")
    lo, hi = map(float, area_bounds)
    if not 0 < lo < hi:
        raise InputError(f"area_bounds must satisfy 0 < lo < hi (fractions of Ao), got {area_bounds!r}")
    m = nonlinear_model()
    names = m.parameter_names
    p_base = m.parameter_vector(base)
    ao_ref = base.Ao
    t0 = time.perf_counter()

    a = ca.MX.sym("a", PIN_KNOTS)          # net area / Ao_ref
    F = ca.MX.sym("F")                      # peak force / F_scale
    p_entries = [ca.MX(float(v)) for v in p_base]
    p_entries[names.index("Ao")] = ca.MX(hi * ao_ref)
    for k in range(PIN_KNOTS):
        p_entries[names.index(f"pin_a{k}")] = hi * ao_ref - a[k] * ao_ref
    p_of_a = ca.vertcat(*p_entries)
    sim = rk4_drop(base, sink_speed, horizon, step)
    Fs, s = sim(p_of_a)
    f_scale = 1e5
    g = [Fs.T / f_scale - F, s.T / base.s_max, (a[2:] - 2 * a[1:-1] + a[:-2])]
    n = Fs.size2()
    lbg = np.concatenate([-np.inf * np.ones(n), -np.inf * np.ones(n), -smoothness * np.ones(PIN_KNOTS - 2)])
    ubg = np.concatenate([np.zeros(n), stroke_limit * np.ones(n), smoothness * np.ones(PIN_KNOTS - 2)])
    w = ca.vertcat(a, F)
    nlp = {"x": w, "f": F, "g": ca.vertcat(*g)}
    opts = {"ipopt.hessian_approximation": "limited-memory", "ipopt.max_iter": max_iter, "ipopt.tol": 1e-8,
            "ipopt.acceptable_tol": 1e-6, "ipopt.print_level": 5 if verbose else 0, "print_time": verbose}
    solver = ca.nlpsol("pin", "ipopt", nlp, opts)
    fs0 = np.array(sim(p_base)[0]).ravel()
    # start from a feasible constant orifice 1.0·Ao and its peak force
    x0 = np.concatenate([np.ones(PIN_KNOTS), [fs0.max() / f_scale]])
    lbx = np.concatenate([lo * np.ones(PIN_KNOTS), [0.0]])
    ubx = np.concatenate([hi * np.ones(PIN_KNOTS), [np.inf]])
    sol = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
    stats = solver.stats()
    status = stats["return_status"]
    wopt = np.array(sol["x"]).ravel()
    areas = wopt[:PIN_KNOTS] * ao_ref
    if not stats["success"] and status not in ("Solved_To_Acceptable_Level",):
        raise OptimisationError(f"IPOPT did not converge: {status}", status=status, best=areas)
    strokes = base.pin_strokes
    opt_params = base.with_orifice_profile(strokes, areas)
    baseline = drop_test(base, sink_speed=sink_speed)
    optimised = drop_test(opt_params, sink_speed=sink_speed)
    if optimised.max_stroke > stroke_limit * base.s_max * (1 + 1e-3):
        raise OptimisationError(
            f"the CVODES check of the optimised pin reaches a stroke of {optimised.max_stroke:.4f} m, above the "
            f"limit {stroke_limit * base.s_max:.4f} m", status=status, best=areas)
    return PinOptimum(opt_params, strokes, areas, baseline, optimised, status, int(stats["iter_count"]),
                      time.perf_counter() - t0, float(wopt[-1] * f_scale))
