"""Derive user aircraft descriptions (TOML) into their own folder with their own manifest.

``python -m derive.user FILE.toml [--out DIR]`` (run by ``landing-gear derive``) validates the
description, assembles it with the one free-body assembler, renders the module with the same
exporter as the bundled models (:func:`derive.export.render_module`) and writes ``DIR/<name>.py``
and ``DIR/manifest.json`` (same format as ``generated/manifest.json``, plus the source file),
atomically.  Models already in the manifest are kept, so several descriptions can share a folder.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import tempfile
import time
from pathlib import Path

from .aircraft import AircraftError, aircraft_description, load_aircraft
from .assemble import assemble
from .export import FORMAT, derivation_hash, render_module, tool_versions

DEFAULT_OUT = Path("generated_user")


def _write(path: Path, text: str) -> None:
    with tempfile.NamedTemporaryFile("w", dir=path.parent, delete=False, suffix=".tmp") as fh:
        fh.write(text)
    Path(fh.name).replace(path)


def derive_file(path, out=DEFAULT_OUT) -> str:
    """Derive the aircraft in ``path`` into ``out``.

    Parameters
    ----------
    path : path-like
        Aircraft TOML description (:func:`derive.aircraft.load_aircraft`).
    out : path-like
        Target folder (created); default ``./generated_user``.

    Returns
    -------
    str
        The model name (module ``out/<name>.py``).

    Raises
    ------
    AircraftError
        Invalid description (nothing is written).
    """
    aircraft = load_aircraft(path)
    model = assemble(aircraft_description(aircraft))
    source_hash = derivation_hash()
    text = render_module(model, source_hash)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    man_path = out / "manifest.json"
    manifest = {"format": FORMAT, "derivation_sha256": source_hash, "tools": tool_versions(), "models": {}}
    if man_path.is_file():
        try:
            old = json.loads(man_path.read_text())
        except json.JSONDecodeError:
            old = {}
        if old.get("derivation_sha256") == source_hash:
            manifest["models"] = old.get("models", {})
    manifest["models"][model.name] = {
        "module": f"{model.name}.py",
        "sha256": hashlib.sha256(text.encode()).hexdigest(),
        "title": model.description.title,
        "linear": model.linear,
        "source": str(Path(path).resolve()),
    }
    _write(out / f"{model.name}.py", text)
    _write(man_path, json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return model.name


def main(argv=None) -> int:
    """Command-line entry point; returns the exit status (1 on an invalid description)."""
    ap = argparse.ArgumentParser(prog="python -m derive.user",
                                 description="Derive an aircraft TOML description into DIR.")
    ap.add_argument("file", help="aircraft description (TOML)")
    ap.add_argument("--out", default=str(DEFAULT_OUT), help="target folder (default: %(default)s)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    try:
        name = derive_file(args.file, args.out)
    except AircraftError as exc:
        print(f"landing-gear derive: error: {exc}", file=sys.stderr)
        return 1
    print(f"derived {name!r} into {args.out}/{name}.py in {time.perf_counter() - t0:.1f} s; load it with "
          f"sim.Model({name!r}, directory={args.out!r})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
