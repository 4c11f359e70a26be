"""H2 ride-comfort objective: stationary Wk-weighted RMS body acceleration on a random runway.

The linearised closed loop ``x' = A x + B u``, ``a = c x`` (u = [y, ẏ], the runway elevation
[m] and its rate [m/s]; a the body acceleration [m/s²], no feedthrough from u) is driven by the
runway shaping filter of :class:`~sim.covariance.ShapingFilter` (unit white noise w → η = [y, ẏ]
at ground speed V, ISO 8608 class) and its acceleration feeds the ISO 2631-1 Wk weighting
(:func:`sim.core.comfort.wk_state_space`, states ξ).  The augmented system, states X = [x, η, ξ],

    Aₐ = [[A, B Cu, 0], [0, Af, 0], [Bw c, 0, Aw]],   Bₐ = [B Du; Bf; 0],   aw = [0, 0, Cw] X,

has the stationary covariance P of ``Aₐ P + P Aₐᵀ + Bₐ Bₐᵀ = 0`` and the objective is
``σ_w = √(Cₐ P Cₐᵀ)`` [m/s²], the RMS of the Wk-weighted acceleration.

In the CasADi graph (:func:`wk_rms_expression`) the equation is solved in balanced, time-scaled
coordinates: ``Ã = T⁻¹ Aₐ T / ω0``, ``B̃ = T⁻¹ Bₐ / √ω0`` and ``Ã P̃ + P̃ Ãᵀ + B̃ B̃ᵀ = 0``,
``P = T P̃ T``, with T = diag(t) the :func:`~sim.covariance.balance_scaling` of Aₐ fixed at a
reference point (exact powers of 2) and ω0 = :data:`sim.active.stability.OMEGA0`.  The
Kronecker-sum system (n_a² unknowns, n_a = n + 2 + 8 = 18 for the quarter gear) is solved by
sparse QR (:func:`sim.active.stability.lyapunov_solution`), so derivatives are exact.  The poles
of Aₐ range from the Wk high-pass and the body modes (1.7–6 rad/s at the Ziegler–Nichols gains)
and the shaping filter's ω_c = 2π V n_low (3.5 rad/s at 55 m/s) to the servo/filter poles
(~500 rad/s), the Wk low-pass (628 rad/s) and the filter's roll-off ω_h = 2π V n_high
(3.5e3 rad/s at 55 m/s); the Kronecker matrix has a 2-norm condition number ~4e6 there (the time
scale ω0 does not change it, it only keeps the entries O(1)).  Measured for the quarter gear at
55 m/s on class C: the MX value agrees with a long-double-refined solve of the same equation to
8e-11 relative (the NumPy Bartels–Stewart path of :func:`stationary_wk_rms`, 1e-12), also for
Ki down to 1e-8 × its ZN value.

Stationarity needs a stable loop.  The Kronecker system is solvable whenever no two
eigenvalues of Aₐ sum to zero, so for a non-Hurwitz A the graph still returns a number (e.g.
0.08 m/s² at Kp = 0.05, Ki = 0.03, Kd = 0.002, an unstable loop), or NaN when Cₐ P Cₐᵀ < 0; P is
then not a covariance and the number means nothing.  P itself gives no usable certificate
(driven by one noise input it is nearly singular, cond P ~1e15 even for a stable loop, so its
LDLᵀ pivots' signs are rounding), hence an optimiser using this objective needs a stability
constraint alongside (:func:`sim.active.stability.lyapunov_margin`, or the Routh constraints of
the shooting problem).  Near the stability boundary σ_w → ∞.  At Ki = 0 exactly the PID's
integral state is a pure integrator (eigenvalue 0: the integral of a random error has no
stationary variance, although the acceleration's has a limit as Ki → 0), the Kronecker matrix
is singular and the evaluation fails: keep Ki > 0.  :func:`stationary_wk_rms` (NumPy) refuses
any loop with an eigenvalue Re ≥ 0 with :class:`~sim.errors.UnstableError`.
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np

from ..core.comfort import wk_state_space
from ..covariance import ShapingFilter, balance_scaling, frequency_response, log_simpson, solve_lyapunov
from ..errors import InputError, UnstableError
from ..core.linear import LinearModel
from .stability import OMEGA0, lyapunov_solution
from .structure import marginal_basis, reduce
from .ziegler_nichols import model_argument

#: frequency-domain integral of :func:`wk_rms_by_frequency`: points per decade, decades beyond the corners
POINTS_PER_DECADE, DECADES_BEYOND = 2000, 6.0
#: gain parameters of the PID block, in the order of the gain vector
GAINS = ("Kp", "Ki", "Kd")


def augment(A, B, c, shaping: ShapingFilter, block=np.block):
    """(Aₐ, Bₐ, Cₐ) of [loop; shaping filter; Wk] (module docstring) with ``block`` building block matrices.

    Parameters
    ----------
    A, B, c
        The loop: shapes (n, n), (n, 2) (inputs [y, ẏ]) and (1, n) (the acceleration).
    shaping : ShapingFilter
    block : callable
        ``numpy.block`` (default) or a CasADi equivalent.
    """
    Af, Bf, Cu, Du = shaping.state_space()
    Aw, Bw, Cw, _ = wk_state_space()
    n, k, q = A.shape[0], Af.shape[0], Aw.shape[0]
    z = np.zeros
    Aa = block([[A, B @ Cu, z((n, q))], [z((k, n)), Af, z((k, q))], [Bw @ c, z((q, k)), Aw]])
    Ba = block([[B @ Du], [Bf], [z((q, 1))]])
    Ca = np.hstack([z((1, n + k)), Cw])
    return Aa, Ba, Ca


def _mx_block(rows):
    return ca.vertcat(*[ca.horzcat(*[ca.DM(b) if isinstance(b, np.ndarray) else b for b in r]) for r in rows])


def _check_loop(A, B, c, d, what: str, require_stable: bool = True):
    """Numeric loop matrices as float arrays ((n, n), (n, 2), (1, n), (1, 2)); typed errors otherwise."""
    try:
        A, B, c = (np.atleast_2d(np.asarray(M, dtype=float)) for M in (A, B, c))
        d = np.zeros((1, 2)) if d is None else np.atleast_2d(np.asarray(d, dtype=float))
    except (TypeError, ValueError) as exc:
        raise InputError(f"{what}: loop matrices must be real numeric arrays: {exc}") from None
    n = A.shape[0]
    for name, M, shape in (("A", A, (n, n)), ("B", B, (n, 2)), ("c", c, (1, n)), ("d", d, (1, 2))):
        if M.shape != shape:
            raise InputError(f"{what}: {name} must have shape {shape} (u = [y, y_dot], one acceleration row), "
                             f"got {M.shape}")
        if not np.all(np.isfinite(M)):
            raise InputError(f"{what}: {name} must be finite, got non-finite entries")
    if np.any(d != 0.0):
        raise InputError(f"{what}: the acceleration must have no feedthrough from [y, y_dot] (d = 0; the Wk "
                         f"weighting of a white-noise-driven feedthrough is not the intended objective), "
                         f"got d = {d.ravel().tolist()}")
    lam = np.linalg.eigvals(A)
    worst = lam[np.argmax(lam.real)]
    if require_stable and not worst.real < 0.0:
        raise UnstableError(f"{what}: a stationary RMS needs a stable closed loop: expected every eigenvalue of A "
                            f"with Re < 0 1/s, found {worst:.6g} 1/s")
    return A, B, c


def wk_rms_expression(A, B, c, shaping: ShapingFilter, reference, *, parameter=None, also=()):
    """MX expression of the stationary Wk-weighted RMS acceleration [m/s²] of a linear loop.

    Parameters
    ----------
    A : casadi.MX, shape (n, n)
        Closed-loop state matrix [1/s] (a function of the decision variables).
    B : casadi.MX, shape (n, 2)
        Input matrix of u = [y, ẏ] (runway elevation [m], its rate [m/s]).
    c : casadi.MX, shape (1, n)
        Output row of the (unweighted) acceleration [m/s² per state unit].
    shaping : ShapingFilter
        Runway model (speed, ISO 8608 class, band).
    reference : tuple of array_like
        ``(A0, B0, c0, d0)``: the values of A, B, c and of the acceleration's feedthrough d from
        [y, ẏ] (shape (1, 2)) at a reference point (e.g. the optimiser's start).  They fix the
        balancing T and are checked: d0 must be zero and A0 Hurwitz.
    parameter : callable, optional
        ``parameter(name, value) -> casadi.MX`` registering a symbolic problem parameter
        (:meth:`~sim.active.shooting.ShootingProblem.parameter`), so that a compiled NLP does not
        depend on the balancing; default: the balancing is a constant of the graph.
    also : sequence of casadi.MX, each shape (1, n)
        Further output rows of the loop's states (e.g. the spool position) whose stationary RMS
        is wanted from the same covariance.

    Returns
    -------
    casadi.MX, shape (1 + len(also), 1)
        σ_w [m/s²], then the RMS of each ``also`` row; meaningful only where A is Hurwitz (see the
        module docstring).

    Raises
    ------
    InputError
        Malformed reference, or a non-zero feedthrough d0 (the H2 norm would be infinite).
    UnstableError
        A0 is not Hurwitz (no stationary state at the reference point).

    Examples
    --------
    A single mass on a tyre spring/damper (m = 100 kg, k = 1e5 N/m, c = 1e3 N·s/m):

    >>> A0 = np.array([[0.0, 1.0], [-1e3, -10.0]]); B0 = np.array([[0.0, 0.0], [1e3, 10.0]])
    >>> c0 = A0[1:2]; k = ca.MX.sym("k")
    >>> A = ca.vertcat(ca.horzcat(0, 1), ca.horzcat(-k / 100, -10))
    >>> s = wk_rms_expression(A, ca.DM(B0), A[1, :], ShapingFilter(30.0), (A0, B0, c0, np.zeros((1, 2))))
    >>> f = ca.Function("f", [k], [s])
    >>> bool(abs(float(f(1e5)) / stationary_wk_rms(A0, B0, c0, shaping=ShapingFilter(30.0)) - 1) < 1e-9)
    True
    """
    if not isinstance(shaping, ShapingFilter):
        raise InputError(f"shaping must be a sim.covariance.ShapingFilter, got {type(shaping).__name__}")
    if len(reference) != 4:
        raise InputError(f"reference must be (A0, B0, c0, d0), got {len(reference)} items")
    A0, B0, c0 = _check_loop(*reference, what="wk_rms_expression reference")
    n = A0.shape[0]
    if A.shape != (n, n) or B.shape != (n, 2) or c.shape != (1, n):
        raise InputError(f"A, B, c must have shapes ({n}, {n}), ({n}, 2), (1, {n}) like the reference, "
                         f"got {A.shape}, {B.shape}, {c.shape}")
    Aa0, _, _ = augment(A0, B0, c0, shaping, np.block)
    t = balance_scaling(Aa0)
    ts = ca.DM(t) if parameter is None else parameter("h2_balancing", t)
    Aa, Ba, Ca = augment(A, B, c, shaping, _mx_block)
    At = ca.mtimes([ca.diag(1.0 / ts), Aa, ca.diag(ts)]) / OMEGA0
    Bt = ca.mtimes(ca.diag(1.0 / ts), Ba) / math.sqrt(OMEGA0)
    Ct = ca.mtimes(ca.DM(Ca), ca.diag(ts))
    Pt = lyapunov_solution(At.T, ca.mtimes(Bt, Bt.T))  # Ã P̃ + P̃ Ãᵀ + B̃ B̃ᵀ = 0
    rows = [Ct] + [ca.mtimes(ca.horzcat(r, ca.DM.zeros(1, Aa0.shape[0] - n)), ca.diag(ts)) for r in also]
    return ca.vertcat(*[ca.sqrt(ca.mtimes([r, Pt, r.T])) for r in rows])


def stationary_wk_rms(A, B=None, c=None, d=None, *, shaping: ShapingFilter, output: str = "body_acceleration") -> float:
    """Stationary Wk-weighted RMS acceleration [m/s²] of a stable linear loop (NumPy).

    The augmented covariance equation of the module docstring, solved by balanced
    Bartels–Stewart (:func:`sim.covariance.solve_lyapunov`).

    Parameters
    ----------
    A : numpy.ndarray, shape (n, n), or LinearModel
        Closed-loop state matrix [1/s]; or a linearisation whose inputs include ``y`` and
        ``y_dot`` (other inputs, e.g. the reference ``r``, are held at zero) and whose outputs
        include ``output`` (then B, c, d are taken from it and must not be given).
    B : array_like, shape (n, 2)
        Input matrix of u = [y, ẏ].
    c : array_like, shape (1, n) or (n,)
        Acceleration output row.
    d : array_like, shape (1, 2), optional
        Feedthrough of the acceleration from u; must be zero (default zero).
    shaping : ShapingFilter
        Runway model.
    output : str
        Output of a LinearModel to weight. Default ``"body_acceleration"``.

    Returns
    -------
    float
        σ_w [m/s²].

    Raises
    ------
    UnstableError
        A has an eigenvalue with Re ≥ 0 beyond the structural zero modes that carry no variance
        (:func:`sim.active.structure.marginal_basis`; the message gives the expected and the found value).
    InputError
        Malformed matrices, a non-zero feedthrough, or a LinearModel without the inputs/output.

    Examples
    --------
    >>> A = np.array([[0.0, 1.0], [-1e3, -10.0]]); B = np.array([[0.0, 0.0], [1e3, 10.0]])
    >>> round(stationary_wk_rms(A, B, A[1], shaping=ShapingFilter(30.0, "C")), 3)  # m/s²
    11.296
    """
    if not isinstance(shaping, ShapingFilter):
        raise InputError(f"shaping must be a sim.covariance.ShapingFilter, got {type(shaping).__name__}")
    if isinstance(A, LinearModel):
        if B is not None or c is not None or d is not None:
            raise InputError("stationary_wk_rms: with a LinearModel, B, c and d come from it; do not pass them")
        A, B, c, d = _linear_model_loop(A, output)
    A, B, c = _check_loop(A, B, c, d, what="stationary_wk_rms", require_stable=False)
    # zero modes the runway does not excite or the acceleration does not see (a PID's unused integral at
    # Ki = 0, the invariant of an integrated rate signal) carry no variance: the loop without them
    A, B, c = reduce(marginal_basis([A], B, c), A, B, c)
    _check_loop(A, B, c, d, what="stationary_wk_rms")
    Aa, Ba, Ca = augment(A, B, c, shaping, np.block)
    P = solve_lyapunov(Aa, Ba @ Ba.T)
    return math.sqrt(max(float((Ca @ P @ Ca.T)[0, 0]), 0.0))


def wk_rms_by_frequency(A, B, c, *, shaping: ShapingFilter) -> float:
    """The same σ_w [m/s²] as :func:`stationary_wk_rms`, by the frequency-domain integral.

    ``σ_w² = ∫ |Wk(jω) c (jωI − A)⁻¹ (B₁ + jω B₂)|² G(f) df`` over the shaping filter's PSD
    (the method of :func:`sim.covariance.filter_transfer_function_rms`, on the loop followed by
    the Wk filter: Simpson's rule in log f, :data:`POINTS_PER_DECADE`, :data:`DECADES_BEYOND`
    decades beyond the shaping filter's corners and the fastest pole).
    It needs A only at ω > 0, so it also holds for a loop whose modes at s = 0 are neither
    excited nor seen by the runway (the zero-gain loop, whose jack and PID integral are pure
    integrators: the passive reference of a tuning), where the Lyapunov equation is singular.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, 2)
    c : array_like, shape (1, n)
    shaping : ShapingFilter

    Returns
    -------
    float
        σ_w [m/s²].
    """
    A, B, c = _check_loop(A, B, c, None, what="wk_rms_by_frequency", require_stable=False)
    Aw, Bw, Cw, _ = wk_state_space()
    n, q = A.shape[0], Aw.shape[0]
    Al = np.block([[A, np.zeros((n, q))], [Bw @ c, Aw]])
    Bl = np.vstack([B, np.zeros((q, 2))])
    Cl = np.hstack([np.zeros((1, n)), Cw])
    lam = np.abs(np.linalg.eigvals(Al))
    f_lo = shaping.omega_c / (2 * math.pi) * 10.0 ** -DECADES_BEYOND
    f_hi = max(shaping.omega_h or shaping.omega_c, lam.max()) / (2 * math.pi) * 10.0 ** DECADES_BEYOND
    f, w = log_simpson(f_lo, f_hi, POINTS_PER_DECADE)
    H = frequency_response(Al, Bl, Cl, np.zeros((1, 2)), 2 * math.pi * f)[:, 0]
    return math.sqrt(float(w @ (np.abs(H) ** 2 * shaping.psd(f))))


def _linear_model_loop(lin: LinearModel, output: str):
    missing = [s for s in ("y", "y_dot") if s not in lin.input_names]
    if missing or output not in lin.output_names:
        raise InputError(f"LinearModel {lin.name!r} needs inputs y, y_dot and output {output!r}; has inputs "
                         f"{', '.join(lin.input_names)} and outputs {', '.join(lin.output_names)}")
    cols = [lin.input_names.index("y"), lin.input_names.index("y_dot")]
    row = lin.output_names.index(output)
    return lin.A, lin.B[:, cols], lin.C[row:row + 1], lin.D[row:row + 1, cols]


def _pid_loop_model(model, what: str):
    """``model`` (a Model, never a name) checked to be a quarter gear with a PID block and a ground input y, ẏ."""
    m = model_argument(model, what)
    if m.kind != "quarter" or "pid" not in m.traits or not {"y", "y_dot"} <= set(m.input_names):
        raise InputError(f"{what} needs a quarter gear with a PID controller and ground inputs y, y_dot; model "
                         f"{m.alias!r} (kind {m.kind!r}) is not one")
    return m


def closed_loop_matrices(model, base, gains, output: str = "body_acceleration"):
    """(A, B, c, d) of a quarter PID loop linearised at rest, as CasADi expressions of the gains.

    Parameters
    ----------
    model : Model
        A quarter gear with a PID block (e.g. ``Model("active")``).
    base : ParameterGroup
        The model's parameters except the gains (feedback weights set, as in
        :func:`sim.active.optimise.optimise_pid`).
    gains : casadi.MX or array_like, shape (3,)
        (Kp, Ki, Kd) in the model's units.
    output : str
        The acceleration output. Default ``"body_acceleration"``.

    Returns
    -------
    A : shape (n, n) [1/s]
    B : shape (n, 2), columns y, y_dot
    c : shape (1, n)
    d : shape (1, 2)
        MX when ``gains`` is MX, else DM.

    Raises
    ------
    InputError
        Not a quarter PID Model, or an unknown output.
    """
    m = _pid_loop_model(model, "closed_loop_matrices")
    prm = m.params(base)
    if output not in m.output_names:
        raise InputError(f"unknown output {output!r} of model {m.alias!r}; outputs: {', '.join(m.output_names)}")
    names = m.parameter_names
    p0 = m.parameter_vector(prm)
    g = gains if isinstance(gains, (ca.MX, ca.SX)) else ca.DM(np.asarray(gains, dtype=float).ravel())
    if g.numel() != len(GAINS):
        raise InputError(f"gains must have {len(GAINS)} entries {GAINS}, got {g.numel()}")
    p = ca.vertcat(*[g[GAINS.index(nm)] if nm in GAINS else float(p0[i]) for i, nm in enumerate(names)])
    x0, u0 = np.zeros(len(m.state_names)), np.zeros(len(m.input_names))
    A, Bu = m.jacobians(x0, u0, p)
    C, D = m.output_jacobians(x0, u0, p)
    cols = [m.input_names.index("y"), m.input_names.index("y_dot")]
    k = m.output_names.index(output)
    return A, ca.horzcat(*[Bu[:, j] for j in cols]), C[k, :], ca.horzcat(*[D[k, j] for j in cols])


def wk_rms_function(model, base, speed: float, roughness="C", *, reference=None,
                    output: str = "body_acceleration") -> ca.Function:
    """CasADi Function gains (Kp, Ki, Kd) → stationary Wk-weighted RMS acceleration [m/s²].

    Parameters
    ----------
    model : Model
        A quarter gear with a PID block.
    base : ParameterGroup
        Parameters except the gains (the feedback weights already selected).
    speed : float
        Ground speed V [m/s].
    roughness : str or float
        ISO 8608 class or Gd(n0) [m³]. Default ``"C"``.
    reference : array_like, shape (3,), optional
        Gains fixing the balancing (must give a stable loop, so Ki > 0); default the gains of
        ``base``.  Typically the optimiser's start.
    output : str
        Acceleration output. Default ``"body_acceleration"``.

    Returns
    -------
    casadi.Function
        ``h2_wk_rms(gains[3]) -> rms``; differentiable (``ca.jacobian`` / ``Function.jacobian``).

    Raises
    ------
    UnstableError
        The reference gains give an unstable loop.
    InputError
        Not a quarter PID model, or the output has a feedthrough from [y, ẏ].

    Examples
    --------
    >>> from sim.core.model import Model
    >>> from sim.core.traits import feedback_weights
    >>> m = Model("active"); base = m.params().replace(**feedback_weights("body_displacement"))
    >>> f = wk_rms_function(m, base, 55.0, "C", reference=[0.011, 0.013, 0.0])
    >>> round(float(f([0.011, 0.013, 0.0])), 3)  # m/s²
    0.779
    """
    m = _pid_loop_model(model, "wk_rms_function")
    prm = m.params(base)
    ref = np.array([getattr(prm, k) for k in GAINS]) if reference is None else np.asarray(reference, float).ravel()
    A0, B0, c0, d0 = (np.array(M) for M in closed_loop_matrices(m, prm, ref, output))
    g = ca.MX.sym("gains", len(GAINS))
    A, B, c, _ = closed_loop_matrices(m, prm, g, output)
    rms = wk_rms_expression(A, B, c, ShapingFilter(speed, roughness), (A0, B0, c0, d0))
    return ca.Function("h2_wk_rms", [g], [rms], ["gains"], ["rms"])
