"""Derive user model descriptions (TOML aircraft or Python files) into their own folder and manifest.

``python -m derive.user FILE [--out DIR]`` (run by ``landing-gear derive``) builds the
description, assembles it with the one free-body assembler, renders the module with the same
exporter as the bundled models (:func:`derive.export.render_module`) and writes ``DIR/<name>.py``
and ``DIR/manifest.json`` (same format as ``generated/manifest.json``, plus the source file and
its sha256), atomically.  Models already in the manifest are kept, so several descriptions can
share a folder.

Two kinds of file:

- ``*.toml``: an aircraft description (:func:`derive.aircraft.load_aircraft`);
- ``*.py``: trusted Python code, like a setup script, run only in this derive process (never by
  the runtime).  It builds a :class:`~derive.description.ModelDescription` from the elements of
  ``derive`` — and may define new element classes — and exposes it as a function
  ``description()`` returning it (or a module-level ``DESCRIPTION``).  Every parameter it
  introduces declares its default, unit, rule and source (:func:`derive.symbols.param`).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import keyword
import re
import runpy
import sys
import time
import traceback
from pathlib import Path

from .aircraft import AircraftError, aircraft_description, load_aircraft
from .assemble import assemble
from .description import ModelDescription
from .export import FORMAT, derivation_hash, registry_entry, render_module, tool_versions, write_atomic
from .symbols import check_declared

DEFAULT_OUT = Path("generated_user")
#: a model name the generated module and its CasADi functions (``<name>``, ``<name>_jacobians``,
#: ``<name>_mck``) can carry: ASCII letter first, then letters and digits, single underscores between
MODEL_NAME = re.compile(r"[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)*")


class DescriptionError(ValueError):
    """A user description file that cannot be derived (the message names the file)."""


def check_model_name(name, where: str) -> None:
    """Raise DescriptionError unless ``name`` is a valid model (module and CasADi function) name.

    Parameters
    ----------
    name : str
        The description's model name.
    where : str
        The file, for the message.
    """
    if not isinstance(name, str) or not MODEL_NAME.fullmatch(name) or keyword.iskeyword(name):
        raise DescriptionError(f"{where}: model name {name!r} is not valid: a model name starts with an ASCII "
                               "letter, then ASCII letters, digits and single underscores, not ending in '_', "
                               "and is no Python keyword (it names the module and its CasADi functions)")


def check_out_dir(out) -> Path:
    """The output folder ``out``, refused (nothing written) if it or a parent exists and is no folder.

    Parameters
    ----------
    out : path-like

    Returns
    -------
    pathlib.Path

    Raises
    ------
    DescriptionError
        ``out`` is an existing file (or other non-folder), or lies under one.
    """
    out = Path(out)
    for p in (out, *out.parents):
        if p.exists() or p.is_symlink():
            if not p.is_dir():
                what = "is an existing file" if p == out else f"lies under {p}, which is no folder"
                raise DescriptionError(f"--out {out} {what}: expected a folder (nothing was written)")
            break
    return out


def _user_frames(path: Path, exc: BaseException) -> list:
    target = path.resolve()
    out = []
    for f in traceback.extract_tb(exc.__traceback__):
        try:
            if Path(f.filename).resolve() == target:
                out.append(f)
        except (OSError, ValueError):
            continue
    return out


def _failure(path: Path, exc: BaseException, doing: str) -> DescriptionError:
    """The one-line error of an exception in the user's code: the file, line and function it was raised
    in (the user's own frames only, innermost last), then what it raised."""
    if isinstance(exc, SystemExit):
        return DescriptionError(f"{path}: the description exited (sys.exit({exc.code!r})) while {doing}, "
                                "before returning a model (nothing was written)")
    frames = _user_frames(path, exc)
    what = f"{type(exc).__name__}: {exc}"
    if not frames:
        return DescriptionError(f"{path}: {doing} failed: {what}")
    last = frames[-1]
    calls = "".join(f"; called from line {f.lineno}, in {f.name}" for f in reversed(frames[:-1]))
    return DescriptionError(f"{path}, line {last.lineno}, in {last.name}: {what} ({doing}{calls})")


def load_description(path) -> ModelDescription:
    """The model description in ``path`` (``.toml`` aircraft or ``.py`` description).

    Parameters
    ----------
    path : path-like

    Returns
    -------
    ModelDescription

    Raises
    ------
    AircraftError
        Invalid aircraft TOML.
    DescriptionError
        A Python file that fails to run or defines no description; an unknown file type.
    """
    path = Path(path)
    if path.suffix not in (".toml", ".py"):
        raise DescriptionError(f"{path}: expected a .toml aircraft or a .py model description")
    if path.is_dir():
        raise DescriptionError(f"{path} is a folder: expected a .toml aircraft or a .py model description file")
    if not path.is_file():
        raise DescriptionError(f"{path}: no such file" if not path.exists() else
                               f"{path} is no regular file: expected a description file")
    try:
        path.read_bytes().decode("utf-8")
    except OSError as exc:
        raise DescriptionError(f"{path}: cannot read the description: {exc.strerror or exc}") from None
    except UnicodeDecodeError as exc:
        raise DescriptionError(f"{path}: not a text description (invalid UTF-8 at byte {exc.start})") from None
    if path.suffix == ".toml":
        desc = aircraft_description(load_aircraft(path))
        check_model_name(desc.name, str(path))
        return desc
    builder = None
    try:
        namespace = runpy.run_path(str(path), run_name="landing_gear_user_description")
        builder = namespace.get("description", namespace.get("DESCRIPTION"))
        desc = builder() if callable(builder) else builder
    except (Exception, SystemExit) as exc:  # the user's code: report what it raised, in its own frames
        raise _failure(path, exc, "calling description()" if callable(builder) else
                       "running the description") from None
    if not isinstance(desc, ModelDescription):
        raise DescriptionError(f"{path}: expected a function description() returning a ModelDescription (or a "
                               f"DESCRIPTION), got {type(desc).__name__}")
    check_model_name(desc.name, str(path))
    return desc


def _assemble(desc: ModelDescription, path: Path):
    """Check the defaults, assemble and check the dimensions; errors in the user's element code name its
    frames, the tool's refusals the file."""
    for q in (*desc.parameters(), *desc.tables()):
        try:
            check_declared(q)
        except ValueError as exc:
            raise DescriptionError(f"{path}: {exc}") from None
    try:
        return assemble(desc)
    except (Exception, SystemExit) as exc:
        if isinstance(exc, SystemExit) or _user_frames(path, exc):
            raise _failure(path, exc, "assembling the description") from None
        if isinstance(exc, ValueError):
            raise DescriptionError(f"{path}: {exc}") from None
        raise


def _existing(man_path: Path, source_hash: str) -> dict:
    """Models already in the folder's manifest (none if it was derived by other derive sources)."""
    if not man_path.is_file():
        return {}
    try:
        old = json.loads(man_path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise DescriptionError(f"{man_path} is not a readable manifest ({exc}); remove it or choose another --out "
                               "folder (nothing was written)") from exc
    if not isinstance(old, dict) or not isinstance(old.get("models", {}), dict):
        raise DescriptionError(f"{man_path} is not a model manifest; remove it or choose another --out folder")
    if old.get("derivation_sha256") != source_hash or old.get("format") != FORMAT:
        return {}
    return old.get("models", {})


def derive_file(path, out=DEFAULT_OUT) -> str:
    """Derive the model described in ``path`` into ``out``.

    Parameters
    ----------
    path : path-like
        Aircraft TOML (:func:`derive.aircraft.load_aircraft`) or Python description file.
    out : path-like
        Target folder (created); default ``./generated_user``.

    Returns
    -------
    str
        The model name (module ``out/<name>.py``).

    Raises
    ------
    AircraftError, DescriptionError
        Invalid description (nothing is written).
    """
    out = check_out_dir(out)
    desc = load_description(path)
    model = _assemble(desc, Path(path))
    source_hash = derivation_hash()
    try:
        text = render_module(model, source_hash)
    except ValueError as exc:
        raise DescriptionError(f"{path}: {exc}") from None
    out.mkdir(parents=True, exist_ok=True)
    man_path = out / "manifest.json"
    models = _existing(man_path, source_hash)
    order = models.get(model.name, {}).get("order", len(models))
    models[model.name] = {
        "module": f"{model.name}.py",
        "sha256": hashlib.sha256(text.encode()).hexdigest(),
        **registry_entry(model),
        "order": order,
        "source": str(Path(path).resolve()),
        "source_sha256": hashlib.sha256(Path(path).read_bytes()).hexdigest(),
    }
    manifest = {"format": FORMAT, "derivation_sha256": source_hash, "tools": tool_versions(), "models": models}
    write_atomic(out / f"{model.name}.py", text)
    write_atomic(man_path, json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return model.name


def main(argv=None) -> int:
    """Command-line entry point; returns the exit status (1 on an invalid description)."""
    ap = argparse.ArgumentParser(prog="python -m derive.user",
                                 description="Derive a model description (aircraft TOML or Python file) into DIR.")
    ap.add_argument("file", help="model description: aircraft TOML or a Python file defining description()")
    ap.add_argument("--out", default=str(DEFAULT_OUT), help="target folder (default: %(default)s)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    try:
        name = derive_file(args.file, args.out)
    except (AircraftError, DescriptionError) as exc:
        print(f"landing-gear derive: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("landing-gear derive: interrupted", file=sys.stderr)
        return 130
    print(f"derived {name!r} into {args.out}/{name}.py in {time.perf_counter() - t0:.1f} s; load it with "
          f"sim.Model({name!r}, directory={args.out!r}) or `landing-gear simulate --dir {args.out} --model {name}`")
    return 0


if __name__ == "__main__":
    sys.exit(main())
