"""Argument helpers shared by the subcommands: ``--set name=value``, ``--json`` output, ``--dir``."""

from __future__ import annotations

import json
import math
import os
import sys
from pathlib import Path

from ..errors import InputError, ParameterError


def add_set_option(parser, example: str = "k1=2e5") -> None:
    """Add the repeatable ``--set name=value`` parameter override option.

    Parameters
    ----------
    parser : argparse.ArgumentParser
    example : str
        The ``NAME=VALUE`` shown in the help (a parameter of the subcommand's model).
    """
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="NAME=VALUE",
                        help=f"override a model parameter in SI units (repeatable), e.g. --set {example}")


def add_json_option(parser) -> None:
    """Add ``--json`` (machine-readable output on stdout)."""
    parser.add_argument("--json", action="store_true", help="print a machine-readable JSON object")


def help_models(select=None) -> str:
    """The bundled model aliases for a help text, or why they cannot be listed.

    Help and ``landing-gear regenerate`` must work while ``generated/`` is broken, so a manifest
    that cannot be read gives a note instead of an error.

    Parameters
    ----------
    select : callable, optional
        ``select(entry) -> bool`` on registry entries (default: every model).

    Returns
    -------
    str
    """
    from ..errors import GeneratedCodeError
    from ..core.model import model_aliases

    try:
        return ", ".join(sorted(model_aliases(select=select)))
    except GeneratedCodeError:
        return "(the bundled models cannot be listed: generated/ is unreadable; run `landing-gear regenerate`)"


def vertical(entry: dict) -> bool:
    """True for a registry entry of a vertical model (a tyre on a runway profile), not a shimmy fork."""
    return entry["kind"] != "shimmy"


def add_dir_option(parser) -> None:
    """Add ``--dir DIR`` (a model folder written by ``landing-gear derive``)."""
    parser.add_argument("--dir", metavar="DIR", help="load --model from a folder written by `landing-gear derive` "
                                                     "(default: the bundled models)")


def add_model_option(parser, default: str) -> None:
    """Add ``--model NAME`` (default ``default``) and ``--dir DIR``."""
    parser.add_argument("--model", default=default, metavar="MODEL",
                        help="model name or alias (default: %(default)s; a user model with --dir)")
    add_dir_option(parser)


def resolve_model(args):
    """The :class:`~sim.core.model.Model` named by ``args.model`` (in ``args.dir`` when given).

    Parameters
    ----------
    args : argparse.Namespace
        With ``model`` and optionally ``dir``.

    Returns
    -------
    sim.core.model.Model

    Raises
    ------
    InputError
        Unknown bundled model (the message lists them), or a model the folder does not hold.
    """
    from ..core.model import Model, get_model

    if getattr(args, "dir", None):
        return Model(args.model, directory=args.dir)
    try:
        return get_model(args.model)
    except InputError as exc:
        raise InputError(f"{exc} (or a user model with --dir DIR)") from None


def parse_overrides(items) -> dict[str, float]:
    """``["k1=2e5", ...]`` → ``{"k1": 200000.0}``, on top of a ``--param-file``'s values.

    Parameters
    ----------
    items : list of str
        ``args.overrides``; after :func:`add_param_file_option` read a file, it also carries the
        file's values (``from_file``), which ``--set`` overrides.

    Returns
    -------
    dict of str to float (a table column: tuple of float)

    Raises
    ------
    ParameterError
        On a malformed item or a non-numeric value.
    """
    out: dict = dict(getattr(items, "from_file", {}))  # a --param-file's values; --set overrides them
    given: dict[str, str] = {}
    for item in items:
        name, sep, value = item.partition("=")
        name = name.strip()
        if not sep or not name:
            raise ParameterError(f"--set expects NAME=VALUE, got {item!r}")
        if name in given:
            raise ParameterError(f"--set {name} is given twice ({given[name]} and {value.strip()}); give it once")
        try:
            out[name] = float(value)
        except ValueError:
            raise ParameterError(f"--set {name} needs a number in SI units, got {value!r}") from None
        given[name] = value.strip()
    return out


