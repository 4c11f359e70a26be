"""Metering-pin optimisation (docs/guide/drop.md, `optimise_damping()`, orifice part): minimise the peak strut
force of the drop test subject to a stroke limit, with a smooth, bounded profile.

Decision variables: the net orifice area ``a_k = Ao − Ap(s_k)`` at the pin-table strokes of the
base gear (or, with ``knots=N``, at N strokes uniform over [0, s_max]; the table has any length
N ≥ 3), scaled by the baseline orifice Ao, plus the epigraph
variable F for the peak force, scaled by the baseline peak force F0.  The drop test (docs/theory/drop-test.md
initial state) is discretised by classical RK4 with a fixed step (default 0.5 ms over 0.4 s,
which covers the compression stroke; the optimum is re-checked by CVODES, and a compression
stroke that outlasts the horizon is an error) on the four mechanical states (the dissipation
meters do not feed back), by single shooting.  IPOPT gets exact first derivatives of every
constraint by CasADi's algorithmic differentiation through the whole shooting chain; the
Hessian is approximated by L-BFGS (the exact Hessian was measured to need more iterations and
4x the time).  The NLP is::

    min  F/F0 + w·Σ_k (Δ²a_k/Ao)²
    s.t. Fs(t_k)/F0 ≤ F,  s(t_k) ≤ stroke_limit·s_max    at every RK4 step k,
         lo ≤ a_k/Ao ≤ hi,  |a_{k+1} − 2 a_k + a_{k−1}| ≤ smoothness·Ao.

The curvature penalty w (default 0.1) regularises the min–max problem: without it the peak
force is flat in several directions (knots beyond the reached stroke, wiggles that trade force
between instants) and the profile wiggles; with it the optimum is a smooth, single-humped
profile whose peak force is within ~3 % of the unregularised one.

Speed: the NLP functions are compiled to C and cached on disk by content hash
(:mod:`sim.nlpsol_cache`); every number (gear parameters, sink speed, scales, weight, limits) is an
NLP parameter, so one library serves every case of a given horizon and step.  Cold (compile
included) the default case takes ~10–15 s on one core; warm ~5 s.

The optimum is re-simulated with the CVODES :func:`~sim.oleo.drop.drop_test` (the figures
reported are those of that independent check, not of the RK4 discretisation).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from functools import lru_cache

import casadi as ca
import numpy as np

from ..errors import InputError, OptimisationError
from ..model import Model
from ..nlpsol_cache import compiled_nlpsol
from .drop import drop_test, oleo_model
from .drop_result import DropResult

#: mechanical states integrated by the shooting chain (z1, z2, z1', z2')
_N_MECH = 4
#: most knots the optimiser takes: the NLP grows with the knots (one decision variable each)
MAX_KNOTS = 200


@dataclass(frozen=True)
class PinOptimum:
    """Result of :func:`optimise_pin`.

    Attributes
    ----------
    params : ParameterGroup
        Optimised parameter set (Ao and the pin table).
    strokes : numpy.ndarray, shape (knots,)
        Table strokes [m].
    areas : numpy.ndarray, shape (knots,)
        Optimised net orifice areas [m²] at ``strokes``.
    baseline, optimised : DropResult
        CVODES drop tests of the base gear (constant orifice by default) and of the optimised
        profile.
    status : str
        IPOPT return status.
    iterations : int
        IPOPT iterations.
    wall_time_s : float
        Total time of the call [s] (compilation, IPOPT and both CVODES checks).
    nlp_peak_force : float
        Peak strut force of the RK4 discretisation at the optimum [N].
    solve_time_s : float
        IPOPT wall time [s].
    settings : dict
        Horizon [s], step [s], curvature weight, smoothness bound, area bounds, stroke limit,
        and the compiled-library cache state (``"hit"``, ``"miss"`` or ``"off"``) and compile time [s].
    """

    params: object
    strokes: np.ndarray
    areas: np.ndarray
    baseline: DropResult
    optimised: DropResult
    status: str
    iterations: int
    wall_time_s: float
    nlp_peak_force: float
    solve_time_s: float = 0.0
    settings: dict = field(default_factory=dict)

    @property
    def relative_areas(self) -> np.ndarray:
        """Optimised net orifice areas relative to the baseline Ao [-], shape (knots,)."""
        return self.areas / self.baseline.params.Ao

    def summary(self) -> dict:
        """Baseline and optimised figures, the profile and solver data (JSON-ready)."""
        return {
            "baseline": self.baseline.figures(),
            "optimised": self.optimised.figures(),
            "profile_stroke_m": self.strokes.tolist(),
            "profile_orifice_area_m2": self.areas.tolist(),
            "pin_area_m2": list(self.params.pin_a),
            "orifice_area_without_pin_m2": self.params.Ao,
            "nlp_peak_strut_force_n": self.nlp_peak_force,
            "solver_status": self.status,
            "iterations": self.iterations,
            "solve_time_s": self.solve_time_s,
            "wall_time_s": self.wall_time_s,
            "settings": dict(self.settings),
        }


@lru_cache(maxsize=4)
def rk4_drop(m: Model, step: float, n_steps: int) -> ca.Function:
    """RK4 drop test as a CasADi Function ``(net_area, p, v0) -> (Fs, s)``.

    Parameters
    ----------
    m : Model
        An oleo gear with a metering-pin table (``pin_a0 …``).
    step : float
        RK4 step h [s].
    n_steps : int
        Number of steps N (horizon N·h).

    Returns
    -------
    casadi.Function
        Inputs ``net_area`` (knots, 1) [m²] (net orifice area at the pin-table strokes of
        ``p``), ``p`` (n_par, 1) the model parameter vector (its ``Ao`` and ``pin_a*`` entries are
        ignored), ``v0`` [m/s] the sink speed; outputs ``Fs`` and ``s`` (1, N): strut force [N] and
        stroke [m] at t = 0, h, …, (N−1)·h from the drop-test initial state (docs/theory/drop-test.md).

    Notes
    -----
    The net area ``Ao − Ap(s)`` is set by choosing ``pin_a_k = Ao − net_area_k``; linear
    interpolation of the pin table then gives exactly the interpolated net area, whatever Ao.
    """
    names = m.parameter_names
    knots = pin_knots(m)
    x = ca.SX.sym("x", _N_MECH)
    area = ca.SX.sym("net_area", knots)
    q = ca.SX.sym("p", len(names))
    entries = [q[i] for i in range(len(names))]
    for k in range(knots):
        entries[names.index(f"pin_a{k}")] = q[names.index("Ao")] - area[k]
    p = ca.vertcat(*entries)
    u = ca.DM.zeros(len(m.input_names))
    zeros = ca.SX.zeros(len(m.state_names) - _N_MECH)
    i_fs, i_s = m.output_names.index("strut_force"), m.output_names.index("stroke")

    def model(xx):
        return m.dynamics(0.0, ca.vertcat(xx, zeros), u, p)

    out = model(x)
    k1 = out[0][:_N_MECH]
    k2 = model(x + step / 2 * k1)[0][:_N_MECH]
    k3 = model(x + step / 2 * k2)[0][:_N_MECH]
    k4 = model(x + step * k3)[0][:_N_MECH]
    xn = x + step / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    one = ca.Function("rk4_drop_step", [x, area, q], [xn, ca.vertcat(out[1 + i_fs], out[1 + i_s])],
                      {"max_num_dir": 1})
    chain = one.mapaccum("rk4_drop_chain", n_steps, {"max_num_dir": 1})
    A, Q, v0 = ca.MX.sym("net_area", knots), ca.MX.sym("p", len(names)), ca.MX.sym("v0")
    s0 = -Q[names.index("P0")] * Q[names.index("Aa")] / Q[names.index("kstop")]
    x0 = ca.vertcat(-s0, 0.0, -v0, -v0)
    _, Y = chain(x0, ca.repmat(A, 1, n_steps), ca.repmat(Q, 1, n_steps))
    return ca.Function("rk4_drop", [A, Q, v0], [Y[0, :], Y[1, :]], ["net_area", "p", "v0"], ["Fs", "s"],
                       {"max_num_dir": 1})


def pin_knots(m: Model) -> int:
    """Number of metering-pin table knots of model ``m`` (0 if it has no table).

    Parameters
    ----------
    m : Model

    Returns
    -------
    int
    """
    return sum(1 for n in m.parameter_names if n.startswith("pin_a"))


@lru_cache(maxsize=4)
def _pin_nlp(m: Model, step: float, n_steps: int) -> dict:
    """The parametric metering-pin NLP (``x = [a/Ao, F/F0]``, ``p = [model p, v0, Ao, F0, w]``)."""
    names = m.parameter_names
    npar = len(names)
    a = ca.MX.sym("a", pin_knots(m))                  # net area / Ao_ref
    F = ca.MX.sym("F")                              # peak force / F0
    P = ca.MX.sym("P", npar + 4)                    # [model p, v0, Ao_ref, F0, w]
    q, v0, ao_ref, f0, w = P[:npar], P[npar], P[npar + 1], P[npar + 2], P[npar + 3]
    Fs, s = rk4_drop(m, step, n_steps)(a * ao_ref, q, v0)
    d2 = a[2:] - 2 * a[1:-1] + a[:-2]
    g = ca.vertcat(Fs.T / f0 - F, s.T / q[names.index("s_max")], d2)
    return {"x": ca.vertcat(a, F), "p": P, "f": F + w * ca.sumsqr(d2), "g": g}


def optimise_pin(model="nonlinear", params=None, *, sink_speed: float = 3.05, stroke_limit: float = 0.95,
                 area_bounds: tuple[float, float] = (0.05, 3.0), smoothness: float = 0.25,
                 curvature_weight: float = 0.1, horizon: float = 0.4, step: float = 5e-4, max_iter: int = 300,
                 knots: int | None = None, compile: bool = True, verbose: bool = False, **overrides) -> PinOptimum:
    """Metering-pin profile minimising the drop-test peak strut force with stroke ≤ limit.

    Parameters
    ----------
    model : str or Model
        An oleo-pneumatic quarter gear with a metering-pin table (default ``"nonlinear"``).
    params : ParameterGroup, optional
        Base gear (default the model's); its pin table strokes are the knot positions, its Ao the
        area scale, and its own orifice profile the baseline and the starting point.
    sink_speed : float
        v0 [m/s], default 3.05.
    stroke_limit : float
        Allowed max stroke as a fraction of s_max (default 0.95).
    area_bounds : (float, float)
        Bounds on the net orifice area relative to the baseline Ao (default 0.05 … 3).
    smoothness : float
        Bound on |second difference| of the net area between knots, relative to Ao (default 0.25).
    curvature_weight : float
        Weight w ≥ 0 of the curvature penalty Σ(Δ²a/Ao)² added to the normalised peak force
        (default 0.1; 0 gives the pure min–max problem).
    horizon, step : float
        RK4 shooting horizon [s] (must cover the compression stroke; checked) and step [s].
    max_iter : int
        IPOPT iteration limit.
    knots : int, optional
        Number N ≥ 3 of pin-table knots, uniform over [0, s_max]; the base gear's net orifice
        profile is interpolated onto them (the start).  Default: the base gear's own table.
    compile : bool
        Compile the NLP functions to C (cached on disk); False uses CasADi's virtual machine.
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
        Bad limits, bounds, weights, horizon or step.
    OptimisationError
        IPOPT failed (status and best point attached), the CVODES check of the optimum violates
        the stroke limit, or its compression stroke outlasts the shooting horizon.
    """
    t_start = time.perf_counter()
    m = oleo_model(model)
    base = m.params(params, **overrides)
    if not hasattr(base, "pin_s"):
        raise InputError(f"model {m.alias!r} has no metering-pin table to optimise (pin_s, pin_a)")
    if knots is not None:
        if isinstance(knots, bool) or not isinstance(knots, int) or not 3 <= knots <= MAX_KNOTS:
            raise InputError(f"knots must be a whole number in [3, {MAX_KNOTS}], got {knots!r}")
        strokes = np.linspace(0.0, base.s_max, knots)
        base = base.with_orifice_profile(strokes, base.orifice_area(strokes))
    m = m.fit(base)
    knots = pin_knots(m)
    if knots < 3:
        raise InputError(f"the pin table needs >= 3 knots to optimise (its curvature is bounded), got {knots}")
    if not 0 < stroke_limit <= 1:
        raise InputError(f"stroke_limit must be in (0, 1] (fraction of s_max), got {stroke_limit!r}")
    lo, hi = map(float, area_bounds)
    if not 0 < lo < hi:
        raise InputError(f"area_bounds must satisfy 0 < lo < hi (fractions of Ao), got {area_bounds!r}")
    if not smoothness > 0:
        raise InputError(f"smoothness must be > 0 (fraction of Ao), got {smoothness!r}")
    if not curvature_weight >= 0:
        raise InputError(f"curvature_weight must be >= 0, got {curvature_weight!r}")
    if not (0 < step < horizon):
        raise InputError(f"need 0 < step < horizon [s], got step = {step!r} s, horizon = {horizon!r} s")
    n_steps = int(round(horizon / step))
    if abs(n_steps * step - horizon) > 1e-9 * horizon:
        raise InputError(f"horizon must be a whole number of RK4 steps, got {horizon!r} s / {step!r} s")

    ao_ref = base.Ao
    a0 = base.orifice_area(base.pin_strokes) / ao_ref
    if np.any(a0 < lo) or np.any(a0 > hi):
        raise InputError(f"the base orifice profile {a0.round(4).tolist()} (relative to Ao) is outside "
                         f"area_bounds {area_bounds!r}")
    baseline = drop_test(m, base, sink_speed=sink_speed)
    f0 = baseline.peak_strut_force
    opts = {"ipopt.hessian_approximation": "limited-memory", "ipopt.tol": 1e-8, "ipopt.acceptable_tol": 1e-6,
            "ipopt.max_iter": int(max_iter), "ipopt.print_level": 5 if verbose else 0, "print_time": bool(verbose),
            "ipopt.sb": "yes", "calc_lam_p": False}
    solver, info = compiled_nlpsol(f"pin_{m.name}_{knots}k_{n_steps}", _pin_nlp(m, float(step), n_steps), opts,
                                   compile=compile,
                                   max_num_dir=1)
    if verbose:
        print(f"optimise_pin: compiled NLP library {info['cache']} ({info['library']})")
    p_nlp = np.concatenate([m.parameter_vector(base), [sink_speed, ao_ref, f0, curvature_weight]])
    n = n_steps
    lbg = np.concatenate([-np.inf * np.ones(2 * n), -smoothness * np.ones(knots - 2)])
    ubg = np.concatenate([np.zeros(n), stroke_limit * np.ones(n), smoothness * np.ones(knots - 2)])
    lbx = np.concatenate([lo * np.ones(knots), [0.0]])
    ubx = np.concatenate([hi * np.ones(knots), [np.inf]])
    x0 = np.concatenate([a0, [1.0]])  # the base profile and its (CVODES) peak force
    t0 = time.perf_counter()
    sol = solver(x0=x0, p=p_nlp, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
    solve_time = time.perf_counter() - t0
    stats = solver.stats()
    status = stats["return_status"]
    wopt = np.array(sol["x"]).ravel()
    areas = wopt[:knots] * ao_ref
    if not stats["success"] and status not in ("Solved_To_Acceptable_Level",):
        raise OptimisationError(f"IPOPT did not converge: {status} after {stats['iter_count']} iterations",
                                status=status, best=areas)
    strokes = base.pin_strokes
    opt_params = base.with_orifice_profile(strokes, areas)
    optimised = drop_test(m, opt_params, sink_speed=sink_speed)
    if optimised.max_stroke > stroke_limit * base.s_max * (1 + 1e-3):
        raise OptimisationError(
            f"the CVODES check of the optimised pin reaches a stroke of {optimised.max_stroke:.4f} m, above the "
            f"limit {stroke_limit * base.s_max:.4f} m", status=status, best=areas)
    t_comp = float(optimised.t[optimised.compression_end])
    if t_comp >= horizon:
        raise OptimisationError(
            f"the compression stroke of the optimised pin ends at t = {t_comp:.3f} s, beyond the shooting horizon "
            f"{horizon:g} s; increase horizon", status=status, best=areas)
    fs_rk4 = np.array(rk4_drop(m, float(step), n_steps)(areas, m.parameter_vector(opt_params), sink_speed)[0]).ravel()
    settings = {"horizon_s": float(horizon), "step_s": float(step), "curvature_weight": float(curvature_weight),
                "smoothness": float(smoothness), "area_bounds": [lo, hi], "stroke_limit": float(stroke_limit),
                "sink_speed_m_s": float(sink_speed), "hessian": "limited-memory (L-BFGS)", "knots": knots,
                "compiled": info["cache"] != "off", "library_cache": info["cache"],
                "compile_time_s": float(info["compile_s"]) if info["cache"] == "miss" else 0.0}
    return PinOptimum(opt_params, strokes, areas, baseline, optimised, status, int(stats["iter_count"]),
                      time.perf_counter() - t_start, float(fs_rk4.max()), solve_time, settings)
