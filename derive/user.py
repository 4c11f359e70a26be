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
import runpy
import sys
import time
from pathlib import Path

from .aircraft import AircraftError, aircraft_description, load_aircraft
from .assemble import assemble
from .description import ModelDescription
from .export import FORMAT, derivation_hash, registry_entry, render_module, tool_versions, write_atomic

DEFAULT_OUT = Path("generated_user")


class DescriptionError(ValueError):
    """A user description file that cannot be derived (the message names the file)."""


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
    if path.suffix == ".toml":
        return aircraft_description(load_aircraft(path))
    if path.suffix != ".py":
        raise DescriptionError(f"{path}: expected a .toml aircraft or a .py model description")
    if not path.is_file():
        raise DescriptionError(f"{path}: no such file")
    try:
        namespace = runpy.run_path(str(path), run_name="landing_gear_user_description")
    except Exception as exc:  # the user's code: report what it raised, naming the file
        raise DescriptionError(f"{path}: running the description failed: {type(exc).__name__}: {exc}") from exc
    builder = namespace.get("description", namespace.get("DESCRIPTION"))
    desc = builder() if callable(builder) else builder
    if not isinstance(desc, ModelDescription):
        raise DescriptionError(f"{path}: expected a function description() returning a ModelDescription (or a "
                               f"DESCRIPTION), got {type(desc).__name__}")
    if not desc.name.isidentifier():
        raise DescriptionError(f"{path}: model name {desc.name!r} is not a Python identifier")
    return desc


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
    desc = load_description(path)
    model = assemble(desc)
    source_hash = derivation_hash()
    try:
        text = render_module(model, source_hash)
    except ValueError as exc:
        raise DescriptionError(f"{path}: {exc}") from exc
    out = Path(out)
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
    print(f"derived {name!r} into {args.out}/{name}.py in {time.perf_counter() - t0:.1f} s; load it with "
          f"sim.Model({name!r}, directory={args.out!r}) or `landing-gear simulate --dir {args.out} --model {name}`")
    return 0


if __name__ == "__main__":
    sys.exit(main())