class _WithFileValues(list):
    """The ``--set`` items of a command, carrying the values of its ``--param-file`` (``from_file``)."""

    from_file: dict = {}


def add_param_file_option(parser) -> None:
    """Add ``--param-file FILE``: start from the parameter set of a TOML parameter file.

    Call it after ``parser.set_defaults(func=run)``: the command then reads the file before it runs
    (:func:`load_param_file`), and every :func:`parse_overrides` of its ``--set`` items returns the
    file's values with ``--set`` on top.

    Parameters
    ----------
    parser : argparse.ArgumentParser
    """
    import functools

    parser.add_argument("--param-file", metavar="FILE",
                        help="start from the parameters of a TOML parameter file (SI units; written by "
                             "`landing-gear fit --param-out`); --set overrides its values")
    run = parser.get_default("func")

    @functools.wraps(run)
    def run_with_file(args):
        load_param_file(args)
        return run(args)

    parser.set_defaults(func=run_with_file)


def load_param_file(args) -> dict:
    """Read ``args.param_file`` (if given) for ``args.model`` and attach its values to ``args.overrides``.

    The file must be for ``--model``; a command whose ``--model`` defaults to None (``drop``,
    ``cases``: the model follows from other options) checks the values against the file's own
    model.

    Parameters
    ----------
    args : argparse.Namespace
        With ``param_file``, ``model`` (and ``dir``) and ``overrides``.

    Returns
    -------
    dict
        The file's values [SI] (empty without a file).

    Raises
    ------
    InputError
        The file cannot be read or is malformed, or it is for another model.
    ParameterError, UnknownParameterError
        A value outside its rule, or a name the model does not have.
    """
    from ..core.model import get_model, resolve
    from ..io.param_file import read_param_file

    path = getattr(args, "param_file", None)
    if path is None:
        return {}
    if getattr(args, "model", None) is None:  # a command that picks its model later (drop, cases): the file's
        pf = read_param_file(path)
        model = get_model(pf.model)
        pf = read_param_file(path, model.units)
    else:
        model = resolve_model(args)
        pf = read_param_file(path, model.units)
        try:
            name = resolve(pf.model, model.directory)
        except InputError:
            name = pf.model
        if name != model.name:
            raise InputError(f"--param-file {path} holds parameters of model {pf.model!r}, not of --model {args.model} "
                             f"({model.name})")
    model.params(**pf.values)  # every name known, every value within its rule
    items = _WithFileValues(args.overrides or [])
    items.from_file = dict(pf.values)
    args.overrides = items
    return pf.values


def _clean(obj):
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if hasattr(obj, "item") and callable(obj.item):
        return _clean(obj.item())
    return obj


def print_json(obj) -> None:
    """Print ``obj`` as JSON (non-finite floats become null)."""
    json.dump(_clean(obj), sys.stdout, indent=2)
    sys.stdout.write("\n")


def streamed_outputs(args) -> list[str]:
    """The ``--csv``/``--plot`` options that write to standard output (``-`` or ``/dev/stdout``).

    Raises
    ------
    InputError
        Two outputs (or one and ``--json``) would share standard output.
    """
    from ..io.atomic import stream_name

    on_stdout = [f"--{k}" for k in ("csv", "plot") if getattr(args, k, None) and stream_name(getattr(args, k)) == "stdout"]
    if getattr(args, "json", False):
        on_stdout.append("--json")
    if len(on_stdout) > 1:
        raise InputError(f"{' and '.join(on_stdout)} would both write to standard output; send one to a file")
    return [o for o in on_stdout if o != "--json"]


