"""Runtime of the landing-gear tool: CasADi + NumPy; loads only generated/ (never sympy or derive).

Every public function takes the model first (a name such as ``"passive"`` or a :class:`Model`);
parameters come from the model's description (``Model(name).params(...)``, or keyword
overrides); excitations are runway inputs (:mod:`sim.runway`).
"""

import importlib

from .core.model import Model
from .runway import Bump
from .simulation.simulate import simulate

#: public name -> the module defining it, imported on first use (PEP 562): ``from sim import
#: optimise_pid`` does not import the Monte Carlo, the oleo design or SciPy's signal and stats
_LAZY = {"discretise": ".numerics.exact.discretise", "LinearModel": ".core.linear", "monte_carlo": ".montecarlo",
         "parametric_study": ".study", "drop_test": ".oleo.drop", "optimise_pin": ".oleo.pin",
         "landing_cases": ".oleo.cases", "design_gear": ".oleo.design", "size_shock_absorber": ".oleo.sizing",
         "optimise_aircraft_pid": ".active.aircraft_pid", "optimise_damping": ".active.damping",
         "optimise_pid": ".active.optimise", "active_study": ".active.study",
         "ziegler_nichols": ".active.ziegler_nichols", "h2_bound": ".active.bound",
         "speed_scan": ".shimmy.spectrum", "stability_map": ".shimmy.maps", "design_damper": ".shimmy.design",
         "identify": ".identification.fit",  # parameter identification from drop-test records
         # option objects of the optimisers and the Monte Carlo (frozen; the flat keywords fill them)
         "DesignSpec": ".active.options", "ShootingGrid": ".active.options", "SolverOptions": ".numerics.options",
         "PinSpec": ".oleo.pin.options", "PinGrid": ".oleo.pin.options", "TimeGrid": ".montecarlo.options",
         "Execution": ".montecarlo.options", "DamperSpec": ".shimmy.design",
         "LandingSpeeds": ".oleo.drag_cases",
         "export_fmu": ".export.fmu"}  # FMI 2.0 FMU of a model (docs/guide/interop.md)

__all__ = ["Bump", "DamperSpec", "DesignSpec", "Execution", "LandingSpeeds", "LinearModel", "Model", "PinGrid",
           "PinSpec", "ShootingGrid",
           "SolverOptions", "TimeGrid", "active_study", "design_gear", "discretise", "drop_test", "export_fmu", "h2_bound",
           "landing_cases", "monte_carlo", "optimise_aircraft_pid", "optimise_damping", "optimise_pid",
           "optimise_pin", "parametric_study", "simulate", "size_shock_absorber", "speed_scan", "stability_map",
           "design_damper", "ziegler_nichols", "identify"]


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'sim' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
