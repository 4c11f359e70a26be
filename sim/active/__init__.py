"""Active landing gear (SPEC §3.2–3.4, §6): closed-loop parameters, Ziegler–Nichols tuning,
IPOPT gain and damping optimisation, the passive-vs-active study and hydraulic cost metrics."""

from .params import (ACTUATORS, FEEDBACK_WEIGHTS, ForcePIDParams, ServoPIDParams, active_params,
                     closed_loop_eigenvalues, feedback_weights)

__all__ = ["ACTUATORS", "FEEDBACK_WEIGHTS", "ForcePIDParams", "ServoPIDParams", "active_params",
           "closed_loop_eigenvalues", "feedback_weights"]
