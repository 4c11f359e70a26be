"""Size, pin, check: a gear from its design inputs through the landing cases in one call.

:func:`design_gear` sizes the shock absorber by the textbook method
(:func:`~sim.oleo.sizing.size_shock_absorber`), optimises one metering pin for every landing
case (:func:`~sim.oleo.pin.optimise_pin` with ``cases``) and reports the cases of the sized gear
before and after the pin (:func:`~sim.oleo.cases.landing_cases`).
"""

from __future__ import annotations

from dataclasses import dataclass

from .drop import oleo_model
from .pin import PinOptimum, optimise_pin
from .sizing import SizedGear, size_shock_absorber


@dataclass(frozen=True)
class GearDesign:
    """Result of :func:`design_gear`.

    Attributes
    ----------
    sized : SizedGear
        The textbook sizing (its ``params``: a constant orifice).
    pin : PinOptimum
        The multi-case metering pin; ``pin.cases_before`` are the landing cases of the sized gear,
        ``pin.cases_after`` those of the gear with the pin.
    """

    sized: SizedGear
    pin: PinOptimum

    @property
    def params(self):
        """The designed gear: sized, with the optimised pin (ParameterGroup)."""
        return self.pin.params

    @property
    def passed(self) -> bool:
        """True when every landing case of the designed gear passes."""
        return self.pin.cases_after.passed

    def summary(self) -> dict:
        """Sizing, pin and the landing cases before and after it (JSON-ready)."""
        return {"sizing": self.sized.summary(), "pin": self.pin.summary(), "passed": self.passed}


def design_gear(model="nonlinear", mass_per_gear=None, sink_speed: float = 3.05, load_factor: float = 2.0,
                efficiency: float = 0.80, *, knots: int = 10, refine: bool = True, sizing: dict | None = None,
                cases="cs25", takeoff_mass: float | None = None, lift_ratio: float = 1.0, limits=None,
                max_iter: int = 300) -> GearDesign:
    """Size a gear, optimise one metering pin for every landing case, and check the cases.

    Parameters
    ----------
    model : str or Model
        The oleo quarter gear (default ``"nonlinear"``).
    mass_per_gear : float, optional
        Design landing mass per gear [kg] (default the model's m1, 8800 kg).
    sink_speed, load_factor, efficiency : float
        Sizing inputs: limit sink speed [m/s], target load factor [-], assumed efficiency [-].
    knots : int
        Metering-pin knots, uniform over the sized stroke (default 10).
    refine : bool
        Start the pin from the refined constant orifice (default True; ``size_shock_absorber``).
    sizing : dict, optional
        Further :func:`~sim.oleo.sizing.size_shock_absorber` options (``tyre``, ``static_pressure``,
        ``pressure_ratios``, ``stroke_margin``, ``base``).
    cases : "cs25" or sequence of LandingCase
        The landing cases (default the CS-25 set).
    takeoff_mass : float, optional
        Design take-off mass per gear [kg] (default :data:`sim.oleo.cases.TAKEOFF_MASS`).
    lift_ratio : float
        λ of the sizing and the cases (default 1).
    limits : CaseLimits, optional
        Pass/fail limits of the cases.
    max_iter : int
        IPOPT iteration limit of the pin.

    Returns
    -------
    GearDesign
    """
    m = oleo_model(model)  # resolved once: the sizing and the pin take the Model
    sized = size_shock_absorber(m, mass_per_gear, sink_speed, load_factor, efficiency, lift_ratio=lift_ratio,
                                refine=refine, **(sizing or {}))
    pin = optimise_pin(m, sized.params, cases=cases, takeoff_mass=takeoff_mass, lift_ratio=lift_ratio,
                       limits=limits, knots=knots, max_iter=max_iter)
    return GearDesign(sized, pin)
