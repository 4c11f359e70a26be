"""RK4 single-shooting graph of a generated model, and Routh–Hurwitz stability conditions.

The generated closed-loop dynamics ``f(t, x, u, p)``, augmented with the running cost as a
quadrature state, are integrated by classical RK4 at a fixed step ``h`` (default 0.5 ms, i.e.
h·|λ|max ≈ 0.25 for the fastest closed-loop pole, the 2 ms derivative filter) with ``mapaccum``
over the run.  CasADi's algorithmic differentiation of that graph gives the exact derivatives of
the discrete objective and constraints.

Every number that is not structure — the base parameter values, the scale of each decision
variable, the Routh stability margin and the weight of the weighted objective — is a symbolic
*problem parameter* (:meth:`ShootingProblem.parameters`), so one compiled NLP serves every
parameter set of the same structure (see :mod:`sim.nlpsol_cache`).
"""

from __future__ import annotations

from collections.abc import Mapping

import casadi as ca
import numpy as np

from ..errors import InputError

OBJECTIVES = ("ise", "rms", "peak", "weighted")
#: time scale of the Routh array [rad/s] (keeps its entries O(1))
ROUTH_OMEGA0 = 100.0


class ShootingProblem:
    """RK4 single-shooting graph of a generated model with some parameters as decision variables.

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
    runway : RunwayInput or Mapping
        Input under the tyre, or ground-input name → profile for a multi-gear model (e.g.
        :func:`sim.aircraft.gear_runways`: ``{"y_nose": ..., "y_main": ...}``; the rate input
        ``<name>_dot`` follows from the profile).  Other inputs are 0.
    t_end : float
        Run length [s].
    h : float
        RK4 step [s].
    block : int
        RK4 steps between output (constraint) nodes.
    objective : str
        One of :data:`OBJECTIVES`: ``"ise"`` ∫ z1''² dt, ``"rms"`` √(∫ z1''² dt / T), ``"peak"``
        max |z1''| (epigraph form, set up by the optimiser), ``"weighted"``
        ∫ (z1''² + w_d (ω_b² z1)²) dt with ω_b the passive body-mode frequency.
    weight_displacement : float
        ``w_d`` of the weighted objective.
    margin : float
        Stability margin σ [1/s] of :meth:`routh`.
    signal : dict, optional
        The acceleration a(t) the objectives integrate, as output name → weight (a linear
        combination of model outputs, e.g. ``{"body_acceleration": 1, "pitch_acceleration": 10.4}``
        for the vertical acceleration of a fuselage station 10.4 m ahead of the CG).  Default
        ``{"body_acceleration": 1.0}`` (z1'').

    Attributes
    ----------
    theta : casadi.MX, shape (nθ, 1)
        Decision variables.
    X : casadi.MX, shape (nx + 1, n_nodes + 1)
        States and the running-cost quadrature at the nodes.
    Y : casadi.MX, shape (ny (+ 1), n_nodes + 1)
        Model outputs at the nodes (then the objective signal a(t) when it is not z1'').
    acc : casadi.MX, shape (1, n_nodes + 1)
        The objective signal a(t) at the nodes.
    t_nodes : numpy.ndarray, shape (n_nodes + 1,)
        Node times [s].
    """

    def __init__(self, model, params, decision, scale, runway, *, t_end=10.0, h=0.5e-3, block=4,
                 objective="ise", weight_displacement=1.0, margin=0.0, signal=None):
        if objective not in OBJECTIVES:
            raise InputError(f"unknown objective {objective!r}; expected one of {', '.join(OBJECTIVES)}")
        self.model = model
        self.mod = model.module
        self.params, self.objective = params, objective
        names = [n for n, _, _ in self.mod.PARAMETERS]
        self.names, self.decision = names, tuple(decision)
        self.scale = np.asarray(scale, float)
        self.outputs = [n for n, _, _ in self.mod.OUTPUTS]
        self.signal = dict(signal or {"body_acceleration": 1.0})
        unknown = sorted(set(self.signal) - set(self.outputs))
        if unknown:
            raise InputError(f"signal output(s) {', '.join(map(repr, unknown))} not in model {model.alias!r}; "
                             f"expected some of {', '.join(self.outputs)}")
        self.nx = len(self.mod.STATES)
        n_steps = round(t_end / h)
        if abs(n_steps * h - t_end) > 1e-9 or n_steps % block:
            raise InputError(f"t_end = {t_end} s must be a whole number of blocks of {block} x h = {h} s")
        self.n_nodes = n_steps // block
        self.t_nodes = h * block * np.arange(self.n_nodes + 1)
        self.t_end, self.h = t_end, h
        self.base = np.asarray(params.vector(names), float)
        # symbolic problem parameters and their values
        self._p_sym = {"base": ca.MX.sym("base", len(names)), "scale": ca.MX.sym("scale", len(self.decision)),
                       "margin": ca.MX.sym("margin"), "w_disp": ca.MX.sym("w_disp")}
        w_disp = weight_displacement * _body_frequency(self.mod, params) ** 4 if objective == "weighted" else 0.0
        self._p_val = {"base": self.base, "scale": self.scale, "margin": np.array([margin]),
                       "w_disp": np.array([w_disp])}
        self.theta = ca.MX.sym("theta", len(self.decision))
        idx = {n: i for i, n in enumerate(self.decision)}
        base, sc = self._p_sym["base"], self._p_sym["scale"]
        self.pvec = ca.vertcat(*[self.theta[idx[n]] * sc[idx[n]] if n in idx else base[i]
                                 for i, n in enumerate(names)])
        self._build(runway, block, objective)

    def _build(self, runway, block, objective):
        nx, h, N = self.nx, self.h, self.n_nodes
        f = self.mod.build_dynamics()
        x = ca.SX.sym("x", nx + 1)
        t = ca.SX.sym("t")
        p = ca.SX.sym("p", len(self.names))
        wd = ca.SX.sym("wd")
        u = ca.vertcat(*[_ground_inputs(runway, t).get(n, 0) for n, _, _ in self.mod.INPUTS])
        res = f(t, x[:nx], u, p)
        acc = sum(w * res[1 + self.outputs.index(n)] for n, w in self.signal.items())
        run = acc ** 2
        if objective == "weighted":
            run = run + wd * x[0] ** 2
        ode = ca.Function("ode", [t, x, p, wd], [ca.vertcat(res[0], run)])
        xk = x
        for i in range(block):
            ti = t + i * h
            k1 = ode(ti, xk, p, wd)
            k2 = ode(ti + h / 2, xk + h / 2 * k1, p, wd)
            k3 = ode(ti + h / 2, xk + h / 2 * k2, p, wd)
            k4 = ode(ti + h, xk + h * k3, p, wd)
            xk = xk + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        step = ca.Function("rk4_block", [x, t, p, wd], [xk])
        # a signal other than z1'' is appended to the outputs (z1'' alone keeps the graph, and the
        # content hash of compiled NLPs, of the single-output-signal problems)
        self._extra_signal = self.signal != {"body_acceleration": 1.0}
        out_fun = ca.Function("outs", [t, x, p], [ca.vertcat(*res[1:], *([acc] if self._extra_signal else []))])
        pv, w = self.pvec, self._p_sym["w_disp"]
        X = step.mapaccum("rk4_grid", N)(ca.DM.zeros(nx + 1), ca.DM(self.t_nodes[:-1]).T,
                                         ca.repmat(pv, 1, N), ca.repmat(w, 1, N))
        X = ca.horzcat(ca.DM.zeros(nx + 1), X)
        self.X = X
        self.Y = out_fun.map(N + 1)(ca.DM(self.t_nodes).T, X, ca.repmat(pv, 1, N + 1))
        self.ise = X[nx, -1]
        self.acc = self.Y[-1, :] if self._extra_signal else self.output("body_acceleration")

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

    def output(self, name):
        """MX row (1, n_nodes+1) of a model output at the nodes."""
        return self.Y[self.outputs.index(name), :]

    def cost(self):
        """MX objective (before the epigraph transformation of ``"peak"``)."""
        if self.objective == "rms":
            return ca.sqrt(self.ise / self.t_end)
        return self.ise

    def function(self, *exprs, name="f") -> ca.Function:
        """``ca.Function(theta -> exprs)`` with the problem parameters at their values."""
        p, pval = self.parameters()
        full = ca.Function(name + "_p", [self.theta, p], list(exprs))
        th = ca.MX.sym("theta", self.theta.shape[0])
        return ca.Function(name, [th], full.call([th, ca.DM(pval)]))

    def routh(self, margin: float | None = None):
        """Routh first column (n,) of the characteristic polynomial of (A(θ) + σ·I)/ω0.

        All entries ≥ 0 ⇔ every closed-loop eigenvalue has Re ≤ −σ [1/s].

        Parameters
        ----------
        margin : float, optional
            σ [1/s]; default the symbolic problem parameter (value ``margin`` of the constructor).
        """
        sigma = self.margin if margin is None else float(margin)
        A = (self.state_matrix() + sigma * ca.DM.eye(self.nx)) / ROUTH_OMEGA0
        return routh_first_column(charpoly(A))

    @property
    def margin(self) -> ca.MX:
        """The symbolic stability margin σ [1/s] (value ``margin`` of the constructor)."""
        return self._p_sym["margin"]

    def state_matrix(self) -> ca.MX:
        """A(θ) = ∂f/∂x at x = 0, u = 0 [1/s], shape (nx, nx), from the generated Jacobian."""
        J = self.mod.build_jacobians()
        return J(np.zeros(self.nx), np.zeros(len(self.mod.INPUTS)), self.pvec)[0]


