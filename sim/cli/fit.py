"""`landing-gear fit`: identify gear parameters from drop-test records (docs/guide/identification.md)."""

from __future__ import annotations

import contextlib
import os
import re
import sys

from ..errors import InputError
from .common import (_same, add_json_option, add_model_option, add_param_file_option, add_set_option, parse_overrides,
                     print_json, print_table, resolve_model, streamed_outputs)


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("fit", help="identify gear parameters from drop-test records, with confidence intervals",
                       description="Weighted least squares of the oleo gear's outputs at the records' sample times "
                                   "(one parameter set over every record), IPOPT with the Gauss-Newton Hessian and "
                                   "exact derivatives through a fixed-step drop simulation; standard errors, 95-percent "
                                   "intervals, correlations and identifiability.  Each RECORD.csv has a time column and "
                                   "channels with units in the header; its test conditions are in RECORD.json beside it "
                                   "(or --sink-speed/--lift-ratio for one record).")
    p.add_argument("records", nargs="+", metavar="RECORD.csv", help="drop-test record(s): time histories with units")
    add_model_option(p, "nonlinear")
    p.add_argument("--params", required=True, metavar="NAMES",
                   help="parameters to fit, comma-separated, e.g. Cd,n,mu")
    p.add_argument("--sink-speed", type=float, default=None, help="sink speed v0 [m/s] of a single record "
                   "(instead of RECORD.json)")
    p.add_argument("--lift-ratio", type=float, default=None, help="wing lift / weight of a single record "
                   "(instead of RECORD.json)")
    p.add_argument("--noise", action="append", default=[], metavar="CHANNEL=SIGMA",
                   help="noise standard deviation of a channel, SI or with a unit (repeatable), e.g. --noise "
                        "stroke=0.5mm; channels not given are estimated from the residuals")
    p.add_argument("--bound", action="append", default=[], metavar="NAME=LO:HI",
                   help="bounds of a fitted parameter in SI units (repeatable; default its rule, e.g. > 0)")
    p.add_argument("--start", action="append", default=[], metavar="NAME=VALUE",
                   help="start of a fitted parameter in SI units (repeatable; default the gear's value)")
    p.add_argument("--step", type=float, default=None, help="RK4 step of the fitted drop simulation [s] "
                   "(default: the oleo step rule)")
    p.add_argument("--max-iter", type=int, default=None, help="IPOPT iterations per fit (default 100)")
    p.add_argument("--tol", type=float, default=None, help="IPOPT tolerance (default 1e-8)")
    add_set_option(p, "m2=250")
    add_json_option(p)
    p.add_argument("--plot", metavar="FILE", help="write a figure of the fitted and recorded histories and residuals")
    p.add_argument("--param-out", metavar="FILE.toml", help="write the fitted parameter set as a TOML parameter file "
                   "(read by simulate, drop, cases, montecarlo --param-file)")
    p.set_defaults(func=run)
    add_param_file_option(p)  # after func: the base gear from a parameter file


def _pairs(items, option: str) -> dict:
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name.strip() or not value.strip():
            raise InputError(f"{option} expects NAME=VALUE, got {item!r}")
        if name.strip() in out:
            raise InputError(f"{option} {name.strip()} is given twice; give it once")
        out[name.strip()] = value.strip()
    return out


