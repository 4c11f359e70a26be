"""Cost of activity (docs/theory/gear-models.md, actuators): hydraulic energy from the supply, peak flow, peak spool travel."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np


@dataclass(frozen=True)
class HydraulicCost:
    """Hydraulic cost of one servo-jack run.

    Attributes
    ----------
    supply_energy_J : float
        ∫ Ps · max(Q, 0) dt [J] (trapezoidal rule on the output grid).
    peak_flow_m3_s : float
        max |Q| [m³/s].
    peak_spool_travel_m : float
        max |xv| [m].
    peak_actuator_force_N : float
        max |jack force| [N].
    """

    supply_energy_J: float
    peak_flow_m3_s: float
    peak_spool_travel_m: float
    peak_actuator_force_N: float

    def to_dict(self) -> dict:
        """Field name → value."""
        return asdict(self)


def hydraulic_cost(result) -> HydraulicCost:
    """Hydraulic cost of a :class:`~sim.simulation.result.SimulationResult` of the servo closed-loop model.

    Parameters
    ----------
    result : SimulationResult
        Run of ``"active"`` / ``"active_servo_pid"``.

    Returns
    -------
    HydraulicCost
    """
    q = np.asarray(result.outputs["jack_flow"], float)
    ps = float(result.params.Ps)
    energy = float(np.trapezoid(ps * np.maximum(q, 0.0), result.t))
    return HydraulicCost(energy, float(np.max(np.abs(q))), float(np.max(np.abs(result.outputs["spool"]))),
                         float(np.max(np.abs(result.outputs["actuator_force"]))))
