"""`landing-gear modes`: modes of a multi-gear aircraft model (heave, pitch, roll, wheel hop).

A model on oleo gears is linearised at its solved static equilibrium
(:func:`sim.aircraft.equilibrium.linearise_aircraft`) at the lift ratio ``--lift-ratio`` (default 0:
the full weight on the gears, as ``simulate --model nonlinear``) or ``--set lam=...``; the JSON
object then carries ``"equilibrium"`` (per-gear stroke, tyre deflection, strut and tyre forces,
residuals).
"""

from __future__ import annotations

from ..errors import InputError
from .common import add_dir_option, add_json_option, add_set_option, parse_overrides, print_json, resolve_model


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("modes", help="modes of an aircraft model (frequencies, damping ratios)",
                       description="Eigen-analysis of the linear aircraft model at rest: every mode classified "
                                   "by its eigenvector (heave, pitch, roll, wheel hop), with natural frequency "
                                   "and damping ratio (docs/theory/metrics.md); static gear loads from the moment balance. "
                                   "A model on oleo gears is linearised at its solved static equilibrium.")
    p.add_argument("--model", default="pitch", help="pitch, full, or a model in --dir (default: %(default)s)")
    add_dir_option(p)
    p.add_argument("--lift-ratio", type=float, default=None,
                   help="oleo gears only: wing lift / weight lambda of the static equilibrium (default 0: full "
                        "weight on the gears; same as --set lam=...)")
    add_set_option(p)
    add_json_option(p)
    p.set_defaults(func=run)


def run(args) -> int:
    """Execute the subcommand."""
    from ..aircraft import aircraft_modes, static_gear_loads
    from ..aircraft.equilibrium import aircraft_equilibrium

    model = resolve_model(args)
    overrides = parse_overrides(args.overrides)
    oleo = bool(getattr(model.module, "EXTRA", {}).get("aircraft", {}).get("oleo"))
    if args.lift_ratio is not None and not oleo:
        raise InputError(f"--lift-ratio applies to aircraft models on oleo gears, not {model.alias!r} "
                         "(its gears are small-motion: it rests at x = 0)")
    if args.lift_ratio is not None and "lam" in overrides:
        raise InputError("give the lift ratio either as --lift-ratio or as --set lam=..., not both")
    if oleo and "lam" not in overrides:
        overrides["lam"] = 0.0 if args.lift_ratio is None else args.lift_ratio
    params = model.params(**overrides)
    modes = aircraft_modes(model, params)
    loads = static_gear_loads(params)
    eq = aircraft_equilibrium(model, params) if oleo else None
    if args.json:
        out = {"model": model.alias, "modes": [m.to_dict() for m in modes],
               "static_gear_loads_n": loads, "parameters": params.as_dict()}
        if eq is not None:
            out["equilibrium"] = eq.to_dict()
        print_json(out)
        return 0
    print(model.module.TITLE)
    if eq is not None:
        print(f"  linearised at the static equilibrium, lambda = {eq.lift_ratio:g}: "
              + ", ".join(f"{g} stroke {s:.4f} m" for g, s in eq.stroke.items()))
    print(f"  {'mode':<26s} {'f_n [Hz]':>9s} {'w_n [rad/s]':>12s} {'zeta [-]':>9s}")
    for m in modes:
        z = "first order" if m.damping_ratio is None else f"{m.damping_ratio:9.4f}"
        print(f"  {m.name:<26s} {m.frequency_hz:9.4f} {m.natural_frequency:12.4f} {z}"
              + ("  (overdamped)" if not m.oscillatory and m.damping_ratio else ""))
    print("  static gear loads: " + ", ".join(f"{g} {v:.1f} N ({v / 9.81:.1f} kg)" for g, v in loads.items()))
    return 0
