"""`landing-gear export`: a model as an FMI 2.0 FMU for other simulation tools (docs/guide/interop.md)."""

from __future__ import annotations

import os

from ..errors import InputError
from .common import add_dir_option, add_set_option, parse_overrides, resolve_model
from .tables import add_table_options, table_overrides


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("export", help="write a model as an FMI 2.0 FMU (Model Exchange or Co-Simulation)",
                       description="Write MODEL as an FMI 2.0 FMU: modelDescription.xml, the binary compiled with the "
                                   "C compiler found ($CC, else cc, gcc or clang) and sources/ to build it elsewhere. "
                                   "Model Exchange: the tool's solver integrates the states (derivatives and the "
                                   "Jacobian from CasADi's C code). Co-Simulation: the runtime's fixed-step RK4 inside, "
                                   "ceil(H |lambda|max / 0.05) steps per communication step H; inputs held over a step "
                                   "(linear where the master sets their derivatives). The parameters' start values "
                                   "are the model's defaults, or --set / --pin / --tyre-curve.")
    p.add_argument("model", metavar="MODEL", help="model name or alias (a user model with --dir)")
    p.add_argument("--fmu", required=True, metavar="FILE.fmu", help="the FMU file to write")
    p.add_argument("--kind", choices=("me", "cs"), default="me",
                   help="me: Model Exchange, cs: Co-Simulation (default: %(default)s)")
    add_dir_option(p)
    add_set_option(p, "k1=4e5")
    add_table_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    """Execute the subcommand."""
    from ..export.fmu import KINDS, export_fmu

    for option in ("pin", "tyre_curve"):  # the common path check knows --csv, --plot, --out, not --fmu
        given = getattr(args, option, None)
        if given and os.path.realpath(given) == os.path.realpath(args.fmu):
            raise InputError(f"--fmu {args.fmu} is also the --{option.replace('_', '-')} input; it would be "
                             "overwritten: write the FMU to another path")
    m = resolve_model(args)
    overrides = table_overrides(args, parse_overrides(args.overrides))
    path = export_fmu(m, args.fmu, kind=args.kind, **overrides)
    print(f"wrote {path} ({KINDS[args.kind][1]} FMU of {m.alias!r}, FMI 2.0, {path.stat().st_size} bytes)")
    return 0
