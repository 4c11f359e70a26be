"""`landing-gear bound`: the H2 / LQ bound of the servo jack on a random runway (sim.active.bound)."""

from __future__ import annotations

from .common import add_json_option, add_model_option, add_set_option, parse_overrides, print_json, print_table


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("bound", help="H2 bound of the servo jack: the best stationary Wk RMS any controller reaches",
                       description="LQR (full state: the bound) and LQG (the model's sensors with their noise "
                                   "densities) of the linearised servo-jack gear on an ISO 8608 random runway, at a "
                                   "spool budget sigma(xv) (the Lagrangian of min E[aw^2] s.t. E[xv^2] <= budget^2: "
                                   "no causal controller at that sigma(xv) does better); the passive gear and the "
                                   "frontier of sigma(xv) against Wk RMS (docs/guide/active.md).")
    add_model_option(p, "active")
    p.add_argument("--roughness", default="C", help="ISO 8608 class A-H or Gd(n0) in m^3 (default %(default)s)")
    p.add_argument("--speed", type=float, default=55.0, help="ground speed [m/s] (default %(default)s)")
    p.add_argument("--rms-spool", type=float, default=None, metavar="M",
                   help="spool budget sigma(xv) [m] (default xv_max/3: 3 sigma = the travel)")
    p.add_argument("--sensors", default=None, metavar="A,B",
                   help="the LQG's measured signals, comma-separated (default every sensor of the model)")
    p.add_argument("--jack-weight", type=float, default=None, metavar="QD",
                   help="weight q_d of the jack extension in the cost [1/s^4] (default sim.active.bound.JACK_WEIGHT)")
    p.add_argument("--command-weight", type=float, default=None, metavar="RU",
                   help="regularisation rho_u of the command in the cost [1/s^4] (default "
                        "sim.active.bound.COMMAND_WEIGHT)")
    add_set_option(p, "sn_ba=5e-4")
    add_json_option(p)
    p.set_defaults(func=run)


def _roughness(text: str):
    try:
        return float(text)
    except ValueError:
        return text


def run(args) -> int:
    """Execute the subcommand."""
    from ..active.bound import COMMAND_WEIGHT, JACK_WEIGHT, BoundOptions, h2_bound
    from .common import resolve_model

    options = BoundOptions(jack_weight=JACK_WEIGHT if args.jack_weight is None else args.jack_weight,
                           command_weight=COMMAND_WEIGHT if args.command_weight is None else args.command_weight,
                           params=parse_overrides(args.overrides))
    b = h2_bound(resolve_model(args), _roughness(args.roughness), args.speed, args.rms_spool, args.sensors,
                 options=options)
    if args.json:
        print_json(b.as_dict())
        return 0
    rows = [("passive_wk_rms", b.passive_wk_rms, "m/s^2"), ("lqr_wk_rms (the bound)", b.lqr_wk_rms, "m/s^2"),
            ("lqg_wk_rms", b.lqg_wk_rms, "m/s^2"),
            ("improvement_over_passive", 100 * b.improvement_over_passive, "% (LQR)"),
            ("lqg_improvement_over_passive", 100 * b.lqg_improvement_over_passive, "%"),
            ("rms_spool (budget)", b.rms_spool_m, f"m (xv_max {b.xv_max_m:g} m)"),
            ("rms_command (LQR)", b.rms_command_m, "m"), ("rms_command (LQG)", b.lqg_rms_command_m, "m"),
            ("lqr_jack_rms", b.lqr_jack_rms_m, "m"), ("spool_weight lambda (LQR)", b.spool_weight, "1/s^4"),
            ("spool_weight lambda (LQG)", b.lqg_spool_weight, "1/s^4"), ("command_weight", b.command_weight, "1/s^4"),
            ("jack_weight", b.jack_weight, "1/s^4")]
    print_table(rows, title=f"H2 bound, {b.model}, roughness {b.roughness} at {b.speed:g} m/s; LQG sensors: "
                            f"{', '.join(b.sensors)}")
    print("  frontier (LQR):")
    print(f"    {'sigma_xv [m]':>14}  {'3 sigma/xv_max':>14}  {'Wk RMS [m/s^2]':>14}")
    for s, w in b.frontier:
        print(f"    {s:>14.4e}  {3 * s / b.xv_max_m:>14.3f}  {w:>14.5f}")
    return 0
