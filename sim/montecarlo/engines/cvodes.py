"""Per-sample CVODES path of the Monte Carlo for stiff / switching models (the nonlinear oleo gear).

The fixed-step RK4 batch (:mod:`sim.montecarlo.engines.rk4`) cannot integrate the nonlinear gear (end
stops, one-sided tyre, friction), so these models run sample by sample through SUNDIALS
CVODES (BDF, adaptive, the same tolerances as :func:`sim.simulation.simulate.simulate`).  To keep *one*
CasADi Function for every realisation — serializable, shipped to Dask workers and identical in
every process — the runway enters as data, not as a per-realisation expression:

* the random runway's periodic cubic B-spline (the spline :meth:`RandomRunway.expr` evaluates)
  is a parametric CasADi ``bspline`` whose coefficients are an *input* of the Function;
* the run is split into segments of ``segment_steps`` output intervals; a segment's integrator
  takes only the spline coefficients that cover it (a few hundred values), because CVODES'
  cost grows with the size of its parameter vector (a whole-run coefficient input was 20x
  slower in a trial);
* the segment Function ``S(x0, p, t0, xoff, c) -> (X, Z)`` integrates ``segment_steps``
  intervals from local time 0 (absolute time ``t0``), ``xoff`` [m] the distance of the first
  local coefficient, and returns the states ``X`` and monitored signals ``Z`` at the segment's
  output times; segments are chained in NumPy.

Initial state: the model's static equilibrium (for ``quarter_nonlinear``
:func:`sim.oleo.equilibrium.static_equilibrium` at the sample's parameters, lift ratio
``lam``), i.e. the state :func:`sim.oleo.equilibrium.taxi` starts from.  Metrics are peaks and
window RMS of the signals' *deviation from that equilibrium* (static strut and tyre loads
removed), so they are comparable with the linear models, which are written about the
equilibrium; peaks, RMS and the window are defined exactly as in
:class:`~sim.montecarlo.engines.rk4.BatchSimulator` (trapezoidal rule on the output grid).

Peak accuracy: the in-loop peaks are maxima over the output points (not located between them as
:mod:`sim.numerics.peaks` does for ``simulate()``).  Measured on one class-C runway at 55 m/s (nonlinear
gear, 4 s, dt 1 ms, seed 3) against the peak re-integrated between points: body displacement
exact to 1e-9, stroke low by 9e-5, tyre deflection by 1.8e-3, tyre force by 1.3e-2 and body
acceleration by 4.9e-2 (relative) — the tyre lifts off and re-contacts in impacts shorter than
the output interval (docs/guide/montecarlo.md).

Parallelism: the k samples of a chunk advance segment by segment through
``S.map(k, "thread", n_threads)`` (CasADi's own threads); a sample's numbers do not depend on
k or the thread count.
"""

from __future__ import annotations

import hashlib
import math
from functools import lru_cache

import casadi as ca
import numpy as np

from ...errors import InputError
from ..signals import SIGNALS, ground_inputs
from .common import check_constants, check_rows, check_window, freeze, metric_names, model_spec, runway_list, spec_model

#: CVODES settings (docs/theory/metrics.md, as simulate()): relative/absolute tolerance, max. step [s]
RTOL, ATOL = 1e-8, 1e-10
#: target segment length in output intervals (the largest divisor of n_steps not above it is used)
SEGMENT_STEPS = 100


def _equilibrium_oleo(model, p: np.ndarray) -> np.ndarray:
    from ...oleo.equilibrium import static_equilibrium

    prm = model.params_class.from_vector(model.parameter_names, p)
    return static_equilibrium(model, prm).x


#: generated model name -> initial-state function (model, p) -> x0 for the CVODES path
INITIAL_STATES = {"quarter_nonlinear": _equilibrium_oleo}
#: nominal parameter defaults of a Monte Carlo run (user overrides win): taxi with full weight
NOMINAL_DEFAULTS = {"quarter_nonlinear": {"lam": 0.0}}


def check_cvodes_supported(model) -> None:
    """Raise :class:`InputError` unless ``model`` can run through the per-sample CVODES path.

    Parameters
    ----------
    model : sim.core.model.Model
    """
    if len(ground_inputs(model)) != 1:
        raise InputError(f"Monte Carlo needs a model with exactly 1 tyre input, model {model.alias!r} has "
                         f"{ground_inputs(model)}")
    if model.name not in INITIAL_STATES:
        raise InputError(
            f"model {model.alias!r} declares the {model.default_integrator!r} integrator but has no static-"
            "equilibrium initialiser for the per-sample CVODES Monte Carlo path (known: "
            f"{', '.join(sorted(INITIAL_STATES))}); a stiff model needs one in "
            "sim.montecarlo.engines.cvodes.INITIAL_STATES")


