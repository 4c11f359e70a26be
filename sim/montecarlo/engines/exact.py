"""Monte Carlo and parameter-batch metrics of a linear model by exact discretisation (:mod:`sim.numerics.exact.discretise`).

:class:`DiscreteBatch` has the interface of :class:`~sim.montecarlo.engines.rk4.BatchSimulator`
(the engine protocol :class:`~sim.montecarlo.engine.SampleBatchEngine`: ``kind``, ``metric_names``,
``spec`` / ``from_spec``, ``evaluate_samples``; and ``input_sequence``, ``evaluate``,
``evaluate_runways``) and the same metric definitions: the peak of |signal| over the output points of
the whole run and the RMS over ``[t_skip, t_end]`` by the trapezoid rule on the output points,
for every monitored signal (:func:`~sim.montecarlo.signals.monitored_signals`).  Instead of
RK4 it runs the exact discretisation of each parameter sample, with the metrics accumulated
inside a compiled C loop (:mod:`sim.numerics.exact.kernel`: no time series, no BLAS, GIL released,
samples spread over a thread pool):

* ``evaluate_runways`` on (possibly delayed) :class:`~sim.runway.RandomRunway` profiles whose
  knots fall periodically on the output grid (class C at 55 m/s, 1 ms: every 5 steps) reads
  each realisation's B-spline coefficients directly through per-phase exact matrices
  (:mod:`sim.numerics.exact.spline`, :mod:`sim.montecarlo.engines.exact_spline`): no input
  sampling; ``input_substeps`` is not used there;
* ``evaluate(x0, P, U)`` with one input sequence ``U`` on the sub-grid shared by every sample
  (a parameter study on one runway, the 10 000-variant benchmark) runs the standard form
  ξ_{k+1} = Φ ξ_k + Γ w_k in the same loop;
* anything else (other profiles, per-sample ``U``, no C compiler, ``compiled=False``) falls back
  to the NumPy block recursion (:mod:`sim.numerics.exact.response`) on the sub-grid of
  ``input_substeps`` input points per output interval.

A Monte Carlo run builds it with :meth:`DiscreteBatch.for_run` (``input_substeps`` from
:func:`~sim.numerics.exact.discretise.input_substeps_for` of its first runway, 22 for class C: used
by the fallback only) and calls ``evaluate_samples(None, P, runways, n_threads)`` -> (k, m).

``model`` must be linear (``model.linear``; else :class:`~sim.errors.InputError`) and batchable
(:func:`~sim.montecarlo.signals.check_batchable`); the initial state is the rest state as for
the RK4 batch.  For aircraft models pass each sample's mapping ground input → profile, as to
:meth:`BatchSimulator.evaluate_runways` (e.g. :func:`sim.aircraft.gear_runways`: a main gear's
delayed start is handled exactly).  All samples of one call must share the speed, knot
spacing and delays of their runways for the spline path (a Monte Carlo run does); the
runways are otherwise only read, so they can be built by the caller in any way.
"""

from __future__ import annotations

import hashlib
import json
from collections import OrderedDict
from collections.abc import Mapping
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache

import casadi as ca
import numpy as np

from ...errors import InputError
from ...numerics.compiled import jit_available
from ...numerics.exact.discretise import _check_dt, _check_substeps, _linear_model, discretise, parameter_matrix
from ...runway import Delayed, RandomRunway, RunwayInput
from ..signals import check_batchable, ground_inputs, monitored_signals, signal_expressions
from .common import check_constants, check_rows, check_window, map_items, metric_names, model_spec, runway_list, spec_model


#: steps per block of the recursion (sim/numerics/exact/response.py)
BLOCK = 16


