"""Batch simulator for Monte Carlo: one CasADi Function for every runway realisation and sample.

The runway enters as *sampled sequences*, not as an expression of time, so that a single
CasADi Function serves every realisation and parameter sample:

    metrics = F(x0, p, U, T)

* ``x0`` (nx,) initial state, ``p`` (np,) parameters in the model's order;
* ``U`` (nu·(2s+1), n) the model inputs at the RK4 evaluation points of each output interval
  k (s = substeps per interval, h = dt/s): column k stacks ``u(t_k + j h/2)`` for
  j = 0 .. 2s (input-major within a point);
* ``T`` (2, n): row 0 the interval start times t_k [s], row 1 the RMS window weight of the
  interval (1 inside ``[t_skip, t_end]``, 0 before);
* ``metrics`` (m,) per-sample metrics, accumulated *inside* the RK4 ``mapaccum`` (running
  peaks and trapezoidal sums), so no time series is held: peak over the whole run and RMS
  over the window of every monitored signal (:func:`~sim.montecarlo.signals.monitored_signals`:
  :data:`~sim.montecarlo.signals.SIGNALS` that a quarter model has; for a multi-gear aircraft
  model :func:`~sim.montecarlo.signals.aircraft_signals`).

Multi-gear aircraft models (docs/guide/aircraft.md) have one runway input pair ``y_<g>``, ``y_<g>_dot`` per
gear; the runway argument is then a mapping ground-input name → profile (as built by
:func:`sim.aircraft.runway.gear_runways`: the same realisation delayed by each gear's
``(x_front − x_g)/V``, or one realisation per track), each sampled on the same fine grid.

The step is classical RK4, as in :func:`sim.numerics.integrate.build_simulator`; the step count per
output interval is chosen by :func:`sim.numerics.integrate.rk4_substeps`
(h·|λ|max ≤ ``sim.numerics.integrate.RK4_H_LAMBDA``) from the
largest over all samples (:func:`~sim.montecarlo.engines.substeps.choose_substeps`), so one Function
fits the whole run.  Models that declare a stiff or switching integrator
(``model.default_integrator == "cvodes"``) are refused here (a fixed-step batch would be either wrong
or very slow for them); :func:`~sim.montecarlo.monte_carlo` runs them through
:mod:`sim.montecarlo.engines.oleo_rk4` or :mod:`sim.montecarlo.engines.cvodes` instead.

Peak accuracy: the in-loop peaks are maxima over the RK4 substep ends, not located between them
(as :mod:`sim.numerics.peaks` does for CVODES runs).  Measured on one class-C runway at 55 m/s (passive
gear, 4 s, dt 1 ms, seed 3) against the peak re-integrated between points: body acceleration,
displacement and stroke read low by 3e-6 … 3e-5 (relative), tyre force by 2.6e-3 and tyre
deflection by 1.4e-3 (docs/guide/montecarlo.md).

Evaluation: the Function is compiled to C through :class:`sim.numerics.compiled.CompiledFunction` (one
instance per thread, each with its own work arrays) and samples are spread over a thread pool;
the ctypes call releases the GIL, so threads run in parallel with zero-copy NumPy I/O.
Without a C compiler, CasADi's own ``F.map(k, "thread", n_threads)`` evaluates the chunk.
Both give per-sample results that do not depend on the chunking or the number of threads.
"""

from __future__ import annotations

import hashlib
import math
import queue
import threading
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache

import casadi as ca
import numpy as np

from ...errors import InputError
from ...numerics.compiled import CompiledFunction, jit_available
from ...runway.random_batch import RandomRunwayBatch
from ..signals import check_batchable, monitored_signals, signal_expressions
from .common import check_constants, check_rows, check_window, freeze, map_items, metric_names, model_spec, spec_model
from .inputs import RK4Inputs
from .substeps import choose_substeps


#: most samples whose runways one worker thread synthesises and samples at once (memory bound)
GROUP = 16