def print_table(rows, title: str = "") -> None:
    """Print ``(name, value, unit)`` rows aligned for a terminal."""
    if title:
        print(title)
    width = max((len(r[0]) for r in rows), default=0)
    for name, value, unit in rows:
        if value is None:  # a time that never came: the settling time, or e.g. no bottoming / lift-off
            v, unit = ("did not settle" if "settling" in name else "none"), ""
        else:
            v = f"{value:.6g}" if isinstance(value, float) else str(value)
        print(f"  {name:<{width}}  {v} {unit}".rstrip())


#: argument attributes that name files or folders the commands read, and those they write
INPUT_PATHS = ("file", "profile", "pin", "tyre_curve", "dir", "param_file")
OUTPUT_PATHS = ("csv", "plot", "pin_out", "out", "param_out")
#: commands whose ``--out`` is a folder they fill (checked before the work starts)
FOLDER_OUTPUTS = ("montecarlo", "study", "report")


def option_name(attr: str) -> str:
    """The command-line spelling of an argument attribute, for messages (``pin_out`` → ``--pin-out``).

    Parameters
    ----------
    attr : str
        An ``argparse`` destination; ``file`` is the positional ``FILE``, ``overrides`` is ``--set``.

    Returns
    -------
    str
    """
    return {"file": "FILE", "overrides": "--set"}.get(attr, f"--{attr.replace('_', '-')}")


def _same(a: str, b: str) -> bool:
    if os.path.realpath(a) == os.path.realpath(b):
        return True
    try:
        return os.path.samefile(a, b)
    except OSError:  # one of them does not exist yet
        return False


def check_paths(args) -> None:
    """Refuse, before any work, outputs that would overwrite an input or each other, a folder
    output that cannot be a folder, a ``--plot`` format matplotlib cannot write, and a table
    file given together with ``--set`` of the parameters it sets.

    Paths are compared resolved (``os.path.realpath``) and, where both exist, by inode
    (``os.path.samefile``); standard streams (``-``) are not paths.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.

    Raises
    ------
    InputError
        An output that is also an input or another output; a table file with ``--set`` of its columns.
    OutputError
        A folder output that is a file or lies under a file; an unknown figure format.
    """
    from ..io.atomic import stream_name
    from ..errors import OutputError

    def given(attrs):
        return [(a, os.fspath(getattr(args, a))) for a in attrs
                if isinstance(getattr(args, a, None), (str, os.PathLike)) and stream_name(getattr(args, a)) is None]

    inputs, outputs = given(INPUT_PATHS), given(OUTPUT_PATHS)
    for i, (attr, path) in enumerate(outputs):
        for other, source in inputs:
            if _same(path, source):
                raise InputError(f"{option_name(attr)} {path} is also the {option_name(other)} input; it would be "
                                 "overwritten: write the output to another path")
        for other, target in outputs[i + 1:]:
            if _same(path, target):
                raise InputError(f"{option_name(attr)} and {option_name(other)} are the same file {path}; give each "
                                 "output its own path")
    out = getattr(args, "out", None)
    if getattr(args, "command", None) in FOLDER_OUTPUTS and isinstance(out, str):
        for folder in (Path(out), *Path(out).parents):
            if os.path.lexists(folder) and not folder.is_dir():
                where = "it is" if folder == Path(out) else f"{folder} is"
                raise OutputError(f"cannot write into --out {out}: {where} a file, not a folder (left as it is); "
                                  "give a folder path")
    plot = getattr(args, "plot", None)
    if isinstance(plot, str):
        from ..io.figures import figure_format

        figure_format(plot)
    overrides = set()
    for item in getattr(args, "overrides", None) or []:
        overrides.add(item.partition("=")[0].strip())
    from .tables import TABLE_FILES

    for attr, (_, _, xname, yname, extra) in TABLE_FILES.items():
        clash = sorted(overrides & {xname, yname, *extra})
        if getattr(args, attr, None) is not None and clash:
            raise InputError(f"{option_name(attr)} sets {', '.join(clash)}; do not --set {clash[0]} too")
