"""RK4 single-shooting graph of a generated model, its linearisation in the decision variables, and
Routh–Hurwitz stability conditions.

The generated closed-loop dynamics ``f(t, x, u, p)``, augmented with the running cost as a
quadrature state, are integrated by classical RK4 at a fixed step ``h`` (default 0.5 ms, i.e.
h·|λ|max ≈ 0.25 for the fastest closed-loop pole, the 2 ms derivative filter) with ``mapaccum``
over the run.  CasADi's algorithmic differentiation of that graph gives the exact derivatives of
the discrete objective and constraints.

Every number that is not structure — the base parameter values, the scale of each decision
variable, the Routh stability margin and the weight of the weighted objective — is a symbolic
*problem parameter* (:meth:`ShootingProblem.parameters`), so one compiled NLP serves every
parameter set of the same structure (see :mod:`sim.numerics.nlpsol_cache`).
"""

from __future__ import annotations

import functools
from collections.abc import Mapping

import casadi as ca
import numpy as np

from ..core.comfort import wk_state_space
from ..errors import InputError
from .stability import charpoly, routh_first_column
from .structure import reduce

OBJECTIVES = ("ise", "rms", "peak", "weighted", "wk", "settling")
#: time scale of the Routh array [rad/s] (keeps its entries O(1))
ROUTH_OMEGA0 = 100.0
#: built RK4 grids and output functions by structure (one compiled function serves every condition)
_GRIDS: dict = {}
#: the functions of the time loop (one RK4 step, the outputs at a node): with their derivatives,
#: the only ones of an NLP library worth gcc's optimiser (:func:`sim.numerics.nlpsol_cache.compiled_nlpsol`)
LOOP_FUNCTIONS = frozenset({"rk4", "outs", "rk4_steps", "rk4_block", "rk4_grid"})


