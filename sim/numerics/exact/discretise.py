"""Exact discretisation of the linear models: x_{k+1} = Φ x_k + Σ_i G_i u(t_k + i·dt/s).

For a model whose dynamics are exactly linear (``model.linear``: ẋ = A x + B u, outputs
y = C x + D u) the state at the next output point is an exact linear function of the state and of
the input between the points.  The input is represented between *sub-grid* points
t_k + i·h, h = dt/s (``input_substeps`` s, default 1: the output grid itself):

* every runway input pair (y, ẏ) of a tyre by the **piecewise-cubic Hermite** interpolant of the
  elevation y through its values and rates at the sub-grid points, the rate input ẏ being that
  cubic's exact derivative.  A runway that is C¹ (the 1-cosine bump: a cubic Hermite error of
  h⁴ y''''/384 ≈ 5 × 10⁻¹³ m at 1 ms) is then reproduced to round-off, wherever its breakpoints fall on the
  sub-grid.  A random runway is a cubic B-spline in distance, exactly cubic between its knots
  (every ``dx / V`` in time: 0.23 ms at 55 m/s), which do not fall on the grid; the Hermite
  interpolant is exact between knots and misses only the jump of y''' at each, so the error falls
  as h⁴ and :func:`input_substeps_for` chooses h ≤ (knot spacing)/4;
* every other input (an actuator command) by a zero-order hold of its value at the sub-interval
  start, exact for the constant inputs :func:`sim.simulate` takes.

The matrices come from one matrix exponential per parameter sample, batched over samples
(:func:`sim.numerics.exact.expm.expm_stack`, batched scaling and squaring): Van Loan's augmented matrix [[A h, B E h], [0, J h]]
in which the input is the output E η of a nilpotent chain η' = J η generating the cubic
(η = (y, h y', h² y''/2, h³ y'''/6) per tyre, scaled so the chain entries are O(1)), so that
expm gives Φ_h = e^{Ah} and the chain's input response Γ_η together; the Hermite data
(y_i, ẏ_i, y_{i+1}, ẏ_{i+1}) → η is a fixed 4 × 4 map.  The s sub-steps fold into one output
step: Φ = Φ_h^s, G_i = Φ_h^{s−1−i} G_a + Φ_h^{s−i} G_b.

The recursion over a run is evaluated by :mod:`sim.numerics.exact.response` (blocks of steps as BLAS
matrix products) for one run (:func:`sim.simulate` with ``method="exact"``); for many parameter
samples at once :class:`sim.montecarlo.engines.exact.DiscreteBatch` runs it in a compiled loop
(:mod:`sim.numerics.exact.kernel`), on random runways without a sub-grid (:mod:`sim.numerics.exact.spline`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from .expm import expm_stack

from ...errors import InputError, ParameterError
from ...core.model import as_model, registry
from ...core.params import ParameterGroup
from .inputs import MAX_INPUT_SUBSTEPS, input_substeps_for, subgrid_inputs

__all__ = ["DiscreteModel", "discretise", "input_substeps_for", "parameter_matrix", "respond", "run", "simulate_grid",
           "subgrid_inputs"]

#: description of the input representation, recorded in :attr:`DiscreteModel.hold`
HOLD = ("piecewise-cubic Hermite of each runway elevation through (y, y_dot) at the sub-grid points, "
        "y_dot its exact derivative; zero-order hold of other inputs")


@dataclass(frozen=True)
class DiscreteModel:
    """The exact discretisation of a linear model on a grid of step ``dt``.

    ``x_{k+1} = Φ x_k + Σ_{i=0}^{s} G[i] u(t_k + i dt/s)`` and ``y_k = C x_k + D u(t_k)``, exact for
    the input representation :attr:`hold` (module docstring).  Every array has a leading sample
    axis of length ``n_samples`` (one per parameter vector).

    Attributes
    ----------
    Phi : numpy.ndarray, shape (k, nx, nx)
        State transition over one output interval, e^{A dt} [-].
    G : numpy.ndarray, shape (k, s+1, nx, nu)
        Input matrices of the s+1 sub-grid input values of an interval (units state/input).
    C : numpy.ndarray, shape (k, ny, nx)
    D : numpy.ndarray, shape (k, ny, nu)
        Outputs of the model (``output_names``) at the grid points.
    dt : float
        Output interval [s].
    input_substeps : int
        s: sub-grid points per output interval at which the input is given.
    state_names, input_names, output_names : tuple of str
    ground_inputs : tuple of str
        Runway elevations (``y``, ``y_<gear>``) held by the cubic Hermite; their ``_dot`` partner
        is the cubic's derivative.
    hold : str
        How the input is represented between sub-grid points.
    name : str
        Model alias.
    """

    Phi: np.ndarray
    G: np.ndarray
    C: np.ndarray
    D: np.ndarray
    dt: float
    input_substeps: int
    state_names: tuple
    input_names: tuple
    output_names: tuple
    ground_inputs: tuple
    hold: str = HOLD
    name: str = ""

    @property
    def n_samples(self) -> int:
        """Number of parameter samples k."""
        return int(self.Phi.shape[0])

    def standard_form(self):
        """The same recursion with one input vector per step (for :mod:`sim.numerics.exact.response`).

        With ξ_k = x_k − G[s] u_{ks} (sub-grid index) and w_k = (u_{ks}, …, u_{ks+s−1}):
        ξ_{k+1} = Φ ξ_k + Γ w_k, x_k = ξ_k + G[s] u_{ks}.

        Returns
        -------
        Gamma : numpy.ndarray, shape (k, nx, s·nu)
        Gs : numpy.ndarray, shape (k, nx, nu)
            G[s], the map from u_{ks} to x_k − ξ_k.
        """
        G, Phi = self.G, self.Phi
        s = self.input_substeps
        first = Phi @ G[:, s] + G[:, 0]
        Gam = np.concatenate([first[:, None], G[:, 1:s]], axis=1) if s > 1 else first[:, None]
        k, _, nx, nu = G.shape
        return np.ascontiguousarray(Gam.transpose(0, 2, 1, 3).reshape(k, nx, s * nu)), G[:, s]


def _linear_model(m):
    """``m`` (a :class:`~sim.core.model.Model`) if its dynamics are exactly linear, else an InputError."""
    if not m.linear:
        ok = [e["aliases"][0] if e.get("aliases") else n for n, e in registry().items() if e.get("linear")]
        raise InputError(f"model {m.alias!r} is not linear (its dynamics are not exactly x' = A x + B u); exact "
                         f"discretisation needs a linear model, expected one of {', '.join(ok)}; use method='rk4' or "
                         "'cvodes' for it")
    return m


def parameter_matrix(model, params=None) -> np.ndarray:
    """Parameter vectors as a (k, np) array from a parameter set, a vector or a matrix.

    Parameters
    ----------
    model : Model
    params : ParameterGroup or array_like, shape (np,) or (k, np), optional
        Default: the model's defaults.

    Returns
    -------
    numpy.ndarray, shape (k, np)

    Raises
    ------
    ParameterError
        Wrong shape or non-finite values.
    """
    names = model.parameter_names
    if params is None or isinstance(params, ParameterGroup):
        return model.parameter_vector(model.params(params))[None, :]
    P = np.asarray(params, dtype=float)
    if P.ndim == 1:
        P = P[None, :]
    if P.ndim != 2 or P.shape[1] != len(names) or P.shape[0] < 1:
        raise ParameterError(f"parameter vectors of {model.alias!r} must have shape (k, {len(names)}) (order "
                             f"{', '.join(names)}), got shape {np.shape(params)}")
    if not np.all(np.isfinite(P)):
        raise ParameterError(f"parameter vectors of {model.alias!r} must be finite, found {int((~np.isfinite(P)).sum())} "
                             "non-finite values")
    return P


def _check_dt(dt) -> float:
    if isinstance(dt, bool) or not isinstance(dt, (int, float, np.floating)) or not (0 < dt < math.inf):
        raise InputError(f"dt must be > 0 s and finite, got {dt!r}")
    return float(dt)


def _check_substeps(s) -> int:
    if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or not 1 <= s <= 10 * MAX_INPUT_SUBSTEPS:
        raise InputError(f"input_substeps must be a whole number in 1..{10 * MAX_INPUT_SUBSTEPS}, got {s!r}")
    return int(s)


def _mapped(fun, k, *args):
    """A CasADi Function of (x, u, p) evaluated on k parameter columns: list of (k, rows, cols) arrays."""
    outs = fun.map(k)(*args)
    outs = outs if isinstance(outs, (list, tuple)) else [outs]
    res = []
    for i, o in enumerate(outs):
        r, c = fun.size1_out(i), fun.size2_out(i)
        res.append(np.array(o).reshape(r, k, c).transpose(1, 0, 2))
    return res


def discretise(model, params=None, dt: float = 1e-3, *, input_substeps: int = 1) -> DiscreteModel:
    """Exact discretisation of a linear model for one or many parameter vectors.

    Parameters
    ----------
    model : str or Model
        A linear model (``model.linear``: ``"passive"``, ``"pitch"``, ``"full"``).
    params : ParameterGroup or array_like, shape (np,) or (k, np), optional
        One parameter set, or k parameter vectors in ``model.parameter_names`` order [SI]
        (default: the model's defaults).
    dt : float
        Output interval [s], > 0.
    input_substeps : int
        s >= 1: the input is given at the points t_k + i dt/s (see :func:`input_substeps_for`).

    Returns
    -------
    DiscreteModel
        Matrices with a leading sample axis of length k.

    Raises
    ------
    InputError
        A nonlinear model, dt <= 0, an invalid ``input_substeps``, or a "linear" model with a
        constant term (ẋ ≠ 0 at x = 0, u = 0).
    ParameterError
        Parameter vectors of the wrong shape or not finite.

    Examples
    --------
    >>> d = discretise("passive", dt=1e-3)
    >>> d.Phi.shape, d.G.shape
    ((1, 4, 4), (1, 2, 4, 2))
    """
    m = _linear_model(as_model(model))
    dt, s = _check_dt(dt), _check_substeps(input_substeps)
    P = parameter_matrix(m, params)
    k, nx, nu = P.shape[0], len(m.state_names), len(m.input_names)
    zx, zu = np.zeros((nx, k)), np.zeros((nu, k))
    A, B = _mapped(m.jacobians, k, zx, zu, P.T)
    C, D = _mapped(m.output_jacobians, k, zx, zu, P.T)
    f0 = m.dynamics.map(k)(0.0, zx, zu, P.T)
    offset = max(float(np.abs(np.array(v)).max(initial=0.0)) for v in f0)
    if offset > 1e-12 * max(1.0, float(np.abs(A).max()), float(np.abs(B).max())):
        raise InputError(f"model {m.alias!r} has a constant term (x' or an output is {offset:.3g} at x = 0, u = 0); "
                         "exact discretisation handles x' = A x + B u, y = C x + D u only")
    ground = tuple(n for n in m.input_names if f"{n}_dot" in m.input_names)
    rates = {f"{g}_dot" for g in ground}
    held = [i for i, n in enumerate(m.input_names) if n not in ground and n not in rates]
    h = dt / s
    # augmented matrix: states, 4 chain states per tyre, 1 per held input
    na = nx + 4 * len(ground) + len(held)
    M = np.zeros((k, na, na))
    M[:, :nx, :nx] = A * h
    c = nx
    for g in ground:
        iy, iyd = m.input_names.index(g), m.input_names.index(f"{g}_dot")
        M[:, :nx, c] = B[:, :, iy] * h          # y = η0
        M[:, :nx, c + 1] = B[:, :, iyd]         # y' = η1 / h
        for j in range(3):
            M[:, c + j, c + j + 1] = j + 1.0     # η_j' = (j + 1)/h η_{j+1}
        c += 4
    for i in held:
        M[:, :nx, c] = B[:, :, i] * h
        c += 1
    F = expm_stack(M)
    Phi_h, Geta = F[:, :nx, :nx], F[:, :nx, nx:]
    Ga, Gb = np.zeros((k, nx, nu)), np.zeros((k, nx, nu))
    # (y0, yd0, y1, yd1) -> η = (y0, h yd0, 3(y1 − y0) − 2h yd0 − h yd1, 2(y0 − y1) + h yd0 + h yd1)
    T = np.array([[1.0, 0, 0, 0], [0, h, 0, 0], [-3.0, -2 * h, 3.0, -h], [2.0, h, -2.0, h]])
    c = nx
    for g in ground:
        iy, iyd = m.input_names.index(g), m.input_names.index(f"{g}_dot")
        GT = Geta[:, :, c - nx:c - nx + 4] @ T
        Ga[:, :, iy], Ga[:, :, iyd], Gb[:, :, iy], Gb[:, :, iyd] = GT[..., 0], GT[..., 1], GT[..., 2], GT[..., 3]
        c += 4
    for i in held:
        Ga[:, :, i] = Geta[:, :, c - nx]
        c += 1
    # fold s sub-steps: G[i] = Φh^{s−1−i} Ga + Φh^{s−i} Gb
    pw = [np.broadcast_to(np.eye(nx), (k, nx, nx))]
    for _ in range(s):
        pw.append(Phi_h @ pw[-1])
    G = np.zeros((k, s + 1, nx, nu))
    for i in range(s + 1):
        if i < s:
            G[:, i] += pw[s - 1 - i] @ Ga
        if i > 0:
            G[:, i] += pw[s - i] @ Gb
    return DiscreteModel(Phi=np.ascontiguousarray(pw[s]), G=G, C=C, D=D, dt=dt, input_substeps=s,
                         state_names=m.state_names, input_names=m.input_names, output_names=m.output_names,
                         ground_inputs=ground, name=m.alias)


# ---------------------------------------------------------------------------- runs
def respond(d: DiscreteModel, x0, U, Cr, Dr0, block: int | None = None, segments: bool = False):
    """Rows r_k = C_r x_k + D_r u(t_k) at the output points of runs of the discrete model.

    Parameters
    ----------
    d : DiscreteModel
        k samples.
    x0 : array_like, shape (nx,) or (k, nx)
        Initial state(s).
    U : array_like, shape (n·s + 1, nu) or (k, n·s + 1, nu)
        Inputs at the sub-grid points (:func:`subgrid_inputs`), shared or one sequence per sample.
    Cr : numpy.ndarray, shape (k, nr, nx)
    Dr0 : numpy.ndarray, shape (k, nr, nu)
    block : int, optional
        Steps per block of :func:`sim.numerics.exact.response.segments` (default 16).
    segments : bool
        Return an iterator of the segments of :func:`sim.numerics.exact.response.segments`
        ``(b0, b1, rows)``, rows of shape (k, nr, L, b1 − b0), padding past the run set to 0
        (bounded memory), instead of one array.

    Returns
    -------
    numpy.ndarray, shape (k, n+1, nr), or iterator of (int, int, numpy.ndarray)

    Raises
    ------
    InputError
        Inputs not on a whole number of output intervals, or of the wrong width.
    """
    from .response import blocked_inputs, segments as blocks, time_major

    s, k = d.input_substeps, d.n_samples
    nx, nu = len(d.state_names), len(d.input_names)
    U = np.asarray(U, dtype=float)
    if U.ndim not in (2, 3) or U.shape[-1] != nu or (U.shape[-2] - 1) % s or U.shape[-2] < s + 1 \
            or (U.ndim == 3 and U.shape[0] != k):
        raise InputError(f"inputs must have shape (n*{s} + 1, {nu}) or ({k}, n*{s} + 1, {nu}) ({', '.join(d.input_names)} "
                         f"at every sub-grid point), got {U.shape}")
    n = (U.shape[-2] - 1) // s
    x0 = np.broadcast_to(np.asarray(x0, dtype=float), (k, nx))
    Gam, Gs = d.standard_form()
    u0 = U[..., s * np.arange(n + 1), :]                                    # u(t_k): (n+1, nu) or (k, n+1, nu)
    xi0 = x0 - np.einsum("kij,kj->ki", Gs, np.broadcast_to(U[..., 0, :], (k, nu)))
    Dr = Dr0 + Cr @ Gs                                                      # r = Cr ξ + Dr u(t_k)
    L = block or 16
    last = n + 1 - L * (-(-(n + 1) // L) - 1)                               # valid steps of the last block

    def gen():
        if s == 1:
            source = blocks(d.Phi, Gam, Cr, Dr, xi0, u0, L)
        else:  # forcing Γ w_k first (one product per sample), then a recursion with nx inputs
            pad = np.zeros(U.shape[:-2] + ((n + 1) * s, nu))
            pad[..., :n * s + 1, :] = U
            F = pad.reshape(U.shape[:-2] + (n + 1, s * nu)) @ Gam.transpose(0, 2, 1)     # (k, n+1, nx)
            eye = np.broadcast_to(np.eye(nx), (k, nx, nx))
            source = blocks(d.Phi, eye, Cr, np.zeros((k, Cr.shape[1], nx)), xi0, F, L)
            ub = blocked_inputs(u0, L)
            ub = ub.reshape(ub.shape[:-1] + (L, nu))                        # (.., nb, L, nu)
        nb = -(-(n + 1) // L)
        for b0, b1, seg in source:
            if s > 1:
                part = ub[..., b0:b1, :, :]
                seg += np.einsum("krc,bmc->krmb" if part.ndim == 3 else "krc,kbmc->krmb", Dr, part)
            if b1 == nb:
                seg[:, :, last:, -1] = 0.0                                  # padding past t_end
            yield b0, b1, seg

    if segments:
        return gen()
    return np.concatenate([time_major(r) for _, _, r in gen()], axis=1)[:, :n + 1]


def run(d: DiscreteModel, x0, U, block: int | None = None):
    """States and outputs at the output points of runs of the discrete model.

    Parameters
    ----------
    d, x0, U, block
        As for :func:`respond`.

    Returns
    -------
    X : numpy.ndarray, shape (k, n+1, nx)
    Y : numpy.ndarray, shape (k, n+1, ny)
        In ``d.state_names`` and ``d.output_names`` order.
    """
    k, nx, nu = d.n_samples, len(d.state_names), len(d.input_names)
    Cr = np.concatenate([np.broadcast_to(np.eye(nx), (k, nx, nx)), d.C], axis=1)
    Dr0 = np.concatenate([np.zeros((k, nx, nu)), d.D], axis=1)
    r = respond(d, x0, U, Cr, Dr0, block)
    return r[..., :nx], r[..., nx:]


def simulate_grid(model, p, runways: dict, constants: dict, x0, n_steps: int, dt: float, input_substeps: int | None = None):
    """One exact run on the output grid, in the layout of :func:`sim.numerics.integrate.build_simulator`'s simulators.

    Parameters
    ----------
    model : Model
        A linear model.
    p : array_like, shape (np,)
        Parameter vector.
    runways : dict
        Ground-input name → :class:`~sim.runway.RunwayInput`.
    constants : dict
        Other input name → constant value.
    x0 : array_like, shape (nx,)
    n_steps : int
    dt : float
        Output interval [s].
    input_substeps : int, optional
        Default :func:`input_substeps_for` of the runways.

    Returns
    -------
    X : numpy.ndarray, shape (nx, n_steps+1)
    Y : numpy.ndarray, shape (ny, n_steps+1)
    U : numpy.ndarray, shape (nu, n_steps+1)
    s : int
        The input sub-steps used.
    """
    ground = [n for n in model.input_names if f"{n}_dot" in model.input_names]
    bad = sorted(set(runways) - set(ground)) + sorted(set(constants) - (set(model.input_names) - set(ground)
                                                                      - {f"{g}_dot" for g in ground}))
    if bad:
        raise InputError(f"model {model.alias!r} has no runway or constant input(s) {bad}; inputs: {model.input_names}")
    s = input_substeps_for(list(runways.values()), dt, n_steps * dt) if input_substeps is None else input_substeps
    d = discretise(model, np.asarray(p, dtype=float), dt, input_substeps=s)
    U = subgrid_inputs(model, runways, constants, n_steps, dt, s)
    X, Y = run(d, x0, U, block=32)
    return X[0].T.copy(), Y[0].T.copy(), U[::s].T.copy(), s
