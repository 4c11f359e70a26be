"""Parameter files: a model's parameter set as TOML, in SI units, with where the values came from.

A parameter file names its model, holds parameter values and says how they were obtained::

    [parameter_file]
    format = 1
    model = "quarter_nonlinear"

    [parameters]
    Cd = 0.6123          # [1] orifice discharge coefficient
    n = "1.12"           # a string "<number> <unit>" is converted by gearunits (pint)
    pin_s = [0.0, 0.2, 0.4]
    pin_a = [0.0, 5e-05, 0.0001]

    [provenance]
    written_by = "landing-gear fit"
    ...

A value is a number (SI), a string ``"<number> <unit>"`` (converted to the parameter's SI unit
by :mod:`gearunits`, the one unit handling; a unit of another dimension is refused) or, for a
table column, a list of numbers (SI).  ``[provenance]`` is free-form (tables, strings, numbers,
lists) and is returned as read.  Files are read with a size bound (:mod:`sim.io.textfile`) and
parsed by :mod:`tomllib` (never evaluated); they are written atomically (:mod:`sim.io.atomic`).

Read by ``--param-file FILE`` of ``simulate``, ``drop``, ``cases`` and ``montecarlo``; written by
``landing-gear fit --param-out FILE`` (:meth:`sim.identification.result.FitResult.to_param_file`).
This module checks the file's form and units; the caller validates the values against the
model (:meth:`sim.core.model.Model.params`).
"""

from __future__ import annotations

import json
import math
import os
import re
import tomllib
from dataclasses import dataclass, field

from ..errors import InputError
from .textfile import read_bounded_text

#: largest parameter file read [bytes]: a parameter set with a few tables is a few kB
MAX_PARAM_FILE_BYTES = 1_000_000
#: the format version written (and the only one read)
FORMAT = 1
_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


@dataclass(frozen=True)
class ParameterFile:
    """A parameter file as read.

    Attributes
    ----------
    model : str
        The model the values belong to (a name or alias of the registry).
    values : dict of str to float or tuple of float
        Parameter name → value [SI] (a tuple for a table column).
    provenance : dict
        The ``[provenance]`` table as read (empty if absent).
    path : str
        The file read.
    """

    model: str
    values: dict
    provenance: dict = field(default_factory=dict)
    path: str = ""


