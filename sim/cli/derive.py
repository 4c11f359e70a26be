"""`landing-gear derive FILE.toml [--out DIR]`: derive a user aircraft description into DIR.

The derivation runs in a child interpreter (``python -m derive.user``) so that the runtime never
imports SymPy or derive; load the result with ``sim.Model(name, directory=DIR)``.
"""

from __future__ import annotations

import subprocess
import sys


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("derive", help="derive a user aircraft description (TOML) into a folder",
                       description="Validate an aircraft description (TOML: body, gears with strut, unsprung mass "
                                   "and tyre, stations; numbers in SI or with units), derive its equations with "
                                   "the free-body assembler and write the CasADi module and a manifest into DIR.")
    p.add_argument("file", metavar="FILE.toml", help="aircraft description")
    p.add_argument("--out", default="generated_user", help="target folder (default: %(default)s)")
    p.set_defaults(func=run)


def run(args) -> int:
    """Run the derivation in a child interpreter and return its exit status."""
    return subprocess.call([sys.executable, "-m", "derive.user", args.file, "--out", args.out])