def _ground_inputs(runway, t) -> dict:
    """Input name → CasADi expression of the runway profile(s) at time ``t``."""
    if isinstance(runway, Mapping):
        out = {}
        for name, profile in runway.items():
            out[name], out[f"{name}_dot"] = profile.expr(t)
        return out
    y, yd = runway.expr(t)
    return {"y": y, "y_dot": yd}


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


def charpoly(A):
    """Characteristic polynomial coefficients [c0, ..., cn] (cn = 1) by Faddeev–LeVerrier.

    Parameters
    ----------
    A : casadi.MX or SX or DM, shape (n, n)

    Returns
    -------
    list
        Coefficients, lowest degree first, as CasADi expressions.
    """
    n = A.shape[0]
    c = [None] * (n + 1)
    c[n] = 1.0
    Mk = ca.DM.zeros(n, n)
    eye = ca.DM.eye(n)
    for k in range(1, n + 1):
        Mk = ca.mtimes(A, Mk) + c[n - k + 1] * eye
        c[n - k] = -ca.trace(ca.mtimes(A, Mk)) / k
    return c


def routh_first_column(c):
    """First column of the Routh array of Σ c_k s^k (lowest degree first), entries 1..n.

    The polynomial is Hurwitz iff every entry (and c_n) is > 0.

    Parameters
    ----------
    c : list
        Coefficients c0..cn.

    Returns
    -------
    casadi expression, shape (n, 1)
    """
    n = len(c) - 1
    hi = list(reversed(c))   # c_n, c_{n-1}, ..., c_0
    r0 = hi[0::2]
    r1 = hi[1::2]
    width = len(r0)
    r0 = r0 + [0.0] * (width - len(r0))
    r1 = r1 + [0.0] * (width - len(r1))
    col = [r1[0]]
    for _ in range(n - 1):
        r2 = [(r1[0] * r0[j + 1] - r0[0] * r1[j + 1]) / r1[0] for j in range(width - 1)] + [0.0]
        col.append(r2[0])
        r0, r1 = r1, r2
    return ca.vertcat(*col)
