"""`landing-gear simulate`: one run over a runway input; metrics on screen or as JSON.

This module is the command; its option groups are the submodules, each adding its options and
hooks when :mod:`sim.cli` imports it: :mod:`~sim.cli.simulate.runway` (random runways and measured
profiles), :mod:`~sim.cli.simulate.active` (PID gains and feedback), :mod:`~sim.cli.simulate.aircraft`
(a runway per gear) and :mod:`~sim.cli.simulate.nonlinear` (the oleo gear's starting point).
"""

from __future__ import annotations

import contextlib
import sys

from ...runway import Bump
from ...simulation.simulate import simulate
from ...simulation.validity import bottoming_report
from ..common import (add_dir_option, add_json_option, add_set_option, help_models, vertical, parse_overrides, print_json,
                     print_table, resolve_model, streamed_outputs)
from ..common import add_param_file_option

#: the 1-cosine bump of the passive study: height [m], length [m], start [s]
BUMP_DEFAULTS = {"bump_height": 0.06, "bump_length": 44.0, "bump_start": 0.5}
#: extra option groups added by other capabilities: callables (parser) -> None
EXTENSIONS: list = []
#: hooks that turn parsed args into simulate() keyword arguments: callables (args, kwargs) -> None
ARGUMENT_HOOKS: list = []
#: hooks that add entries to the --json object: callables (result, out_dict) -> None
OUTPUT_HOOKS: list = []
#: hooks that return further sections for the text output: callables (result) -> [(title, rows)] where
#: rows are (name, value, unit) triples
TEXT_HOOKS: list = []


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("simulate", help="simulate one run and print its metrics",
                       description="Simulate a model over a 1-cosine runway bump (default: the passive study "
                                   "case, 0.06 m x 44 m at 55 m/s from 0.5 s, 5 s run, 1 ms grid).")
    p.add_argument("--model", default="passive", metavar="MODEL",
                   help=f"model to simulate: {help_models(vertical)}, or a model in --dir "
                        "(default: %(default)s)")
    add_dir_option(p)
    p.add_argument("--bump-height", type=float, help=f"bump height h [m] (default: {BUMP_DEFAULTS['bump_height']})")
    p.add_argument("--bump-length", type=float, help=f"bump length L [m] (default: {BUMP_DEFAULTS['bump_length']})")
    p.add_argument("--speed", type=float, default=55.0, help="ground speed V [m/s] (default: %(default)s)")
    p.add_argument("--bump-start", type=float, help="time the tyre reaches the bump [s] "
                   f"(default: {BUMP_DEFAULTS['bump_start']})")
    p.add_argument("--t-end", type=float, default=5.0, help="run length [s] (default: %(default)s)")
    p.add_argument("--dt", type=float, default=1e-3, help="output interval [s] (default: %(default)s)")
    p.add_argument("--method", choices=["rk4", "cvodes"], help="integrator (default: the model's own)")
    add_set_option(p)
    add_json_option(p)
    p.add_argument("--csv", metavar="FILE", help="write every time series to FILE")
    p.add_argument("--plot", metavar="FILE", help="write a PNG of body acceleration, displacement and stroke")
    for extend in EXTENSIONS:
        extend(p)
    p.set_defaults(func=run)
    add_param_file_option(p)  # after func: reads the file before run (the hooks' --set values include it)


def run(args) -> int:
    """Execute the subcommand."""
    bump = {k: BUMP_DEFAULTS[k] if getattr(args, k) is None else getattr(args, k) for k in BUMP_DEFAULTS}
    kwargs = {"runway": Bump(bump["bump_height"], bump["bump_length"], args.speed, bump["bump_start"]),
              "t_end": args.t_end, "dt": args.dt, "method": args.method}
    resolve_model(args)  # an unknown model fails before the hooks look at it
    for hook in ARGUMENT_HOOKS:
        hook(args, kwargs)
    # the text report goes to stderr while a --csv/--plot stream holds stdout
    report_to = sys.stderr if streamed_outputs(args) else sys.stdout
    result = simulate(resolve_model(args), **kwargs, **parse_overrides(args.overrides))
    metrics = result.metrics().to_dict()
    if args.csv:
        result.to_csv(args.csv)
    if args.plot:
        from ...io.figures import save

        save(result.plot(), args.plot)
    if args.json:
        out = {"model": result.model.alias, "metrics": metrics,
               "additional_metrics": result.extra_metrics().to_dict(),
               "parameters": result.params.as_dict(), "info": result.info}
        flag = bottoming_report(result)
        if flag is not None:          # a gear with a bottoming stroke s_max: flag a stroke beyond it
            out["bottoming"] = flag
        for hook in OUTPUT_HOOKS:
            hook(result, out)
        print_json(out)
        return 0
    units = {"body_mode_natural_frequency_rad_s": "rad/s", "body_mode_damping_ratio": "",
             "settling_time_s": "s", "peak_body_displacement_m": "m", "peak_body_acceleration_m_s2": "m/s^2",
             "peak_stroke_m": "m", "rms_body_acceleration_m_s2": "m/s^2"}
    with contextlib.redirect_stdout(report_to):
        print_table([(k, v, units.get(k, "")) for k, v in metrics.items()],
                    title=f"{result.model.module.TITLE}\n{kwargs['runway'].label()}, {args.t_end:g} s run")
        flag = bottoming_report(result)
        if flag is not None and flag["bottomed_out"]:
            print(f"  WARNING: the strut bottomed out (stroke > s_max) at t = {flag['bottoming_time_s']:.4f} s")
        for hook in TEXT_HOOKS:
            for title, rows in hook(result):
                print()
                print_table(rows, title=title)
    return 0
