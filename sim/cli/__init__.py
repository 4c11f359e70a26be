"""The `landing-gear` command line: one module per subcommand, each with ``register(subparsers)``.

The top layer: it changes when the command line does.  May import every other part of :mod:`sim`;
nothing imports it.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import warnings

from ..errors import LandingGearError, OutputError
from .simulate import runway  # noqa: F401  (adds --runway-class/--seed/--profile to simulate)
from .simulate import active  # noqa: F401  (adds --kp/--ki/--kd/--feedback to simulate)
from .simulate import aircraft  # noqa: F401  (runway per gear for pitch/full; after the runway options)
from .simulate import nonlinear  # noqa: F401  (nonlinear gear starts from static equilibrium; after the runway)

#: subcommand modules in help order; each defines register(subparsers) -> None and sets
#: ``func(args) -> int`` on its parser with ``set_defaults(func=...)``.
COMMANDS = ["regenerate", "derive", "simulate", "study", "report", "montecarlo", "tune", "optimise", "drop", "cases",
            "size", "modes", "bound", "shimmy", "export", "fit"]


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


class _GuardedStdout:
    """Standard output whose write errors (a full device: ``ENOSPC``) become one :class:`OutputError`.

    A closed pipe (``BrokenPipeError``) passes through unchanged: :func:`_run` stops quietly on it.
    """

    def __init__(self, stream, root=None):
        self._stream = stream
        self._root = self if root is None else root
        self.failed = False

    def _guard(self, method, *a):
        try:
            return method(*a)
        except BrokenPipeError:
            raise
        except OSError as exc:
            self._root.failed = True
            raise OutputError(f"cannot write standard output: {exc.strerror or exc}") from None

    def write(self, text):
        return self._guard(self._stream.write, text)

    def flush(self):
        return self._guard(self._stream.flush)

    @property
    def buffer(self):
        return _GuardedStdout(self._stream.buffer, self._root)

    def __getattr__(self, name):
        return getattr(self._stream, name)


def _silence_stdout(stream) -> None:
    """Point the process's standard output at /dev/null so the final flush at exit cannot raise again."""
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), stream.fileno())
    except (OSError, ValueError, AttributeError):  # not a real file descriptor (a test's writer)
        pass


def _run(args) -> int:
    from .common import check_paths

    real = sys.stdout
    guard = sys.stdout = _GuardedStdout(real)
    try:
        check_paths(args)  # before any work: outputs onto inputs, folder outputs onto files, figure formats
        status = int(args.func(args) or 0)
        sys.stdout.flush()  # a full device reports here, not at the interpreter's exit
        return status
    except LandingGearError as exc:
        print(f"landing-gear {args.command}: error: {exc}", file=sys.stderr)
        if guard.failed:
            _silence_stdout(real)
        return 1
    except KeyboardInterrupt:
        print(f"landing-gear {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # the reader closed the pipe (``... --csv - | head -1``): stop quietly, and keep Python's
        # final flush of stdout from raising again at exit
        _silence_stdout(real)
        return 0
    finally:
        sys.stdout = real


if __name__ == "__main__":
    sys.exit(main())
