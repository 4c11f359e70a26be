"""`landing-gear modes`: modes of a multi-gear aircraft model (heave, pitch, roll, wheel hop)."""

from __future__ import annotations

from .common import add_json_option, add_set_option, parse_overrides, print_json


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("modes", help="modes of an aircraft model (frequencies, damping ratios)",
                       description="Eigen-analysis of the linear aircraft model at rest: every mode classified "
                                   "by its eigenvector (heave, pitch, roll, wheel hop), with natural frequency "
                                   "and damping ratio (SPEC §5); static gear loads from the moment balance.")
    p.add_argument("--model", default="pitch", help="pitch, full, or a model in --dir (default: %(default)s)")
    p.add_argument("--dir", metavar="DIR", help="load the model from a folder written by `landing-gear derive`")
    add_set_option(p)
    add_json_option(p)
    p.set_defaults(func=run)


def run(args) -> int:
    """Execute the subcommand."""
    from ..aircraft import aircraft_modes, static_gear_loads
    from ..model import Model
    from ..simulate import get_model

    model = Model(args.model, directory=args.dir) if args.dir else get_model(args.model)
    params = model.params(**parse_overrides(args.overrides))
    modes = aircraft_modes(model, params)
    loads = static_gear_loads(params)
    if args.json:
        print_json({"model": model.alias, "modes": [m.to_dict() for m in modes],
                    "static_gear_loads_n": loads, "parameters": params.as_dict()})
        return 0
    print(model.module.TITLE)
    print(f"  {'mode':<26s} {'f_n [Hz]':>9s} {'w_n [rad/s]':>12s} {'zeta [-]':>9s}")
    for m in modes:
        z = "first order" if m.damping_ratio is None else f"{m.damping_ratio:9.4f}"
        print(f"  {m.name:<26s} {m.frequency_hz:9.4f} {m.natural_frequency:12.4f} {z}"
              + ("  (overdamped)" if not m.oscillatory and m.damping_ratio else ""))
    print("  static gear loads: " + ", ".join(f"{g} {v:.1f} N ({v / 9.81:.1f} kg)" for g, v in loads.items()))
    return 0
