"""Stationary figures of a linear loop on a random runway: Wk-weighted RMS acceleration and output RMS.

The loop ``x' = A x + B [y, ẏ]``, outputs ``C x + D [y, ẏ]`` (row 0 the body acceleration, the
others e.g. the spool and the command), is driven by the runway shaping filter
(:class:`~sim.covariance.ShapingFilter`: unit white noise w → η, [y, ẏ] = Cu η + Du w) and its
acceleration feeds the ISO 2631-1 Wk filter (:func:`~sim.core.comfort.wk_state_space`, states ξ):
with X = [x, η, ξ] the stationary covariance solves (A_a, G_a the augmented matrices)
``A_a P + P A_aᵀ + G_a G_aᵀ = 0`` (:func:`sim.covariance.solve_lyapunov`), the system of
:mod:`sim.active.h2`, here with any number of output rows.

Zero modes that carry no variance
---------------------------------
A PID loop linearised at rest can have eigenvalues exactly 0 that the runway neither excites nor
the outputs see; the Lyapunov equation is then singular although every output has a stationary
RMS.  Two structures, removed before the solve (:func:`sim.active.structure.marginal_basis`, by
orthonormal bases from SVDs):

* unobservable: a right null vector v of [A; C] (A v = 0, C v = 0), e.g. the integral state xi
  of a PID with Ki = 0 (its column of A is zero and no output reads it).  With Q an orthonormal
  basis of v⊥, x = Q z + v c and z' = Qᵀ A Q z + Qᵀ B u, outputs C Q z: c drops out;
* an invariant: a left null vector w of [A, B] (wᵀ A = 0, wᵀ B = 0), e.g. xi + z1 when the PID
  integrates the body velocity (xi' = −z1'), or d + (Kq/Aj) τv xv for the zero-gain jack.  wᵀx
  is constant, zero in the stationary state, so x = Q z with Q a basis of w⊥ and the same reduced
  matrices.

A singular value counts as zero below :data:`sim.active.structure.NULL_TOLERANCE` × the largest
(the structures above give 10⁻¹⁷–10⁻¹⁹; the smallest genuine one of the servo gear's loops is
~10⁻⁵).  The reduction repeats until neither remains; any remaining eigenvalue with Re ≥ 0 is
refused (:class:`~sim.errors.UnstableError`).
"""

from __future__ import annotations

import numpy as np

from ...core.model import Model, check_kind
from ...covariance import ShapingFilter, solve_lyapunov
from ...errors import InputError, UnstableError
from ..h2 import augment
from ..structure import marginal_basis, reduce
from ..ziegler_nichols import model_argument

#: runway inputs of the linearised gear (elevation [m], its rate [m/s]) and the acceleration the Wk filter weights
GROUND, ACCELERATION = ("y", "y_dot"), "body_acceleration"
#: outputs :func:`loop_figures_stationary` reads: the acceleration, the spool [m], the PID's raw command [m]
LOOP_OUTPUTS = (ACCELERATION, "spool", "control_raw")


def reduce_zero_modes(A, B, C):
    """Remove the unexcited or unseen zero modes of ``x' = A x + B u, y = C x`` (module docstring).

    Parameters
    ----------
    A : numpy.ndarray, shape (n, n)
    B : numpy.ndarray, shape (n, m)
    C : numpy.ndarray, shape (p, n)

    Returns
    -------
    tuple of numpy.ndarray
        ``(Ar, Br, Cr)`` of shapes (r, r), (r, m), (p, r), r ≤ n, with the same transfer from u to y
        and the same stationary output covariance.
    """
    return reduce(marginal_basis([A], B, C), A, B, C)


