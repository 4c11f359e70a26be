"""Documentation stays true: README example runs, CLI reference in sync, public API documented."""

import importlib
import inspect
import pkgutil
import re
from pathlib import Path


import sim
from sim.cli.reference import END, START, reference, sections, stale_entries

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text()


def test_readme_shows_the_two_commands():
    assert "pip install -e . && landing-gear report" in README
    assert "pip install -e '.[test]' && pytest" in README


def test_ci_runs_the_readme_test_command():
    assert "pip install -e '.[test]' && pytest" in (ROOT / ".ci" / "run").read_text()


def test_readme_python_example_runs(tmp_path, monkeypatch):
    code = re.search(r"## Python in ten lines\n\n```python\n(.*?)```", README, re.S).group(1)
    assert len(code.strip().splitlines()) <= 10
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "README example", "exec"), {})  # our own README, not user input
    assert (tmp_path / "passive.csv").is_file() and (tmp_path / "study" / "table_3_3.md").is_file()


def _readme_block():
    return README.split(START, 1)[1].split(END, 1)[0].strip()


def test_cli_reference_in_readme_matches_the_parser():
    """Compared through the parser's structure, not argparse's layout (which changes between Pythons)."""
    stale = stale_entries(_readme_block())
    assert not stale, "README CLI reference is stale (python -m sim.cli.reference --write README.md): " + "; ".join(stale)


def test_live_reference_matches_the_parser_on_this_python():
    """The generator's own output passes the structural check on whatever interpreter runs it."""
    assert stale_entries(reference()) == []


def test_a_stale_readme_block_is_caught(monkeypatch):
    block = _readme_block()
    cut = block.replace("sink speed v0 [m/s] (default: 3.05)", "sink speed [m/s]")
    assert any("landing-gear drop: missing" in p for p in stale_entries(cut))
    extra = block.replace("  --json                print a machine-readable JSON object",
                          "  --json                print a machine-readable JSON object\n  --colour    paint it", 1)
    assert any("lists --colour" in p for p in stale_entries(extra))
    before, after = block.split("#### `landing-gear modes`")
    rest = after.find("#### `")  # the sections after it stay
    dropped = before + (after[rest:] if rest >= 0 else "")
    assert "modes" in sections(block) and stale_entries(dropped) == ["landing-gear modes: no section"]


def _public_callables():
    for info in pkgutil.walk_packages(sim.__path__, "sim."):
        if info.name.split(".")[-1].startswith("_"):
            continue
        mod = importlib.import_module(info.name)
        for name, obj in vars(mod).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != mod.__name__:
                continue
            if inspect.isfunction(obj):
                yield f"{mod.__name__}.{name}", obj
            elif inspect.isclass(obj):
                yield f"{mod.__name__}.{name}", obj
                for mname, meth in vars(obj).items():
                    if not mname.startswith("_") and inspect.isfunction(meth):
                        yield f"{mod.__name__}.{name}.{mname}", getattr(obj, mname)


def test_every_public_function_has_a_docstring():
    # inspect.getdoc follows the MRO, so an override documented in its base class counts
    missing = [name for name, obj in _public_callables() if not (inspect.getdoc(obj) or "").strip()]
    assert not missing, f"public functions without a docstring: {missing}"


def test_public_functions_with_arguments_document_them():
    """numpydoc: a module-level public function taking arguments has a Parameters section."""
    bad = []
    for name, obj in _public_callables():
        if inspect.isfunction(obj) and obj.__qualname__ == obj.__name__:
            params = [p for p in inspect.signature(obj).parameters if p not in ("self", "cls", "args", "ctx")]
            if params and "Parameters" not in (obj.__doc__ or "") and not name.startswith("sim.cli."):
                bad.append(name)
    assert not bad, f"public functions whose docstring lacks a numpydoc Parameters section: {bad}"