def _segment_steps(n_steps: int, target: int = SEGMENT_STEPS) -> int:
    return max(d for d in range(1, min(target, n_steps) + 1) if n_steps % d == 0)


class CvodesBatchSimulator:
    """Per-sample metrics of a stiff model on random runways, by CVODES from static equilibrium.

    Parameters
    ----------
    model : sim.core.model.Model
        A single-tyre model with an entry in :data:`INITIAL_STATES`.
    n_steps : int
        Output intervals; ``t_end = n_steps · dt``.
    dt : float
        Output interval [s].
    t_skip : float
        Start of the RMS window [s].
    speed : float
        Ground speed of the runways [m/s].
    spacing : float
        Runway B-spline knot spacing h [m] (``RandomRunway.grid_spacing``).
    length : float
        Realisation length Lp [m] (``RandomRunway.realisation_length``); beyond it the
        elevation is held and its rate is 0.
    constants : dict, optional
        Constant non-runway inputs by name.

    Attributes
    ----------
    metric_names : tuple of str
        As :attr:`BatchSimulator.metric_names`.
    function : casadi.Function
        The segment Function ``S(x0, p, t0, xoff, c) -> (X, Z)``.
    """

    kind = "cvodes"
    jit = False
    #: runway batches synthesised bit-identically to the per-sample RandomRunway
    exact_runways = True

    def __init__(self, model, n_steps: int, dt: float, t_skip: float, speed: float, spacing: float,
                 length: float, constants: dict | None = None, _function: ca.Function | None = None):
        check_cvodes_supported(model)
        self.model = model
        self.n_steps, self.dt = int(n_steps), float(dt)
        self.t_skip = check_window(t_skip, self.n_steps, self.dt)
        self.speed, self.spacing, self.length = float(speed), float(spacing), float(length)
        self.constants = check_constants(model, constants)
        self.segment_steps = _segment_steps(self.n_steps)
        seg_len = self.speed * self.segment_steps * self.dt  # distance covered by a segment [m]
        self.n_coef = int(math.ceil(seg_len / self.spacing)) + 5  # local coefficients per segment
        self.signals = [s for s in SIGNALS
                        if (s[2] in model.output_names if s[1] == "output" else s[2] in model.state_names)]
        self.metric_names = metric_names(self.signals)
        self.function = _function if _function is not None else self._build()
        self._maps: dict = {}

    # ------------------------------------------------------------------ construction
    def _signals(self, x, outs):
        vals = []
        for _, kind, src, _ in self.signals:
            vals.append(x[self.model.state_names.index(src)] if kind == "state"
                        else outs[1 + self.model.output_names.index(src)])
        return ca.vertcat(*vals)

    def _build(self) -> ca.Function:
        m = self.model
        nx, npar = len(m.state_names), len(m.parameter_names)
        g = ground_inputs(m)[0]
        h, V, L = self.spacing, self.speed, self.length
        xd = ca.MX.sym("xd")
        cm = ca.MX.sym("c", self.n_coef)
        knots = (np.arange(self.n_coef + 4) - 3.0) * h
        s = ca.bspline(xd, cm, [knots.tolist()], [3], 1, {"lookup_mode": ["exact"]})
        spline = ca.Function("mc_runway_spline", [xd, cm], [s, ca.jacobian(s, xd)], {"never_inline": True})

        x, p, tau = ca.SX.sym("x", nx), ca.SX.sym("p", npar), ca.SX.sym("tau")
        t0, xoff, c = ca.SX.sym("t0"), ca.SX.sym("xoff"), ca.SX.sym("c", self.n_coef)
        t = t0 + tau
        dist = V * t
        y, dydx = spline(ca.fmin(ca.fmax(dist, 0.0), L) - xoff, c)
        inside = ca.logic_and(dist >= 0.0, dist <= L)
        values = {**self.constants, g: y, f"{g}_dot": ca.if_else(inside, V * dydx, 0.0)}
        u = ca.vertcat(*[values.get(n, 0.0) for n in m.input_names])
        outs = m.dynamics(t, x, u, p)
        theta = ca.vertcat(p, t0, xoff, c)
        grid = self.dt * np.arange(self.segment_steps + 1)
        opts = {"reltol": RTOL, "abstol": ATOL, "max_step_size": min(1e-2, 10 * self.dt), "max_num_steps": 200000}
        F = ca.integrator("mc_cvodes_segment", "cvodes", {"x": x, "p": theta, "t": tau, "ode": outs[0]},
                          0.0, grid[1:], opts)
        zfun = ca.Function("mc_signals", [tau, x, theta], [self._signals(x, outs)])
        X0, P = ca.MX.sym("x0", nx), ca.MX.sym("p", npar)
        T0, XO, C = ca.MX.sym("t0"), ca.MX.sym("xoff"), ca.MX.sym("c", self.n_coef)
        TH = ca.vertcat(P, T0, XO, C)
        X = F(x0=X0, p=TH)["xf"]
        n1 = self.segment_steps + 1
        Z = zfun.map(n1)(ca.DM(grid).T, ca.horzcat(X0, X), ca.repmat(TH, 1, n1))
        return ca.Function(f"mc_cvodes_{m.name}_n{self.segment_steps}", [X0, P, T0, XO, C], [X, Z],
                           ["x0", "p", "t0", "xoff", "c"], ["X", "Z"])

    @property
    def _signals0(self) -> ca.Function:
        """Signals at the initial state on a flat runway: ``(x, p) -> z`` (the equilibrium values)."""
        m = self.model
        x, p = ca.SX.sym("x", len(m.state_names)), ca.SX.sym("p", len(m.parameter_names))
        u = ca.vertcat(*[self.constants.get(n, 0.0) for n in m.input_names])
        return ca.Function("mc_signals_eq", [x, p], [self._signals(x, m.dynamics(0.0, x, u, p))])

    # ------------------------------------------------------------------ a run's engine
    @classmethod
    def run_substeps(cls, model, P, dt: float, speed: float) -> int:
        """1: CVODES chooses its own steps (the run configuration's ``substeps``)."""
        return 1

    @classmethod
    def for_run(cls, model, config, n_steps: int) -> "CvodesBatchSimulator":
        """The engine of a run (:class:`~sim.montecarlo.config.MonteCarloConfig`): its runways' speed, knot
        spacing and realisation length from the first sample's runway (all samples share them)."""
        rw = config.runway(0)
        return cls(model, n_steps, config.dt, config.t_skip, config.speed, rw.grid_spacing, rw.realisation_length,
                   config.constants)

    # ------------------------------------------------------------------ serialisation
    def spec(self) -> dict:
        """Plain-data description (for shipping to workers with :meth:`from_spec`)."""
        return {"kind": self.kind, **model_spec(self.model), "n_steps": self.n_steps, "dt": self.dt,
                "t_skip": self.t_skip, "speed": self.speed, "spacing": self.spacing, "length": self.length,
                "constants": dict(self.constants), "function": self.function.serialize()}

    @classmethod
    def from_spec(cls, spec: dict) -> "CvodesBatchSimulator":
        """Rebuild from :meth:`spec`: the CasADi Function is deserialized, not re-derived."""
        return _from_spec_cached(freeze(spec))

    @property
    def digest(self) -> str:
        """sha256 of the serialized Function (identifies the numerics of a run)."""
        return hashlib.sha256(self.function.serialize().encode()).hexdigest()

    # ------------------------------------------------------------------ evaluation
    def initial_states(self, P) -> np.ndarray:
        """Static-equilibrium initial states, shape (k, nx), of parameter vectors ``P`` (k, np)."""
        init = INITIAL_STATES[self.model.name]
        return np.array([init(self.model, p) for p in np.atleast_2d(P)])

    def _coefficients(self, runway, seg: int) -> tuple[float, np.ndarray]:
        """``(xoff, c)`` of segment ``seg``: its first covered knot distance [m] and local coefficients."""
        sp = runway._spline
        if abs(sp.h - self.spacing) > 1e-12 * self.spacing or abs(runway.realisation_length - self.length) > 1e-9:
            raise InputError(f"runway {runway.label()} has knot spacing {sp.h:g} m and length "
                             f"{runway.realisation_length:g} m, expected {self.spacing:g} m and {self.length:g} m")
        dist0 = min(max(self.speed * seg * self.segment_steps * self.dt, 0.0), self.length)
        j0 = min(int(math.floor(dist0 / self.spacing)), sp.n - 1)
        coef = sp._c  # c[-1] .. c[N+2]: index j .. j+3 is active on [j h, (j+1) h)
        c = np.zeros(self.n_coef)
        avail = coef[j0:j0 + self.n_coef]
        c[:avail.size] = avail
        return j0 * self.spacing, c

    def _mapped(self, k: int, n_threads: int):
        key = (k, n_threads)
        if key not in self._maps:
            self._maps[key] = self.function if k == 1 else self.function.map(k, "thread", n_threads)
        return self._maps[key]

    def evaluate_runways(self, x0, P, runways, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples.

        Parameters
        ----------
        x0 : array_like, shape (k, nx) or None
            Initial states; None = :meth:`initial_states` of ``P``.
        P : array_like, shape (k, np)
            Parameter vectors [SI].
        runways : sequence of RandomRunway, length k
            Realisations with this simulator's speed, spacing and length.
        n_threads : int
            CasADi map threads.

        Returns
        -------
        numpy.ndarray, shape (k, m)
            Metrics in :attr:`metric_names` order (deviations from the initial equilibrium).
        """
        P = np.atleast_2d(np.asarray(P, float))
        k = P.shape[0]
        X = self.initial_states(P) if x0 is None else np.atleast_2d(np.asarray(x0, float))
        if X.shape != (k, len(self.model.state_names)):
            raise InputError(f"x0 must have shape ({k}, {len(self.model.state_names)}), got {X.shape}")
        for rw in runways:
            rw.check_covers(self.n_steps * self.dt)
            if rw.speed != self.speed or rw.start != 0.0:
                raise InputError(f"runway {rw.label()} must have speed {self.speed:g} m/s and start 0 s")
        z_eq = np.array([np.array(self._signals0(X[i], P[i])).ravel() for i in range(k)])  # (k, ns)
        F = self._mapped(k, max(1, int(n_threads)))
        ns, nseg = len(self.signals), self.n_steps // self.segment_steps
        Z = np.empty((k, ns, self.n_steps + 1))
        x = X.T.copy()  # (nx, k)
        for seg in range(nseg):
            coefs = [self._coefficients(rw, seg) for rw in runways]
            xoff = np.array([[c[0] for c in coefs]])
            C = np.array([c[1] for c in coefs]).T
            t0 = np.full((1, k), seg * self.segment_steps * self.dt)
            Xs, Zs = F(x, P.T, t0, xoff, C)
            Xs, Zs = np.array(Xs), np.array(Zs)  # (nx, k*steps), (ns, k*steps)
            steps, a = self.segment_steps, seg * self.segment_steps
            Z[:, :, a:a + steps + 1] = Zs.reshape(ns, k, steps + 1).transpose(1, 0, 2)
            x = Xs.reshape(Xs.shape[0], k, steps)[:, :, -1]
        return _metrics(Z - z_eq[:, :, None], self.dt, self.t_skip, self.n_steps)

    def evaluate_samples(self, x0, P, runways, n_threads: int = 1) -> np.ndarray:
        """Metrics of k samples (:class:`~sim.montecarlo.engine.SampleBatchEngine`): :meth:`evaluate_runways`.

        Parameters
        ----------
        x0 : array_like, shape (k, nx), or None
            Initial states; None: each sample's static equilibrium (:meth:`initial_states`).
        P : array_like, shape (k, np)
            Parameter vectors [SI].
        runways : RandomRunwayBatch or sequence of RandomRunway, length k
            A batch is synthesised over ``n_threads`` threads.
        n_threads : int
            Threads.

        Returns
        -------
        numpy.ndarray, shape (k, m)
        """
        P = check_rows(P, runways)
        return self.evaluate_runways(x0, P, runway_list(runways, n_threads), n_threads)


def _metrics(D: np.ndarray, dt: float, t_skip: float, n_steps: int) -> np.ndarray:
    """Peaks over the run and trapezoidal window RMS of signals ``D`` (k, ns, n+1), as BatchSimulator."""
    t = dt * np.arange(n_steps)
    w = (t >= t_skip - 1e-9 * dt).astype(float)  # weight of interval k (its start >= t_skip)
    sq = D * D
    sums = ((sq[:, :, :-1] + sq[:, :, 1:]) * (dt / 2) * w).sum(axis=2)
    peaks = np.abs(D).max(axis=2)
    return np.concatenate([peaks, np.sqrt(sums / (n_steps * dt - t_skip))], axis=1)


@lru_cache(maxsize=4)
def _from_spec_cached(frozen) -> CvodesBatchSimulator:
    spec = dict(frozen)
    return CvodesBatchSimulator(spec_model(spec), spec["n_steps"], spec["dt"], spec["t_skip"], spec["speed"],
                                spec["spacing"], spec["length"], dict(spec["constants"]),
                                _function=ca.Function.deserialize(spec["function"]))
