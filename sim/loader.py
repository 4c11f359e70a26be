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
        return json.loads(text)
    except (FileNotFoundError, json.JSONDecodeError, ModuleNotFoundError) as exc:
        raise GeneratedCodeError(f"generated/manifest.json is missing or unreadable ({exc}); {REGENERATE}") from exc


def available_models() -> list[str]:
    """Names of the generated models, in manifest order."""
    return list(manifest()["models"])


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
        try:
            man = json.loads((root / "manifest.json").read_text())
        except (FileNotFoundError, json.JSONDecodeError) as exc:
            raise GeneratedCodeError(f"{root}/manifest.json is missing or unreadable ({exc}); {REGENERATE}") from exc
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
