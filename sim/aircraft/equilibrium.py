"""Static equilibrium and linearisation of an aircraft on oleo-pneumatic gears (docs/guide/aircraft.md).

An aircraft whose gears are oleo struts is written, like the nonlinear quarter gear, in absolute
coordinates from the touchdown configuration with gravity and wing lift λ·m1·g, so its zero state
is not a rest point.  :func:`aircraft_equilibrium` solves the static balance of every coordinate —
body heave, pitch (and roll) and every unsprung mass — with velocities zero, every other state
(e.g. a dissipation meter) zero and the runway flat (or at given constant elevations), for the
coordinates q with a CasADi Newton ``rootfinder`` on the generated dynamics.  The residual is the
generalised force ``M_jj·q_j''`` of every coordinate [N for heave and wheels, N·m for pitch and
roll] (the mass matrix of these models is diagonal in the CG coordinates).

Initial guess (as :func:`sim.oleo.equilibrium.static_equilibrium` for one gear): the static gear
loads F_g of the rigid-body force and moment balance (:func:`~sim.core.static_loads.static_gear_loads`)
scaled by (1 − λ) are the strut forces; the gas-spring law P0·Aa·(V0/(V0 − Aa·s))ⁿ = F gives each
stroke (the top-out or bottoming stop where the gas force alone cannot match); the tyre deflection
carries F + m2·g; the body heave, pitch (and roll) then follow from the body points above the gears
(least squares when there are more gears than body coordinates).

:func:`linearise_aircraft` evaluates the generated symbolic Jacobian at the equilibrium, removes the
states that are pure integrators (no state derivative depends on them: dissipation meters), and
reports every gear's equivalent linear strut and tyre constants k1, c1, k2, c2 (derivatives of the
generated strut and tyre force outputs), comparable with the linear aircraft models.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..errors import InputError, IntegrationError
from ..core.model import as_model
from ..core.static_loads import static_gear_loads

#: largest accepted net generalised force at the solution [N, or N·m for rotations]
RESIDUAL_TOLERANCE = 1e-6


@dataclass(frozen=True)
class AircraftEquilibrium:
    """Static equilibrium of an aircraft on oleo gears.

    Attributes
    ----------
    model : str
        Model name.
    state_names : tuple of str
        State order of ``x``.
    params : AircraftParams
        Parameters (with the lift ratio used as ``lam``).
    x : numpy.ndarray, shape (nx,)
        Full equilibrium state in the model's state order (velocities and other states 0) [SI].
    u : numpy.ndarray, shape (nu,)
        Inputs at the equilibrium: runway elevations [m], their rates 0.
    coordinates : tuple of str
        The coordinates solved for (``z1``, ``theta`` [, ``phi``], ``z2_<g>`` ...).
    stroke, tyre_deflection : dict of str to float
        Per gear: strut stroke s = z2 − z_body (compression positive) [m] and tyre deflection
        y − z2 [m].
    strut_force, tyre_force : dict of str to float
        Per gear: static strut force (compression positive) and tyre force [N].
    residuals : dict of str to float
        Net generalised force of every coordinate at the solution, M_jj·q_j'' [N, N·m].
    """

    model: str
    state_names: tuple
    params: object
    x: np.ndarray
    u: np.ndarray
    coordinates: tuple
    stroke: dict
    tyre_deflection: dict
    strut_force: dict
    tyre_force: dict
    residuals: dict

    @property
    def lift_ratio(self) -> float:
        """λ [-] of the equilibrium (wing lift λ·m1·g)."""
        return float(self.params.lam)

    @property
    def max_residual(self) -> float:
        """Largest |residual| over the coordinates [N or N·m]."""
        return float(max(abs(v) for v in self.residuals.values()))

    def to_dict(self) -> dict:
        """JSON-ready summary with units in the key names."""
        return {"lift_ratio": self.lift_ratio,
                "state": {n: float(v) for n, v in zip(self.state_names, self.x)},
                "stroke_m": dict(self.stroke), "tyre_deflection_m": dict(self.tyre_deflection),
                "strut_force_n": dict(self.strut_force), "tyre_force_n": dict(self.tyre_force),
                "residuals_n_or_nm": dict(self.residuals), "max_residual": self.max_residual}



def _oleo_info(model):
    info = getattr(model.module, "EXTRA", {}).get("aircraft")
    if info is None:
        raise InputError(f"model {model.alias!r} is not an aircraft model (no pitch/roll coordinates)")
    if not info["oleo"]:
        raise InputError(f"model {model.alias!r} has small-motion (linear or active) gears: it rests at x = 0, "
                         "expected a model whose gears are oleo struts")
    return info


def _stroke_guess(prm, gear: str, force: float) -> float:
    """Stroke [m] where the gas spring (or a stop beyond its travel) carries ``force`` [N]."""
    P0, Aa, V0, n = (getattr(prm, f"{k}_{gear}") for k in ("P0", "Aa", "V0", "n"))
    kstop, smax = getattr(prm, f"kstop_{gear}"), getattr(prm, f"s_max_{gear}")
    if force <= P0 * Aa:  # resting on the top-out stop against the gas preload
        return (force - P0 * Aa) / kstop
    s = (V0 - V0 * (P0 * Aa / force) ** (1 / n)) / Aa
    if s > smax:  # bottomed: the stop carries what the gas at s_max cannot
        s = smax + (force - P0 * Aa * (V0 / (V0 - Aa * smax)) ** n) / kstop
    return s


def aircraft_equilibrium(model, params=None, *, lift_ratio: float | None = None, ground: dict | None = None,
                         **overrides) -> AircraftEquilibrium:
    """Static equilibrium of an aircraft on oleo gears, solved by Newton on the generated dynamics.

    Parameters
    ----------
    model : str or sim.core.model.Model
        An aircraft model whose gears are oleo struts (e.g. loaded from a ``landing-gear derive``
        folder).
    params : AircraftParams, optional
        Default: the model's defaults.
    lift_ratio : float, optional
        Wing lift ratio λ [-] (lift = λ·m1·g); default ``params.lam``.
    ground : dict of str to float, optional
        Constant runway elevation [m] under each gear (gear name → value); default 0 (flat runway).
    **overrides : float
        Parameter overrides by name.

    Returns
    -------
    AircraftEquilibrium

    Raises
    ------
    InputError
        For a model that is not an aircraft on oleo gears, or an unknown gear in ``ground``.
    IntegrationError
        If Newton does not converge to net forces and moments below 1e-6 N (N·m), or the solution
        has a gear off the ground (no static equilibrium, e.g. λ > 1).
    """
    m = as_model(model)
    info = _oleo_info(m)
    prm = m.params(params, **overrides)
    if lift_ratio is not None:
        prm = prm.replace(lam=lift_ratio)
    gears = [g["name"] for g in info["gears"]]
    ground = dict(ground or {})
    unknown = sorted(set(ground) - set(gears))
    if unknown:
        raise InputError(f"ground: unknown gear(s) {', '.join(map(repr, unknown))}; expected {', '.join(gears)}")
    states, inputs, outs = m.state_names, m.input_names, m.output_names
    coords = tuple(m.module.COORDINATES)
    nx, nu, nq = len(states), len(inputs), len(coords)
    iq = [states.index(c) for c in coords]
    inertia = np.array([getattr(prm, info["coordinates"][c]) for c in coords])
    u0 = np.zeros(nu)
    for g in gears:
        u0[inputs.index(f"y_{g}")] = float(ground.get(g, 0.0))
    m = m.fit(prm)
    p = m.parameter_vector(prm)

    q = ca.SX.sym("q", nq)
    x = ca.SX.zeros(nx)
    for j, i in enumerate(iq):
        x[i] = q[j]
    xdot = m.dynamics(0.0, x, ca.DM(u0), ca.DM(p))[0]
    acc = ca.vertcat(*[xdot[states.index(f"{c}_dot")] for c in coords])
    res = ca.diag(ca.DM(inertia)) @ acc
    G = ca.rootfinder(f"{m.name}_equilibrium", "newton", ca.Function("g", [q], [res]),
                      {"abstol": 1e-8, "abstolStep": 1e-16, "max_iter": 100, "error_on_fail": False})

    # physically motivated guess: strut forces from the moment balance, gas law, tyre deflections
    loads = static_gear_loads(prm, g=prm.g)
    xc, yc = prm.x_cg, (prm.y_cg if info["roll"] else 0.0)
    rows, tops, guess = [], [], {}
    for g in gears:
        fs = (1 - prm.lam) * loads[g]
        z2 = ground.get(g, 0.0) - (fs + getattr(prm, f"m2_{g}") * prm.g) / getattr(prm, f"k2_{g}")
        guess[f"z2_{g}"] = z2
        tops.append(z2 - _stroke_guess(prm, g, fs))
        rows.append([1.0, getattr(prm, f"xg_{g}") - xc] + ([-(getattr(prm, f"yg_{g}") - yc)] if info["roll"] else []))
    body = np.linalg.lstsq(np.array(rows), np.array(tops), rcond=None)[0]
    guess.update(zip(("z1", "theta", "phi") if info["roll"] else ("z1", "theta"), body))
    q0 = np.array([guess[c] for c in coords])

    sol = np.array(G(ca.DM(q0))).ravel()
    xs = np.zeros(nx)
    xs[iq] = sol
    out = m.dynamics(0.0, xs, u0, p)
    xd = np.array(out[0]).ravel()
    r = inertia * np.array([xd[states.index(f"{c}_dot")] for c in coords])
    where = ", ".join(f"{c} = {v:.6g}" for c, v in zip(coords, sol))
    if not np.all(np.isfinite(r)) or np.max(np.abs(r)) > RESIDUAL_TOLERANCE:
        bad = ", ".join(f"{c}: {v:.3g}" for c, v in zip(coords, r))
        raise IntegrationError(f"static equilibrium of {m.alias!r} at lambda = {prm.lam:g} did not converge: net "
                               f"generalised forces {bad} [N, N*m] (expected < {RESIDUAL_TOLERANCE:g}) at {where}")
    moving = set(iq) | {states.index(f"{c}_dot") for c in coords}
    other = [k for k in range(nx) if k not in moving and abs(xd[k]) > 1e-9]
    if other:
        raise IntegrationError(f"static equilibrium of {m.alias!r}: state(s) {', '.join(states[k] for k in other)} "
                               "still change at the solved positions (expected a rest point with velocities 0)")
    y = {name: float(v) for name, v in zip(outs, out[1:])}
    off = [g for g in gears if not y[f"tyre_deflection_{g}"] > 0]
    if off:
        raise IntegrationError(f"static equilibrium of {m.alias!r} at lambda = {prm.lam:g}: gear(s) "
                               f"{', '.join(map(repr, off))} off the ground (tyre deflection <= 0 m) at {where}; "
                               "expected every tyre in contact (no static equilibrium: lift exceeds the weight)")
    return AircraftEquilibrium(
        model=m.name, state_names=states, params=prm, x=xs, u=u0, coordinates=coords,
        stroke={g: y[f"stroke_{g}"] for g in gears},
        tyre_deflection={g: y[f"tyre_deflection_{g}"] for g in gears},
        strut_force={g: y[f"strut_force_{g}"] for g in gears},
        tyre_force={g: y[f"tyre_force_{g}"] for g in gears},
        residuals={c: float(v) for c, v in zip(coords, r)})


@dataclass(frozen=True)
class AircraftLinearisation:
    """Linearisation of an aircraft on oleo gears at its static equilibrium.

    Attributes
    ----------
    equilibrium : AircraftEquilibrium
    A : numpy.ndarray, shape (nx, nx)
        The generated symbolic Jacobian ∂f/∂x at the equilibrium (all states).
    B : numpy.ndarray, shape (nx, nu)
        ∂f/∂u at the equilibrium.
    dynamic_states : tuple of str
        States kept for modal analysis: all but the pure integrators (states no derivative
        depends on, e.g. dissipation meters); coordinates first, then their rates.
    A_dynamic : numpy.ndarray, shape (nd, nd)
        ``A`` restricted to ``dynamic_states`` (its eigenvalues are those of ``A`` without the
        integrators' zeros).
    gears : dict of str to dict
        Per gear the equivalent linear constants at the equilibrium: ``k1`` = ∂Fs/∂s [N/m],
        ``c1`` = ∂Fs/∂s' [N·s/m] (strut, s the stroke), ``k2`` = ∂Ft/∂δ [N/m], ``c2`` = ∂Ft/∂δ' [N·s/m]
        (tyre, δ its deflection).
    """

    equilibrium: AircraftEquilibrium
    A: np.ndarray
    B: np.ndarray
    dynamic_states: tuple
    A_dynamic: np.ndarray
    gears: dict


def linearise_aircraft(model, params=None, *, lift_ratio: float | None = None, ground: dict | None = None,
                       **overrides) -> AircraftLinearisation:
    """Linear state-space model of an aircraft on oleo gears at its static equilibrium.

    Parameters
    ----------
    model : str or sim.core.model.Model
        An aircraft model whose gears are oleo struts.
    params : AircraftParams, optional
    lift_ratio : float, optional
        λ [-] (default ``params.lam``).
    ground : dict of str to float, optional
        Constant runway elevation per gear [m] (default flat, 0).
    **overrides : float
        Parameter overrides by name.

    Returns
    -------
    AircraftLinearisation

    Raises
    ------
    InputError, IntegrationError
        As :func:`aircraft_equilibrium`.
    """
    m = as_model(model)
    eq = aircraft_equilibrium(m, params, lift_ratio=lift_ratio, ground=ground, **overrides)
    m = m.fit(eq.params)
    p = m.parameter_vector(eq.params)
    A, B = (np.array(v) for v in m.jacobians(eq.x, eq.u, p))
    states = m.state_names
    keep = list(range(len(states)))
    while True:  # drop states nothing depends on (pure integrators), until none is left
        drop = [j for j in keep if j >= 2 * len(eq.coordinates) and not np.any(A[np.ix_(keep, [j])])]
        if not drop:
            break
        keep = [j for j in keep if j not in drop]
    # equivalent per-gear constants: derivatives of the generated force outputs w.r.t. the wheel states
    xs = ca.SX.sym("x", len(states))
    out = m.dynamics(0.0, xs, ca.DM(eq.u), ca.DM(p))
    names = m.output_names
    gears = {}
    for g in eq.stroke:
        iz, iv = states.index(f"z2_{g}"), states.index(f"z2_{g}_dot")
        fs, ft = out[1 + names.index(f"strut_force_{g}")], out[1 + names.index(f"tyre_force_{g}")]
        J = np.array(ca.Function("j", [xs], [ca.jacobian(ca.vertcat(fs, ft), xs)])(eq.x))
        # s = z2 − z_body, so ∂/∂s = ∂/∂z2; δ = y − z2, so ∂/∂δ = −∂/∂z2
        gears[g] = {"k1": float(J[0, iz]), "c1": float(J[0, iv]), "k2": float(-J[1, iz]), "c2": float(-J[1, iv])}
    return AircraftLinearisation(eq, A, B, tuple(states[j] for j in keep), A[np.ix_(keep, keep)], gears)
