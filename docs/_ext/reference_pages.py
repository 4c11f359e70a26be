"""CLI and API reference pages, generated at build time (no Sphinx import here).

* ``cli.md`` from :func:`sim.cli.reference.reference` (the Markdown of every ``--help``).
* ``api.md`` (grouped list and toctree) and one ``api/<module>.rst`` autodoc page per public module
  in :data:`API_GROUPS`.
"""

from __future__ import annotations

import importlib
import inspect
import re

#: heading -> public modules documented by the API reference, in reading order
API_GROUPS = {
    "Models, parameters, simulation": ["sim", "sim.core.model", "sim.core.params", "sim.simulation.simulate",
                                       "sim.simulation.result", "sim.core.linear", "sim.numerics.exact.discretise",
                                       "sim.numerics.exact.inputs", "sim.numerics.exact.response",
                                       "sim.numerics.exact.expm", "sim.numerics.exact.spline",
                                       "sim.numerics.exact.kernel", "sim.runway", "sim.study"],
    "Active gear": ["sim.active.optimise", "sim.active.options", "sim.active.aircraft_pid", "sim.active.damping",
                    "sim.active.ziegler_nichols", "sim.active.study", "sim.active.gains", "sim.active.structure",
                    "sim.active.bound", "sim.active.bound.lqg", "sim.active.bound.stationary", "sim.active.controlled",
                    "sim.active.limit", "sim.numerics.options"],
    "Oleo-pneumatic gear": ["sim.oleo.drop", "sim.oleo.pin", "sim.oleo.pin.options", "sim.oleo.cases", "sim.oleo.sizing",
                            "sim.oleo.second_chamber", "sim.oleo.design", "sim.oleo.equilibrium", "sim.oleo.spin_up",
                            "sim.oleo.drag_cases"],
    "Random runways and statistics": ["sim.montecarlo", "sim.montecarlo.options", "sim.montecarlo.engine",
                                      "sim.montecarlo.engines.exact", "sim.montecarlo.engines.exact_spline",
                                      "sim.covariance"],
    "Nose-gear shimmy": ["sim.shimmy.spectrum", "sim.shimmy.maps", "sim.shimmy.design", "sim.shimmy.figures",
                         "sim.shimmy.cycles", "sim.shimmy.floquet"],
    "Identification": ["sim.identification.fit", "sim.identification.records", "sim.identification.result",
                       "sim.identification.uncertainty", "sim.io.param_file"],
    "Interoperability": ["sim.export.fmu"],
    "Errors, traits, files": ["sim.errors", "sim.core.traits", "sim.core.tables", "sim.io.atomic", "sim.io.frames"],
    "Derivation (SymPy)": ["derive.symbols", "derive.description", "derive.elements", "derive.controllers",
                           "derive.two_stage", "derive.incline", "derive.helpers", "derive.lateral",
                           "derive.lateral_laws", "derive.drag"],
}
API_MODULES = [m for mods in API_GROUPS.values() for m in mods]


def cli_page() -> str:
    """The MyST Markdown of ``cli.md``: ``landing-gear --help`` and every subcommand's help."""
    from sim.cli.reference import reference

    body = re.sub(r"^#### ", "## ", reference(), flags=re.M)
    return ("# Command-line reference\n\n"
            "The help of `landing-gear` and of each of its commands, as `--help` prints it "
            "(generated from the argument parser when the site is built).\n\n" + body.rstrip() + "\n")


def _summary(modname: str) -> str:
    """First sentence of a module docstring, with RST roles and literals turned into Markdown code."""
    doc = inspect.getdoc(importlib.import_module(modname)) or ""
    first = doc.strip().split("\n\n", 1)[0].replace("\n", " ")
    first = re.sub(r":[\w:.]+:`~?([^`]+)`", r"`\1`", first)
    first = first.replace("``", "`")
    return first


def api_page() -> str:
    """The MyST Markdown of ``api.md``: the public modules, grouped, with a hidden toctree."""
    lines = ["# API reference", "",
             "The public Python API, from the docstrings (numpydoc). Every public function takes the model first "
             "(a name such as `\"passive\"` or a `sim.Model`), then `params=` or keyword overrides.", ""]
    for heading, mods in API_GROUPS.items():
        lines += [f"## {heading}", ""]
        lines += [f"- {{doc}}`{m} <api/{m}>`: {_summary(m)}" for m in mods]
        lines += [""]
    lines += ["```{toctree}", ":hidden:", ":maxdepth: 1", ""] + [f"api/{m}" for m in API_MODULES] + ["```", ""]
    return "\n".join(lines)


def _canonical(obj) -> str:
    return f"{obj.__module__}.{obj.__qualname__}"


def api_module_page(modname: str) -> str:
    """The reStructuredText of ``api/<modname>.rst`` (one autodoc page).

    The package ``sim`` re-exports names from its modules: its page lists them with links to
    their own modules instead of documenting them twice.
    """
    lines = [modname, "=" * len(modname), ""]
    if modname == "sim":
        mod = importlib.import_module(modname)
        lines += [".. automodule:: sim", "   :no-members:", "", ".. py:currentmodule:: None", "",
                  ".. rubric:: Names exported by ``sim``", "", ".. autosummary::", "   :nosignatures:", ""]
        lines += [f"   ~{_canonical(getattr(mod, n))}" for n in mod.__all__]
        return "\n".join(lines) + "\n"
    lines += [f".. automodule:: {modname}", ""]
    return "\n".join(lines)
