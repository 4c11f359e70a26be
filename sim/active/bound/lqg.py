"""Linear-quadratic design on the servo jack's augmented system: the plant, LQR, Kalman filter, covariances.

The building blocks of :func:`sim.active.bound.h2_bound` (cost E[aw² + q_d d² + λ xv² + ρ_u u²]);
every function takes the checked :class:`ServoSystem`, never a model name.  The gear's own
PID / static-gain loops are evaluated by :func:`loop_figures_stationary` (of
:mod:`sim.active.bound.stationary`, re-exported here).

The system
----------
The plant is the active quarter gear without its PID: states x = (z1, z2, z1', z2', xv, d),
``x' = A0 x + Bu [y, ẏ] + b u`` with u the spool command [m] (the PID's command with every gain
and selection weight 0 except Kp = 1, so that u = r).  It is driven by the runway shaping filter
(:class:`~sim.covariance.ShapingFilter`, unit white noise w → η, [y, ẏ] = Cu η + Du w) and its body
acceleration ``a = c x`` feeds the ISO 2631-1 Wk filter (:func:`~sim.core.comfort.wk_state_space`,
states ξ).  With X = [x, η, ξ]::

    X' = A X + b u + G w,   A = [[A0, Bu Cu, 0], [0, Af, 0], [Bw c, 0, Aw]],   G = [Bu Du; Bf; 0],
    aw = Cw ξ = c_wk X,     measured signals  y_m = Cs X + Ds u + v,

v the sensors' white noises of intensity ``V = diag(sn² / 2)`` (sn the one-sided amplitude
spectral density [unit/√Hz]: the two-sided PSD sn²/2 per Hz is the intensity of continuous white
noise, E[v(t) v(s)ᵀ] = V δ(t − s)).

The spool and the jack extension (xv, d) are driven by the command alone (their rows of A are
zero outside their own columns, their rows of G are zero: checked): the controller knows them
exactly, their estimation error is identically zero, and the Kalman filter is the one of the
other states S (plant body/wheel, runway filter, Wk filter).  Solving the filter's Riccati
equation on S only avoids the jack's integrator d' = (Kq/Aj) xv, a mode on the imaginary axis that
no noise excites, for which the full equation has no stabilising solution.

Numerics: both Riccati equations are solved by ``scipy.linalg.solve_continuous_are`` after a
diagonal balancing of A (:func:`~sim.covariance.balance_scaling`, exact powers of 2) with the
command weight ρ_u and the sensor noise normalised to identity (without the normalisation SciPy's
QZ reordering fails for sensor noise 10⁻³ × the defaults); covariances by
:func:`sim.covariance.solve_lyapunov` (balanced Bartels–Stewart).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_continuous_are

from ...core.comfort import wk_state_space
from ...core.model import Model
from ...covariance import ShapingFilter, balance_scaling, solve_lyapunov
from ...errors import InputError
from .stationary import ACCELERATION, GROUND
from .stationary import loop_figures_stationary as loop_figures_stationary  # re-exported: the gear's own loops

#: states of the PID block (not plant states): integral and filtered error
PID_STATES = ("xi", "ef")
#: the servo jack's spool position [m] (the budgeted signal) and jack extension [m] (the integrator)
SPOOL, JACK = "xv", "d"
#: the PID reference input (the command, at Kp = 1); the runway inputs GROUND and the ACCELERATION the Wk
#: filter weights are :mod:`sim.active.bound.stationary`'s
COMMAND = "r"
#: controller parameters set to 0 for the plant's linearisation (those the model has): PID gains,
#: static gains on the sensors, selection weights (``w_v`` is the valve's area gradient, not a weight)
CONTROLLER_PARAMETERS = ("Kp", "Ki", "Kd", "Ks_ba", "Ks_bv", "Ks_bd", "Ks_st", "Ks_sv", "Ks_jd",
                         "w_ba", "w_bd", "w_bv", "w_st", "w_sv", "w_jd")


@dataclass(frozen=True)
class Sensor:
    """One measured signal of the LQG: model output, unit and noise density.

    Attributes
    ----------
    name : str
        Signal name (``"body_acceleration"`` ...).
    output : str
        The model output it reads.
    unit : str
        Unit of the signal.
    noise : float
        One-sided amplitude spectral density of its noise [unit/√Hz], > 0.
    """

    name: str
    output: str
    unit: str
    noise: float

    @property
    def intensity(self) -> float:
        """White-noise intensity V = sn² / 2 [unit²·s]."""
        return self.noise ** 2 / 2.0


@dataclass(frozen=True)
class ServoSystem:
    """The augmented system X = [x, η, ξ] of the module docstring, checked.

    Attributes
    ----------
    A : numpy.ndarray, shape (N, N)
        State matrix [1/s].
    b : numpy.ndarray, shape (N, 1)
        Command column [per m of spool command].
    G : numpy.ndarray, shape (N, 1)
        Disturbance column (unit white noise w).
    c_wk : numpy.ndarray, shape (1, N)
        Wk-weighted body acceleration row [m/s² per state unit].
    Cs : numpy.ndarray, shape (ns, N)
        Sensor rows; ``Ds`` (ns, 1) their command feedthrough.
    Ds : numpy.ndarray, shape (ns, 1)
    state_names : tuple of str
        Plant states, then ``eta_y``, ``eta_y_dot``, then ``wk_1`` … ``wk_8``.
    sensors : tuple of Sensor
    passive : tuple
        ``(A0, Bu, c)`` of the plant alone (shapes (6, 6), (6, 2), (1, 6)): the zero-gain gear.
    """

    A: np.ndarray
    b: np.ndarray
    G: np.ndarray
    c_wk: np.ndarray
    Cs: np.ndarray
    Ds: np.ndarray
    state_names: tuple
    sensors: tuple
    passive: tuple

    @property
    def spool(self) -> int:
        """Index of xv in X."""
        return self.state_names.index(SPOOL)

    @property
    def jack(self) -> int:
        """Index of d in X."""
        return self.state_names.index(JACK)

    @property
    def estimated(self) -> list:
        """Indices S of the states the Kalman filter estimates (all but the spool and the jack)."""
        return [i for i in range(len(self.state_names)) if i not in (self.spool, self.jack)]

    @property
    def V(self) -> np.ndarray:
        """Sensor noise intensities diag(sn² / 2), shape (ns, ns)."""
        return np.diag([s.intensity for s in self.sensors])


def plant_parameters(m: Model, prm, kp: float):
    """``prm`` with every controller parameter 0 but Kp = ``kp`` (unstable loops allowed).

    Parameters
    ----------
    m : Model
    prm : ParameterGroup
    kp : float
        Proportional gain [m of command per unit of the measured signal].

    Returns
    -------
    ParameterGroup
    """
    zero = {k: 0.0 for k in CONTROLLER_PARAMETERS if k in m.parameter_names}
    return m.params(prm, **{**zero, "Kp": kp, "require_stable": 0.0})


def servo_system(m: Model, prm, shaping: ShapingFilter, sensors=()) -> ServoSystem:
    """Linearise the gear at rest and build the checked augmented system.

    Parameters
    ----------
    m : Model
        A quarter gear with a servo jack and a PID block (checked by the caller).
    prm : ParameterGroup
        Its parameters (the controller's are overridden here).
    shaping : ShapingFilter
        Runway model.
    sensors : sequence of Sensor
        The measured signals (may be empty: LQR only).

    Returns
    -------
    ServoSystem

    Raises
    ------
    InputError
        The command does not enter the spool row alone; the body acceleration has a feedthrough
        from the runway or the command; the plant depends on the PID states at zero gains; the
        spool and jack are driven by anything but the command; a sensor has a white-noise feedthrough.
    """
    outputs = tuple(dict.fromkeys((ACCELERATION, *(s.output for s in sensors))))
    l0 = m.linearise(plant_parameters(m, prm, 0.0), outputs=outputs)
    l1 = m.linearise(plant_parameters(m, prm, 1.0), outputs=outputs)
    names = l0.state_names
    missing = [s for s in (*PID_STATES, SPOOL, JACK) if s not in names]
    if missing or COMMAND not in l0.input_names or not set(GROUND) <= set(l0.input_names):
        raise InputError(f"model {m.alias!r}: the bound needs states {SPOOL}, {JACK} and the PID's {PID_STATES}, "
                         f"inputs {GROUND} and {COMMAND!r}; found states {names} and inputs {l0.input_names}")
    pl = [i for i, s in enumerate(names) if s not in PID_STATES]
    pid = [names.index(s) for s in PID_STATES]
    ug = [l0.input_names.index(s) for s in GROUND]
    ur = l0.input_names.index(COMMAND)
    if np.any(l0.A[np.ix_(pl, pid)] != 0.0) or np.any(l0.C[:, pid] != 0.0):
        raise InputError(f"model {m.alias!r}: at zero gains the plant must not depend on the PID states {PID_STATES}")
    A0, Bu = l0.A[np.ix_(pl, pl)], l0.B[np.ix_(pl, ug)]
    b = l1.B[pl, ur:ur + 1]
    plant = tuple(names[i] for i in pl)
    ixv = plant.index(SPOOL)
    others = [i for i in range(len(pl)) if i != ixv]
    if b[ixv, 0] == 0.0 or np.any(b[others] != 0.0):
        raise InputError(f"model {m.alias!r}: the spool command must enter the {SPOOL} row alone; found the command "
                         f"column {dict(zip(plant, b.ravel().tolist()))}")
    k = outputs.index(ACCELERATION)
    if np.any(l0.D[k, ug] != 0.0) or l1.D[k, ur] != 0.0:
        raise InputError(f"model {m.alias!r}: the {ACCELERATION} must have no feedthrough from the runway "
                         f"{GROUND} or the command; found D = {l0.D[k, ug].tolist()}, {l1.D[k, ur]!r}")
    c = l0.C[k:k + 1, pl]
    Af, Bf, Cu, Du = shaping.state_space()
    Aw, Bw, Cw, _ = wk_state_space()
    n, nf, q = len(pl), Af.shape[0], Aw.shape[0]
    z = np.zeros
    A = np.block([[A0, Bu @ Cu, z((n, q))], [z((nf, n)), Af, z((nf, q))], [Bw @ c, z((q, nf)), Aw]])
    G = np.vstack([Bu @ Du, Bf, z((q, 1))])
    state_names = (*plant, *(f"eta_{s}" for s in GROUND), *(f"wk_{i + 1}" for i in range(q)))
    act = [state_names.index(s) for s in (SPOOL, JACK)]
    rest = [i for i in range(len(state_names)) if i not in act]
    if np.any(A[np.ix_(act, rest)] != 0.0) or np.any(G[act] != 0.0):
        raise InputError(f"model {m.alias!r}: the spool and the jack ({SPOOL}, {JACK}) must be driven by the command "
                         "alone (the bound's Kalman filter knows them exactly)")
    rows = [outputs.index(s.output) for s in sensors]
    Cs = np.hstack([l0.C[np.ix_(rows, pl)], l0.D[np.ix_(rows, ug)] @ Cu, z((len(rows), q))])
    if np.any(l0.D[np.ix_(rows, ug)] @ Du != 0.0):
        raise InputError(f"model {m.alias!r}: a sensor output has a white-noise feedthrough from the runway filter")
    return ServoSystem(A=A, b=np.vstack([b, z((nf + q, 1))]), G=G, c_wk=np.hstack([z((1, n + nf)), Cw]), Cs=Cs,
                       Ds=l1.D[rows, ur:ur + 1], state_names=state_names, sensors=tuple(sensors),
                       passive=(A0, Bu, c))


def lqr(sys: ServoSystem, spool_weight: float, command_weight: float, jack_weight: float):
    """LQR gain of E[aw² + q_d d² + λ xv² + ρ_u u²] (u = −K X) by ``scipy.linalg.solve_continuous_are``.

    Parameters
    ----------
    sys : ServoSystem
    spool_weight : float
        λ [(m/s²)² per m² of spool = 1/s⁴], ≥ 0: the multiplier of the spool budget.
    command_weight : float
        ρ_u [1/s⁴], > 0: the command's regularisation.
    jack_weight : float
        q_d [1/s⁴], > 0.

    Returns
    -------
    K : numpy.ndarray, shape (1, N)
        Gain [m of command per state unit].
    X : numpy.ndarray, shape (N, N)
        Stabilising solution of AᵀX + XA − X b ρ_u⁻¹ bᵀ X + Q = 0; the optimal cost is
        J* = Gᵀ X G [(m/s²)²].
    """
    t = balance_scaling(sys.A)
    As = sys.A / t[:, None] * t[None, :]
    bs = sys.b / t[:, None] / math.sqrt(command_weight)       # R normalised to 1
    Q = sys.c_wk.T @ sys.c_wk                                  # Q = c_wkᵀ c_wk + q_d e_d e_dᵀ + λ e_xv e_xvᵀ
    Q[sys.jack, sys.jack] += jack_weight
    Q[sys.spool, sys.spool] += spool_weight
    Qs = Q * t[:, None] * t[None, :]
    Xs = solve_continuous_are(As, bs, Qs, np.eye(1))
    X = Xs / t[:, None] / t[None, :]
    X = 0.5 * (X + X.T)
    return (sys.b.T @ X) / command_weight, X


def kalman(sys: ServoSystem):
    """Stationary Kalman gain from the sensors (process noise w through G, sensor noise V).

    Parameters
    ----------
    sys : ServoSystem
        With at least one sensor.

    Returns
    -------
    L : numpy.ndarray, shape (N, ns)
        Filter gain; zero rows for the spool and the jack (known exactly, module docstring).
    P : numpy.ndarray, shape (len(S), len(S))
        Error covariance of the estimated states S (:attr:`ServoSystem.estimated`).
    """
    S = sys.estimated
    A, C, G = sys.A[np.ix_(S, S)], sys.Cs[:, S], sys.G[S]
    sd = np.sqrt(np.diag(sys.V))
    Cn = C / sd[:, None]                                       # noise normalised to identity
    t = balance_scaling(A)
    As = A / t[:, None] * t[None, :]
    Gs = G / t[:, None]
    Ps = solve_continuous_are(As.T, (Cn * t[None, :]).T, Gs @ Gs.T, np.eye(len(sd)))
    P = Ps * t[:, None] * t[None, :]
    P = 0.5 * (P + P.T)
    L = np.zeros((len(sys.state_names), len(sd)))
    L[S] = P @ Cn.T / sd[None, :]
    return L, P


def lqr_covariance(sys: ServoSystem, K) -> np.ndarray:
    """Stationary covariance of X under u = −K X: (A − bK) P + P (A − bK)ᵀ + G Gᵀ = 0.

    Parameters
    ----------
    sys : ServoSystem
    K : numpy.ndarray, shape (1, N)
        A stabilising gain.

    Returns
    -------
    numpy.ndarray, shape (N, N)
    """
    return solve_lyapunov(sys.A - sys.b @ K, sys.G @ sys.G.T)


def lqg_covariance(sys: ServoSystem, K, L) -> np.ndarray:
    """Stationary covariance of (X, e_S) under the LQG controller, driven by w and the sensor noise.

    In the coordinates (X, e_S), e = X − X̂ (zero on the spool and the jack), u = −K X + K_S e_S::

        X'   = (A − bK) X + b K_S e_S + G w
        e_S' = (A_SS − L_S Cs_S) e_S + G_S w − L_S v

    Parameters
    ----------
    sys : ServoSystem
    K : numpy.ndarray, shape (1, N)
        Stabilising state-feedback gain.
    L : numpy.ndarray, shape (N, ns)
        Kalman gain of :func:`kalman`.

    Returns
    -------
    numpy.ndarray, shape (N + len(S), N + len(S))
        Covariance of (X, e_S); its leading (N, N) block is the plant's augmented state's.
    """
    S = sys.estimated
    N, ns = len(sys.state_names), len(S)
    Acl = np.block([[sys.A - sys.b @ K, sys.b @ K[:, S]],
                    [np.zeros((ns, N)), sys.A[np.ix_(S, S)] - L[S] @ sys.Cs[:, S]]])
    Gc = np.vstack([sys.G, sys.G[S]])
    Nc = np.vstack([np.zeros((N, len(sys.sensors))), -L[S]])
    return solve_lyapunov(Acl, Gc @ Gc.T + Nc @ sys.V @ Nc.T)


def command_rms(sys: ServoSystem, K, P) -> float:
    """RMS of the command u [m]: u = −K X (P of :func:`lqr_covariance`) or −K X + K_S e_S (of :func:`lqg_covariance`).

    Parameters
    ----------
    sys : ServoSystem
    K : numpy.ndarray, shape (1, N)
    P : numpy.ndarray, shape (N, N) or (N + len(S), N + len(S))

    Returns
    -------
    float
    """
    row = -K if P.shape[0] == K.shape[1] else np.hstack([-K, K[:, sys.estimated]])
    return math.sqrt(max(float((row @ P @ row.T)[0, 0]), 0.0))


def controller(sys: ServoSystem, K, L):
    """The LQG controller from the measured signals to the command: X̂' = A_c X̂ + B_c y_m, u = C_c X̂ + D_c y_m.

    ``A_c = A − bK − L (Cs − Ds K)``, ``B_c = L``, ``C_c = −K``, ``D_c = 0``.

    Parameters
    ----------
    sys : ServoSystem
    K : numpy.ndarray, shape (1, N)
    L : numpy.ndarray, shape (N, ns)

    Returns
    -------
    tuple of numpy.ndarray
        A_c (N, N) [1/s], B_c (N, ns), C_c (1, N), D_c (1, ns).
    """
    return sys.A - sys.b @ K - L @ (sys.Cs - sys.Ds @ K), L.copy(), -K, np.zeros((1, L.shape[1]))


def wk_rms(sys: ServoSystem, P) -> float:
    """Wk-weighted RMS body acceleration √(c_wk P c_wkᵀ) [m/s²] of a covariance.

    Parameters
    ----------
    sys : ServoSystem
    P : numpy.ndarray, shape (≥ N, ≥ N)
        A covariance whose leading (N, N) block is X's (:func:`lqr_covariance`, :func:`lqg_covariance`).

    Returns
    -------
    float
    """
    N = len(sys.state_names)
    return math.sqrt(max(float((sys.c_wk @ P[:N, :N] @ sys.c_wk.T)[0, 0]), 0.0))


def state_rms(sys: ServoSystem, P, name: str) -> float:
    """RMS of one state √P[i, i] [its unit] of a covariance.

    Parameters
    ----------
    sys : ServoSystem
    P : numpy.ndarray, shape (≥ N, ≥ N)
    name : str
        A state of ``sys.state_names``.

    Returns
    -------
    float
    """
    i = sys.state_names.index(name)
    return math.sqrt(max(float(P[i, i]), 0.0))
