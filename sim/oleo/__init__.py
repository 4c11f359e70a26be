"""Nonlinear oleo-pneumatic gear (docs/theory/gear-models.md): parameters, drop test, equilibrium, metering pin.

Submodules: :mod:`~sim.oleo.drop`
(:func:`drop_test`), :mod:`~sim.oleo.equilibrium` (:func:`static_equilibrium`, :func:`taxi`,
:func:`linearise_at_equilibrium`), :mod:`~sim.oleo.pin` (:func:`optimise_pin`).  Names are
imported lazily so that :mod:`sim.model` can use the parameter set without an import cycle.
"""

from __future__ import annotations

import importlib

_EXPORTS = {
    "drop_test": "drop", "DropResult": "drop", "drop_initial_state": "drop",
    "static_equilibrium": "equilibrium", "Equilibrium": "equilibrium", "taxi": "equilibrium",
    "linearise_at_equilibrium": "equilibrium", "LinearisedGear": "equilibrium",
    "optimise_pin": "pin", "PinOptimum": "pin",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        return getattr(importlib.import_module(f"{__name__}.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
