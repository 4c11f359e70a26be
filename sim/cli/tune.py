"""`landing-gear tune`: Ziegler–Nichols Ku, Tu and PID gains of the active gear (docs/theory/ziegler-nichols.md)."""

from __future__ import annotations

from .common import add_json_option, print_json, print_table


def register(sub) -> None:
    """Add the subcommand."""
    from ..core.traits import FEEDBACK_WEIGHTS
    from .common import help_models

    pid = help_models(lambda e: "pid" in e.get("traits", ()) and e["kind"] == "quarter")
    p = sub.add_parser("tune", help="Ziegler-Nichols tuning of the active gear's PID",
                       description="Ultimate gain/period of the linearised P-only loop, confirmed by simulation; "
                                   "P/PI/PID gains per seed Table 3.7.")
    p.add_argument("--feedback", default="body_displacement", choices=list(FEEDBACK_WEIGHTS))
    p.add_argument("--model", default="active", metavar="MODEL",
                   help=f"a quarter gear with a PID: {pid} (active = active_servo_pid, the servo jack; default "
                        "%(default)s)")
    p.add_argument("--no-confirm", action="store_true", help="skip the confirming simulations")
    add_json_option(p)
    p.set_defaults(func=run)


def run(args) -> int:
    """Execute the subcommand."""
    from ..active.ziegler_nichols import ziegler_nichols

    zn = ziegler_nichols(args.model, args.feedback, confirm=not args.no_confirm)
    if args.json:
        print_json(zn.to_dict())
        return 0
    rows = [("ultimate_gain", zn.ultimate_gain, ""), ("ultimate_period_s", zn.ultimate_period_s, "s"),
            ("kp", zn.kp, ""), ("ki", zn.ki, "1/s"), ("kd", zn.kd, "s")]
    rows += [(f"amplitude_ratio_10_periods_{k:g}Ku", v, "") for k, v in zn.confirmation.items()]
    print_table(rows, title=f"Ziegler-Nichols, {zn.model} ({zn.actuator} actuator), {args.feedback} feedback")
    return 0