class BatchSimulator(RK4Inputs):
    """Per-sample metrics of many runs of one model on one time grid.

    Parameters
    ----------
    model : sim.core.model.Model
        A non-stiff model with one tyre input, or a multi-gear aircraft model (see
        :func:`check_batchable`).
    n_steps : int
        Output intervals; the run is ``t_end = n_steps · dt``.
    dt : float
        Output interval [s].
    substeps : int
        RK4 steps per output interval (>= 1).
    t_skip : float
        Start of the RMS window [s] (the start-up transient before it is excluded from RMS
        metrics; peaks cover the whole run).
    constants : dict, optional
        Values of non-runway inputs (e.g. an open-loop actuator command), by name.
    jit : bool
        Compile to C when a compiler exists.

    Attributes
    ----------
    metric_names : tuple of str
        Keys of the metric vector, e.g. ``"rms_body_acceleration_m_s2"``.
    function : casadi.Function
        ``F(x0, p, U, T) -> metrics`` (see the module docstring).
    """

    kind = "rk4"
    #: runway batches synthesised bit-identically to the per-sample RandomRunway (evaluate_chunk)
    exact_runways = True

    def __init__(self, model, n_steps: int, dt: float, substeps: int = 1, t_skip: float = 0.0,
                 constants: dict | None = None, jit: bool = True, _function: ca.Function | None = None):
        check_batchable(model)
        self.model = model
        self.n_steps, self.dt, self.substeps = int(n_steps), float(dt), int(substeps)
        self.t_skip = check_window(t_skip, self.n_steps, self.dt)
        self.constants = check_constants(model, constants)
        self.signals = monitored_signals(model)
        self.metric_names = metric_names(self.signals)
        self.function = _function if _function is not None else self._build()
        self.jit = bool(jit) and jit_available()
        self._threads = threading.local()  # per-thread input blocks of evaluate_batch
        self._executors: dict[int, ThreadPoolExecutor] = {}  # evaluate_batch's pools, by size
        self._pool: queue.SimpleQueue = queue.SimpleQueue()  # compiled instances, one per concurrent call
        if self.jit:
            self._pool.put(CompiledFunction(self.function))

    # ------------------------------------------------------------------ construction
    def _signals_of(self, xx, outs, p):
        return signal_expressions(self.model, self.signals, xx, outs, p)

    def _build(self) -> ca.Function:
        m, s = self.model, self.substeps
        f = m.dynamics
        nx, nu, npar, ns = len(m.state_names), len(m.input_names), len(m.parameter_names), len(self.signals)
        h = self.dt / s
        x = ca.SX.sym("x", nx)
        p = ca.SX.sym("p", npar)
        tw = ca.SX.sym("tw", 2)
        useq = ca.SX.sym("u", nu * (2 * s + 1))
        peak, sumsq, prev = ca.SX.sym("peak", ns), ca.SX.sym("sumsq", ns), ca.SX.sym("prev", ns)

        def u_at(j):
            return useq[j * nu:(j + 1) * nu]

        xk = x
        for i in range(s):
            ti = tw[0] + i * h
            k1 = f(ti, xk, u_at(2 * i), p)[0]
            k2 = f(ti + h / 2, xk + h / 2 * k1, u_at(2 * i + 1), p)[0]
            k3 = f(ti + h / 2, xk + h / 2 * k2, u_at(2 * i + 1), p)[0]
            k4 = f(ti + h, xk + h * k3, u_at(2 * i + 2), p)[0]
            xk = xk + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        sig = self._signals_of(xk, f(tw[0] + self.dt, xk, u_at(2 * s), p), p)
        sq = sig * sig
        state = ca.vertcat(x, peak, sumsq, prev)
        new = ca.vertcat(xk, ca.fmax(peak, ca.fabs(sig)), sumsq + tw[1] * (prev + sq) * (self.dt / 2), sq)
        step = ca.Function("mc_rk4_step", [state, tw, useq, p], [new])

        n = self.n_steps
        X0 = ca.MX.sym("x0", nx)
        P = ca.MX.sym("p", npar)
        U = ca.MX.sym("U", nu * (2 * s + 1), n)
        T = ca.MX.sym("T", 2, n)
        sig0 = ca.Function("mc_signals0", [x, tw, useq, p],
                           [self._signals_of(x, f(tw[0], x, u_at(0), p), p)])(X0, T[:, 0], U[:, 0], P)
        init = ca.vertcat(X0, ca.fabs(sig0), ca.MX.zeros(ns), sig0 * sig0)
        final = step.mapaccum("mc_rk4_grid", n)(init, T, U, ca.repmat(P, 1, n))[:, -1]
        window = (n * self.dt - self.t_skip)
        peaks = final[nx:nx + ns]
        rmss = ca.sqrt(final[nx + ns:nx + 2 * ns] / window)
        return ca.Function(f"mc_{m.name}_n{n}_s{s}", [X0, P, U, T], [ca.vertcat(peaks, rmss)],
                           ["x0", "p", "U", "T"], ["metrics"])

    # ------------------------------------------------------------------ a run's engine
    @classmethod
    def run_substeps(cls, model, P, dt: float, speed: float) -> int:
        """RK4 steps per output interval of a run: the largest any sample needs from rest
        (:func:`~sim.montecarlo.engines.substeps.choose_substeps`; ``speed`` [m/s] is not used)."""
        return choose_substeps(model, P, np.zeros(len(model.state_names)), dt)

    @classmethod
    def for_run(cls, model, config, n_steps: int) -> "BatchSimulator":
        """The engine of a run (:class:`~sim.montecarlo.config.MonteCarloConfig`, ``n_steps`` output intervals)."""
        return cls(model, n_steps, config.dt, config.substeps, config.t_skip, config.constants)

    # ------------------------------------------------------------------ serialisation
    def spec(self) -> dict:
        """Plain-data description (for shipping to workers with :meth:`from_spec`)."""
        return {"kind": self.kind, **model_spec(self.model), "n_steps": self.n_steps, "dt": self.dt,
                "substeps": self.substeps, "t_skip": self.t_skip, "constants": dict(self.constants), "jit": self.jit,
                "function": self.function.serialize()}

    @classmethod
    def from_spec(cls, spec: dict) -> "BatchSimulator":
        """Rebuild from :meth:`spec`: the CasADi Function is deserialized, not re-derived."""
        return _from_spec_cached(freeze(spec))

    @property
    def digest(self) -> str:
        """sha256 of the serialized Function (identifies the numerics of a run)."""
        return hashlib.sha256(self.function.serialize().encode()).hexdigest()

    # ------------------------------------------------------------------ evaluation
    def _call_compiled(self, *args) -> np.ndarray:
        try:
            c = self._pool.get_nowait()
        except queue.Empty:
            c = CompiledFunction(self.function)  # same cached library, own work arrays
        try:
            return c(*args)[0].ravel()
        finally:
            self._pool.put(c)

    def evaluate(self, x0, P, U, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples.

        Parameters
        ----------
        x0 : array_like, shape (nx,)
            Initial state shared by the samples.
        P : array_like, shape (k, np)
            Parameter vectors.
        U : array_like, shape (k, n_steps, 2s+1, nu)
            Input sequences (from :meth:`input_sequence`).
        n_threads : int
            Threads.

        Returns
        -------
        numpy.ndarray, shape (k, m)
            Metrics in :attr:`metric_names` order.
        """
        P = np.atleast_2d(np.asarray(P, float))
        k = P.shape[0]
        T = self.time_input()
        x0 = np.asarray(x0, float)
        if not self.jit:
            Fm = self.function.map(k, "thread", max(1, int(n_threads)))
            Ub = np.concatenate([U[i].reshape(self.n_steps, -1).T for i in range(k)], axis=1)
            out = Fm(np.tile(x0[:, None], (1, k)), P.T, np.asfortranarray(Ub), np.tile(T, (1, k)))
            return np.array(out).T

        def one(i):
            return self._call_compiled(x0, P[i], U[i].reshape(self.n_steps, -1).T, T)

        return np.array(map_items(one, range(k), n_threads))

    def evaluate_runways(self, x0, P, runways, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples, sampling each runway inside the worker thread.

        Parameters
        ----------
        x0 : array_like, shape (nx,)
        P : array_like, shape (k, np)
            Parameter vectors [SI].
        runways : sequence of RunwayInput or of mappings, length k
            One per sample (see :meth:`input_sequence`).
        n_threads : int
            Threads (runway sampling and integration both run in the pool).

        Returns
        -------
        numpy.ndarray, shape (k, m)
        """
        P = np.atleast_2d(np.asarray(P, float))
        if not self.jit:
            return self.evaluate(x0, P, np.stack([self.input_sequence(r) for r in runways]), n_threads)
        T = self.time_input()
        x0 = np.asarray(x0, float)

        def one(i):
            U = self.input_sequence(runways[i])
            return self._call_compiled(x0, P[i], U.reshape(self.n_steps, -1).T, T)

        return np.array(map_items(one, range(len(runways)), n_threads))

    def _executor(self, n: int) -> ThreadPoolExecutor:
        """A thread pool of n threads kept with the simulator (its threads keep their work arrays)."""
        ex = self._executors.get(n)
        if ex is None:
            ex = self._executors[n] = ThreadPoolExecutor(max_workers=n, thread_name_prefix="lg-mc")
        return ex

    def _group_inputs(self, k: int) -> np.ndarray:
        """This thread's reused ``U`` block of k samples (made by :meth:`InputLayout.blank` once per thread)."""
        tls = self._threads.__dict__
        U = tls.get("U")
        if U is None or U.shape[0] < k:
            U = tls["U"] = self.inputs.blank(max(k, GROUP))
        return U[:k]

    def evaluate_batch(self, x0, P, runways: RandomRunwayBatch, n_threads: int = 1) -> np.ndarray:
        """Metrics of the k realisations of a runway batch (single-tyre models), synthesised in the threads.

        The batch is cut into groups of at most :data:`GROUP` samples; each worker thread
        synthesises its group (phases, FFTs, spline coefficients), fills the group's input
        sequences and integrates them one by one (the compiled call and most of the NumPy work
        release the GIL).  The threads (a pool kept with the simulator) reuse their work arrays
        from group to group: about GROUP · 8 · (n_steps (2s+1) nu + 2 N) bytes per thread (40 MB
        for 10 s at 1 ms, s = 3, N = 44 000), allocated once.

        Parameters
        ----------
        x0 : array_like, shape (nx,)
        P : array_like, shape (k, np)
            Parameter vectors [SI].
        runways : RandomRunwayBatch
            k realisations (row r is sample r's runway).
        n_threads : int
            Threads.

        Returns
        -------
        numpy.ndarray, shape (k, m)
            Equal, bit for bit, to :meth:`evaluate_runways` of ``[runways.runway(r) for r ...]``.
        """
        P = np.atleast_2d(np.asarray(P, float))
        k = len(runways)
        if P.shape[0] != k:
            raise InputError(f"expected one parameter vector per runway ({k}), got {P.shape[0]}")
        if type(self).evaluate_runways is not BatchSimulator.evaluate_runways:  # a subclass's own start/outputs
            return self.evaluate_runways(x0, P, runways.runways(), n_threads)
        if not self.jit:
            return self.evaluate(x0, P, self.inputs.sequences(runways), n_threads)
        T = self.time_input()
        x0 = np.asarray(x0, float)
        n_threads = max(1, int(n_threads))
        g = max(1, min(GROUP, math.ceil(k / n_threads)))
        spans = [(a, min(a + g, k)) for a in range(0, k, g)]

        def run(span):
            a, b = span
            U = self._group_inputs(b - a)
            self.inputs.sequences(runways[a:b], out=U)
            return [self._call_compiled(x0, P[a + r], U[r].reshape(self.n_steps, -1).T, T) for r in range(b - a)]

        if n_threads == 1 or len(spans) == 1:
            groups = [run(sp) for sp in spans]
        else:
            groups = list(self._executor(n_threads).map(run, spans))
        return np.array([row for grp in groups for row in grp]).reshape(k, len(self.metric_names))

    def evaluate_samples(self, x0, P, runways, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples (:class:`~sim.montecarlo.engine.SampleBatchEngine`).

        Parameters
        ----------
        x0 : array_like, shape (nx,), or None
            Initial state shared by the samples; None: rest (x = 0).
        P : array_like, shape (k, np)
            Parameter vectors [SI].
        runways : RandomRunwayBatch or sequence of RunwayInput or of mappings, length k
            A batch (single-tyre models; synthesised in the worker threads, :meth:`evaluate_batch`)
            or one runway per sample (:meth:`evaluate_runways`).
        n_threads : int
            Threads.

        Returns
        -------
        numpy.ndarray, shape (k, m)
            Metrics in :attr:`metric_names` order.
        """
        P = check_rows(P, runways)
        x0 = np.zeros(len(self.model.state_names)) if x0 is None else x0
        if isinstance(runways, RandomRunwayBatch):
            return self.evaluate_batch(x0, P, runways, n_threads)
        return self.evaluate_runways(x0, P, runways, n_threads)


@lru_cache(maxsize=8)
def _from_spec_cached(frozen) -> BatchSimulator:
    spec = dict(frozen)
    return BatchSimulator(spec_model(spec), spec["n_steps"], spec["dt"], spec["substeps"], spec["t_skip"],
                          dict(spec["constants"]), spec["jit"], _function=ca.Function.deserialize(spec["function"]))
