"""`landing-gear optimise`: IPOPT optimisation of the active gear's PID gains (docs/guide/active.md).

``--model active`` (default; ``active_force_pid``) tunes the quarter gear's PID; ``--model
pitch_active`` (or a user aircraft in ``--dir`` with PID gears) tunes the nose and main gear
controllers together (:func:`sim.active.aircraft_pid.optimise_aircraft_pid`)."""

from __future__ import annotations

import argparse

from .common import add_dir_option, add_json_option, print_json, print_table, resolve_model

#: the PID options that have a value when not given (the parser leaves every PID option unset, so
#: that ``optimise --drop`` can refuse one given to it: :data:`PID_ONLY`)
PID_DEFAULTS = {"stability_margin": 0.1, "roughness": "C", "speed": None, "robust": None,
                "feedback": "body_displacement", "stroke_limit": 0.15, "bump_height": 0.10, "station": None}
#: every option of the PID optimisation only (argument attributes)
PID_ONLY = ("objective", "damping_floor", "settle_window", "command_headroom", *PID_DEFAULTS)


def register(sub) -> None:
    """Add the subcommand."""
    from ..active.optimise import PID_OBJECTIVES

    p = sub.add_parser("optimise", help="optimise the PID gains with IPOPT (exact derivatives)",
                       description="optimise_pid(): 0.10 m bump, 10 s, servo jack, from the ZN gains; Wk-weighted "
                       "comfort with every closed-loop mode damped (zeta >= 0.25) and settled within the run.")
    p.add_argument("--objective", default=argparse.SUPPRESS, choices=list(PID_OBJECTIVES),
                   help="wk: ISO 2631 Wk RMS on the bump (default); ise/rms/peak/weighted: z1'' on the bump; settling: "
                   "integral of t z1^2; h2: stationary Wk RMS on a random runway (--roughness, --speed); damping: the "
                   "largest reachable damping floor")
    p.add_argument("--damping-floor", type=_floor, default=argparse.SUPPRESS, metavar="ZETA",
                   help="every closed-loop mode damped with zeta >= ZETA (default 0.25; 'none': no floor; aircraft: "
                   "none)")
    p.add_argument("--stability-margin", type=float, default=argparse.SUPPRESS, metavar="SIGMA",
                   help="every closed-loop eigenvalue with Re <= -SIGMA [1/s] (default 0.1)")
    p.add_argument("--settle-window", type=_floor, default=argparse.SUPPRESS, metavar="S",
                   help="|z1| within 2 %% of its peak over the last S seconds of the run (default 2; 'none'; "
                   "aircraft: none)")
    p.add_argument("--command-headroom", type=float, default=argparse.SUPPRESS, metavar="X",
                   help="unsaturated PID command <= X times the valve travel (default 2; 1: never saturate; "
                   "aircraft: 1)")
    p.add_argument("--roughness", default=argparse.SUPPRESS,
                   help="ISO 8608 class of the h2 objective / robust set (default C)")
    p.add_argument("--speed", type=float, default=argparse.SUPPRESS,
                   help="ground speed of the h2 objective [m/s] (default the bump's, 55)")
    p.add_argument("--robust", choices=("worst", "mean"), default=argparse.SUPPRESS,
                   help="one set of gains over the default conditions (sprung "
                   "mass +-20 %%, 30 and 70 m/s, a 0.06 m bump, a random runway): minimise the worst or the mean "
                   "ratio to passive")
    p.add_argument("--feedback", default=argparse.SUPPRESS,
                   help="measured signal(s), comma-separated: the PID on the first, a static gain on each further "
                   "one (body_acceleration, body_velocity, body_displacement, stroke, stroke_velocity, "
                   "jack_displacement; default body_displacement)")
    p.add_argument("--gains", default=argparse.SUPPRESS, metavar="G1,G2",
                   help="the tuned gains, comma-separated (e.g. Kp,Kd,Ks_st: a static gain vector without integral "
                   "action); default Kp, Ki, Kd and a static gain per further signal")
    p.add_argument("--signed", action="store_true", default=argparse.SUPPRESS,
                   help="let Kp, Ki, Kd take either sign (static gains always may)")
    p.add_argument("--rms-spool", type=float, default=argparse.SUPPRESS, metavar="M",
                   help="h2 objective: spool budget, stationary RMS spool position <= M [m] (e.g. xv_max/3 = "
                   "0.000667)")
    p.add_argument("--stroke-limit", type=float, default=argparse.SUPPRESS, help="peak stroke bound [m]")
    p.add_argument("--model", metavar="MODEL",
                   help="a quarter gear with a PID (active = active_servo_pid, active_force_pid) or an aircraft "
                   "with PID gears (pitch_active: every gear's gains together); default active (with --drop: "
                   "nonlinear)")
    p.add_argument("--bump-height", type=float, default=argparse.SUPPRESS,
                   help="1-cosine bump height [m] (default 0.10)")
    add_dir_option(p)
    p.add_argument("--station", default=argparse.SUPPRESS, metavar="NAME",
                   help="aircraft: minimise the vertical acceleration at this fuselage station (e.g. cockpit) "
                   "instead of the CG heave acceleration")
    add_json_option(p)
    p.set_defaults(func=run)


def run(args) -> int:
    """Execute the subcommand."""
    from ..active.conditions import robust_conditions
    from ..active.figures import design_summary
    from ..active.optimise import OBJECTIVE_UNITS, optimise_pid
    from ..runway import Bump

    for name, value in PID_DEFAULTS.items():
        if not hasattr(args, name):
            setattr(args, name, value)
    args.model = args.model or "active"
    model = resolve_model(args)
    bump = Bump(height=args.bump_height)
    robust = {} if args.robust is None else {"conditions": robust_conditions(bump, roughness=args.roughness),
                                             "robust": args.robust}
    design = {k: getattr(args, k) for k in ("objective", "damping_floor", "settle_window", "command_headroom")
              if hasattr(args, k)}
    gains = None
    if hasattr(args, "gains") or hasattr(args, "signed"):
        from ..active.options import GainSpec

        names = tuple(g.strip() for g in args.gains.split(",")) if hasattr(args, "gains") else None
        gains = GainSpec(gains=names, signed=bool(getattr(args, "signed", False)))
    r = optimise_pid(model, args.feedback, stroke_limit=args.stroke_limit, runway=bump, station=args.station,
                     stability_margin=args.stability_margin, roughness=args.roughness, speed=args.speed, **design,
                     **robust, gains=gains, rms_spool=getattr(args, "rms_spool", None))
    d = r.to_dict()
    if args.json:
        print_json(d)
        return 0
    rows = [(k, v, "") for k, v in r.values.items()]
    rows += [("objective", r.objective, OBJECTIVE_UNITS.get(r.objective_name, ""))]
    rows += [(f"objective_{k}", v, "") for k, v in r.objective_reference.items() if v is not None]
    rows += [(k, d[k], "") for k in ("status", "iterations", "wall_time_s")]
    print_table(rows, title=f"optimise_pid ({r.objective_name}, {model.alias})")
    print(design_summary(r))
    return 0


def _floor(text: str):
    """A float, or None for 'none'."""
    return None if text.strip().lower() == "none" else float(text)
