"""Report section: the certification landing cases (CS 25.473, 25.723) of the default gear, one metering
pin for every case, a gear sized by the textbook method beside the default (docs/guide/drop.md), and the
spin-up and spring-back drag loads (CS 25.479, :mod:`sim.report.spin_up`).

``ctx.values["cases"]`` holds every number quoted.  ``--quick`` leaves out the sized gear (its
``design_gear`` takes about 20 s); the cases and the pins take seconds (CVODES, compiled NLPs).
"""

from __future__ import annotations

from ..io.figures import save
from ..oleo.cases import TAKEOFF_MASS_SOURCE, landing_cases
from ..oleo.design import design_gear
from ..oleo.pin import optimise_pin
from . import spin_up
from .drop import default_pin

#: sizing inputs of the designed gear: the default gear's mass, the limit sink speed, the declared
#: load-factor limit and Currey's typical efficiency of an oleo with a constant orifice or simple pin
DESIGN = {"sink_speed": 3.05, "load_factor": 2.0, "efficiency": 0.80}


def _case_rows(cases) -> list[str]:
    head = ("| case | sink speed [m/s] | mass [kg] | load factor | max stroke [mm] | margin [mm] (%) | bottomed | "
            "efficiency | rebound [m/s] | rig h [m] | rig We [kg] | verdict |")
    rows = [head, "|" + "---|" * 12]
    for r in cases.results:
        f = r.figures()
        bottom = f"at {f['bottoming_time_s']:.3f} s" if f["bottomed_out"] else "no"
        rows.append(f"| {r.case.name} | {f['sink_speed_m_s']:g} | {f['mass_kg']:.0f} | {f['load_factor']:.3f} | "
                    f"{f['max_stroke_m'] * 1e3:.1f} | {f['stroke_margin_m'] * 1e3:.1f} ({f['stroke_margin_percent']:.1f}) | "
                    f"{bottom} | {f['strut_efficiency']:.3f} | {f['rebound_speed_m_s']:.3f} | {f['drop_height_m']:.3f} | "
                    f"{f['effective_mass_kg']:.0f} | {'pass' if r.passed else 'FAIL'} |")
    return rows


def _loops_figure(ctx, panels) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4.5), squeeze=False)
    for ax, (title, cases) in zip(axes[0], panels):
        for r in cases.results:
            o, k = r.drop.outputs, r.drop.compression_end + 1
            ax.plot(o["stroke"][:k] * 1e3, o["strut_force"][:k] / 1e3,
                    label=f"{r.case.name} ({r.case.sink_speed:g} m/s, {r.mass:.0f} kg)")
        ax.axvline(cases.params.s_max * 1e3, color="k", lw=0.8, ls=":", label="s_max")
        ax.set(xlabel="stroke s [mm]", ylabel="strut force Fs [kN]", title=title)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    fig.suptitle("Landing cases: force-stroke loops of the compression strokes")
    fig.tight_layout()
    save(fig, ctx.out / "cases_force_stroke.png")


def _sized_part(design, d) -> list[str]:
    """Markdown of the sized gear beside the default gear ``d`` and its landing cases."""
    sized, dp = design.sized, design.pin
    rows = [("stroke s_max [mm]", d.s_max * 1e3, sized.s_max * 1e3, ".1f"),
            ("piston area Aa = Ah [mm²]", d.Aa * 1e6, sized.piston_area * 1e6, ".0f"),
            ("P0 [MPa]", d.P0 / 1e6, sized.P0 / 1e6, ".3f"), ("V0 [L]", d.V0 * 1e3, sized.V0 * 1e3, ".3f"),
            ("orifice Ao [mm²]", d.Ao * 1e6, sized.orifice_area * 1e6, ".1f")]
    return [
        "### A gear sized by the textbook method", "",
        f"`size_shock_absorber` (docs/theory/sizing.md: Currey, Raymer) for {d.m1:.0f} kg at "
        f"{DESIGN['sink_speed']:g} m/s, load factor {DESIGN['load_factor']:g}, efficiency {DESIGN['efficiency']:g} "
        "and the default tyre, then one pin for every case (`design_gear`). The constant orifice is refined by "
        "simulation (the plain textbook orifice overshoots the load factor; see docs/theory/sizing.md).", "",
        "| figure | default gear | sized gear |", "|---|---|---|",
        *[f"| {name} | {a:{fmt}} | {b:{fmt}} |" for name, a, b, fmt in rows], "",
        "**Table.** Landing cases of the sized gear with its pin", "", *_case_rows(dp.cases_after), "",
        f"Worst load factor of the sized gear {dp.cases_before.worst_load_factor:.3f} with its constant orifice, "
        f"{dp.cases_after.worst_load_factor:.3f} with its pin; every case "
        f"{'passes' if design.passed else 'does NOT pass'}.", "",
    ]