class DiscreteBatch:
    """Per-sample metrics of many runs of a linear model by exact discretisation.

    Parameters
    ----------
    model : sim.core.model.Model
        A linear model that :func:`check_batchable` accepts.
    n_steps : int
        Output intervals; the run is ``t_end = n_steps · dt``.
    dt : float
        Output interval [s].
    t_skip : float
        Start of the RMS window [s].
    input_substeps : int
        s: input points per output interval (see :func:`sim.numerics.exact.discretise.input_substeps_for`).
    constants : dict, optional
        Values of non-runway inputs by name (held constant).
    chunk : int, optional
        Samples per chunk (memory and thread granularity; default from the sizes).
    compiled : bool
        Use the compiled loop when a C compiler exists (default True); False keeps the NumPy path.

    Attributes
    ----------
    metric_names : tuple of str
        ``peak_<signal>_<unit>`` then ``rms_<signal>_<unit>``, as :class:`BatchSimulator`.
    """

    kind = "exact"
    #: the chunk's runways by one inverse FFT (the spline of the three-FFT synthesis to 4e-15 of its
    #: range): this integrator's tables differ from the RK4 batch's at 1e-5 anyway (0.98 vs 1.8 ms a sample)
    exact_runways = False

    def __init__(self, model, n_steps: int, dt: float, t_skip: float = 0.0, input_substeps: int = 1,
                 constants: dict | None = None, chunk: int | None = None, compiled: bool = True):
        _linear_model(model)
        check_batchable(model)
        self.model = model
        if isinstance(n_steps, bool) or not isinstance(n_steps, (int, np.integer)) or n_steps < 2:
            raise InputError(f"n_steps must be a whole number >= 2, got {n_steps!r}")
        self.n_steps, self.dt, self.substeps = int(n_steps), _check_dt(dt), _check_substeps(input_substeps)
        self.t_skip = check_window(t_skip, self.n_steps, self.dt)
        self.constants = check_constants(model, constants)
        self.signals = monitored_signals(model)
        self.metric_names = metric_names(self.signals)
        self.chunk = chunk
        self.compiled = bool(compiled) and jit_available()  # a C compiler and a usable cache
        self._rows = self._row_function()
        self._plans: dict = {}
        #: the spline path's matrices of the last parameter sets (exact_spline.KEEP)
        self.kept_matrices: OrderedDict = OrderedDict()
        t = self.dt * np.arange(self.n_steps)
        w = (t >= self.t_skip - 1e-9 * self.dt).astype(float)       # interval weights, as BatchSimulator.time_input
        c = np.zeros(self.n_steps + 1)
        c[:-1] += w
        c[1:] += w
        self._trapezoid = c * (self.dt / 2)

    def _row_function(self) -> ca.Function:
        """``p -> (Cs, Ds)``: the monitored signals as C x + D u (exact: they are linear in x, u)."""
        m = self.model
        x, u = ca.SX.sym("x", len(m.state_names)), ca.SX.sym("u", len(m.input_names))
        p = ca.SX.sym("p", len(m.parameter_names))
        sig = signal_expressions(m, self.signals, x, m.dynamics(0, x, u, p), p)
        Cs = ca.substitute(ca.jacobian(sig, x), ca.vertcat(x, u), ca.DM.zeros(x.numel() + u.numel()))
        Ds = ca.substitute(ca.jacobian(sig, u), ca.vertcat(x, u), ca.DM.zeros(x.numel() + u.numel()))
        return ca.Function("signal_rows", [p], [Cs, Ds])

    @property
    def jit(self) -> bool:
        """True when the compiled loop runs (``compiled``; the name :class:`BatchSimulator` reports)."""
        return self.compiled

    # ------------------------------------------------------------------ a run's engine
    @classmethod
    def run_substeps(cls, model, P, dt: float, speed: float) -> int:
        """1: the exact discretisation has no integration step (the run configuration's ``substeps``)."""
        return 1

    @classmethod
    def for_run(cls, model, config, n_steps: int) -> "DiscreteBatch":
        """The engine of a run (:class:`~sim.montecarlo.config.MonteCarloConfig`): the input sub-grid of its
        runways (:func:`~sim.numerics.exact.discretise.input_substeps_for`, used off the spline path only)."""
        from ...numerics.exact.discretise import input_substeps_for

        return cls(model, n_steps, config.dt, t_skip=config.t_skip, constants=config.constants,
                   input_substeps=input_substeps_for([config.runway(0)], config.dt, config.t_end))

    # ------------------------------------------------------------------ serialisation
    def spec(self) -> dict:
        """Plain data (for Dask workers, :meth:`from_spec`): model, grid, window, sub-steps, constants."""
        return {"kind": self.kind, **model_spec(self.model), "n_steps": self.n_steps, "dt": self.dt,
                "t_skip": self.t_skip, "input_substeps": self.substeps, "constants": dict(self.constants),
                "chunk": self.chunk, "compiled": self.compiled}

    @classmethod
    def from_spec(cls, spec: dict) -> "DiscreteBatch":
        """Rebuild from :meth:`spec`; one engine per spec and process (its matrices' functions and compiled
        loop are built once, not per chunk)."""
        return _from_spec_cached(json.dumps(spec, sort_keys=True))

    @property
    def digest(self) -> str:
        """sha256 of the spec (identifies the numerics of a run)."""
        return hashlib.sha256(json.dumps(self.spec(), sort_keys=True).encode()).hexdigest()

    # ------------------------------------------------------------------ inputs
    def fine_times(self) -> np.ndarray:
        """Input sample times [s], shape (n_steps·s + 1,): ``j · dt / s``."""
        return np.arange(self.n_steps * self.substeps + 1) * self.dt / self.substeps  # ends at t_end exactly

    def input_sequence(self, runway) -> np.ndarray:
        """The model inputs at the sub-grid points for one runway, shape (n_steps·s + 1, nu).

        Parameters
        ----------
        runway : RunwayInput or mapping of str to RunwayInput
            As for :meth:`BatchSimulator.input_sequence`; a (delayed) random runway is sampled
            from its spline through a cached per-grid plan.

        Returns
        -------
        numpy.ndarray, shape (n_steps·s + 1, nu)
        """
        m = self.model
        ground = ground_inputs(m)
        runway = self._mapping(runway)
        t = self.fine_times()
        U = np.zeros((t.size, len(m.input_names)))
        for g in ground:
            rw = runway[g]
            rw.check_covers(float(t[-1]))
            inner, delay = rw, 0.0
            while isinstance(inner, Delayed):
                inner, delay = inner.inner, delay + inner.delay
            y, yd = self._spline_on_grid(inner, delay) if isinstance(inner, RandomRunway) else rw.elevation_on_grid(t)
            U[:, m.input_names.index(g)] = y
            U[:, m.input_names.index(f"{g}_dot")] = yd
        for name, v in self.constants.items():
            U[:, m.input_names.index(name)] = v
        return U

    def _mapping(self, runway) -> dict:
        """A sample's runway as ground-input name → RunwayInput (checked)."""
        m = self.model
        ground = ground_inputs(m)
        if isinstance(runway, RunwayInput):
            if len(ground) != 1:
                raise InputError(f"model {m.alias!r} has {len(ground)} tyre inputs {ground}; expected a mapping "
                                 f"ground-input name -> RunwayInput, got one {type(runway).__name__}")
            return {ground[0]: runway}
        if not isinstance(runway, Mapping) or sorted(runway) != sorted(ground) \
                or not all(isinstance(r, RunwayInput) for r in runway.values()):
            keys = sorted(runway) if isinstance(runway, Mapping) else type(runway).__name__
            raise InputError(f"runway of model {m.alias!r} must map every tyre input {ground} to a RunwayInput, "
                             f"got {keys}")
        return dict(runway)

    def _spline_on_grid(self, runway, delay: float = 0.0):
        """``runway.elevation_on_grid(fine_times() − delay)`` from a cached plan (as BatchSimulator's)."""
        sp = runway._spline
        key = (runway.speed, runway.start, float(delay), sp.h, sp.n, runway.realisation_length)
        plan = self._plans.get(key)
        if plan is None:
            x = runway.speed * ((self.fine_times() - float(delay)) - runway.start)
            xc = np.clip(x, 0.0, sp.period)
            j = np.clip(np.floor(xc / sp.h).astype(np.int64), 0, sp.n - 1)
            u = xc / sp.h - j
            u2, u3 = u * u, u * u * u
            ws = np.stack([(1 - u) ** 3, 3 * u3 - 6 * u2 + 4, -3 * u3 + 3 * u2 + 3 * u + 1, u3], axis=1) / 6
            wd = np.stack([-(1 - u) ** 2, 3 * u2 - 4 * u, -3 * u2 + 2 * u + 1, u2], axis=1) / (2 * sp.h)
            wd *= (runway.speed * ((x >= 0) & (x <= runway.realisation_length)))[:, None]
            plan = self._plans[key] = (j[:, None] + np.arange(4)[None, :], ws, wd)
        J, ws, wd = plan
        c = sp._c[J]
        return np.einsum("ij,ij->i", c, ws), np.einsum("ij,ij->i", c, wd)

    # ------------------------------------------------------------------ evaluation
    def _chunk_metrics(self, x0, P, U) -> np.ndarray:
        from ...numerics.exact.discretise import respond

        k = P.shape[0]
        d = discretise(self.model, P, self.dt, input_substeps=self.substeps)
        ns = len(self.signals)
        Cr, Dr = self._signal_rows(P)
        peak, sumsq = np.zeros((k, ns)), np.zeros((k, ns))
        L = BLOCK
        nb = -(-(self.n_steps + 1) // L)
        cw = np.zeros(nb * L)
        cw[:self.n_steps + 1] = self._trapezoid
        cw = cw.reshape(nb, L).T                                      # weight of step b·L + m at [m, b]
        for b0, b1, r in respond(d, x0, U, Cr, Dr, block=L, segments=True):
            np.maximum(peak, np.maximum(r.max(axis=(2, 3)), -r.min(axis=(2, 3))), out=peak)
            sumsq += np.einsum("krmb,krmb,mb->kr", r, r, cw[:, b0:b1])
        return np.hstack([peak, np.sqrt(sumsq / (self.n_steps * self.dt - self.t_skip))])

    def _signal_rows(self, P):
        """C_s (k, ns, nx) and D_s (k, ns, nu) of the monitored signals for parameter vectors P (k, np)."""
        k, ns = P.shape[0], len(self.signals)
        Cs, Ds = (np.array(v) for v in self._rows.map(k)(P.T))
        return Cs.reshape(ns, k, -1).transpose(1, 0, 2), Ds.reshape(ns, k, -1).transpose(1, 0, 2)

    def _shared_compiled(self, x0, P, U, n_threads: int) -> np.ndarray:
        """Metrics of k samples on one shared input by the compiled loop (:mod:`sim.numerics.exact.kernel`)."""
        from ...numerics.exact import kernel as dk

        k, s, nu = P.shape[0], self.substeps, len(self.model.input_names)
        kp = -(-k // dk.LANES) * dk.LANES                       # whole groups of lanes: repeat the last sample
        P = np.vstack([P, np.repeat(P[-1:], kp - k, axis=0)])
        n = self.n_steps
        pad = np.zeros(((n + 1) * s, nu))
        pad[:n * s + 1] = U
        stream = pad.ravel()                                    # w_k = (u_ks, …, u_ks+s−1) at offset k·s·nu
        window = n * self.dt - self.t_skip
        off, adv = np.zeros((1, 1), dtype=np.int64), np.array([s * nu])

        def part(P):
            d = discretise(self.model, P, self.dt, input_substeps=s)
            Gam, Gs = d.standard_form()
            Cs, Ds = self._signal_rows(P)
            F = np.zeros((P.shape[0], 1, 1, Cs.shape[1], s * nu))
            F[..., :nu] = (Ds + Cs @ Gs)[:, None, None]            # r_k = C_s ξ_k + (D_s + C_s G_s) u_k
            xi0 = x0[None, :] - Gs @ U[0]
            return dk.metrics(xi0, d.Phi, Gam[:, None, None], F, Cs, [stream], off, adv, self._trapezoid,
                              window, shared=True, fq=nu)

        parts = _split(kp, max(1, int(n_threads)), dk.LANES, 2048)
        if len(parts) == 1:
            out = part(P)
        else:
            with ThreadPoolExecutor(max_workers=int(n_threads)) as pool:
                out = np.vstack(list(pool.map(lambda ab: part(P[ab[0]:ab[1]]), parts)))
        return out[:k]

    def evaluate(self, x0, P, U, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples.

        Parameters
        ----------
        x0 : array_like, shape (nx,)
            Initial state shared by the samples.
        P : array_like, shape (k, np)
            Parameter vectors [SI].
        U : array_like, shape (n_steps·s + 1, nu) or (k, n_steps·s + 1, nu)
            Inputs at the sub-grid points (:meth:`input_sequence`), one sequence for every sample
            or one per sample.
        n_threads : int
            Threads (chunks of samples run in parallel).

        Returns
        -------
        numpy.ndarray, shape (k, m)
            Metrics in :attr:`metric_names` order.
        """
        P = parameter_matrix(self.model, P)
        k = P.shape[0]
        U = np.asarray(U, dtype=float)
        shape = (self.n_steps * self.substeps + 1, len(self.model.input_names))
        if U.shape[-2:] != shape or U.ndim not in (2, 3) or (U.ndim == 3 and U.shape[0] != k):
            raise InputError(f"U must have shape {shape} or ({k}, {shape[0]}, {shape[1]}), got {U.shape}")
        x0 = np.asarray(x0, dtype=float).ravel()
        if U.ndim == 2 and self.compiled:
            return self._shared_compiled(x0, P, U, n_threads)
        chunk = self.chunk or (64 if U.ndim == 2 else 16)
        starts = list(range(0, k, chunk))

        def one(i0):
            return self._chunk_metrics(x0, P[i0:i0 + chunk], U if U.ndim == 2 else U[i0:i0 + chunk])

        return np.vstack(map_items(one, starts, n_threads))

    def evaluate_runways(self, x0, P, runways, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples, one runway (or mapping of gear runways) each; inputs sampled in the workers.

        Parameters
        ----------
        x0 : array_like, shape (nx,)
        P : array_like, shape (k, np)
        runways : sequence of RunwayInput or of mappings, length k
        n_threads : int

        Returns
        -------
        numpy.ndarray, shape (k, m)
        """
        P = parameter_matrix(self.model, P)
        if len(runways) != P.shape[0]:
            raise InputError(f"need one runway per parameter vector, got {len(runways)} for {P.shape[0]}")
        x0 = np.asarray(x0, dtype=float).ravel()
        if self.compiled:
            from .exact_spline import spline_metrics, spline_plan

            plan = spline_plan(self, [self._mapping(r) for r in runways])
            if plan is not None:
                return spline_metrics(self, x0, P, plan, n_threads)
        chunk = self.chunk or 16
        starts = list(range(0, P.shape[0], chunk))

        def one(i0):
            U = np.stack([self.input_sequence(r) for r in runways[i0:i0 + chunk]])
            return self._chunk_metrics(x0, P[i0:i0 + chunk], U)

        return np.vstack(map_items(one, starts, n_threads))

    def evaluate_samples(self, x0, P, runways, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples (:class:`~sim.montecarlo.engine.SampleBatchEngine`): :meth:`evaluate_runways`.

        Parameters
        ----------
        x0 : array_like, shape (nx,), or None
            Initial state shared by the samples; None: rest (x = 0).
        P : array_like, shape (k, np)
            Parameter vectors [SI].
        runways : RandomRunwayBatch or sequence of RunwayInput or of mappings, length k
            A batch is synthesised over ``n_threads`` threads (one FFT each: :attr:`exact_runways`).
        n_threads : int
            Threads.

        Returns
        -------
        numpy.ndarray, shape (k, m)
        """
        P = check_rows(P, runways)
        x0 = np.zeros(len(self.model.state_names)) if x0 is None else x0
        return self.evaluate_runways(x0, P, runway_list(runways, n_threads), n_threads)


@lru_cache(maxsize=8)
def _from_spec_cached(text: str) -> DiscreteBatch:
    spec = json.loads(text)
    return DiscreteBatch(spec_model(spec), spec["n_steps"], spec["dt"], spec["t_skip"], spec["input_substeps"],
                         dict(spec["constants"]), spec.get("chunk"), spec.get("compiled", True))


def _split(k: int, n_threads: int, multiple: int, most: int) -> list[tuple[int, int]]:
    """Ranges [a, b) covering 0..k, each a multiple of ``multiple`` long (k is), about ``most`` at most,
    as many as a multiple of ``n_threads`` when k allows."""
    groups = k // multiple
    n = n_threads * -(-(-(-k // most)) // n_threads)          # a multiple of the threads: no idle thread at the end
    size = max(1, -(-groups // n)) * multiple
    return [(a, min(k, a + size)) for a in range(0, k, size)]
