"""Fixed-step compiled Monte Carlo batch of the nonlinear oleo gear (issue 18, item 4).

:class:`OleoBatchSimulator` runs the oleo gear (``quarter_nonlinear``) through one compiled RK4
CasADi Function per run, like :class:`~sim.montecarlo.engines.rk4.BatchSimulator` does for linear
models, instead of per-sample CVODES (:mod:`sim.montecarlo.engines.cvodes`):

* the step is chosen by the oleo step rule (:func:`sim.oleo.fixed_step.oleo_substeps`: the fastest
  eigenvalue of the linearisation over the whole stroke range, the end stops engaged, and the
  runway band, with its safety factor; docs/guide/montecarlo.md), not at the initial state only;
* every sample starts at its own static equilibrium (the state
  :class:`~sim.montecarlo.engines.cvodes.CvodesBatchSimulator` starts from), passed as the
  Function's ``x0``; an ``x0`` given to :meth:`evaluate_runways` is a *deviation* from it (0 = at
  equilibrium, what a linear model's ``x = 0`` means);
* the metrics are those of the CVODES batch, with the same names: peak and window RMS of every
  monitored signal's deviation from its equilibrium value, read at the output points (trapezoidal
  RMS on the output grid), accumulated inside the ``mapaccum`` loop;
* the dissipated-energy meters (states nothing else depends on) are not integrated.

The runway enters as sampled sequences at the RK4 evaluation points, by BatchSimulator's own input
sampling (:meth:`~sim.montecarlo.engines.rk4.BatchSimulator.input_sequence`, inherited), and the
Function is ``F(x0, p, U, T) -> (metrics, envelope)`` (``x0`` the absolute initial state, the
other arguments as for BatchSimulator): ``envelope`` (3,) holds the largest stroke-rate
magnitude [m/s] and the smallest and largest stroke [m] of the run (at the output points), which
:meth:`evaluate_runways` checks against what the step rule covers
(:func:`sim.oleo.fixed_step.stroke_envelope`: a :class:`~sim.oleo.fixed_step.StepRuleWarning`
when a run exceeds the stroke-rate range or engages an end stop).
"""

from __future__ import annotations

import math
import queue
from functools import lru_cache

import casadi as ca
import numpy as np

from ...errors import InputError
from ...numerics.compiled import CompiledFunction, jit_available
from ...oleo.fixed_step import STROKE_RATE, oleo_substeps, stroke_envelope
from ...runway.psd import BAND
from ..signals import monitored_signals
from .common import check_constants, check_rows, check_window, freeze, map_items, metric_names, runway_list, spec_model
from .cvodes import INITIAL_STATES, check_cvodes_supported
from .rk4 import BatchSimulator


def check_oleo_batchable(model) -> None:
    """Raise :class:`InputError` unless ``model`` can run through :class:`OleoBatchSimulator`.

    Parameters
    ----------
    model : sim.core.model.Model
        Expected: an oleo quarter gear (kind ``"oleo"``) with one tyre and a static-equilibrium
        initialiser (:data:`~sim.montecarlo.engines.cvodes.INITIAL_STATES`).
    """
    if model.kind != "oleo":
        raise InputError(f"the fixed-step oleo batch runs oleo quarter gears (kind 'oleo'); model {model.alias!r} "
                         f"is of kind {model.kind!r} (linear models run through BatchSimulator)")
    check_cvodes_supported(model)


