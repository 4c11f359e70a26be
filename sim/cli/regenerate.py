"""`landing-gear regenerate [--check]`: rebuild generated/ from the derivation (runs `python -m derive`).

The derivation runs in a child process so that the runtime package never imports SymPy or derive.
"""

from __future__ import annotations

import sys

from .derive import call_child


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("regenerate", help="derive every model and rewrite generated/",
                       description="Derive every bundled model with SymPy and rewrite the CasADi modules "
                                   "and manifest in generated/ (same as `python -m derive`).")
    p.add_argument("--check", action="store_true",
                   help="write nothing; exit non-zero when generated/ differs from a fresh derivation")
    p.add_argument("--out", help="target folder (default: the installed generated/ package)")
    p.set_defaults(func=run)


def run(args) -> int:
    """Run the derivation in a child interpreter and return its exit status (:func:`~sim.cli.derive.call_child`)."""
    cmd = [sys.executable, "-m", "derive"] + (["--check"] if args.check else []) + \
        (["--out", args.out] if args.out else [])
    return call_child(cmd)
