"""Energy bookkeeping of a drop test: stored gas, tyre and stop energies, dissipated and input energy.

All terms [J] are relative to the initial state, at every output time; the residual
``input − dissipated − stored`` is zero for an exact solution.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: model states that integrate the dissipated energies [J] (``E_bearing``: an inclined strut's bearings)
DISSIPATION_STATES = ("E_orifice", "E_recoil", "E_friction", "E_tyre_damping", "E_stop_damping", "E_bearing",
                      "E_sliding", "E_drag_damping")
#: the state that integrates the work of the forward motion F_x·V [J] (a gear with drag loads)
FORWARD_WORK_STATE = "E_forward"


def gas_energy(params, s) -> np.ndarray:
    """Polytropic gas energy ∫₀ˢ Fair ds [J] at strokes ``s`` [m] (negative for s < 0).

    Parameters
    ----------
    params : ParameterGroup
        Parameters of an oleo gear (P0, V0, Aa, n).
    s : array_like
        Strokes [m].

    Returns
    -------
    numpy.ndarray
        Stored gas energy [J], same shape as ``s``.
    """
    s = np.asarray(s, float)
    P0, V0, Aa, n = params.P0, params.V0, params.Aa, params.n
    V = V0 - Aa * s
    if abs(n - 1.0) < 1e-12:
        return P0 * V0 * np.log(V0 / V)
    return P0 * V0 ** n * (V ** (1 - n) - V0 ** (1 - n)) / (n - 1)


@dataclass(frozen=True)
class EnergyBalance:
    """Energy terms of a drop test [J] at every output time (arrays, shape (n,)).

    Attributes
    ----------
    kinetic_in, gravity_work, lift_work : numpy.ndarray
        Energy put in: kinetic energy released, work of gravity, work of the wing lift.
    orifice, recoil, friction, tyre_damping, stop_damping, bearing : numpy.ndarray
        Energy dissipated (compression orifice and pin, recoil orifice, seals, tyre, stops, the
        bearings of an inclined strut).
    gas, tyre, stops : numpy.ndarray
        Energy stored (change from the initial state); the gas's is the model output ``gas_energy``
        (every chamber), the tyre's the integral of its static load–deflection curve (the model
        output ``tyre_energy``).
    input_energy : float
        ½(m1+m2)v0² + max_t(gravity_work + lift_work) [J] (+ the final forward work): the normaliser
        of the residual.
    forward_work, sliding, drag_damping, drag_spring : numpy.ndarray
        A gear with drag loads (zero otherwise): the work of the forward motion ∫F_x·V dt put in, the
        energy dissipated by the tyre sliding and by the fore-aft damping, the fore-aft spring's energy.
        The wheel's rotational and fore-aft kinetic energy are in ``kinetic_in`` (the model output
        ``kinetic_energy``).
    """

    kinetic_in: np.ndarray
    gravity_work: np.ndarray
    lift_work: np.ndarray
    orifice: np.ndarray
    recoil: np.ndarray
    friction: np.ndarray
    tyre_damping: np.ndarray
    stop_damping: np.ndarray
    bearing: np.ndarray
    gas: np.ndarray
    tyre: np.ndarray
    stops: np.ndarray
    input_energy: float
    forward_work: np.ndarray | float = 0.0
    sliding: np.ndarray | float = 0.0
    drag_damping: np.ndarray | float = 0.0
    drag_spring: np.ndarray | float = 0.0

    @property
    def energy_in(self) -> np.ndarray:
        """Kinetic + potential energy put in (lift work and the forward motion's work included) [J]."""
        return self.kinetic_in + self.gravity_work + self.lift_work + self.forward_work

    @property
    def dissipated(self) -> np.ndarray:
        """Total dissipated energy [J]."""
        return (self.orifice + self.recoil + self.friction + self.tyre_damping + self.stop_damping + self.bearing
                + self.sliding + self.drag_damping)

    @property
    def stored(self) -> np.ndarray:
        """Total stored energy [J]."""
        return self.gas + self.tyre + self.stops + self.drag_spring

    @property
    def residual(self) -> np.ndarray:
        """energy_in − dissipated − stored [J] (0 for an exact solution)."""
        return self.energy_in - self.dissipated - self.stored

    @property
    def relative_residual(self) -> float:
        """max_t |residual| / input_energy [-]."""
        return float(np.max(np.abs(self.residual)) / self.input_energy)

    def final(self) -> dict[str, float]:
        """Every term at the end of the run [J], plus the relative residual."""
        keys = ("kinetic_in", "gravity_work", "lift_work", "orifice", "recoil", "friction", "tyre_damping",
                "stop_damping", "bearing", "gas", "tyre", "stops", "forward_work", "sliding", "drag_damping",
                "drag_spring")
        out = {f"{k}_j": float(np.asarray(getattr(self, k)).ravel()[-1]) for k in keys}
        out.update(input_energy_j=self.input_energy, residual_j=float(self.residual[-1]),
                   relative_residual=self.relative_residual)
        return out


def energy_balance(params, sink_speed: float, X: np.ndarray, outputs: dict, state_names) -> EnergyBalance:
    """The :class:`EnergyBalance` of a drop trajectory ``X`` (states × times).

    Parameters
    ----------
    params : ParameterGroup
    sink_speed : float
        Initial descent speed [m/s].
    X : numpy.ndarray, shape (nx, n)
        States along the run.
    outputs : dict
        Model outputs along the run (:func:`sim.oleo.drop.evaluate_outputs`).
    state_names : sequence of str
        The model's state order (the dissipated energies are states).

    Returns
    -------
    EnergyBalance
    """
    pr = params
    z1, z2, v1, v2 = X[0], X[1], X[2], X[3]
    # the model's own kinetic energy (an inclined strut's wheel also moves sideways), axial stroke and gas energy
    ke = outputs["kinetic_energy"] if "kinetic_energy" in outputs else 0.5 * pr.m1 * v1 ** 2 + 0.5 * pr.m2 * v2 ** 2
    grav = pr.m1 * pr.g * (z1[0] - z1) + pr.m2 * pr.g * (z2[0] - z2)
    lift = -pr.lam * pr.m1 * pr.g * (z1[0] - z1)
    s = outputs["stroke"] if "stroke" in outputs else z2 - z1
    tyre = outputs["tyre_energy"]
    over = np.where(s < 0, s, np.where(s > pr.s_max, s - pr.s_max, 0.0))
    stops = 0.5 * pr.kstop * over ** 2
    gas = outputs["gas_energy"] if "gas_energy" in outputs else gas_energy(pr, s)
    names = list(state_names)
    diss = {k: X[names.index(k)] if k in names else np.zeros_like(z1) for k in DISSIPATION_STATES}
    forward = X[names.index(FORWARD_WORK_STATE)] if FORWARD_WORK_STATE in names else np.zeros_like(z1)
    spring = outputs["drag_spring_energy"] if "drag_spring_energy" in outputs else np.zeros_like(z1)
    e_in = 0.5 * (pr.m1 + pr.m2) * sink_speed ** 2 + float(np.max(grav + lift)) + float(forward[-1])
    return EnergyBalance(ke[0] - ke, grav, lift, diss["E_orifice"], diss["E_recoil"], diss["E_friction"],
                         diss["E_tyre_damping"], diss["E_stop_damping"], diss["E_bearing"], gas - gas[0],
                         tyre - tyre[0], stops - stops[0], e_in, forward, diss["E_sliding"], diss["E_drag_damping"],
                         spring - spring[0])
