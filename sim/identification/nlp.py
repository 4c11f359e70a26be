"""The least-squares NLP of a fit, its Gauss–Newton Hessian, and the sensitivities at the estimate.

Decision variables z (n): the fitted parameters divided by their scales, θ = z ⊙ s.  NLP parameters
(so that one compiled library serves every fit of the same records' structure): the objective's
scale c, the scales s, and per record its model parameter vector (the fitted entries ignored), its
sink speed, its samples (channels × times) and the inverse noise level 1/σ of each channel.  With
the weighted residuals e = (ŷ(θ) − y)/σ over every record, channel and sample (N in all)::

    min_z  f = c·eᵀe / (2N),      Hessian given to IPOPT:  H = c·JᵀJ / N,  J = ∂e/∂z,

the Gauss–Newton Hessian (the residuals' curvature dropped), J by forward AD with n directions
through every record's chain (:mod:`sim.identification.chain`).  c = 1 / max diag H(z0) at the start
(:func:`objective_scale`) makes IPOPT's tolerance on the gradient a tolerance on the step in z
along the best-determined direction, whatever the noise levels (a noise-free record's weights
are 1e9 times a noisy one's).  The NLP functions, the Hessian among
them, are compiled to C and cached on disk (:func:`sim.numerics.nlpsol_cache.compiled_nlpsol`);
IPOPT then runs on that library.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from ..numerics.compiled import CompiledFunction, jit_available
from ..numerics.nlpsol_cache import compiled_nlpsol
from .chain import record_outputs
from .records import CHANNELS

#: version of the Hessian's formulation: part of the library name (the cache key hashes the NLP, not the Hessian)
GN_FORMAT = 1
#: C compiler flags of the fit's NLP library: -O3 solves the default benchmark (two 1-s records) 27 % faster
#: than the project's -O1 (4.9 s against 6.7 s) for 4 s more of gcc, once
FLAGS = ("-O3",)
#: IPOPT's starting barrier parameter: the bounds (rules such as > 0) are rarely active in a fit, and
#: the default 0.1 pulls the early iterates away from the least-squares steps
MU_INIT = 1e-6


def fitted_vector(q, fit_index, z, scale):
    """``q`` with the entries ``fit_index`` replaced by z ⊙ scale (a CasADi MX expression).

    Parameters
    ----------
    q : casadi.MX, shape (n_par, 1)
        A model parameter vector.
    fit_index : sequence of int
        Places of the fitted parameters in ``q``.
    z, scale : casadi.MX or DM, shape (n, 1)
        Scaled fitted parameters and their scales.

    Returns
    -------
    casadi.MX, shape (n_par, 1)
    """
    entries = [q[i] for i in range(q.size1())]
    for k, i in enumerate(fit_index):
        entries[i] = z[k] * scale[k]
    return ca.vertcat(*entries)


def nlp_parameters(scale, setups, sigma, c: float = 1.0) -> np.ndarray:
    """The NLP parameter vector: objective scale, scales, then per record (p, v0, samples, 1/σ per channel).

    Parameters
    ----------
    scale : numpy.ndarray, shape (n,)
    setups : sequence of RecordSetup
    sigma : sequence of numpy.ndarray
        Per record, the noise level σ of each of its channels [SI].
    c : float
        Objective scale.

    Returns
    -------
    numpy.ndarray
    """
    parts = [[float(c)], np.asarray(scale, float)]
    for s, sig in zip(setups, sigma):
        data = np.vstack([s.record.channels[c] for c in s.channels])
        parts += [s.p, [s.record.sink_speed], data.ravel(order="F"), 1.0 / np.asarray(sig, float)]
    return np.concatenate([np.ravel(np.asarray(a, float)) for a in parts])


def least_squares_nlp(setups, h: float, n: int, with_hessian: bool = True):
    """The NLP dict and its Gauss–Newton ``hess_lag`` Function (module docstring).

    Parameters
    ----------
    setups : sequence of RecordSetup
    h : float
        RK4 step [s].
    n : int
        Number of fitted parameters.
    with_hessian : bool
        Also build the Hessian (False: None; the NLP alone names its compiled library).

    Returns
    -------
    nlp : dict
        ``{"x", "p", "f", "g"}`` (no constraints).
    hess : casadi.Function or None
        ``(x, p, lam_f, lam_g) -> triu(lam_f · c · JᵀJ / N)``.
    """
    Z, c, S = ca.MX.sym("z", n), ca.MX.sym("c"), ca.MX.sym("scale", n)
    syms, res = [c, S], []
    for s in setups:
        K, C = s.record.t.size, len(s.channels)
        Q, V0, D, IW = ca.MX.sym("q", len(s.p)), ca.MX.sym("v0"), ca.MX.sym("y", C, K), ca.MX.sym("inv_sigma", C)
        Y = record_outputs(s.model, h, s.record.t, s.channels, fitted_vector(Q, s.fit_index, Z, S), V0)
        res.append(ca.vec((Y - D) * ca.repmat(IW, 1, K)))
        syms += [Q, V0, D, IW]
    residual = ca.Function("id_residual", [Z, *syms], [ca.vertcat(*res)])
    P = ca.MX.sym("P", sum(v.numel() for v in syms))
    args, at = [], 0
    for v in syms:
        args.append(ca.reshape(P[at:at + v.numel()], v.shape))
        at += v.numel()
    e = residual(Z, *args)
    N = e.size1()
    nlp = {"x": Z, "p": P, "f": 0.5 * P[0] * ca.sumsqr(e) / N, "g": ca.MX(0, 1)}
    if not with_hessian:
        return nlp, None
    J = ca.jtimes(e, Z, ca.DM.eye(n))
    lam_f, lam_g = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", 0)
    hess = ca.Function("nlp_hess_l", [Z, P, lam_f, lam_g], [ca.triu(lam_f * P[0] * ca.mtimes(J.T, J) / N)],
                       ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"])
    return nlp, hess


def objective_scale(solver, z, P) -> float:
    """c = 1 / max diag H(z) of the NLP with c = 1 (``P[0]``), or 1 when H(z) is 0 or not finite.

    Parameters
    ----------
    solver : casadi.Function
        The IPOPT solver (its ``nlp_hess_l`` is evaluated).
    z : numpy.ndarray, shape (n,)
        The start.
    P : numpy.ndarray
        NLP parameters (:func:`nlp_parameters`).

    Returns
    -------
    float
    """
    P = np.array(P, float)
    P[0] = 1.0
    H = np.array(solver.get_function("nlp_hess_l")(z, P, 1.0, np.zeros(0)))
    d = float(np.max(np.abs(np.diag(H)))) if H.size else 0.0
    return 1.0 / d if d > 0 and np.isfinite(d) else 1.0


def gauss_newton_solver(name: str, setups, h: float, n: int, solver):
    """IPOPT on the compiled least-squares NLP with the Gauss–Newton Hessian.

    Parameters
    ----------
    name : str
        Library name prefix (a C identifier).
    setups : sequence of RecordSetup
    h : float
        RK4 step [s].
    n : int
        Number of fitted parameters.
    solver : sim.numerics.options.SolverOptions
        ``max_iter``, ``tol``, ``verbose``, ``jit``.

    Returns
    -------
    casadi.Function
        The IPOPT solver (inputs x0, p, lbx, ubx).
    info : dict
        Library cache state (``"hit"``, ``"miss"`` or ``"off"``) and compile time [s].
    """
    from ..numerics.nlpsol_cache import library_has_key, library_intact, library_path

    nlp, _ = least_squares_nlp(setups, h, n, with_hessian=False)
    opts = {"ipopt.tol": solver.tol, "ipopt.acceptable_tol": max(solver.tol, 1e-6), "ipopt.max_iter": solver.max_iter,
            "ipopt.mu_init": MU_INIT, "ipopt.bound_relax_factor": 0.0, "ipopt.honor_original_bounds": "yes",
            "ipopt.print_level": 5 if solver.verbose else 0, "print_time": solver.verbose, "ipopt.sb": "yes",
            "calc_lam_p": False, "no_nlp_grad": True, "show_eval_warnings": False}
    lib_name = f"{name}_gn{GN_FORMAT}"
    if solver.jit and jit_available():
        # the library already built: load it without building the Hessian's graph (its forward
        # derivatives through the chains take a second); the key is compiled_nlpsol's own
        oracle = ca.Function("nlp", [nlp["x"], nlp["p"]], [nlp["f"], nlp["g"]], ["x", "p"], ["f", "g"])
        lib = library_path(oracle, lib_name, FLAGS, None, None, True)
        if library_intact(lib) and library_has_key(lib):
            return ca.nlpsol(name, "ipopt", str(lib), opts), {"cache": "hit", "compile_s": 0.0, "library": str(lib)}
    nlp, hess = least_squares_nlp(setups, h, n)
    vm, info = compiled_nlpsol(lib_name, nlp, {**opts, "hess_lag": hess}, compile=solver.jit, flags=FLAGS)
    if info["cache"] == "off":
        return vm, info
    # the library holds the compiled Gauss-Newton Hessian (nlp_hess_l): without hess_lag, IPOPT uses it
    return ca.nlpsol(name, "ipopt", info["library"], opts), info


def structure_key(setups, h: float, n: int, *extra) -> tuple:
    """A hashable key of what a compiled function depends on: model, step, records' times and channels.

    Parameters
    ----------
    setups : sequence of RecordSetup
    h : float
        RK4 step [s].
    n : int
        Number of fitted parameters.
    *extra : hashable
        What else distinguishes the function (its kind, the solver options).

    Returns
    -------
    tuple
    """
    import hashlib

    return (h, n, *extra, *((s.model, hashlib.sha256(s.record.t.tobytes()).hexdigest(), s.channels, s.fit_index, len(s.p))
                           for s in setups))


#: compiled functions of this process by structure (a fit repeated on records of the same times, e.g.
#: over noise seeds, rebuilds nothing); a few entries, the oldest dropped first
_CACHE: dict = {}
_CACHE_SIZE = 8


def cached(key, build):
    """``build()`` once per ``key`` in this process (:data:`_CACHE`).

    Parameters
    ----------
    key : hashable
        :func:`structure_key`.
    build : callable
        ``() -> object``.

    Returns
    -------
    object
    """
    if key not in _CACHE:
        if len(_CACHE) >= _CACHE_SIZE:
            _CACHE.pop(next(iter(_CACHE)))
        _CACHE[key] = build()
    return _CACHE[key]


class Sensitivity:
    """Every channel of every record's drop test and, optionally, its derivative by the fitted parameters.

    Parameters
    ----------
    setups : sequence of RecordSetup
    h : float
        RK4 step [s].
    n : int
        Number of fitted parameters.
    derivatives : bool
        Also ∂channel/∂θ (forward AD, n directions).
    compile : bool
        Compile to C (cached on disk) when a compiler exists; otherwise CasADi's virtual machine.
    """

    #: the channels evaluated (every channel a record may hold)
    CHANNELS = tuple(CHANNELS)

    def __init__(self, setups, h: float, n: int, derivatives: bool = True, compile: bool = True):
        Z, S = ca.MX.sym("z", n), ca.MX.sym("scale", n)
        ins, outs = [Z, S], []
        for s in setups:
            Q, V0 = ca.MX.sym("q", len(s.p)), ca.MX.sym("v0")
            Y = record_outputs(s.model, h, s.record.t, self.CHANNELS, fitted_vector(Q, s.fit_index, Z, S), V0)
            ins += [Q, V0]
            outs += [Y, ca.jtimes(ca.vec(Y), Z, ca.DM.eye(n))] if derivatives else [Y]
        fun = ca.Function("id_sensitivity" if derivatives else "id_values", ins, outs)
        self._fun = CompiledFunction(fun) if compile and jit_available() else (
            lambda *a: [np.array(v) for v in fun(*a)])
        self.records, self.n, self.derivatives = len(setups), n, derivatives

    def __call__(self, theta, scale, setups, v0: float | None = None):
        """Channels (and their derivatives) of every record at θ.

        Parameters
        ----------
        theta : numpy.ndarray, shape (n,)
            Fitted parameters [SI].
        scale : numpy.ndarray, shape (n,)
            Their scales (as the NLP's).
        setups : sequence of RecordSetup
            The records, of the structure this was built for (their parameter vectors and sink
            speeds are read here: one compiled function serves records of equal times).
        v0 : float, optional
            Sink speed [m/s] of the first record instead of its own (a drop not made, for advice).

        Returns
        -------
        list of (dict, dict or None)
            Per record: every channel [SI], shape (K,), and ∂channel/∂θ, shape (K, n) [channel unit
            per parameter unit] (None without derivatives).
        """
        args = [np.asarray(theta) / scale, scale]
        for k, s in enumerate(setups):
            args += [s.p, s.record.sink_speed if (v0 is None or k) else v0]
        res = self._fun(*args)
        out, per = [], 2 if self.derivatives else 1
        for k in range(self.records):
            Y = res[per * k]
            chans = {c: np.asarray(Y[i]).ravel() for i, c in enumerate(self.CHANNELS)}
            if not self.derivatives:
                out.append((chans, None))
                continue
            J = np.asarray(res[per * k + 1]).reshape(Y.shape[1], len(self.CHANNELS), self.n) / np.asarray(scale)
            out.append((chans, {c: J[:, i, :] for i, c in enumerate(self.CHANNELS)}))
        return out
