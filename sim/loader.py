"""Load generated model modules, refusing any whose content disagrees with the manifest."""

from __future__ import annotations

import hashlib
import importlib
import json
from functools import lru_cache
from importlib import resources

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


@lru_cache(maxsize=None)
def load_module(name: str):
    """Import ``generated.<name>`` after checking its sha256 against the manifest.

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
    models = manifest()["models"]
    if name not in models:
        raise GeneratedCodeError(f"no generated model {name!r}; available: {', '.join(models)}")
    entry = models[name]
    path = resources.files("generated").joinpath(entry["module"])
    try:
        data = path.read_bytes()
    except FileNotFoundError as exc:
        raise GeneratedCodeError(f"generated/{entry['module']} is missing; {REGENERATE}") from exc
    found = hashlib.sha256(data).hexdigest()
    if found != entry["sha256"]:
        raise GeneratedCodeError(
            f"generated/{entry['module']} does not match its manifest entry (sha256 {found[:12]}…, "
            f"expected {entry['sha256'][:12]}…): it was edited by hand or is stale; {REGENERATE}")
    module = importlib.import_module(f"generated.{name}")
    if module.DERIVATION_SHA256 != manifest()["derivation_sha256"]:
        raise GeneratedCodeError(f"generated/{entry['module']} was derived from other sources than the "
                                 f"manifest records; {REGENERATE}")
    return module
