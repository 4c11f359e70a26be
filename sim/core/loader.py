"""Load generated model modules, refusing any whose content disagrees with the manifest.

Only bytes whose sha256 was checked against the manifest are executed: a module is compiled from
the verified bytes and run into a fresh module object (never imported from disk, so no stale or
edited ``.pyc`` can run in its place).  The bundled folder ``generated/`` is located without
importing it, and its ``__init__.py`` is covered by the manifest too.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import sys
import types
from functools import lru_cache
from pathlib import Path

from ..errors import GeneratedCodeError

REGENERATE = "run `landing-gear regenerate` (or `python -m derive`) to rebuild generated/"
#: generated-module format this runtime reads (derive/export.py FORMAT)
FORMAT = 3


def generated_dir() -> Path:
    """The folder of the bundled ``generated`` package (found without executing its ``__init__``).

    Raises
    ------
    GeneratedCodeError
        If the package is not installed.
    """
    spec = importlib.util.find_spec("generated")
    if spec is None or not spec.submodule_search_locations:
        raise GeneratedCodeError(f"the generated/ package is missing; {REGENERATE}")
    return Path(list(spec.submodule_search_locations)[0])


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _checked(man, where: str, how: str) -> dict:
    if not isinstance(man, dict) or not isinstance(man.get("models"), dict):
        raise GeneratedCodeError(f"{where} is not a model manifest (no 'models' table); {how}")
    if man.get("format") != FORMAT:
        raise GeneratedCodeError(f"{where} has exporter format {man.get('format')!r}, this runtime reads format "
                                 f"{FORMAT}; {how}")
    for name, entry in man["models"].items():
        if not isinstance(entry, dict) or not all(isinstance(entry.get(k), str) for k in ("module", "sha256")):
            raise GeneratedCodeError(f"{where}: entry {name!r} lacks its module file or sha256; {how}")
        if Path(entry["module"]).name != entry["module"] or not entry["module"].endswith(".py"):
            raise GeneratedCodeError(f"{where}: entry {name!r} names module {entry['module']!r}, expected a .py "
                                     f"file in the same folder; {how}")
    return man


def _read_manifest(path: Path, how: str) -> dict:
    try:
        man = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise GeneratedCodeError(f"{path} is missing or unreadable ({exc}); {how}") from exc
    return _checked(man, str(path), how)


@lru_cache(maxsize=1)
def manifest() -> dict:
    """The parsed, checked ``generated/manifest.json`` (its ``__init__.py`` verified too).

    Returns
    -------
    dict
        ``{"format", "derivation_sha256", "tools", "package_init_sha256", "models": {name: {...}}}``.

    Raises
    ------
    GeneratedCodeError
        If the manifest is missing, unreadable or of another format, or ``__init__.py`` differs.
    """
    root = generated_dir()
    man = _read_manifest(root / "manifest.json", REGENERATE)
    try:
        init = (root / "__init__.py").read_bytes()
    except OSError as exc:
        raise GeneratedCodeError(f"generated/__init__.py is missing ({exc}); {REGENERATE}") from exc
    if _sha256(init) != man.get("package_init_sha256"):
        raise GeneratedCodeError(f"generated/__init__.py does not match its manifest entry: it was edited by hand "
                                 f"or is stale; {REGENERATE}")
    return man


def folder_manifest(directory) -> dict:
    """The parsed, checked ``manifest.json`` of a folder written by ``landing-gear derive``.

    Parameters
    ----------
    directory : path-like

    Returns
    -------
    dict

    Raises
    ------
    GeneratedCodeError
        Missing, unreadable or of another format (the message names the file).
    """
    how = f"derive the model again with `landing-gear derive FILE --out {directory}`"
    return _read_manifest(Path(directory) / "manifest.json", how)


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
        root, man, where, how = generated_dir(), manifest(), "generated", REGENERATE
    else:
        root = Path(directory)
        man, where = folder_manifest(root), str(root)
        how = f"derive the model again with `landing-gear derive FILE --out {directory}`"
    models = man["models"]
    if name not in models:
        raise GeneratedCodeError(f"no generated model {name!r} in {where}/; available: {', '.join(models)}; {how}")
    entry = models[name]
    try:
        data = (root / entry["module"]).read_bytes()
    except OSError as exc:
        raise GeneratedCodeError(f"{where}/{entry['module']} is missing or unreadable ({exc}); {how}") from exc
    found = _sha256(data)
    if found != entry["sha256"]:
        raise GeneratedCodeError(
            f"{where}/{entry['module']} does not match its manifest entry (sha256 {found[:12]}..., "
            f"expected {entry['sha256'][:12]}...): it was edited by hand or is stale; {how}")
    if f"# derivation-sha256: {man['derivation_sha256']}".encode() not in data:
        raise GeneratedCodeError(f"{where}/{entry['module']} was derived from other sources than the "
                                 f"manifest records; {how}")
    return data


def _execute(key: str, data: bytes, filename: str):
    """Run verified module source ``data`` into a new module registered as ``key``."""
    if key not in sys.modules:
        module = types.ModuleType(key)
        module.__file__ = filename
        exec(compile(data, filename, "exec"), module.__dict__)  # verified generated code only
        sys.modules[key] = module
    return sys.modules[key]


@lru_cache(maxsize=None)
def load_module(name: str):
    """The bundled generated module ``name``, executed from the bytes :func:`verify_module` accepted.

    Parameters
    ----------
    name : str
        Generated model name, e.g. ``"quarter_passive"``.

    Returns
    -------
    module
        Registered as ``generated.<name>``.

    Raises
    ------
    GeneratedCodeError
        Unknown model, missing file, or content/hash mismatch (stale or hand-edited).
    """
    data = verify_module(name)
    return _execute(f"generated.{name}", data, str(generated_dir() / f"{name}.py"))


def load_module_from(name: str, directory):
    """Model ``name`` from a folder with its own manifest (``landing-gear derive``).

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
    path = Path(directory).resolve()
    data = verify_module(name, path)
    return _execute(f"generated_user.{name}_{_sha256(data)[:12]}", data, str(path / f"{name}.py"))
