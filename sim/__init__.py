"""Runtime of the landing-gear tool: CasADi + NumPy; loads only generated/ (never sympy or derive).

Main entry points: :func:`simulate`, :func:`parametric_study`, :class:`Model`, the parameter sets
in :mod:`sim.params` and the runway inputs in :mod:`sim.runway`.
"""

from .model import Model
from .montecarlo import monte_carlo
from .params import ForceActuatorParams, QuarterParams
from .runway import Bump
from .simulate import simulate
from .oleo.drop import drop_test
from .oleo.params import OleoParams
from .oleo.pin import optimise_pin
from .active.optimise import optimise_damping, optimise_pid
from .active.study import active_study
from .active.ziegler_nichols import ziegler_nichols

__all__ = ["drop_test", "optimise_pin", "optimise_pid", "optimise_damping", "ziegler_nichols", "active_study", "OleoParams", "monte_carlo", "Model", "QuarterParams", "ForceActuatorParams", "Bump", "simulate"]
