"""Load generated model modules, refusing any whose content disagrees with the manifest."""

from __future__ import annotations

import hashlib
import importlib
import json
from functools import lru_cache
from importlib import resources
from pathlib import Path

from .errors import GeneratedCodeError

REGENERATE = "run `landing-gear regenerate` (or `python -m derive`) to rebuild generated/"


@lru_cache(maxsize=1)
def manifest() -> dict:
    """The parsed ``generated/manifest.json``.

    Returns
    -------
    dict
        ``{"format", "derivation_sha256", "tools", "models": {name: {...}}}``.

    Raises
    ------
    GeneratedCodeError
        If the manifest is missing or unreadable.
    """
    try:
        text = resources.files("generated").joinpath("manifest.json").read_text()
        return _checked(json.loads(text), "generated/manifest.json", REGENERATE)
    except (FileNotFoundError, json.JSONDecodeError, ModuleNotFoundError) as exc:
        raise GeneratedCodeError(f"generated/manifest.json is missing or unreadable ({exc}); {REGENERATE}") from exc


#: generated-module format this runtime reads (derive/export.py FORMAT)
FORMAT = 2


def _checked(man: dict, where: str, how: str) -> dict:
    if not isinstance(man, dict) or not isinstance(man.get("models"), dict):
        raise GeneratedCodeError(f"{where} is not a model manifest (no 'models' table); {how}")
    if man.get("format") != FORMAT:
        raise GeneratedCodeError(f"{where} has exporter format {man.get('format')!r}, this runtime reads format "
                                 f"{FORMAT}; {how}")
    return man


def folder_manifest(directory) -> dict:
    """The parsed, checked ``manifest.json`` of a folder written by ``landing-gear derive``.

    Raises
    ------
    GeneratedCodeError
        Missing, unreadable or of another format (the message names the file).
    """
    path = Path(directory) / "manifest.json"
    how = f"derive the model again with `landing-gear derive FILE --out {directory}`"
    try:
        man = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise GeneratedCodeError(f"{path} is missing or unreadable ({exc}); {how}") from exc
    return _checked(man, str(path), how)


def available_models() -> list[str]:
    """Names of the generated models, in the order of the bundled catalogue."""
    models = manifest()["models"]
    return sorted(models, key=lambda n: (models[n].get("order", 0), n))


def verify_module(name: str, directory=None) -> bytes:
    """Check ``<directory>/<module>`` of model ``name`` against the manifest in ``directory``.

    Parameters
    ----------
    name : str
        Generated model name.
    directory : path-like, optional
        Folder holding ``manifest.json`` and the modules (default: the ``generated`` package).

    Returns
    -------
    bytes
        The verified module source.

    Raises
    ------
    GeneratedCodeError
        Unknown model, missing file, or content/hash mismatch (stale or hand-edited).
    """
    if directory is None:
        root, man = resources.files("generated"), manifest()
    else:
        root = Path(directory)
        man = folder_manifest(root)
    models = man["models"]
    if name not in models:
        raise GeneratedCodeError(f"no generated model {name!r}; available: {', '.join(models)}; {REGENERATE}")
    entry = models[name]
    try:
        data = root.joinpath(entry["module"]).read_bytes()
    except FileNotFoundError as exc:
        raise GeneratedCodeError(f"generated/{entry['module']} is missing; {REGENERATE}") from exc
    found = hashlib.sha256(data).hexdigest()
    if found != entry["sha256"]:
        raise GeneratedCodeError(
            f"generated/{entry['module']} does not match its manifest entry (sha256 {found[:12]}..., "
            f"expected {entry['sha256'][:12]}...): it was edited by hand or is stale; {REGENERATE}")
    if f"# derivation-sha256: {man['derivation_sha256']}".encode() not in data:
        raise GeneratedCodeError(f"generated/{entry['module']} was derived from other sources than the "
                                 f"manifest records; {REGENERATE}")
    return data


@lru_cache(maxsize=None)
def load_module(name: str):
    """Import ``generated.<name>`` after :func:`verify_module` has accepted it.

    Parameters
    ----------
    name : str
        Generated model name, e.g. ``"quarter_passive"``.

    Returns
    -------
    module

    Raises
    ------
    GeneratedCodeError
        Unknown model, missing file, or content/hash mismatch (stale or hand-edited).
    """
    verify_module(name)
    return importlib.import_module(f"generated.{name}")


def load_module_from(name: str, directory):
    """Import model ``name`` from a folder with its own manifest (``landing-gear derive``).

    The verified bytes are executed (never re-read from disk), as module
    ``generated_user.<name>_<sha12>``.

    Parameters
    ----------
    name : str
        Model name in ``<directory>/manifest.json``.
    directory : path-like
        Folder written by ``landing-gear derive`` (default ``./generated_user``).

    Returns
    -------
    module

    Raises
    ------
    GeneratedCodeError
        Unknown model, missing file, or content/hash mismatch.
    """
    import sys
    import types

    path = Path(directory).resolve()
    data = verify_module(name, path)
    key = f"generated_user.{name}_{hashlib.sha256(data).hexdigest()[:12]}"
    if key not in sys.modules:
        module = types.ModuleType(key)
        module.__file__ = str(path / f"{name}.py")
        exec(compile(data, module.__file__, "exec"), module.__dict__)  # verified generated code only
        sys.modules[key] = module
    return sys.modules[key]
