"""The CLI reference in Markdown, generated from ``--help`` (kept in the README by a test).

``python -m sim.cli.reference`` prints it; ``python -m sim.cli.reference --write README.md``
replaces the block between the ``<!-- cli-reference:start -->`` and ``:end`` markers.

The block is argparse's text, whose layout differs between Python versions (3.13 puts a long
subcommand name on a line of its own and writes ``-s, --long LONG``).  So it is checked against
the parser's own structure instead (:func:`stale_entries`): every command, option, metavar, choice,
description and help string of the live parser is in the block, whitespace aside, and the block
lists no option that the parser lacks.
"""

from __future__ import annotations

import argparse
import re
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


def _parsers() -> dict[str, argparse.ArgumentParser]:
    """The top-level parser under ``""`` and each subcommand's parser under its name."""
    from . import build_parser

    ap = build_parser()
    sub = next(a for a in ap._actions if isinstance(a, argparse._SubParsersAction))
    return {"": ap, **sub.choices}


def _squash(text: str) -> str:
    """``text`` without whitespace: argparse wraps help at spaces and after hyphens."""
    return re.sub(r"\s+", "", text)


def _expected(parser: argparse.ArgumentParser) -> list[str]:
    """The strings a reference of ``parser`` must show, independent of the help layout."""
    formatter = parser._get_formatter()
    items = [parser.description or ""]
    for action in parser._actions:
        items += list(action.option_strings)
        if isinstance(action, argparse._SubParsersAction):
            items += list(action.choices)
            items += [a.help or "" for a in action._choices_actions]
            continue
        if action.help and action.help is not argparse.SUPPRESS:
            items.append(formatter._expand_help(action))
        if action.option_strings and action.nargs != 0:
            items.append(formatter._metavar_formatter(action, action.dest.upper())(1)[0])
    return [i for i in items if i]


def sections(block: str) -> dict[str, str]:
    """The reference ``block`` split into the top-level help (key ``""``) and one text per subcommand."""
    parts = re.split(r"^#### `landing-gear (\S+)`$", block, flags=re.M)
    return {"": parts[0], **dict(zip(parts[1::2], parts[2::2]))}


def stale_entries(block: str) -> list[str]:
    """What the reference ``block`` misses or has in excess of the live parser; empty when in sync.

    Parameters
    ----------
    block : str
        The Markdown between the README's markers.

    Returns
    -------
    list of str
        One line per difference: a command without its section (or a section without its
        command), a string of the parser missing from its section, an option listed that the
        parser does not have.
    """
    parsers, found = _parsers(), sections(block)
    problems = [f"section without a command: {n}" for n in found.keys() - parsers.keys()]
    for name, parser in parsers.items():
        label = f"landing-gear {name}".strip()
        if name not in found:
            problems.append(f"{label}: no section")
            continue
        text = _squash(found[name])
        problems += [f"{label}: missing {item!r}" for item in _expected(parser) if _squash(item) not in text]
        options = {o for a in parser._actions for o in a.option_strings}
        listed = set(re.findall(r"^ {2}(-{1,2}[\w-]+)", found[name], flags=re.M))
        problems += [f"{label}: lists {o}, which the parser does not have" for o in sorted(listed - options)]
    return problems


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