def stationary_figures(A, B, C, D=None, *, shaping: ShapingFilter):
    """Stationary Wk RMS of output 0 and RMS of every output of a stable loop on a random runway.

    Parameters
    ----------
    A : array_like, shape (n, n)
        Closed-loop state matrix [1/s].
    B : array_like, shape (n, 2)
        Input matrix of [y, ẏ] (runway elevation [m], its rate [m/s]).
    C : array_like, shape (p, n)
        Output rows; row 0 the body acceleration [m/s² per state unit] (the one Wk weights).
    D : array_like, shape (p, 2), optional
        Feedthrough from [y, ẏ] (default zero); row 0 must be zero, the others must not pass the
        runway filter's white noise (D Du = 0).
    shaping : ShapingFilter
        Runway model.

    Returns
    -------
    wk_rms : float
        Wk-weighted RMS of output 0 [m/s²].
    rms : numpy.ndarray, shape (p,)
        RMS of each output [its unit] (row 0: the unweighted acceleration).

    Raises
    ------
    InputError
        Malformed or non-finite matrices, a feedthrough of the acceleration or of white noise.
    UnstableError
        An eigenvalue with Re ≥ 0 remains after :func:`reduce_zero_modes`.
    """
    if not isinstance(shaping, ShapingFilter):
        raise InputError(f"shaping must be a sim.covariance.ShapingFilter, got {type(shaping).__name__}")
    try:
        A, B, C = (np.atleast_2d(np.asarray(M, dtype=float)) for M in (A, B, C))
        D = np.zeros((C.shape[0], 2)) if D is None else np.atleast_2d(np.asarray(D, dtype=float))
    except (TypeError, ValueError) as exc:
        raise InputError(f"stationary_figures: loop matrices must be real numeric arrays: {exc}") from None
    n, p = A.shape[0], C.shape[0]
    for name, M, shape in (("A", A, (n, n)), ("B", B, (n, 2)), ("C", C, (p, n)), ("D", D, (p, 2))):
        if M.shape != shape or not np.all(np.isfinite(M)):
            raise InputError(f"stationary_figures: {name} must be finite with shape {shape} (inputs [y, y_dot]), "
                             f"got shape {M.shape}")
    _, _, Cu, Du = shaping.state_space()
    if np.any(D[0] != 0.0) or np.any(D @ Du != 0.0):
        raise InputError("stationary_figures: the acceleration (row 0) must have no feedthrough from [y, y_dot] and "
                         f"no output one from the runway's white noise; got D = {D.tolist()}")
    Ar, Br, Cr = reduce_zero_modes(A, B, C)
    lam = np.linalg.eigvals(Ar)
    if lam.size and not lam.real.max() < 0.0:
        raise UnstableError(f"stationary_figures: a stationary RMS needs every eigenvalue with Re < 0 1/s (after "
                            f"removing the unexcited and unseen zero modes), found {lam[np.argmax(lam.real)]:.6g} 1/s")
    Aa, Ga, Cwa = augment(Ar, Br, Cr[:1], shaping)                # [loop; runway filter; Wk], h2's system
    P = solve_lyapunov(Aa, Ga @ Ga.T)
    pad = np.zeros((p, Aa.shape[0] - Ar.shape[0] - Cu.shape[1]))
    rows = np.vstack([np.hstack([Cr, D @ Cu, pad]), Cwa])
    var = np.einsum("ij,jk,ik->i", rows, P, rows)
    rms = np.sqrt(np.maximum(var, 0.0))
    return float(rms[-1]), rms[:-1]


def servo_model(m: Model) -> Model:
    """``m`` itself, refused unless a quarter gear with a servo jack and a PID block.

    Parameters
    ----------
    m : Model

    Returns
    -------
    Model

    Raises
    ------
    InputError
        Another kind of model (the message lists the bundled ones that would do).
    """
    return check_kind(m, lambda kind, traits: kind == "quarter" and {"pid", "servo"} <= set(traits),
                      "a quarter gear with a servo-hydraulic jack and a PID block (the bound's actuator)")


def loop_figures_stationary(model, params=None, roughness="C", speed: float = 55.0):
    """Stationary (Wk RMS, σ(xv), σ(u)) of the servo gear's own loop (PID, static gains) on a random runway.

    The model with ``params`` (its PID gains, selection weights ``w_*`` and static gains ``Ks_*``),
    linearised at rest (inputs y, ẏ; the reference r held at 0), by
    :func:`sim.active.bound.stationary.stationary_figures`: zero modes that carry no variance are removed
    first (the integral xi of a PID with Ki = 0; the invariant xi + z1 of an integrated body
    velocity; the held jack of the zero-gain gear), any other eigenvalue with Re ≥ 0 is refused.
    The figures to hold against :meth:`sim.active.bound.H2Bound.at` at ``rms_spool``.

    Parameters
    ----------
    model : Model
        A quarter gear with a servo jack and a PID block (e.g. ``Model("active")``; a name is
        refused: the entry points resolve it once).
    params : ParameterGroup or dict, optional
        The model's parameters, or overrides of its defaults [SI] (default: the defaults, zero gains).
    roughness : str or float
        ISO 8608 class or Gd(n0) [m³]. Default ``"C"``.
    speed : float
        Ground speed [m/s]. Default 55.

    Returns
    -------
    wk_rms : float
        Wk-weighted RMS body acceleration [m/s²].
    rms_spool : float
        σ(xv), the spool's RMS [m].
    rms_command : float
        σ(u), the RMS of the PID's raw command ``control_raw`` [m] (linear: the saturation ignored).

    Raises
    ------
    UnstableError
        The loop is unstable (also at construction, unless ``require_stable`` = 0).
    InputError
        Not such a model (or a name), a bad roughness or speed, or an output with a runway feedthrough.

    Examples
    --------
    >>> from sim.core.model import Model
    >>> from sim.core.traits import feedback_weights
    >>> p = {**feedback_weights("body_displacement"), "Kp": 0.011, "Ki": 0.013}
    >>> wk, s_xv, s_u = loop_figures_stationary(Model("active"), p)           # doctest: +SKIP
    """
    m = servo_model(model_argument(model, "loop_figures_stationary"))
    shaping = ShapingFilter(speed, roughness)
    prm = m.params(**params) if isinstance(params, dict) else m.params(params)
    lin = m.linearise(prm, outputs=LOOP_OUTPUTS)
    cols = [lin.input_names.index(s) for s in GROUND]
    wk, rms = stationary_figures(lin.A, lin.B[:, cols], lin.C, lin.D[:, cols], shaping=shaping)
    return wk, float(rms[1]), float(rms[2])
