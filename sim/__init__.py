"""Runtime of the landing-gear tool: CasADi + NumPy; loads only generated/ (never sympy or derive).

Every public function takes the model first (a name such as ``"passive"`` or a :class:`Model`);
parameters come from the model's description (``Model(name).params(...)``, or keyword
overrides); excitations are runway inputs (:mod:`sim.runway`).
"""

from .model import Model
from .discrete import discretise
from .linear import LinearModel
from .montecarlo import monte_carlo
from .runway import Bump
from .simulate import simulate
from .study import parametric_study
from .oleo.drop import drop_test
from .oleo.pin import optimise_pin
from .oleo.cases import landing_cases
from .oleo.design import design_gear
from .oleo.sizing import size_shock_absorber
from .active.aircraft_pid import optimise_aircraft_pid
from .active.damping import optimise_damping
from .active.optimise import optimise_pid
from .active.study import active_study
from .active.ziegler_nichols import ziegler_nichols

__all__ = ["Bump", "LinearModel", "Model", "active_study", "design_gear", "discretise", "drop_test", "landing_cases",
           "monte_carlo", "optimise_aircraft_pid", "optimise_damping", "optimise_pid", "optimise_pin", "parametric_study",
           "simulate", "size_shock_absorber", "ziegler_nichols"]
