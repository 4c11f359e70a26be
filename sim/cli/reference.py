"""The CLI reference in Markdown, generated from ``--help`` (kept in the README by a test).

``python -m sim.cli.reference`` prints it; ``python -m sim.cli.reference --write README.md``
replaces the block between the ``<!-- cli-reference:start -->`` and ``:end`` markers.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

START, END = "<!-- cli-reference:start -->", "<!-- cli-reference:end -->"


def reference() -> str:
    """Markdown with ``landing-gear --help`` and each subcommand's ``--help``, 100 columns wide."""
    import os

    os.environ["COLUMNS"] = "100"
    from . import build_parser

    ap = build_parser()
    sub = next(a for a in ap._actions if isinstance(a, argparse._SubParsersAction))
    parts = ["```text", ap.format_help().rstrip(), "```", ""]
    for name, parser in sub.choices.items():
        parts += [f"#### `landing-gear {name}`", "", "```text", parser.format_help().rstrip(), "```", ""]
    return "\n".join(parts)


def replace_block(text: str, block: str) -> str:
    """``text`` with the reference block between the markers replaced by ``block``."""
    head, _, rest = text.partition(START)
    _, _, tail = rest.partition(END)
    return f"{head}{START}\n{block}\n{END}{tail}"


def main(argv=None) -> int:
    """Print the reference, or write it into a Markdown file between the markers."""
    ap = argparse.ArgumentParser(prog="python -m sim.cli.reference")
    ap.add_argument("--write", metavar="FILE", help="replace the marked block in FILE")
    args = ap.parse_args(argv)
    block = reference()
    if args.write:
        path = Path(args.write)
        path.write_text(replace_block(path.read_text(), block))
    else:
        sys.stdout.write(block + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
