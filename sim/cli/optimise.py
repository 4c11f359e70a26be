"""`landing-gear optimise`: IPOPT optimisation of the active gear's PID gains (docs/guide/active.md).

``--model active`` (default; ``active_force_pid``) tunes the quarter gear's PID; ``--model
pitch_active`` (or a user aircraft in ``--dir`` with PID gears) tunes the nose and main gear
controllers together (:func:`sim.active.aircraft_pid.optimise_aircraft_pid`)."""

from __future__ import annotations

from .common import add_dir_option, add_json_option, print_json, print_table, resolve_model


def register(sub) -> None:
    """Add the subcommand."""
    from ..active.optimise import OBJECTIVES

    p = sub.add_parser("optimise", help="optimise the PID gains with IPOPT (exact derivatives)",
                       description="optimise_pid(): 0.10 m bump, 10 s, servo jack, from the ZN gains.")
    p.add_argument("--objective", default="ise", choices=list(OBJECTIVES))
    p.add_argument("--feedback", default="body_displacement")
    p.add_argument("--stroke-limit", type=float, default=0.15, help="peak stroke bound [m]")
    p.add_argument("--model", metavar="MODEL",
                   help="a quarter gear with a PID (active = active_servo_pid, active_force_pid) or an aircraft "
                   "with PID gears (pitch_active: every gear's gains together); default active (with --drop: "
                   "nonlinear)")
    p.add_argument("--bump-height", type=float, default=0.10, help="1-cosine bump height [m] (default 0.10)")
    add_dir_option(p)
    p.add_argument("--station", metavar="NAME", help="aircraft: minimise the vertical acceleration at this "
                   "fuselage station (e.g. cockpit) instead of the CG heave acceleration")
    add_json_option(p)
    p.set_defaults(func=run)


def run(args) -> int:
    """Execute the subcommand."""
    from ..active.optimise import optimise_pid
    from ..runway import Bump

    args.model = args.model or "active"
    model = resolve_model(args)
    aircraft = model.kind == "aircraft"
    r = optimise_pid(model, args.feedback, objective=args.objective, stroke_limit=args.stroke_limit,
                     runway=Bump(height=args.bump_height), station=args.station)
    keys = tuple(k.lower() for k in r.values) + ("objective",) if aircraft else \
        ("kp", "ki", "kd", "objective", "objective_zn", "objective_passive")
    d = r.to_dict()
    if args.json:
        print_json(d)
        return 0
    rows = [(k, d[k], "") for k in keys]
    rows += [(f"objective_{k}", v, "") for k, v in r.objective_reference.items() if aircraft]
    rows += [(k, d[k], "") for k in ("status", "iterations", "wall_time_s")]
    print_table(rows, title=f"optimise_pid ({args.objective}, {model.alias})")
    return 0
