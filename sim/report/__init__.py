"""`landing-gear report`: the main job — every study on the embedded defaults, into one folder.

It changes when the report does.  May import every study below it; only :mod:`sim.cli` imports it.

A report is a sequence of sections (:data:`SECTIONS`, in order).  Each section is a function
``section(ctx) -> str`` that writes its figures and tables into ``ctx.out`` and returns the
Markdown of its part of ``README.md``; a section whose capability is not available raises
:class:`SectionUnavailable` with the reason, and the report carries that note instead.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

from tqdm import tqdm

from ..io.atomic import write_text
from ..numerics.compiled import COMPILATIONS
from ..numerics.jobs import WORKER_COMPILATIONS, JobPool


class SectionUnavailable(Exception):
    """Raised by a section whose capability does not exist yet (the reason is reported)."""


@dataclass
class ReportContext:
    """What a section gets: output folder, quick flag, and a place to record what it computed.

    Attributes
    ----------
    out : pathlib.Path
        Report folder; figures and tables go here.
    quick : bool
        Reduced sample counts for a fast look.
    values : dict
        Section name → dict of the numbers the section quoted (for tests and ``--json``).
    timings : dict
        Section name → ``{"wall_s", "compile_s", "libraries_built"}``: its wall time (for a
        section whose jobs were started early, from their start), and the C compiler's time and
        library count of the compilations it caused (in this process and its worker processes;
        they may overlap in time) [s].
    pool, pending, closers
        The shared worker processes, the work started ahead by sections' ``prepare`` hooks, and
        what to run at the end.
    shared : dict
        Results one section computes and another uses (e.g. the default metering pin of the
        drop section, reused by the landing cases), by name.
    """

    out: Path
    quick: bool = False
    values: dict = field(default_factory=dict)
    timings: dict = field(default_factory=dict)
    #: worker processes shared by the sections (:class:`sim.numerics.jobs.JobPool`; None: each section's own)
    pool: object = None
    #: section name -> work a ``prepare`` hook started (collected by the section)
    pending: dict = field(default_factory=dict)
    #: callables run when the report ends (e.g. stopping a hook's helper thread)
    closers: list = field(default_factory=list)
    #: name -> a result shared between sections (computed once per report)
    shared: dict = field(default_factory=dict)

    def once(self, name: str, compute):
        """``compute()``, computed once per report under ``name`` and shared by the sections."""
        if name not in self.shared:
            self.shared[name] = compute()
        return self.shared[name]


def _sections():
    from . import active, aircraft, cases, model, parametric, random_runway, shimmy, shimmy_nonlinear, two_stage

    return [
        ("model", "The model and its derived equations", model.equations),
        ("parameters", "Parameters and their sources", model.parameters),
        ("parametric", "Parametric study of the passive gear (seed §3.4)", parametric.section),
        ("active", "Passive vs active gear: Ziegler–Nichols and optimised PID (seed §3.9–3.10)", active.section,
         active.prepare),
        ("drop", "Landing impact: drop test, metering-pin optimisation, static equilibrium",
         _drop_section),
        ("cases", "Landing cases (CS 25.473 / 25.723 / 25.479), one pin for every case, preliminary sizing, "
         "spin-up and spring-back", cases.section),
        ("two_stage", "Two-stage shock absorber and inclined strut: force–stroke curves, bearing friction", two_stage.section),
        ("random_runway", "Random-runway statistics of the passive gear", random_runway.section),
        ("aircraft", "Pitch-plane and full aircraft: static gear loads, modes, bump response",
         aircraft.section),
        ("shimmy", "Nose-gear shimmy: stability maps and shimmy-damper design (Somieski 1997)", shimmy.section),
        ("shimmy_nonlinear", "Shimmy limit cycles: saturating tyre, freeplay, and the bundled aircraft's nose gear",
         shimmy_nonlinear.section),
    ]


def _drop_section(ctx):
    from . import drop

    return drop.section(ctx)


def section_names() -> list[str]:
    """Names accepted by ``--only``, in report order."""
    return [s[0] for s in _sections()]


def build_report(out="report", *, quick: bool = False, only=None, progress: bool = True) -> ReportContext:
    """Run every (or the selected) report section and write ``out/README.md``.

    Parameters
    ----------
    out : path-like
        Report folder (created).
    quick : bool
        Reduced sample counts.
    only : sequence of str, optional
        Section names to run (default all).
    progress : bool
        Show a progress bar on stderr.

    Returns
    -------
    ReportContext
        With ``values`` holding every number quoted in the report.
    """
    ctx = ReportContext(Path(out), quick)
    ctx.out.mkdir(parents=True, exist_ok=True)
    sections = [s for s in _sections() if not only or s[0] in only]
    unknown = sorted(set(only or ()) - set(section_names()))
    if unknown:
        from ..errors import InputError

        raise InputError(f"unknown report section(s) {unknown}; expected some of {section_names()}")
    parts = ["# Landing-gear report", "",
             "Generated by `landing-gear report` on the embedded defaults (docs/theory/gear-models.md). "
             "Every number below is recomputed by the run that wrote this file.", ""]
    bodies = {}
    with JobPool() as pool:
        ctx.pool = pool
        started = {}
        for s in sections:  # long jobs start in the workers first, the other sections compute meanwhile
            if len(s) > 3:
                started[s[0]] = (time.perf_counter(), len(WORKER_COMPILATIONS))
                s[3](ctx)
        early = set(ctx.pending)
        bar = tqdm(sorted(sections, key=lambda s: s[0] in early), desc="report", unit="section", disable=not progress)
        for name, title, fn, *_ in bar:
            bar.set_postfix_str(name)
            t0, w0 = started[name] if name in early else (time.perf_counter(), len(WORKER_COMPILATIONS))
            n0 = len(COMPILATIONS)
            try:
                body = fn(ctx)
            except SectionUnavailable as why:
                bodies[name] = [f"## {title}", "", f"_Omitted: {why}_", ""]
                continue
            # the workers serve the sections that start jobs early (the other sections compute in this process)
            made = COMPILATIONS[n0:] + (WORKER_COMPILATIONS[w0:] if name in early else [])
            t = ctx.timings[name] = {"wall_s": time.perf_counter() - t0, "compile_s": sum(s for _, s in made),
                                     "libraries_built": len(made)}
            cc = (f"; C compilation {t['compile_s']:.1f} s for {len(made)} librar{'y' if len(made) == 1 else 'ies'} "
                  "(summed over processes), any other compiled code loaded from the cache") if made else \
                "; no C compilation (compiled code, if any, loaded from the cache)"
            ahead = " (from the start of its optimisations in worker processes, which ran while the other sections " \
                "computed)" if name in early else ""
            bodies[name] = [f"## {title}", "", body.strip(), "",
                            f"_Section computed in {t['wall_s']:.1f} s{ahead}{cc}._", ""]
        for close in ctx.closers:
            close()
    for name, *_ in sections:
        parts += bodies[name]
    text = "\n".join(parts) + "\n"
    write_text(ctx.out / "README.md", text)
    return ctx
