"""`landing-gear optimise`: IPOPT optimisation of the active gear's PID gains (SPEC §6)."""

from __future__ import annotations

from .common import add_json_option, print_json, print_table


def register(sub) -> None:
    """Add the subcommand."""
    from ..active.optimise import OBJECTIVES

    p = sub.add_parser("optimise", help="optimise the PID gains with IPOPT (exact derivatives)",
                       description="optimise_pid(): 0.10 m bump, 10 s, servo jack, from the ZN gains.")
    p.add_argument("--objective", default="ise", choices=list(OBJECTIVES))
    p.add_argument("--actuator", default="servo", choices=["servo", "force"])
    p.add_argument("--feedback", default="body_displacement")
    p.add_argument("--stroke-limit", type=float, default=0.15, help="peak stroke bound [m]")
    add_json_option(p)
    p.set_defaults(func=run)


def run(args) -> int:
    """Execute the subcommand."""
    from ..active.optimise import optimise_pid

    r = optimise_pid(args.actuator, args.feedback, objective=args.objective, stroke_limit=args.stroke_limit)
    d = r.to_dict()
    if args.json:
        print_json(d)
        return 0
    keys = ("kp", "ki", "kd", "objective", "objective_zn", "objective_passive", "status", "iterations", "wall_time_s")
    print_table([(k, d[k], "") for k in keys], title=f"optimise_pid ({args.objective})")
    return 0