class GainProblem:
    """Decision variables θ of a generated model (parameters θ·scale) and its linearised loop in θ.

    Every number that is not structure (the base parameter values, the scales) is a symbolic
    *problem parameter* (:meth:`parameters`), so one compiled NLP serves every parameter set of
    the same structure (see :mod:`sim.numerics.nlpsol_cache`).

    Parameters
    ----------
    model : Model
        The generated model (e.g. ``Model("active")``).
    params : ParameterGroup
        Base parameter values (decision parameters are replaced by ``θ·scale``).
    decision : sequence of str
        Parameter names optimised.
    scale : array_like, shape (nθ,)
        Value of each decision parameter at θ = 1.
    theta : casadi.MX, shape (nθ, 1), optional
        The decision variables, shared by several problems (robust tuning over conditions);
        default a new symbol.
    margin : float
        Stability margin σ [1/s] of :meth:`routh` (a problem parameter).
    basis : numpy.ndarray, shape (nx, r), optional
        The loop without its structural zero modes (:func:`.structure.marginal_basis`):
        :meth:`state_matrix`, :meth:`input_matrix`, :meth:`output_rows` and :meth:`routh` are of the
        reduced loop x = Q ξ; default the whole loop.

    Attributes
    ----------
    theta : casadi.MX, shape (nθ, 1)
    pvec : casadi.MX, shape (np, 1)
        The model's parameter vector as a function of θ and the problem parameters.
    """

    def __init__(self, model, params, decision, scale, *, theta=None, margin=0.0, basis=None):
        self.model = model
        self.basis = basis
        self.mod = model.module
        self.params = params
        names = [n for n, _, _ in self.mod.PARAMETERS]
        self.names, self.decision = names, tuple(decision)
        unknown = sorted(set(self.decision) - set(names))
        if unknown:
            raise InputError(f"decision parameter(s) {', '.join(map(repr, unknown))} not in model {model.alias!r}")
        self.scale = np.asarray(scale, float)
        self.outputs = [n for n, _, _ in self.mod.OUTPUTS]
        self.nx = len(self.mod.STATES)
        self.base = np.asarray(params.vector(names), float)
        self._p_sym, self._p_val = {}, {}
        base, sc = self.parameter("base", self.base), self.parameter("scale", self.scale)
        self.theta = ca.MX.sym("theta", len(self.decision)) if theta is None else theta
        idx = {n: i for i, n in enumerate(self.decision)}
        self.pvec = ca.vertcat(*[self.theta[idx[n]] * sc[idx[n]] if n in idx else base[i]
                                 for i, n in enumerate(names)])
        self._margin = self.parameter("margin", margin)

    def parameters(self) -> tuple[ca.MX, np.ndarray]:
        """The symbolic problem-parameter vector and its values.

        Returns
        -------
        p : casadi.MX, shape (np, 1)
        values : numpy.ndarray, shape (np,)
        """
        keys = list(self._p_sym)
        return (ca.vertcat(*[self._p_sym[k] for k in keys]),
                np.concatenate([np.atleast_1d(self._p_val[k]) for k in keys]))

    def parameter(self, name: str, value) -> ca.MX:
        """A new symbolic problem parameter ``name`` (scalar or vector, shape of ``value``).

        It is appended to :meth:`parameters` with ``value``.
        """
        if name in self._p_sym:
            raise InputError(f"problem parameter {name!r} exists already")
        value = np.atleast_1d(np.asarray(value, float)).ravel()
        self._p_sym[name] = ca.MX.sym(name, value.size)
        self._p_val[name] = value
        return self._p_sym[name]

    def function(self, *exprs, name="f") -> ca.Function:
        """``ca.Function(theta -> exprs)`` with the problem parameters at their values."""
        p, pval = self.parameters()
        full = ca.Function(name + "_p", [self.theta, p], list(exprs))
        th = ca.MX.sym("theta", self.theta.shape[0])
        return ca.Function(name, [th], full.call([th, ca.DM(pval)]))

    def state_matrix(self) -> ca.MX:
        """A(θ) = ∂f/∂x at x = 0, u = 0 [1/s], shape (r, r), from the generated Jacobian (reduced by ``basis``)."""
        return reduce(self.basis, self._jacobians()[0])[0]

    def input_matrix(self) -> ca.MX:
        """B(θ) = ∂f/∂u at x = 0, u = 0, shape (r, nu), from the generated Jacobian (reduced by ``basis``)."""
        return reduce(self.basis, self._jacobians()[0], self._jacobians()[1])[1]

    def output_rows(self, name: str) -> tuple[ca.MX, ca.MX]:
        """(C, D) rows of output ``name`` at x = 0, u = 0, shapes (1, r), (1, nu) (CasADi AD)."""
        if name not in self.outputs:
            raise InputError(f"unknown output {name!r} of model {self.model.alias!r}; expected one of "
                             f"{', '.join(self.outputs)}")
        k = self.outputs.index(name)
        C, D = self.model.output_jacobians(np.zeros(self.nx), np.zeros(len(self.mod.INPUTS)), self.pvec)
        return reduce(self.basis, self._jacobians()[0], None, C[k, :])[1], D[k, :]

    def routh(self, margin: float | None = None):
        """Routh first column (n,) of the characteristic polynomial of (A(θ) + σ·I)/ω0.

        All entries ≥ 0 ⇔ every closed-loop eigenvalue has Re ≤ −σ [1/s].

        Parameters
        ----------
        margin : float, optional
            σ [1/s]; default the symbolic problem parameter (value ``margin`` of the constructor).
        """
        sigma = self.margin if margin is None else float(margin)
        A = self.state_matrix()
        A = (A + sigma * ca.DM.eye(A.shape[0])) / ROUTH_OMEGA0
        return routh_first_column(charpoly(A))

    @property
    def margin(self) -> ca.MX:
        """The symbolic stability margin σ [1/s] (value ``margin`` of the constructor)."""
        return self._margin

    def _jacobians(self):
        return _jacobian_function(self.mod)(np.zeros(self.nx), np.zeros(len(self.mod.INPUTS)), self.pvec)