def _si_value(name: str, value, unit: str | None, where: str):
    """One parameter value [SI] from a number, a ``"<number> <unit>"`` string or a list of numbers."""
    from gearunits import UnitError, dimension_name, parse_unit

    if isinstance(value, bool):
        raise InputError(f"{where}: {name} must be a number in SI units, got {value!r}")
    if isinstance(value, (int, float)):
        v = float(value)
        if not math.isfinite(v):
            raise InputError(f"{where}: {name} must be finite, got {value!r}")
        return v
    if isinstance(value, list):
        return tuple(_si_value(f"{name}[{k}]", v, unit, where) for k, v in enumerate(value))
    if isinstance(value, str):
        m = re.match(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$", value)
        if not m:
            raise InputError(f"{where}: {name} = {value!r} is not a number or '<number> <unit>'")
        try:
            factor, dim = parse_unit(m.group(2))
            if unit is not None:
                si_factor, si_dim = parse_unit(unit)
                if dim != si_dim:
                    raise InputError(f"{where}: {name} = {value!r}: expected {dimension_name(si_dim)} "
                                     f"({unit}), found {dimension_name(dim)}")
                factor /= si_factor
        except UnitError as exc:
            raise InputError(f"{where}: {name}: {exc}") from None
        return float(m.group(1)) * factor
    raise InputError(f"{where}: {name} must be a number, a '<number> <unit>' string or a list of numbers, "
                     f"got {type(value).__name__}")


def read_param_file(path, units: dict | None = None) -> ParameterFile:
    """Read a parameter file (see the module docstring for the format).

    Parameters
    ----------
    path : path-like
        A TOML file of at most :data:`MAX_PARAM_FILE_BYTES` bytes.
    units : dict of str to str, optional
        SI unit of each parameter (``Model.units``): a ``"<number> <unit>"`` value is converted to
        it and a unit of another dimension refused.  Without it such a string is converted to SI
        base units unchecked.

    Returns
    -------
    ParameterFile

    Raises
    ------
    InputError
        The file cannot be read or is too large, is not TOML, lacks ``[parameter_file]`` with
        ``model`` or ``[parameters]``, has another format version, or a value that is not a
        number, a list of numbers or a quantity with a unit of the parameter's dimension.
    """
    name = os.fspath(path)
    text = read_bounded_text(name, "parameter file", MAX_PARAM_FILE_BYTES)
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{name}: not a TOML parameter file ({exc})") from None
    head = doc.get("parameter_file")
    if not isinstance(head, dict) or not isinstance(head.get("model"), str):
        raise InputError(f"{name}: a parameter file needs a [parameter_file] table with model = \"<model name>\"")
    if head.get("format", FORMAT) != FORMAT:
        raise InputError(f"{name}: parameter file format {head.get('format')!r} is not supported (this version "
                         f"reads format {FORMAT})")
    params = doc.get("parameters")
    if not isinstance(params, dict) or not params:
        raise InputError(f"{name}: a parameter file needs a non-empty [parameters] table (name = value in SI units)")
    unknown = sorted(set(doc) - {"parameter_file", "parameters", "provenance"})
    if unknown:
        raise InputError(f"{name}: unknown table(s) {', '.join(unknown)}; a parameter file holds [parameter_file], "
                         "[parameters] and [provenance]")
    values = {k: _si_value(k, v, (units or {}).get(k), name) for k, v in params.items()}
    provenance = doc.get("provenance", {})
    if not isinstance(provenance, dict):
        raise InputError(f"{name}: provenance must be a table")
    return ParameterFile(head["model"], values, provenance, name)


def _key(k: str) -> str:
    return k if _BARE_KEY.match(k) else json.dumps(k)


def _toml_value(v) -> str:
    """A TOML value: bool, int, float (repr: round-trips), str (a JSON string is a TOML basic string), list."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            return "nan" if v != v else ("inf" if v > 0 else "-inf")
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if hasattr(v, "item"):  # a NumPy scalar
        return _toml_value(v.item())
    raise TypeError(f"cannot write {type(v).__name__} to a TOML parameter file")


def _table(lines: list, name: str, table: dict, comments: dict | None = None) -> None:
    """Append ``[name]`` with its plain entries, then its sub-tables as ``[name.key]``."""
    subs = {k: v for k, v in table.items() if isinstance(v, dict)}
    if len(subs) < len(table) or not subs:  # a table of sub-tables only needs no header of its own
        lines.append(f"\n[{name}]")
    for k, v in table.items():
        if k in subs:
            continue
        note = (comments or {}).get(k)
        lines.append(f"{_key(k)} = {_toml_value(v)}" + (f"  # {note}" if note else ""))
    for k, v in subs.items():
        _table(lines, f"{name}.{_key(k)}", v)


def param_file_text(model: str, values: dict, provenance: dict | None = None, units: dict | None = None,
                    descriptions: dict | None = None) -> str:
    """The TOML text of a parameter file.

    Parameters
    ----------
    model : str
        Model name.
    values : dict of str to float or sequence of float
        Parameter values [SI].
    provenance : dict, optional
        Where the values came from (nested dicts of str, numbers, bools and lists).
    units, descriptions : dict of str to str, optional
        Per parameter, written as a comment after its value.

    Returns
    -------
    str
    """
    lines = ["# landing-gear parameter file: values in SI units (read with --param-file FILE)",
             "", "[parameter_file]", f"format = {FORMAT}", f"model = {_toml_value(model)}"]
    notes = {k: " ".join(p for p in (f"[{(units or {}).get(k)}]" if (units or {}).get(k) else "",
                                     (descriptions or {}).get(k, "")) if p) for k in values}
    _table(lines, "parameters", {k: (list(v) if isinstance(v, (list, tuple)) else float(v)) for k, v in values.items()},
           notes)
    if provenance:
        _table(lines, "provenance", provenance)
    return "\n".join(lines) + "\n"


def write_param_file(path, model: str, values: dict, provenance: dict | None = None, units: dict | None = None,
                     descriptions: dict | None = None):
    """Write a parameter file atomically (:func:`param_file_text`).

    Parameters
    ----------
    path : path-like
        Target file, or ``"-"`` for standard output; a link, device, FIFO or directory there is
        refused (:mod:`sim.io.atomic`).
    model, values, provenance, units, descriptions
        As :func:`param_file_text`.

    Returns
    -------
    pathlib.Path or None
        The file written (None for a stream).
    """
    from .atomic import write_text

    return write_text(path, param_file_text(model, values, provenance, units, descriptions))