class OleoBatchSimulator(BatchSimulator):
    """Per-sample metrics of the oleo gear on random runways by compiled fixed-step RK4.

    Parameters
    ----------
    model : sim.core.model.Model
        An oleo quarter gear (:func:`check_oleo_batchable`).
    n_steps : int
        Output intervals; ``t_end = n_steps · dt``.
    dt : float
        Output interval [s].
    substeps : int
        RK4 steps per output interval (from :func:`run_substeps`, the oleo step rule).
    t_skip : float
        Start of the RMS window [s].
    constants : dict, optional
        Constant non-runway inputs by name.
    jit : bool
        Compile to C when a compiler exists.
    stroke_rate : float
        Largest stroke-rate magnitude [m/s] the step rule covered (checked after each run).

    Attributes
    ----------
    metric_names : tuple of str
        Those of :class:`~sim.montecarlo.engines.cvodes.CvodesBatchSimulator` for the model.
    function : casadi.Function
        ``F(x0, p, U, T) -> (metrics, envelope)`` (module docstring).

    Notes
    -----
    The constructor does not call ``BatchSimulator.__init__`` (which refuses stiff models); it sets
    the attributes that BatchSimulator's inherited input sampling (:meth:`input_sequence`,
    :meth:`time_input`, :meth:`fine_times`) and :attr:`digest` use: ``model``, ``n_steps``, ``dt``,
    ``substeps``, ``t_skip``, ``constants``, ``_plans``.
    """

    kind = "oleo_rk4"

    def __init__(self, model, n_steps: int, dt: float, substeps: int, t_skip: float = 0.0,
                 constants: dict | None = None, jit: bool = True, stroke_rate: float | None = None,
                 _function: ca.Function | None = None):
        check_oleo_batchable(model)
        self.model = model
        if isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer)) or substeps < 1:
            raise InputError(f"substeps must be an integer >= 1, got {substeps!r}")
        self.n_steps, self.dt, self.substeps = int(n_steps), float(dt), int(substeps)
        self.t_skip = check_window(t_skip, self.n_steps, self.dt)
        self.constants = check_constants(model, constants)
        self.stroke_rate = float(STROKE_RATE if stroke_rate is None else stroke_rate)
        self.signals = monitored_signals(model)
        self.metric_names = metric_names(self.signals)
        self.function = _function if _function is not None else self._build()
        self.jit = bool(jit) and jit_available()
        self._plans: dict = {}  # runway sampling plans (BatchSimulator._spline_on_grid)
        self._pool: queue.SimpleQueue = queue.SimpleQueue()  # compiled instances, one per concurrent call
        if self.jit:
            self._pool.put(CompiledFunction(self.function))

    # ------------------------------------------------------------------ construction
    def _integrated_states(self) -> list[int]:
        """States that the dynamics or the signals depend on (the energy meters are not)."""
        m = self.model
        nx = len(m.state_names)
        x, u, p = ca.SX.sym("x", nx), ca.SX.sym("u", len(m.input_names)), ca.SX.sym("p", len(m.parameter_names))
        outs = m.dynamics(0.0, x, u, p)
        used = ca.vertcat(outs[0], self._signals_of(x, outs, p),
                          *(outs[1 + m.output_names.index(n)] for n in ("stroke", "stroke_rate")))
        sp = ca.jacobian(used, x).sparsity()
        rows = {j: set(sp.row()[sp.colind()[j]:sp.colind()[j + 1]]) for j in range(nx)}
        # a meter is referenced by no row but (at most) its own derivative: dropping every meter
        # leaves a closed system (no kept row references a dropped state)
        return [j for j in range(nx) if rows[j] - {j}]

    def _build(self) -> ca.Function:
        m, s = self.model, self.substeps
        f = m.dynamics
        nx, nu, npar, ns = len(m.state_names), len(m.input_names), len(m.parameter_names), len(self.signals)
        mech = self._integrated_states()
        nm = len(mech)
        h = self.dt / s
        stroke, rate = m.output_names.index("stroke"), m.output_names.index("stroke_rate")
        xm = ca.SX.sym("xm", nm)
        x0s = ca.SX.sym("x0", nx)  # the full initial state (meter entries fill the unintegrated states)
        p = ca.SX.sym("p", npar)
        tw = ca.SX.sym("tw", 2)
        useq = ca.SX.sym("u", nu * (2 * s + 1))
        eq = ca.SX.sym("eq", ns)
        peak, sumsq, prev = (ca.SX.sym(name, ns) for name in ("peak", "sumsq", "prev"))
        env = ca.SX.sym("env", 3)  # running max |stroke rate|, min and max stroke

        def full(v):
            entries = [x0s[j] for j in range(nx)]
            for i, j in enumerate(mech):
                entries[j] = v[i]
            return ca.vertcat(*entries)

        def rhs(t, v, u):
            return f(t, full(v), u, p)[0][mech]

        def u_at(j):
            return useq[j * nu:(j + 1) * nu]

        xk = xm
        for i in range(s):
            ti = tw[0] + i * h
            k1 = rhs(ti, xk, u_at(2 * i))
            k2 = rhs(ti + h / 2, xk + h / 2 * k1, u_at(2 * i + 1))
            k3 = rhs(ti + h / 2, xk + h / 2 * k2, u_at(2 * i + 1))
            k4 = rhs(ti + h, xk + h * k3, u_at(2 * i + 2))
            xk = xk + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        outs = f(tw[0] + self.dt, full(xk), u_at(2 * s), p)
        sig = self._signals_of(full(xk), outs, p) - eq
        sq = sig * sig
        state = ca.vertcat(xm, peak, sumsq, prev, env)
        new = ca.vertcat(xk, ca.fmax(peak, ca.fabs(sig)), sumsq + tw[1] * (prev + sq) * (self.dt / 2), sq,
                         ca.fmax(env[0], ca.fabs(outs[1 + rate])), ca.fmin(env[1], outs[1 + stroke]),
                         ca.fmax(env[2], outs[1 + stroke]))
        step = ca.Function("mc_oleo_rk4_step", [state, tw, useq, ca.vertcat(p, x0s, eq)], [new])

        n = self.n_steps
        X0, P = ca.MX.sym("x0", nx), ca.MX.sym("p", npar)
        U, T = ca.MX.sym("U", nu * (2 * s + 1), n), ca.MX.sym("T", 2, n)
        u_flat = ca.DM([self.constants.get(name, 0.0) for name in m.input_names])
        xs, xs_t, xs_u = ca.SX.sym("x", nx), ca.SX.sym("t"), ca.SX.sym("u", nu)
        sfun = ca.Function("mc_oleo_signals", [xs, xs_t, xs_u, p],
                           [self._signals_of(xs, f(xs_t, xs, xs_u, p), p)])
        out0 = m.dynamics(0.0, X0, U[:nu, 0], P)
        sig_eq = sfun(X0, 0.0, u_flat, P)
        d0 = sfun(X0, T[0, 0], U[:nu, 0], P) - sig_eq
        init = ca.vertcat(X0[mech], ca.fabs(d0), ca.MX.zeros(ns), d0 * d0, ca.fabs(out0[1 + rate]), out0[1 + stroke],
                          out0[1 + stroke])
        final = step.mapaccum("mc_oleo_rk4_grid", n)(init, T, U, ca.repmat(ca.vertcat(P, X0, sig_eq), 1, n))[:, -1]
        window = n * self.dt - self.t_skip
        peaks = final[nm:nm + ns]
        rmss = ca.sqrt(final[nm + ns:nm + 2 * ns] / window)
        envelope = final[nm + 3 * ns:nm + 3 * ns + 3]
        return ca.Function(f"mc_oleo_{m.name}_n{n}_s{s}", [X0, P, U, T], [ca.vertcat(peaks, rmss), envelope],
                           ["x0", "p", "U", "T"], ["metrics", "envelope"])

    # ------------------------------------------------------------------ a run's engine
    @classmethod
    def run_substeps(cls, model, P, dt: float, speed: float) -> int:
        """RK4 steps per output interval of a run: the oleo step rule over every sample (:func:`run_substeps`)."""
        return run_substeps(model, P, dt, speed)

    @classmethod
    def for_run(cls, model, config, n_steps: int) -> "OleoBatchSimulator":
        """The engine of a run (:class:`~sim.montecarlo.config.MonteCarloConfig`, ``n_steps`` output intervals)."""
        return cls(model, n_steps, config.dt, config.substeps, config.t_skip, config.constants)

    # ------------------------------------------------------------------ serialisation
    def spec(self) -> dict:
        """Plain-data description (for shipping to workers with :meth:`from_spec`)."""
        return {**super().spec(), "kind": self.kind, "stroke_rate": self.stroke_rate}

    @classmethod
    def from_spec(cls, spec: dict) -> "OleoBatchSimulator":
        """Rebuild from :meth:`spec`: the CasADi Function is deserialized, not re-derived."""
        return _from_spec_cached(freeze(spec))

    # ------------------------------------------------------------------ evaluation
    def initial_states(self, P) -> np.ndarray:
        """Static-equilibrium initial states, shape (k, nx), of parameter vectors ``P`` (k, np):
        those of :meth:`CvodesBatchSimulator.initial_states`.

        Parameters
        ----------
        P : array_like, shape (k, np)

        Returns
        -------
        numpy.ndarray, shape (k, nx)
        """
        init = INITIAL_STATES[self.model.name]
        return np.array([init(self.model, p) for p in np.atleast_2d(P)])

    def _start(self, x0, P) -> np.ndarray:
        X = self.initial_states(P)
        if x0 is not None:
            d = np.asarray(x0, float)
            if d.shape not in ((X.shape[1],), X.shape):
                raise InputError(f"x0 (a deviation from the static equilibrium) must have shape ({X.shape[1]},) or "
                                 f"{X.shape}, got {d.shape}")
            X = X + d
        return X

    def _run(self, X, P, inputs, n_threads: int) -> np.ndarray:
        """Metrics of the samples with initial states ``X`` (k, nx); ``inputs(i)`` is sample i's ``U``."""
        k, T = P.shape[0], self.time_input()
        if not self.jit:
            Fm = self.function.map(k, "thread", max(1, int(n_threads)))
            Ub = np.concatenate([inputs(i).reshape(self.n_steps, -1).T for i in range(k)], axis=1)
            M, E = Fm(X.T, P.T, np.asfortranarray(Ub), np.tile(T, (1, k)))
            metrics, env = np.array(M).T, np.array(E).T
        else:
            def one(i):
                try:
                    c = self._pool.get_nowait()
                except queue.Empty:
                    c = CompiledFunction(self.function)  # same cached library, own work arrays
                try:
                    M, E = c(X[i], P[i], inputs(i).reshape(self.n_steps, -1).T, T)
                    return M.ravel(), E.ravel()
                finally:
                    self._pool.put(c)

            res = map_items(one, range(k), n_threads)
            metrics, env = np.array([r[0] for r in res]), np.array([r[1] for r in res])
        stroke_envelope(self.model, P, env, self.stroke_rate)
        return metrics

    def evaluate(self, x0, P, U, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples from sampled inputs.

        Parameters
        ----------
        x0 : array_like, shape (nx,) or (k, nx), or None
            Deviation from each sample's static equilibrium (None: at the equilibrium).
        P : array_like, shape (k, np)
            Parameter vectors [SI].
        U : array_like, shape (k, n_steps, 2s+1, nu)
            Input sequences (:meth:`input_sequence`).
        n_threads : int
            Threads.

        Returns
        -------
        numpy.ndarray, shape (k, m)
        """
        P = np.atleast_2d(np.asarray(P, float))
        U = np.asarray(U, float)
        return self._run(self._start(x0, P), P, lambda i: U[i], n_threads)

    def evaluate_runways(self, x0, P, runways, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples from their static equilibria, sampling each runway in the worker thread.

        Parameters
        ----------
        x0 : array_like, shape (nx,) or (k, nx), or None
            Initial deviation from each sample's static equilibrium (:meth:`initial_states`):
            None or zeros (what :func:`~sim.montecarlo.evaluate.evaluate_chunk` passes) start at
            the equilibrium, the state the CVODES batch starts from with ``x0=None``.
        P : array_like, shape (k, np)
            Parameter vectors [SI].
        runways : sequence of RunwayInput, length k
            One per sample (see :meth:`BatchSimulator.input_sequence`).
        n_threads : int
            Threads (runway sampling and the compiled integration run in the pool).

        Returns
        -------
        numpy.ndarray, shape (k, m)
            Metrics in :attr:`metric_names` order (deviations from the equilibrium).

        Raises
        ------
        InputError
            Not one runway per parameter vector, a runway that does not cover the run, an
            ``x0`` of another shape.

        Warns
        -----
        StepRuleWarning
            A sample's stroke rate left the range the step rule covered.
        """
        P = np.atleast_2d(np.asarray(P, float))
        if len(runways) != P.shape[0]:
            raise InputError(f"expected one runway per parameter vector ({P.shape[0]}), got {len(runways)}")
        return self._run(self._start(x0, P), P, lambda i: self.input_sequence(runways[i]), n_threads)

    def evaluate_samples(self, x0, P, runways, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples (:class:`~sim.montecarlo.engine.SampleBatchEngine`): :meth:`evaluate_runways`.

        Parameters
        ----------
        x0 : array_like, shape (nx,) or (k, nx), or None
            Deviation from each sample's static equilibrium; None: at the equilibrium.
        P : array_like, shape (k, np)
            Parameter vectors [SI].
        runways : RandomRunwayBatch or sequence of RunwayInput, length k
            A batch is synthesised over ``n_threads`` threads.
        n_threads : int
            Threads.

        Returns
        -------
        numpy.ndarray, shape (k, m)
        """
        P = check_rows(P, runways)
        return self.evaluate_runways(x0, P, runway_list(runways, n_threads), n_threads)


def run_substeps(model, P, dt: float, speed: float) -> int:
    """RK4 steps per output interval of a Monte Carlo run of the oleo gear (the oleo step rule).

    Parameters
    ----------
    model : sim.core.model.Model
    P : array_like, shape (k, np)
        Every sample's parameters.
    dt : float
        Output interval [s].
    speed : float
        Ground speed [m/s]; the runways' band reaches 2π V n_max (n_max of
        :data:`sim.runway.psd.BAND`).

    Returns
    -------
    int
        :func:`sim.oleo.fixed_step.oleo_substeps` with ω_in = 2π V n_max.
    """
    return oleo_substeps(model, P, dt, omega_in=2 * math.pi * speed * BAND[1], stroke_rate=STROKE_RATE)


@lru_cache(maxsize=4)
def _from_spec_cached(frozen) -> OleoBatchSimulator:
    spec = dict(frozen)
    return OleoBatchSimulator(spec_model(spec), spec["n_steps"], spec["dt"], spec["substeps"], spec["t_skip"],
                              dict(spec["constants"]), spec["jit"], spec["stroke_rate"],
                              _function=ca.Function.deserialize(spec["function"]))
