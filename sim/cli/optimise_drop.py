"""`landing-gear optimise --drop`: metering-pin optimisation (docs/guide/drop.md), grafted onto `optimise`.

``sim/cli/optimise.py`` (PID optimisation) is another team's module without an extension hook,
so :func:`extend` adds the ``--drop`` option to its parser after registration and dispatches to
:func:`run` when it is given.
"""

from __future__ import annotations

from .common import add_set_option, option_name, parse_overrides, print_json, print_table, resolve_model
from .tables import add_table_options, table_overrides


def extend(sub) -> None:
    """Add ``--drop`` (and its options) to the registered ``optimise`` subparser, if present."""
    p = sub.choices.get("optimise")
    if p is None:
        return
    g = p.add_argument_group("metering-pin optimisation (--drop)")
    g.add_argument("--drop", action="store_true",
                   help="optimise the metering-pin orifice profile for the drop test instead of PID gains")
    g.add_argument("--sink-speed", type=float, default=None, help="drop-test sink speed [m/s] (default 3.05)")
    g.add_argument("--pin-stroke-limit", type=float, default=None, help="--drop: max stroke / s_max (default 0.95)")
    g.add_argument("--cases", action="store_true",
                   help="--drop: one pin for the CS-25 landing cases (limit landing, limit take-off, reserve energy): "
                        "minimise the worst load factor with a 5 %% stroke margin at the limit cases and no bottoming "
                        "at reserve energy (see `landing-gear cases`)")
    g.add_argument("--pin-knots", type=int, default=None,
                   help="--drop: number of pin-table knots, uniform over [0, s_max] (default: the base gear's table)")
    g.add_argument("--pin-out", metavar="FILE.csv",
                   help="--drop: write the optimised pin as CSV 'stroke [m], pin area [m^2]' (read by drop --pin)")
    add_table_options(g)
    if "--set" not in p._option_string_actions:
        add_set_option(p)
    other = p.get_default("func")

    def dispatch(args):
        check_mode(args)
        return run(args) if args.drop else other(args)

    p.set_defaults(func=dispatch)


#: the options of the pin optimisation only (argument attributes)
DROP_ONLY = ("sink_speed", "pin_stroke_limit", "cases", "pin_knots", "pin_out", "pin", "tyre_curve", "overrides")


def check_mode(args) -> None:
    """Refuse an option of the other optimisation: a pin option without ``--drop``, a PID option with it.

    Raises
    ------
    InputError
        Naming the option, which would otherwise be ignored.
    """
    from ..errors import InputError
    from .optimise import PID_ONLY

    if args.drop:
        given = [option_name(a) for a in PID_ONLY if hasattr(args, a)]
        if given:
            raise InputError(f"{', '.join(given)} belong{'s' if len(given) == 1 else ''} to the PID optimisation, "
                             "not to --drop (the metering-pin optimisation); leave "
                             f"{'it' if len(given) == 1 else 'them'} out or drop --drop")
    else:
        given = [option_name(a) for a in DROP_ONLY if getattr(args, a, None) not in (None, False, [])]
        if given:
            raise InputError(f"{', '.join(given)} appl{'ies' if len(given) == 1 else 'y'} only with --drop (the "
                             "metering-pin optimisation); add --drop or leave "
                             f"{'it' if len(given) == 1 else 'them'} out")


def run(args) -> int:
    """Run the pin optimisation and print baseline vs optimised figures."""
    from ..oleo.pin import optimise_pin

    overrides = table_overrides(args, parse_overrides(getattr(args, "overrides", []) or []))
    args.model = args.model or "nonlinear"
    model = resolve_model(args)
    r = optimise_pin(model, sink_speed=args.sink_speed, stroke_limit=args.pin_stroke_limit, knots=args.pin_knots,
                     cases="cs25" if args.cases else None, **overrides)
    s = r.summary()
    if args.pin_out:
        from ..core.tables import write_table_csv

        write_table_csv(args.pin_out, r.params.pin_s, r.params.pin_a, ("stroke [m]", "pin area [m^2]"))
    if getattr(args, "json", False):
        print_json(s)
        return 0
    rows = [(k, s["baseline"][k], s["optimised"][k]) for k in
            ("peak_strut_force_n", "max_stroke_m", "strut_efficiency", "load_factor")]
    st = r.settings
    print(f"Metering-pin optimisation: IPOPT {r.status}, {r.iterations} iterations, {r.solve_time_s:.1f} s in IPOPT, "
          f"{r.wall_time_s:.1f} s in total (compiled NLP library: {st['library_cache']}"
          + (f", compiled in {st['compile_time_s']:.1f} s" if st["library_cache"] == "miss" else "") + ")")
    print_table([(f"{k} (baseline -> optimised)", f"{b:.6g} -> {o:.6g}", "") for k, b, o in rows],
                title=f"case {r.cases_after.results[0].case.name}" if r.cases_after is not None else "")
    if r.cases_after is not None:
        from .cases import print_case_changes

        print_case_changes(r.cases_before, r.cases_after, "landing cases")
    print_table([(f"stroke {a * 1e3:6.1f} mm", f"{v * 1e6:.1f}", "mm^2") for a, v in zip(r.strokes, r.areas)],
                title="net orifice area profile")
    if args.pin_out:
        extra = "" if r.params.Ao == r.baseline.params.Ao else f" --set Ao={r.params.Ao!r}"
        print(f"optimised pin written to {args.pin_out}; re-run it with: landing-gear drop --pin {args.pin_out}{extra}")
    return 0