def _number(option: str, name: str, text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise InputError(f"{option} {name}: expected a number in SI units, got {text!r}") from None


def noise_levels(items) -> dict:
    """``["stroke=0.5mm", "tyre_force=2e3"]`` → ``{"stroke": 5e-4, "tyre_force": 2000.0}`` [SI] (units by gearunits)."""
    from gearunits import UnitError, dimension_name, parse_unit

    from ..identification.records import CHANNELS

    out = {}
    for name, text in _pairs(items, "--noise").items():
        if name not in CHANNELS:
            raise InputError(f"--noise {name}: unknown channel; channels: {', '.join(CHANNELS)}")
        m = re.match(r"^([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*)$", text)
        if not m:
            raise InputError(f"--noise {name}: expected a number with an optional unit, got {text!r}")
        try:
            factor, dim = parse_unit(m.group(2))
        except UnitError as exc:
            raise InputError(f"--noise {name}: {exc}") from None
        if m.group(2) and dim != CHANNELS[name][0]:
            raise InputError(f"--noise {name}: expected {dimension_name(CHANNELS[name][0])}, found {dimension_name(dim)}")
        out[name] = float(m.group(1)) * factor
    return out


def _inputs(args):
    """Records, bounds, start and solver options from the command line (nothing is written before they all read)."""
    from ..identification.records import read_record
    from ..numerics.options import SolverOptions

    if len(args.records) > 1 and (args.sink_speed is not None or args.lift_ratio is not None):
        raise InputError("--sink-speed and --lift-ratio apply to a single record; give several records' conditions "
                         "in RECORD.json beside them")
    for path in args.records:
        for attr in ("plot", "param_out"):
            target = getattr(args, attr, None)
            if target and target != "-" and _same(target, path):
                raise InputError(f"--{attr.replace('_', '-')} {target} is also a record; it would be overwritten")
    records = [read_record(p, args.sink_speed, args.lift_ratio) for p in args.records]
    bounds = {}
    for name, text in _pairs(args.bound, "--bound").items():
        lo, sep, hi = text.partition(":")
        if not sep:
            raise InputError(f"--bound {name}: expected LO:HI, got {text!r}")
        bounds[name] = (_number("--bound", name, lo) if lo.strip() else -float("inf"),
                        _number("--bound", name, hi) if hi.strip() else float("inf"))
    start = {n: _number("--start", n, v) for n, v in _pairs(args.start, "--start").items()}
    solver = SolverOptions(**{k: v for k, v in (("max_iter", args.max_iter), ("tol", args.tol)) if v is not None})
    return records, bounds, start, solver


def _print(r) -> None:
    """The fit as text: estimates with intervals, residual statistics, correlation, warnings."""
    rows = []
    for name, value, se, ci, unit, what in r.table():
        spread = "" if se is None else f" ± {se:.3g} (95 %: {ci[0]:.6g} .. {ci[1]:.6g})"
        rows.append((name, f"{value:.6g}{spread}", f"[{unit}]  {what}"))
    print_table(rows, title=f"Fit of {r.model.alias} to {len(r.records)} record(s): {r.status}, IPOPT iterations "
                            f"{'+'.join(map(str, r.iterations))}, RK4 step {r.settings['step_s']:.3g} s")
    norm = r.rms_residual(normalised=True)
    print_table([(f"{k}: {c}", f"{v:.4g}", f"({100 * norm[k][c]:.3g} % of the recorded range)")
                 for k, chans in r.rms_residual().items() for c, v in chans.items()], title="RMS residual [SI]")
    u = r.uncertainty
    if u.correlation is not None and len(r.names) > 1:
        print("Correlation")
        print("  " + " ".join(f"{n:>9}" for n in ("", *r.names)))
        for n, row in zip(r.names, u.correlation):
            print("  " + f"{n:>9} " + " ".join(f"{v:9.4f}" for v in row))
    for text in (*r.warnings, *r.advice):
        print(f"  NOTE: {text}")


def run(args) -> int:
    """Execute the subcommand."""
    from ..identification import identify

    model = resolve_model(args)
    base = model.params(**parse_overrides(args.overrides))
    records, bounds, start, solver = _inputs(args)
    report_to = sys.stderr if streamed_outputs(args) else sys.stdout
    r = identify(model, records, args.params, bounds=bounds, noise=noise_levels(args.noise), start=start, base=base,
                 step=args.step, solver=solver)
    if args.param_out:
        r.to_param_file(args.param_out, command=f"landing-gear fit {' '.join(os.path.basename(a) for a in args.records)} "
                                                f"--params {args.params}")
    if args.plot:
        from ..io.figures import save

        save(r.plot(), args.plot)
    if args.json:
        print_json(r.to_dict())
        return 0
    with contextlib.redirect_stdout(report_to):
        _print(r)
    return 0