class ShootingProblem(GainProblem):
    """RK4 single-shooting graph of a generated model with some parameters as decision variables.

    Parameters
    ----------
    model, params, decision, scale, theta, basis
        As in :class:`GainProblem`.
    runway : RunwayInput or Mapping
        Input under the tyre, or ground-input name → profile for a multi-gear model (e.g.
        :func:`sim.aircraft.gear_runways`: ``{"y_nose": ..., "y_main": ...}``; the rate input
        ``<name>_dot`` follows from the profile).  Other inputs are 0.  The profiles are sampled
        at the RK4 stage times (:meth:`~sim.runway.RunwayInput.sample`) into a problem
        parameter, so problems that differ only in their runways share one graph.
    t_end : float
        Run length [s].
    h : float
        RK4 step [s].
    block : int
        RK4 steps between output (constraint) nodes.
    objective : str
        One of :data:`OBJECTIVES`: ``"ise"`` ∫ a² dt [(m/s²)²·s], ``"rms"`` √(∫ a² dt / T)
        [m/s²], ``"peak"`` max |a| (epigraph form, set up by the optimiser), ``"weighted"``
        ∫ (a² + w_d (ω_b² z1)²) dt with ω_b the passive body-mode frequency, ``"wk"`` the RMS
        of the ISO 2631-1 Wk-weighted a over the run [m/s²] (the weighting filter's eight
        states integrated with the model, from rest), ``"settling"`` ∫ t·z1² dt [m²·s²] (late
        motion weighted by its time).
    weight_displacement : float
        ``w_d`` of the weighted objective.
    margin : float
        Stability margin σ [1/s] of :meth:`routh`.
    signal : dict, optional
        The acceleration a(t) the objectives integrate, as output name → weight (a linear
        combination of model outputs, e.g. ``{"body_acceleration": 1, "pitch_acceleration": 10.4}``
        for the vertical acceleration of a fuselage station 10.4 m ahead of the CG).  Default
        ``{"body_acceleration": 1.0}`` (z1'').
    outputs : sequence of str, optional
        The model outputs carried at the nodes (:meth:`output`, ``Y``); default all.  An NLP
        that bounds two outputs need not compute (and differentiate) the fourteen others at
        every node.

    Attributes
    ----------
    X : casadi.MX, shape (nx + 1 (+ 8), n_nodes + 1)
        States, the running-cost quadrature (and the Wk filter's states) at the nodes.
    Y : casadi.MX, shape (len(outputs) (+ 1), n_nodes + 1)
        The carried model outputs at the nodes (then the objective signal a(t) when it is not z1'').
    t_nodes : numpy.ndarray, shape (n_nodes + 1,)
        Node times [s].
    """

    def __init__(self, model, params, decision, scale, runway, *, t_end=10.0, h=0.5e-3, block=4,
                 objective="ise", weight_displacement=1.0, margin=0.0, signal=None, theta=None, outputs=None,
                 basis=None):
        if objective not in OBJECTIVES:
            raise InputError(f"unknown objective {objective!r}; expected one of {', '.join(OBJECTIVES)}")
        super().__init__(model, params, decision, scale, theta=theta, margin=margin, basis=basis)
        self.objective = objective
        self.signal = dict(signal or {"body_acceleration": 1.0})
        unknown = sorted(set(self.signal) - set(self.outputs))
        if unknown:
            raise InputError(f"signal output(s) {', '.join(map(repr, unknown))} not in model {model.alias!r}; "
                             f"expected some of {', '.join(self.outputs)}")
        self.node_outputs = list(self.outputs) if outputs is None else list(dict.fromkeys(outputs))
        unknown = sorted(set(self.node_outputs) - set(self.outputs))
        if unknown:
            raise InputError(f"output(s) {', '.join(map(repr, unknown))} not in model {model.alias!r}; "
                             f"expected some of {', '.join(self.outputs)}")
        n_steps = round(t_end / h)
        if abs(n_steps * h - t_end) > 1e-9 or n_steps % block:
            raise InputError(f"t_end = {t_end} s must be a whole number of blocks of {block} x h = {h} s")
        self.n_nodes = n_steps // block
        self.t_nodes = h * block * np.arange(self.n_nodes + 1)
        self.t_end, self.h, self.block = t_end, h, block
        w_disp = weight_displacement * _body_frequency(self.mod, params) ** 4 if objective == "weighted" else 0.0
        w = self.parameter("w_disp", w_disp)
        profiles = dict(runway) if isinstance(runway, Mapping) else {"y": runway}
        self.ground = [g for name in profiles for g in (name, f"{name}_dot")]
        missing = sorted(set(self.ground) - {n for n, _, _ in self.mod.INPUTS})
        if missing:
            raise InputError(f"runway input(s) {', '.join(map(repr, missing))} not in model {model.alias!r}")
        N, ng = self.n_nodes, len(self.ground)
        samples = self._samples(profiles)
        u = self.parameter("runway_samples", samples)
        U, u_end = ca.reshape(u[:-ng], ng * (2 * block + 1), N), u[-ng:]
        grid, outs = self._grids()
        nw = grid.size1_out(0)
        pv = self.pvec
        X, Y = grid(ca.DM.zeros(nw), ca.DM(self.t_nodes[:-1]).T, ca.repmat(pv, 1, N), ca.repmat(w, 1, N), U)
        self.X = ca.horzcat(ca.DM.zeros(nw), X)
        self.Y = ca.horzcat(Y, outs(self.t_nodes[-1], X[:, -1], pv, u_end))
        self.ise = self.X[self.nx, -1]

    @property
    def acc(self) -> ca.MX:
        """The objective signal a(t) at the nodes, MX row (1, n_nodes + 1)."""
        return self.Y[-1, :] if self._extra_signal else self.output("body_acceleration")

    def _samples(self, profiles) -> np.ndarray:
        """The ground inputs at every RK4 stage time, node by node, then at the end.

        Node k's column holds, for j = 0 .. 2·block, the inputs (``self.ground`` order) at
        t_k + j·h/2; the last values are the inputs at ``t_end``.  Shape (ng·(2·block+1)·N + ng,).
        """
        offsets = 0.5 * self.h * np.arange(2 * self.block + 1)
        times = np.concatenate([(self.t_nodes[:-1][:, None] + offsets[None, :]).ravel(), self.t_nodes[-1:]])
        rows = []
        for profile in profiles.values():
            rows.extend(profile.sample(times))
        return np.asarray(rows).T.ravel()

    def _grids(self):
        """The RK4 grid and the output function, shared by problems of one structure.

        The grid is a ``mapaccum`` over the nodes of a block function: ``block`` RK4 steps (one
        step's code in a ``mapaccum`` loop) and the model's outputs at the block's start node.
        Carrying the outputs in the loop, rather than mapping an output function over the
        states afterwards, keeps the derivatives' code free of index tables over every node
        (the default PID design's C source: 19 MB → 3 MB, gcc -O1 30 s → 21 s); the arithmetic
        is the same (the same optimum, bit for bit).  The runway enters as samples at the stage
        times (:meth:`_samples`), so one grid serves every runway.
        """
        self._extra_signal = self.signal != {"body_acceleration": 1.0}
        key = (self.model.directory, self.model.name, id(self.mod), self.h, self.block, self.n_nodes, self.objective,
               tuple(sorted(self.signal.items())), tuple(self.ground), tuple(self.node_outputs))
        if key in _GRIDS:
            return _GRIDS[key]
        nx, h, N, block = self.nx, self.h, self.n_nodes, self.block
        nw = nx + 1 + (8 if self.objective == "wk" else 0)
        f = self.mod.build_dynamics()
        x = ca.SX.sym("x", nw)
        t = ca.SX.sym("t")
        p = ca.SX.sym("p", len(self.names))
        wd = ca.SX.sym("wd")
        q = ca.SX.sym("u", len(self.ground))  # the ground inputs at one time
        u = ca.vertcat(*[q[self.ground.index(n)] if n in self.ground else 0 for n, _, _ in self.mod.INPUTS])
        res = f(t, x[:nx], u, p)
        acc = sum(w * res[1 + self.outputs.index(n)] for n, w in self.signal.items())
        extra = []
        if self.objective == "wk":
            Aw, Bw, Cw, _ = wk_state_space()
            xw = x[nx + 1:]
            run = ca.mtimes(ca.DM(Cw), xw) ** 2
            extra = [ca.mtimes(ca.DM(Aw), xw) + ca.DM(Bw) * acc]
        elif self.objective == "settling":
            run = t * x[0] ** 2
        else:
            run = acc ** 2 + (wd * x[0] ** 2 if self.objective == "weighted" else 0)
        ode = ca.Function("ode", [t, x, p, wd, q], [ca.vertcat(res[0], run, *extra)])
        # a signal other than z1'' is appended to the outputs
        carried = [res[1 + self.outputs.index(n)] for n in self.node_outputs]
        out_fun = ca.Function("outs", [t, x, p, q], [ca.vertcat(*carried, *([acc] if self._extra_signal else []))])
        qh, q1 = ca.SX.sym("u_half", q.shape[0]), ca.SX.sym("u_end", q.shape[0])  # at t + h/2 and t + h
        k1 = ode(t, x, p, wd, q)
        k2 = ode(t + h / 2, x + h / 2 * k1, p, wd, qh)
        k3 = ode(t + h / 2, x + h / 2 * k2, p, wd, qh)
        k4 = ode(t + h, x + h * k3, p, wd, q1)
        rk4 = ca.Function("rk4", [x, t, p, wd, q, qh, q1], [x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)])
        # a block of RK4 steps (one step's code, called in a loop) and the outputs at its start node
        xm, tm, pm, wm = (ca.MX.sym(k, v.shape[0]) for k, v in zip("xtpw", (x, t, p, wd)))
        qm = ca.MX.sym("u", q.shape[0] * (2 * block + 1))  # the inputs at t_k + j·h/2, j = 0 .. 2·block
        Q = ca.reshape(qm, q.shape[0], 2 * block + 1)
        steps = rk4.mapaccum("rk4_steps", block)
        Xb = steps(xm, tm + ca.DM(h * np.arange(block)).T, ca.repmat(pm, 1, block), ca.repmat(wm, 1, block),
                   Q[:, 0:2 * block:2], Q[:, 1:2 * block:2], Q[:, 2:2 * block + 1:2])
        step = ca.Function("rk4_block", [xm, tm, pm, wm, qm], [Xb[:, -1], out_fun(tm, xm, pm, Q[:, 0])])
        _GRIDS[key] = built = (step.mapaccum("rk4_grid", N), out_fun)
        return built

    def output(self, name):
        """MX row (1, n_nodes+1) of a model output at the nodes (one of ``outputs``)."""
        if name not in self.node_outputs:
            raise InputError(f"output {name!r} is not carried at the nodes of this problem; carried: "
                             f"{', '.join(self.node_outputs)} (outputs=)")
        return self.Y[self.node_outputs.index(name), :]

    def cost(self):
        """MX objective (before the epigraph transformation of ``"peak"``)."""
        if self.objective in ("rms", "wk"):
            return ca.sqrt(self.ise / self.t_end)
        return self.ise


@functools.lru_cache(maxsize=None)
def _jacobian_function(mod) -> ca.Function:
    """The generated module's Jacobian Function, built once per module (every condition's
    linearisation calls the same Function, so the NLP's C code holds it, and its derivatives, once)."""
    return mod.build_jacobians()


def _is_gain(name: str) -> bool:
    """``Kp``, ``Ki``, ``Kd`` or a per-gear gain ``Kp_<gear>`` ..."""
    return name in ("Kp", "Ki", "Kd") or name.startswith(("Kp_", "Ki_", "Kd_"))


def _body_frequency(mod, params) -> float:
    """|λ| [rad/s] of the slowest oscillatory pole of the loop with zero gains."""
    names = [n for n, _, _ in mod.PARAMETERS]
    p = np.asarray(params.vector(names), float)
    p = np.where([_is_gain(n) for n in names], 0.0, p)
    A = np.array(mod.build_jacobians()(np.zeros(len(mod.STATES)), np.zeros(len(mod.INPUTS)), p)[0])
    lam = np.linalg.eigvals(A)
    osc = lam[np.abs(lam.imag) > 1e-6]
    return float(np.abs(osc).min())
