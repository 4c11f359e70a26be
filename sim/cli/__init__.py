"""The `landing-gear` command line: one module per subcommand, each with ``register(subparsers)``."""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import warnings

from ..errors import LandingGearError
from . import simulate_runway  # noqa: F401  (adds --runway-class/--seed/--profile to simulate)
from . import simulate_active  # noqa: F401  (adds --kp/--ki/--kd/--feedback to simulate)
from . import simulate_aircraft  # noqa: F401  (runway per gear for pitch/full; after simulate_runway)
from . import simulate_nonlinear  # noqa: F401  (nonlinear gear starts from static equilibrium; after the runway)

#: subcommand modules in help order; each defines register(subparsers) -> None and sets
#: ``func(args) -> int`` on its parser with ``set_defaults(func=...)``.
COMMANDS = ["regenerate", "derive", "simulate", "study", "report", "montecarlo", "tune", "optimise", "drop", "cases",
            "size", "modes"]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand registered."""
    ap = argparse.ArgumentParser(
        prog="landing-gear",
        description="Landing-gear dynamics: derive, simulate, study, tune and optimise quarter-aircraft "
                    "landing-gear models (SymPy derivation -> generated CasADi code).")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"{__name__}.{name}").register(sub)
    importlib.import_module(f"{__name__}.optimise_drop").extend(sub)  # `optimise --drop` (metering pin)
    return ap


def main(argv=None) -> int:
    """Console-script entry point; returns the exit status (0 ok, 1 failure, 2 usage error)."""
    ap = build_parser()
    args = ap.parse_args(argv)
    plain = warnings.formatwarning
    warnings.formatwarning = lambda message, category, *rest, **kw: (
        f"landing-gear {args.command}: warning: {message}\n")
    try:
        return _run(args)
    finally:
        warnings.formatwarning = plain


def _run(args) -> int:
    try:
        return int(args.func(args) or 0)
    except LandingGearError as exc:
        print(f"landing-gear {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"landing-gear {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # the reader closed the pipe (``... --csv - | head -1``): stop quietly, and keep Python's
        # final flush of stdout from raising again at exit
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