def section(ctx) -> str:
    """The "Landing cases" section (Markdown); figures into ``ctx.out``.

    Parameters
    ----------
    ctx : ReportContext

    Returns
    -------
    str
    """
    base = landing_cases()
    multi = optimise_pin(cases="cs25")
    single = landing_cases("nonlinear", default_pin(ctx).params)  # the drop section's pin
    design = None if ctx.quick else design_gear(**DESIGN)
    panels = [("default gear, constant orifice", base), ("default gear, one pin for every case", multi.cases_after)]
    _loops_figure(ctx, panels + ([("sized gear with its pin", design.pin.cases_after)] if design else []))
    lim = base.limits
    ctx.values["cases"] = {
        "default": base.to_dict(), "multi_case_pin": multi.cases_after.to_dict(),
        "single_case_pin": single.to_dict(),
        "worst_load_factor": {"constant_orifice": base.worst_load_factor, "single_case_pin": single.worst_load_factor,
                              "multi_case_pin": multi.cases_after.worst_load_factor},
    }
    if design is not None:
        ctx.values["cases"].update(sizing=design.sized.summary(), designed=design.pin.cases_after.to_dict(),
                                   designed_before_pin=design.pin.cases_before.to_dict())
    d = base.params
    parts = [
        "The energy-absorption cases of CS 25.473 and 25.723 (14 CFR 25 alike), each a drop test of the gear with "
        f"lift = weight (λ = {base.results[0].lift_ratio:g}): limit landing 3.05 m/s (10 ft/s) and reserve energy "
        f"3.66 m/s (12 ft/s) at the design landing mass per gear ({d.m1:.0f} kg, the gear's m1), limit take-off "
        f"1.83 m/s (6 ft/s) at the design take-off mass ({base['limit_takeoff'].mass:.0f} kg, "
        f"{TAKEOFF_MASS_SOURCE.split(': ', 1)[1]}). Limits: load factor Ft,max/(m g) ≤ {lim.max_load_factor:g} "
        f"and a stroke margin ≥ {100 * lim.min_stroke_margin:g} % of s_max at the limit cases; no bottoming at reserve "
        "energy — a project criterion standing in for \"the gear may not fail\", which only a structural analysis "
        "can show. The rig columns give the free-drop equivalent: height h = v²/(2g) and effective mass "
        "We = W(h + (1 − L)d)/(h + d), d the simulated tyre + strut deflection.", "",
        "**Table.** Landing cases of the default gear (constant orifice)", "", *_case_rows(base), "",
        "### One metering pin for every case", "",
        "`optimise_pin(cases=\"cs25\")` chooses one pin (10 knots) minimising the worst load factor of the three "
        "cases, with the limit cases' stroke margin and no bottoming at reserve energy as constraints, every case an "
        "RK4 chain in the same NLP (exact derivatives by CasADi AD); the figures are the CVODES re-runs. Worst load "
        f"factor: constant orifice {base.worst_load_factor:.3f}, the single-case pin of the drop section "
        f"{single.worst_load_factor:.3f}, the multi-case pin {multi.cases_after.worst_load_factor:.3f} "
        f"({multi.status}, {multi.iterations} iterations, {multi.wall_time_s:.1f} s).", "",
        "**Table.** Landing cases of the default gear with the multi-case pin", "", *_case_rows(multi.cases_after), "",
        *(_sized_part(design, d) if design else ["_The sized gear is left out of a `--quick` report._", ""]),
        "![Force-stroke loops of the landing cases](cases_force_stroke.png)", "",
        *spin_up.part(ctx),
    ]
    return "\n".join(parts)
