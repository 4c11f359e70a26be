"""Static equilibrium, taxi and linearisation of the nonlinear gear (docs/theory/gear-models.md, oleo-pneumatic gear).

The static equilibrium at lift ratio λ solves the two force balances (body and wheel, velocities
zero, flat runway y = 0) for (z1, z2) with a CasADi Newton ``rootfinder`` on the generated
dynamics, started from a physically motivated guess (the stroke where the gas force carries
(1 − λ)·m1·g and the tyre deflection that carries the rest).  The linearisation at that point
uses the generated symbolic Jacobian A = ∂f/∂x and expresses it as a linear quarter model
(docs/theory/gear-models.md): k1 = −m1·∂z1''/∂z1, c1 = −m1·∂z1''/∂z1', k2, c2 from the wheel row, and M, C, K.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..errors import InputError, IntegrationError
from ..core.model import as_model
from .drop import oleo_model, oleo_setup


@dataclass(frozen=True)
class Equilibrium:
    """Static equilibrium of the nonlinear gear.

    Attributes
    ----------
    params : ParameterGroup
        Parameters (with the λ used).
    x : numpy.ndarray, shape (8,)
        Full equilibrium state (velocities and energies 0).
    stroke : float
        s = z2 − z1 [m].
    tyre_deflection : float
        −z2 [m].
    strut_force, tyre_force : float
        Static forces [N].
    residual_forces : numpy.ndarray, shape (2,)
        Net force on body and wheel [N] (m·z'' at the solution).
    """

    params: object
    x: np.ndarray
    stroke: float
    tyre_deflection: float
    strut_force: float
    tyre_force: float
    residual_forces: np.ndarray


def static_equilibrium(model="nonlinear", params=None, *, lift_ratio: float | None = None,
                       **overrides) -> Equilibrium:
    """Solve the static equilibrium at lift ratio λ with a CasADi Newton rootfinder.

    Parameters
    ----------
    model : str or Model
        An oleo-pneumatic quarter gear (default ``"nonlinear"``).
    params : ParameterGroup, optional
    lift_ratio : float, optional
        λ [-] (default ``params.lam``).
    **overrides : float
        Parameter overrides.

    Returns
    -------
    Equilibrium

    Raises
    ------
    IntegrationError
        If Newton does not converge to net forces below 1e-6 N.
    InputError
        A gear with drag loads (its runs start at touchdown: ``drop_test(forward_speed=...)``).
    """
    m = oleo_model(model)
    if m.module.EXTRA.get("drag"):
        raise InputError(f"model {m.alias!r} has the wheel's rotation and the gear's fore-aft motion: its runs start "
                         "at touchdown (drop_test(forward_speed=...), landing-gear drop --forward-speed); for static "
                         "equilibrium, taxi and linearisation use the vertical gear 'nonlinear'")
    m, prm = oleo_setup(m, params, lift_ratio, overrides)
    p = m.parameter_vector(prm)
    f = m.dynamics
    q = ca.SX.sym("q", 2)
    nmeter = len(m.state_names) - 4  # the energy meters after z1, z2, z1', z2' (zero at rest)
    x = ca.vertcat(q[0], q[1], ca.SX.zeros(2), ca.SX.zeros(nmeter))
    xdot = f(0.0, x, ca.DM.zeros(2), ca.DM(p))[0]
    # residual in Newtons: m1 z1'', m2 z2''
    res = ca.vertcat(prm.m1 * xdot[2], prm.m2 * xdot[3])
    G = ca.rootfinder("oleo_equilibrium", "newton", ca.Function("g", [q], [res]),
                      {"abstol": 1e-9, "max_iter": 100, "error_on_fail": False})
    # guess: gas force carries the strut load; beyond full extension the top-out stop does
    fs = (1 - prm.lam) * prm.m1 * prm.g
    if fs > prm.P0 * prm.Aa:
        s = (prm.V0 - prm.V0 * (prm.P0 * prm.Aa / fs) ** (1 / prm.n)) / prm.Aa
    else:
        s = (fs - prm.P0 * prm.Aa) / prm.kstop
    d = (fs + prm.m2 * prm.g) / prm.k2
    sol = np.array(G(ca.DM([-d - s, -d]))).ravel()
    xs = np.concatenate([sol, np.zeros(2 + nmeter)])
    out = f(0.0, xs, np.zeros(2), p)
    r = np.array([prm.m1 * float(out[0][2]), prm.m2 * float(out[0][3])])
    if not np.all(np.isfinite(r)) or np.max(np.abs(r)) > 1e-6:
        raise IntegrationError(f"static equilibrium at lambda = {prm.lam:g} did not converge: net forces "
                               f"{r} N (expected < 1e-6 N) at z1 = {sol[0]:.6g} m, z2 = {sol[1]:.6g} m")
    names = m.output_names
    return Equilibrium(prm, xs, float(sol[1] - sol[0]), float(-sol[1]),
                       float(out[1 + names.index("strut_force")]), float(out[1 + names.index("tyre_force")]), r)


@dataclass(frozen=True)
class LinearisedGear:
    """Linearisation of the nonlinear gear at a static equilibrium (comparable with the linear passive quarter gear).

    Attributes
    ----------
    equilibrium : Equilibrium
    A : numpy.ndarray, shape (4, 4)
        ∂f/∂x of the mechanical states [z1, z2, z1', z2'] (the dissipation states do not feed back).
    A_full : numpy.ndarray, shape (8, 8)
        The generated symbolic Jacobian of all states.
    B : numpy.ndarray, shape (4, 2)
        ∂f/∂u for u = [y, y'].
    k1, c1, k2, c2 : float
        Equivalent strut stiffness [N/m] and damping [N·s/m], tyre stiffness and damping.
    M, C, K : numpy.ndarray, shape (2, 2)
        M q'' + C q' + K q = F for small motions q about the equilibrium.
    """

    equilibrium: Equilibrium
    A: np.ndarray
    A_full: np.ndarray
    B: np.ndarray
    k1: float
    c1: float
    k2: float
    c2: float
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray

    def modes(self) -> list:
        """Modes of :attr:`A`, classified by their kinetic-energy share as the aircraft modes are.

        :func:`sim.aircraft.modes.classify_modes` with coordinates (z1, z2) and masses (m1, m2):
        a ``"heave"`` mode has most of its kinetic energy in the body mass, a ``"wheel hop"`` in
        the wheel; an overdamped pair of real eigenvalues is one mode (ωn = √(λ1 λ2), ζ > 1).

        Returns
        -------
        list of sim.aircraft.modes.AircraftMode
            Sorted by natural frequency.
        """
        from ..aircraft.modes import classify_modes

        e = self.equilibrium.params
        return classify_modes(self.A, ("z1", "z2"), (e.m1, e.m2))

    @property
    def body_mode(self):
        """The body mode: the lowest second-order mode whose kinetic energy is mostly in the body mass m1, or None.

        Not the lowest oscillatory eigenvalue: with a stiff tyre the body mode is overdamped and
        the only oscillatory pair is the wheel hop.
        """
        from ..aircraft.modes import lowest_mode

        return lowest_mode(self.modes(), "heave")

    def quarter_params(self, base=None):
        """Parameters of the linear ``"passive"`` quarter model with these k1, c1, k2, c2."""
        e = self.equilibrium.params
        return as_model("passive").params(m1=e.m1, m2=e.m2, k1=self.k1, c1=self.c1, k2=self.k2, c2=self.c2)


def linearise_at_equilibrium(model="nonlinear", params=None, *, lift_ratio: float | None = None,
                             **overrides) -> LinearisedGear:
    """Linear quarter model (k1, c1, M, C, K) of the nonlinear gear at its static equilibrium.

    Parameters
    ----------
    model : str or Model
        An oleo-pneumatic quarter gear (default ``"nonlinear"``).
    params : ParameterGroup, optional
    lift_ratio : float, optional
        λ [-] (default ``params.lam``).
    **overrides : float

    Returns
    -------
    LinearisedGear
    """
    m = oleo_model(model)
    eq = static_equilibrium(m, params, lift_ratio=lift_ratio, **overrides)
    m = m.fit(eq.params)
    p = m.parameter_vector(eq.params)
    A, B = (np.array(v) for v in m.jacobians(eq.x, np.zeros(2), p))
    m1, m2 = eq.params.m1, eq.params.m2
    k1, c1 = -m1 * A[2, 0], -m1 * A[2, 2]
    k2 = -m2 * A[3, 1] - k1
    c2 = -m2 * A[3, 3] - c1
    M = np.diag([m1, m2])
    K = -M @ A[2:4, 0:2]
    C = -M @ A[2:4, 2:4]
    return LinearisedGear(eq, A[:4, :4], A, B[:4], float(k1), float(c1), float(k2), float(c2), M, C, K)


def taxi(model="nonlinear", params=None, runway=None, *, lift_ratio: float = 0.0, t_end: float = 5.0,
         dt: float = 1e-3, **overrides):
    """Taxi of the nonlinear gear over a runway input, starting from the solved static equilibrium.

    Parameters
    ----------
    model : str or Model
        An oleo-pneumatic quarter gear (default ``"nonlinear"``).
    params : ParameterGroup, optional
    runway : sim.runway.RunwayInput, optional
        Default: the study bump (0.06 m × 44 m at 55 m/s from 0.5 s).
    lift_ratio : float
        λ during the taxi run [-], default 0 (full weight on the gear).
    t_end, dt : float
        Run length and output interval [s].
    **overrides : float

    Returns
    -------
    sim.simulation.result.SimulationResult
        CVODES run of the ``nonlinear`` model; ``info["equilibrium"]`` holds the start point.
    """
    from ..simulation.simulate import simulate

    m = oleo_model(model)
    eq = static_equilibrium(m, params, lift_ratio=lift_ratio, **overrides)
    r = simulate(m, eq.params, runway, t_end=t_end, dt=dt, x0=eq.x, method="cvodes")
    r.info["equilibrium"] = {"z1_m": float(eq.x[0]), "z2_m": float(eq.x[1]), "stroke_m": eq.stroke,
                             "lift_ratio": eq.params.lam}
    return r
