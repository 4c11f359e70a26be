"""`landing-gear derive FILE [--out DIR]`: derive a user model description (aircraft TOML or Python) into DIR.

The derivation runs in a child interpreter (``python -m derive.user``) so that the runtime never
imports SymPy or derive; load the result with ``sim.Model(name, directory=DIR)``.
"""

from __future__ import annotations

import signal
import subprocess
import sys


def call_child(cmd: list) -> int:
    """Run ``cmd`` (a derivation child interpreter) and return its exit status.

    On Ctrl-C the child (same process group) gets the interrupt too, reports it and exits 130; this
    process waits for it instead of printing a second message or a traceback (after 5 s it passes
    the interrupt on, for an interrupt sent to this process only).
    """
    proc = subprocess.Popen(cmd)
    try:
        return proc.wait()
    except KeyboardInterrupt:
        try:
            return proc.wait(timeout=5)
        except (KeyboardInterrupt, subprocess.TimeoutExpired):
            proc.send_signal(signal.SIGINT)
            return proc.wait()


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("derive", help="derive a user model description (aircraft TOML or Python) into a folder",
                       description="Derive a model description into DIR: an aircraft TOML (body, gears with strut, unsprung mass "
                                   "and tyre, stations; numbers in SI or with units), derive its equations with "
                                   "the free-body assembler and write the CasADi module and a manifest into DIR.")
    p.add_argument("file", metavar="FILE", help="model description: an aircraft TOML file, or a Python file "
                   "defining description() (trusted code, run only in the derive child process)")
    p.add_argument("--out", default="generated_user", help="target folder (default: %(default)s)")
    p.set_defaults(func=run)


def run(args) -> int:
    """Run the derivation in a child interpreter and return its exit status (:func:`call_child`)."""
    return call_child([sys.executable, "-m", "derive.user", args.file, "--out", args.out])
